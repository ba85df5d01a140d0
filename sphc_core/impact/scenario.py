"""Impact scenarios: a deck describes a projectile and walls; this builds the particles.

A deck with a ``scenario:`` section is expanded, at the YAML-data level and before
validation, into the ordinary ``materials``, ``bodies`` and ``run`` sections, so everything
downstream (validation, simulation, output, restart) is unchanged::

    geometry: cylindrical                 # or 3d (oblique impact), or 2d (planar slab)
    scenario:
      projectile: {material: 6061-T6, diameter: "1 mm", velocity: "7 km/s"}
      walls:
        - {name: plate, material: 2024-T81, thickness: "2 mm", radius: "8 mm"}
      resolution: {wall_particles: 16}

Layout (all SI inside): the impact axis is y and the projectile moves along -y (tilted
towards +x by ``obliquity`` in 3-D). The front face of the first wall is at y = 0; each
wall lies below the previous one, ``standoff`` below its rear face. The projectile starts
``gap`` above the first wall, centred on the axis (x = 0, and z = 0 in 3-D) where it hits.

Particle sizes: the wall spacing is ``thinnest wall thickness / wall_particles``; every
wall gets a whole number of particles across its thickness at about that spacing (or
``particles`` of its own). The projectile gets n_p particles across its diameter, chosen
so that its spacing over the first wall's is nearest ``target_ratio`` (default 0.8) with
n_p >= ``min_projectile_particles``; the study kept this ratio in a band (default
0.6-1.0, SPEC section 1) because much smaller particles slip through larger ones. When no
admissible n_p lies in the band a :class:`ScenarioWarning` says so and names the ratio.
"""

from __future__ import annotations

import copy
import math
import re
import warnings
from dataclasses import dataclass
from typing import Annotated, Any

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationError, ValidationInfo

from ..errors import ConfigError, UnitError
from ..units import Length, Time, Velocity, to_si
from ..yamlio import Locator, format_validation_error

#: default band of projectile / wall particle-size ratio (SPEC section 1)
DEFAULT_SIZE_RATIO_BAND = (0.6, 1.0)
#: default ratio aimed at inside the band
DEFAULT_TARGET_RATIO = 0.8
#: gap between projectile surface and the first wall, in units of the larger spacing
#: (more than the kernel reach 2 h = 2.4 dx, so the bodies start apart)
GAP_SPACINGS = 3.0
#: name of the projectile body in the expanded deck
PROJECTILE_BODY = "projectile"
#: ``sph.h_growth_limit`` of an impact scenario unless the deck sets it (null: no cap)
IMPACT_H_GROWTH_LIMIT = 0.1
#: ``sph.h_evolution`` of an impact scenario unless the deck sets it: h from the summed
#: density flickers where vapour meets a wall and the leapfrog then gains energy (+16 % in
#: the 10 km/s Whipple run); the continuity rate is smooth (docs/impact.md, sessions 13-14)
IMPACT_H_EVOLUTION = "continuity"
#: ``run.step_levels`` of an impact scenario unless the deck sets it or cannot use block
#: time steps (``run.dt_fixed``, ``solid.formulation: vsp``, a viscosity switch): the
#: study-resolution searches give the global step's limits with them (docs/impact.md,
#: session 12)
IMPACT_STEP_LEVELS = 3


class ScenarioWarning(UserWarning):
    """The scenario could not follow a rule of thumb (e.g. the particle-size band)."""


_ANGLE = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(deg|rad)?\s*$")


def _angle_radians(value: Any) -> float:
    """Degrees as a number (``30``) or a string ``"30 deg"`` / ``"0.5 rad"`` -> radians."""
    if isinstance(value, bool):
        raise ValueError(f"{value!r} is not an angle")
    if isinstance(value, (int, float)):
        return math.radians(float(value))
    if isinstance(value, str):
        m = _ANGLE.match(value)
        if m:
            number = float(m.group(1))
            return number if m.group(2) == "rad" else math.radians(number)
    raise ValueError(f"{value!r} is not an angle (write e.g. 30 or '30 deg')")


def _obliquity(value: Any) -> float:
    angle = _angle_radians(value)
    if not 0.0 <= angle < math.pi / 2:
        raise ValueError(f"must be 0 <= angle < 90 deg ({math.degrees(angle):.6g} deg given)")
    return angle


Angle = Annotated[float, BeforeValidator(_obliquity)]


