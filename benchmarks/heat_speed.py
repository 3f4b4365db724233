"""Speed of the FTCS heat bar: median wall time, grid-point updates per second, ratios.

Run: ``python benchmarks/heat_speed.py``. Prints figures; asserts nothing (speed is never a
test). Each case runs ``REPEATS`` times and the median is reported. The step is one vectorised
line per time step (``dem_edu.fd.stencils.central_second_difference``); for comparison the
same update is also timed as a plain Python loop over grid points (only here, to show what
vectorising buys) on the smaller grids.
"""

from __future__ import annotations

import statistics
import time

import numpy as np

from dem_edu import heat

REPEATS = 5
ALPHA = 0.4
STEPS = 200


def median_time(fn, repeats: int = REPEATS) -> float:
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def loop_ftcs(T0: np.ndarray, alpha: float, nt: int) -> np.ndarray:
    """Seed eq. (5), one grid point at a time (the loop the package avoids)."""
    T = [float(v) for v in T0]
    for _ in range(nt):
        T = [T[0]] + [alpha * (T[k + 1] + T[k - 1]) + (1 - 2 * alpha) * T[k]
                      for k in range(1, len(T) - 1)] + [T[-1]]
    return np.array(T)


def main() -> None:
    print(f"FTCS heat bar, alpha = {ALPHA}, {STEPS} steps, median of {REPEATS} runs")
    print(f"{'nx':>7} {'dx [m]':>9} {'time [s]':>10} {'updates/s':>11} "
          f"{'loop [s]':>10} {'loop/vec':>9}")
    base = None
    for kx in (10, 100, 1000, 10000, 100000):
        dx = heat.SEED.L / kx
        dt = ALPHA * dx**2 / heat.SEED.kappa

        def vec(dx=dx, dt=dt):
            return heat.ftcs(dt=dt, dx=dx, nt=STEPS)

        t_vec = median_time(vec)
        updates = STEPS * (kx - 1)
        loop_text, ratio_text = "-", "-"
        if kx <= 1000:
            T0 = heat.initial_profile(heat.grid(heat.SEED.L, dx))
            t_loop = median_time(lambda T0=T0: loop_ftcs(T0, ALPHA, STEPS), repeats=3)
            np.testing.assert_allclose(loop_ftcs(T0, ALPHA, STEPS), vec().T[-1], atol=1e-9)
            loop_text, ratio_text = f"{t_loop:.4f}", f"{t_loop / t_vec:.3g}"
        base = base or updates / t_vec
        print(f"{kx + 1:>7} {dx:>9.2e} {t_vec:>10.4f} {updates / t_vec:>11.3e} "
              f"{loop_text:>10} {ratio_text:>9}")
    print(f"(updates/s at the seed's 11 points: {base:.3e}; small grids are dominated by the "
          "per-step overhead, large ones by memory bandwidth)")

    print("\nThe seed's bar end to end (nx = 11, 30 steps):")
    t_seed = median_time(heat.ftcs, repeats=20)
    t_table = median_time(heat.seed_table, repeats=20)
    print(f"  heat.ftcs()       {t_seed * 1e3:8.3f} ms")
    print(f"  heat.seed_table() {t_table * 1e3:8.3f} ms")
    x0 = heat.grid()
    T0 = heat.initial_profile(x0)
    x = np.linspace(0, 10, 1001)
    t = np.linspace(50, 1500, 30)
    t_exact = median_time(lambda: heat.analytical(x, t, x0, T0))
    print(f"  heat.analytical() on 1001 x 30 points {t_exact * 1e3:8.3f} ms")


if __name__ == "__main__":
    main()
