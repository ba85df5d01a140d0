"""Did the last wall fail? The study's criteria: perforation, or spall detached from the
rear surface (SPEC section 1), with incipient spall and "held" as the other outcomes.

The rule (``docs/impact.md``), for a state at one instant:

1. Links. Two particles are in *contact* when they are kernel neighbours,
   ``r_ij < support * (h_i + h_j) / 2`` (they exert forces on each other), with each h
   capped at the last wall's reference h (the median h of its intact particles), so that
   expanded debris, whose h has grown, does not stay "in contact" with everything. A
   contact is an *intact link* when, in addition, ``r_ij < bond_range * (h_i + h_j) / 2``
   (default 1.25: first and diagonal lattice neighbours, not second ones, so a crack one
   particle wide separates) and both particles are intact (solid or plastic: not
   fractured, liquid or vapour; see :mod:`.states`).
2. Fragments are the connected components of intact links (solid pieces, any body).
   Pieces are the connected components of contacts among the last wall's particles
   (material that touches); the *main wall* is the heaviest piece.
3. Hole: the main wall's coverage of its plane. Cylindrical and 2-D: the hole radius is
   the smallest distance of a main-wall particle from the axis less half a spacing, and
   there is a hole when that distance exceeds one wall spacing. 3-D: main-wall particles
   mark cells of a square grid of one spacing (dilated by one cell); an uncovered region
   not connected to the grid's edge is a hole, of diameter sqrt(4 A / pi) + one spacing.
4. Verdict, first that applies:

   - ``perforated``: there is a hole, and material of any body that is not part of the
     main wall lies beyond the rear face (by more than one spacing) moving away faster
     than ``separation_speed``;
   - ``detached_spall``: a piece of the last wall other than the main wall, of at least
     ``min_fragment_particles`` particles in its rear half or beyond, moves away from it
     (normal velocity relative to the main wall's mean above ``separation_speed``). The
     count is per piece: a lone particle is not a resolved fragment (its size is the
     resolution), so loose single particles, however many, are no spall;
   - ``incipient_spall``: at least ``min_fragment_particles`` fractured particles of the
     main wall lie in its rear half (cracked, not detached);
   - ``held``.

Positions along the impact axis are y; "away" is -y, the direction of flight.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from enum import StrEnum
from pathlib import Path
from typing import Any

import numpy as np
from scipy import ndimage

from ..jit import njit
from ..neighbours import find_neighbours
from ..yamlio import atomic_write_text
from .scenario import PROJECTILE_BODY, FailureSpec
from .states import MaterialState, intact, material_states

#: intact links reach this many h (first and diagonal lattice neighbours at h = 1.2 dx)
DEFAULT_BOND_RANGE = 1.25
#: kernel support in units of h (cubic spline) when the kernel is not given
DEFAULT_SUPPORT = 2.0
#: the JSON file written next to the snapshots
VERDICT_FILE = "failure.json"
#: at most this many fragments are listed in the evidence (the heaviest)
MAX_LISTED_FRAGMENTS = 20


class Verdict(StrEnum):
    PERFORATED = "perforated"
    DETACHED_SPALL = "detached_spall"
    INCIPIENT_SPALL = "incipient_spall"
    HELD = "held"

    @property
    def failed(self) -> bool:
        """The study's failure: perforation or detached spall."""
        return self in (Verdict.PERFORATED, Verdict.DETACHED_SPALL)


@dataclass(frozen=True)
class TargetWall:
    """The wall whose failure is judged (the last one the projectile meets).

    ``front``/``rear``: y of its faces at the start (m); ``radius``: lateral extent (m);
    ``spacing``: particle spacing (m); ``geometry``: cylindrical | 2d | 3d."""

    body: int
    front: float
    rear: float
    radius: float
    spacing: float
    geometry: str

    @property
    def thickness(self) -> float:
        return self.front - self.rear

    @classmethod
    def from_deck(cls, deck) -> TargetWall:
        """The lowest plate of a deck whose projectile body is named ``projectile``."""
        candidates = []
        for i, body in enumerate(deck.bodies):
            if body.name == PROJECTILE_BODY:
                continue
            faces = _plate_faces(body.shape, deck.geometry)
            if faces is not None:
                candidates.append((faces[1], i, faces))
        if not candidates:
            raise ValueError("the deck has no plate (box or cylinder body) to judge")
        _, index, (front, rear, radius) = min(candidates)
        return cls(body=index, front=front, rear=rear, radius=radius,
                   spacing=deck.bodies[index].spacing, geometry=deck.geometry)


