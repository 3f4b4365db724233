EXERCISE = "02.seed_step"
FAILS = ["alpha_eq7_new_theta"]
CAUSE = 'new alpha must be -\\(g/L\\) sin\\(theta_new\\)'

import math  # noqa: E402


def seed_step(theta, omega, alpha, dt, g, L):
    """One step of eqs. (5)-(7) (returns theta_new, omega_new, alpha_new)."""
    # Wrong: L/g instead of g/L
    omega_new = omega + alpha * dt
    theta_new = theta + omega * dt
    alpha_new = -(L / g) * math.sin(theta_new)
    return theta_new, omega_new, alpha_new
