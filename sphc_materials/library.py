"""Loading, validating and finding material files.

Search order (first match of a name wins):

1. the directories on ``SPHC_MATERIALS_PATH`` (os.pathsep-separated), in order;
2. every ``sphc.materials`` entry point (a callable returning a directory of YAML files),
   sorted by entry-point name; sphc's own library is the entry point ``builtin``.

A file is validated in full when it is loaded; errors name file, line and field.
"""

from __future__ import annotations

import functools
import hashlib
import os
import types
import typing
import warnings
from collections.abc import Iterable
from dataclasses import dataclass, field
from importlib.metadata import entry_points
from pathlib import Path
from typing import Any

import yaml
from pydantic import BaseModel, ValidationError

from sphc_core.errors import ConfigError, MaterialError, PluginError, UnitError
from sphc_core.yamlio import Locator, format_validation_error, load_yaml_text

from .schema import (
    PROPERTIES,
    STRENGTH_ALIASES,
    STRENGTH_REQUIRED,
    STRENGTH_SPECS,
    MaterialFile,
    Properties,
    check_properties,
    quantity_to_si,
)

ENV_PATH = "SPHC_MATERIALS_PATH"
ENTRY_POINT_GROUP = "sphc.materials"
KINDS = ("eos", "strength")


@dataclass(frozen=True)
class Material:
    """A validated material. Values are SI floats; see :meth:`model_params`."""

    name: str
    aliases: tuple[str, ...]
    description: str
    date: str
    path: Path
    source_hash: str
    default_eos: str
    default_strength: str | None
    properties: Any  # schema.Properties (pydantic, SI floats)
    references: tuple[dict, ...]
    notes: str
    _params: dict[tuple[str, str], dict[str, Any]] = field(repr=False)
    _sources: dict[tuple[str, str], dict[str, dict[str, str]]] = field(repr=False)
    _property_sources: dict[str, dict[str, str]] = field(repr=False, default_factory=dict)

    @property
    def eos_models(self) -> list[str]:
        return [m for k, m in self._params if k == "eos"]

    @property
    def strength_models(self) -> list[str]:
        return [m for k, m in self._params if k == "strength"]

    def model_params(self, kind: str, model: str) -> dict[str, Any]:
        """Parameters (SI floats; lists, flags and choices as written) of ``model``.

        kind is "eos" or "strength". The EOS blocks inherit the material's density as
        ``rho0``; the ``sphc`` EOS inherits ``p_min`` (the property, else minus the yield strength).
        """
        if kind not in KINDS:
            raise MaterialError(f"kind must be 'eos' or 'strength' (got {kind!r})")
        try:
            params = self._params[(kind, model)]
        except KeyError:
            have = [m for k, m in self._params if k == kind]
            raise MaterialError(
                f"material {self.name!r} has no {kind} model {model!r}; it has: "
                f"{', '.join(have) or '(none)'}") from None
        return {k: (list(v) if isinstance(v, list) else v) for k, v in params.items()}

    def sources(self, kind: str, model: str) -> dict[str, dict[str, str]]:
        """Tag, source and note of every parameter of a model block, as written."""
        return {k: dict(v) for k, v in self._sources[(kind, model)].items()}

    def property_sources(self) -> dict[str, dict[str, str]]:
        """Tag, source and note of every handbook property given in the file."""
        return {k: dict(v) for k, v in self._property_sources.items()}

    def create_eos(self, model: str | None = None):
        """An instance of the EOS ``model`` (default: the material's default EOS)."""
        from sphc_core import registry

        model = model or self.default_eos
        return registry.create("eos", model, self.model_params("eos", model))

    def to_dict(self) -> dict[str, Any]:
        """Everything, JSON-serialisable (SI floats), for ``sphc materials show --json``."""
        return {
            "name": self.name, "aliases": list(self.aliases), "description": self.description,
            "date": self.date, "path": str(self.path), "source_hash": self.source_hash,
            "default_eos": self.default_eos, "default_strength": self.default_strength,
            "properties": {k: v for k, v in self.properties.model_dump().items()
                           if v is not None},
            "eos": {m: self.model_params("eos", m) for m in self.eos_models},
            "strength": {m: self.model_params("strength", m) for m in self.strength_models},
            "references": [dict(r) for r in self.references],
            "notes": self.notes,
        }