def _plate_faces(shape, geometry: str) -> tuple[float, float, float] | None:
    if shape.kind == "box":
        radius = shape.upper[0] if geometry == "cylindrical" else 0.5 * (shape.upper[0] - shape.lower[0])
        return shape.upper[1], shape.lower[1], radius
    if shape.kind == "cylinder" and shape.axis == "y":
        half = 0.5 * shape.length
        return shape.center[1] + half, shape.center[1] - half, shape.radius
    return None


@dataclass
class Fragment:
    """A piece of material: particle count, mass (kg), centre of mass (m), mean velocity
    (m/s), normal velocity v_n (m/s, + = away from the projectile's side) and the mass
    of each body in it."""

    particles: int
    mass: float
    center: list[float]
    velocity: list[float]
    normal_velocity: float
    body_mass: dict[str, float]


@dataclass
class Assessment:
    """The verdict at one instant and its evidence (SI units)."""

    verdict: Verdict
    t: float
    step: int
    hole_diameter: float
    through_mass: float
    through_particles: int
    through_max_speed: float
    detached_mass: float
    detached_particles: int
    #: last-wall particles leaving the rear in pieces too small to count (see the rule)
    loose_particles: int
    crack_particles: int
    #: largest normal velocity (m/s) of those fractured rear particles relative to the main
    #: wall: a cracked layer moving off may still detach
    crack_separation_speed: float
    main_wall_mass: float
    main_wall_normal_velocity: float
    main_wall_kinetic_energy: float
    fragments: list[Fragment] = field(default_factory=list)
    detached: list[Fragment] = field(default_factory=list)
    n_fragments: int = 0

    def to_json(self) -> dict[str, Any]:
        out = asdict(self)
        out["verdict"] = str(self.verdict)
        return out

    def line(self) -> str:
        parts = [f"{self.verdict} at t = {self.t:.4g} s"]
        if self.hole_diameter > 0:
            parts.append(f"hole {self.hole_diameter * 1e3:.3g} mm")
        if self.through_mass > 0:
            parts.append(f"{self.through_mass * 1e6:.3g} mg through, up to "
                         f"{self.through_max_speed / 1e3:.3g} km/s")
        if self.detached_mass > 0:
            parts.append(f"{self.detached_mass * 1e6:.3g} mg detached")
        if self.crack_particles:
            parts.append(f"{self.crack_particles} fractured rear particles")
        return ", ".join(parts)


def _pairs(x, h, support):
    nl = find_neighbours(x, h, support)
    rows = nl.row_indices()
    cols = nl.indices.astype(np.int64)
    upper = rows < cols
    rows, cols = rows[upper], cols[upper]
    r = np.sqrt(((x[rows] - x[cols]) ** 2).sum(axis=1))
    return rows, cols, r / (0.5 * (h[rows] + h[cols]))


def link_lengths(h: np.ndarray, in_wall: np.ndarray, ok: np.ndarray) -> np.ndarray:
    """h for the link tests, capped at the wall's reference smoothing length (the median h
    of its intact particles): expanded debris has a large h, and uncapped it would keep
    a spread-out cloud "in contact" with the plate it left."""
    ref = h[in_wall & ok] if (in_wall & ok).any() else h[in_wall]
    return np.minimum(h, float(np.median(ref))) if ref.size else h


