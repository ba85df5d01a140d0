"""The SPHC equation of state: Mie-Grueneisen with six phase regimes and ionisation.

SPEC section 3 and reference/materials.md. Every choice made here is listed, with the checks
that pin it, in docs/materials.md ("The SPHC equation of state"). In short:

* Condensed phases (solid, liquid): Mie-Grueneisen with the linear Us-up Hugoniot as
  reference, ``P = P_h + [g_G + g_1 rho0/rho] rho (E - Lambda - E_h)`` (Eq. (5), Evans et al.;
  g_G = b, g_1 = gamma0 - b, finding 1), see :mod:`._mg_core` for the reference curve in
  expansion, the Grueneisen roll-off and the compression cap. Lambda is the latent energy
  locked in the phase (0 solid, L_f liquid): latent heat makes no pressure.
* Temperature ``T = T_s(rho) + (E - Lambda - E_s(rho)) / cv``: isentrope through
  (rho0, T0 = 298.15 K) plus a constant heat capacity. E0 = 0 is the reference state
  (rho0, T0, P = 0), so a body at rest starts at exactly zero pressure.
* Regimes are selected by temperature against density-dependent boundaries:
  - melting at ``T_m(rho)``: the 1-bar melting point below the 1-bar solid density at
    melt, above it the Steinberg-Guinan melt law shifted to pass through that point
    (finding 5: a constant 1-bar T_m applied in the shocked state is wrong);
  - vaporisation at ``T_vap(rho)``: the 1-bar boiling point for densities below the 1-bar
    boiling-liquid density rho_b, above it the gate T_b + K (x - x_b)/(1 - x), K such that
    the gate is no stiffer at its foot than the boiling liquid; never reached at
    rho >= rho0 (compressed, shocked matter stays condensed);
  - dissociation at T_diss (molecular materials only; aluminium skips it);
  - ionisation onset T_low and completion T_high; between them Zbar from the Saha
    equation, above T_high Zbar = z_max; ionisation energy leaves the thermal pool.
* Each boundary is an energy plateau at constant temperature (latent heat, dissociation or
  ionisation energy); across it the pressure is the linear mixture of the two neighbouring
  laws, so pressure is continuous everywhere. A plateau is labelled with the lower phase
  until half way, then with the upper.
* Vapour is an ideal gas ``P = (1 + Zbar) rho R T / M`` (nu rho R T/M for molecules).
* Tension: solid P >= p_min (SPHC: minus the yield strength), liquid P >= p_min_liquid.
* Sound speed: analytic Mie-Grueneisen value in solid and liquid (the uncut law where the
  tension limit is active), the ideal-gas value in the vapour (from derivatives of the Saha
  functions while ionising), a finite-difference isentropic derivative of this very pressure
  surface on plateaus; floored at the neutral-gas sound speed at T (and 1 % of C0).
"""

from __future__ import annotations

import math
from typing import Literal

import numba
import numpy as np
from pydantic import Field, field_validator, model_validator

from sphc_core.interfaces import EquationOfState, ModelParams
from sphc_core.jit import njit, njit_inline, njit_parallel, prange
from sphc_core.units import (
    Density,
    Dimensionless,
    Energy,
    MolarMass,
    Pressure,
    SpecificEnergy,
    SpecificHeat,
    Temperature,
    Velocity,
)

from ._mg_core import build_reference, gamma_of, isentrope, mg_pressure, mg_pressure_es
from ._saha import N_A, R_GAS, saha

P_ATM = 101325.0  # Pa, "1 bar" states of the energy ladder are taken at 1 atm
_BIG = 1e300

# indices into the packed parameter vector (one place, shared by Python and numba)
(I_RHO0, I_K0, I_S1, I_GB, I_G1, I_KAPPA, I_ALPHA, I_XCAP, I_CV, I_T0, I_PMIN, I_PMINL,
 I_TM1, I_XM1, I_MELT, I_SGTM0, I_SGA, I_SGG, I_SGSHIFT, I_TSM1, I_LF, I_TB, I_XB, I_LV,
 I_RM, I_MOL, I_NUMOL, I_CVMOL, I_TDISS, I_EDISS, I_TLOW, I_THIGH, I_ZMAX, I_NKG, I_EG0,
 I_WMIN, I_TFLOOR, I_EIONMAX, I_EAT0, I_U0, I_DU, I_C0, I_VGATE, N_PAR) = range(44)

SOLID, LIQUID, MOLECULAR, ATOMIC, IONISING, IONISED = 0, 1, 2, 3, 4, 5

#: the gate above the 1-bar boiling-liquid density x_b [A]:
#: T_vap(x) = T_b + K (x - x_b) / (1 - x), K set in ``_pack`` so the gate is no stiffer at
#: its foot than the boiling liquid itself (docs/materials.md, "The gate")
GATE_STIFFNESS = 1.0

#: the array pass runs on all threads from this many particles on (below, a parallel
#: region's fork-join costs more than it saves); never changes the result
PARALLEL_MIN_PARTICLES = 1000
#: particles per work unit of the parallel pass
PARALLEL_CHUNK = 256


# ------------------------------------------------------------------------------------------
# numba kernels


