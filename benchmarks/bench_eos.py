"""Cost of one equation-of-state evaluation per particle, by regime (sphc EOS).

The sphc EOS runs as an array pass twice per step (predicted and corrected state) for every
material. Its cost depends on the regime: solid and liquid states have closed forms, plateau
states take a finite-difference sound speed (four more state evaluations), ionising vapour
solves the Saha equation inside a temperature inversion. Prints nanoseconds per particle
for each regime on 1e5 random states of 2024-T81.

    python benchmarks/bench_eos.py [--material 2024-T81] [--n 100000]
"""

from __future__ import annotations

import argparse
import os
import time

import numba
import numpy as np

import sphc_materials

#: (regime, rho range kg/m^3, specific energy range J/kg), chosen for 2024-T81
REGIMES = [
    ("solid at rest", (2780.0, 2780.0), (0.0, 0.0)),
    ("compressed solid", (2800.0, 4000.0), (0.0, 5e5)),
    ("hot liquid", (2400.0, 3500.0), (2e6, 4e6)),
    ("vaporisation plateau", (100.0, 2300.0), (4e6, 8e6)),
    ("atomic vapour", (0.1, 100.0), (1.5e7, 1.8e7)),
    ("ionising vapour", (1.0, 100.0), (2e7, 5e7)),
]


def main(argv=None) -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--material", default="2024-T81")
    ap.add_argument("--n", type=int, default=100_000)
    ap.add_argument("--reps", type=int, default=5)
    args = ap.parse_args(argv)
    eos = sphc_materials.get(args.material).create_eos("sphc")
    rng = np.random.default_rng(0)
    n = args.n
    p, cs, T = np.empty(n), np.empty(n), np.empty(n)
    phase = np.empty(n, dtype=np.int8)
    print(f"threads: {numba.get_num_threads()}, load average: {os.getloadavg()[0]:.2f}")
    print(f"{'regime':<22} {'ns/particle':>12}  phases")
    for name, (r0, r1), (e0, e1) in REGIMES:
        rho, e = rng.uniform(r0, r1, n), rng.uniform(e0, e1, n)
        eos.evaluate(rho, e, p, cs, T, phase)  # compile / warm
        t0 = time.perf_counter()
        for _ in range(args.reps):
            eos.evaluate(rho, e, p, cs, T, phase)
        ns = (time.perf_counter() - t0) / args.reps / n * 1e9
        print(f"{name:<22} {ns:>12.1f}  {np.bincount(phase, minlength=6).tolist()}")


if __name__ == "__main__":
    main()
