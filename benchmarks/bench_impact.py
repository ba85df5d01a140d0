"""Wall time of whole impact runs at the study's resolution (issue 7, acceptance 6).

Runs each deck exactly as ``sphc run`` does (failure monitor, run-time savers, snapshots),
and prints particles, steps, simulated time, the verdict, wall and CPU time (set-up and
compilation separately from stepping) and particle-steps per second. Targets on 2 cores:
single wall under 1 minute, Whipple under 3 minutes.

    python benchmarks/bench_impact.py [DECK ...] [--t-end "10 us"] [--step-levels 3]
                                      [--json out.json]

Default decks: examples/single_wall_4600.yaml (1 mm sphere, 7 km/s: perforates) and
examples/whipple.yaml. Note the load average it prints: on a shared machine wall time
is not CPU time. With block time steps (``--step-levels``, or ``run.step_levels`` in the
deck) a step is a common step of several substeps; "particle updates" counts the particles
that finished a step in each substep (with the global step: particles x steps).
"""

from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
from pathlib import Path

from sphc_core.deck import load_deck
from sphc_core.impact.hooks import impact_hooks
from sphc_core.runner import run
from sphc_core.simulation import Simulation
from sphc_core.units import to_si

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_DECKS = [ROOT / "examples" / "single_wall_4600.yaml", ROOT / "examples" / "whipple.yaml"]


def bench(deck_path: Path, t_end: str | None, step_levels: int | None = None) -> dict:
    w0, c0 = time.perf_counter(), time.process_time()
    deck = load_deck(deck_path)
    update = {}
    if t_end is not None:
        update["t_end"] = to_si(t_end, "time", require_unit=True)
    if step_levels is not None:
        update["step_levels"] = step_levels
    deck = deck.model_copy(update={"run": deck.run.model_copy(update=update)})
    sim = Simulation.from_deck(deck, deck_file=str(deck_path))
    sim.step()  # compiles (or loads from the on-disk cache) every loop of this deck
    updates0 = sim.particle_steps
    w1, c1 = time.perf_counter(), time.process_time()
    hooks = impact_hooks(sim, deck_path)
    with tempfile.TemporaryDirectory() as out:
        summary = run(sim, out, progress=False, on_step=hooks.on_step if hooks else None)
        verdict = hooks.finish(sim, Path(out)) if hooks else ""
    w2, c2 = time.perf_counter(), time.process_time()
    steps = summary.steps
    return {"deck": deck_path.name, "particles": sim.state.n, "steps": steps,
            "step_levels": sim.deck.run.step_levels, "particle_updates": sim.particle_steps - updates0,
            "t_us": sim.state.t * 1e6, "verdict": verdict.splitlines()[0] if verdict else "",
            "setup_wall_s": w1 - w0, "setup_cpu_s": c1 - c0,
            "run_wall_s": w2 - w1, "run_cpu_s": c2 - c1,
            "particle_steps_per_s": (sim.particle_steps - updates0) / max(w2 - w1, 1e-12),
            "particle_steps_per_cpu_s": (sim.particle_steps - updates0) / max(c2 - c1, 1e-12),
            "tree_searches": sim.neighbour_search.searches, "neighbour_calls": sim.neighbour_search.calls,
            "load_average": os.getloadavg()[0]}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("decks", nargs="*", type=Path, default=DEFAULT_DECKS)
    ap.add_argument("--t-end", help="override the decks' end time, e.g. '2 us'")
    ap.add_argument("--step-levels", type=int, help="override run.step_levels (block time steps)")
    ap.add_argument("--json", type=Path, help="also write the rows as JSON")
    args = ap.parse_args(argv)
    rows = []
    for deck_path in args.decks:
        r = bench(deck_path, args.t_end, args.step_levels)
        rows.append(r)
        print(f"{r['deck']}: {r['particles']} particles, {r['steps']} steps to {r['t_us']:.2f} us "
              f"(step_levels {r['step_levels']}, {r['particle_updates']:.4g} particle updates); "
              f"set-up {r['setup_wall_s']:.1f} s; run wall {r['run_wall_s']:.1f} s, "
              f"CPU {r['run_cpu_s']:.1f} s; {r['particle_steps_per_s']:.3g} particle-steps/s "
              f"({r['particle_steps_per_cpu_s']:.3g} per CPU-second); load {r['load_average']:.1f}; "
              f"tree searches {r['tree_searches']} in {r['neighbour_calls']} neighbour calls\n"
              f"  {r['verdict']}", flush=True)
    if args.json:
        args.json.write_text(json.dumps(rows, indent=2))


if __name__ == "__main__":
    main()