@njit_inline
def _melt_T(x, par, ts):
    """Melting temperature T_m(rho) (K); ts = T_s(x) for the Lindemann form."""
    tm1 = par[I_TM1]
    xm1 = par[I_XM1]
    mode = par[I_MELT]
    if mode == 0.0 or x <= xm1:
        return tm1
    if mode == 1.0:
        # Lindemann: dln T_m / dln rho = 2 (Gamma - 1/3), anchored at the 1-bar melt point
        r = ts / par[I_TSM1]
        return tm1 * r * r * (xm1 / x) ** (2.0 / 3.0)
    # Steinberg-Guinan melt law (materials.md s.4.3), shifted to pass through (xm1, T_m1)
    a = par[I_SGA]
    g = par[I_SGG]
    t_sg = par[I_SGTM0] * np.exp(2.0 * a * (1.0 - 1.0 / x)) * x ** (2.0 * (g - a - 1.0 / 3.0))
    return t_sg + par[I_SGSHIFT]


@njit_inline
def _vap_T(x, par, tm):
    """Vaporisation temperature T_vap(rho) (K); 'infinite' for rho >= rho0."""
    if x >= 1.0:
        return _BIG
    tb = par[I_TB]
    xb = par[I_XB]
    if x <= xb:
        tv = tb
    else:
        # liquid denser than the boiling liquid vaporises only when hotter; the gate rises
        # from T_b with the slope set in _pack and never reaches rho0 (compressed matter
        # stays condensed)
        tv = tb + par[I_VGATE] * (x - xb) / (1.0 - x)
        if tv > 1e12:  # (so close to rho0 that it never vaporises)
            return _BIG
    if tv < 1.001 * tm:
        tv = 1.001 * tm
    return tv


@njit
def _gas_seg_of(T, par):
    """Gas segment holding T (upper side at a boundary): 0 molecular, 1 atomic, 2 ionising,
    3 fully ionised."""
    if par[I_MOL] > 0.0 and T < par[I_TDISS]:
        return 0
    if T < par[I_TLOW]:
        return 1
    if T < par[I_THIGH]:
        return 2
    return 3


@njit_inline
def _gas_e_p(seg, rho, T, par, chi, ln_g, z_guess):
    """Gas specific energy above E_g0 (J/kg), pressure (Pa) and Zbar in segment ``seg``."""
    rm = par[I_RM]
    if seg == 0:
        return par[I_CVMOL] * T, par[I_NUMOL] * rho * rm * T, 0.0
    if seg == 1:
        return par[I_EAT0] + 1.5 * rm * T, rho * rm * T, 0.0
    if seg == 2:
        return _saha_e_p(rho, T, par, chi, ln_g, z_guess)
    zmax = par[I_ZMAX]
    e = par[I_EAT0] + 1.5 * (1.0 + zmax) * rm * T + par[I_EIONMAX]
    return e, (1.0 + zmax) * rho * rm * T, zmax


@njit
def _saha_e_p(rho, T, par, chi, ln_g, z_guess):
    """:func:`_gas_e_p` of the ionising segment (seg = 2, Saha equation)."""
    rm = par[I_RM]
    z, e_mean = saha(rho * par[I_NKG], T, chi, ln_g, z_guess)
    e = par[I_EAT0] + 1.5 * (1.0 + z) * rm * T + par[I_NKG] * e_mean
    return e, (1.0 + z) * rho * rm * T, z


@njit
def _seg_end(seg, par):
    if seg == 0:
        return par[I_TDISS]
    if seg == 1:
        return par[I_TLOW]
    if seg == 2:
        return par[I_THIGH]
    return _BIG


@njit
def _invert_ionising(rho, eg, t_a, t_b, par, chi, ln_g):
    """T in [t_a, t_b] with gas energy eg in the Saha segment (Illinois regula falsi)."""
    fa = _saha_e_p(rho, t_a, par, chi, ln_g, -1.0)[0] - eg
    fb = _saha_e_p(rho, t_b, par, chi, ln_g, -1.0)[0] - eg
    if fa >= 0.0:
        return t_a
    if fb <= 0.0:
        return t_b
    side = 0
    t = t_a
    z = -1.0
    for _ in range(200):
        t = (t_a * fb - t_b * fa) / (fb - fa)
        e, _p, z = _saha_e_p(rho, t, par, chi, ln_g, z)
        f = e - eg
        if abs(t_b - t_a) < 1e-13 * t or f == 0.0:
            break
        if f * fb > 0.0:
            t_b, fb = t, f
            if side == -1:
                fa *= 0.5
            side = -1
        else:
            t_a, fa = t, f
            if side == 1:
                fb *= 0.5
            side = 1
    return t