def _components(n: int, rows, cols, keep) -> np.ndarray:
    """Component label (n,) of each node of the undirected graph of the links (rows[k],
    cols[k]) with ``keep[k]``: 0, 1, ... in the order of each component's first node, as
    ``scipy.sparse.csgraph.connected_components`` numbers them (a union-find: ten times
    faster than building the sparse matrix, every few steps of a run)."""
    out = np.empty(n, dtype=np.int32)
    _label_components(n, np.asarray(rows, dtype=np.int64), np.asarray(cols, dtype=np.int64),
                      np.asarray(keep, dtype=np.bool_), out)
    return out


@njit
def _root(parent, i):
    while parent[i] != i:
        parent[i] = parent[parent[i]]  # path halving
        i = parent[i]
    return i


@njit
def _label_components(n, rows, cols, keep, out):
    parent = np.arange(n)
    for k in range(rows.shape[0]):
        if keep[k]:
            a = _root(parent, rows[k])
            b = _root(parent, cols[k])
            if a < b:
                parent[b] = a
            elif b < a:
                parent[a] = b
    label = np.full(n, -1, dtype=np.int64)
    count = 0
    for i in range(n):
        r = _root(parent, i)
        if label[r] < 0:
            label[r] = count
            count += 1
        out[i] = label[r]


def _fragment(idx: np.ndarray, st, body_names: list[str], normal: np.ndarray) -> Fragment:
    m = st.m[idx]
    mass = float(m.sum())
    com = (m[:, None] * st.x[idx]).sum(axis=0) / mass
    vel = (m[:, None] * st.v[idx]).sum(axis=0) / mass
    by_body: dict[str, float] = {}
    for b in np.unique(st.body[idx]):
        name = body_names[int(b)] if int(b) < len(body_names) else str(int(b))
        by_body[name] = float(m[st.body[idx] == b].sum())
    return Fragment(particles=int(idx.size), mass=mass, center=[float(c) for c in com],
                    velocity=[float(c) for c in vel], normal_velocity=float(vel @ normal),
                    body_mass=by_body)


def _lateral(x: np.ndarray, geometry: str) -> np.ndarray:
    """Distance from the impact axis (m)."""
    if geometry == "3d":
        return np.hypot(x[:, 0], x[:, 2])
    return np.abs(x[:, 0])


def hole_diameter(x_main: np.ndarray, wall: TargetWall) -> float:
    """Diameter (m) of the through-hole in the main wall at positions ``x_main``; 0 if none."""
    if x_main.shape[0] == 0:
        return 2.0 * wall.radius
    dx = wall.spacing
    if wall.geometry != "3d":
        r_min = float(_lateral(x_main, wall.geometry).min())
        return 2.0 * (r_min - 0.5 * dx) if r_min > dx else 0.0
    n = int(math.ceil(wall.radius / dx)) + 2
    ix = np.floor(x_main[:, 0] / dx).astype(np.int64) + n
    iz = np.floor(x_main[:, 2] / dx).astype(np.int64) + n
    inside = (ix >= 0) & (ix < 2 * n) & (iz >= 0) & (iz < 2 * n)
    covered = np.zeros((2 * n, 2 * n), dtype=bool)
    covered[ix[inside], iz[inside]] = True
    covered = ndimage.binary_dilation(covered, structure=np.ones((3, 3), dtype=bool))
    labels, count = ndimage.label(~covered)
    if count == 0:
        return 0.0
    edge = set(np.unique(np.concatenate([labels[0], labels[-1], labels[:, 0], labels[:, -1]])))
    areas = [(labels == k).sum() for k in range(1, count + 1) if k not in edge]
    if not areas:
        return 0.0
    return math.sqrt(4.0 * max(areas) * dx * dx / math.pi) + dx


