"""Boundary ghosts: periodic images and mirror walls.

Ghosts are images of the real particles within the interaction range of a boundary; they
take part in density and force sums as neighbours but are never updated. The simulation
keeps the set (a ``GhostPlan``, chosen with the neighbour skin's extra reach) for as long
as its candidate neighbour lists, and remakes the images from the new positions every
evaluation.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

_AXES = {"x": 0, "y": 1, "z": 2}


def extend_to_ghosts(arr: np.ndarray, src: np.ndarray | None) -> np.ndarray:
    """``arr[src]`` for a per-particle array (n, ...) and the source index of an extended
    set (the real particles 0..n-1 in order, then each ghost's source; None: no ghosts).
    Copies the real rows whole and gathers only the ghosts', with ``take``: NumPy's
    fancy-index row gather of an (n, 2) array costs ten times the copy, and 1.5-4 times
    ``take`` (1,000-3,000 ghosts of 5,269 rows)."""
    if src is None:
        return arr
    n = arr.shape[0]
    return np.concatenate((arr, arr.take(src[n:], axis=0)))


@dataclass(frozen=True)
class Ghosts:
    """Ghost particles: their real source, position, velocity (n_ghost rows) and the sign
    each vector component takes in the image (-1 across a mirror wall normal to it)."""

    source: np.ndarray  # int64 (G,)
    x: np.ndarray  # (G, dim)
    v: np.ndarray  # (G, dim)
    flip: np.ndarray  # (G, dim), +-1

    @property
    def n(self) -> int:
        return self.source.shape[0]


@dataclass(frozen=True)
class GhostPlan:
    """Which particles have ghosts, and how each image is made: ``batches`` of (parent
    rows in the real-plus-earlier-ghosts array, axis, kind, value), kind "mirror" (value:
    the wall) or "shift" (value: the period). ``apply`` replays the same arithmetic on new
    positions, so a plan kept for several steps gives bit for bit the ghosts
    ``make_ghosts`` would give for the same particles."""

    n_real: int
    batches: tuple
    source: np.ndarray  # int64 (G,)
    flip: np.ndarray  # (G, dim), +-1
    #: (G,) int64: the image per axis a (0 none, 1 lower wall, 2 upper wall, 3 periodic
    #: image at +period, 4 at -period) as sum code_a 5^a; (source, code) names a ghost
    code: np.ndarray

    @property
    def n(self) -> int:
        return self.source.shape[0]

    def apply(self, x: np.ndarray, v: np.ndarray) -> Ghosts:
        xe, ve = self.extended(x, v)
        n = self.n_real
        return Ghosts(source=self.source, x=xe[n:], v=ve[n:], flip=self.flip)

    def extended(self, x: np.ndarray, v: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Positions and velocities of the real particles followed by their ghosts'."""
        cx, cv = x, v
        for batch in self.batches:
            images_x = [_image_positions(cx, parents, ax, kind, value)
                        for parents, ax, kind, value in batch]
            images_v = [_image_vectors(cv, parents, ax, kind) for parents, ax, kind, _ in batch]
            cx, cv = np.concatenate([cx, *images_x]), np.concatenate([cv, *images_v])
        if cx is x:  # no batch: still a new array, as with ghosts
            cx, cv = x.copy(), v.copy()
        return cx, cv


def plan_ghosts(boundaries, x: np.ndarray, half_reach) -> GhostPlan:
    """The ghosts the real particles ``x`` can interact with (axes in deck order).

    ``half_reach``: each real particle's half reach r_i (m; a scalar: the same for all),
    such that i and j interact only within r_i + r_j (support (h_i + h_j) / 2 for the
    kernel's pairs). An image of j across a boundary is at least d_i + d_j from a real i
    (their distances from it), so it is made only where d_j - r_j < max_i (r_i - d_i):
    debris with a large h far from the axis does not image the whole body. Later
    boundaries also image the ghosts of earlier ones (with their sources' r), so corners
    of two periodic directions are filled."""
    n, dim = x.shape
    r_real = np.broadcast_to(np.asarray(half_reach, dtype=np.float64), (n,))
    # rounding must not drop an image the exact neighbour test keeps; extra ones are harmless
    margin = 1e-9 * float(r_real.max()) if n else 0.0
    all_src, all_x, all_f = [np.arange(n, dtype=np.int64)], [x], [np.ones_like(x)]
    all_code = [np.zeros(n, dtype=np.int64)]
    batches = []
    for b in boundaries:
        ax = _AXES[b.axis]
        if ax >= dim:
            continue
        cx = np.concatenate(all_x)
        cs = np.concatenate(all_src)
        cf = np.concatenate(all_f)
        cc = np.concatenate(all_code)
        r = r_real[cs]
        batch = []
        if b.kind == "periodic":
            length = b.upper - b.lower
            # an image at +period lies beyond the upper end, so it meets the real particles
            # near the upper end, and the other way round
            sides = [(cx[:, ax] - b.lower, b.upper - x[:, ax], "shift", length, 3),
                     (b.upper - cx[:, ax], x[:, ax] - b.lower, "shift", -length, 4)]
        else:
            sides = [(np.abs(cx[:, ax] - wall), np.abs(x[:, ax] - wall), "mirror", wall, c)
                     for wall, c in ((b.lower, 1), (b.upper, 2)) if wall is not None]
        for d, d_real, kind, value, c in sides:
            within = float(np.max(r_real - d_real)) if n else -np.inf
            parents = np.flatnonzero(d - r < within + margin)
            batch.append((parents, ax, kind, value))
            all_src.append(cs[parents])
            all_code.append(cc[parents] + c * 5**ax)
            all_x.append(_image_positions(cx, parents, ax, kind, value))
            all_f.append(_image_vectors(cf, parents, ax, kind))
        batches.append(tuple(batch))
    return GhostPlan(n_real=n, batches=tuple(batches), source=np.concatenate(all_src)[n:],
                     flip=np.concatenate(all_f)[n:], code=np.concatenate(all_code)[n:])


def _image_positions(cx, parents, ax: int, kind: str, value: float) -> np.ndarray:
    """Positions of the images of rows ``parents``: shifted by a period, or mirrored."""
    gx = cx.take(parents, axis=0)  # a copy; 1.5-4 times faster than cx[parents] for rows
    if kind == "shift":
        gx[:, ax] += value
    else:
        gx[:, ax] = 2.0 * value - gx[:, ax]
    return gx


def _image_vectors(cv, parents, ax: int, kind: str) -> np.ndarray:
    """Vectors (velocities, flips) of the images: the normal component reversed across a
    mirror."""
    gv = cv.take(parents, axis=0)
    if kind == "mirror":
        gv[:, ax] = -gv[:, ax]
    return gv


def make_ghosts(boundaries, x: np.ndarray, v: np.ndarray, half_reach) -> Ghosts:
    """The ghosts the particles can interact with (see ``plan_ghosts``)."""
    return plan_ghosts(boundaries, x, half_reach).apply(x, v)


def apply_periodic_wrap(boundaries, x: np.ndarray) -> None:
    """Move particles that left a periodic box back inside (in place)."""
    for b in boundaries:
        if b.kind != "periodic":
            continue
        ax = _AXES[b.axis]
        if ax >= x.shape[1]:
            continue
        length = b.upper - b.lower
        col = x[:, ax]
        col[col < b.lower] += length
        col[col >= b.upper] -= length


def reflect_at_walls(boundaries, x: np.ndarray, *velocities: np.ndarray) -> int:
    """Mirror back (in place) a particle that moved through a mirror wall, its normal
    velocity (in each of ``velocities``) turned inwards; returns how many. At the wall
    plane a particle and its own ghost coincide and exert no force on each other, so
    nothing else stops it there."""
    count = 0
    for b in boundaries:
        if b.kind != "wall":
            continue
        ax = _AXES[b.axis]
        if ax >= x.shape[1]:
            continue
        col = x[:, ax]
        if b.lower is not None:
            out = col < b.lower
            col[out] = 2.0 * b.lower - col[out]
            for v in velocities:
                v[out, ax] = np.abs(v[out, ax])
            count += int(out.sum())
        if b.upper is not None:
            out = col > b.upper
            col[out] = 2.0 * b.upper - col[out]
            for v in velocities:
                v[out, ax] = -np.abs(v[out, ax])
            count += int(out.sum())
    return count
