"""Run-time savers do not change the result: a coarse two-wall impact (linear EOS, 2-D
cylindrical) run with each saver, and with all three, gives the same verdict and the same
rear-wall loading (momentum and kinetic energy taken up by the rear wall) as without."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as hs

from sphc_core.impact.failure import FailureMonitor
from sphc_core.impact.savers import Savers, held_back
from sphc_core.impact.scenario import SaverSpec
from sphc_core.runner import run
from sphc_core.simulation import Simulation

from .helpers import deck_from

DECK = """\
    geometry: cylindrical
    materials:
      al: {eos: {name: linear, rho0: "2.7 g/cm^3", bulk_modulus: "70 GPa"}}
    scenario:
      projectile: {material: al, diameter: "1 mm", velocity: "4 km/s"}
      walls:
        - {name: bumper, material: al, thickness: "0.5 mm", radius: "2.5 mm"}
        - {name: rear_wall, material: al, thickness: "1 mm", radius: "2.5 mm", standoff: "2 mm"}
      resolution: {wall_particles: 3, min_projectile_particles: 4}
      t_end: "1.6 us"
    output: {snapshots: false}
    """


@pytest.fixture(scope="module")
def one_thread():
    import numba

    before = numba.get_num_threads()
    numba.set_num_threads(1)   # tiny runs: threads only cost here
    yield
    numba.set_num_threads(before)


def with_levels(levels: int) -> str:
    """The deck with ``levels`` block time-step levels (1: the global step; the scenario's
    t_end)."""
    return DECK.replace("    output:", f"    run: {{step_levels: {levels}}}\n    output:")


def run_with(spec: SaverSpec | None, levels: int = 1):
    sim = Simulation.from_deck(deck_from(with_levels(levels)))
    assert sim.deck.run.step_levels == levels
    monitor = FailureMonitor.for_simulation(sim)
    savers = Savers(sim, spec) if spec is not None else None

    def on_step(s):
        if savers is not None:
            savers(s)
        return False

    run(sim, progress=False, write=False, on_step=on_step)
    st = sim.state
    rear = st.body == monitor.wall.body
    loading = {"momentum": float((st.m[rear] * st.v[rear, 1]).sum()),
               "kinetic": float(0.5 * (st.m[rear] * (st.v[rear] ** 2).sum(axis=1)).sum())}
    return monitor.final(st).verdict, loading, savers


@pytest.fixture(scope="module", params=[1, 3], ids=["global_step", "block_steps"])
def baseline(request, one_thread):
    """The run without savers, with the global step and with block time steps (with both
    the savers give the same rear-wall loading to the last bit: parked particles end their
    step with everyone and wake with the state they were parked with)."""
    return request.param, run_with(None, request.param)


def test_the_rear_wall_is_loaded_in_the_baseline(baseline):
    _, (_, loading, _) = baseline
    assert loading["momentum"] < 0 and loading["kinetic"] > 0


@pytest.mark.parametrize("which", ["hold_rear_wall", "drop_bodies", "absorbing_boundary", "all"])
def test_saver_keeps_verdict_and_rear_wall_loading(baseline, which):
    flags = {k: which in (k, "all") for k in ("hold_rear_wall", "drop_bodies", "absorbing_boundary")}
    spec = SaverSpec(**flags, margin="0.1 mm")
    levels, (base_verdict, base_loading, _) = baseline
    verdict, loading, savers = run_with(spec, levels)
    assert verdict == base_verdict
    for key in loading:
        assert loading[key] == pytest.approx(base_loading[key], rel=1e-6), key
    log = savers.log
    if which == "all":
        return
    # the saver did something in this run
    if flags["hold_rear_wall"]:
        assert log.held_particles > 0 and log.woken_at is not None
    if flags["drop_bodies"]:
        assert log.dropped
    # absorbing: in this deck no particle ever both leaves the region and loses its last
    # neighbour within 1.6 us (variable h keeps expanding debris in reach), so nothing is
    # absorbed; the rule is checked on constructed particles below. With the earlier rule
    # (absorbed on leaving the region) the loading here differed by 0.07% once the axis
    # clearance changed the debris paths, and by more at 2.4 us: an absorbed particle that
    # still has neighbours changes the run.


def test_absorbing_boundary_takes_only_particles_that_cannot_act_any_more(one_thread):
    """A particle is absorbed once it is outside the region, moving outwards and out of
    every active particle's kernel reach; not while it still touches something or is
    coming back."""
    sim = Simulation.from_deck(deck_from(DECK))
    savers = Savers(sim, SaverSpec(hold_rear_wall=False, drop_bodies=False,
                                   absorbing_boundary=True, margin="0.1 mm"))
    st = sim.state
    lo, hi = savers.region
    reach = savers.support * st.h.max()
    edge = np.flatnonzero(st.x[:, 0] == st.x[:, 0].max())[0]   # an outer particle of a wall
    lone, touching, returning = 0, edge, 1
    st.x[lone] = [hi[0] + 10 * reach, 0.5 * (lo[1] + hi[1])]
    st.v[lone] = [100.0, 0.0]
    st.x[touching, 0] = hi[0] + 1e-6          # just outside, its wall neighbours in reach
    st.v[touching] = [100.0, 0.0]
    st.x[returning] = [hi[0] + 10 * reach, lo[1]]
    st.v[returning] = [-100.0, 0.0]
    savers(sim)
    assert not st.active[lone] and savers.absorbed[lone]
    assert st.active[touching] and st.active[returning]
    assert savers.log.absorbed_particles == 1


def test_parked_particles_keep_their_state(one_thread):
    sim = Simulation.from_deck(deck_from(DECK))
    savers = Savers(sim, SaverSpec(drop_bodies=False, absorbing_boundary=False))
    held = savers.held.copy()
    h0, rho0 = sim.state.h[held].copy(), sim.state.rho[held].copy()
    for _ in range(5):
        sim.step()
        savers(sim)
    assert savers.held.any()
    np.testing.assert_array_equal(sim.state.h[held], h0)
    np.testing.assert_array_equal(sim.state.rho[held], rho0)
    assert not sim.state.active[held].any()


def test_savers_attached_after_a_restart_adopt_the_held_wall(one_thread):
    sim = Simulation.from_deck(deck_from(DECK))
    first = Savers(sim, SaverSpec(drop_bodies=False, absorbing_boundary=False))
    held = first.held.copy()
    sim.step()
    first(sim)
    again = Savers(sim, SaverSpec(drop_bodies=False, absorbing_boundary=False))  # as on restart
    np.testing.assert_array_equal(again.held, held)
    h0 = sim.state.h[held].copy()
    sim.step()
    again(sim)
    np.testing.assert_array_equal(sim.state.h[held], h0)


@settings(max_examples=60, deadline=None)
@given(seed=hs.integers(0, 2**31 - 1), dim=hs.sampled_from([2, 3]),
       n_out=hs.integers(1, 12), n_stay=hs.integers(1, 60))
def test_held_back_keeps_exactly_the_leaving_particles_a_staying_one_reaches(
        seed, dim, n_out, n_stay):
    """The absorbing boundary holds a leaving particle i back while any staying j is within
    the kernel's reach of the pair, |x_i - x_j| < (support / 2)(h_i + h_j): the numba loop
    against every pair's distance, h spread over two decades (long-h vapour among them)."""
    rng = np.random.default_rng(seed)
    n = n_out + n_stay
    x = rng.uniform(0.0, 1.0, (n, dim))
    h = 10.0 ** rng.uniform(-2.0, 0.0, n)
    leaving, staying = np.arange(n_out), np.arange(n_out, n)
    out = np.ones(n, dtype=bool)
    held_back(x, h, leaving, staying, 1.0, out)
    d = np.sqrt(((x[leaving, None, :] - x[None, staying, :]) ** 2).sum(axis=2))
    reached = (d < 1.0 * (h[leaving, None] + h[None, staying])).any(axis=1)
    assert np.array_equal(out[leaving], ~reached)
    assert out[staying].all()
