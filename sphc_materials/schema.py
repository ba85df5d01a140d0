"""The schema of a material file (pydantic), checked on every load.

A file has provenance at the top (name, description, references, date), handbook
``properties``, and per-model parameter blocks under ``eos`` and ``strength``. Every number
is written as a *sourced value*::

    density: {value: 2.78 g/cm^3, tag: R, source: MatWeb 2024-T81}

``value`` carries its unit (bare numbers are rejected for dimensional quantities), ``tag`` is
the provenance tag of reference/materials.md (R read, L literature, D derived, A assumption)
and ``source`` says where it comes from. See docs/materials.md for the full description.
"""

from __future__ import annotations

import datetime
import math
import re
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, create_model, field_validator

from sphc_core.errors import UnitError
from sphc_core.units import DIMENSIONS, Quantity, parse_unit, to_si

SCHEMA_VERSION = 1
TAGS = ("R", "L", "D", "A")
Tag = Literal["R", "L", "D", "A"]

#: dimensions the core units module does not name (strength-model coefficients)
EXTRA_DIMENSIONS: dict[str, tuple[int, ...]] = {"inverse_pressure": (1, -1, 2, 0, 0)}
EXTRA_EXAMPLES = {"inverse_pressure": "6.52e-11 1/Pa"}

_NUMBER = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")


def quantity_to_si(value: Any, dimension: str) -> Any:
    """A sourced value (number, unit string, list, bool) in SI, its unit checked.

    Raises UnitError with a message fit for the user.
    """
    if isinstance(value, list):
        return [quantity_to_si(v, dimension) for v in value]
    if dimension == "number":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise UnitError(f"{value!r} is not a number (SI, no unit)")
        return float(value)
    if dimension in DIMENSIONS:
        return to_si(value, dimension, require_unit=True)
    want = EXTRA_DIMENSIONS[dimension]
    example = EXTRA_EXAMPLES[dimension]
    if isinstance(value, bool) or not isinstance(value, (int, float, str)):
        raise UnitError(f"{value!r} is not a {dimension.replace('_', ' ')} (e.g. {example!r})")
    if not isinstance(value, str):
        if value == 0:
            return 0.0
        raise UnitError(f"{value!r} has no unit; write it with one, e.g. {example!r}")
    m = _NUMBER.match(value)
    if not m:
        raise UnitError(f"{value!r} is not a number with a unit (e.g. {example!r})")
    factor, dim = parse_unit(m.group(2))
    if dim != want:
        raise UnitError(f"{value!r} is not a {dimension.replace('_', ' ')} "
                        f"(expected a unit like {example!r})")
    return float(f"{float(m.group(1)) * factor:.14g}")


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class _SourcedBase(_Strict):
    tag: Tag = Field(..., description="R read / L literature / D derived / A assumption")
    source: str = Field(..., min_length=1, description="where the value comes from")
    note: str = Field("", description="anything a reader should know about the value")


class SourcedAny(_SourcedBase):
    """A model parameter; its type and unit are checked against the model's own schema."""

    value: Any = Field(..., description="number with unit, list, flag or choice")

    @field_validator("value")
    @classmethod
    def _not_null(cls, v):
        if v is None:
            raise ValueError("a value is required (got an empty entry)")
        return v


def sourced(dimension: str, **constraints) -> type[BaseModel]:
    """A sourced-value model whose ``value`` is a quantity of ``dimension`` (SI inside)."""
    return create_model(f"Sourced_{dimension}", __base__=_SourcedBase,
                        value=(Quantity(dimension), Field(..., **constraints)))


