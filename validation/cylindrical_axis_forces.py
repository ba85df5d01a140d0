"""The ring forces next to the axis (docs/physics.md, "Forces: the exact partners").

An ideal gas (gamma 1.4, rho 1 kg/m^3) at rest in a cylinder of 20 x 40 rings (dx 1 cm)
with e = 1 + g z J/kg, so p = 0.4 rho e rises linearly along the axis. Per ring row (rows
away from the end caps) it prints the axial acceleration over the exact -(1/rho) dp/dz and
the radial acceleration, which would be 0 for the continuum:
``python validation/cylindrical_axis_forces.py``.
"""

from __future__ import annotations

import numpy as np

from sphc_core.deck import load_deck_text
from sphc_core.simulation import Simulation

DECK = """\
geometry: cylindrical
sph: {variable_h: false}
materials:
  gas: {eos: {name: ideal_gas, gamma: 1.4}}
bodies:
  - {name: b, material: gas, shape: {kind: box, lower: ["0 m", "0 m"], upper: ["0.2 m", "0.4 m"]},
     spacing: "0.01 m", density: "1 kg/m^3", specific_energy: "1 J/kg"}
run: {t_end: "1 s"}
output: {snapshots: false}
"""


def main(g: float = 1.0, rows: int = 8) -> None:
    sim = Simulation.from_deck(load_deck_text(DECK))
    st = sim.state
    st.e[:] = 1.0 + g * st.x[:, 1]
    sim.refresh()
    inner = (st.x[:, 1] > 0.1) & (st.x[:, 1] < 0.3)
    expect = -0.4 * g  # -(1/rho) dp/dz, rho = 1
    print("row (r/dx)  a_z / exact   a_r (m/s^2)   a_r rho dx / p")
    for r in np.unique(np.round(st.x[inner, 0], 6))[:rows]:
        sel = inner & (np.abs(st.x[:, 0] - r) < 1e-9)
        a_r = float(st.a[sel, 0].mean())
        print(f"{r / 0.01:9.1f}  {st.a[sel, 1].mean() / expect:11.3f}  {a_r:12.3g}  "
              f"{a_r * st.rho[sel].mean() * 0.01 / st.p[sel].mean():14.3f}")


if __name__ == "__main__":
    main()
