"""Section 8 of reference/materials.md: the EOS sanity checks, with their tolerances.

Each test names the check it implements; expected numbers are quoted with their source
(the data sheet's section and tag). "exact" means an algebraic identity (1e-6 relative).
"""

from __future__ import annotations

import numpy as np
import pytest

import sphc_materials
from sphc_core import registry
from sphc_core.testing.eos import evaluate, fd_sound_speed2
from sphc_models.eos._saha import saha_zbar
from sphc_models.eos.hugoniot import LinearHugoniot, eos_hugoniot, impedance_match
from sphc_models.eos.sphc_phases import SPHCPhaseEOS

R_GAS = 8.314462618  # J/(mol K)
M_AL = 0.0269815385  # kg/mol, sheet s.6.1 [R]
CV_3R = 3.0 * R_GAS / M_AL  # Dulong-Petit c_v = 924 J/(kg K), sheet s.6.1 [D]
P_ATM = 101325.0
EXACT = 1e-6

# Hugoniot parameters of the checks (sheet s.2.1, Steinberg [R: FronTier mg-eos.c])
AL2024 = dict(rho0=2785.0, c0=5328.0, s1=1.338, gamma0=2.00, b=0.48)
AL6061 = dict(rho0=2703.0, c0=5240.0, s1=1.40, gamma0=1.97, b=0.48)


@pytest.fixture(scope="module")
def mats():
    return {n: sphc_materials.get(n) for n in ("Al", "2024-T81", "6061-T6")}


def sphc_with(mat, **over):
    """The material's sphc EOS with some parameters replaced (as the check defines them)."""
    p = mat.model_params("eos", "sphc")
    if "b" in over:
        b = over.pop("b")
        over["gamma_gruen"], over["gamma1"] = b, over["gamma0"] - b
    p.update(over)
    return SPHCPhaseEOS(**p)


def mg_with(**p):
    return registry.create("eos", "mie_gruneisen", {"cv": CV_3R, **p})


def hugoniot_state(eos, up):
    """(rho, E, P_eos) on the linear Us-up Hugoniot of eos at particle velocity up."""
    q = eos.params
    h = LinearHugoniot(q.rho0, q.c0, q.s1)
    rho, e = float(h.density(up)), float(h.energy(up))
    return rho, e, float(evaluate(eos, [rho], [e])[0][0])


# ------------------------------------------------------------------------------- check 1
@pytest.mark.parametrize("name, c0", [("2024-T81", 5328.0), ("6061-T6", 5240.0)])
def test_check1_quiet_start_and_bulk_sound_speed(mats, name, c0):
    """P(rho0, E = 0) = 0 exactly; bulk sound speed at rho0 = C0 (0.1 %): 5328 m/s (2024),
    5240 m/s (6061-T6) [sheet s.8 check 1]."""
    mat = mats[name]
    for model in ("sphc", "mie_gruneisen"):
        eos = mat.create_eos(model)
        p, cs, T, phase = evaluate(eos, [mat.properties.density], [0.0])
        assert p[0] == 0.0
        assert cs[0] == pytest.approx(c0, rel=1e-3)
        assert T[0] == pytest.approx(298.15, rel=1e-12) and phase[0] == 0


