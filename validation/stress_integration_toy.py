"""The stress integration of docs/solid.md section 2 on one degree of freedom.

An elastic element: x'' = -k s (the stress force), s' = g x' (the stress rate), so
s = g x and x oscillates at omega = sqrt(k g). The leapfrog kicks v with the stored force,
drifts x with the half-step velocity, evaluates, and kicks again. Two ways to advance s:

* "predicted" (sphc before session 6): s is integrated like the energy, kicked with the
  stored rate, the force evaluated at s + dt s'_old, the rate taken at the predicted
  velocity v + dt a_old, then s closed with the mean of the two rates;
* "drift" (since session 6): s drifts with the half-step velocity as x does,
  s_n+1 = s_n + dt g v_n+1/2, and stays equal to g x.

Prints the energy v^2/2 + k s^2/(2 g) after 20,000 steps over its start:
``python validation/stress_integration_toy.py``.
"""

from __future__ import annotations

import math


def energy_ratio(omega_dt: float, scheme: str, steps: int = 20_000) -> float:
    k, g, dt = 1.0, omega_dt**2, 1.0
    x, v, s = 0.0, 1.0, 0.0
    a, s_rate = -k * s, g * v
    e0 = 0.5 * v * v + 0.5 * k / g * s * s
    for _ in range(steps):
        v_half = v + 0.5 * dt * a
        x += dt * v_half
        if scheme == "predicted":
            v_pred = v_half + 0.5 * dt * a
            s_half = s + 0.5 * dt * s_rate
            a, s_rate = -k * (s_half + 0.5 * dt * s_rate), g * v_pred
            v = v_half + 0.5 * dt * a
            s = s_half + 0.5 * dt * s_rate
        else:
            s += dt * g * v_half
            a = -k * s
            v = v_half + 0.5 * dt * a
        if not math.isfinite(v):
            return math.inf
    return (0.5 * v * v + 0.5 * k / g * s * s) / e0


def main() -> None:
    print("omega dt   predicted     drift")
    for w in (0.1, 0.3, 0.5, 1.0):
        print(f"{w:8.2f}  {energy_ratio(w, 'predicted'):10.4g}  {energy_ratio(w, 'drift'):8.4f}")


if __name__ == "__main__":
    main()