#: handbook properties: name -> (dimension, constraints, description). Only density is
#: required; every other property is optional (pure aluminium has no Brinell hardness...).
PROPERTIES: dict[str, tuple[str, dict, str]] = {
    "density": ("density", {"gt": 0.0}, "density at room temperature"),
    "brinell_hardness": ("dimensionless", {"gt": 0.0}, "Brinell hardness (500 kg, 10 mm)"),
    "youngs_modulus": ("pressure", {"gt": 0.0}, "Young's modulus E"),
    "shear_modulus": ("pressure", {"gt": 0.0}, "shear modulus G"),
    "poisson_ratio": ("dimensionless", {"gt": 0.0, "lt": 0.5}, "Poisson's ratio"),
    "yield_strength": ("pressure", {"gt": 0.0}, "0.2 % tensile yield strength"),
    "ultimate_strength": ("pressure", {"gt": 0.0}, "ultimate tensile strength F_tu"),
    "elongation": ("dimensionless", {"ge": 0.0, "le": 1.0}, "elongation at break (fraction)"),
    "shear_strength": ("pressure", {"gt": 0.0}, "ultimate shear strength"),
    "bar_speed": ("velocity", {"gt": 0.0}, "C = sqrt(E/rho), the C of the JSC equations"),
    "p_min": ("pressure", {"le": 0.0}, "solid tension cut-off (alloys: -spall strength; SPHC: -yield)"),
    "spall_strength": ("pressure", {"gt": 0.0}, "dynamic tensile (spall) strength"),
    "specific_heat": ("specific_heat", {"gt": 0.0}, "specific heat c_p near room temperature"),
    "thermal_conductivity": ("thermal_conductivity", {"gt": 0.0}, "thermal conductivity"),
    "thermal_expansion": ("inverse_temperature", {"gt": 0.0}, "linear expansion coefficient"),
    "solidus": ("temperature", {"gt": 0.0}, "solidus temperature at 1 bar"),
    "liquidus": ("temperature", {"gt": 0.0}, "liquidus temperature at 1 bar"),
    "melting_point": ("temperature", {"gt": 0.0}, "melting point at 1 bar (pure metals)"),
    "boiling_point": ("temperature", {"gt": 0.0}, "normal boiling point"),
    "latent_heat_fusion": ("specific_energy", {"gt": 0.0}, "latent heat of fusion"),
    "latent_heat_vaporisation": ("specific_energy", {"gt": 0.0}, "latent heat of vaporisation"),
    "atomic_mass": ("molar_mass", {"gt": 0.0}, "(mean) atomic mass"),
}

UNITS_SI = {"density": "kg/m^3", "dimensionless": "", "pressure": "Pa", "velocity": "m/s",
            "specific_heat": "J/(kg*K)", "thermal_conductivity": "W/(m*K)",
            "inverse_temperature": "1/K", "temperature": "K", "specific_energy": "J/kg",
            "molar_mass": "kg/mol"}

PropertiesFile = create_model(
    "PropertiesFile", __config__=ConfigDict(extra="forbid", frozen=True),
    **{k: ((sourced(d, **c) if k == "density" else sourced(d, **c) | None),
           Field(... if k == "density" else None, description=desc))
       for k, (d, c, desc) in PROPERTIES.items()})

Properties = create_model(
    "Properties", __config__=ConfigDict(extra="forbid", frozen=True),
    **{k: ((float if k == "density" else float | None),
           Field(... if k == "density" else None,
                 description=f"{desc} ({UNITS_SI[d] or 'dimensionless'})"))
       for k, (d, c, desc) in PROPERTIES.items()})
Properties.__doc__ = "Handbook properties of a material, SI floats (None where not given)."


class Reference(_Strict):
    key: str = Field(..., min_length=1, description="short label used in 'source' fields")
    citation: str = Field(..., min_length=1)
    url: str = ""