# ------------------------------------------------------------------------------- check 2
def test_check2_grueneisen(mats):
    """Gamma(rho0) = gamma_Gruen + gamma_1 = gamma0 = 2.000; Gamma(1.5 rho0) = 1.493 for 2024
    (not 2.16, not 2.48-based) [sheet finding 1, s.2.2 table]."""
    eos = mats["2024-T81"].create_eos("sphc")
    q = eos.params
    assert q.gamma_gruen + q.gamma1 == pytest.approx(q.gamma0, abs=EXACT)
    # measured from the pressure surface itself: dP/dE|_rho = Gamma rho (solid states)
    for x, gamma in [(1.0, 2.000), (1.2, 1.747), (1.5, 1.493), (2.0, 1.240)]:
        rho = q.rho0 * x
        e0 = eos.energy_from_temperature(rho, 400.0 if x < 1.9 else 1200.0)
        de = 1e3
        p1, p2 = evaluate(eos, [rho, rho], [e0, e0 + de])[0]
        assert evaluate(eos, [rho], [e0 + de])[3][0] == 0  # still solid
        g = (p2 - p1) / de / rho
        assert g == pytest.approx(q.gamma_gruen + q.gamma1 / x, rel=1e-7)
        assert round(g, 3) == gamma
    # the same from the Steinberg-named plain Mie-Grueneisen EOS
    mg = mats["2024-T81"].create_eos("mie_gruneisen")
    assert mg.ref.gamma(1.5) == pytest.approx(1.4933333, rel=1e-6)
    # 6061-T6 row of s.2.2: 1.722 / 1.473 / 1.225 at 1.2 / 1.5 / 2.0 rho0
    mg61 = mats["6061-T6"].create_eos("mie_gruneisen")
    assert np.round(mg61.ref.gamma(np.array([1.2, 1.5, 2.0])), 3).tolist() == \
        [1.722, 1.473, 1.225]


# ------------------------------------------------------------------------------- check 3
@pytest.mark.parametrize("pars, us, p_gpa, rho_gcc", [
    (AL2024, 6.666, 18.56, 3.277),  # sheet s.2.3 table, up = 1 km/s [D]
    (AL6061, 6.640, 17.95, None),   # sheet s.2.3, 6061-T6 line [D]
])
def test_check3_hugoniot_at_1_km_s(pars, us, p_gpa, rho_gcc):
    """Hugoniot at up = 1 km/s: Us, P (and rho) of the sheet; the EOS pressure at the
    Hugoniot state equals rho0 Us up exactly."""
    eos = mg_with(**pars)
    up = 1000.0
    h = LinearHugoniot(pars["rho0"], pars["c0"], pars["s1"])
    assert float(h.us(up)) / 1e3 == pytest.approx(us, abs=5e-4)
    rho, e, p = hugoniot_state(eos, up)
    assert p == pytest.approx(pars["rho0"] * float(h.us(up)) * up, rel=EXACT)
    assert p / 1e9 == pytest.approx(p_gpa, abs=0.005)
    if rho_gcc is not None:
        assert rho / 1e3 == pytest.approx(rho_gcc, abs=5e-4)
    # the six-regime EOS agrees in the solid
    sph = SPHCPhaseEOS(**_sphc_pars(pars))
    assert hugoniot_state(sph, up)[2] == pytest.approx(p, rel=EXACT)


def _sphc_pars(pars):
    base = sphc_materials.get("2024-T81").model_params("eos", "sphc")
    base.update(rho0=pars["rho0"], c0=pars["c0"], s1=pars["s1"], gamma0=pars["gamma0"],
                gamma_gruen=pars["b"], gamma1=pars["gamma0"] - pars["b"])
    return base


# ------------------------------------------------------------------------------- check 4
def test_check4_rankine_hugoniot_energy():
    """E_h = P_h (1/rho0 - 1/rho)/2 = up^2/2 = 3.125 MJ/kg at up = 2.5 km/s [sheet check 4]."""
    for eos in (mg_with(**AL2024), SPHCPhaseEOS(**_sphc_pars(AL2024))):
        rho, e, p = hugoniot_state(eos, 2500.0)
        assert e == pytest.approx(3.125e6, rel=EXACT)
        assert 0.5 * p * (1.0 / AL2024["rho0"] - 1.0 / rho) == pytest.approx(e, rel=EXACT)
        assert p / 1e9 == pytest.approx(60.39, abs=0.01)  # s.2.3: 60.4 GPa


# ------------------------------------------------------------------------------- check 5/6
def test_check5_symmetric_impact():
    """5 km/s 2024 on 2024: up 2.50 km/s, Us 8.67 km/s, P 60.4 GPa [sheet check 5]."""
    s = impedance_match(AL2024, AL2024, 5000.0)
    assert s.up_target == pytest.approx(2500.0, rel=EXACT)
    assert s.us_target / 1e3 == pytest.approx(8.67, abs=0.005)
    assert s.p / 1e9 == pytest.approx(60.4, abs=0.05)


