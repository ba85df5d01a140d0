"""Optional physics stages hooked into each evaluation (solid mechanics, failure, ...).

A stage owns per-particle arrays in ``state.extra`` (written to snapshots, restored on
restart). Arrays named in ``integrated`` (state name -> rate name) are advanced by the
leapfrog exactly like the specific energy: kick with the stored rate, evaluate at the
predicted value, kick with the new rate (right for a field driven by the forces, like e).
A field that follows the configuration, like the elastic stress, is the stage's own: it
drifts with ``EvalContext.v_half`` in ``after_eos`` (see there). The hooks, in the order
they are called:

1. ``after_eos(sim, ctx)``: after density and EOS, before the force loop (strain rates,
   stress rates, tension cut-offs; may change ``state.p``).
2. ``rates(sim, ctx) -> bool``: compute ``state.a``/``state.dedt`` (and the rates of its
   integrated arrays); return True if it replaced the hydro force loop.
3. ``end_step(sim, dt)``: after the closing kick (radial return, fracture, phase changes).
4. ``dt_limit(sim, rows=None) -> float | array``: an upper bound on the next time step
   (s), for all particles or one per active particle (``state.active_index``; per
   particle of the index array ``rows`` if given).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from .boundaries import extend_to_ghosts

if TYPE_CHECKING:
    from .neighbours import NeighbourList
    from .simulation import Simulation

#: ``EvalContext.pair_out`` when nothing is stored
_NO_PAIRS = np.zeros((0, 4))


@dataclass
class EvalContext:
    """What one evaluation of the rates works on.

    Arrays indexed ``j >= state.n`` in ``nl`` are boundary ghosts; ``ext(a)`` extends a
    per-particle array to the ghosts (their sources' values)."""

    nl: NeighbourList
    xe: np.ndarray
    ve: np.ndarray
    src: np.ndarray | None
    e: np.ndarray
    extra: dict[str, np.ndarray] = field(default_factory=dict)
    #: the step (s) of the particles finishing one at this evaluation: one for all, or (n,)
    #: per particle with 0 for those in mid-step (``run.step_levels`` > 1)
    dt: float | np.ndarray = 0.0
    #: the step's half-step velocity v_n+1/2 (extended to the ghosts; None outside a step,
    #: dt = 0): a field that is a function of the configuration, like the elastic stress,
    #: drifts with it as x does, F_n+1 = F_n + dt F'(x_n+1, v_n+1/2), and stays in step with
    #: x (integrated with ``ve``, the predicted velocity, it drifts off and a resting solid
    #: is unstable; docs/solid.md)
    v_half: np.ndarray | None = None
    #: cylindrical runs: the rings' kernel-smoothed hoop strain rate v_r / r (1/s, (n,)) at
    #: ``v_drift`` and at ``ve``, summed with the density (``Simulation._hoop_rates``);
    #: () in planar runs
    hoop_rates: tuple = ()
    #: block time steps: the particles finishing a step here (their rates are used; the
    #: others are in mid-step, neighbours only, and ``nl`` holds only these rows); None: all
    due: np.ndarray | None = None
    #: ... and the particles whose present state they need (``due`` and their neighbours:
    #: density and EOS are fresh only for these); None: all
    halo: np.ndarray | None = None
    #: ... the lists the force loops run over (the ``due`` rows whole, the other ``halo``
    #: rows with their due neighbours only; ``neighbours.force_lists``) and the (nnz, 4)
    #: array they store each pair's acceleration and de/dt in, for ``sph.pair_kicks``;
    #: None: ``nl``, nothing stored
    force_nl: NeighbourList | None = None
    pair_rates: np.ndarray | None = None
    #: what is made once per evaluation from arrays that do not change while it lasts
    #: (``once``; the simulation's neighbour search puts the extended h in it)
    memo: dict = field(default_factory=dict, repr=False)

    def once(self, key: str, make):
        """``make()`` at the first call with ``key`` in this evaluation, kept for the next."""
        hit = self.memo.get(key)
        if hit is None:
            hit = self.memo[key] = make()
        return hit

    def h_e(self, sim: Simulation) -> np.ndarray:
        """h extended to the ghosts (h is fixed within an evaluation)."""
        return self.once("h", lambda: self.ext(sim.state.h))

    def pair_masses(self, sim: Simulation) -> tuple:
        """``sim.pair_masses(src)``, made once per evaluation (x is fixed within one)."""
        return self.once("pair_masses", lambda: sim.pair_masses(self.src))

    def rho_e(self, sim: Simulation) -> np.ndarray:
        """The summed density extended to the ghosts; fixed once the evaluation's density is
        done, which is before any stage sees the context."""
        return self.once("rho", lambda: self.ext(sim.state.rho))

    @property
    def forces(self) -> NeighbourList:
        """The lists of the force loops: ``force_nl``, or ``nl``."""
        return self.nl if self.force_nl is None else self.force_nl

    @property
    def pair_out(self) -> np.ndarray:
        """``pair_rates``, or an empty (0, 4) array (the force loops then store nothing)."""
        return _NO_PAIRS if self.pair_rates is None else self.pair_rates

    def dt_each(self, n: int) -> np.ndarray:
        """``dt`` per particle, (n,)."""
        return self.dt if isinstance(self.dt, np.ndarray) else np.full(n, float(self.dt))

    def roles(self, n: int) -> np.ndarray:
        """(n,) int8: 2 finishing a step, 1 a neighbour of one (present state only), 0
        neither (untouched)."""
        if self.due is None:
            return np.full(n, 2, dtype=np.int8)
        return self.due.astype(np.int8) + self.halo.astype(np.int8)

    @property
    def v_drift(self) -> np.ndarray:
        """The velocity configuration-like fields drift with: ``v_half``, or ``ve``."""
        return self.ve if self.v_half is None else self.v_half

    @property
    def hoop_rate_ve(self) -> np.ndarray:
        """The hoop strain rate at ``ve``, the partner of the pair work's hoop force."""
        return self.hoop_rates[1]

    def ext(self, arr: np.ndarray) -> np.ndarray:
        return extend_to_ghosts(arr, self.src)


class Stage:
    """Base class of physics stages; every hook is optional."""

    #: extra state array -> its rate array (both in state.extra)
    integrated: dict[str, str] = {}
    #: extra array name -> (units, description), for output metadata
    extra_meta: dict[str, tuple[str, str]] = {}
    #: True if the stage keeps state on particle pairs (block time steps refuse it)
    stress_points: bool = False

    def setup(self, sim: Simulation) -> None:
        """Allocate this stage's arrays in ``sim.state.extra`` (skip those present: restart)."""

    def after_eos(self, sim: Simulation, ctx: EvalContext) -> None:
        pass

    def rates(self, sim: Simulation, ctx: EvalContext) -> bool:
        return False

    def end_step(self, sim: Simulation, dt: float | np.ndarray) -> None:
        """``dt``: the step just finished, one for all or (n,) per particle (0: in mid-step)."""

    def after_step_eos(self, sim: Simulation) -> None:
        """After the end-of-step EOS call (the state that is output and monitored)."""

    def dt_limit(self, sim: Simulation, rows=None) -> float | np.ndarray:
        return float("inf")


