"""Steps per second of each integrator (median of repeats), and the ratio to velocity Verlet.

Run:  python benchmarks/integrators_speed.py [--n-particles N] [--steps S] [--repeats R]

The problem is N independent oscillators in 3-D, x'' = -ω0² x with state (N, 3), so the cost
per step is what the engine pays per force evaluation plus the integrator's own arithmetic.
Printed, never asserted: speed depends on the machine.
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

from dem_edu.integrate import EVALS_PER_STEP, METHODS, integrate


def steps_per_second(method: str, n_particles: int, n_steps: int, repeats: int) -> float:
    rng = np.random.default_rng(0)
    x0 = rng.standard_normal((n_particles, 3))
    v0 = rng.standard_normal((n_particles, 3))
    omega0 = 1.0

    def a(x, v, t):
        return -(omega0**2) * x

    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        integrate(a, x0, v0, 0.01, n_steps, method, omega0=omega0)
        times.append(time.perf_counter() - start)
    return n_steps / statistics.median(times)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n-particles", type=int, default=1000)
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args(argv)
    rates = {m: steps_per_second(m, args.n_particles, args.steps, args.repeats) for m in METHODS}
    ref = rates["velocity_verlet"]
    print(f"{args.n_particles} oscillators in 3-D, {args.steps} steps, "
          f"median of {args.repeats} repeats")
    print(f"{'method':<22}{'evals/step':>11}{'steps/s':>12}{'vs velocity Verlet':>20}")
    for m in METHODS:
        print(f"{m:<22}{EVALS_PER_STEP[m]:>11d}{rates[m]:>12.0f}{rates[m] / ref:>20.2f}")


if __name__ == "__main__":
    main()
