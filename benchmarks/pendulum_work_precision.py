"""Work-precision figures for the seed's pendulum, printed as a table (never asserted).

Run:  python benchmarks/pendulum_work_precision.py [--repeats R] [--max-steps N]

For each integrator and each number of steps per period: Δt, ω0Δt, the error over one period
max_n |θ_n - θ(t_n)| against the exact (Jacobi elliptic) solution, the evaluations of α, and
the wall time of the integration (median of repeats).  Then, per integrator, the observed order
and the cost to reach an error of 1e-4 rad.  Speed depends on the machine.
"""

from __future__ import annotations

import argparse

import numpy as np

from dem_edu.pendulum import work_precision


def main(argv=None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--max-steps", type=int, default=4096,
                        help="largest number of steps per period (a power of two >= 32)")
    args = parser.parse_args(argv)
    counts = tuple(2**j for j in range(4, int(np.log2(args.max_steps)) + 1))
    wp = work_precision(n_per_period=counts, repeats=args.repeats)
    print(f"pendulum θ0 = {wp.theta0:.6f} rad, g = {wp.g} m/s², L = {wp.L} m, "
          f"T = {wp.period:.6f} s; wall time = median of {args.repeats}")
    print(f"{'method':<20} {'steps':>6} {'dt [s]':>10} {'w0*dt':>7} {'error [rad]':>12} "
          f"{'n_evals':>8} {'wall [s]':>10} {'us/step':>8}")
    for c in wp.curves:
        for n, dt, h, e, ev, w in zip(c.n_steps, c.dt, c.stability_number, c.error, c.n_evals,
                                      c.wall_time, strict=True):
            print(f"{c.method:<20} {n:>6d} {dt:>10.3e} {h:>7.4f} {e:>12.3e} {ev:>8d} "
                  f"{w:>10.3e} {1e6 * w / n:>8.2f}")
    print()
    print(f"{'method':<20} {'order':>6} {'evals to 1e-4':>14} {'wall to 1e-4 [s]':>17}")
    for c in wp.curves:
        ok = np.flatnonzero(c.error <= 1e-4)
        evals = f"{c.n_evals[ok[0]]:d}" if ok.size else "-"
        wall = f"{c.wall_time[ok[0]]:.3e}" if ok.size else "-"
        print(f"{c.method:<20} {c.observed_order:>6.2f} {evals:>14} {wall:>17}")


if __name__ == "__main__":
    main()
