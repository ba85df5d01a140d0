"""The failure detector on constructed particle sets (no simulation): a drilled-through
plate with debris beyond it, a detached rear slab, an intact dented plate, a cracked but
attached rear layer; cylindrical and 3-D."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st_h

from sphc_core.impact.failure import FailureMonitor, TargetWall, Verdict, assess, hole_diameter
from sphc_core.impact.scenario import FailureSpec
from sphc_core.impact.states import MaterialState, material_states
from sphc_core.state import ParticleState

DX = 1e-4           # m, wall spacing
ROWS = 16           # particles across the 2 mm... here 1.6 mm wall
RADIUS_CELLS = 30   # plate radius in spacings
RHO = 2780.0
WALL, PROJECTILE = 1, 0


def plate_points(dim: int) -> np.ndarray:
    """Cell-centre lattice of a plate with front face y = 0, rear y = -ROWS*DX."""
    y = -(np.arange(ROWS) + 0.5) * DX
    if dim == 2:
        r = (np.arange(RADIUS_CELLS) + 0.5) * DX
        gr, gy = np.meshgrid(r, y, indexing="ij")
        return np.stack([gr.ravel(), gy.ravel()], axis=1)
    lat = (np.arange(-RADIUS_CELLS, RADIUS_CELLS) + 0.5) * DX
    gx, gy, gz = np.meshgrid(lat, y, lat, indexing="ij")
    pts = np.stack([gx.ravel(), gy.ravel(), gz.ravel()], axis=1)
    return pts[np.hypot(pts[:, 0], pts[:, 2]) < RADIUS_CELLS * DX]


def make_state(wall_pts: np.ndarray, debris_pts: np.ndarray | None = None,
               debris_velocity=None) -> ParticleState:
    dim = wall_pts.shape[1]
    debris_pts = np.zeros((0, dim)) if debris_pts is None else debris_pts
    pts = np.concatenate([debris_pts, wall_pts])
    st = ParticleState.empty(len(pts), dim)
    st.x[:] = pts
    vol = DX**dim
    ring = 2 * np.pi * np.abs(pts[:, 0]) if dim == 2 else 1.0
    st.m[:] = RHO * vol * ring
    st.h[:] = 1.2 * DX
    st.rho[:] = RHO
    st.body[: len(debris_pts)] = PROJECTILE
    st.body[len(debris_pts):] = WALL
    if debris_velocity is not None:
        st.v[: len(debris_pts)] = debris_velocity
    return st


def target(dim: int) -> TargetWall:
    return TargetWall(body=WALL, front=0.0, rear=-ROWS * DX, radius=RADIUS_CELLS * DX,
                      spacing=DX, geometry="cylindrical" if dim == 2 else "3d")


def lateral(pts):
    return np.abs(pts[:, 0]) if pts.shape[1] == 2 else np.hypot(pts[:, 0], pts[:, 2])


def debris_cloud(dim: int, y_top: float, n_rows: int = 3, r_max: float = 3 * DX) -> np.ndarray:
    y = y_top - (np.arange(n_rows) + 0.5) * DX
    if dim == 2:
        r = (np.arange(int(round(r_max / DX))) + 0.5) * DX
        g = np.meshgrid(r, y, indexing="ij")
        return np.stack([g[0].ravel(), g[1].ravel()], axis=1)
    lat = (np.arange(-int(round(r_max / DX)), int(round(r_max / DX))) + 0.5) * DX
    g = np.meshgrid(lat, y, lat, indexing="ij")
    pts = np.stack([c.ravel() for c in g], axis=1)
    return pts[np.hypot(pts[:, 0], pts[:, 2]) < r_max]


@pytest.mark.parametrize("dim", [2, 3])
def test_drilled_plate_with_debris_beyond_it_is_perforated(dim):
    pts = plate_points(dim)
    hole_radius = 4 * DX
    pts = pts[lateral(pts) > hole_radius]
    v = np.zeros(dim)
    v[1] = -3000.0
    debris = debris_cloud(dim, y_top=-ROWS * DX - 4 * DX)
    a = assess(make_state(pts, debris, v), target(dim))
    assert a.verdict == Verdict.PERFORATED
    assert a.hole_diameter == pytest.approx(2 * hole_radius, abs=2.5 * DX)
    assert a.through_particles == len(debris)
    assert a.through_max_speed == pytest.approx(3000.0)
    # the evidence names the debris as the projectile's
    named = assess(make_state(pts, debris, v), target(dim), body_names=["projectile", "plate"])
    assert any("projectile" in f.body_mass for f in named.fragments)


def test_hole_without_anything_through_is_not_perforation():
    pts = plate_points(2)
    pts = pts[lateral(pts) > 4 * DX]
    a = assess(make_state(pts), target(2))
    assert a.hole_diameter > 0
    assert a.verdict == Verdict.HELD


@pytest.mark.parametrize("dim", [2, 3])
def test_detached_rear_slab_moving_away_is_detached_spall(dim):
    pts = plate_points(dim)
    slab = pts[:, 1] < -(ROWS - 4) * DX          # the last four rows
    pts[slab, 1] -= 3 * DX                       # a gap wider than the kernel support
    st = make_state(pts)
    wall_rows = np.flatnonzero(st.body == WALL)
    st.v[wall_rows[slab], 1] = -60.0
    a = assess(st, target(dim))
    assert a.verdict == Verdict.DETACHED_SPALL
    assert a.hole_diameter == 0.0
    assert a.detached_particles == int(slab.sum())
    assert a.detached[0].normal_velocity == pytest.approx(60.0)
    assert a.detached_mass == pytest.approx(st.m[wall_rows[slab]].sum())


def test_slow_separated_layer_is_not_detached():
    """A separated layer that does not move away (here: at rest) is no detached spall."""
    pts = plate_points(2)
    slab = pts[:, 1] < -(ROWS - 4) * DX
    pts[slab, 1] -= 3 * DX
    assert assess(make_state(pts), target(2)).verdict == Verdict.HELD


@pytest.mark.parametrize("dim", [2, 3])
def test_intact_dented_plate_is_held(dim):
    pts = plate_points(dim)
    r = lateral(pts)
    dent = 2.5 * DX * np.exp(-(r / (6 * DX)) ** 2)
    pts[:, 1] -= dent                            # crater in front, bulge behind
    v = np.zeros(dim)
    v[1] = -20.0
    debris = debris_cloud(dim, y_top=-2.5 * DX + 2 * DX, n_rows=2)   # flattened in the crater
    st = make_state(pts, debris, v)
    st.v[st.body == WALL, 1] = -15.0 * np.exp(-(r / (6 * DX)) ** 2)  # still ringing
    a = assess(st, target(dim))
    assert a.verdict == Verdict.HELD
    assert a.hole_diameter == 0.0
    assert a.through_particles == 0 and a.detached_particles == 0 and a.crack_particles == 0


@pytest.mark.parametrize("dim", [2, 3])
def test_cracked_but_attached_rear_layer_is_incipient_spall(dim):
    pts = plate_points(dim)
    st = make_state(pts)
    wall = st.body == WALL
    crack = wall & (np.abs(st.x[:, 1] + (ROWS - 3.5) * DX) < 0.5 * DX) & \
        (lateral(st.x) < (RADIUS_CELLS - 6) * DX)
    st.extra["damage"] = np.where(crack, 1.0, 0.2)
    assert (material_states(st)[crack] == MaterialState.FRACTURED).all()
    a = assess(st, target(dim))
    assert a.verdict == Verdict.INCIPIENT_SPALL
    assert a.crack_particles == int(crack.sum())
    # the rear layer still hangs on at the rim: one solid fragment, plus each fractured particle
    assert a.n_fragments == 1 + int(crack.sum())


def test_crack_in_the_front_half_is_not_spall():
    st = make_state(plate_points(2))
    crack = (st.body == WALL) & (np.abs(st.x[:, 1] + 2.5 * DX) < 0.5 * DX)
    st.extra["damage"] = np.where(crack, 1.0, 0.0)
    assert assess(st, target(2)).verdict == Verdict.HELD


def test_melted_and_vapour_phases_are_not_intact():
    st = make_state(plate_points(2))
    st.phase[:5] = 1
    st.phase[5:9] = 3
    ms = material_states(st)
    assert (ms[:5] == MaterialState.LIQUID).all() and (ms[5:9] == MaterialState.VAPOUR).all()


def test_hole_diameter_of_an_intact_plate_is_zero_in_both_geometries():
    for dim in (2, 3):
        assert hole_diameter(plate_points(dim), target(dim)) == 0.0


def test_monitor_stops_at_perforation_and_writes_json(tmp_path):
    pts = plate_points(2)
    pts = pts[lateral(pts) > 4 * DX]
    st = make_state(pts, debris_cloud(2, -ROWS * DX - 4 * DX), np.array([0.0, -3000.0]))
    st.t = 1e-6

    class FakeSim:
        state = st

    mon = FailureMonitor(target(2), FailureSpec(check_every=1e-7), t_end=1e-5)
    assert mon(FakeSim()) is True
    assert mon.stop_reason.startswith("perforated")
    path = mon.write(tmp_path)
    import json

    data = json.loads(path.read_text())
    assert data["verdict"] == "perforated"
    assert data["evidence"]["hole_diameter"] > 0
    assert data["history"][0]["verdict"] == "perforated"


def test_monitor_waits_while_debris_approaches_then_stops_when_settled():
    st = make_state(plate_points(2), debris_cloud(2, 10 * DX), np.array([0.0, -500.0]))
    st.v[st.body == WALL, 1] = -1.0
    st.t = 1e-7

    class FakeSim:
        state = st

    mon = FailureMonitor(target(2), FailureSpec(check_every=1e-7), t_end=1e-5)
    assert mon(FakeSim()) is False          # debris still on its way
    st.v[:] = 0.0
    st.v[st.body == WALL, 1] = -0.01       # wall rung down to 1e-4 of its peak energy
    st.t = 2e-7
    assert mon(FakeSim()) is True
    assert mon.latest.verdict == Verdict.HELD


def test_an_expanded_fractured_cloud_in_the_hole_does_not_plug_it():
    """Real runs: the plate's own fractured debris fills the hole sparsely with a large h
    (its density fell); it must not count as wall covering the hole."""
    pts = plate_points(2)
    pts = pts[lateral(pts) > 6 * DX]
    cloud = np.array([(r, y) for r in np.arange(0.5, 6, 3) * DX
                      for y in np.arange(-2, -ROWS - 20, -3) * DX])
    st = make_state(np.concatenate([pts, cloud]))
    cloud_rows = np.arange(st.n - len(cloud), st.n)
    st.h[cloud_rows] = 20 * DX
    st.v[cloud_rows, 1] = -1000.0
    st.extra["damage"] = np.zeros(st.n)
    st.extra["damage"][cloud_rows] = 1.0
    a = assess(st, target(2))
    assert a.verdict == Verdict.PERFORATED
    assert a.hole_diameter == pytest.approx(12 * DX, abs=2.5 * DX)


@pytest.mark.parametrize("dim", [2, 3])
def test_loose_single_particles_leaving_the_rear_are_not_detached_spall(dim):
    """Single particles knocked off the rear face, each far from the others, are pieces of
    one particle: below the resolution, so no spall however many there are. Two adjacent
    ones are a resolved piece and do count."""
    pts = plate_points(dim)
    rear_row = pts[:, 1] < -(ROWS - 1) * DX
    lateral_ok = lateral(pts) < (RADIUS_CELLS - 4) * DX
    picks = []                                  # > 5 DX apart: separate pieces
    for i in np.flatnonzero(rear_row & lateral_ok):
        if all(np.linalg.norm(pts[i] - pts[j]) > 5 * DX for j in picks):
            picks.append(i)
        if len(picks) == 6:
            break
    picks = np.array(picks)
    pts[picks, 1] -= 4 * DX
    st = make_state(pts)
    wall_rows = np.flatnonzero(st.body == WALL)
    st.v[wall_rows[picks], 1] = -60.0
    a = assess(st, target(dim))
    assert a.verdict == Verdict.HELD
    assert a.loose_particles == len(picks) and a.detached_particles == 0
    # a neighbour of the first pick goes with it: now a piece of two particles
    first = pts[picks[0]]
    d = np.linalg.norm(pts - first, axis=1)
    d[picks[0]] = np.inf
    mate = int(np.argmin(np.where(rear_row, d, np.inf)))
    pts[mate, 1] -= 4 * DX
    st = make_state(pts)
    st.v[wall_rows[picks], 1] = -60.0
    st.v[wall_rows[mate], 1] = -60.0
    a = assess(st, target(dim))
    assert a.verdict == Verdict.DETACHED_SPALL
    assert a.detached_particles == 2 and a.loose_particles == len(picks) - 1


def test_monitor_does_not_stop_while_a_cracked_rear_layer_moves_off():
    pts = plate_points(2)
    st = make_state(pts)
    wall = st.body == WALL
    layer = wall & (st.x[:, 1] < -(ROWS - 3) * DX) & (lateral(st.x) < (RADIUS_CELLS - 6) * DX)
    st.extra["damage"] = np.where(layer, 1.0, 0.0)
    st.v[wall, 1] = -1.0
    st.t = 1e-7

    class FakeSim:
        state = st

    mon = FailureMonitor(target(2), FailureSpec(check_every=1e-7), t_end=1e-5)
    assert mon(FakeSim()) is False                # peak energy recorded
    st.v[:] = 0.0
    st.v[layer, 1] = -0.05                        # cracked layer drifting off slowly: settled
    st.t = 2e-7
    assert mon(FakeSim()) is True
    # the same with a 0.1 m/s separation speed: the layer drifts off at 0.15 m/s
    mon = FailureMonitor(target(2), FailureSpec(check_every=1e-7, separation_speed=0.1),
                         t_end=1e-5)
    st.v[:] = 0.0
    st.v[wall, 1] = -1.0
    st.t = 1e-7
    assert mon(FakeSim()) is False
    st.v[:] = 0.0
    st.v[layer, 1] = -0.15                        # little energy, but 0.15 m/s > 0.1 m/s
    st.t = 2e-7
    assert mon(FakeSim()) is False
    assert mon.latest.verdict == Verdict.INCIPIENT_SPALL
    assert mon.latest.crack_separation_speed > 0.1


@settings(max_examples=150, deadline=None)
@given(st_h.integers(1, 200), st_h.integers(0, 600), st_h.floats(0.0, 1.0),
       st_h.integers(0, 2**31 - 1))
def test_components_label_as_scipy_connected_components(n, links, kept, seed):
    """The union-find labels every node as scipy's connected_components does (the same
    numbers: components in the order of their first node), with self-links, repeated
    links and dropped links in the list."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components

    from sphc_core.impact.failure import _components

    rng = np.random.default_rng(seed)
    rows, cols = rng.integers(0, n, links), rng.integers(0, n, links)
    keep = rng.random(links) < kept
    graph = coo_matrix((np.ones(int(keep.sum()), dtype=np.int8), (rows[keep], cols[keep])),
                       shape=(n, n))
    expected = connected_components(graph, directed=False)[1]
    assert np.array_equal(_components(n, rows, cols, keep), expected)