@pytest.mark.parametrize("v, p_gpa", [(5000.0, 59.7), (7000.0, 96.8), (10000.0, 166.4)])
def test_check6_study_pair(v, p_gpa):
    """6061-T6 projectile on a 2024-T81 plate (MatWeb densities): 5 km/s: P 59.7 GPa,
    up(plate) 2.480, Us plate 8.646, Us projectile 8.768 km/s; 7: 96.8; 10: 166.4 GPa
    [sheet check 6, "1D" tolerance 2 %]."""
    s = impedance_match("6061-T6", "2024-T81", v)
    assert s.p / 1e9 == pytest.approx(p_gpa, rel=0.02)
    assert s.p == pytest.approx(2780.0 * s.us_target * s.up_target, rel=1e-12)
    assert s.p == pytest.approx(2700.0 * s.us_projectile * s.up_projectile, rel=1e-12)
    if v == 5000.0:
        assert s.up_target / 1e3 == pytest.approx(2.480, abs=0.002)
        assert s.us_target / 1e3 == pytest.approx(8.646, abs=0.002)
        assert s.us_projectile / 1e3 == pytest.approx(8.768, abs=0.002)


def test_check12_titanium_on_aluminium():
    """Ti-6Al-4V at 10.4 km/s onto Al: P ~ 205 GPa, up(Al) ~ 5.7 km/s [sheet check 12; the
    sheet's numbers are rounded, "~" read as 5 %]."""
    s = impedance_match("Ti-6Al-4V", AL2024, 10400.0)
    assert s.p / 1e9 == pytest.approx(205.0, rel=0.05)
    assert s.up_target / 1e3 == pytest.approx(5.7, rel=0.05)


# ------------------------------------------------------------------------------- check 7
@pytest.mark.parametrize("name, x_lim", [("2024-T81", 3.96), ("6061-T6", 3.50)])
def test_check7_compression_guard(mats, name, x_lim):
    """eta < 1/S1: rho/rho0 < 3.96 (2024), 3.50 (6061-T6); no NaN or negative P_h up to
    and beyond the limit [sheet check 7; Spheral caps at 0.99 S1/(S1-1)]."""
    mat = mats[name]
    q = mat.model_params("eos", "sphc")
    assert q["s1"] / (q["s1"] - 1.0) == pytest.approx(x_lim, abs=0.005)
    x = np.concatenate([np.linspace(1.0, 0.999 * x_lim, 400), np.linspace(x_lim, 6.0, 50)])
    rho = x * q["rho0"]
    for model in ("sphc", "mie_gruneisen"):
        eos = mat.create_eos(model)
        for e in (0.0, 1e7, 1e9, 1e12):
            p, cs, T, _ = evaluate(eos, rho, np.full(x.size, e))
            assert np.isfinite(p).all() and np.isfinite(cs).all() and np.isfinite(T).all()
            assert (cs > 0).all() and (T > 0).all()
        # the reference curve: positive and stiffening all the way, also past the cap
        from sphc_models.eos._mg_core import reference

        r = eos.ref
        p_ref = np.array([reference(xi, r.rho0, r.k0, r.s1, r.alpha_c, r.x_cap, r.u0, r.du,
                                    r.e_tab, r.de_tab)[0] for xi in x])
        assert (p_ref[1:] > 0).all() and (np.diff(p_ref) > 0).all()
        # the Hugoniot reference stops where the isentrope's stiffness has halved (2.67
        # for 2024, past the 40 km/s Hugoniot state), before the Spheral cap
        assert 2.4 < r.x_cap < 0.99 * x_lim
        # and the isentrope through (rho0, T0) stiffens all the way, past the cap too: a
        # falling P_s (from x = 2.75 with the Hugoniot reference up to the Spheral cap) is
        # a negative bulk modulus, and overlapping particles collapsed there
        e_s = r.isentrope(x)[0]
        p_s = evaluate(eos, rho, e_s)[0]
        assert (np.diff(p_s) > 0).all()
        # a state on (or above) the Hugoniot energy has P >= P_ref > 0
        e_ref = np.array([reference(xi, r.rho0, r.k0, r.s1, r.alpha_c, r.x_cap, r.u0, r.du,
                                    r.e_tab, r.de_tab)[2] for xi in x])
        p_on = evaluate(eos, rho, e_ref * (1 + 1e-9))[0]
        assert (p_on[1:] > 0).all() and np.isfinite(p_on).all()