# ------------------------------------------------------------------------------------------
# validation


def _allowed_keys(model: type[BaseModel], loc: tuple) -> list[str]:
    """Field names of the pydantic (sub)model reached by following ``loc`` from ``model``."""
    current: Any = model
    for key in loc:
        if isinstance(current, type) and issubclass(current, BaseModel):
            field = current.model_fields.get(key)
            if field is None:
                return []
            current = field.annotation
        else:  # dict[str, X] or list[X]: step into the value type
            args = [a for a in typing.get_args(current) if a is not type(None)]
            current = args[-1] if args else None
        # unwrap Optional / unions of one model
        args = [a for a in typing.get_args(current) if a is not type(None)]
        if typing.get_origin(current) in (typing.Union, types.UnionType) and len(args) == 1:
            current = args[0]
    if isinstance(current, type) and issubclass(current, BaseModel):
        return list(current.model_fields)
    return []


def _describe(exc: ValidationError, locator: Locator) -> str:
    """pydantic errors as ``file:line: dotted.path: message`` lines, allowed keys added."""
    lines = format_validation_error(exc, locator, "material file").splitlines()
    for err in exc.errors(include_url=False):
        if err["type"] != "extra_forbidden":
            continue
        allowed = _allowed_keys(MaterialFile, err["loc"][:-1])
        dotted = ".".join(str(p) for p in err["loc"])
        for i, line in enumerate(lines):
            if line.endswith(f": {dotted}: unknown key") and allowed:
                lines[i] = f"{line}; allowed keys here: {', '.join(allowed)}"
    return "\n".join(lines)


def _fmt(locator: Locator, path: tuple, message: str) -> list[str]:
    dotted = ".".join(str(p) for p in path)
    out = [f"{locator.where(path)}: {dotted}: {message}"]
    ex = locator.excerpt(path)
    if ex:
        out.append(ex)
    return out


def _plugin_class(kind: str, model: str):
    """The installed plugin class, or None if it is not installed (or does not load)."""
    from sphc_core import registry

    try:
        if model not in registry.installed(kind):
            return None
        return registry.load(kind, model)
    except PluginError:
        return None


def _unit_string(value: float, dimension: str) -> str:
    from .schema import UNITS_SI

    return f"{value!r} {UNITS_SI[dimension]}".strip()