@njit_inline
def _cond_p(x, rho, eps, es, par):
    """Condensed-phase pressure and c^2 (uncut), with the cavitation floor.

    es: the isentrope energy E_s at max(x, x_b) (only used below rho0).
    Below x_b (the 1-bar boiling-liquid density) condensed matter does not stretch further:
    a particle there is condensed material at x_b plus voids, P = (x/x_b) P_MG(x_b, eps).
    """
    rho0 = par[I_RHO0]
    xb = par[I_XB]
    if x >= xb:
        return mg_pressure_es(x, rho, eps, es, rho0, par[I_K0], par[I_S1], par[I_GB],
                              par[I_G1], par[I_KAPPA], par[I_ALPHA], par[I_XCAP])
    pc, _c2 = mg_pressure_es(xb, rho0 * xb, eps, es, rho0, par[I_K0], par[I_S1], par[I_GB],
                             par[I_G1], par[I_KAPPA], par[I_ALPHA], par[I_XCAP])
    g, _dg = gamma_of(xb, par[I_GB], par[I_G1], par[I_KAPPA])
    p = x / xb * pc
    # dP/drho|_e = P_c/rho_b, dP/de|_rho = Gamma(x_b) rho
    return p, pc / (rho0 * xb) + p * g / rho


@njit
def _saha_c2(rho, T, p, z, par, chi, ln_g):
    """Isentropic c^2 of the ionising vapour from P(rho, T) and E(rho, T):
    c^2 = P_rho - P_T E_rho / E_T + P/rho^2 P_T / E_T (central differences of the Saha
    functions, no inversion needed)."""
    hr = 1e-5 * rho
    ht = 1e-5 * T
    e1, p1, _z = _saha_e_p(rho + hr, T, par, chi, ln_g, z)
    e0, p0, _z = _saha_e_p(rho - hr, T, par, chi, ln_g, z)
    e3, p3, _z = _saha_e_p(rho, T + ht, par, chi, ln_g, z)
    e2, p2, _z = _saha_e_p(rho, T - ht, par, chi, ln_g, z)
    p_r = (p1 - p0) / (2.0 * hr)
    e_r = (e1 - e0) / (2.0 * hr)
    p_t = (p3 - p2) / (2.0 * ht)
    e_t = (e3 - e2) / (2.0 * ht)
    return p_r - p_t * e_r / e_t + p / (rho * rho) * p_t / e_t


@njit_inline
def _state(rho, e, par, e_tab, de_tab, lnt_tab, dlnt_tab, chi, ln_g):
    """(P, T, phase, c^2, exact) of one state; exact = False asks for a numerical c^2."""
    rho0 = par[I_RHO0]
    x = rho / rho0
    # reference of temperature and phase boundaries; frozen below the cavitation floor
    xr = x if x > par[I_XB] else par[I_XB]
    es, ts = isentrope(xr, par[I_U0], par[I_DU], e_tab, de_tab, lnt_tab, dlnt_tab)
    cv = par[I_CV]
    tm = _melt_T(xr, par, ts)
    e_m1 = es + cv * (tm - ts)
    lf = par[I_LF]
    pminl = par[I_PMINL]
    # each branch sets the thermal energy eps, the tension limit p_cut, T and the phase;
    # one pressure evaluation (one inlined copy of _cond_p) serves all four
    f_gas = -1.0  # vaporisation plateau: gas fraction of the pressure mixture
    pg_v = 0.0
    if e < e_m1:  # ---------------------------------------------------------- solid
        t = ts + (e - es) / cv
        eps = e
        if t < par[I_TFLOOR]:
            t = par[I_TFLOOR]
            if x > 1.0:
                # compressed below the isentrope: no shock or compression gets here (both
                # do work), only kernel overlap of particles that met with p = 0. The raw
                # state's thermal term, measured from the Hugoniot, is hugely negative
                # (tension at 3x compression, which pulls the pair further together); the
                # floor state's pressure is the cold-curve stiffness it must have
                eps = es + cv * (t - ts)
        p_cut = par[I_PMIN]
        ph = SOLID
        exact = True
    elif e < e_m1 + lf:  # ------------------------------------------------ melting plateau
        f = (e - e_m1) / lf
        eps = e_m1
        p_cut = (1.0 - f) * par[I_PMIN] + f * pminl
        t = tm
        ph = SOLID if f < 0.5 else LIQUID
        exact = False
    else:
        tv = _vap_T(x, par, tm)
        e_v1 = es + lf + cv * (tv - ts)
        if tv >= _BIG or e < e_v1:  # ---------------------------------------------- liquid
            eps = e - lf
            t = ts + (eps - es) / cv
            p_cut = pminl
            ph = LIQUID
            exact = True
        else:
            eg0 = par[I_EG0]
            seg = _gas_seg_of(tv, par)
            eg_v, pg_v, _z = _gas_e_p(seg, rho, tv, par, chi, ln_g, -1.0)
            w_raw = eg0 + eg_v - e_v1
            shift = par[I_WMIN] - w_raw
            if shift < 0.0:
                shift = 0.0
            w = w_raw + shift
            if not (e < e_v1 + w):  # ---------------------------------------------- gas
                return _gas_state(rho, e - eg0 - shift, seg, tv, shift == 0.0, par, chi,
                                  ln_g)
            # vaporisation plateau: (1 - f) P_liquid(e_v1) + f P_gas(T_vap), c^2 numerical
            f_gas = (e - e_v1) / w
            eps = e_v1 - lf
            p_cut = pminl
            t = tv
            ph = LIQUID if f_gas < 0.5 else seg + 2
            exact = False
    p, c2 = _cond_p(x, rho, eps, es, par)
    if p < p_cut:
        p = p_cut
    if f_gas >= 0.0:
        p = (1.0 - f_gas) * p + f_gas * pg_v
        c2 = 0.0
    return p, t, ph, c2, exact


