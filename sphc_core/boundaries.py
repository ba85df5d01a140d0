"""Boundary ghosts: periodic images and mirror walls.

Ghosts are rebuilt every evaluation from the real particles within the interaction range of
a boundary. They take part in density and force sums as neighbours but are never updated.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

_AXES = {"x": 0, "y": 1, "z": 2}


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


def make_ghosts(boundaries, x: np.ndarray, v: np.ndarray, reach: float) -> Ghosts:
    """Ghosts of the particles within ``reach`` of each boundary (axes in deck order).

    Later boundaries also image the ghosts of earlier ones, so corners of two periodic
    directions are filled."""
    dim = x.shape[1]
    src = np.arange(x.shape[0], dtype=np.int64)
    all_src, all_x, all_v, all_f = [src], [x], [v], [np.ones_like(x)]
    for b in boundaries:
        ax = _AXES[b.axis]
        if ax >= dim:
            continue
        cx = np.concatenate(all_x)
        cv = np.concatenate(all_v)
        cs = np.concatenate(all_src)
        cf = np.concatenate(all_f)
        new_s, new_x, new_v, new_f = [], [], [], []
        if b.kind == "periodic":
            length = b.upper - b.lower
            for sel, shift in ((cx[:, ax] < b.lower + reach, length),
                               (cx[:, ax] > b.upper - reach, -length)):
                gx = cx[sel].copy()
                gx[:, ax] += shift
                new_s.append(cs[sel])
                new_x.append(gx)
                new_v.append(cv[sel])
                new_f.append(cf[sel])
        else:
            for wall in (b.lower, b.upper):
                if wall is None:
                    continue
                sel = np.abs(cx[:, ax] - wall) < reach
                gx = cx[sel].copy()
                gx[:, ax] = 2.0 * wall - gx[:, ax]
                gvel = cv[sel].copy()
                gvel[:, ax] = -gvel[:, ax]
                gf = cf[sel].copy()
                gf[:, ax] = -gf[:, ax]
                new_s.append(cs[sel])
                new_x.append(gx)
                new_v.append(gvel)
                new_f.append(gf)
        all_src += new_s
        all_x += new_x
        all_v += new_v
        all_f += new_f
    n = x.shape[0]
    s = np.concatenate(all_src)[n:]
    return Ghosts(source=s, x=np.concatenate(all_x)[n:], v=np.concatenate(all_v)[n:],
                  flip=np.concatenate(all_f)[n:])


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


def reflect_at_walls(boundaries, x: np.ndarray, v: np.ndarray) -> int:
    """Mirror back (in place) a particle that moved through a mirror wall, its normal
    velocity turned inwards; returns how many. At the wall plane a particle and its own
    ghost coincide and exert no force on each other, so nothing else stops it there."""
    count = 0
    for b in boundaries:
        if b.kind != "wall":
            continue
        ax = _AXES[b.axis]
        if ax >= x.shape[1]:
            continue
        col, vel = x[:, ax], v[:, ax]
        if b.lower is not None:
            out = col < b.lower
            col[out] = 2.0 * b.lower - col[out]
            vel[out] = np.abs(vel[out])
            count += int(out.sum())
        if b.upper is not None:
            out = col > b.upper
            col[out] = 2.0 * b.upper - col[out]
            vel[out] = -np.abs(vel[out])
            count += int(out.sum())
    return count
