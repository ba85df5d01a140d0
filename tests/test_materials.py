"""The material library: every shipped file validates, the public API, the search path,
the CLI, and the quiet start of every material with every EOS it names."""

from __future__ import annotations

import hashlib
import json
import math
from importlib.metadata import EntryPoint
from pathlib import Path

import numpy as np
import pytest
from click.testing import CliRunner
from pydantic import ValidationError

import sphc_materials
from sphc_core import registry
from sphc_core.errors import MaterialError
from sphc_core.testing.eos import evaluate
from sphc_materials import library
from sphc_materials.cli import materials as materials_cli

ROOT = Path(__file__).resolve().parents[1]
DATA = Path(sphc_materials.data_dir())
SHIPPED = sorted(DATA.glob("*.yaml"))
REQUIRED = ["Al2024-T81", "Al2024-T351", "Al6061-T6", "Al2219-T87", "Al"]


@pytest.fixture(autouse=True)
def _no_user_path(monkeypatch):
    # loaded files are cached by (path, mtime) and the index by search path, so tests that
    # change the path or the entry points see their own view without a refresh
    monkeypatch.delenv(library.ENV_PATH, raising=False)


@pytest.mark.parametrize("path", SHIPPED, ids=[p.stem for p in SHIPPED])
def test_every_shipped_file_validates(path):
    mat = sphc_materials.load_file(path)
    assert mat.path == path
    assert mat.source_hash == hashlib.sha256(path.read_bytes()).hexdigest()
    assert mat.default_eos in mat.eos_models
    assert mat.default_strength is None or mat.default_strength in mat.strength_models
    # every model block loads into its plugin (strength too: the plugins are installed)
    for model in mat.eos_models:
        mat.create_eos(model)
    for model in mat.strength_models:
        registry.create("strength", model, mat.model_params("strength", model))


def test_required_materials_are_shipped():
    assert set(REQUIRED) <= set(sphc_materials.names())
    assert sphc_materials.names() == sorted(sphc_materials.names(), key=str.lower)


@pytest.mark.parametrize("alias, name", [("2024-T81", "Al2024-T81"), ("al2024-t81", "Al2024-T81"),
                                         ("2024", "Al2024-T351"), ("6061-T6", "Al6061-T6"),
                                         ("2219-T87", "Al2219-T87"), ("aluminium", "Al"),
                                         ("OFHC", "Cu-OFHC")])
def test_get_by_name_or_alias(alias, name):
    assert sphc_materials.get(alias).name == name


def test_unknown_material_lists_the_known_names():
    with pytest.raises(MaterialError) as info:
        sphc_materials.get("unobtainium")
    msg = str(info.value)
    assert msg.startswith("unknown material 'unobtainium'; known materials: Al, ")
    for n in REQUIRED:
        assert n in msg


def test_model_params_are_si_floats():
    mat = sphc_materials.get("2024-T81")
    p = mat.model_params("eos", "sphc")
    assert p["rho0"] == 2780.0 and p["c0"] == 5328.0 and p["cv"] == 863.0
    assert p["p_min"] == -1.3e9  # minus the spall strength, inherited from the properties
    assert p["gamma_gruen"] + p["gamma1"] == pytest.approx(p["gamma0"], abs=1e-12)
    assert p["ionisation_energies"][0] == pytest.approx(5.985769 * 1.602176634e-19)
    assert all(isinstance(v, float) for k, v in p.items()
               if k not in ("melt_curve", "molecular", "z_max", "ionisation_energies",
                            "statistical_weights"))
    jc = sphc_materials.get("2024").model_params("strength", "johnson_cook")
    assert jc["A"] == 265e6 and jc["G"] == 28e9 and jc["Tm"] == 775.0
    sg = sphc_materials.get("6061-T6").model_params("strength", "steinberg_guinan")
    assert sg["A"] == 6.5e-11 and sg["B"] == 6.2e-4
    with pytest.raises(MaterialError, match="has no eos model 'ideal_gas'; it has: sphc"):
        mat.model_params("eos", "ideal_gas")
    with pytest.raises(MaterialError, match="kind must be 'eos' or 'strength'"):
        mat.model_params("viscosity", "monaghan")
    # a returned dict is a copy
    p["c0"] = 0.0
    assert mat.model_params("eos", "sphc")["c0"] == 5328.0


