"""Run-time savers that must not change the result (SPEC section 1), as one ``on_step``
callback:

- **Rear wall on hold.** The last wall starts inactive (``state.active`` False: no
  neighbours, not moved) and is woken, all at once, the first step any active particle
  comes within ``wake distance = support * max(h) + 2 * max|v| * dt`` of it, i.e. a step
  before it could feel anything. While on hold its density, smoothing length, pressure
  and model arrays are kept as they were (an isolated particle's summed density would
  otherwise drift).
- **Dropping pieces that no longer interact.** Every ``DROP_CHECK_STEPS`` steps the
  active particles are split into pieces (connected through kernel contacts). A piece
  without a particle of the last wall is dropped (made inactive) when nothing can touch
  it before t_end: the piece is taken as the whole slab between its lowest and highest y
  (any lateral position); no other particle may be inside that slab, and for every other
  particle the gap to the slab, less a kernel reach, must exceed
  ``(closing speed + u_other + u_piece) * (t_end - t)`` where u = |v_y| for the piece and
  ``u = 2 |p| / (rho c) + 3 c [liquid or vapour]`` per particle is what pressure can
  still add (an acoustic kick in solids, free expansion in fluids). Typical cases: the
  bumper remnant of a Whipple shield once the debris cloud has left it, and ejecta
  flying back upstream.
- **Absorbing outer boundaries.** Particles that have left the region of interest (the
  box around the initial bodies grown by ``margin``), are moving outwards and have no
  active particle within a kernel reach are made inactive where they are; their mass and
  momentum are tallied.

Inactive particles keep position and velocity, so the failure detector still sees
them (a debris particle absorbed beyond the rear wall still counts as "through"). A run
restarted from a snapshot must get its savers again: they adopt the inactive particles
(an inactive rear wall is on hold and still wakes). Dropping assumes t_end does not grow:
a restart with a later t_end keeps dropped pieces parked.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from scipy.spatial import cKDTree

from ..interfaces import Phase
from ..jit import njit
from ..neighbours import find_neighbours
from ..yamlio import atomic_write_text
from .failure import DEFAULT_SUPPORT, TargetWall, _components
from .scenario import SaverSpec

SAVERS_FILE = "savers.json"
#: steps between checks for pieces to drop
DROP_CHECK_STEPS = 10


@dataclass
class SaverLog:
    """What the savers did (times in s, masses in kg, momentum in kg m/s)."""

    held_particles: int = 0
    woken_at: float | None = None
    woken_step: int | None = None
    dropped: list[dict[str, Any]] = field(default_factory=list)
    absorbed_particles: int = 0
    absorbed_mass: float = 0.0
    absorbed_momentum: list[float] = field(default_factory=list)
    stopped: str = ""


@njit
def held_back(x, h, leaving, staying, half_support, out):
    """out[i] = False for each leaving particle i that a staying one j still reaches,
    |x_i - x_j| < half_support (h_i + h_j). All pairs: a few leaving particles against
    the staying ones cost microseconds, where a tree of the staying ones cost 2 ms a step
    (a vapour particle with a long h put the whole run inside the search box)."""
    dim = x.shape[1]
    for a in range(leaving.size):
        i = leaving[a]
        for b in range(staying.size):
            j = staying[b]
            d2 = 0.0
            for c in range(dim):
                d2 += (x[j, c] - x[i, c]) ** 2
            if math.sqrt(d2) < half_support * (h[i] + h[j]):
                out[i] = False
                break


class Savers:
    """The savers of one run; call after every step (``on_step``). Returns True (stop the
    run) when every particle is parked: nothing can change any more."""

    def __init__(self, sim, spec: SaverSpec, wall: TargetWall | None = None, *,
                 support: float | None = None, drop_check_steps: int = DROP_CHECK_STEPS):
        self.spec = spec
        self.wall = wall or TargetWall.from_deck(sim.deck)
        self.support = support or getattr(sim.models.kernel, "support", DEFAULT_SUPPORT)
        self.t_end = sim.deck.run.t_end
        self.drop_check_steps = drop_check_steps
        st = sim.state
        self.log = SaverLog(absorbed_momentum=[0.0] * st.dim)
        self.in_wall = st.body == self.wall.body
        self.held = np.zeros(st.n, dtype=bool)
        self.parked = np.zeros(st.n, dtype=bool)
        self._parked_rows = np.zeros(0, dtype=np.int64)  # np.flatnonzero(parked), kept with it
        self.frozen: dict[str, np.ndarray] = {}
        lo, hi = st.x.min(axis=0), st.x.max(axis=0)
        margin = spec.margin if spec.margin is not None else 2.0 * self.wall.radius
        self.region = (lo - margin, hi + margin)
        self.absorbed = np.zeros(st.n, dtype=bool)
        if not st.active.all():
            self._adopt(st)
        elif spec.hold_rear_wall and (~self.in_wall).any() and not self._near_wall(sim):
            self._hold(st)

    def _adopt(self, st) -> None:
        """A run restarted from a snapshot: its inactive particles stay parked as they are;
        an inactive rear wall is on hold again (and wakes as usual)."""
        parked = ~st.active
        self._park(st, parked)
        wall_held = self.in_wall & parked
        if self.spec.hold_rear_wall and wall_held.any() and wall_held.sum() == self.in_wall.sum():
            self.held = wall_held
            self.log.held_particles = int(wall_held.sum())

    # --- parking: inactive particles keep their state -----------------------------------
    def _park(self, st, rows: np.ndarray) -> None:
        """Make ``rows`` (bool mask) inactive and remember their density, smoothing length,
        pressure, ... : a particle without neighbours would otherwise see its summed
        density, and with it h, drift without bound."""
        st.active[rows] = False
        self.parked |= rows
        self._parked_rows = np.flatnonzero(self.parked)
        arrays = {name: getattr(st, name) for name in ("rho", "h", "p", "cs", "T", "phase")}
        arrays.update({f"extra:{k}": v for k, v in st.extra.items()})
        for name, arr in arrays.items():
            if name not in self.frozen:
                self.frozen[name] = arr.copy()
            else:
                self.frozen[name][rows] = arr[rows]

    def _unpark(self, st, rows: np.ndarray) -> None:
        st.active[rows] = True
        self.parked &= ~rows
        self._parked_rows = np.flatnonzero(self.parked)

    def _restore(self, st) -> None:
        rows = self._parked_rows
        if rows.size == 0:
            return
        for name, values in self.frozen.items():
            arr = st.extra.get(name[6:]) if name.startswith("extra:") else getattr(st, name)
            if arr is not None:
                arr[rows] = values[rows]

    # --- rear wall on hold -----------------------------------------------------------
    def _hold(self, st) -> None:
        self.held = self.in_wall & st.active
        self._park(st, self.held)
        self.log.held_particles = int(self.held.sum())

    def _wake_distance(self, sim) -> float:
        """A kernel reach plus two steps' flight (block time steps: two common steps)."""
        st = sim.state
        act = st.active
        vmax = float(np.sqrt((st.v[act] ** 2).sum(axis=1)).max()) if act.any() else 0.0
        return (self.support * float(st.h.max())
                + 2.0 * vmax * max(st.dt, 0.0) * sim.substeps)

    def _near_wall(self, sim) -> bool:
        st = sim.state
        others = ~self.in_wall & st.active
        if not others.any():
            return False
        reach = self._wake_distance(sim)
        wall_x = st.x[self.in_wall]
        lo, hi = wall_x.min(axis=0) - reach, wall_x.max(axis=0) + reach
        near = others & np.all((st.x >= lo) & (st.x <= hi), axis=1)
        if not near.any():
            return False
        d, _ = cKDTree(wall_x).query(st.x[near], k=1, distance_upper_bound=reach)
        return bool(np.isfinite(d).any())

    def _check_wake(self, sim) -> None:
        st = sim.state
        if self._near_wall(sim):
            self._unpark(st, self.held)
            self.held[:] = False
            self.log.woken_at, self.log.woken_step = float(st.t), int(st.step)

    # --- dropping pieces ---------------------------------------------------------------
    def _drop(self, sim) -> None:
        st = sim.state
        act = np.flatnonzero(st.active | self.held)  # a wall on hold still counts
        if act.size == 0:
            return
        nl = find_neighbours(st.x[act], st.h[act], self.support)
        rows = nl.row_indices()
        cols = nl.indices.astype(np.int64)
        piece = _components(act.size, rows, cols, np.ones(rows.size, dtype=bool))
        remaining = self.t_end - st.t
        reach = self.support * float(st.h[act].max())
        y, vy = st.x[act, 1], st.v[act, 1]
        speed_bound = self._pressure_speeds(st, act)
        for k in np.unique(piece):
            mine = piece == k
            if self.in_wall[act[mine]].any():
                continue
            if self._isolated(y, vy, speed_bound, mine, reach, remaining):
                members = act[mine]
                park = np.zeros(st.n, dtype=bool)
                park[members] = True
                self._park(st, park)
                self.log.dropped.append({"t": float(st.t), "step": int(st.step),
                                         "particles": int(members.size),
                                         "mass": float(st.m[members].sum()),
                                         "bodies": sorted({int(b) for b in st.body[members]})})

    @staticmethod
    def _isolated(y, vy, bound, mine, reach, remaining) -> bool:
        """Nothing can touch piece ``mine`` before t_end, treating the piece as the whole
        slab between its lowest and highest particle (any lateral position)."""
        top, bottom = float(y[mine].max()), float(y[mine].min())
        u_mine = float(np.max(np.abs(vy[mine]))) + float(bound[mine].max())
        others = ~mine
        yo, vo, bo = y[others], vy[others], bound[others]
        above, below = yo > top, yo < bottom
        if not np.all(above | below):
            return False  # something shares the piece's slab
        gap = np.where(above, yo - top, bottom - yo)
        closing = np.where(above, -vo, vo) + bo + u_mine
        return bool(np.all(gap - reach > np.maximum(closing, 0.0) * remaining))

    @staticmethod
    def _pressure_speeds(st, rows: np.ndarray) -> np.ndarray:
        """Speed (m/s) pressure may still add to each particle: 2 |p| / (rho c) (an acoustic
        kick, doubled at a free surface) and 3 c for liquid or vapour (free expansion)."""
        rho, cs = st.rho[rows], st.cs[rows]
        kick = 2.0 * np.abs(st.p[rows]) / np.maximum(rho * cs, 1e-300)
        fluid = st.phase[rows] >= Phase.LIQUID
        return kick + np.where(fluid, 3.0 * cs, 0.0)

    # --- absorbing boundaries -----------------------------------------------------------
    def _absorb(self, st) -> None:
        lo, hi = self.region
        below, above = st.x < lo, st.x > hi
        out = st.active & np.any(below | above, axis=1)
        if not out.any():
            return
        # absorbed only once it cannot act on the rest: moving outwards through every face
        # it is beyond, and no active particle within a kernel reach (with a small margin
        # an escaping particle can still push its neighbours inside the region)
        leaving = ~np.any((below & (st.v > 0.0)) | (above & (st.v < 0.0)), axis=1)
        out &= leaving
        stay = st.active & ~out
        if out.any() and stay.any():
            held_back(st.x, st.h, np.flatnonzero(out), np.flatnonzero(stay),
                      0.5 * self.support, out)
        if not out.any():
            return
        self._park(st, out)
        self.absorbed |= out
        self.log.absorbed_particles += int(out.sum())
        self.log.absorbed_mass += float(st.m[out].sum())
        mom = (st.m[out, None] * st.v[out]).sum(axis=0)
        self.log.absorbed_momentum = [a + float(b) for a, b in zip(self.log.absorbed_momentum, mom)]

    def __call__(self, sim) -> bool:
        st = sim.state
        self._restore(st)
        if self.held.any():
            self._check_wake(sim)
        if self.spec.absorbing_boundary:
            self._absorb(st)
        if self.spec.drop_bodies and st.step % self.drop_check_steps == 0:
            self._drop(sim)
        if not st.active.any():
            self.log.stopped = f"nothing left active at t = {st.t:.6g} s"
            return True  # all parked: nothing can change any more, stop the run
        return False

    def to_json(self) -> dict[str, Any]:
        return {"settings": self.spec.model_dump(mode="json"),
                "region": [list(map(float, self.region[0])), list(map(float, self.region[1]))],
                **self.log.__dict__}

    def write(self, out_dir: str | Path) -> Path:
        path = Path(out_dir) / SAVERS_FILE
        atomic_write_text(path, json.dumps(self.to_json(), indent=1) + "\n")
        return path


def attach_savers(sim, spec: SaverSpec | None = None) -> Savers | None:
    """The savers a scenario asks for (None if it asks for none)."""
    spec = spec or SaverSpec()
    if not (spec.hold_rear_wall or spec.drop_bodies or spec.absorbing_boundary):
        return None
    return Savers(sim, spec)