def test_compressed_state_below_the_isentrope_is_not_in_tension(mats):
    """Kernel overlap can compress a pair of particles that met at p = 0 with no work done,
    to states far below the isentrope (e = 0 at 3x compression). The sphc EOS gives such a
    state the pressure of its 1 K floor state, so pressure rises with density at fixed e.
    With the raw state it fell to the tension cut-off above 3x and pulled the pair in."""
    mat = mats["2024-T81"]
    eos = mat.create_eos("sphc")
    rho0 = mat.model_params("eos", "sphc")["rho0"]
    x = np.linspace(1.05, 6.0, 200)
    p, cs, T, _ = evaluate(eos, x * rho0, np.zeros(x.size))
    assert (np.diff(p) > 0).all() and (p > 0).all()
    assert (T[x > 1.5] == T[-1]).all()  # at the floor
    assert (cs > 0.5 * mat.model_params("eos", "sphc")["c0"]).all()


# ------------------------------------------------------------------------------- check 8
@pytest.mark.parametrize("p_gpa, t_expected", [(18.6, 487.0), (50.0, 1270.0), (100.0, 3500.0),
                                               (125.0, 4940.0)])
def test_check8_hugoniot_temperature(p_gpa, t_expected):
    """Hugoniot temperature with c_v = 3R/M, electrons off: 487 K @ 18.6 GPa, 1.27 kK @ 50,
    3.50 kK @ 100, 4.94 kK @ 125 GPa; +-10 % [sheet check 8, Walsh-Christian, Appendix A]."""
    eos = mg_with(**AL2024)
    h = LinearHugoniot(AL2024["rho0"], AL2024["c0"], AL2024["s1"])
    up = float(h.up_of_pressure(p_gpa * 1e9))
    T = evaluate(eos, [float(h.density(up))], [float(h.energy(up))])[2][0]
    assert T == pytest.approx(t_expected, rel=0.10)
    assert T == pytest.approx(t_expected, rel=0.01)  # it is the same integral


def test_check8_shipped_2024_and_measured_melt_point(mats):
    """Shipped 2024-T81 (Steinberg c_v 863) stays within 10 % of the 3R values below melting;
    at 125 GPa (shock-molten in the model) T is within 10 % of the measured
    4576 +- 235 K [R: Jin et al., PRB 2025]."""
    eos = mats["2024-T81"].create_eos("sphc")
    q = eos.params
    h = LinearHugoniot(q.rho0, q.c0, q.s1)
    for p_gpa, t_exp in [(18.6, 487.0), (50.0, 1270.0), (100.0, 3500.0)]:
        up = float(h.up_of_pressure(p_gpa * 1e9))
        T = evaluate(eos, [float(h.density(up))], [float(h.energy(up))])[2][0]
        assert T == pytest.approx(t_exp, rel=0.10)
    up = float(h.up_of_pressure(125e9))
    _, _, T, phase = evaluate(eos, [float(h.density(up))], [float(h.energy(up))])
    assert phase[0] == 1 and T[0] == pytest.approx(4576.0, rel=0.10)


# ------------------------------------------------------------------------------- check 11
def _hugoniot_melt_pressure(eos):
    from scipy.optimize import brentq

    q = eos.params
    h = LinearHugoniot(q.rho0, q.c0, q.s1)

    def f(p):
        up = float(h.up_of_pressure(p))
        rho = float(h.density(up))
        return eos.state(rho, float(h.energy(up)))[2][0] - eos.melt_temperature(rho)[0]

    return brentq(f, 20e9, 300e9, xtol=1e6)