def _validate_block(kind: str, model: str, block: dict, props, locator: Locator,
                    problems: list[str], key_map: dict[str, str]) -> dict[str, Any] | None:
    """SI parameters of one model block, or None (problems appended). ``key_map`` receives
    written key -> parameter name (aliases resolved)."""
    base = (kind, model)
    values = {k: entry.value for k, entry in block.items()}
    cls = _plugin_class(kind, model)
    if kind == "eos":
        if cls is None:
            from sphc_core import registry

            problems += _fmt(locator, base, f"unknown eos model {model!r}; installed eos "
                                            f"models: {', '.join(registry.installed('eos'))}")
            return None
        fields = cls.Params.model_fields
        if "rho0" in fields and "rho0" not in values:
            values["rho0"] = _unit_string(props.density, "density")
        if model in ("sphc", "mie_gruneisen") and "p_min" not in values:
            # SPHC: "minimum pressure ... usually taken to be the yield strength"
            p_min = props.p_min if props.p_min is not None else (
                -props.yield_strength if props.yield_strength is not None else None)
            if p_min is not None:
                values["p_min"] = _unit_string(p_min, "pressure")
    if cls is not None:
        try:
            params = cls.Params.model_validate(values, context={"require_units": True})
        except ValidationError as exc:
            allowed = ", ".join(cls.Params.model_fields)
            for err in exc.errors(include_url=False):
                loc = [p for p in err["loc"]]
                key = loc[0] if loc else None
                msg = err["msg"].removeprefix("Value error, ")
                if err["type"] == "extra_forbidden":
                    msg = f"unknown key; allowed keys here: {allowed}"
                elif err["type"] != "missing" and not isinstance(err.get("input"), dict):
                    msg += f" (got {err.get('input')!r})"
                if key in block:
                    path = base + (key, "value") + tuple(loc[1:])
                    dotted_path = base + (key,) + tuple(loc[1:])
                    lines = _fmt(locator, path, msg)
                    lines[0] = lines[0].replace(".".join(map(str, path)),
                                                ".".join(map(str, dotted_path)), 1)
                    problems += lines
                elif key is not None:
                    problems += _fmt(locator, base + (key,), msg)
                else:
                    problems += _fmt(locator, base, msg)
            return None
        out = params.model_dump(exclude_unset=True)
        by_alias = {f.alias: name for name, f in cls.Params.model_fields.items() if f.alias}
        key_map.update({k: by_alias.get(k, k) for k in block})
        return out
    # strength model without an installed plugin: check against the documented spec
    spec = STRENGTH_SPECS.get(model)
    if spec is None:
        from sphc_core import registry

        known = sorted(set(STRENGTH_SPECS) | set(registry.installed("strength")))
        problems += _fmt(locator, base, f"unknown strength model {model!r}; known strength "
                                        f"models: {', '.join(known)}")
        return None
    aliases = STRENGTH_ALIASES.get(model, {})
    key_map.update({k: aliases.get(k, k) for k in block})
    out: dict[str, Any] = {}
    ok = True
    for key, raw in values.items():
        name = aliases.get(key, key)
        if name not in spec:
            allowed = ", ".join(list(spec) + list(aliases))
            problems += _fmt(locator, base + (key,), f"unknown key; allowed keys here: {allowed}")
            ok = False
            continue
        try:
            out[name] = quantity_to_si(raw, spec[name])
        except UnitError as exc:
            problems += _fmt(locator, base + (key, "value"), str(exc))
            ok = False
    for name in STRENGTH_REQUIRED[model]:
        if name not in out and ok:
            problems += _fmt(locator, base, f"{name}: Field required")
            ok = False
    return out if ok else None


def validate_text(text: str, file: str) -> Material:
    """Validate a material file's text; raise MaterialError listing every problem."""
    try:
        data, locator = load_yaml_text(text, file)
    except ConfigError as exc:
        raise MaterialError(str(exc)) from None
    if not isinstance(data, dict):
        raise MaterialError(f"{file}:1: a material file is a mapping (name, properties, eos...)")
    try:
        mf = MaterialFile.model_validate(data, context={"require_units": True})
    except ValidationError as exc:
        raise MaterialError(_describe(exc, locator)) from None
    problems: list[str] = []
    props = Properties(**{k: (getattr(mf.properties, k).value
                              if getattr(mf.properties, k) is not None else None)
                          for k in PROPERTIES})
    for key, msg in check_properties(props):
        problems += _fmt(locator, ("properties", key, "value"), msg)
    params: dict[tuple[str, str], dict[str, Any]] = {}
    sources: dict[tuple[str, str], dict[str, dict[str, str]]] = {}
    for kind in KINDS:
        for model, block in getattr(mf, kind).items():
            key_map: dict[str, str] = {}
            p = _validate_block(kind, model, block, props, locator, problems, key_map)
            if p is not None:
                params[(kind, model)] = p
                sources[(kind, model)] = {
                    key_map.get(k, k): {"tag": v.tag, "source": v.source, "note": v.note}
                    for k, v in block.items()}
    if problems:
        n = sum(1 for line in problems if not line.startswith("    "))
        raise MaterialError(f"{file}: invalid material file ({n} problem(s))\n"
                            + "\n".join(problems))
    return Material(
        name=mf.name, aliases=tuple(mf.aliases), description=mf.description,
        date=mf.date.isoformat(), path=Path(file), source_hash=_sha256(text),
        default_eos=mf.default_eos, default_strength=mf.default_strength, properties=props,
        references=tuple(r.model_dump() for r in mf.references), notes=mf.notes,
        _params=params, _sources=sources,
        _property_sources={k: {"tag": v.tag, "source": v.source, "note": v.note}
                           for k in PROPERTIES
                           if (v := getattr(mf.properties, k)) is not None})