def _speed_or_vector(value: Any, info: ValidationInfo) -> float | list[float]:
    """A speed ("7 km/s") or a velocity vector (["0 km/s", "-7 km/s"]), SI out."""
    require = bool(info.context and info.context.get("require_units"))
    try:
        if isinstance(value, (list, tuple)):
            return [to_si(v, "velocity", require) for v in value]
        return to_si(value, "velocity", require)
    except UnitError as exc:
        raise ValueError(str(exc)) from None


SpeedOrVector = Annotated[float | list[float], BeforeValidator(_speed_or_vector)]


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class ProjectileSpec(_Model):
    """A sphere. ``velocity`` is a speed (normal incidence along -y, tilted by
    ``obliquity``) or a full vector with one component per dimension."""

    material: str = Field(..., description="key of 'materials' or a material library name")
    diameter: Length = Field(..., gt=0)
    velocity: SpeedOrVector
    obliquity: Angle = Field(0.0, description="from the wall normal, 0 <= angle < 90 deg")
    particles: int | None = Field(None, ge=2, description="particles across the diameter "
                                  "(default: the size-matching rule)")
    temperature: Annotated[float, Field(gt=0)] | None = None


class WallSpec(_Model):
    """A flat plate normal to the impact axis."""

    name: str | None = None
    material: str = Field(..., description="key of 'materials' or a material library name")
    thickness: Length = Field(..., gt=0)
    radius: Length = Field(..., gt=0, description="lateral extent: the plate's radius")
    standoff: Length | None = Field(None, gt=0, description="from the previous wall's rear "
                                    "face to this wall's front face (not for the first wall)")
    particles: int | None = Field(None, ge=2, description="particles across the thickness")


class ResolutionSpec(_Model):
    wall_particles: int = Field(16, ge=2, description="particles across the thinnest wall")
    size_ratio: tuple[float, float] = Field(DEFAULT_SIZE_RATIO_BAND,
                                            description="band of projectile/wall spacing")
    target_ratio: float = Field(DEFAULT_TARGET_RATIO, gt=0.0)
    min_projectile_particles: int = Field(6, ge=2)


class SaverSpec(_Model):
    """Run-time savers (``sphc_core.impact.savers``); each is shown not to change results."""

    hold_rear_wall: bool = True
    drop_bodies: bool = True
    absorbing_boundary: bool = True
    margin: Length | None = Field(None, gt=0, description="region of interest: this far "
                                  "around the initial bodies (default: 2 x the largest radius)")


class FailureSpec(_Model):
    """Settings of the failure detector (``sphc_core.impact.failure``)."""

    check_every: Time | None = Field(None, gt=0, description="simulated time between checks "
                                     "(default t_end / 50)")
    stop_early: bool = True
    min_fragment_particles: int = Field(
        2, ge=1, description="particles a detached piece needs to count as spall (per piece); "
        "also the fractured rear particles that make incipient spall")
    separation_speed: Velocity = Field(5.0, ge=0.0, description="a rear fragment counts as "
                                       "detached when it moves away this much faster")
    settle_fraction: float = Field(0.02, gt=0.0, lt=1.0, description="kinetic energy left "
                                   "in the last wall, relative to its peak, at which the verdict "
                                   "is taken as final")


class ScenarioSpec(_Model):
    projectile: ProjectileSpec
    walls: list[WallSpec] = Field(..., min_length=1)
    resolution: ResolutionSpec = Field(default_factory=ResolutionSpec)
    gap: Length | None = Field(None, gt=0, description="projectile surface to first wall")
    t_end: Time | None = Field(None, gt=0, description="default: 1.5 x the flight time to the "
                               "last wall + 10 us")
    savers: SaverSpec = Field(default_factory=SaverSpec)
    failure: FailureSpec = Field(default_factory=FailureSpec)


class _ScenarioDeck(BaseModel):
    """Only the ``scenario`` section (so error paths read ``scenario.walls.0.thickness``)."""

    model_config = ConfigDict(extra="ignore", frozen=True)
    scenario: ScenarioSpec


# --------------------------------------------------------------------------- layout


@dataclass(frozen=True)
class WallLayout:
    """One wall as built: faces along y (m), radius (m), spacing (m), particles across."""

    name: str
    material: str
    front: float
    rear: float
    radius: float
    spacing: float
    particles: int

    @property
    def thickness(self) -> float:
        return self.front - self.rear


