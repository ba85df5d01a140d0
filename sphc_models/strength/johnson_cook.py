"""Johnson-Cook flow stress with Johnson-Cook damage.

Flow stress (Johnson & Cook 1983, 7th Int. Symp. Ballistics)::

    Y = (A + B eps_p^n) (1 + C ln eps_rate*) (1 - T*^m),
    eps_rate* = max(eps_rate / epsdot0, 1),  T* = (T - Troom) / (Tm - Troom) in [0, 1]

(the rate term is not allowed to soften below the reference rate). eps_rate is the
equivalent *plastic* strain rate, as Johnson & Cook define it (``rate_measure =
"plastic"``): the solid stage's return solves sigma_trial - 3 G d eps_p =
Y(eps_p + d eps_p, d eps_p / dt, T) per step, so elastic loading has no rate hardening
(docs/solid.md). Damage (Johnson & Cook 1985, Eng. Fract. Mech. 21)::

    eps_f = [D1 + D2 exp(D3 sigma*)] (1 + D4 ln eps_rate*) (1 + D5 T*),  eps_f >= eps_f_min

with triaxiality sigma* = -p / sigma_eq and the same plastic rate in eps_rate*;
D = sum d eps_p / eps_f, fractured at D >= 1.
The floor eps_f_min is reference/materials.md finding 6: the 6061-T6 set gives a negative
failure strain for sigma* > 1.35, so spall would otherwise mean instant failure.

Parameter sets (reference/materials.md section 4): 2024-T351 A 265 MPa, B 426 MPa, n 0.34,
C 0.015, m 1.0, Tm 775 K, D1..D5 = 0.13, 0.13, -1.5, 0.011, 0 [L: Johnson & Cook 1983/1985];
6061-T6 A 324 MPa, B 114 MPa, n 0.42, C 0.002, m 1.34, Tm 925 K [L: Lesuer, Kay & LeBlanc
2001], D1..D5 = -0.77, 1.45, -0.47, 0, 1.6 [R: Uintah JCDamage6061T6Al.xml]. OFHC copper
(Taylor-bar validation): A 90 MPa, B 292 MPa, n 0.31, C 0.025, m 1.09, Tm 1356 K
[L: Johnson & Cook 1983].
"""

from __future__ import annotations

import math

import numpy as np
from pydantic import Field

from sphc_core.interfaces import StrengthModel
from sphc_core.jit import njit
from sphc_core.units import Dimensionless, Pressure, StrainRate, Temperature

from ._common import StrengthParams, opt, rate_factor

# coefficient layout
_G, _A, _B, _N, _C, _M, _TM, _TR, _E0, _D1, _D2, _D3, _D4, _D5, _EMIN, _DAMAGE = range(16)


@njit
def _homologous(T, c):
    ts = (T - c[_TR]) / (c[_TM] - c[_TR])
    if ts < 0.0:
        return 0.0
    return ts


@njit
def _shear(rho, T, p, c):
    if _homologous(T, c) >= 1.0:
        return 0.0
    return c[_G]


@njit
def _flow(eps_p, eps_rate, T, p, rho, c):
    ts = _homologous(T, c)
    if ts >= 1.0:
        return 0.0
    work = c[_A] + (c[_B] * eps_p ** c[_N] if eps_p > 0.0 else 0.0)
    soft = 1.0 - ts ** c[_M] if ts > 0.0 else 1.0
    return work * rate_factor(eps_rate, c[_E0], c[_C]) * soft


@njit
def _failure(triax, eps_rate, T, c):
    if c[_DAMAGE] == 0.0:
        return math.inf
    r = eps_rate / c[_E0]
    lr = math.log(r) if r > 1.0 else 0.0
    ts = _homologous(T, c)
    if ts > 1.0:
        ts = 1.0
    ef = (c[_D1] + c[_D2] * math.exp(c[_D3] * triax)) * (1.0 + c[_D4] * lr) * (1.0 + c[_D5] * ts)
    return max(ef, c[_EMIN])


class JohnsonCook(StrengthModel):
    """Johnson-Cook flow stress and (optional) Johnson-Cook damage; see the module text."""

    name = "johnson_cook"
    description = "Johnson-Cook flow stress with Johnson-Cook damage (failure-strain floor)"
    #: Johnson & Cook (1983, 1985): the rate terms take the plastic strain rate
    rate_measure = "plastic"

    class Params(StrengthParams):
        G: Pressure = Field(..., gt=0.0, alias="shear_modulus", description="shear modulus")
        A: Pressure = Field(..., ge=0.0, description="yield stress")
        B: Pressure = Field(0.0, ge=0.0, description="hardening modulus")
        n: Dimensionless = Field(1.0, gt=0.0, description="hardening exponent")
        C: Dimensionless = Field(0.0, ge=0.0, description="strain-rate coefficient")
        m: Dimensionless = Field(1.0, gt=0.0, description="thermal-softening exponent")
        Tm: Temperature = Field(..., gt=0.0, description="melting temperature of the fit")
        Troom: Temperature = Field(294.0, gt=0.0, description="room (reference) temperature")
        epsdot0: StrainRate = Field(1.0, gt=0.0, description="reference strain rate")
        D1: Dimensionless | None = Field(None, description="damage constant (none: no damage)")
        D2: Dimensionless = Field(0.0)
        D3: Dimensionless = Field(0.0)
        D4: Dimensionless = Field(0.0)
        D5: Dimensionless = Field(0.0)
        eps_f_min: Dimensionless = Field(
            0.01, ge=0.0, description="failure-strain floor (materials.md finding 6) [A]")
        fracture_stress: Pressure | None = Field(
            None, gt=0.0, description="tensile principal stress that fractures outright")

    def functions(self):
        return _shear, _flow, _failure

    def coefficients(self) -> np.ndarray:
        q = self.params
        damage = q.D1 is not None
        if not q.Tm > q.Troom:
            raise ValueError("Johnson-Cook: Tm must exceed Troom")
        return np.array([q.G, q.A, q.B, q.n, q.C, q.m, q.Tm, q.Troom, q.epsdot0,
                         q.D1 or 0.0, q.D2, q.D3, q.D4, q.D5, q.eps_f_min, float(damage)],
                        dtype=np.float64)

    def fracture_stress(self) -> float:
        return opt(self.params.fracture_stress)