def _sha256(text: str) -> str:
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def load_file(path: str | os.PathLike) -> Material:
    """Validate and load one material file (any path)."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise MaterialError(f"{path}: cannot read: {exc.strerror}") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise MaterialError(f"{path}: not UTF-8 text") from None
    mat = validate_text(text, str(path))
    # the hash is of the file's bytes, so it identifies exactly what was read
    return _replace_hash(mat, hashlib.sha256(raw).hexdigest())


def _replace_hash(mat: Material, digest: str) -> Material:
    from dataclasses import replace

    return replace(mat, source_hash=digest)


# ------------------------------------------------------------------------------------------
# finding materials


def search_dirs() -> list[Path]:
    """Directories searched for material files, in priority order."""
    dirs: list[Path] = []
    env = os.environ.get(ENV_PATH, "")
    dirs += [Path(p) for p in env.split(os.pathsep) if p]
    for ep in sorted(entry_points(group=ENTRY_POINT_GROUP), key=lambda e: e.name):
        try:
            obj = ep.load()
            d = obj() if callable(obj) else obj
            dirs.append(Path(d))
        except Exception as exc:  # a broken provider must not hide the others
            warnings.warn(f"material entry point {ep.name!r} ({ep.value}) failed: "
                          f"{type(exc).__name__}: {exc}", stacklevel=2)
    return dirs


@dataclass(frozen=True)
class _Entry:
    name: str
    aliases: tuple[str, ...]
    path: Path


def _quick_names(path: Path) -> tuple[str, tuple[str, ...]]:
    """Name and aliases without parsing the whole file (fast; a broken file still gets
    listed): the top-level ``name:`` and ``aliases:`` lines only."""
    try:
        head = [line for line in path.read_text(encoding="utf-8").splitlines()
                if line.startswith(("name:", "aliases:"))]
        data = yaml.safe_load("\n".join(head)) or {}
        name = str(data.get("name") or path.stem)
        aliases = tuple(str(a) for a in (data.get("aliases") or []))
        return name, aliases
    except Exception:
        return path.stem, ()


def _scan(dirs: Iterable[Path]) -> list[_Entry]:
    found: list[_Entry] = []
    for d in dirs:
        if not d.is_dir():
            continue
        for f in sorted(d.glob("*.yaml")) + sorted(d.glob("*.yml")):
            name, aliases = _quick_names(f)
            found.append(_Entry(name, aliases, f))
    return found


@functools.lru_cache(maxsize=8)
def _index(key: tuple[str, ...]) -> tuple[dict[str, _Entry], tuple[_Entry, ...]]:
    entries = _scan(Path(k) for k in key)
    by_key: dict[str, _Entry] = {}
    primary: list[_Entry] = []
    for ent in entries:
        if ent.name.lower() in by_key:
            continue  # shadowed by an earlier directory on the search path
        primary.append(ent)
        for k in (ent.name, *ent.aliases):
            by_key.setdefault(k.lower(), ent)
    return by_key, tuple(primary)


def _current_index():
    return _index(tuple(str(d) for d in search_dirs()))


@functools.lru_cache(maxsize=64)
def _load_cached(path: str, mtime_ns: int) -> Material:
    return load_file(path)


def refresh() -> None:
    """Forget cached material files and search results (after editing or installing)."""
    _index.cache_clear()
    _load_cached.cache_clear()


def names() -> list[str]:
    """Canonical names of all materials on the search path, sorted."""
    return sorted((e.name for e in _current_index()[1]), key=str.lower)


def entries() -> list[tuple[str, Path]]:
    """(name, file) of all materials on the search path."""
    return [(e.name, e.path) for e in sorted(_current_index()[1], key=lambda e: e.name.lower())]


def get(name: str) -> Material:
    """The material called ``name`` (case-insensitive; aliases accepted)."""
    by_key, _ = _current_index()
    ent = by_key.get(str(name).lower())
    if ent is None:
        raise MaterialError(f"unknown material {name!r}; known materials: {', '.join(names())}")
    return _load_cached(str(ent.path), ent.path.stat().st_mtime_ns)
