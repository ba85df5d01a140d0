"""Sedov-Taylor blast in 2-D planar (cylindrical blast) against the similarity solution."""

import numpy as np
import pytest

from sphc_core.exact import sedov
from sphc_core.simulation import Simulation

from .helpers import deck_from


def radial_density_peak(r: np.ndarray, rho: np.ndarray, r_max: float, n_bins: int) -> float:
    """Radius of the maximum of the azimuthally averaged density (robust to particle noise)."""
    edges = np.linspace(0.0, r_max, n_bins + 1)
    which = np.digitize(r, edges) - 1
    sums = np.bincount(which, weights=rho, minlength=n_bins + 1)[:n_bins]
    counts = np.bincount(which, minlength=n_bins + 1)[:n_bins]
    mean = np.where(counts > 0, sums / np.maximum(counts, 1), -np.inf)
    k = int(np.argmax(mean))
    return 0.5 * (edges[k] + edges[k + 1])


def sedov_run(levels: int):
    """A quarter of the plane with mirror walls on the axes; E = 1 J/m (0.25 in the quarter),
    rho0 = 1, gamma = 1.4, cold gas. Similarity radius R = xi0 (E t^2 / rho0)^(1/4) with
    xi0 = 1.00402 (computed by sphc_core.exact.sedov; Kamm & Timmes 2007 alpha = 0.984).
    With block time steps (three levels) the cold gas ahead takes the longest steps until
    the shock reaches it: the hard case for them (a long step hit mid-way). Returns the
    final state, the initial total energy and the exact radius."""
    dx, t_end = 0.01, 0.1
    deck = deck_from(f"""\
        geometry: 2d
        materials:
          gas: {{eos: {{name: ideal_gas, gamma: 1.4}}}}
        bodies:
          - {{name: gas, material: gas, shape: {{kind: box, lower: ["0 m", "0 m"],
              upper: ["0.5 m", "0.5 m"]}}, spacing: "{dx} m", density: "1 kg/m^3",
              pressure: "1e-6 Pa"}}
        energy_sources: [{{center: ["0 m", "0 m"], radius: "{3 * dx} m", energy: "0.25 J"}}]
        boundaries: [{{kind: wall, axis: x, lower: "0 m"}}, {{kind: wall, axis: y, lower: "0 m"}}]
        run: {{t_end: "{t_end} s", step_levels: {levels}}}
        output: {{snapshots: false}}
        """)
    sim = Simulation.from_deck(deck)
    e0 = sim.state.kinetic_energy() + sim.state.internal_energy()
    sim.run()
    radius_exact = sedov.shock_radius(t_end, 2, 1.4, energy=1.0, rho0=1.0)
    assert radius_exact == pytest.approx(0.3175, abs=1e-4)
    return sim.state, e0, radius_exact


@pytest.fixture(scope="module", params=[1, 3], ids=["global_step", "block_steps"])
def blast(request):
    return request.param, sedov_run(request.param)


def test_sedov_2d_shock_radius(blast):
    _, (st, _, radius_exact) = blast
    r = np.linalg.norm(st.x, axis=1)
    radius = radial_density_peak(r, st.rho, 0.5, 100)
    assert radius == pytest.approx(radius_exact, rel=0.03)


def test_sedov_2d_energy(blast):
    """Walls do no work on a symmetric flow: energy is conserved to the integrator's order.
    Global step: 2.7e-4. Three block time-step levels: 3.1e-4 (two levels 3.0e-4, four
    3.0e-4), with every pair kicked on its shorter-stepping particle's schedule
    (``sph.pair_kicks``) and a particle's level set by its neighbours' fastest sound speed
    (session 12). Before: 7.3e-3 (a strict xfail), and 1.25e-3 with the pair kicks alone:
    the cold gas took its long steps through the shock's arrival (docs/physics.md)."""
    _, (st, e0, _) = blast
    e1 = st.kinetic_energy() + st.internal_energy()
    assert e1 == pytest.approx(e0, rel=1e-3)