@pytest.mark.parametrize("name", ["Al", "2024-T81", "6061-T6"])
def test_check11_melting_on_the_hugoniot(mats, name):
    """Shock melting ~114 GPa with the SG melt law (measured 125 GPa), +-10 %, not 39 GPa
    as a constant 933 K melt test gives [sheet check 11 and finding 5; Jin et al. 2025]."""
    p_melt = _hugoniot_melt_pressure(mats[name].create_eos("sphc"))
    assert 0.9 * 114e9 <= p_melt <= 1.1 * 125e9


def test_finding5_constant_melt_point_flags_shocked_solid_as_liquid(mats):
    """With melt_curve 'constant' (T_m = 933 K at all pressures) the 2024-T81 Hugoniot
    reaches T_m at ~39 GPa, +-10 % [sheet finding 5, check 11] (we get 41.6 GPa with
    Steinberg's c_v, 42.9 GPa with 3R/M); the default melt curve keeps that state solid."""
    al = mats["Al"]
    const = sphc_with(mats["2024-T81"], T_melt=933.47, melt_curve="constant")
    p_wrong = _hugoniot_melt_pressure(const)
    assert p_wrong / 1e9 == pytest.approx(39.0, rel=0.10)
    q = const.params
    h = LinearHugoniot(q.rho0, q.c0, q.s1)
    up = float(h.up_of_pressure(60e9))
    rho, e = float(h.density(up)), float(h.energy(up))
    assert const.state(rho, e)[3][0] != 0  # "molten" at 60 GPa: wrong
    right = sphc_with(mats["2024-T81"], T_melt=933.47)
    assert right.state(rho, e)[3][0] == 0  # solid: right
    assert al.create_eos("sphc").melt_temperature(rho)[0] > 2 * 933.47


# ------------------------------------------------------------------------- checks 9 and 10
def _hugoniot_entropy_threshold(eos, s_target):
    """Hugoniot pressure whose (solid-branch) entropy equals s_target (Appendix A method)."""
    from scipy.optimize import brentq

    q = eos.params
    h = LinearHugoniot(q.rho0, q.c0, q.s1)

    def s_h(p):
        up = float(h.up_of_pressure(p))
        rho, e = float(h.density(up)), float(h.energy(up))
        es, ts = eos.ref.isentrope(rho / q.rho0)
        t_solid = ts[0] + (e - es[0]) / q.cv  # no latent heat: the shocked-state entropy
        return eos.solid_entropy(rho, t_solid)[0] - s_target

    return brentq(s_h, 1e9, 900e9, xtol=1e6)


def _ladder_entropies(eos):
    """The model's own 1-bar entropies: solid at T_m, liquid at T_m, liquid at T_b."""
    q = eos.params
    s_melt = eos.solid_entropy(eos.one_bar_melt_density, q.T_melt)[0]
    s_liq = s_melt + q.L_fusion / q.T_melt
    s_boil = eos.solid_entropy(eos.one_bar_boiling_density, q.T_vap)[0] + q.L_fusion / q.T_melt
    return s_melt, s_liq, s_boil


def test_checks9_10_entropy_criterion_pure_al(mats):
    """Release thresholds by the entropy criterion (Appendix A), pure Al (T_m = 933 K):
    incipient melt 65-69 GPa, complete melt 95-101 GPa (+-10 %); incipient vaporisation on
    release to 1 bar ~300 GPa (+-15 %) [sheet checks 9, 10]."""
    eos = mats["Al"].create_eos("sphc")
    s_melt, s_liq, s_boil = _ladder_entropies(eos)
    # the model's ladder entropies vs the NIST-based ones of sheet s.6.2 (1166/1591/2881)
    assert s_melt == pytest.approx(1166.0, rel=0.03)
    assert s_liq == pytest.approx(1591.0, rel=0.03)
    assert s_boil == pytest.approx(2881.0, rel=0.03)
    p_inc = _hugoniot_entropy_threshold(eos, s_melt)
    p_full = _hugoniot_entropy_threshold(eos, s_liq)
    p_vap = _hugoniot_entropy_threshold(eos, s_boil)
    assert 0.9 * 65e9 <= p_inc <= 1.1 * 69e9
    assert 0.9 * 95e9 <= p_full <= 1.1 * 101e9
    assert p_vap == pytest.approx(300e9, rel=0.15)