@dataclass(frozen=True)
class ProjectileLayout:
    material: str
    diameter: float
    center: tuple[float, ...]
    velocity: tuple[float, ...]
    spacing: float
    particles: int
    size_ratio: float

    @property
    def speed(self) -> float:
        return math.sqrt(sum(c * c for c in self.velocity))


@dataclass(frozen=True)
class Layout:
    """Where everything is; ``walls`` in the order the projectile meets them."""

    geometry: str
    projectile: ProjectileLayout
    walls: tuple[WallLayout, ...]
    t_end: float
    spec: ScenarioSpec

    @property
    def dim(self) -> int:
        return 3 if self.geometry == "3d" else 2


def _where(locator: Locator, path: tuple) -> str:
    return f"{locator.where(path)}: {'.'.join(map(str, path))}"


def parse_scenario(data: dict, locator: Locator) -> ScenarioSpec:
    """The validated ``scenario`` section of deck ``data`` (errors at ``scenario.*``, with
    the allowed keys named for an unknown one)."""
    try:
        return _ScenarioDeck.model_validate({"scenario": data["scenario"]},
                                            context={"require_units": True}).scenario
    except ValidationError as exc:
        lines = format_validation_error(exc, locator, "scenario").splitlines()
        raise ConfigError("\n".join(_with_allowed_keys(line) for line in lines)) from None


def _with_allowed_keys(line: str) -> str:
    if not line.endswith(": unknown key"):
        return line
    dotted = line.rsplit(": ", 2)[-2]
    model: Any = _ScenarioDeck
    for part in dotted.split(".")[:-1]:
        if part.isdigit():
            continue
        field = getattr(model, "model_fields", {}).get(part)
        if field is None:
            return line
        model = _model_in(field.annotation)
    fields = getattr(model, "model_fields", None)
    return f"{line}; allowed keys here: {', '.join(fields)}" if fields else line


def _model_in(annotation: Any) -> Any:
    import typing

    if isinstance(annotation, type) and issubclass(annotation, BaseModel):
        return annotation
    for arg in typing.get_args(annotation):
        found = _model_in(arg)
        if found is not None:
            return found
    return None


def _check(spec: ScenarioSpec, geometry: Any, data: dict, locator: Locator) -> list[str]:
    problems = []
    if geometry not in ("cylindrical", "3d", "2d"):
        problems.append(f"{_where(locator, ('geometry',))}: an impact scenario needs geometry "
                        f"cylindrical, 3d or 2d (got {geometry!r})")
        return problems
    dim = 3 if geometry == "3d" else 2
    p = spec.projectile
    if isinstance(p.velocity, list):
        if len(p.velocity) != dim:
            problems.append(f"{_where(locator, ('scenario', 'projectile', 'velocity'))}: needs "
                            f"{dim} components for geometry {geometry!r} (got {len(p.velocity)})")
        elif p.obliquity:
            problems.append(f"{_where(locator, ('scenario', 'projectile', 'obliquity'))}: give "
                            "obliquity with a speed, not with a velocity vector")
        elif p.velocity[1] >= 0:
            problems.append(f"{_where(locator, ('scenario', 'projectile', 'velocity'))}: the "
                            "projectile must move towards the walls (negative y component)")
        elif geometry != "3d" and p.velocity[0] != 0:
            problems.append(f"{_where(locator, ('scenario', 'projectile', 'velocity'))}: in "
                            f"{geometry} runs the projectile moves along the axis (x component 0)")
    elif p.velocity <= 0:
        problems.append(f"{_where(locator, ('scenario', 'projectile', 'velocity'))}: the speed "
                        f"must be > 0 (got {p.velocity} m/s)")
    if p.obliquity and geometry != "3d":
        problems.append(f"{_where(locator, ('scenario', 'projectile', 'obliquity'))}: oblique "
                        f"impact needs geometry 3d (got {geometry!r})")
    for i, w in enumerate(spec.walls):
        if i == 0 and w.standoff is not None:
            problems.append(f"{_where(locator, ('scenario', 'walls', 0, 'standoff'))}: the first "
                            "wall has no standoff (use scenario.gap for the projectile's start)")
        if i > 0 and w.standoff is None:
            problems.append(f"{_where(locator, ('scenario', 'walls', i))}: scenario.walls.{i}."
                            "standoff: missing (the gap from the previous wall's rear face)")
    names = [_wall_name(spec, i) for i in range(len(spec.walls))]
    for i, name in enumerate(names):
        if name == PROJECTILE_BODY or names.count(name) > 1:
            problems.append(f"{_where(locator, ('scenario', 'walls', i, 'name'))}: wall names "
                            f"must be unique and not {PROJECTILE_BODY!r} (got {name!r})")
    lo, hi = spec.resolution.size_ratio
    if not 0 < lo < hi:
        problems.append(f"{_where(locator, ('scenario', 'resolution', 'size_ratio'))}: needs "
                        f"0 < min < max (got [{lo}, {hi}])")
    if "bodies" in data:
        problems.append(f"{_where(locator, ('bodies',))}: a deck with 'scenario' builds its "
                        "bodies from it; remove 'bodies'")
    materials = data.get("materials")
    if materials is not None and not isinstance(materials, dict):
        problems.append(f"{_where(locator, ('materials',))}: must be a mapping")
    return problems


