"""The main job: ``sphc run`` with no deck runs the built-in Whipple shield case; an
impact run says why it stopped early and writes its pictures.

The whole default case takes minutes (docs/impact.md, "Main job"), so CI only checks
that the built-in deck is the stated case and that a few steps of it run."""

import json

import numpy as np
import pytest
from click.testing import CliRunner

from sphc_core.cli import BUILTIN_DECK_NAME, builtin_deck_text, main

from .helpers import TINY_IMPACT_DECK


@pytest.fixture
def one_thread():
    import numba

    before = numba.get_num_threads()
    numba.set_num_threads(1)
    yield
    numba.set_num_threads(before)


def _scenario():
    from sphc_core.impact.scenario import scenario_layout
    from sphc_core.yamlio import load_yaml_text

    data, locator = load_yaml_text(builtin_deck_text(), BUILTIN_DECK_NAME)
    return data, scenario_layout(data, locator)


def test_builtin_default_deck_is_the_studys_whipple_shield():
    data, layout = _scenario()
    assert data["geometry"] == "cylindrical" and layout.geometry == "cylindrical"
    p = layout.projectile
    assert p.material == "2024"
    assert p.diameter == pytest.approx(3e-3)
    assert p.velocity == pytest.approx((0.0, -7e3))
    bumper, rear = layout.walls
    assert (bumper.material, rear.material) == ("2024-T81", "2219-T87")
    assert bumper.thickness == pytest.approx(1.6e-3)
    assert rear.thickness == pytest.approx(3.2e-3)
    assert bumper.rear - rear.front == pytest.approx(0.120)   # the study's 120 mm standoff
    spec = layout.spec.savers
    assert spec.hold_rear_wall and spec.drop_bodies and spec.absorbing_boundary


def test_a_few_steps_of_the_default_deck_run(one_thread):
    from sphc_core.deck import load_deck_text
    from sphc_core.impact.hooks import impact_hooks
    from sphc_core.simulation import Simulation

    text = builtin_deck_text()
    sim = Simulation.from_deck(load_deck_text(text, BUILTIN_DECK_NAME))
    hooks = impact_hooks(sim, deck_text=text)
    assert hooks is not None and hooks.savers is not None and hooks.layout is not None
    rear = sim.state.body == hooks.monitor.wall.body
    assert not sim.state.active[rear].any()          # the rear wall waits on hold
    x0 = sim.state.x.copy()
    for _ in range(3):
        sim.step()
        assert not hooks.on_step(sim)
    st = sim.state
    assert st.step == 3 and st.t > 0 and np.isfinite(st.x).all()
    moved = np.abs(st.x - x0).max(axis=1) > 0
    projectile = st.body == 0
    assert moved[projectile].all() and not moved[rear].any()


def test_sod_is_still_an_example_deck(tmp_path):
    from pathlib import Path

    from sphc_core.deck import load_deck

    deck = load_deck(Path(__file__).parents[1] / "examples" / "sod_1d.yaml")
    assert deck.geometry == "1d" and [b.name for b in deck.bodies] == ["left", "right"]


def test_a_run_stopped_by_the_savers_says_so(tmp_path, one_thread):
    # bug: with --t-end too short for the projectile to reach the (held) wall, the savers
    # dropped it, nothing was left active, and the run stopped a few steps early with
    # "held" and no reason given
    # (the global step: the savers look for bodies to drop every 10 steps, and 10 common
    # steps of the impact default's three levels end after this t_end)
    deck = tmp_path / "tiny.yaml"
    deck.write_text(TINY_IMPACT_DECK.replace("run: {", "run: {step_levels: 1, "))
    out = tmp_path / "out"
    result = CliRunner().invoke(main, ["run", str(deck), "--t-end", "0.05 us", "--out", str(out),
                                       "--no-progress", "--no-pictures"])
    assert result.exit_code == 0, result.output
    verdict = next(line for line in result.output.splitlines() if line.startswith("verdict:"))
    assert verdict.startswith("verdict: held at t = ")
    assert "stopped early: nothing left active" in verdict
    evidence = json.loads((out / "failure.json").read_text())
    assert evidence["stopped_early"] and "parked every particle" in evidence["stop_reason"]
    assert json.loads((out / "savers.json").read_text())["dropped"]


def test_a_full_impact_run_writes_pictures_and_says_where(tmp_path, one_thread):
    deck = tmp_path / "tiny.yaml"
    deck.write_text(TINY_IMPACT_DECK)
    out = tmp_path / "out"
    result = CliRunner().invoke(main, ["run", str(deck), "--t-end", "0.2 us", "--out", str(out),
                                       "--no-progress"])
    assert result.exit_code == 0, result.output
    assert "stopped early" not in result.output
    for name in ("final_state.png", "snapshots.gif", "limit_plot.png", "failure.json"):
        assert (out / name).stat().st_size > 500, name
        assert str(out / name) in result.output
    from PIL import Image

    with Image.open(out / "final_state.png") as im:
        assert im.size[0] > 300
    with Image.open(out / "snapshots.gif") as im:
        assert im.n_frames == len(list(out.glob("snap_*.h5")))
