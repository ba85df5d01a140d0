"""Cylindrical geometry: does the summation density see a ring's own radial displacement?

Displaces the rings of a resting ring lattice radially by a small u in four patterns and
compares the summation density's change at each ring with the continuum hoop strain
-u/r of that ring (docs/physics.md, "Open defect (session 5)").

    python validation/cylindrical_hoop_density.py

Prints the median ratio (drho/rho) / (-u/r) over interior rings: 1 means the density
registers the ring's hoop compression in full, 0 not at all.
"""

from __future__ import annotations

import numpy as np

from sphc_core.deck import load_deck_text
from sphc_core.simulation import Simulation

DECK = """
geometry: cylindrical
viscosity: {name: monaghan, alpha: 0.0, beta: 0.0}
sph: {variable_h: false}
materials:
  cu: {eos: {name: linear, rho0: "8960 kg/m^3", bulk_modulus: "139 GPa"}}
bodies:
  - {name: rod, material: cu, spacing: "0.762 mm",
     shape: {kind: box, lower: ["0 mm", "0 mm"], upper: ["7.62 mm", "24.384 mm"]}}
run: {t_end: "1 us"}
output: {snapshots: false}
"""
SPACING = 0.762e-3


def summation_density(sim: Simulation, x: np.ndarray) -> np.ndarray:
    st = sim.state
    st.x[:] = x
    nl, xe, _ve, src = sim._neighbours(st.x, st.v, st.h)
    sim._density(nl, xe, src)
    return st.rho.copy()


def main() -> None:
    sim = Simulation.from_deck(load_deck_text(DECK))
    x0 = sim.state.x.copy()
    rho0 = summation_density(sim, x0)
    u = 1e-3 * SPACING
    r, z = x0[:, 0], x0[:, 1]
    row = np.round((z - z.min()) / SPACING).astype(int)
    col = np.round((r - r.min()) / SPACING).astype(int)
    interior = (col >= 2) & (col <= 6) & (row >= 6) & (row <= 25)
    patterns = {
        "uniform": np.ones_like(r),
        "alternate axial rows": np.where(row % 2 == 0, 1.0, -1.0),
        "alternate radial columns": np.where(col % 2 == 0, 1.0, -1.0),
        "checkerboard": np.where((row + col) % 2 == 0, 1.0, -1.0),
    }
    for name, sign in patterns.items():
        x = x0.copy()
        x[:, 0] += u * sign
        drho = (summation_density(sim, x) - rho0) / rho0
        hoop = -u * sign / r
        ratio = float(np.median(drho[interior] / hoop[interior]))
        print(f"{name:26s} median (drho/rho) / (-u/r) = {ratio:7.3f}")


if __name__ == "__main__":
    main()