def _wall_name(spec: ScenarioSpec, i: int) -> str:
    w = spec.walls[i]
    if w.name:
        return w.name
    if len(spec.walls) == 1:
        return "wall"
    if len(spec.walls) == 2:
        return ("bumper", "rear_wall")[i]
    return f"wall_{i + 1}"


def projectile_particles(diameter: float, wall_spacing: float, resolution: ResolutionSpec,
                         given: int | None = None) -> tuple[int, float, str | None]:
    """(particles across the diameter, spacing ratio projectile/wall, warning or None).

    n_p = max(min_projectile_particles, round(d / (target_ratio * wall_spacing))) unless
    ``given``; a warning when the resulting ratio lies outside ``size_ratio``."""
    lo, hi = resolution.size_ratio
    if given is not None:
        n = given
    else:
        n = max(resolution.min_projectile_particles,
                int(round(diameter / (resolution.target_ratio * wall_spacing))))
    ratio = diameter / n / wall_spacing
    message = None
    if not lo <= ratio <= hi:
        why = (f"{n} particles across the projectile were asked for" if given is not None else
               f"the projectile needs at least {resolution.min_projectile_particles} particles "
               "across" if ratio < lo else "rounding")
        message = (f"projectile/wall particle-size ratio {ratio:.3f} is outside the band "
                   f"[{lo}, {hi}] ({why}; projectile spacing {diameter / n:.4g} m, wall "
                   f"{wall_spacing:.4g} m); refine the walls (resolution.wall_particles) or "
                   "accept it")
    return n, ratio, message


def build_layout(spec: ScenarioSpec, geometry: str, h_factor: float = 1.2) -> tuple[Layout, list[str]]:
    """Place walls and projectile; returns the layout and the warnings raised."""
    res = spec.resolution
    notes: list[str] = []
    t_min = min(w.thickness for w in spec.walls)
    base = t_min / res.wall_particles
    walls = []
    front = 0.0
    for i, w in enumerate(spec.walls):
        if i > 0:
            front = walls[-1].rear - w.standoff
        n = w.particles or max(2, int(round(w.thickness / base)))
        walls.append(WallLayout(name=_wall_name(spec, i), material=w.material, front=front,
                                rear=front - w.thickness, radius=w.radius,
                                spacing=w.thickness / n, particles=n))
    p = spec.projectile
    n_p, ratio, message = projectile_particles(p.diameter, walls[0].spacing, res, p.particles)
    if message:
        notes.append(message)
    dx_p = p.diameter / n_p
    dim = 3 if geometry == "3d" else 2
    if isinstance(p.velocity, list):
        velocity = tuple(float(c) for c in p.velocity)
    else:
        sin, cos = math.sin(p.obliquity), math.cos(p.obliquity)
        velocity = (p.velocity * sin, -p.velocity * cos) + ((0.0,) if dim == 3 else ())
    speed = math.sqrt(sum(c * c for c in velocity))
    gap = spec.gap or GAP_SPACINGS * max(dx_p, walls[0].spacing) * h_factor / 1.2
    # start so that the sphere, flying straight, touches the first wall on the axis
    radius = 0.5 * p.diameter
    along = gap / (-velocity[1] / speed)  # distance flown before contact
    contact = (0.0, radius, 0.0)[:dim]  # sphere centre when it touches y = 0 on the axis
    center = [c - v / speed * along for c, v in zip(contact, velocity)]
    projectile = ProjectileLayout(material=p.material, diameter=p.diameter,
                                  center=tuple(center), velocity=velocity, spacing=dx_p,
                                  particles=n_p, size_ratio=ratio)
    if spec.t_end is not None:
        t_end = spec.t_end
    else:
        flight = (gap + walls[0].front - walls[-1].rear) / (-velocity[1])
        t_end = 1.5 * flight + 10e-6
    for w in walls:
        if w.radius < radius + 2 * w.spacing:
            notes.append(f"wall {w.name!r}: radius {w.radius:.4g} m is hardly larger than the "
                         f"projectile's ({radius:.4g} m); the result may feel the plate's edge")
    return Layout(geometry=geometry, projectile=projectile, walls=tuple(walls), t_end=t_end,
                  spec=spec), notes


