"""The small interfaces every model implements.

A model is a class with a class-level ``name`` and ``description``, a pydantic ``Params``
model of its parameters (SI, bounded), and a constructor taking a validated ``Params``.
Models work on whole arrays; the hot pair loop receives numba-compiled functions from the
kernel and the viscosity, so the plugin seam costs nothing per pair.

Array conventions: ``N`` particles, ``dim`` spatial dimensions, float64 SI throughout.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from enum import IntEnum
from typing import Any, ClassVar

import numpy as np
from pydantic import BaseModel, ConfigDict


class Phase(IntEnum):
    """The six SPHC phase regimes (SPEC section 3). Ideal gases report ATOMIC_VAPOUR."""

    SOLID = 0
    LIQUID = 1
    MOLECULAR_VAPOUR = 2
    ATOMIC_VAPOUR = 3
    IONISING = 4
    IONISED = 5


class ModelParams(BaseModel):
    """Base of every plugin's parameter model: frozen, unknown keys rejected."""

    model_config = ConfigDict(extra="forbid", frozen=True)


class Model(ABC):
    """What all plugins share."""

    name: ClassVar[str]
    description: ClassVar[str] = ""
    url: ClassVar[str] = ""
    Params: ClassVar[type[ModelParams]] = ModelParams

    def __init__(self, params: ModelParams | None = None, **kwargs: Any):
        if params is None:
            params = self.Params(**kwargs)
        elif kwargs:
            raise TypeError("give either a Params instance or keyword parameters, not both")
        if not isinstance(params, self.Params):
            params = self.Params.model_validate(params)
        self.params = params

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.params!r})"


class Kernel(Model):
    """A smoothing kernel W(r, h) with compact support ``support * h``.

    ``functions()`` returns two numba njit functions ``w(r, h, dim)`` and
    ``dwdr(r, h, dim)`` (float64 scalars, ``dim`` in 1..3): W in 1/m^dim and dW/dr.
    """

    support: ClassVar[float] = 2.0

    @abstractmethod
    def functions(self) -> tuple[Any, Any]: ...


class ArtificialViscosity(Model):
    """Artificial viscosity Pi_ij, added to P_i/rho_i^2 + P_j/rho_j^2 in the pair loop.

    ``pair_function()`` returns an njit function
    ``pi(vr, r2, h, rho_bar, c_bar, coeffs) -> (Pi_ij, mu_ij)`` where ``vr = v_ij . r_ij``,
    ``r2 = |r_ij|^2``, ``h`` the pair smoothing length, ``rho_bar`` and ``c_bar`` pair means
    and ``coeffs`` the float64 array from ``coefficients()``. Pi_ij is in m^2/s^2 per
    (kg/m^3) i.e. the same units as P/rho^2; mu_ij (m/s) feeds the time-step limit
    ``dt <= cfl * h / (c + signal_factor * mu_max)``.
    """

    @abstractmethod
    def pair_function(self) -> Any: ...

    @abstractmethod
    def coefficients(self) -> np.ndarray: ...

    def signal_speed(self, cs: np.ndarray, mu_max: np.ndarray) -> np.ndarray:
        """Signal speed per particle for the CFL condition (m/s)."""
        return cs + mu_max

    #: True when ``particle_factor`` returns factors (the run must have a velocity gradient)
    uses_particle_factor: ClassVar[bool] = False

    def particle_factor(self, div_v: np.ndarray, curl_v: np.ndarray, cs: np.ndarray,
                        h: np.ndarray) -> np.ndarray | None:
        """Per-particle factor f_i in [0, 1] on Pi_ij, the pair using (f_i + f_j) / 2, from
        the velocity divergence and the magnitude of the curl (1/s), an array pass once per
        evaluation; None: no factor. Applied by the stress-tensor formulation, which has
        the velocity gradient."""
        return None


class EquationOfState(Model):
    """p, sound speed, temperature and phase from density and specific internal energy.

    Everything is an array pass over one material's particles, written into ``out``
    arrays (slices of the particle state, so no copies).
    """

    @abstractmethod
    def evaluate(
        self,
        rho: np.ndarray,
        e: np.ndarray,
        p: np.ndarray,
        cs: np.ndarray,
        T: np.ndarray,
        phase: np.ndarray,
    ) -> None:
        """rho (kg/m^3), e (J/kg) -> p (Pa), cs (m/s), T (K), phase (int8, see Phase)."""

    @abstractmethod
    def energy_from_temperature(self, rho: np.ndarray, T: np.ndarray) -> np.ndarray:
        """Specific internal energy (J/kg) at density rho and temperature T."""

    def energy_from_pressure(self, rho: np.ndarray, p: np.ndarray) -> np.ndarray:
        """Specific internal energy giving pressure p at density rho (for gas set-ups)."""
        raise NotImplementedError(f"EOS {self.name!r} cannot set energy from pressure")

    @property
    def reference_density(self) -> float | None:
        """Density at which a body starts at zero pressure (solids), or None (gases)."""
        return None

    @property
    def reference_energy(self) -> float:
        """Specific energy (J/kg) of the zero-pressure reference state at
        ``reference_density``: a solid with no thermal state given starts here, so its
        pressure is exactly zero (quiet start)."""
        return 0.0


