EXERCISE = "02.seed_step"
FAILS = ["alpha_eq7_new_theta"]
CAUSE = 'g/L is missing'

import math  # noqa: E402


def seed_step(theta, omega, alpha, dt, g, L):
    """One step of eqs. (5)-(7) (returns theta_new, omega_new, alpha_new)."""
    # Wrong: the factor g/L dropped (it would go unseen in a test with g/L = 1)
    omega_new = omega + alpha * dt
    theta_new = theta + omega * dt
    alpha_new = -math.sin(theta_new)
    return theta_new, omega_new, alpha_new
