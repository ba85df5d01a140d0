"""Hydro pair-loop speed: pair interactions per second and particle-steps per second.

    python benchmarks/bench_hydro.py [--sizes 1e4,1e5,1e6] [--dims 2,3] [--steps 5]

A jittered lattice of ideal gas with random velocities (so viscosity is active). 'Pair
interactions' counts (i, j) visits of the gather loop (each pair twice, once from each side).
Particle-steps per second times whole leapfrog steps (neighbour search, density, EOS,
forces, time step). Numba compilation is excluded (one warm-up step first).
"""

from __future__ import annotations

import argparse
import os
import time

import numba
import numpy as np

from sphc_core.deck import load_deck_text
from sphc_core.simulation import Simulation
from sphc_core.sph import density_loop, hydro_loop


def make_sim(n: int, dim: int) -> Simulation:
    side = round(n ** (1.0 / dim))
    dx = 1.0 / side
    lower = ", ".join(['"0 m"'] * dim)
    upper = ", ".join(['"1 m"'] * dim)
    deck = load_deck_text(f"""
geometry: {dim}d
materials:
  gas: {{eos: {{name: ideal_gas, gamma: 1.4}}}}
bodies:
  - {{name: box, material: gas, shape: {{kind: box, lower: [{lower}], upper: [{upper}]}},
     spacing: "{dx} m", density: "1 kg/m^3", pressure: "1 Pa"}}
run: {{t_end: "1 s"}}
output: {{snapshots: false}}
""")
    sim = Simulation.from_deck(deck)
    rng = np.random.default_rng(1)
    sim.state.x += rng.uniform(-0.1 * dx, 0.1 * dx, sim.state.x.shape)
    sim.state.v[:] = rng.normal(0.0, 0.1, sim.state.v.shape)
    sim.refresh()
    return sim


def bench(n: int, dim: int, steps: int) -> dict:
    sim = make_sim(n, dim)
    st = sim.state
    nl, xe, ve, src = sim._neighbours(st.x, st.v, st.h)
    visc = sim.models.viscosity
    hydro_rates = hydro_loop(sim.models.kernel, visc, st.dim)
    summation_density = density_loop(sim.models.kernel, st.dim)
    mu = np.zeros(st.n)
    args = (xe, ve, st.m, st.h, st.rho, st.p, st.cs, nl.offsets, nl.indices, st.n,
            visc.coefficients(), st.a, st.dedt, mu, np.zeros((0, 4)))
    hydro_rates(*args)
    reps = max(1, int(2e7 // max(nl.indices.size, 1)))
    t0, c0 = time.perf_counter(), time.process_time()
    for _ in range(reps):
        hydro_rates(*args)
    t_force = (time.perf_counter() - t0) / reps
    # CPU time of all threads: pairs per core-second, robust to other load on the machine
    cpu_force = (time.process_time() - c0) / reps
    # the same loop storing every pair's terms, as block time steps do (sph.pair_kicks)
    stored = args[:-1] + (np.empty((nl.indices.size, 4)),)
    hydro_rates(*stored)
    t0 = time.perf_counter()
    for _ in range(reps):
        hydro_rates(*stored)
    t_store = (time.perf_counter() - t0) / reps
    t0 = time.perf_counter()
    for _ in range(reps):
        summation_density(xe, st.m, st.h, st.rho_corr, np.zeros(st.n), nl.offsets, nl.indices,
                          st.n, st.rho)
    t_density = (time.perf_counter() - t0) / reps
    from sphc_core.neighbours import find_neighbours

    t0 = time.perf_counter()
    find_neighbours(st.x, st.h, 2.0)
    t_search = time.perf_counter() - t0
    sim.step()
    t0 = time.perf_counter()
    for _ in range(steps):
        sim.step()
    t_step = (time.perf_counter() - t0) / steps
    return dict(n=st.n, dim=dim, pairs_per_particle=nl.indices.size / st.n,
                force_pairs_per_s=nl.indices.size / t_force,
                force_pairs_per_cpu_s=nl.indices.size / cpu_force,
                stored_pairs_per_s=nl.indices.size / t_store,
                density_pairs_per_s=nl.indices.size / t_density,
                search_s=t_search, step_s=t_step, particle_steps_per_s=st.n / t_step)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--sizes", default="1e4,1e5,1e6")
    ap.add_argument("--dims", default="2,3")
    ap.add_argument("--steps", type=int, default=5)
    args = ap.parse_args()
    print(f"threads: {numba.get_num_threads()} (cores {os.cpu_count()})")
    print(f"load average: {os.getloadavg()[0]:.2f}")
    print(f"{'dim':>3} {'N':>9} {'nbrs':>5} {'force pairs/s':>14} {'per core-s':>11} "
          f"{'stored':>9} {'density pairs/s':>16} "
          f"{'search s':>9} {'step s':>8} {'particle-steps/s':>17}")
    for dim in (int(d) for d in args.dims.split(",")):
        for n in (int(float(s)) for s in args.sizes.split(",")):
            r = bench(n, dim, args.steps)
            print(f"{dim:>3} {r['n']:>9} {r['pairs_per_particle']:>5.0f} "
                  f"{r['force_pairs_per_s']:>14.3g} {r['force_pairs_per_cpu_s']:>11.3g} "
                  f"{r['stored_pairs_per_s']:>9.3g} {r['density_pairs_per_s']:>16.3g} "
                  f"{r['search_s']:>9.3f} {r['step_s']:>8.3f} {r['particle_steps_per_s']:>17.3g}",
                  flush=True)


if __name__ == "__main__":
    main()
