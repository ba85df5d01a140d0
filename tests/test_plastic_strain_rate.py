"""Johnson-Cook's rate term on the plastic strain rate (``StrengthModel.rate_measure``):
the implicit radial return ``sphc_core.solid.plastic_return``, driven through the solid
stages (docs/solid.md, "Strain rate of the flow stress")."""

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as hs

from sphc_core import registry
from sphc_core.simulation import Simulation
from sphc_core.solid import von_mises

from .helpers import deck_from

#: Johnson & Cook (1983) OFHC copper (sphc_core.solid_cases.JC_OFHC_CU); Troom above the
#: block's temperature, so T* = 0 and the flow stress depends on eps_p and the rate only
JC_CU = dict(G=46e9, A=90e6, B=292e6, n=0.31, C=0.025, m=1.09, Tm=2000.0, Troom=1000.0)
G = JC_CU["G"]


def jc_deck(formulation="tensor", dim=3, n_side=2, steps=1000):
    units = {"G": "Pa", "A": "Pa", "B": "Pa", "Tm": "K", "Troom": "K"}
    strength = ", ".join(f'{k}: "{v} {units[k]}"' if k in units else f"{k}: {v}"
                         for k, v in JC_CU.items())
    lower = ", ".join(['"0 mm"'] * dim)
    upper = ", ".join([f'"{n_side} mm"'] * dim)
    return deck_from(f"""
        geometry: {dim}d
        solid: {{formulation: {formulation}}}
        materials:
          cu: {{eos: {{name: linear, rho0: "8.93 g/cm^3", bulk_modulus: "137 GPa"}},
               strength: {{name: johnson_cook, {strength}}}}}
        bodies:
          - {{name: block, material: cu, shape: {{kind: box, lower: [{lower}], upper: [{upper}]}},
             spacing: "1 mm"}}
        run: {{t_end: "1 s", max_steps: {steps}}}
        output: {{snapshots: false}}
        """)


def jc_model():
    return registry.load("strength", "johnson_cook")(**JC_CU)


def flow(eps_p, rate):
    return jc_model().flow_stress(eps_p, rate, 294.0, 0.0, 8930.0)


def seq_of(s):
    dim = {1: 1, 3: 2, 6: 3}[s.shape[1]]
    return np.array([von_mises(row, dim) for row in s])


def test_johnson_cook_takes_the_plastic_rate():
    assert jc_model().rate_measure == "plastic"
    for name in ("elastic_plastic", "sphc_rate", "steinberg_guinan"):
        assert registry.load("strength", name).rate_measure == "total"


def test_unknown_rate_measure_is_a_plugin_error():
    from sphc_core.errors import PluginError
    from sphc_core.simulation import build_models
    from sphc_core.solid import make_solid_stage

    deck = jc_deck()
    models = build_models(deck)
    models.materials[0].strength.rate_measure = "elastic"
    with pytest.raises(PluginError, match="rate_measure is 'elastic'; allowed: total, plastic"):
        make_solid_stage(deck, models)


def uniaxial(seq, n=1):
    """Packed 3-D deviators of von Mises stress ``seq``: diag(2, -1, -1) seq / 3."""
    s = np.zeros((n, 6))
    s[:, 0] = 2.0 * seq / 3.0
    s[:, 1] = s[:, 2] = -seq / 3.0
    return s


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=hs.integers(0, 2**31 - 1), log_dt=hs.floats(-9.0, -6.0),
       eps0=hs.sampled_from([0.0, 1e-6, 0.01, 0.3, 2.0]))