def assess(state, wall: TargetWall, settings: FailureSpec | None = None, *,
           support: float = DEFAULT_SUPPORT, bond_range: float = DEFAULT_BOND_RANGE,
           body_names: list[str] | None = None) -> Assessment:
    """The verdict on ``wall`` for a ParticleState (rule in the module docstring)."""
    settings = settings or FailureSpec()
    st = state
    names = body_names or []
    normal = np.zeros(st.dim)
    normal[1] = -1.0
    states = material_states(st)
    ok = intact(states)
    in_wall = st.body == wall.body
    rows, cols, q = _pairs(st.x, link_lengths(st.h, in_wall, ok), support)
    bonds = (q < bond_range) & ok[rows] & ok[cols]
    fragment_id = _components(st.n, rows, cols, bonds)

    wall_pair = in_wall[rows] & in_wall[cols]
    piece = _components(st.n, rows, cols, wall_pair)
    wall_idx = np.flatnonzero(in_wall)
    piece_mass = np.bincount(piece[wall_idx], weights=st.m[wall_idx])
    main_piece = int(np.argmax(piece_mass))
    main = in_wall & (piece == main_piece)
    v_n = st.v @ normal
    m_main = st.m[main]
    main_mass = float(m_main.sum())
    main_vn = float((m_main * v_n[main]).sum() / main_mass) if main_mass > 0 else 0.0
    main_ke = float(0.5 * (m_main * (st.v[main] ** 2).sum(axis=1)).sum())

    hole = hole_diameter(st.x[main], wall)
    y = st.x[:, 1]
    through = ~main & (y < wall.rear - wall.spacing) & (v_n > settings.separation_speed)
    rear_half = y < wall.rear + 0.5 * wall.thickness
    leaving = in_wall & ~main & rear_half & (v_n - main_vn > settings.separation_speed)
    # per piece: only pieces with enough leaving particles are resolved spall fragments
    piece_count = np.bincount(piece[leaving], minlength=st.n)
    detached = leaving & (piece_count[piece] >= settings.min_fragment_particles)
    loose = leaving & ~detached
    cracks = main & rear_half & (states == MaterialState.FRACTURED)

    if hole > 0 and through.any():
        verdict = Verdict.PERFORATED
    elif detached.any():
        verdict = Verdict.DETACHED_SPALL
    elif cracks.sum() >= settings.min_fragment_particles:
        verdict = Verdict.INCIPIENT_SPALL
    else:
        verdict = Verdict.HELD

    frag_mass = np.bincount(fragment_id, weights=st.m)
    order = np.argsort(-frag_mass)[:MAX_LISTED_FRAGMENTS]
    fragments = [_fragment(np.flatnonzero(fragment_id == k), st, names, normal) for k in order]
    detached_pieces = [_fragment(np.flatnonzero(detached & (piece == k)), st, names, normal)
                       for k in np.unique(piece[detached])[:MAX_LISTED_FRAGMENTS]]
    return Assessment(
        verdict=verdict, t=float(st.t), step=int(st.step), hole_diameter=float(hole),
        through_mass=float(st.m[through].sum()), through_particles=int(through.sum()),
        through_max_speed=float(v_n[through].max()) if through.any() else 0.0,
        detached_mass=float(st.m[detached].sum()), detached_particles=int(detached.sum()),
        loose_particles=int(loose.sum()),
        crack_particles=int(cracks.sum()),
        crack_separation_speed=float((v_n[cracks] - main_vn).max()) if cracks.any() else 0.0,
        main_wall_mass=main_mass,
        main_wall_normal_velocity=main_vn, main_wall_kinetic_energy=main_ke,
        fragments=fragments, detached=detached_pieces, n_fragments=int(frag_mass.size))


# ----------------------------------------------------------------------------- monitor


