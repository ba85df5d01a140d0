"""Artificial viscosity."""

from __future__ import annotations

from typing import Literal

import numpy as np
from pydantic import Field

from sphc_core.interfaces import ArtificialViscosity, ModelParams
from sphc_core.jit import njit


@njit
def monaghan_pi(vr, r2, h, rho_bar, c_bar, coeffs):
    """Monaghan (1992) viscosity, Eq. (4.2): Pi_ij = (-alpha c mu + beta mu^2) / rho_bar for
    approaching pairs (v_ij . r_ij < 0), mu = h v_ij.r_ij / (r^2 + eta^2 h^2).

    Returns (Pi_ij in Pa/(kg/m^3)^2 units of P/rho^2, |mu| in m/s)."""
    if vr >= 0.0:
        return 0.0, 0.0
    alpha = coeffs[0]
    beta = coeffs[1]
    eta2 = coeffs[2]
    mu = h * vr / (r2 + eta2 * h * h)
    return (-alpha * c_bar * mu + beta * mu * mu) / rho_bar, -mu


class MonaghanViscosity(ArtificialViscosity):
    """Monaghan's artificial viscosity with linear (alpha) and quadratic (beta) terms."""

    name = "monaghan"
    description = "Monaghan (1992) artificial viscosity, linear + quadratic terms"

    class Params(ModelParams):
        alpha: float = Field(1.0, ge=0.0, le=10.0, description="linear coefficient")
        beta: float = Field(2.0, ge=0.0, le=20.0, description="quadratic coefficient")
        eta: float = Field(0.1, gt=0.0, le=1.0, description="singularity guard, in units of h")
        switch: Literal["none", "balsara"] = Field(
            "none", description="'balsara': scale Pi_ij by the Balsara (1995) shear limiter "
            "|div v| / (|div v| + |curl v| + 1e-4 c/h), which keeps the viscosity in "
            "compression and removes it from isochoric (shearing, plastic) flow; needs "
            "solid.formulation tensor")

    def pair_function(self):
        return monaghan_pi

    def coefficients(self) -> np.ndarray:
        p = self.params
        return np.array([p.alpha, p.beta, p.eta**2], dtype=np.float64)

    @property
    def uses_particle_factor(self) -> bool:
        return self.params.switch != "none"

    def particle_factor(self, div_v, curl_v, cs, h):
        if self.params.switch == "none":
            return None
        a = np.abs(div_v)
        return a / (a + curl_v + 1e-4 * cs / h)

    def signal_speed(self, cs, mu_max):
        # Monaghan (1992) time-step form: c + 1.2 (alpha c + beta max mu)
        p = self.params
        return cs + 1.2 * (p.alpha * cs + p.beta * mu_max)
