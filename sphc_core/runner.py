"""Running a simulation with snapshots, progress and restart.

Snapshots are written at the first step at or after each multiple of ``run.output_every``
(or every ``run.output_steps`` steps), at the end, and when the run is interrupted, so
nothing computed is lost. ``restart(path)`` continues from any snapshot and reaches the
same state as the uninterrupted run, bit for bit (tested).
"""

from __future__ import annotations

import math
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from .deck import Deck
from .errors import ConfigError
from .output import SnapshotWriter, collect_provenance, read_snapshot
from .simulation import Simulation


@dataclass
class RunSummary:
    steps: int
    t: float
    wall: float
    n_particles: int
    snapshots: list[Path]
    out_dir: Path
    #: particles that finished a step, summed over the steps (block time steps: over the
    #: substeps; the global step: particles x steps)
    particle_updates: int = 0
    #: block time steps: levels, halvings of the shortest step, steps past their limit
    block_steps: str = ""

    @property
    def particle_steps_per_second(self) -> float:
        return self.particle_updates / max(self.wall, 1e-12)

    def line(self) -> str:
        return (f"done: {self.steps} steps to t = {self.t:.6g} s, {self.n_particles} particles, "
                f"wall {self.wall:.1f} s ({self.particle_steps_per_second:.3g} particle-steps/s)"
                f"{self.block_steps}; output in {self.out_dir}")


class _Progress:
    """A tqdm bar over simulated time on a terminal; a line every 10% otherwise."""

    def __init__(self, t0: float, t_end: float, enabled: bool):
        self.t_end, self.enabled, self.t0 = t_end, enabled, t0
        self.bar = None
        self.next_report = 0.1
        self.start = time.perf_counter()
        if enabled and sys.stderr.isatty():
            from tqdm import tqdm

            fmt = "{l_bar}{bar}| t={n:.4g}/{total:.4g} s [{elapsed}<{remaining}]{postfix}"
            self.bar = tqdm(total=t_end, initial=t0, unit="s(sim)", dynamic_ncols=True,
                            bar_format=fmt)

    def update(self, sim: Simulation, dt: float) -> None:
        if not self.enabled:
            return
        st = sim.state
        if self.bar is not None:
            self.bar.update(dt)
            self.bar.set_postfix_str(f"step {st.step} dt {dt:.3g} s", refresh=False)
            return
        frac = (st.t - self.t0) / max(self.t_end - self.t0, 1e-300)
        if frac >= self.next_report or st.t >= self.t_end:
            wall = time.perf_counter() - self.start
            eta = wall * (1 - frac) / frac if frac > 0 else math.inf
            print(f"  t = {st.t:.4g} s ({100 * frac:3.0f}%) step {st.step} dt {dt:.3g} s "
                  f"wall {wall:.1f} s ETA {eta:.0f} s", file=sys.stderr, flush=True)
            while self.next_report <= frac:
                self.next_report += 0.1

    def close(self):
        if self.bar is not None:
            self.bar.close()


def run(sim: Simulation, out_dir: str | Path | None = None, *, progress: bool = True,
        write: bool = True, on_step: Callable[[Simulation], bool | None] | None = None) -> RunSummary:
    """Step ``sim`` to its end time, writing snapshots to ``out_dir``.

    ``on_step`` may return True to stop early (e.g. once a verdict cannot change)."""
    deck = sim.deck
    out = Path(out_dir or deck.output.dir)
    writer = None
    if write and deck.output.snapshots:
        writer = SnapshotWriter(out, sim.deck_yaml(),
                                collect_provenance(sim.material_hashes(),
                                                   {"deck_file": sim.deck_file or ""}),
                                basename=deck.output.basename,
                                extra_meta={"h_floor": ("m", "smallest h allowed (sph.h_min)"),
                                            "rho_resid": ("kg/m^3", "quiet-start last-bit "
                                                          "density residual (sph.py)"),
                                            "step_ticks": ("1", "block time steps: the "
                                                           "particle's next step in units of "
                                                           "dt (run.step_levels)"),
                                            "open_kick_v": ("m/s", "block time steps: the "
                                                            "opening kick of the next step "
                                                            "(sph.pair_kicks)"),
                                            "open_kick_e": ("J/kg", "block time steps: the "
                                                            "opening kick of e of the next "
                                                            "step (sph.pair_kicks)"),
                                            **{k: v for stage in sim.stages
                                               for k, v in stage.extra_meta.items()}})
    written: list[Path] = []
    rc = deck.run
    st = sim.state

    def next_output_time(t: float) -> float:
        if rc.output_every is None:
            return math.inf
        return (math.floor(t / rc.output_every + 1e-9) + 1) * rc.output_every

    t_next = next_output_time(st.t)
    if writer is not None and st.step == 0:
        written.append(writer.write(st))
    bar = _Progress(st.t, rc.t_end, progress)
    start = time.perf_counter()
    steps0, updates0, halvings0, overruns0 = (st.step, sim.particle_steps, sim.step_halvings,
                                              sim.step_overruns)
    try:
        while not sim.done():
            dt = sim.step()
            st = sim.state
            bar.update(sim, dt)
            due = (st.t >= t_next - 1e-12 * rc.t_end) or (
                rc.output_steps is not None and st.step % rc.output_steps == 0)
            stop = bool(on_step(sim)) if on_step is not None else False
            if writer is not None and (due or stop or sim.done()):
                written.append(writer.write(st))
                t_next = next_output_time(st.t)
            if stop:
                break
    except KeyboardInterrupt:
        if writer is not None:
            written.append(writer.write(sim.state))
            print(f"\ninterrupted: state saved to {written[-1]} (continue with "
                  f"'sphc run --restart {written[-1]}')", file=sys.stderr)
        raise
    finally:
        bar.close()
    block = ""
    if rc.step_levels > 1:
        block = (f"; block time steps: {rc.step_levels} levels, "
                 f"{sim.step_halvings - halvings0} halvings of the shortest step, "
                 f"{sim.step_overruns - overruns0} particle steps past their stable step")
    return RunSummary(steps=sim.state.step - steps0, t=sim.state.t,
                      wall=time.perf_counter() - start, n_particles=sim.state.n,
                      snapshots=written, out_dir=out,
                      particle_updates=sim.particle_steps - updates0, block_steps=block)


def restart(path: str | Path) -> Simulation:
    """A Simulation continuing from snapshot ``path`` (deck and state from the file)."""
    snap = read_snapshot(path)
    deck = _stored_deck(snap.deck_text, str(path))
    return Simulation.from_state(deck, snap.state, require_units=False)


def _stored_deck(text: str, where: str) -> Deck:
    """Decks stored in snapshots are already validated and in SI (no unit strings)."""
    import yaml

    from .deck import Deck as DeckModel

    try:
        return DeckModel.model_validate(yaml.safe_load(text), context={"require_units": False})
    except Exception as exc:
        raise ConfigError(f"{where}: the deck stored in this snapshot is not valid: {exc}") from None