#: strength models whose plugins may not be installed: parameter -> dimension ("number" is
#: a bare SI number). The names (and the aliases in STRENGTH_ALIASES) are those of sphc's
#: own strength plugins; an installed plugin is always checked against its own Params.
STRENGTH_SPECS: dict[str, dict[str, str]] = {
    "elastic_plastic": {"G": "pressure", "Y0": "pressure", "fracture_stress": "pressure"},
    "sphc_rate": {"G": "pressure", "Y0": "pressure", "uts": "pressure",
                  "fracture_strain": "dimensionless", "fracture_stress": "pressure",
                  "C": "dimensionless", "epsdot0": "strain_rate", "Ymax": "pressure"},
    "johnson_cook": {"G": "pressure", "A": "pressure", "B": "pressure", "n": "dimensionless",
                     "C": "dimensionless", "m": "dimensionless", "Tm": "temperature",
                     "Troom": "temperature", "epsdot0": "strain_rate", "D1": "dimensionless",
                     "D2": "dimensionless", "D3": "dimensionless", "D4": "dimensionless",
                     "D5": "dimensionless", "eps_f_min": "dimensionless",
                     "fracture_stress": "pressure"},
    "steinberg_guinan": {"G0": "pressure", "Y0": "pressure", "Ymax": "pressure",
                         "beta": "dimensionless", "n": "dimensionless", "A": "number",
                         "B": "number", "Tm0": "temperature", "gamma0": "dimensionless",
                         "a": "dimensionless", "eps_i": "dimensionless", "rho0": "density",
                         "fracture_stress": "pressure"},
}
STRENGTH_ALIASES: dict[str, dict[str, str]] = {
    "elastic_plastic": {"shear_modulus": "G", "yield_stress": "Y0"},
    "sphc_rate": {"shear_modulus": "G", "yield": "Y0"},
    "johnson_cook": {"shear_modulus": "G"},
    "steinberg_guinan": {},
}
STRENGTH_REQUIRED: dict[str, tuple[str, ...]] = {
    "elastic_plastic": ("G", "Y0"),
    "sphc_rate": ("G", "Y0"),
    "johnson_cook": ("G", "A", "Tm"),
    "steinberg_guinan": ("G0", "Y0", "Ymax", "beta", "n", "A", "B", "Tm0", "gamma0", "a"),
}

ModelBlock = dict[str, SourcedAny]


class MaterialFile(_Strict):
    """One material file as written (values still carry units, tags and sources)."""

    schema_version: Literal[1] = Field(..., description="version of this file format")
    name: str = Field(..., pattern=r"^[A-Za-z0-9][A-Za-z0-9_.+-]*$",
                      description="canonical name (sphc_materials.get)")
    aliases: list[str] = Field(default_factory=list, description="other names it is found by")
    description: str = Field(..., min_length=1)
    date: datetime.date = Field(..., description="date of the last data revision (ISO)")
    references: list[Reference] = Field(..., min_length=1)
    notes: str = ""
    properties: PropertiesFile
    eos: dict[str, ModelBlock] = Field(..., min_length=1,
                                       description="parameters per EOS model name")
    strength: dict[str, ModelBlock] = Field(default_factory=dict,
                                            description="parameters per strength model name")
    default_eos: str
    default_strength: str | None = None

    @field_validator("default_eos")
    @classmethod
    def _default_eos_listed(cls, v, info):
        eos = info.data.get("eos")
        if eos is not None and v not in eos:
            raise ValueError(f"default_eos {v!r} is not one of this material's eos models: "
                             f"{', '.join(eos)}")
        return v

    @field_validator("default_strength")
    @classmethod
    def _default_strength_listed(cls, v, info):
        strength = info.data.get("strength")
        if v is not None and strength is not None and v not in strength:
            have = ", ".join(strength) or "(none)"
            raise ValueError(f"default_strength {v!r} is not one of this material's strength "
                             f"models: {have}")
        return v


def check_properties(props: BaseModel) -> list[tuple[str, str]]:
    """Identities between handbook values: (field, message) for each violation."""
    problems = []
    e, rho, c = props.youngs_modulus, props.density, props.bar_speed
    if e is not None and c is not None:
        c_calc = math.sqrt(e / rho)
        if abs(c / c_calc - 1.0) > 2e-3:
            problems.append(("bar_speed", f"bar_speed {c:.6g} m/s differs from sqrt(E/rho) = "
                                          f"{c_calc:.6g} m/s by more than 0.2 %"))
    if props.solidus is not None and props.liquidus is not None \
            and props.solidus > props.liquidus:
        problems.append(("solidus", f"solidus {props.solidus} K is above liquidus "
                                    f"{props.liquidus} K"))
    if props.yield_strength is not None and props.ultimate_strength is not None \
            and props.yield_strength > props.ultimate_strength:
        problems.append(("yield_strength", "yield strength exceeds the ultimate strength"))
    if props.p_min is not None and props.yield_strength is not None \
            and props.p_min < -10.0 * props.yield_strength:
        problems.append(("p_min", "p_min is more than ten yield strengths in tension"))
    return problems