@njit
def _gas_state(rho, eg, seg, tv, exact, par, chi, ln_g):
    """_state in the gas, above the vaporisation plateau: eg is the gas energy above E_g0
    (J/kg), seg the gas segment holding T_vap = tv, exact = no plateau-width shift."""
    # with no plateau-width shift the vapour's energy does not depend on rho, and the sound
    # speed has a closed form (ideal gas) or comes from derivatives of the Saha functions;
    # otherwise the caller differentiates the pressure surface numerically (exact = False)
    rm = par[I_RM]
    t_a = tv
    for _ in range(4):
        t_end = _seg_end(seg, par)
        if t_end >= _BIG:
            # fully ionised: linear in T, gamma = 5/3 with (1 + z_max) particles per atom
            zmax = par[I_ZMAX]
            t = (eg - par[I_EAT0] - par[I_EIONMAX]) / (1.5 * (1.0 + zmax) * rm)
            p = (1.0 + zmax) * rho * rm * t
            return p, t, IONISED, 5.0 / 3.0 * (1.0 + zmax) * rm * t, exact
        e_lo, p_lo, _z = _gas_e_p(seg, rho, t_end, par, chi, ln_g, -1.0)
        if eg < e_lo:
            if seg == 0:
                t = eg / par[I_CVMOL]
                nu_rm = par[I_NUMOL] * rm
                return nu_rm * rho * t, t, MOLECULAR, nu_rm * t * (1.0 + nu_rm / par[I_CVMOL]), \
                    exact
            if seg == 1:
                t = (eg - par[I_EAT0]) / (1.5 * rm)
                return rho * rm * t, t, ATOMIC, 5.0 / 3.0 * rm * t, exact
            t = _invert_ionising(rho, eg, t_a, t_end, par, chi, ln_g)
            _e, p, z = _saha_e_p(rho, t, par, chi, ln_g, -1.0)
            return p, t, IONISING, _saha_c2(rho, t, p, z, par, chi, ln_g), exact
        e_hi, p_hi, _z = _gas_e_p(seg + 1, rho, t_end, par, chi, ln_g, -1.0)
        if eg < e_hi:
            f = (eg - e_lo) / (e_hi - e_lo)
            p = (1.0 - f) * p_lo + f * p_hi
            ph = seg + 2 if f < 0.5 else seg + 3
            return p, t_end, ph, 0.0, False
        seg += 1
        t_a = t_end
    return 0.0, t_a, IONISED, 0.0, False  # not reached


@njit
def _sphc_eval(rho, e, par, e_tab, de_tab, lnt_tab, dlnt_tab, chi, ln_g, p, cs, T, phase):
    """Array pass: rho (kg/m^3), e (J/kg) -> p (Pa), cs (m/s), T (K), phase (int8)."""
    rm = par[I_RM]
    c_floor2 = (0.01 * par[I_C0]) ** 2
    for i in range(rho.shape[0]):
        r = rho[i]
        ei = e[i]
        # k = 0: the state; k = 1..4 its neighbours in rho and e for the isentropic derivative
        # of this pressure surface, c^2 = dP/drho|_e + P/rho^2 dP/de, if _state has no exact
        # c^2 (one call site, so _state is inlined here once)
        h = 1e-6
        de = 1e-6 * max(abs(ei), 1e4)
        pi = ti = c2 = pp = pm = pe = pw = 0.0
        ph = SOLID
        exact = True
        for k in range(5):
            rk = r * (1.0 + h) if k == 1 else (r * (1.0 - h) if k == 2 else r)
            ek = ei + de if k == 3 else (ei - de if k == 4 else ei)
            pk, tk, phk, c2k, exk = _state(rk, ek, par, e_tab, de_tab, lnt_tab, dlnt_tab, chi,
                                           ln_g)
            if k == 0:
                pi, ti, ph, c2, exact = pk, tk, phk, c2k, exk
                if exact:
                    break
            elif k == 1:
                pp = pk
            elif k == 2:
                pm = pk
            elif k == 3:
                pe = pk
            else:
                pw = pk
        if not exact:
            c2 = (pp - pm) / (2.0 * h * r) + pi / (r * r) * (pe - pw) / (2.0 * de)
        floor2 = 5.0 / 3.0 * rm * ti
        if floor2 < c_floor2:
            floor2 = c_floor2
        if not (c2 > floor2):  # also catches NaN
            c2 = floor2
        p[i] = pi
        cs[i] = np.sqrt(c2)
        T[i] = ti
        phase[i] = ph


