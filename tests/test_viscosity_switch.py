"""The Balsara (1995) switch of the Monaghan viscosity (``viscosity.switch: balsara``) and
the mirror wall that turns back a particle which got through it."""

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as hs

from sphc_core.boundaries import reflect_at_walls
from sphc_core.deck import Boundary
from sphc_core.errors import ConfigError
from sphc_core.simulation import Simulation

from .helpers import deck_from

AL = ('{eos: {name: linear, rho0: "2.7 g/cm^3", bulk_modulus: "76 GPa"}, '
      'strength: {name: elastic_plastic, G: "26 GPa", Y0: "300 MPa"}}')


def block(dim: int, switch: str = "balsara", formulation: str = "tensor", strength: bool = True):
    material = AL if strength else '{eos: {name: linear, rho0: "2.7 g/cm^3", bulk_modulus: "76 GPa"}}'
    lower = ", ".join(['"0 mm"'] * dim)
    upper = ", ".join(['"8 mm"'] * dim)
    return deck_from(f"""
        geometry: {dim}d
        viscosity: {{name: monaghan, switch: {switch}}}
        solid: {{formulation: {formulation}, kernel_correction: full, artificial_stress: 0}}
        materials:
          al: {material}
        bodies:
          - {{name: block, material: al, shape: {{kind: box, lower: [{lower}], upper: [{upper}]}},
             spacing: "1 mm"}}
        run: {{t_end: "1 s", max_steps: 10}}
        output: {{snapshots: false}}
        """)


def factor_for(dim: int, grad: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The switch's per-particle factor in a block moving with v = grad . x, and the
    1e-4 c/h guard (interior particles only: the corrected gradient is exact there)."""
    sim = Simulation.from_deck(block(dim))
    st = sim.state
    centre = st.x.mean(axis=0)
    st.v[:] = (st.x - centre) @ grad.T
    sim.refresh()
    stage = sim.stages[0]
    interior = np.all(np.abs(st.x - centre) < 1.6e-3, axis=1)
    assert interior.sum() >= 4 ** dim
    return stage._visc_factor[: st.n][interior], 1e-4 * st.cs[interior] / st.h[interior]


@pytest.mark.parametrize("dim", [2, 3])
def test_switch_keeps_viscosity_in_compression(dim):
    """Uniaxial compression (a shock's velocity field): div v = -1e4 /s, no curl:
    f = 1e4 / (1e4 + 1e-4 c/h) (0.96 here), short of 1 only by the guard."""
    grad = np.zeros((dim, dim))
    grad[0, 0] = -1e4
    f, guard = factor_for(dim, grad)
    np.testing.assert_allclose(f, 1e4 / (1e4 + guard), rtol=1e-9)


@pytest.mark.parametrize("dim", [2, 3])
def test_switch_removes_viscosity_from_isochoric_shear_and_rotation(dim):
    """Isochoric straining (v_x = +e x, v_y = -e y, the plastic flow of a Taylor foot) and
    a rigid rotation: div v = 0, so f vanishes to round-off."""
    strain = np.zeros((dim, dim))
    strain[0, 0], strain[1, 1] = 1e4, -1e4
    spin = np.zeros((dim, dim))
    spin[0, 1], spin[1, 0] = -1e4, 1e4
    for grad in (strain, spin):
        f, _ = factor_for(dim, grad)
        assert f.max() < 1e-9


@settings(max_examples=4, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=hs.integers(0, 2**31 - 1), dim=hs.sampled_from([2, 3]))
def test_switched_viscosity_conserves_momentum_and_energy(seed, dim):
    """(f_i + f_j) / 2 is symmetric in the pair, so the switched viscous force stays
    antisymmetric and its work is split equally: momentum and energy rates vanish to
    round-off for random positions and velocities (approaching pairs: the viscosity acts)."""
    sim = Simulation.from_deck(block(dim))
    rng = np.random.default_rng(seed)
    st = sim.state
    st.x += rng.uniform(-0.2e-3, 0.2e-3, st.x.shape)
    st.v[:] = rng.uniform(-300.0, 300.0, st.v.shape)
    sim.refresh()
    f_visc = sim.stages[0]._visc_factor[: st.n]
    assert 0.0 <= f_visc.min() and f_visc.max() <= 1.0 and np.ptp(f_visc) > 0.1
    force = st.m[:, None] * st.a
    assert np.abs(force.sum(axis=0)).max() <= 1e-12 * np.abs(force).sum()
    power = st.m * (st.v * st.a).sum(axis=1)
    assert abs(power.sum() + (st.m * st.dedt).sum()) <= 1e-11 * np.abs(power).sum()


@pytest.mark.parametrize("formulation,strength", [("tensor", False), ("vsp", True)])
def test_switch_without_a_velocity_gradient_is_a_config_error(formulation, strength):
    with pytest.raises(ConfigError, match=r"viscosity \(monaghan\).*velocity gradient"):
        Simulation.from_deck(block(2, formulation=formulation, strength=strength))


def test_mirror_wall_turns_back_a_particle_that_got_through():
    walls = [Boundary(kind="wall", axis="y", lower=0.0), Boundary(kind="wall", axis="x", upper=1.0)]
    x = np.array([[0.5, -0.1], [1.2, 0.3], [0.5, 0.5]])
    v = np.array([[1.0, -5.0], [4.0, 1.0], [1.0, -1.0]])
    assert reflect_at_walls(walls, x, v) == 2
    np.testing.assert_allclose(x, [[0.5, 0.1], [0.8, 0.3], [0.5, 0.5]])
    np.testing.assert_array_equal(v, [[1.0, 5.0], [-4.0, 1.0], [1.0, -1.0]])
