"""Restart from a snapshot reaches the same state as an uninterrupted run, bit for bit."""

import textwrap

import numpy as np
import pytest
from click.testing import CliRunner

from sphc_core.cli import main
from sphc_core.output import list_snapshots, read_snapshot
from sphc_core.runner import restart, run
from sphc_core.simulation import Simulation

from .helpers import deck_from

DECK = """\
    geometry: 2d
    materials:
      gas: {eos: {name: ideal_gas, gamma: 1.4}}
    bodies:
      - name: hot
        material: gas
        shape: {kind: box, lower: ["0 m", "0 m"], upper: ["1 m", "1 m"]}
        spacing: "0.05 m"
        density: "1 kg/m^3"
        pressure: "1 Pa"
    energy_sources: [{center: ["0.5 m", "0.5 m"], radius: "0.1 m", energy: "1 J"}]
    boundaries: [{kind: periodic, axis: x, lower: "0 m", upper: "1 m"}]
    run: {t_end: "0.1 s", output_steps: 10}
    """


@pytest.mark.parametrize("levels", [1, 3])
def test_restart_is_bit_identical(tmp_path, levels):
    deck = deck_from(DECK.replace("output_steps: 10}", f"output_steps: 10, step_levels: {levels}}}"))
    assert deck.run.step_levels == levels
    full = Simulation.from_deck(deck)
    run(full, tmp_path / "a", progress=False)
    snaps = list_snapshots(tmp_path / "a")
    assert len(snaps) >= 3
    middle = snaps[len(snaps) // 2]
    resumed = restart(middle)
    assert 0 < resumed.state.step < full.state.step
    run(resumed, tmp_path / "b", progress=False)
    a, b = full.state, resumed.state
    assert a.step == b.step and a.t == b.t
    for name, arr in a.arrays().items():
        np.testing.assert_array_equal(arr, b.arrays()[name], err_msg=name)
    # the final snapshots agree too
    last_a = read_snapshot(list_snapshots(tmp_path / "a")[-1]).state
    last_b = read_snapshot(list_snapshots(tmp_path / "b")[-1]).state
    np.testing.assert_array_equal(last_a.x, last_b.x)


def test_cli_restart(tmp_path):
    deck_file = tmp_path / "deck.yaml"
    deck_file.write_text(textwrap.dedent(DECK))
    r = CliRunner().invoke(main, ["run", str(deck_file), "--out", str(tmp_path / "o"),
                                  "--no-progress", "--t-end", "0.05 s"])
    assert r.exit_code == 0, r.output
    assert "done:" in r.output
    last = list_snapshots(tmp_path / "o")[-1]
    r = CliRunner().invoke(main, ["run", "--restart", str(last), "--no-progress"])
    assert r.exit_code == 0, r.output
    assert "restarting from" in r.output
    final = read_snapshot(list_snapshots(tmp_path / "o")[-1]).state
    assert abs(final.t - 0.05) < 1e-12