def test_checks9_10_entropy_criterion_2024_3r():
    """2024 with c_v = 3R/M as the sheet: incipient melt 56-60 GPa with the alloy solidus
    (775 K), vaporisation ~300 GPa (3R only) [sheet checks 9, 10]."""
    eos = sphc_with(sphc_materials.get("2024-T81"), rho0=2785.0, cv=CV_3R)
    s_melt, _s_liq, s_boil = _ladder_entropies(eos)
    assert 0.9 * 56e9 <= _hugoniot_entropy_threshold(eos, s_melt) <= 1.1 * 60e9
    assert _hugoniot_entropy_threshold(eos, s_boil) == pytest.approx(300e9, rel=0.15)


def _release_to_1bar(eos, p_shock, n=600):
    """Integrate the release isentrope dE = P drho/rho^2 (RK4 in ln rho) from Hugoniot
    states at pressures p_shock down to 1 atm; returns (rho, E) there (vectorised)."""
    q = eos.params
    h = LinearHugoniot(q.rho0, q.c0, q.s1)
    up = h.up_of_pressure(np.asarray(p_shock, dtype=float))
    lr, e = np.log(h.density(up)), h.energy(up)
    du = (np.log(0.7 * q.rho0) - lr) / n

    def f(lr_, e_):
        r = np.exp(lr_)
        return evaluate(eos, r, e_)[0] / r

    p_prev = evaluate(eos, np.exp(lr), e)[0]
    out_r, out_e = np.full(lr.size, np.nan), np.full(lr.size, np.nan)
    for _ in range(n):
        k1 = f(lr, e)
        k2 = f(lr + du / 2, e + du / 2 * k1)
        k3 = f(lr + du / 2, e + du / 2 * k2)
        k4 = f(lr + du, e + du * k3)
        e_new = e + du / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        p_new = evaluate(eos, np.exp(lr + du), e_new)[0]
        hit = (p_prev > P_ATM) & (p_new <= P_ATM) & np.isnan(out_r)
        w = np.where(hit, (p_prev - P_ATM) / np.where(hit, p_prev - p_new, 1.0), 0.0)
        out_r = np.where(hit, np.exp(lr + w * du), out_r)
        out_e = np.where(hit, e + w * (e_new - e), out_e)
        lr, e, p_prev = lr + du, e_new, p_new
    return out_r, out_e


def test_check9_release_isentrope_pure_al(mats):
    """Check 9 by releasing Hugoniot states isentropically to 1 bar through the EOS itself:
    the released state starts melting above 65-69 GPa and is fully molten above
    95-101 GPa (+-10 %) [sheet check 9]."""
    eos = mats["Al"].create_eos("sphc")
    p_shock = np.arange(40e9, 130e9, 2.5e9)
    r, e = _release_to_1bar(eos, p_shock)
    assert np.isfinite(r).all()
    started = np.array([ei >= eos.plateaus(ri)[0][2] for ri, ei in zip(r, e)])
    molten = np.array([ei >= eos.plateaus(ri)[0][3] for ri, ei in zip(r, e)])
    p_inc, p_full = p_shock[np.argmax(started)], p_shock[np.argmax(molten)]
    assert started.any() and molten.any() and not started[0]
    assert 0.9 * 65e9 <= p_inc <= 1.1 * 69e9
    assert 0.9 * 95e9 <= p_full <= 1.1 * 101e9