# ------------------------------------------------------------------------- expansion


def _m(x: float) -> str:
    return f"{x:.17g} m"


def _wall_shape(w: WallLayout, geometry: str) -> dict:
    if geometry == "cylindrical":
        return {"kind": "box", "lower": [_m(0.0), _m(w.rear)], "upper": [_m(w.radius), _m(w.front)]}
    if geometry == "2d":
        return {"kind": "box", "lower": [_m(-w.radius), _m(w.rear)],
                "upper": [_m(w.radius), _m(w.front)]}
    return {"kind": "cylinder", "center": [_m(0.0), _m(0.5 * (w.front + w.rear)), _m(0.0)],
            "radius": _m(w.radius), "length": _m(w.thickness), "axis": "y"}


def _material_key(name: str, materials: dict) -> str:
    if name not in materials:
        materials[name] = {"library": name}
    return name


def _h_factor(data: dict) -> float:
    try:
        return float(data.get("sph", {}).get("h_factor", 1.2))
    except (TypeError, ValueError, AttributeError):
        return 1.2


def expand_scenario(data: dict, locator: Locator) -> dict:
    """Deck data with ``scenario`` replaced by ``materials``, ``bodies`` and (if absent)
    ``run`` and ``title``. Raises ConfigError naming file, line and ``scenario.*`` field;
    warns (:class:`ScenarioWarning`) when a particle-size rule cannot be met."""
    spec = parse_scenario(data, locator)
    geometry = data.get("geometry")
    problems = _check(spec, geometry, data, locator)
    if problems:
        raise ConfigError(f"{locator.file}: invalid scenario ({len(problems)} problem(s))\n"
                          + "\n".join(problems))
    layout, notes = build_layout(spec, geometry, _h_factor(data))
    for note in notes:
        warnings.warn(f"{locator.file}: scenario: {note}", ScenarioWarning, stacklevel=3)
    out = {k: copy.deepcopy(v) for k, v in data.items() if k != "scenario"}
    if isinstance(out.get("sph", {}), dict):
        # Impact debris flickers: a particle whose last neighbour leaves has only its own
        # density term and its h jumps 1.78x, forcing a tree search; the 4,600-particle
        # single wall gives the same verdicts with the cap (docs/impact.md, session 8).
        out.setdefault("sph", {}).setdefault("h_growth_limit", IMPACT_H_GROWTH_LIMIT)
        out["sph"].setdefault("h_evolution", IMPACT_H_EVOLUTION)
    materials = out.setdefault("materials", {})
    p = layout.projectile
    projectile = {"name": PROJECTILE_BODY, "material": _material_key(p.material, materials),
                  "shape": {"kind": "sphere", "center": [_m(c) for c in p.center],
                            "radius": _m(0.5 * p.diameter)},
                  "spacing": _m(p.spacing),
                  "velocity": [f"{c:.17g} m/s" for c in p.velocity]}
    if spec.projectile.temperature is not None:
        projectile["temperature"] = f"{spec.projectile.temperature:.17g} K"
    bodies = [projectile]
    for w in layout.walls:
        bodies.append({"name": w.name, "material": _material_key(w.material, materials),
                       "shape": _wall_shape(w, geometry), "spacing": _m(w.spacing)})
    out["bodies"] = bodies
    run = out.setdefault("run", {})
    if isinstance(run, dict):  # (anything else is reported by the deck's validation)
        if "t_end" not in run:
            run["t_end"] = f"{layout.t_end:.17g} s"
            if "output_every" not in run and "output_steps" not in run:
                run["output_every"] = f"{layout.t_end / 10:.17g} s"
        _default_block_steps(out, run)
        _warn_if_over_before_the_last_wall(run.get("t_end"), layout, locator)
    if not out.get("title"):
        out["title"] = describe(layout)
    return out


