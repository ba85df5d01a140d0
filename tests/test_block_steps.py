"""Block time steps (``run.step_levels``): each particle steps with dt, 2 dt, ... up to
2^(levels - 1) dt, the longest its own stable step allows, all in step at the end of each
common step. Checked against the exact Sod solution and the global step, for conservation,
for a solid at rest, for restarts, and the pieces (the rows of the lists, the neighbour rule)
against brute force."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st_

from sphc_core.errors import ConfigError
from sphc_core.exact import l1_error, locate_shock
from sphc_core.neighbours import find_neighbours, force_lists, rows_and_neighbours, rows_subset
from sphc_core.simulation import Simulation
from sphc_core.sph import limit_step_ratio

from .helpers import deck_from, gas_block_deck
from .test_neighbours import FAST, particle_sets
from .test_shock_tubes import SOD, sod_deck


def with_levels(deck, levels: int):
    return deck.model_copy(update={"run": deck.run.model_copy(update={"step_levels": levels})})


def totals(sim):
    st = sim.state
    ke = 0.5 * np.sum(st.m * np.sum(st.v**2, axis=1))
    return np.sum(st.m[:, None] * st.v, axis=0), ke + np.sum(st.m * st.e)


@pytest.fixture(scope="module")
def sod_runs():
    """Sod at 400 particles (equal masses: the low-density side has 8 times the spacing, so
    its particles may take longer steps), with the global step and with three levels."""
    runs = {}
    for levels in (1, 3):
        sim = Simulation.from_deck(with_levels(sod_deck(400), levels))
        p0, e0 = totals(sim)
        sim.run()
        runs[levels] = (sim, p0, e0)
    return runs


def test_sod_with_block_steps_matches_the_exact_solution(sod_runs):
    sim, _, _ = sod_runs[3]
    st = sim.state
    x = st.x[:, 0]
    l1 = l1_error(x, st.rho, lambda xx: SOD.sample(xx, 0.2)[0], x_range=(-0.5, 0.5))
    # the global step's acceptance (issue 2): L1 below 1.5 % of the left density
    assert l1 < 0.015
    # the shock where the exact one is, within 2 % (as the global step's shock tubes)
    shock = locate_shock(x, st.rho, 0.125, SOD.rho_star_right, undisturbed_side="right")
    assert shock == pytest.approx(SOD.right_shock_speed * 0.2, rel=0.02)
    # the undisturbed low-density gas (8 times the spacing, a ninth of the particles) takes
    # the longest steps, and the run fewer particle steps than the global one (measured 0.85)
    ahead = x > shock + 0.05
    assert np.all(st.extra["step_ticks"][ahead] == 4)
    assert sim.particle_steps < 0.9 * sod_runs[1][0].particle_steps


def test_block_steps_conserve_momentum_to_round_off_and_energy_closely(sod_runs):
    """Every pair is kicked on its shorter-stepping particle's schedule, with the same
    weight on both sides (``sph.pair_kicks``), so momentum is exchanged exactly: round-off,
    as with the global step (before the pair kicks, session 12: 7.2e-5 of the scale below).
    Energy to the integrator's order: measured 2.9e-6 (the global step 2.1e-6)."""
    sim, p0, e0 = sod_runs[3]
    p1, e1 = totals(sim)
    # the tube's momentum scale: the left gas's mass times its sound speed
    scale = 0.8 * np.sqrt(1.4)
    assert abs(p1[0] - p0[0]) < 1e-12 * scale
    assert abs(e1 - e0) < 3e-5 * e0
    glob, gp0, ge0 = sod_runs[1]
    gp1, ge1 = totals(glob)
    assert abs(gp1[0] - gp0[0]) < 1e-12 * scale  # the global step: round-off


def impact_blocks(levels: int):
    """A 2024-T81 block hitting another at 3 km/s, 2-D planar, tensor formulation: strength,
    artificial stress, and the flyer's finer particles and the shocked ones on shorter
    steps than the resting target's."""
    return with_levels(deck_from("""\
        geometry: 2d
        materials:
          al: {library: 2024-T81}
        bodies:
          - {name: flyer, material: al, shape: {kind: box, lower: ["0 m", "1.05 mm"],
             upper: ["1 mm", "1.5 mm"]}, spacing: "0.05 mm", velocity: ["0 m/s", "-3 km/s"]}
          - {name: target, material: al, shape: {kind: box, lower: ["-1 mm", "0 m"],
             upper: ["2 mm", "1 mm"]}, spacing: "0.1 mm"}
        run: {t_end: "0.3 us"}
        output: {snapshots: false}
        """), levels)


def test_a_solid_impact_with_block_steps_conserves_momentum_to_round_off():
    sim = Simulation.from_deck(impact_blocks(3))
    p0 = sim.state.total_momentum()
    scale = float((sim.state.m[:, None] * np.abs(sim.state.v)).sum())
    levels_seen = set()
    while not sim.done():
        sim.step()
        levels_seen.update(np.unique(sim.state.extra["step_ticks"]).tolist())
    assert len(levels_seen) > 1  # the particles did step differently
    p1 = sim.state.total_momentum()
    assert np.all(np.abs(p1 - p0) <= 1e-12 * scale), (p1 - p0) / scale


