"""Conservation (SPEC section 8): mass exact, linear momentum to round-off, total energy to
the integrator's (second) order."""

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from sphc_core.simulation import Simulation

from .helpers import deck_from

GAS_BOX = """\
    geometry: {geometry}
    materials:
      gas: {{eos: {{name: ideal_gas, gamma: 1.4}}}}
    bodies:
      - name: box
        material: gas
        shape: {{kind: box, lower: {lower}, upper: {upper}}}
        spacing: "0.1 m"
        density: "1 kg/m^3"
        pressure: "1 Pa"
    run: {{t_end: "10 s"{extra}}}
    output: {{snapshots: false}}
    """


def gas_box(dim: int, n_side: int, extra: str = ""):
    lo = "[" + ", ".join(['"0 m"'] * dim) + "]"
    hi = "[" + ", ".join([f'"{0.1 * n_side} m"'] * dim) + "]"
    return Simulation.from_deck(deck_from(GAS_BOX.format(geometry=f"{dim}d", lower=lo, upper=hi,
                                                         extra=extra)))


@settings(max_examples=25)
@given(dim=st.sampled_from([1, 2, 3]), seed=st.integers(0, 2**32 - 1),
       h_spread=st.floats(1.0, 4.0), levels=st.sampled_from([1, 3]))
def test_random_particles_conserve_momentum_to_round_off(dim, seed, h_spread, levels):
    """With the global step and with block time steps (three levels: the pair kicks)."""
    rng = np.random.default_rng(seed)
    sim = gas_box(dim, {1: 40, 2: 8, 3: 4}[dim], f", step_levels: {levels}")
    s = sim.state
    s.x += rng.uniform(-0.04, 0.04, s.x.shape)
    s.m[:] = rng.uniform(0.3, 3.0, s.n) * 0.1**dim
    s.v[:] = rng.normal(0.0, 1.0, s.v.shape)
    s.e[:] = rng.uniform(0.5, 5.0, s.n)
    s.h[:] = 0.12 * rng.uniform(1.0, h_spread, s.n)
    sim.refresh()
    mass0 = s.total_mass()
    p0 = s.total_momentum()
    scale = float((s.m[:, None] * np.abs(s.v)).sum())
    for _ in range(3):
        sim.step()
        p1 = sim.state.total_momentum()
        assert np.all(np.abs(p1 - p0) <= 1e-12 * scale), (p1 - p0) / scale
        p0 = p1
    assert sim.state.total_mass() == mass0


def _sod_energy_drift(n_steps: int, dt: float) -> float:
    deck = deck_from(f"""\
        geometry: 1d
        materials:
          gas: {{eos: {{name: ideal_gas, gamma: 1.4}}}}
        bodies:
          - {{name: left, material: gas, shape: {{kind: box, lower: ["-0.6 m"], upper: ["0 m"]}},
              spacing: "5 mm", density: "1 kg/m^3", pressure: "1 Pa"}}
          - {{name: right, material: gas, shape: {{kind: box, lower: ["0 m"], upper: ["0.6 m"]}},
              spacing: "40 mm", density: "0.125 kg/m^3", pressure: "0.1 Pa"}}
        run: {{t_end: "{n_steps * dt} s", dt_fixed: "{dt} s"}}
        output: {{snapshots: false}}
        """)
    sim = Simulation.from_deck(deck)
    e0 = sim.state.kinetic_energy() + sim.state.internal_energy()
    while sim.state.step < n_steps:
        sim.step()
    e1 = sim.state.kinetic_energy() + sim.state.internal_energy()
    return (e1 - e0) / e0


def test_shock_tube_energy_drift_small_and_second_order():
    dt = 2.0e-4  # CFL number about 0.2 on the left state (c = 1.18, h = 6 mm)
    drift = _sod_energy_drift(200, dt)
    drift_half = _sod_energy_drift(400, dt / 2)
    drift_quarter = _sod_energy_drift(800, dt / 4)
    assert abs(drift) < 1e-4
    # second order: halving dt divides the error by about 4
    assert 3.0 < drift / drift_half < 5.0, (drift, drift_half)
    assert 3.0 < drift_half / drift_quarter < 5.0, (drift_half, drift_quarter)
