"""Time integration of the elastic stress (issues 5 and 6): the deviatoric stress is a
function of the configuration, so it drifts with the half-step velocity as the positions do
(``EvalContext.v_half``). The one-step map of a resting elastic block, linearised, then has
no growing mode: the leapfrog is symplectic for the elastic solid. Integrated like the
energy, with the predicted velocity, S drifts off the configuration and every mode grows a
little each step, faster at larger omega dt (measured before session 6 on this block: the
largest eigenvalue of the map 1 + 0.030 in cylindrical and 1 + 0.014 in plane-strain runs
with full kernel correction and no artificial stress; a resting Taylor rod of revolution
then grew 2.8e5 times in 20 us, tests/test_cylindrical_solid.py)."""

import numpy as np
import pytest

from sphc_core.simulation import Simulation

from .helpers import deck_from


def one_step_map(geometry, formulation, solid_options):
    """The Jacobian of one step of a 3 x 5 copper block at rest (linear EOS, elastic, free
    surfaces, no viscosity, fixed h) in (x, v, a, S) by finite differences, and its size."""
    mat = ('{eos: {name: linear, rho0: "8960 kg/m^3", bulk_modulus: "139 GPa"}, '
           'strength: {name: elastic_plastic, G: "46 GPa", Y0: "100 GPa"}}')
    walls = '[{kind: wall, axis: x, lower: "0 mm"}]' if geometry == "2d" else "[]"
    deck = deck_from(f"""\
        geometry: {geometry}
        viscosity: {{name: monaghan, alpha: 0.0, beta: 0.0}}
        sph: {{variable_h: false}}
        solid: {{formulation: {formulation}, {solid_options}}}
        materials:
          cu: {mat}
        bodies:
          - {{name: rod, material: cu, shape: {{kind: box, lower: ["0 mm", "0 mm"],
              upper: ["2.286 mm", "3.81 mm"]}}, spacing: "0.762 mm"}}
        boundaries: {walls}
        run: {{t_end: "1 s"}}
        output: {{snapshots: false}}
        """)
    sim = Simulation.from_deck(deck)
    st = sim.state
    dt, x0 = st.dt, st.x.copy()
    rest = {k: v.copy() for k, v in st.extra.items()}
    stress = "S" if formulation == "tensor" else "vsp_S"
    # (name, shape, scale of a unit perturbation: 1 nm, 1 mm/s, 1e3 m/s^2, 1 kPa)
    parts = [("x", st.x.shape, 1e-9), ("v", st.v.shape, 1e-3), ("a", st.a.shape, 1e3),
             (stress, st.extra[stress].shape, 1e3)]
    sizes = [int(np.prod(shape)) for _, shape, _ in parts]

    def arrays():
        return {"x": st.x, "v": st.v, "a": st.a, stress: st.extra[stress]}

    def load(y):
        for k, v in rest.items():
            st.extra[k][...] = v
        st.x[:] = x0
        st.v[:] = 0.0
        st.a[:] = 0.0
        st.e[:] = 0.0
        st.t, st.dt = 0.0, dt
        at, o = arrays(), 0
        for (name, shape, scale), size in zip(parts, sizes):
            at[name][...] += (y[o:o + size] * scale).reshape(shape)
            o += size

    def read():
        at = arrays()
        return np.concatenate([((at[name] - x0) if name == "x" else at[name]).ravel() / scale
                               for name, _, scale in parts])

    n = sum(sizes)
    jac = np.zeros((n, n))
    for k in range(n):
        y = np.zeros(n)
        y[k] = 1.0
        load(y)
        sim.step()
        jac[:, k] = read()
    return jac


@pytest.mark.parametrize("geometry", ["2d", "cylindrical"])
@pytest.mark.parametrize("correction", ["none", "full"])
def test_elastic_block_has_no_growing_mode(geometry, correction):
    """Tensor formulation, stress force the exact partner of the velocity gradient
    (kernel correction none, or full) and no artificial stress: the largest eigenvalue of
    the one-step map is 1 to the finite-difference error (measured 1e-8)."""
    jac = one_step_map(geometry, "tensor", f"kernel_correction: {correction}, "
                                           "artificial_stress: 0.0")
    assert np.abs(np.linalg.eigvals(jac)).max() - 1.0 < 1e-6


@pytest.mark.parametrize("geometry", ["2d", "cylindrical"])
def test_elastic_block_growth_with_defaults_is_small(geometry):
    """Defaults (kernel correction in the rate only, artificial stress 0.3): neither is the
    partner of a stored energy, so the fastest mode grows slightly, measured 1 + 5e-4
    (plane strain) and 1 + 3e-4 (cylindrical) per step (before session 6: 1 + 0.0057 and
    1 + 0.027)."""
    jac = one_step_map(geometry, "tensor", "kernel_correction: rate")
    assert np.abs(np.linalg.eigvals(jac)).max() - 1.0 < 2e-3


def test_vsp_plane_block_has_no_growing_mode():
    """Virtual stress points, plane strain, full kernel correction, no artificial stress:
    measured 1 + 5e-7 per step (before session 6: 1 + 0.022). Its cylindrical counterpart
    grows by 5e-3 per step (the hoop force from the particle-mean stress is not the exact
    partner of the stress points' hoop rate; docs/solid.md section 3)."""
    jac = one_step_map("2d", "vsp", "kernel_correction: full, artificial_stress: 0.0")
    assert np.abs(np.linalg.eigvals(jac)).max() - 1.0 < 1e-5