def test_a_solid_at_rest_stays_at_rest_with_block_steps():
    deck = with_levels(deck_from("""\
        geometry: 2d
        materials:
          al: {library: 2024-T81}
        bodies:
          - {name: block, material: al, shape: {kind: box, lower: ["0 m", "0 m"],
             upper: ["2 mm", "1 mm"]}, spacing: "0.1 mm"}
        run: {t_end: "1 s", max_steps: 200}
        output: {snapshots: false}
        """), 3)
    sim = Simulation.from_deck(deck)
    sim.run()
    c0 = 5328.0
    assert np.abs(sim.state.v).max() < 1e-9 * c0
    assert sim.state.step == 200


def solid_block(extra: str = ""):
    return deck_from(f"""\
        geometry: 2d
        materials:
          al: {{library: 2024-T81}}
        bodies:
          - {{name: block, material: al, shape: {{kind: box, lower: ["0 m", "0 m"],
             upper: ["1 mm", "1 mm"]}}, spacing: "0.1 mm"}}
        run: {{t_end: "1 us"}}
        {extra}
        output: {{snapshots: false}}
        """)


@pytest.mark.parametrize("deck, named", [
    (lambda: gas_block_deck(run="t_end: '1 s', dt_fixed: '1 ms'"), "run.dt_fixed"),
    (lambda: solid_block("viscosity: {name: monaghan, switch: balsara}"), "viscosity switch"),
    (lambda: solid_block("solid: {formulation: vsp}"), "solid.formulation: vsp"),
])
def test_what_block_steps_refuse_is_named(deck, named):
    with pytest.raises(ConfigError, match="run.step_levels: 3") as err:
        Simulation.from_deck(with_levels(deck(), 3))
    assert named in str(err.value)


@settings(FAST, max_examples=40)
@given(particle_sets(max_n=120), st_.integers(0, 2**32 - 1))
def test_rows_subset_keeps_exactly_the_chosen_rows(case, seed):
    x, h, support, active, _ = case
    nl = find_neighbours(x, h, support, active)
    keep = np.random.default_rng(seed).random(x.shape[0]) < 0.4
    sub = rows_subset(nl, keep)
    for i in range(x.shape[0]):
        got = sub.indices[sub.offsets[i]:sub.offsets[i + 1]]
        want = nl.indices[nl.offsets[i]:nl.offsets[i + 1]] if keep[i] else []
        np.testing.assert_array_equal(got, want)


@settings(FAST, max_examples=40)
@given(particle_sets(max_n=120), st_.integers(0, 2**32 - 1))
def test_force_lists_hold_every_pair_with_a_due_particle_once_from_each_side(case, seed):
    """The force loops' lists of a substep (``neighbours.force_lists``) against brute force:
    a due row keeps its whole list, a halo row in mid-step only its due neighbours, every
    other row is empty; so every pair with a due particle is in the lists from both sides
    (what ``sph.pair_kicks`` needs to kick both)."""
    x, h, support, active, _ = case
    nl = find_neighbours(x, h, support, active)
    n = x.shape[0]
    due = np.random.default_rng(seed).random(n) < 0.3
    halo = rows_and_neighbours(nl, due, None)
    forces = force_lists(nl, due, halo, None)
    for i in range(n):
        got = forces.indices[forces.offsets[i]:forces.offsets[i + 1]]
        mine = nl.indices[nl.offsets[i]:nl.offsets[i + 1]]
        want = mine if due[i] else (mine[due[mine]] if halo[i] else mine[:0])
        np.testing.assert_array_equal(got, want)
    pairs = {(i, int(j)) for i in range(n)
             for j in forces.indices[forces.offsets[i]:forces.offsets[i + 1]]}
    assert all((j, i) in pairs for i, j in pairs)


@settings(FAST, max_examples=40)
@given(particle_sets(max_n=120), st_.integers(0, 2**32 - 1))
def test_neighbour_rule_leaves_no_pair_more_than_a_factor_two_apart(case, seed):
    x, h, support, active, _ = case
    nl = find_neighbours(x, h, support, active)
    n = x.shape[0]
    before = 2 ** np.random.default_rng(seed).integers(0, 5, n)
    ticks = before.astype(np.int64).copy()
    limit_step_ratio(ticks, np.arange(n), nl.offsets, nl.indices, n)
    assert np.all(ticks <= before)
    assert np.all((ticks & (ticks - 1)) == 0)  # still powers of two
    for i in range(n):
        js = nl.indices[nl.offsets[i]:nl.offsets[i + 1]]
        assert np.all(ticks[i] <= 2 * ticks[js])
    # and it only shortens what it must: without neighbours nothing changes
    lonely = np.diff(nl.offsets) == 0
    np.testing.assert_array_equal(ticks[lonely], before[lonely])