# ------------------------------------------------------------------------------- check 13
def test_check13_one_bar_energy_ladder(mats):
    """1-bar energies from 298 K, pure Al: 0.666 (incipient melt), 1.063 (melt), 3.25
    (boiling liquid), 14.15 MJ/kg (all vapour); +-3 % [sheet check 13, s.6.2]."""
    eos = mats["Al"].create_eos("sphc")
    q = eos.params
    r_m, r_b = eos.one_bar_melt_density, eos.one_bar_boiling_density
    r_v = P_ATM * M_AL / (R_GAS * q.T_vap)  # the 1-bar vapour
    e_m = eos.energy_from_temperature(r_m, q.T_melt)
    e_b = eos.energy_from_temperature(r_b, q.T_vap)
    e_v = eos.energy_from_temperature(r_v, q.T_vap * (1 + 1e-12))
    states = evaluate(eos, [r_m, r_m, r_b, r_v], [e_m, e_m + q.L_fusion, e_b, e_v])
    assert states[0] == pytest.approx(P_ATM, rel=1e-6)  # all four at 1 atm
    assert states[2].tolist() == pytest.approx([933.47, 933.47, 2792.0, 2792.0], rel=1e-9)
    assert states[3].tolist() == [0, 1, 1, 3]
    for got, want in zip([e_m, e_m + q.L_fusion, e_b, e_v], [0.666e6, 1.063e6, 3.25e6,
                                                            14.15e6]):
        assert got == pytest.approx(want, rel=0.03)


# ------------------------------------------------------------------------------- check 14
UP = [1000.0, 2500.0, 5000.0, 7500.0, 10000.0]
US_TILLOTSON = [6.75, 8.87, 12.13, 15.23, 18.28]  # sheet s.7 table [D]
P_TILLOTSON = [18.2, 59.9, 163.7, 308.4, 493.6]  # GPa, sheet s.7 table [D]


def test_check14_tillotson_vs_mie_gruneisen():
    """Tillotson Al (Melosh 1989) Hugoniot against linear 5.35 + 1.34 up: Us within 3 % for
    up <= 10 km/s [sheet check 14]; and our Tillotson reproduces the sheet's table."""
    til = registry.create("eos", "tillotson", {})
    mg = mg_with(rho0=2700.0, c0=5386.0, s1=1.339, gamma0=1.97, b=0.48)
    for up, us_t, p_t in zip(UP, US_TILLOTSON, P_TILLOTSON):
        p, _e, _rho, us, _T, _ph = eos_hugoniot(til, up)
        assert us / 1e3 == pytest.approx(us_t, abs=0.006)
        assert p / 1e9 == pytest.approx(p_t, rel=2e-3)
        assert us == pytest.approx(5350.0 + 1.34 * up, rel=0.03)
        p_mg, _e, _rho, us_mg, _T, _ph = eos_hugoniot(mg, up)
        assert us_mg == pytest.approx(5386.0 + 1.339 * up, rel=1e-6)  # MG is its Hugoniot
        assert us == pytest.approx(us_mg, rel=0.03)


# ------------------------------------------------------------------------------- check 18
def test_check18_vapour_ideal_gas_limit(mats):
    """Vapour: P = 2/3 rho e_th (neutral), c_v = 462 J/(kg K) (+-20 %) [sheet check 18]."""
    eos = mats["Al"].create_eos("sphc")
    rho = 0.1  # kg/m^3 = 1e-4 g/cm^3
    T = np.array([3000.0, 4000.0, 6000.0])
    e = eos.energy_from_temperature(np.full(3, rho), T)
    p, cs, t_back, phase = evaluate(eos, np.full(3, rho), e)
    assert (phase == 3).all() and t_back == pytest.approx(T, rel=1e-12)
    cv = np.diff(e) / np.diff(T)
    assert cv == pytest.approx(1.5 * R_GAS / M_AL, rel=1e-9)
    assert cv == pytest.approx(462.0, rel=0.20)
    e_th = 1.5 * R_GAS / M_AL * T
    assert p == pytest.approx(2.0 / 3.0 * rho * e_th, rel=1e-9)
    assert cs ** 2 == pytest.approx(5.0 / 3.0 * R_GAS / M_AL * T, rel=1e-4)  # gamma = 5/3