@njit_parallel
def _sphc_eval_parallel(rho, e, par, e_tab, de_tab, lnt_tab, dlnt_tab, chi, ln_g, p, cs, T,
                        phase, threads):
    """:func:`_sphc_eval` on ``threads`` threads. Thread k takes the chunks k, k + threads,
    ... of PARALLEL_CHUNK particles (gather form: a chunk writes only its own outputs), so
    a cluster of costly vapour states is shared out; each chunk runs the serial kernel, so
    the results are bit for bit those of the serial pass."""
    n = rho.shape[0]
    n_chunks = (n + PARALLEL_CHUNK - 1) // PARALLEL_CHUNK
    for k in prange(threads):
        for c in range(k, n_chunks, threads):
            lo = c * PARALLEL_CHUNK
            hi = min(lo + PARALLEL_CHUNK, n)
            _sphc_eval(rho[lo:hi], e[lo:hi], par, e_tab, de_tab, lnt_tab, dlnt_tab, chi, ln_g,
                       p[lo:hi], cs[lo:hi], T[lo:hi], phase[lo:hi])


@njit
def _sphc_energy(rho, T, par, e_tab, de_tab, lnt_tab, dlnt_tab, chi, ln_g, out):
    """Specific energy (J/kg) at (rho, T); at a plateau temperature the plateau start."""
    for i in range(rho.shape[0]):
        x = rho[i] / par[I_RHO0]
        xr = x if x > par[I_XB] else par[I_XB]
        es, ts = isentrope(xr, par[I_U0], par[I_DU], e_tab, de_tab, lnt_tab, dlnt_tab)
        tm = _melt_T(xr, par, ts)
        t = T[i]
        if t <= tm:
            out[i] = es + par[I_CV] * (t - ts)
            continue
        tv = _vap_T(x, par, tm)
        if t <= tv:
            out[i] = es + par[I_LF] + par[I_CV] * (t - ts)
            continue
        seg_v = _gas_seg_of(tv, par)
        eg_v = _gas_e_p(seg_v, rho[i], tv, par, chi, ln_g, -1.0)[0]
        e_v1 = es + par[I_LF] + par[I_CV] * (tv - ts)
        shift = par[I_WMIN] - (par[I_EG0] + eg_v - e_v1)
        if shift < 0.0:
            shift = 0.0
        seg = _gas_seg_of(t, par)
        out[i] = par[I_EG0] + shift + _gas_e_p(seg, rho[i], t, par, chi, ln_g, -1.0)[0]


# ------------------------------------------------------------------------------------------
# the plugin


