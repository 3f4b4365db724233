EXERCISE = "02.seed_step"
FAILS = ["theta_eq6_old_omega"]
CAUSE = 'NEW omega'

import math  # noqa: E402


def seed_step(theta, omega, alpha, dt, g, L):
    """One step of eqs. (5)-(7) (returns theta_new, omega_new, alpha_new)."""
    # Wrong: theta advanced with the NEW omega (semi-implicit Euler, not eq. (6))
    omega_new = omega + alpha * dt
    theta_new = theta + omega_new * dt
    alpha_new = -(g / L) * math.sin(theta_new)
    return theta_new, omega_new, alpha_new
