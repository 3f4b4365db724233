EXERCISE = "07.dashpot_energy"
FAILS = ["seed_sign_feeds_energy_in", "package_sign_takes_energy_out"]
CAUSE = 'inverse'

import numpy as np  # noqa: E402


def dashpot_energy(seed_sign, mass, k_t, gamma_t, v0, n_periods):
    """Wrong: the two signs swapped (the seed's + read as the damping one)."""
    sign = -1.0 if seed_sign else 1.0
    dt = 2.0 * np.pi * np.sqrt(mass / k_t) / 4000.0
    x, v, passes = 0.0, float(v0), 0
    while True:
        a = (-k_t * x + sign * gamma_t * v) / mass
        v_new = v + a * dt
        x_new = x + v_new * dt
        if x < 0.0 <= x_new:
            passes += 1
            if passes == n_periods:
                frac = -x / (x_new - x)
                return float(((v + frac * (v_new - v)) / v0) ** 2)
        x, v = x_new, v_new