def test_properties_are_a_pydantic_model_with_si_floats():
    mat = sphc_materials.get("2024-T81")
    props = mat.properties
    assert props.density == 2780.0 and props.brinell_hardness == 128.0
    assert props.youngs_modulus == 72.4e9 and props.ultimate_strength == 485e6
    # C = sqrt(E/rho) = 5.103 km/s, the C of the JSC equations (sheet finding 2)
    assert props.bar_speed == pytest.approx(math.sqrt(72.4e9 / 2780.0), rel=1e-4)
    assert props.bar_speed == 5103.0
    assert sphc_materials.get("Al").properties.brinell_hardness is not None
    assert sphc_materials.get("Ti-6Al-4V").properties.bar_speed is None
    with pytest.raises(ValidationError):
        props.density = 1.0  # frozen


def test_sources_and_tags_are_kept():
    mat = sphc_materials.get("2219-T87")
    src = mat.sources("eos", "sphc")
    assert src["c0"]["tag"] == "A" and "no Hugoniot data" in src["c0"]["source"]
    assert mat.property_sources()["density"] == {"tag": "R", "source": "MatWeb", "note": ""}
    ep = sphc_materials.get("2024-T81").sources("strength", "elastic_plastic")
    assert set(ep) == {"G", "Y0", "fracture_stress"}  # aliases resolved to parameter names


def test_every_material_and_eos_starts_quietly():
    """P(rho0, E0 = 0) = 0 exactly for every shipped material and every EOS it names;
    E0 = 0 is the reference state (rho0, T0 = 298.15 K)."""
    for name in sphc_materials.names():
        mat = sphc_materials.get(name)
        for model in mat.eos_models:
            eos = mat.create_eos(model)
            assert eos.reference_density == mat.properties.density
            p, cs, T, phase = evaluate(eos, [mat.properties.density], [0.0])
            assert p[0] == 0.0, (name, model)
            assert cs[0] > 0 and phase[0] == 0
            assert T[0] == pytest.approx(298.15, rel=1e-12)
            # and a body at rest stays at rest: the pressure has no gradient to push on
            rho = np.full(8, mat.properties.density)
            assert (evaluate(eos, rho, np.zeros(8))[0] == 0.0).all()


def test_sphc_blocks_satisfy_the_grueneisen_identity():
    for name in sphc_materials.names():
        mat = sphc_materials.get(name)
        if "sphc" in mat.eos_models:
            p = mat.model_params("eos", "sphc")
            assert p["gamma_gruen"] + p["gamma1"] == pytest.approx(p["gamma0"], abs=1e-9)
            assert p["gamma_gruen"] == mat.model_params("eos", "mie_gruneisen")["b"]


# ------------------------------------------------------------------------- search path


def _copy_as(src: Path, dst_dir: Path, new_name: str, aliases="[]") -> Path:
    text = src.read_text(encoding="utf-8")
    lines = []
    for line in text.splitlines():
        if line.startswith("name: "):
            line = f"name: {new_name}"
        elif line.startswith("aliases: "):
            line = f"aliases: {aliases}"
        lines.append(line)
    dst = dst_dir / f"{new_name.lower()}.yaml"
    dst.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return dst


def test_env_search_path_adds_and_shadows(tmp_path, monkeypatch):
    d1, d2 = tmp_path / "a", tmp_path / "b"
    d1.mkdir()
    d2.mkdir()
    _copy_as(DATA / "al6061-t6.yaml", d1, "MyAlloy", "[my-alloy]")
    shadow = _copy_as(DATA / "al.yaml", d2, "Al", "[aluminium]")
    monkeypatch.setenv(library.ENV_PATH, f"{d1}{__import__('os').pathsep}{d2}")
    library.refresh()
    assert "MyAlloy" in sphc_materials.names()
    assert sphc_materials.get("my-alloy").name == "MyAlloy"
    assert sphc_materials.get("Al").path == shadow  # the user's directory comes first
    assert library.search_dirs()[:2] == [d1, d2]


