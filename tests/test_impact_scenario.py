"""Impact scenarios: expansion into ordinary deck sections, the particle-size rule, the
layout of single, Whipple and oblique 3-D set-ups, and errors that point at scenario.*."""

import math
import textwrap
import warnings

import numpy as np
import pytest

from sphc_core.deck import load_deck_text
from sphc_core.errors import ConfigError
from sphc_core.impact.failure import TargetWall
from sphc_core.impact.scenario import (
    ResolutionSpec,
    ScenarioWarning,
    projectile_particles,
    scenario_layout,
    with_projectile,
)
from sphc_core.simulation import Simulation
from sphc_core.yamlio import load_yaml_text

LINEAR = '{eos: {name: linear, rho0: "2.7 g/cm^3", bulk_modulus: "70 GPa"}}'

SINGLE = textwrap.dedent(f"""\
    geometry: cylindrical
    materials:
      al: {LINEAR}
    scenario:
      projectile: {{material: al, diameter: "1 mm", velocity: "7 km/s"}}
      walls:
        - {{name: plate, material: al, thickness: "2 mm", radius: "4 mm"}}
      resolution: {{wall_particles: 16}}
    output: {{snapshots: false}}
    """)

WHIPPLE = textwrap.dedent("""\
    geometry: cylindrical
    scenario:
      projectile: {material: "2024", diameter: "5 mm", velocity: "7 km/s"}
      walls:
        - {material: 2024-T81, thickness: "1.6 mm", radius: "20 mm", particles: 9}
        - {material: 2219-T87, thickness: "3.2 mm", radius: "20 mm", standoff: "120 mm",
           particles: 15}
    """)


def load(text, file="deck.yaml"):
    with warnings.catch_warnings():
        warnings.simplefilter("error", ScenarioWarning)
        return load_deck_text(text, file)


def test_single_wall_expands_into_bodies_materials_and_run():
    deck = load(SINGLE)
    assert [b.name for b in deck.bodies] == ["projectile", "plate"]
    proj, plate = deck.bodies
    assert plate.shape.kind == "box"
    assert plate.shape.lower == [0.0, -2e-3] and plate.shape.upper == [4e-3, 0.0]
    assert plate.spacing == pytest.approx(2e-3 / 16)
    assert proj.velocity == [0.0, -7000.0]
    # 1 mm / (0.8 * 0.125 mm) = 10 particles across: ratio 0.8
    assert proj.spacing == pytest.approx(1e-4)
    assert proj.shape.center[1] - proj.shape.radius > 2.4 * plate.spacing   # starts apart
    assert deck.run.t_end > 10e-6
    assert "1 mm al sphere at 7 km/s" in deck.title


@pytest.mark.parametrize("sph, expected", [
    ("", 0.1), ("sph: {h_growth_limit: 0.2}\n", 0.2), ("sph: {h_growth_limit: null}\n", None),
    ("sph: {h_factor: 1.3}\n", 0.1)])
def test_impact_scenarios_cap_the_growth_of_h_unless_the_deck_says_otherwise(sph, expected):
    deck = load(SINGLE + sph)
    assert deck.sph.h_growth_limit == expected


@pytest.mark.parametrize("sph, expected", [
    ("", "continuity"), ("sph: {h_evolution: density}\n", "density"),
    ("sph: {h_growth_limit: 0.2}\n", "continuity")])
def test_impact_scenarios_move_h_with_the_continuity_rate_unless_the_deck_says_otherwise(
        sph, expected):
    deck = load(SINGLE + sph)
    assert deck.sph.h_evolution == expected
    assert deck.sph.h_density_band == 1.5


@pytest.mark.parametrize("extra, levels", [
    ("", 3),                                                   # the impact default
    ("run: {step_levels: 1}\n", 1),                            # the global step, asked for
    ("run: {step_levels: 4}\n", 4),
    ("run: {dt_fixed: '1 ns'}\n", 1),                          # what block steps refuse:
    ("viscosity: {name: monaghan, switch: balsara}\n", 1),     # the default steps aside
    ("solid: {formulation: vsp}\n", 1)])
