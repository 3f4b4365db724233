EXERCISE = "02.seed_step"
FAILS = ["alpha_eq7_new_theta"]
CAUSE = 'OLD theta'

import math  # noqa: E402


def seed_step(theta, omega, alpha, dt, g, L):
    """One step of eqs. (5)-(7) (returns theta_new, omega_new, alpha_new)."""
    # Wrong: alpha evaluated at the old theta (one time level behind)
    omega_new = omega + alpha * dt
    theta_new = theta + omega * dt
    alpha_new = -(g / L) * math.sin(theta)
    return theta_new, omega_new, alpha_new