def _warn_if_over_before_the_last_wall(t_end: Any, layout: Layout, locator: Locator) -> None:
    """A ScenarioWarning when ``run.t_end`` ends before the projectile, flying on
    undisturbed, would reach the last wall: then nothing can fail it and the verdict is
    ``held`` by default (e.g. a deck's fixed end time at a lower speed in a search)."""
    try:
        end = to_si(t_end, "time")
    except (UnitError, TypeError, ValueError):
        return  # reported by the deck's validation
    p = layout.projectile
    flight = (p.center[1] - 0.5 * p.diameter - layout.walls[-1].front) / max(-p.velocity[1], 1e-300)
    if end < flight:
        warnings.warn(f"{locator.file}: run.t_end = {end * 1e6:.4g} us ends before the projectile "
                      f"reaches the last wall ({flight * 1e6:.4g} us at "
                      f"{p.speed / 1e3:.4g} km/s, flying undisturbed): nothing can fail it; "
                      f"remove run.t_end for the scenario's (1.5 x that + 10 us)",
                      ScenarioWarning, stacklevel=4)


def _block_steps_fit(data: dict) -> bool:
    """Whether the (expanded) deck data can run with block time steps: no ``run.dt_fixed``,
    no virtual stress points, no viscosity with a per-particle switch (what
    ``Simulation`` refuses with block steps). Unreadable entries count as unfit: the deck's
    validation reports them."""
    from .. import registry

    if data["run"].get("dt_fixed") is not None:
        return False
    solid = data.get("solid") or {}
    if not isinstance(solid, dict) or solid.get("formulation", "tensor") != "tensor":
        return False
    visc = data.get("viscosity", "monaghan")
    spec = {"name": visc} if isinstance(visc, str) else visc
    if not isinstance(spec, dict) or not isinstance(spec.get("name"), str):
        return False
    try:
        model = registry.create("viscosity", spec["name"],
                                {k: v for k, v in spec.items() if k != "name"})
    except Exception:  # noqa: BLE001 - reported, with its YAML path, by the deck validation
        return False
    return not model.uses_particle_factor


def _default_block_steps(data: dict, run: dict) -> None:
    """Impact scenarios step with ``IMPACT_STEP_LEVELS`` block time-step levels unless the
    deck sets ``run.step_levels`` or cannot use them."""
    if "step_levels" not in run and _block_steps_fit(data):
        run["step_levels"] = IMPACT_STEP_LEVELS


def describe(layout: Layout) -> str:
    """One line: what hits what."""
    p = layout.projectile
    walls = " / ".join(f"{w.thickness * 1e3:.4g} mm {w.material}" for w in layout.walls)
    angle = math.degrees(layout.spec.projectile.obliquity)
    tilt = f" at {angle:.3g} deg" if angle else ""
    return (f"{p.diameter * 1e3:.4g} mm {p.material} sphere at {p.speed / 1e3:.4g} km/s{tilt} "
            f"on {walls} ({layout.geometry})")


def scenario_layout(data: dict, locator: Locator) -> Layout:
    """The layout of a scenario deck's data (no warnings raised)."""
    spec = parse_scenario(data, locator)
    layout, _ = build_layout(spec, data.get("geometry"), _h_factor(data))
    return layout


def with_projectile(data: dict, *, diameter: float | None = None,
                    speed: float | None = None) -> dict:
    """A copy of scenario deck ``data`` with another projectile diameter (m) and/or speed
    (m/s; a velocity vector keeps its direction). Line numbers of the original still apply."""
    out = copy.deepcopy(data)
    proj = out["scenario"]["projectile"]
    if diameter is not None:
        proj["diameter"] = _m(diameter)
    if speed is not None:
        vel = proj.get("velocity")
        if isinstance(vel, list):
            from ..units import to_si

            comps = [to_si(c, "velocity") for c in vel]
            norm = math.sqrt(sum(c * c for c in comps))
            proj["velocity"] = [f"{c / norm * speed:.17g} m/s" for c in comps]
        else:
            proj["velocity"] = f"{speed:.17g} m/s"
    return out
