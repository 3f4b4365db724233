EXERCISE = "07.dashpot_energy"
FAILS = ["seed_sign_feeds_energy_in"]
CAUSE = 'changes the period'

import numpy as np  # noqa: E402


def dashpot_energy(seed_sign, mass, k_t, gamma_t, v0, n_periods):
    """Wrong: stops at n periods of the undamped spring, n 2 pi sqrt(m/k_t), instead of at the
    block's actual returns to xi = 0."""
    sign = 1.0 if seed_sign else -1.0
    t_end = n_periods * 2.0 * np.pi * np.sqrt(mass / k_t)
    steps = 8000 * n_periods
    dt = t_end / steps
    x, v = 0.0, float(v0)
    for _ in range(steps):
        a = (-k_t * x + sign * gamma_t * v) / mass
        v = v + a * dt
        x = x + v * dt
    return float((0.5 * mass * v**2 + 0.5 * k_t * x**2) / (0.5 * mass * v0**2))