def test_impact_scenarios_take_block_time_steps_unless_the_deck_cannot(extra, levels):
    """Three block time-step levels by default (the study-resolution searches give the
    global step's limits with them: docs/impact.md, session 12); a deck that sets
    run.step_levels, or uses what block steps refuse, gets what it asks for, and a run
    block without t_end still gets the scenario's end time."""
    deck = load(SINGLE + extra)
    assert deck.run.step_levels == levels
    assert deck.run.t_end == pytest.approx(load(SINGLE).run.t_end)
    if "switch" not in extra:  # (the switch needs a material with strength)
        Simulation.from_deck(deck)  # and it runs as set up: no refusal


def test_an_end_time_before_the_projectile_reaches_the_last_wall_is_warned_about():
    """examples/whipple.yaml ends at 40 us: at 7 km/s the projectile needs 17 us to the rear
    wall, at 3 km/s 40.7 us, so a search at 3 km/s with it only ever finds 'held'."""
    slow = WHIPPLE.replace('velocity: "7 km/s"', 'velocity: "3 km/s"') + 'run: {t_end: "40 us"}\n'
    with pytest.warns(ScenarioWarning, match=r"run.t_end = 40 us ends before the projectile "
                      r"reaches the last wall \(40.7"):
        load_deck_text(slow, "deck.yaml")
    load(WHIPPLE + 'run: {t_end: "40 us"}\n')  # 7 km/s: no warning (load makes it an error)
    load(WHIPPLE.replace('velocity: "7 km/s"', 'velocity: "3 km/s"'))  # the scenario's t_end


def test_single_wall_particles_are_rings_at_positive_radius_with_the_right_mass():
    sim = Simulation.from_deck(load(SINGLE))
    st = sim.state
    assert (st.x[:, 0] > 0).all()
    proj = st.body == 0
    assert st.m[proj].sum() == pytest.approx(4 / 3 * math.pi * 0.5e-3**3 * 2700, rel=0.03)
    plate = st.body == 1
    assert st.m[plate].sum() == pytest.approx(math.pi * 4e-3**2 * 2e-3 * 2700, rel=1e-9)
    assert len(np.unique(st.x[plate, 1].round(12))) == 16
    wall = TargetWall.from_deck(sim.deck)
    assert (wall.body, wall.front, wall.rear, wall.radius) == (1, 0.0, -2e-3, 4e-3)


def test_whipple_layout_uses_library_materials_and_standoffs():
    data, locator = load_yaml_text(WHIPPLE, "whipple.yaml")
    layout = scenario_layout(data, locator)
    bumper, rear = layout.walls
    assert (bumper.name, rear.name) == ("bumper", "rear_wall")
    assert rear.front == pytest.approx(-1.6e-3 - 120e-3)
    assert rear.rear == pytest.approx(-1.6e-3 - 120e-3 - 3.2e-3)
    assert (bumper.particles, rear.particles) == (9, 15)
    assert 0.6 <= layout.projectile.size_ratio <= 1.0
    deck = load(WHIPPLE)
    assert {k: m.library for k, m in deck.materials.items()} == \
        {"2024": "2024", "2024-T81": "2024-T81", "2219-T87": "2219-T87"}
    assert TargetWall.from_deck(deck).body == 2


def test_oblique_impact_in_3d_aims_at_the_axis():
    text = textwrap.dedent(f"""\
        geometry: 3d
        materials: {{al: {LINEAR}}}
        scenario:
          projectile: {{material: al, diameter: "1 mm", velocity: "5 km/s", obliquity: 30}}
          walls: [{{material: al, thickness: "1 mm", radius: "3 mm"}}]
          resolution: {{wall_particles: 5}}
        """)
    deck = load(text)
    proj, wall = deck.bodies
    v = np.array(proj.velocity)
    assert v == pytest.approx([5000 * math.sin(math.pi / 6), -5000 * math.cos(math.pi / 6), 0])
    c = np.array(proj.shape.center)
    # flying straight on, the centre passes (0, radius, 0): where the sphere touches y = 0
    s = (c[1] - 0.5e-3) / -v[1]
    assert c + s * v == pytest.approx([0.0, 0.5e-3, 0.0], abs=1e-12)
    assert wall.shape.kind == "cylinder" and wall.shape.radius == 3e-3