def test_entry_point_provider(tmp_path, monkeypatch):
    d = tmp_path / "third_party"
    d.mkdir()
    _copy_as(DATA / "al2219-t87.yaml", d, "ThirdPartyAlloy")
    import types

    mod = types.ModuleType("_sphc_test_material_provider")
    mod.directory = lambda: d
    monkeypatch.setitem(__import__("sys").modules, mod.__name__, mod)
    real = library.entry_points

    def fake(group):
        eps = list(real(group=group))
        if group == library.ENTRY_POINT_GROUP:
            eps.append(EntryPoint("zz_test", f"{mod.__name__}:directory", group))
        return eps

    monkeypatch.setattr(library, "entry_points", fake)
    library.refresh()
    assert "ThirdPartyAlloy" in sphc_materials.names()
    assert "Al2024-T81" in sphc_materials.names()  # the built-in library is still there


def test_broken_provider_warns_and_others_keep_working(monkeypatch):
    real = library.entry_points

    def fake(group):
        eps = list(real(group=group))
        eps.append(EntryPoint("broken", "sphc_no_such_module:data", group))
        return eps

    monkeypatch.setattr(library, "entry_points", fake)
    library.refresh()
    with pytest.warns(UserWarning, match="material entry point 'broken'"):
        names = sphc_materials.names()
    assert "Al2024-T81" in names


# ---------------------------------------------------------------------------------- CLI


def test_cli_list():
    res = CliRunner().invoke(materials_cli, ["list"])
    assert res.exit_code == 0, res.output
    for n in REQUIRED:
        assert n in res.output
    assert "sphc, mie_gruneisen, tillotson" in res.output
    js = json.loads(CliRunner().invoke(materials_cli, ["list", "--json"]).output)
    assert {r["name"] for r in js} >= set(REQUIRED) and all(r["ok"] for r in js)


def test_cli_show():
    res = CliRunner().invoke(materials_cli, ["show", "2024-T81"])
    assert res.exit_code == 0, res.output
    assert "Al2024-T81" in res.output and "sha256:" in res.output
    assert "bar_speed" in res.output and "[D]" in res.output
    res = CliRunner().invoke(materials_cli, ["show", "2024-T81", "--json"])
    data = json.loads(res.output)
    assert data["properties"]["density"] == 2780.0
    assert data["eos"]["sphc"]["c0"] == 5328.0
    assert data["source_hash"] == sphc_materials.get("2024-T81").source_hash
    res = CliRunner().invoke(materials_cli, ["show", "nope"])
    assert res.exit_code == 1 and "unknown material 'nope'" in res.output


def test_cli_validate(tmp_path):
    ok = CliRunner().invoke(materials_cli, ["validate", *map(str, SHIPPED)])
    assert ok.exit_code == 0, ok.output
    assert ok.output.count(": OK (") == len(SHIPPED)
    bad = tmp_path / "bad.yaml"
    bad.write_text((DATA / "al6061-t6.yaml").read_text().replace(
        "density:            {value: 2.70 g/cm^3", "density:            {value: 2700"))
    res = CliRunner().invoke(materials_cli, ["validate", str(bad)])
    assert res.exit_code == 1
    line = 1 + bad.read_text().splitlines().index(
        next(x for x in bad.read_text().splitlines() if x.startswith("  density:")))
    assert f"{bad}:{line}: properties.density.value: 2700 has no unit" in res.output


def test_commands_entry_point_is_the_click_group():
    assert registry.load_command("materials") is materials_cli


# --------------------------------------------------------------------- phase diagram


def test_phase_diagram_figure_is_in_the_docs():
    png = ROOT / "docs" / "figures" / "al_phase_diagram.png"
    assert png.exists() and png.stat().st_size > 20_000
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "figures/al_phase_diagram.png" in (ROOT / "docs" / "materials.md").read_text()