def test_return_satisfies_the_consistency_condition(seed, log_dt, eps0):
    """Trial deviators of random direction and size (0.5 to 4 times the static yield) and a
    large total rate: after the stage's return every plastic particle satisfies
    sigma_trial - 3 G d eps_p = sigma = Y(eps_p + d eps_p, d eps_p / dt) (relative 1e-10),
    the deviator is scaled radially, eps_rate_p = d eps_p / dt; particles with
    sigma_trial <= Y(eps_p, 0) are untouched. The explicit total-rate return gives
    sigma = Y(eps_p, 1e5 /s) and fails."""
    sim = Simulation.from_deck(jc_deck())
    st, stage = sim.state, sim.stages[0]
    rng = np.random.default_rng(seed)
    dt = 10.0 ** log_dt
    trial = rng.normal(size=(st.n, 6))
    trial[:, :3] -= trial[:, :3].mean(axis=1, keepdims=True)
    y_static = flow(eps0, 0.0)
    target = y_static * rng.uniform(0.5, 4.0, st.n)
    target[:2] = 0.9 * y_static, 1.0001 * y_static  # one elastic, one just plastic
    trial *= (target / seq_of(trial))[:, None]
    st.extra["S"][:] = trial
    st.extra["eps_p"][:] = eps0
    st.extra["eps_rate"][:] = 1e5
    stage.end_step(sim, dt)
    s_new, eps_p = st.extra["S"], st.extra["eps_p"]
    seq_trial, seq_new = seq_of(trial), seq_of(s_new)
    deps = eps_p - eps0
    plastic = seq_trial > y_static
    np.testing.assert_array_equal(s_new[~plastic], trial[~plastic])
    assert np.all(deps[~plastic] == 0.0) and np.all(st.extra["eps_rate_p"][~plastic] == 0.0)
    p = plastic
    assert np.all(deps[p] > 0.0)
    d = st.extra["eps_rate_p"][p] * dt  # the increment, free of the round-off of eps_p - eps0
    np.testing.assert_allclose(deps[p], d, rtol=1e-12, atol=4e-16 * eps0)
    np.testing.assert_allclose(seq_trial[p] - 3.0 * G * d, seq_new[p], rtol=1e-12)
    np.testing.assert_allclose(seq_new[p], flow(eps0 + d, d / dt), rtol=1e-10)
    np.testing.assert_allclose(s_new[p], trial[p] * (seq_new[p] / seq_trial[p])[:, None],
                               rtol=1e-12, atol=1e-9 * y_static)


def drive_uniaxial(rate, dt, steps):
    """Material points of the stage at a constant total deviatoric strain rate
    D' = rate diag(1, -1/2, -1/2) (equivalent rate ``rate``): S += 2 G D' dt, then the
    stage's return, per step. Returns the histories of sigma, eps_p, eps_rate_p and the
    trial sigma (particle 0)."""
    sim = Simulation.from_deck(jc_deck(n_side=1))
    st, stage = sim.state, sim.stages[0]
    d_dev = rate * np.array([1.0, -0.5, -0.5, 0.0, 0.0, 0.0])
    hist = {"seq": [], "eps_p": [], "rate_p": [], "trial": []}
    st.extra["eps_rate"][:] = rate
    for _ in range(steps):
        st.extra["S"] += 2.0 * G * d_dev * dt
        hist["trial"].append(von_mises(st.extra["S"][0], 3))
        stage.end_step(sim, dt)
        hist["seq"].append(von_mises(st.extra["S"][0], 3))
        hist["eps_p"].append(st.extra["eps_p"][0])
        hist["rate_p"].append(st.extra["eps_rate_p"][0])
    return {k: np.array(v) for k, v in hist.items()}


