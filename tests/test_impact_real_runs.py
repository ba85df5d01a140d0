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