@pytest.mark.parametrize("rho_gcc, t01, t1", [(1e-4, 7.0e3, 18.0e3), (1e-3, 8.8e3, 23.6e3)])
def test_check18_ionisation(mats, rho_gcc, t01, t1):
    """With the ionisation energy sink: Zbar = 0.1 near 7-9 kK and Zbar = 1 near 18-24 kK
    at 1e-4..1e-3 g/cm^3 (+-20 %); sheet s.6.4 Saha table: 7.0/18.0 kK (1e-4), 8.8/23.6 kK
    (1e-3) [sheet check 18]."""
    eos = mats["Al"].create_eos("sphc")
    rho = rho_gcc * 1e3
    T = np.geomspace(4e3, 6e4, 400)
    e = eos.energy_from_temperature(np.full(T.size, rho), T)
    p, _cs, t_back, _ph = evaluate(eos, np.full(T.size, rho), e)
    zbar = p * M_AL / (rho * R_GAS * t_back) - 1.0
    assert np.all(np.diff(zbar) >= -1e-9)
    assert T[np.argmax(zbar >= 0.1)] == pytest.approx(t01, rel=0.20)
    assert T[np.argmax(zbar >= 1.0)] == pytest.approx(t1, rel=0.20)
    # Zbar in the ionising regime is the Saha value of Appendix A; energy left the pool:
    # P = 2/3 rho (e - E_ion - E_g0), i.e. the ionisation energy makes no pressure
    sel = (T > 9e3) & (T < 7e4)
    z_saha = saha_zbar(rho, T[sel], M_AL, [5.985769, 18.82855, 28.447642], [6, 1, 2, 1])
    assert zbar[sel] == pytest.approx(z_saha, rel=1e-6, abs=1e-9)


def test_check18_sound_speed_of_ionising_vapour(mats):
    """The (numerical) isentropic sound speed of the ionising vapour lies between the frozen
    and the neutral ideal-gas values and matches the derivative of the pressure surface."""
    eos = mats["Al"].create_eos("sphc")
    rho = np.full(4, 1.0)
    T = np.array([1.2e4, 2e4, 3e4, 5e4])
    e = eos.energy_from_temperature(rho, T)
    _p, cs, _t, phase = evaluate(eos, rho, e)
    assert (phase == 4).all()
    assert cs ** 2 == pytest.approx(fd_sound_speed2(eos, rho, e), rel=1e-3)


# ------------------------------------------------------------------------- the gate
@pytest.mark.parametrize("name", ["2024-T81", "6061-T6", "2219-T87", "Al"])
def test_gate_no_stiffer_than_the_liquid(name):
    """Above the 1-bar boiling-liquid density rho_b the vaporisation temperature rises (the
    gate), and the liquid end of the plateau carries the liquid's thermal pressure, so the
    plateau is stiffer than the liquid beside it. The gate is built so that at its foot it
    adds about the liquid's own c^2 (c about sqrt(2) times the liquid's): released liquid
    near rho_b (7 km/s impacts) must not meet a pressure cliff. Here, from rho_b to
    1.04 rho_b, the largest sound speed on the first 5 MJ/kg of the plateau stays below
    1.6 times that of the liquid just below the plateau at the same density (measured 1.47-
    1.49; the steep gate of sessions 1-6, ((1 - x_b)/(1 - x))^20, gave 21-25 times, Al 102)."""
    eos = sphc_materials.get(name).create_eos("sphc")
    rho_b = eos.one_bar_boiling_density
    worst = 0.0
    for rho in np.linspace(rho_b * (1 + 1e-4), 1.04 * rho_b, 41):
        e_v1 = eos.plateaus(rho)[1][2]
        c_liquid = evaluate(eos, np.array([rho]), np.array([e_v1 - 1e3]))[1][0]
        e = e_v1 + np.linspace(1e3, 5e6, 101)
        c_plateau = evaluate(eos, np.full(e.shape, rho), e)[1]
        worst = max(worst, c_plateau.max() / c_liquid)
    assert worst < 1.6, f"plateau sound speed {worst:.3g} x the liquid's"
