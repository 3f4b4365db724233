EXERCISE = "02.seed_step"
FAILS = ["omega_eq5", "seed_printed_row"]
CAUSE = 'omega \\+ alpha\\*dt'

import math  # noqa: E402


def seed_step(theta, omega, alpha, dt, g, L):
    """One step of eqs. (5)-(7) (returns theta_new, omega_new, alpha_new)."""
    # Wrong: dt squared in eq. (5)
    omega_new = omega + alpha * dt**2
    theta_new = theta + omega * dt
    alpha_new = -(g / L) * math.sin(theta_new)
    return theta_new, omega_new, alpha_new