class SPHCPhaseEOS(EquationOfState):
    """SPHC's six-regime Mie-Grueneisen equation of state (see module docstring)."""

    name = "sphc"
    description = ("SPHC Mie-Grueneisen (linear Us-up Hugoniot) with melt, vapour, "
                   "dissociation and Saha ionisation regimes")

    class Params(ModelParams):
        rho0: Density = Field(..., gt=0.0, description="reference density (zero pressure at T0)")
        c0: Velocity = Field(..., gt=0.0, description="Hugoniot intercept C0 of Us = C0 + S1 up")
        s1: Dimensionless = Field(..., gt=0.0, le=10.0, description="Hugoniot slope S1")
        gamma_gruen: Dimensionless = Field(..., ge=0.0, le=10.0,
                                           description="SPHC gamma_Gruen = Steinberg b")
        gamma1: Dimensionless = Field(..., ge=0.0, le=10.0,
                                      description="SPHC gamma_1 = gamma0 - b (density factor)")
        gamma0: Dimensionless | None = Field(
            None, gt=0.0, le=10.0,
            description="Gamma(rho0); if given it must equal gamma_gruen + gamma1")
        cv: SpecificHeat = Field(..., gt=0.0, description="heat capacity of solid and liquid")
        T0: Temperature = Field(298.15, gt=0.0, description="temperature of the E = 0 state")
        p_min: Pressure | None = Field(
            None, le=0.0, description="solid tension limit (SPHC: minus the yield strength); "
                                      "None = no limit besides the cold curve")
        p_min_liquid: Pressure = Field(0.0, le=0.0, description="liquid tension limit")
        T_melt: Temperature = Field(..., gt=0.0, description="melting (solidus) point at 1 bar")
        melt_curve: Literal["steinberg_guinan", "lindemann", "constant"] = Field(
            "steinberg_guinan", description="melt temperature law above the 1-bar density")
        melt_Tm0: Temperature | None = Field(None, gt=0.0, description="SG melt law Tm0")
        melt_a: Dimensionless | None = Field(None, ge=0.0, le=10.0, description="SG melt law a")
        melt_gamma: Dimensionless | None = Field(None, gt=0.0, le=10.0,
                                                 description="SG melt law gamma0")
        L_fusion: SpecificEnergy = Field(..., gt=0.0, description="latent heat of fusion")
        T_vap: Temperature = Field(..., gt=0.0, description="boiling point at 1 bar")
        L_vap: SpecificEnergy = Field(..., gt=0.0, description="latent heat of vaporisation")
        rho_boil: Density | None = Field(
            None, gt=0.0, description="1-bar boiling-liquid density (default: from the EOS)")
        atomic_mass: MolarMass = Field(..., gt=0.0, description="mean atomic mass")
        molecular: bool = Field(False, description="vapour forms molecules (else skip regime)")
        atoms_per_molecule: int = Field(2, ge=2, le=10)
        cv_molecular: SpecificHeat | None = Field(None, gt=0.0,
                                                  description="heat capacity of molecular vapour")
        T_diss: Temperature | None = Field(None, gt=0.0, description="dissociation temperature")
        E_diss: SpecificEnergy = Field(0.0, ge=0.0, description="dissociation energy")
        ionisation_energies: list[Energy] = Field(..., min_length=1,
                                                  description="successive ionisation energies")
        statistical_weights: list[float] | None = Field(
            None, description="ground-term statistical weights of stages 0..n (default 1)")
        z_max: int | None = Field(None, ge=1, description="Zbar when fully ionised "
                                                          "(default: all listed energies)")
        T_low: Temperature = Field(..., gt=0.0, description="onset of ionisation")
        T_high: Temperature = Field(..., gt=0.0, description="full ionisation (Zbar = z_max)")
        expansion_decay: Dimensionless = Field(0.3, ge=0.0, le=100.0,
                                               description="cold-curve decay alpha_c in expansion")
        gamma_rolloff: Dimensionless = Field(10.0, ge=0.0, le=1000.0,
                                             description="Grueneisen roll-off kappa in expansion")
        compression_cap: Dimensionless = Field(0.99, gt=0.5, lt=1.0,
                                               description="cap on rho/rho0 as a fraction of "
                                                           "the Hugoniot limit S1/(S1-1)")

        @field_validator("gamma0")
        @classmethod
        def _gamma_identity(cls, v, info):
            gg, g1 = info.data.get("gamma_gruen"), info.data.get("gamma1")
            if v is not None and gg is not None and g1 is not None:
                if abs(gg + g1 - v) > 1e-6 * max(1.0, abs(v)):
                    raise ValueError(
                        f"gamma_gruen + gamma1 = {gg + g1:.6g} must equal gamma0 = {v:.6g} "
                        "(Gamma(rho0) = gamma0; gamma_gruen = b, gamma1 = gamma0 - b)")
            return v

        @model_validator(mode="after")
        def _consistent(self):
            if self.melt_curve == "steinberg_guinan" and None in (
                    self.melt_Tm0, self.melt_a, self.melt_gamma):
                raise ValueError("melt_curve 'steinberg_guinan' needs melt_Tm0, melt_a and "
                                 "melt_gamma")
            if not self.T_melt < self.T_vap:
                raise ValueError(f"T_melt ({self.T_melt} K) must be below T_vap ({self.T_vap} K)")
            if not self.T_vap < self.T_low < self.T_high:
                raise ValueError("need T_vap < T_low < T_high "
                                 f"(got {self.T_vap}, {self.T_low}, {self.T_high} K)")
            if self.molecular:
                if self.T_diss is None or self.cv_molecular is None:
                    raise ValueError("a molecular vapour needs T_diss and cv_molecular")
                if not self.T_vap <= self.T_diss < self.T_low:
                    raise ValueError("need T_vap <= T_diss < T_low")
            n = len(self.ionisation_energies)
            if self.z_max is not None and self.z_max > n:
                raise ValueError(f"z_max = {self.z_max} needs at least that many "
                                 f"ionisation energies (got {n})")
            if self.statistical_weights is not None:
                zm = self.z_max or n
                if len(self.statistical_weights) < zm + 1 or min(self.statistical_weights) <= 0:
                    raise ValueError(f"statistical_weights needs {zm + 1} positive values "
                                     "(stages 0..z_max)")
            if self.p_min is not None and self.p_min > self.p_min_liquid:
                pass  # a stronger liquid than solid is odd but allowed
            return self

    def __init__(self, params=None, **kwargs):
        super().__init__(params, **kwargs)
        q = self.params
        self.ref = build_reference(q.rho0, q.c0, q.s1, q.gamma_gruen, q.gamma1,
                                   kappa=q.gamma_rolloff, alpha_c=q.expansion_decay,
                                   cap=q.compression_cap, T0=q.T0)
        zmax = q.z_max or len(q.ionisation_energies)
        self.chi = np.asarray(q.ionisation_energies[:zmax], dtype=np.float64)
        weights = q.statistical_weights or [1.0] * (zmax + 1)
        self.ln_g = np.log(np.asarray(weights[:zmax + 1], dtype=np.float64))
        self.par = self._pack(zmax)

    # -- construction -----------------------------------------------------------------------

    def _pack(self, zmax: int) -> np.ndarray:
        q, ref = self.params, self.ref
        par = np.zeros(N_PAR)
        par[I_RHO0], par[I_K0], par[I_S1] = q.rho0, ref.k0, q.s1
        par[I_GB], par[I_G1], par[I_KAPPA], par[I_ALPHA] = (q.gamma_gruen, q.gamma1,
                                                            q.gamma_rolloff, q.expansion_decay)
        par[I_XCAP], par[I_CV], par[I_T0], par[I_C0] = ref.x_cap, q.cv, q.T0, q.c0
        par[I_PMIN] = -_BIG if q.p_min is None else q.p_min
        par[I_PMINL] = q.p_min_liquid
        par[I_U0], par[I_DU] = ref.u0, ref.du
        par[I_TFLOOR] = 1.0
        m = q.atomic_mass
        par[I_RM] = R_GAS / m
        par[I_NKG] = N_A / m
        par[I_ZMAX] = zmax
        par[I_EIONMAX] = N_A / m * float(np.sum(self.chi))
        par[I_TLOW], par[I_THIGH] = q.T_low, q.T_high
        if q.molecular:
            par[I_MOL] = 1.0
            par[I_NUMOL] = 1.0 / q.atoms_per_molecule
            par[I_CVMOL] = q.cv_molecular
            par[I_TDISS], par[I_EDISS] = q.T_diss, q.E_diss
            par[I_EAT0] = (q.cv_molecular - 1.5 * par[I_RM]) * q.T_diss + q.E_diss
        par[I_LF], par[I_TB], par[I_LV] = q.L_fusion, q.T_vap, q.L_vap
        par[I_WMIN] = 0.01 * q.L_vap
        # melt curve anchor: the 1-bar solid density at T_melt
        par[I_TM1] = q.T_melt
        par[I_MELT] = {"constant": 0.0, "lindemann": 1.0, "steinberg_guinan": 2.0}[q.melt_curve]
        par[I_XM1] = 1.0  # provisional (constant melt point) while the anchor is found
        self.par = par
        x_m1 = self._isobar_x(q.T_melt)
        if x_m1 is None:
            raise ValueError("no 1-bar solid state at T_melt: check cv, gamma and c0")
        par[I_XM1] = x_m1
        par[I_TSM1] = float(self.ref.isentrope(x_m1)[1][0])
        if q.melt_curve == "steinberg_guinan":
            a, g = q.melt_a, q.melt_gamma
            t_sg = q.melt_Tm0 * math.exp(2 * a * (1 - 1 / x_m1)) * x_m1 ** (2 * (g - a - 1 / 3))
            par[I_SGTM0], par[I_SGA], par[I_SGG] = q.melt_Tm0, a, g
            par[I_SGSHIFT] = q.T_melt - t_sg
        # vaporisation anchor: the 1-bar boiling liquid
        if q.rho_boil is not None:
            x_b = q.rho_boil / q.rho0
        else:
            x_b = self._isobar_x(q.T_vap)
            if x_b is None:
                raise ValueError("no 1-bar liquid state at T_vap in this EOS; give rho_boil")
        par[I_XB] = x_b
        es_b, ts_b = (v[0] for v in self.ref.isentrope(x_b))
        # the gate's slope at its foot: the liquid end of the vaporisation plateau carries
        # the liquid's thermal pressure, which rises along the gate at Gamma rho cv dT_vap/drho;
        # that is set equal to c^2 of the boiling liquid (times GATE_STIFFNESS)
        ref = self.ref
        _p, c2_b = mg_pressure(x_b, x_b * q.rho0, es_b + q.cv * (q.T_vap - ts_b), q.rho0,
                               ref.k0, q.s1, q.gamma_gruen, q.gamma1, ref.kappa, ref.alpha_c,
                               ref.x_cap, ref.u0, ref.du, ref.e_tab, ref.de_tab)
        g_b = gamma_of(x_b, q.gamma_gruen, q.gamma1, ref.kappa)[0]
        par[I_VGATE] = GATE_STIFFNESS * (1.0 - x_b) * c2_b / (g_b * x_b * q.cv)
        e_liq_b = es_b + q.L_fusion + q.cv * (q.T_vap - ts_b)
        rho_b = x_b * q.rho0
        seg = _gas_seg_of(q.T_vap, par)
        eg_b = _gas_e_p(seg, rho_b, q.T_vap, par, self.chi, self.ln_g, -1.0)[0]
        par[I_EG0] = e_liq_b + q.L_vap - eg_b
        return par

    def _condensed_p(self, x: float, T: float) -> float:
        """Pressure of the condensed branch at (x, T); latent energy makes no pressure."""
        q, ref = self.params, self.ref
        es, ts = (v[0] for v in ref.isentrope(x))
        eps = es + q.cv * (T - ts)
        p, _ = mg_pressure(x, x * q.rho0, eps, q.rho0, ref.k0, q.s1, q.gamma_gruen, q.gamma1,
                           ref.kappa, ref.alpha_c, ref.x_cap, ref.u0, ref.du, ref.e_tab,
                           ref.de_tab)
        return p

    def _isobar_x(self, T: float, p: float = P_ATM) -> float | None:
        """Largest x <= 1.2 where the condensed branch at T has pressure p (bisection)."""
        from scipy.optimize import brentq

        grid = np.linspace(1.2, 0.2, 201)
        f = [self._condensed_p(x, T) - p for x in grid]
        for i in range(len(grid) - 1):
            if f[i] > 0.0 >= f[i + 1]:
                return float(brentq(lambda x: self._condensed_p(x, T) - p,
                                    grid[i + 1], grid[i], xtol=1e-14, rtol=1e-14))
        return None

    # -- the interface ----------------------------------------------------------------------

    def evaluate(self, rho, e, p, cs, T, phase):
        args = (np.ascontiguousarray(rho, dtype=np.float64),
                np.ascontiguousarray(e, dtype=np.float64), self.par, self.ref.e_tab,
                self.ref.de_tab, self.ref.lnt_tab, self.ref.dlnt_tab, self.chi, self.ln_g,
                p, cs, T, phase)
        threads = numba.get_num_threads() if args[0].shape[0] >= PARALLEL_MIN_PARTICLES else 1
        if threads > 1:
            _sphc_eval_parallel(*args, threads)
        else:
            _sphc_eval(*args)

    def energy_from_temperature(self, rho, T):
        rho_a, t_a = np.broadcast_arrays(np.asarray(rho, dtype=np.float64),
                                         np.asarray(T, dtype=np.float64))
        shape = rho_a.shape
        rho_f = np.ascontiguousarray(rho_a.ravel())
        t_f = np.ascontiguousarray(t_a.ravel())
        out = np.empty_like(rho_f)
        _sphc_energy(rho_f, t_f, self.par, self.ref.e_tab, self.ref.de_tab, self.ref.lnt_tab,
                     self.ref.dlnt_tab, self.chi, self.ln_g, out)
        return out.reshape(shape)

    @property
    def reference_density(self):
        return self.params.rho0

    # -- diagnostics (Python level; used by tests, validation scripts and docs) -------------

    def state(self, rho, e):
        """(p, cs, T, phase) arrays for arrays of rho, e (a convenience around evaluate)."""
        rho = np.atleast_1d(np.asarray(rho, dtype=np.float64))
        e = np.broadcast_to(np.asarray(e, dtype=np.float64), rho.shape).copy()
        rho = np.broadcast_to(rho, e.shape).copy()
        p, cs, T = np.empty_like(rho), np.empty_like(rho), np.empty_like(rho)
        ph = np.empty(rho.shape, dtype=np.int8)
        self.evaluate(rho, e, p, cs, T, ph)
        return p, cs, T, ph

    def melt_temperature(self, rho):
        """T_m(rho) (K) of the melt curve, arrays."""
        rho = np.atleast_1d(np.asarray(rho, dtype=np.float64))
        x = np.maximum(rho / self.params.rho0, self.par[I_XB])
        _, ts = self.ref.isentrope(x)
        return np.array([_melt_T(xi, self.par, ti) for xi, ti in zip(x, ts)])

    def vaporisation_temperature(self, rho):
        """T_vap(rho) (K); inf where compressed matter never vaporises (rho >= rho0)."""
        tm = self.melt_temperature(rho)
        x = np.atleast_1d(np.asarray(rho, dtype=np.float64)) / self.params.rho0
        out = np.array([_vap_T(xi, self.par, t) for xi, t in zip(x, tm)])
        return np.where(out >= _BIG, np.inf, out)

    def solid_entropy(self, rho, T):
        """Entropy of the condensed solid branch relative to the reference isentrope,
        S = cv ln(T / T_s(rho)) (J/(kg K)); the isentrope through (rho0, T0) has S = 0."""
        x = np.atleast_1d(np.asarray(rho, dtype=np.float64)) / self.params.rho0
        _, ts = self.ref.isentrope(np.maximum(x, self.par[I_XB]))
        return self.params.cv * np.log(np.asarray(T, dtype=np.float64) / ts)

    def plateaus(self, rho: float) -> list[tuple[str, float, float, float]]:
        """Energy plateaus at density rho: (boundary, T, E_start, E_end) in J/kg, in order.

        Boundaries: "melt", "vaporisation", then "dissociation", "ionisation onset",
        "full ionisation" where the vapour reaches them. At compressed densities
        (rho >= rho0) only "melt" exists.
        """
        par, q = self.par, self.params
        x = float(rho) / q.rho0
        xr = max(x, par[I_XB])
        es, ts = (v[0] for v in self.ref.isentrope(xr))
        tm = _melt_T(xr, par, ts)
        e_m1 = es + q.cv * (tm - ts)
        out = [("melt", tm, e_m1, e_m1 + q.L_fusion)]
        tv = _vap_T(x, par, tm)
        if tv >= _BIG:
            return out
        e_v1 = es + q.L_fusion + q.cv * (tv - ts)
        seg = _gas_seg_of(tv, par)
        eg_v = _gas_e_p(seg, rho, tv, par, self.chi, self.ln_g, -1.0)[0]
        shift = max(0.0, par[I_WMIN] - (par[I_EG0] + eg_v - e_v1))
        out.append(("vaporisation", tv, e_v1, par[I_EG0] + eg_v + shift))
        names = {0: "dissociation", 1: "ionisation onset", 2: "full ionisation"}
        while seg < 3:
            t_end = _seg_end(seg, par)
            lo = _gas_e_p(seg, rho, t_end, par, self.chi, self.ln_g, -1.0)[0]
            hi = _gas_e_p(seg + 1, rho, t_end, par, self.chi, self.ln_g, -1.0)[0]
            out.append((names[seg], t_end, par[I_EG0] + shift + lo, par[I_EG0] + shift + hi))
            seg += 1
        return out

    @property
    def one_bar_melt_density(self) -> float:
        """Density (kg/m^3) of the solid at 1 bar and T_melt (anchor of the melt curve)."""
        return float(self.par[I_XM1] * self.params.rho0)

    @property
    def one_bar_boiling_density(self) -> float:
        """Density (kg/m^3) of the liquid at 1 bar and T_vap (anchor of T_vap(rho))."""
        return float(self.par[I_XB] * self.params.rho0)