def test_the_size_rule_and_its_warning():
    res = ResolutionSpec()
    n, ratio, msg = projectile_particles(1e-3, 0.125e-3, res)
    assert (n, msg) == (10, None) and ratio == pytest.approx(0.8)
    n, ratio, msg = projectile_particles(0.3e-3, 0.125e-3, res)
    assert n == 6 and ratio == pytest.approx(0.4) and "outside the band" in msg
    small = SINGLE.replace('diameter: "1 mm"', 'diameter: "0.3 mm"')
    with pytest.warns(ScenarioWarning, match=r"ratio 0\.400 is outside the band \[0\.6, 1\.0\]"):
        load_deck_text(small, "deck.yaml")


def test_with_projectile_changes_only_the_projectile():
    data, _ = load_yaml_text(SINGLE, "d.yaml")
    new = with_projectile(data, diameter=0.5e-3, speed=3e3)
    assert new["scenario"]["projectile"]["diameter"] == "0.00050000000000000001 m"
    assert new["scenario"]["projectile"]["velocity"] == "3000 m/s"
    assert data["scenario"]["projectile"]["diameter"] == "1 mm"


@pytest.mark.parametrize("old,new,expected", [
    ('diameter: "1 mm"', 'diamter: "1 mm"', ["deck.yaml:5:", "scenario.projectile.diamter",
                                              "unknown key"]),
    ('thickness: "2 mm"', "thickness: 2", ["deck.yaml:7:", "scenario.walls.0.thickness",
                                          "has no unit"]),
    ('velocity: "7 km/s"}', 'velocity: "7 km/s", obliquity: 20}',
     ["deck.yaml:5:", "scenario.projectile.obliquity", "needs geometry 3d"]),
    ("geometry: cylindrical", "geometry: 1d", ["deck.yaml:1:", "geometry", "cylindrical, 3d or 2d"]),
    ('velocity: "7 km/s"}', 'velocity: 7}', ["deck.yaml:5:", "scenario.projectile.velocity: 7 has no unit"]),
    ('radius: "4 mm"}', 'radius: "4 mm", colour: red}',
     ["deck.yaml:7:", "scenario.walls.0.colour: unknown key; allowed keys here: name, material"]),
    ('radius: "4 mm"}', 'radius: "4 mm"}\n    - {material: al, thickness: "1 mm", radius: "4 mm"}',
     ["deck.yaml:8:", "scenario.walls.1.standoff: missing"]),
])
def test_errors_name_file_line_and_scenario_field(old, new, expected):
    assert old in SINGLE
    with pytest.raises(ConfigError) as info:
        load_deck_text(SINGLE.replace(old, new), "deck.yaml")
    text = str(info.value)
    for fragment in expected:
        assert fragment in text, text


def test_a_scenario_deck_may_not_also_list_bodies():
    text = SINGLE + textwrap.dedent("""\
        bodies:
          - {name: x, material: al, shape: {kind: sphere, center: ["0 m", "0 m"], radius: "1 mm"},
             spacing: "0.1 mm"}
        """)
    with pytest.raises(ConfigError, match="deck.yaml:10: bodies: a deck with 'scenario'"):
        load_deck_text(text, "deck.yaml")


def test_with_projectile_keeps_the_direction_of_a_velocity_vector():
    text = SINGLE.replace('velocity: "7 km/s"', 'velocity: ["0 km/s", "-7 km/s"]')
    data, _ = load_yaml_text(text, "d.yaml")
    new = with_projectile(data, speed=3e3)
    assert new["scenario"]["projectile"]["velocity"] == ["0 m/s", "-3000 m/s"]
    deck = load(text)
    assert deck.bodies[0].velocity == [0.0, -7000.0]
