"""Real impact runs end to end (issue 7 acceptance 1-2, coarse): scenario deck, library
materials (sphc EOS, strength), tensor solid stage, 2-D cylindrical, failure monitor.

The 2 mm 2024-T81 plate of the study at 8 particles across (the study's runs use 16 and
34: examples/single_wall_950.yaml, single_wall_4600.yaml; docs/impact.md has those).
At 7 km/s the five single-wall equations put the critical diameter at 0.40-0.77 mm, so a
1 mm 6061-T6 sphere must perforate; a 0.2 mm sphere at 3 km/s (d_crit of the equations
0.6-1.1 mm there) must leave the plate intact."""

from __future__ import annotations

import pytest

from sphc_core.impact.sweep import Case, DeckRunner

DECK = """
title: coarse single wall
geometry: cylindrical
scenario:
  projectile: {material: 6061-T6, diameter: "1 mm", velocity: "7 km/s"}
  walls:
    - {name: plate, material: 2024-T81, thickness: "2 mm", radius: "5 mm"}
  resolution: {wall_particles: 8, min_projectile_particles: 4}
  t_end: "8 us"
output: {snapshots: false}
"""


@pytest.fixture(scope="module", params=[1, 3], ids=["global_step", "block_steps"])
def runner(request, tmp_path_factory):
    """The deck with the global step and with block time steps (three levels)."""
    deck = DECK + f'run: {{t_end: "8 us", step_levels: {request.param}}}\n'
    return DeckRunner(deck, "coarse_single_wall.yaml", str(tmp_path_factory.mktemp("runs")),
                      threads=1)


def test_one_mm_sphere_at_7_km_s_perforates(runner):
    result = runner(Case(velocity=7000.0, diameter=1e-3))
    assert not result.error, result.error
    assert result.verdict == "perforated"
    assert result.failed


def test_small_slow_sphere_leaves_the_plate_intact(runner):
    result = runner(Case(velocity=3000.0, diameter=0.2e-3))
    assert not result.error, result.error
    assert result.verdict in ("held", "incipient_spall")
    assert not result.failed


def test_coarse_single_wall_search_at_7_km_s_lies_inside_the_equations_envelope(tmp_path):
    """Issue 7 acceptance 3, coarse: the ballistic-limit search at 7 km/s on the study's
    plate at 16 particles across (``examples/single_wall_950.yaml``, the impact defaults)
    converges inside the envelope of the five single-wall equations at that speed
    (0.0402-0.0770 cm with the study's materials). Session 14 measured 0.0581 cm in 6
    runs (docs/impact.md); the study-resolution deck gives 0.0475 cm (13.5 min, not
    here)."""
    import json
    from pathlib import Path

    import numba
    from click.testing import CliRunner

    from sphc_core.cli import main
    from sphc_models.penetration import presets
    from sphc_models.penetration.single_wall import SINGLE_WALL_EQUATIONS

    deck = Path(__file__).resolve().parents[1] / "examples" / "single_wall_950.yaml"
    before = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        result = CliRunner().invoke(main, [
            "ballistic-limit", str(deck), "--velocities", "7 km/s", "--workers", "1",
            "--out", str(tmp_path), "--no-progress", "--no-plot"])
    finally:
        numba.set_num_threads(before)
    assert result.exit_code == 0, result.output
    row = json.loads((tmp_path / "ballistic_limit.json").read_text())["rows_si"][0]
    assert row["status"] == "converged" and row["consistent"]
    p = presets.get_preset("study")
    limits = [eq.critical_diameter(7e3, p.single_wall.thickness, p.single_wall_projectile,
                                   p.single_wall.wall) for eq in SINGLE_WALL_EQUATIONS.values()]
    assert len(limits) == 5
    assert min(limits) < row["d_crit"] < max(limits)