def test_uniaxial_flow_plastic_rate_tends_to_total_rate():
    """Constant total rate 1e4 /s, dt 10 ns, to 3% strain: the plastic rate rises from 0 at
    yield to the total rate (less the hardening's elastic part, 3G eps_dot_el = dY/dt:
    within 1.5% at the end), so the flow stress approaches the total-rate result
    Y(eps_p, 1e4 /s) (within 1e-3). It starts from the static yield: the first plastic
    step returns below A (1 + C ln 1e4) = 1.23 A, where the total-rate return puts it."""
    rate, dt = 1e4, 1e-8
    h = drive_uniaxial(rate, dt, 300)
    assert h["eps_p"][-1] > 0.02
    np.testing.assert_allclose(h["rate_p"][-1], rate, rtol=0.015)
    assert h["rate_p"][-1] < rate
    np.testing.assert_allclose(h["seq"][-1], flow(h["eps_p"][-1], rate), rtol=1e-3)
    first = int(np.argmax(h["eps_p"] > 0.0))
    a_rate = JC_CU["A"] * (1.0 + JC_CU["C"] * math.log(rate))
    assert h["seq"][first] < 0.95 * a_rate
    assert h["rate_p"][first] < 0.5 * rate
    assert np.all(np.diff(h["rate_p"][first:first + 10]) > 0.0)


def test_elastic_loading_has_no_rate_hardening():
    """Loaded at 1e4 /s, the material stays elastic only up to the static yield A: it
    yields at the first step whose trial stress exceeds A, not at A (1 + C ln 1e4), where
    the total-rate return would put the elastic limit. Elastic steps have eps_rate_p 0."""
    rate, dt = 1e4, 1e-8
    h = drive_uniaxial(rate, dt, 20)
    first = int(np.argmax(h["eps_p"] > 0.0))
    assert first > 0 and h["eps_p"][first] > 0.0
    assert h["trial"][first - 1] <= JC_CU["A"] < h["trial"][first]
    assert np.all(h["rate_p"][:first] == 0.0)
    np.testing.assert_array_equal(h["seq"][:first], h["trial"][:first])


def test_force_stress_of_elastic_particle_capped_at_static_yield():
    """The stress the forces see (the predicted S capped at the flow stress) takes the last
    step's plastic rate: a particle that has not flowed (eps_rate_p = 0) at 1.1 A, in a
    velocity field of 1e4 /s total rate, is capped at A, not at A (1 + C ln 1e4) = 1.23 A;
    with a plastic rate of 1e4 /s it is not capped."""
    sim = Simulation.from_deck(jc_deck(n_side=3))
    st, stage = sim.state, sim.stages[0]
    st.v[:, 0] = 1e4 * (st.x[:, 0] - st.x[:, 0].mean())
    st.extra["S"][:] = uniaxial(1.1 * JC_CU["A"], st.n)
    sim.refresh()
    assert np.median(st.extra["eps_rate"]) > 5e3
    np.testing.assert_allclose(seq_of(stage._s_used), JC_CU["A"], rtol=1e-12)
    st.extra["eps_rate_p"][:] = 1e4
    sim.refresh()
    np.testing.assert_allclose(seq_of(stage._s_used), 1.1 * JC_CU["A"], rtol=1e-12)


def test_vsp_stress_points_satisfy_the_consistency_condition():
    """Virtual stress points share the return: in a compressed 2-D block every stress point
    that flowed in the last step has sigma = Y(eps_p, eps_rate_p) (vsp_rate_p), and the
    particle means carry eps_rate_p."""
    sim = Simulation.from_deck(jc_deck("vsp", dim=2, n_side=6, steps=15))
    st = sim.state
    st.v[:, 0] = -40.0 * (st.x[:, 0] - st.x[:, 0].mean()) / 3e-3
    st.v[:, 1] = 20.0 * (st.x[:, 1] - st.x[:, 1].mean()) / 3e-3
    sim.refresh()
    sim.run(max_steps=15)
    x = st.extra
    key = x["vsp_key"]
    live = key < 2**62
    flowed = live & (x["vsp_rate_p"] > 0.0)
    assert flowed.sum() > 20
    s_pts = x["vsp_S"][flowed]
    seq = np.array([von_mises(row, 2) for row in s_pts])
    np.testing.assert_allclose(seq, flow(x["vsp_eps_p"][flowed], x["vsp_rate_p"][flowed]),
                               rtol=1e-10)
    assert np.all(x["eps_rate_p"] >= 0.0) and x["eps_rate_p"].max() > 0.0
