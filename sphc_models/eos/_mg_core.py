"""Shared core of the Mie-Grueneisen equations of state (``mie_gruneisen`` and ``sphc``).

Everything here is SI (kg/m^3, Pa, J/kg, K). Notation: ``x = rho/rho0``,
``eta = 1 - rho0/rho = 1 - 1/x`` (compression), ``K0 = rho0 C0^2``.

Reference curve (what the thermal term is measured from)
--------------------------------------------------------
* Compression (x >= 1): the linear Us-up Hugoniot centred at (rho0, E = 0, P = 0),
  ``P_h = K0 eta / (1 - S1 eta)^2`` and ``E_h = P_h eta / (2 rho0)`` (Rankine-Hugoniot energy
  with E0 = 0), reference/materials.md section 2. It is singular at eta = 1/S1; beyond
  ``x_cap = cap * S1/(S1 - 1)`` (cap = 0.99 as in Spheral's GruneisenEquationOfState) the
  reference continues as a straight line in x with the slope at the cap, so pressure stays
  finite, monotone and positive however far a run over-compresses a particle.
* Expansion (x < 1): a cold curve with the same slope K0 at rho0 whose tension dies away,
  ``P_c = K0 eta / (1 - S1 eta)^2 * exp(-alpha_c eta^2)``, and the energy along the isentrope
  through (rho0, T0), ``E_s = int P_s / rho^2 drho``. The Hugoniot formula alone would give a
  logarithmically infinite cohesive energy; the decay makes it finite
  (``E_coh = E_s(rho -> 0)``, 7.3 MJ/kg for aluminium with alpha_c = 0.3) and keeps an
  expanded state from exerting tension it cannot have. [A]

Grueneisen parameter
--------------------
``Gamma(rho) = b + (gamma0 - b) rho0/rho`` (Steinberg; SPHC Eq. (5) with
gamma_Gruen = b and gamma_1 = gamma0 - b, reference finding 1), so Gamma(rho0) = gamma0. Below
rho0 it rolls off smoothly (C1 at rho0) to the monatomic-gas value 2/3:
``Gamma = 2/3 + (b + (gamma0 - b)/x - 2/3) exp(-kappa eta^2)``. Without the roll-off
Gamma*rho tends to (gamma0 - b) rho0 as rho -> 0 and a hot expanded liquid would carry GPa of
thermal pressure at vapour densities. [A]

Temperature
-----------
``E = E_s(rho) + Lambda + cv (T - T_s(rho))`` with ``T_s = T0 exp(int Gamma dln rho)`` the
isentrope through (rho0, T0) and Lambda the latent energy locked in the phase (0 for the
solid). With a constant cv this is the thermodynamically consistent Mie-Grueneisen solid
(F = F_s(V) + cv T (1 - ln(T/T_s(V)))); it gives the Walsh-Christian Hugoniot temperature.
The isentrope is tabulated once on a uniform grid in ln x and read back with cubic Hermite
interpolation using its exact derivatives, so the tables add no visible noise to c^2.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sphc_core.jit import njit, njit_inline

#: monatomic ideal-gas Grueneisen parameter, the low-density limit of Gamma
GAMMA_GAS = 2.0 / 3.0
#: smallest x = rho/rho0 tabulated (states below use the table's end values / slopes)
X_MIN = 1e-12
#: grid points of the isentrope table
N_TABLE = 6001


# ------------------------------------------------------------------------------------------
# scalar kernels (numba)


@njit
def gamma_of(x, g_b, g_1, kappa):
    """Gamma(x) and dGamma/dx (x = rho/rho0)."""
    g_st = g_b + g_1 / x
    dg_st = -g_1 / (x * x)
    if x >= 1.0:
        return g_st, dg_st
    eta = 1.0 - 1.0 / x
    w = np.exp(-kappa * eta * eta)
    # d eta/dx = 1/x^2
    dw = w * (-2.0 * kappa * eta) / (x * x)
    g = GAMMA_GAS + (g_st - GAMMA_GAS) * w
    dg = dg_st * w + (g_st - GAMMA_GAS) * dw
    return g, dg


@njit
def hugoniot_p(x, k0, s1):
    """P_h(x) and dP_h/dx on the linear Us-up Hugoniot (no cap): Eq. in materials.md s.2."""
    eta = 1.0 - 1.0 / x
    d = 1.0 - s1 * eta
    p = k0 * eta / (d * d)
    dp_deta = k0 * (1.0 + s1 * eta) / (d * d * d)
    return p, dp_deta / (x * x)


@njit
def reference(x, rho0, k0, s1, alpha_c, x_cap, u0, du, e_tab, de_tab):
    """Reference curve used by the pressure: (P_r, dP_r/drho, E_r, dE_r/drho).

    x >= 1: Hugoniot (capped at x_cap, then linear); x < 1: decaying cold curve and the
    isentrope energy read from the table.
    """
    e_s = hermite(np.log(x), u0, du, e_tab, de_tab)[0] if x < 1.0 else 0.0
    return reference_es(x, rho0, k0, s1, alpha_c, x_cap, e_s)


@njit
def reference_es(x, rho0, k0, s1, alpha_c, x_cap, e_s):
    """:func:`reference` with the isentrope energy E_s(x) given (only used for x < 1), so a
    caller that has it already (from :func:`isentrope`) skips the table and the log."""
    if x >= 1.0:
        if x <= x_cap:
            p, dp_dx = hugoniot_p(x, k0, s1)
            eta = 1.0 - 1.0 / x
            e = 0.5 * p * eta / rho0
            # dE_h/dx = (dP/dx eta + P/x^2) / (2 rho0)
            de_dx = 0.5 * (dp_dx * eta + p / (x * x)) / rho0
            return p, dp_dx / rho0, e, de_dx / rho0
        pc, kc = hugoniot_p(x_cap, k0, s1)
        etac = 1.0 - 1.0 / x_cap
        ec = 0.5 * pc * etac / rho0
        p = pc + kc * (x - x_cap)
        # continue the energy as if along an isentrope, dE = P drho/rho^2
        e = ec + ((pc - kc * x_cap) * (1.0 / x_cap - 1.0 / x) + kc * np.log(x / x_cap)) / rho0
        return p, kc / rho0, e, p / (rho0 * rho0 * x * x)
    eta = 1.0 - 1.0 / x
    d = 1.0 - s1 * eta
    decay = np.exp(-alpha_c * eta * eta)
    ph = k0 * eta / (d * d)
    dph_deta = k0 * (1.0 + s1 * eta) / (d * d * d)
    p = ph * decay
    dp_deta = (dph_deta - 2.0 * alpha_c * eta * ph) * decay
    return p, dp_deta / (x * x) / rho0, e_s, p / (rho0 * rho0 * x * x)


@njit_inline
def _hermite_cell(u, u0, du, n):
    """Where u lies on the uniform grid u0 + i du of n nodes: (0, 0, d) below the first
    node, (1, n - 1, d) above the last (d = u minus that node), (2, k, 0) on node k, or
    (3, i, t) inside cell i at t in (0, 1)."""
    s = (u - u0) / du
    if s <= 0.0:
        return 0, 0, u - u0
    if s >= n - 1:
        return 1, n - 1, u - (u0 + (n - 1) * du)
    nearest = np.floor(s + 0.5)
    if abs(s - nearest) < 1e-9:
        # on a node (e.g. the reference state x = 1): its exact value, so that
        # P(rho0, E0) = 0 holds to the last bit instead of to round-off in s
        return 2, int(nearest), 0.0
    i = int(s)
    if i > n - 2:
        i = n - 2
    return 3, i, s - i


@njit_inline
def _hermite_value(i, t, du, f, df):
    t2 = t * t
    t3 = t2 * t
    return ((2.0 * t3 - 3.0 * t2 + 1.0) * f[i] + ((t3 - 2.0 * t2 + t) * du) * df[i]
            + (-2.0 * t3 + 3.0 * t2) * f[i + 1] + ((t3 - t2) * du) * df[i + 1])


@njit
def hermite(u, u0, du, f, df):
    """Cubic Hermite interpolation on a uniform grid; linear extrapolation outside.

    f, df: values and derivatives d f/du at nodes u0 + i du. Returns (f(u), df/du(u)).
    """
    case, i, t = _hermite_cell(u, u0, du, f.shape[0])
    if case <= 1:
        return f[i] + df[i] * t, df[i]
    if case == 2:
        return f[i], df[i]
    t2 = t * t
    d00 = (6.0 * t2 - 6.0 * t) / du
    d10 = 3.0 * t2 - 4.0 * t + 1.0
    d01 = (-6.0 * t2 + 6.0 * t) / du
    d11 = 3.0 * t2 - 2.0 * t
    dval = d00 * f[i] + d10 * df[i] + d01 * f[i + 1] + d11 * df[i + 1]
    return _hermite_value(i, t, du, f, df), dval


@njit_inline
def hermite2(u, u0, du, f, df, g, dg):
    """Values of two tables on the same grid at the same u: (f(u), g(u)), each as
    :func:`hermite` gives it, with the cell found once."""
    case, i, t = _hermite_cell(u, u0, du, f.shape[0])
    if case <= 1:
        return f[i] + df[i] * t, g[i] + dg[i] * t
    if case == 2:
        return f[i], g[i]
    return _hermite_value(i, t, du, f, df), _hermite_value(i, t, du, g, dg)


@njit_inline
def isentrope(x, u0, du, e_tab, de_tab, lnt_tab, dlnt_tab):
    """Energy E_s (J/kg) and temperature T_s (K) on the isentrope through (rho0, T0)."""
    e, lnt = hermite2(np.log(x), u0, du, e_tab, de_tab, lnt_tab, dlnt_tab)
    return e, np.exp(lnt)


@njit
def mg_pressure(x, rho, eps, rho0, k0, s1, g_b, g_1, kappa, alpha_c, x_cap, u0, du,
                e_tab, de_tab):
    """Mie-Grueneisen pressure and its isentropic sound speed squared (uncut).

    eps: specific energy that makes thermal pressure (E minus locked latent energy).
    P = P_r + Gamma rho (eps - E_r); Eq. (5), Evans et al., with the finding-1 mapping.
    c^2 = dP/drho|_eps + P/rho^2 dP/deps|_rho.
    """
    e_s = hermite(np.log(x), u0, du, e_tab, de_tab)[0] if x < 1.0 else 0.0
    return mg_pressure_es(x, rho, eps, e_s, rho0, k0, s1, g_b, g_1, kappa, alpha_c, x_cap)


@njit
def mg_pressure_es(x, rho, eps, e_s, rho0, k0, s1, g_b, g_1, kappa, alpha_c, x_cap):
    """:func:`mg_pressure` with the isentrope energy E_s(x) given (see :func:`reference_es`)."""
    pr, dpr, er, der = reference_es(x, rho0, k0, s1, alpha_c, x_cap, e_s)
    g, dg_dx = gamma_of(x, g_b, g_1, kappa)
    grho = g * rho
    dgrho = g + x * dg_dx  # d(Gamma rho)/drho = Gamma + rho dGamma/drho
    p = pr + grho * (eps - er)
    dp_drho = dpr + dgrho * (eps - er) - grho * der
    c2 = dp_drho + p / (rho * rho) * grho
    return p, c2


# ------------------------------------------------------------------------------------------
# tables (numpy, built once per EOS instance)

# 5-point Gauss-Legendre on [0, 1]
_GL_X, _GL_W = np.polynomial.legendre.leggauss(5)
_GL_X = 0.5 * (_GL_X + 1.0)
_GL_W = 0.5 * _GL_W


def _gamma_np(x, g_b, g_1, kappa):
    x = np.asarray(x, dtype=float)
    g_st = g_b + g_1 / x
    eta = 1.0 - 1.0 / x
    w = np.where(x >= 1.0, 1.0, np.exp(-kappa * eta * eta))
    return np.where(x >= 1.0, g_st, GAMMA_GAS + (g_st - GAMMA_GAS) * w)


def _p_cold_np(x, k0, s1, alpha_c):
    eta = 1.0 - 1.0 / x
    return k0 * eta / (1.0 - s1 * eta) ** 2 * np.exp(-alpha_c * eta * eta)


def _p_h_np(x, k0, s1):
    eta = 1.0 - 1.0 / x
    return k0 * eta / (1.0 - s1 * eta) ** 2


@dataclass(frozen=True)
class Reference:
    """Scalars and isentrope tables shared by the Mie-Grueneisen kernels (SI)."""

    rho0: float
    c0: float
    s1: float
    g_b: float
    g_1: float
    kappa: float
    alpha_c: float
    x_cap: float
    T0: float
    u0: float
    du: float
    e_tab: np.ndarray
    de_tab: np.ndarray
    lnt_tab: np.ndarray
    dlnt_tab: np.ndarray

    @property
    def k0(self) -> float:
        return self.rho0 * self.c0 * self.c0

    def isentrope(self, x):
        """(E_s, T_s) at x = rho/rho0 (arrays)."""
        x = np.atleast_1d(np.asarray(x, dtype=float))
        out_e = np.empty_like(x)
        out_t = np.empty_like(x)
        for i, xi in enumerate(x):
            out_e[i], out_t[i] = isentrope(xi, self.u0, self.du, self.e_tab, self.de_tab,
                                           self.lnt_tab, self.dlnt_tab)
        return out_e, out_t

    def gamma(self, x):
        return _gamma_np(x, self.g_b, self.g_1, self.kappa)

    @property
    def cohesive_energy(self) -> float:
        """E_s(rho -> 0): the binding energy of the expanded cold curve (J/kg)."""
        return float(self.e_tab[0])


def build_reference(rho0, c0, s1, g_b, g_1, *, kappa=10.0, alpha_c=0.3, cap=0.99,
                    T0=298.15, n=N_TABLE) -> Reference:
    """Tabulate the isentrope through (rho0, T0) from x = 1e-12 to the compression cap.

    The cap is ``cap * S1/(S1 - 1)`` or, if lower, where the isentrope's stiffness
    dP_s/dln x has fallen to half its largest value. The Hugoniot-referenced isentrope
    P_s = P_h + Gamma rho (E_s - E_h) turns over as Gamma x eta / 2 nears 1, because the
    thermal offset from the Hugoniot then outgrows the Hugoniot pressure. For aluminium
    the stiffness peaks at x = 2.34, is halved at 2.67 (about the 40 km/s Hugoniot
    state) and P_s falls beyond 2.75. A falling P_s is a negative bulk modulus: a
    particle pair squeezed there by kernel overlap attracts and collapses."""
    x_cap = cap * s1 / (s1 - 1.0) if s1 > 1.0 else 50.0
    x_cap = min(x_cap, 50.0)
    ref = _tabulate(rho0, c0, s1, g_b, g_1, kappa, alpha_c, x_cap, T0, n)
    x = np.exp(ref.u0 + ref.du * np.arange(n))
    up = x >= 1.0
    stiff = np.gradient(ref.de_tab[up] * rho0 * x[up], np.log(x[up]))
    k_max = int(np.argmax(stiff))
    soft = np.flatnonzero(stiff[k_max:] < 0.5 * stiff[k_max])
    if soft.size:
        ref = _tabulate(rho0, c0, s1, g_b, g_1, kappa, alpha_c, float(x[up][k_max + soft[0]]),
                        T0, n)
    return ref


def _tabulate(rho0, c0, s1, g_b, g_1, kappa, alpha_c, x_cap, T0, n) -> Reference:
    k0 = rho0 * c0 * c0
    u_lo, u_hi = np.log(X_MIN), np.log(x_cap)
    du = (u_hi - u_lo) / (n - 1)
    # u = 0 (x = 1, the reference state) is node i0 exactly, so T(rho0, E0) = T0 exactly
    i0 = int(round(-u_lo / du))
    u = (np.arange(n) - i0) * du
    u0 = float(u[0])
    x = np.exp(u)
    gam = _gamma_np(x, g_b, g_1, kappa)
    # ln T_s: integral of Gamma d(ln x), Gauss per interval, cumulative from the node at x = 1
    a, b = u[:-1], u[1:]
    q_nodes = a[:, None] + (b - a)[:, None] * _GL_X[None, :]
    q_x = np.exp(q_nodes)
    q_w = (b - a)[:, None] * _GL_W[None, :]
    inc_lnt = (_gamma_np(q_x, g_b, g_1, kappa) * q_w).sum(axis=1)
    lnt = np.empty(n)
    lnt[i0] = 0.0
    lnt[i0 + 1:] = np.cumsum(inc_lnt[i0:])
    lnt[:i0] = -np.cumsum(inc_lnt[:i0][::-1])[::-1]
    # expansion: dE_s/du = P_c/(rho0 x); cumulative from x = 1 downwards
    e = np.empty(n)
    e[i0] = 0.0
    inc_e_lo = (_p_cold_np(q_x[:i0], k0, s1, alpha_c) / (rho0 * q_x[:i0]) * q_w[:i0]).sum(axis=1)
    e[:i0] = -np.cumsum(inc_e_lo[::-1])[::-1]
    # compression: E_s' - Gamma E_s = P_h/(rho0 x) - Gamma E_h ; integrating factor 1/theta
    theta_nodes = np.exp(lnt)
    # ln theta at quadrature points: interpolate the cumulative integral within each interval
    qa = q_nodes[i0:]
    # exact ln theta at each Gauss point: lnt[a] + int_a^q Gamma du (second-level Gauss)
    sub = (qa - a[i0:, None])[:, :, None] * _GL_X[None, None, :]
    sub_x = np.exp(a[i0:, None, None] + sub)
    lnth_q = lnt[i0:-1, None] + ((qa - a[i0:, None])[:, :, None] * _GL_W[None, None, :]
                                 * _gamma_np(sub_x, g_b, g_1, kappa)).sum(axis=2)
    xq = np.exp(qa)
    ph = _p_h_np(xq, k0, s1)
    eh = 0.5 * ph * (1.0 - 1.0 / xq) / rho0
    integrand = (ph / (rho0 * xq) - _gamma_np(xq, g_b, g_1, kappa) * eh) * np.exp(-lnth_q)
    inc = (integrand * q_w[i0:]).sum(axis=1)
    e[i0 + 1:] = theta_nodes[i0 + 1:] * np.cumsum(inc)
    # derivatives at nodes (exact): dE_s/du = P_s/(rho0 x), dlnT_s/du = Gamma
    p_s = np.where(x < 1.0, _p_cold_np(x, k0, s1, alpha_c),
                   _p_h_np(np.maximum(x, 1.0), k0, s1)
                   + gam * rho0 * x * (e - 0.5 * _p_h_np(np.maximum(x, 1.0), k0, s1)
                                       * (1.0 - 1.0 / np.maximum(x, 1.0)) / rho0))
    de = p_s / (rho0 * x)
    return Reference(rho0=float(rho0), c0=float(c0), s1=float(s1), g_b=float(g_b),
                     g_1=float(g_1), kappa=float(kappa), alpha_c=float(alpha_c),
                     x_cap=float(x_cap), T0=float(T0), u0=u0, du=float(du),
                     e_tab=e, de_tab=de, lnt_tab=lnt + np.log(T0), dlnt_tab=gam)