class FailureMonitor:
    """An ``on_step`` callback for :func:`sphc_core.runner.run`: judges the last wall every
    ``check_every`` of simulated time and returns True (stop) once the verdict cannot
    change any more:

    - ``perforated`` is final (a hole does not close);
    - otherwise the run stops when nothing is left approaching the wall (no particle of
      another body above its rear face moving towards it faster than
      ``separation_speed``), no fractured particle of the main wall's rear half moves
      away from it faster than ``separation_speed`` (a cracked layer on its way out may
      still detach) and the main wall's kinetic energy has fallen below
      ``settle_fraction`` of its peak (the wall has rung down);
    - and, in any case, when no particle is active (the run-time savers stop the run
      then): the reason is recorded, so a run cut short never looks like a full one.

    ``history`` keeps one short record per check; ``write(out_dir)`` writes the verdict,
    its evidence and the history to ``failure.json``."""

    def __init__(self, wall: TargetWall, settings: FailureSpec | None = None, *,
                 t_end: float, support: float = DEFAULT_SUPPORT,
                 body_names: list[str] | None = None):
        self.wall = wall
        self.settings = settings or FailureSpec()
        self.support = support
        self.body_names = body_names or []
        self.t_end = t_end
        self.interval = self.settings.check_every or t_end / 50.0
        self.next_check = self.interval
        self.peak_energy = 0.0
        self.latest: Assessment | None = None
        self.history: list[dict[str, Any]] = []
        self.stopped_early = False
        self.stop_reason = ""

    @classmethod
    def for_simulation(cls, sim, settings: FailureSpec | None = None) -> FailureMonitor:
        deck = sim.deck
        return cls(TargetWall.from_deck(deck), settings, t_end=deck.run.t_end,
                   support=sim.models.kernel.support, body_names=[b.name for b in deck.bodies])

    def check(self, state) -> Assessment:
        a = assess(state, self.wall, self.settings, support=self.support,
                   body_names=self.body_names)
        self.latest = a
        self.peak_energy = max(self.peak_energy, a.main_wall_kinetic_energy)
        self.history.append({"t": a.t, "step": a.step, "verdict": str(a.verdict),
                             "hole_diameter": a.hole_diameter, "through_mass": a.through_mass,
                             "detached_mass": a.detached_mass,
                             "main_wall_kinetic_energy": a.main_wall_kinetic_energy})
        return a

    def _approaching(self, st) -> bool:
        others = st.body != self.wall.body
        above = st.x[:, 1] > self.wall.rear
        return bool((others & above & st.active & (-st.v[:, 1] > self.settings.separation_speed)).any())

    def __call__(self, sim) -> bool:
        st = sim.state
        if not st.active.any():
            # the run-time savers parked everything (e.g. a --t-end too short for anything
            # to reach the last wall) and stop the run: say so, whatever stop_early says
            self.check(st)
            self.stopped_early = True
            self.stop_reason = (f"nothing left active at t = {st.t:.4g} s (the run-time savers "
                                f"parked every particle: nothing can reach the last wall "
                                f"before t_end = {self.t_end:.4g} s)")
            return True
        if st.t < self.next_check - 1e-12 * self.interval:
            return False
        while self.next_check <= st.t:
            self.next_check += self.interval
        a = self.check(st)
        if not self.settings.stop_early:
            return False
        if a.verdict == Verdict.PERFORATED:
            self.stopped_early, self.stop_reason = True, "perforated (final)"
            return True
        settled = (self.peak_energy > 0 and
                   a.main_wall_kinetic_energy < self.settings.settle_fraction * self.peak_energy)
        separating = a.crack_separation_speed > self.settings.separation_speed
        if settled and not separating and not self._approaching(st):
            self.stopped_early = True
            self.stop_reason = (f"settled: wall kinetic energy below "
                                f"{self.settings.settle_fraction:g} of its peak, nothing "
                                f"approaching, no cracked rear material moving off")
            return True
        return False

    def final(self, state) -> Assessment:
        """The verdict at the end of the run (checks the final state if not just checked)."""
        if self.latest is None or self.latest.step != state.step:
            self.check(state)
        return self.latest

    def to_json(self) -> dict[str, Any]:
        return {"verdict": str(self.latest.verdict) if self.latest else None,
                "evidence": self.latest.to_json() if self.latest else None,
                "stopped_early": self.stopped_early, "stop_reason": self.stop_reason,
                "wall": asdict(self.wall), "settings": self.settings.model_dump(mode="json"),
                "history": self.history}

    def write(self, out_dir: str | Path) -> Path:
        path = Path(out_dir) / VERDICT_FILE
        atomic_write_text(path, json.dumps(self.to_json(), indent=1) + "\n")
        return path


def read_verdict(out_dir: str | Path) -> dict[str, Any]:
    """The contents of ``failure.json`` in ``out_dir``."""
    return json.loads((Path(out_dir) / VERDICT_FILE).read_text(encoding="utf-8"))