class StrengthModel(Model):
    """Shear modulus, flow stress and failure strain of a solid (deviatoric stress update).

    A strength model supplies three numba ``njit`` scalar functions (``functions()``) and
    a float64 coefficient array (``coefficients()``); the solid stage calls them inside its
    compiled loops over particles or stress points, so the plugin seam costs nothing per
    point (as for kernels and viscosity). Signatures, all float64 SI:

    * ``shear(rho, T, p, c) -> G`` (Pa)
    * ``flow(eps_p, eps_rate, T, p, rho, c) -> Y`` (Pa), the von Mises flow stress at
      equivalent plastic strain ``eps_p``, equivalent strain rate ``eps_rate`` (1/s),
      temperature ``T`` (K), pressure ``p`` (Pa) and density ``rho`` (kg/m^3)
    * ``failure(triax, eps_rate, T, c) -> eps_f``, the plastic strain to failure at stress
      triaxiality ``triax = -p / sigma_eq``; damage grows as ``dD = d eps_p / eps_f`` and
      the material is fractured at ``D >= 1``. ``inf`` means no strain-driven failure.

    ``rate_measure`` says which equivalent strain rate ``flow`` and ``failure`` take as
    ``eps_rate``:

    * ``"total"`` (default): the total rate sqrt(2/3 D':D') of the SPH velocity gradient;
      the radial return is explicit, Y = flow(eps_p, eps_rate, ...) at the start of the
      step's plastic increment.
    * ``"plastic"``: the plastic rate d eps_p / dt (Johnson & Cook 1983 define their rate
      term on it). The return is implicit: the increment d eps_p of a step dt solves
      sigma_trial - 3 G d eps_p = flow(eps_p + d eps_p, d eps_p / dt, ...); the step is
      elastic when sigma_trial <= flow(eps_p, 0, ...). ``flow`` must not decrease with
      eps_p or eps_rate (it is bracketed, ``sphc_core.solid.plastic_return``).

    ``fracture_stress()`` is the tensile stress (Pa) at which the material fractures
    outright (``inf``: never). Fractured material carries compression but no tension and
    no shear. In liquid and vapour (EOS phase >= 1) the solid stage sets G = Y = 0 itself.

    The array passes ``shear_modulus``, ``flow_stress`` and ``failure_strain`` evaluate
    the same functions on whole arrays (tests, plots, diagnostics).
    """

    #: which strain rate ``flow`` and ``failure`` take: "total" or "plastic" (see above)
    rate_measure: ClassVar[str] = "total"

    #: reference density (kg/m^3), set by the solid stage from the material's EOS when the
    #: model needs one (compression eta = rho/rho0) and its parameters do not give it
    rho0: float | None = None

    @abstractmethod
    def functions(self) -> tuple[Any, Any, Any]:
        """(shear, flow, failure) njit functions, see the class docstring."""

    @abstractmethod
    def coefficients(self) -> np.ndarray:
        """float64 coefficient array passed as ``c`` to the functions."""

    def fracture_stress(self) -> float:
        """Tensile stress at which the material fractures (Pa); ``inf`` for never."""
        return float("inf")

    def bind(self, rho0: float | None) -> None:
        """Tell the model its material's reference density (from the EOS)."""
        if rho0 is not None and self.rho0 is None:
            self.rho0 = float(rho0)

    # --- array passes (tests, diagnostics) -------------------------------------------------
    def shear_modulus(self, rho, T, p, phase=None) -> np.ndarray:
        shear, _, _ = self.functions()
        c = self.coefficients()
        rho, T, p = np.broadcast_arrays(*(np.asarray(a, dtype=np.float64) for a in (rho, T, p)))
        out = np.array([shear(float(a), float(b), float(d), c)
                        for a, b, d in zip(rho.ravel(), T.ravel(), p.ravel())]).reshape(rho.shape)
        return _zero_if_fluid(out, phase)

    def flow_stress(self, eps_p, eps_rate, T, p, rho, phase=None) -> np.ndarray:
        _, flow, _ = self.functions()
        c = self.coefficients()
        arrs = np.broadcast_arrays(*(np.asarray(a, dtype=np.float64)
                                     for a in (eps_p, eps_rate, T, p, rho)))
        out = np.array([flow(*(float(a) for a in row), c)
                        for row in zip(*(a.ravel() for a in arrs))]).reshape(arrs[0].shape)
        return _zero_if_fluid(out, phase)

    def failure_strain(self, triax, eps_rate, T) -> np.ndarray:
        _, _, failure = self.functions()
        c = self.coefficients()
        arrs = np.broadcast_arrays(*(np.asarray(a, dtype=np.float64) for a in (triax, eps_rate, T)))
        return np.array([failure(*(float(a) for a in row), c)
                         for row in zip(*(a.ravel() for a in arrs))]).reshape(arrs[0].shape)


def _zero_if_fluid(values: np.ndarray, phase) -> np.ndarray:
    if phase is None:
        return values
    return np.where(np.asarray(phase) >= Phase.LIQUID, 0.0, values)


#: entry-point group suffix -> interface
INTERFACES: dict[str, type[Model]] = {
    "kernels": Kernel,
    "eos": EquationOfState,
    "strength": StrengthModel,
    "viscosity": ArtificialViscosity,
}
