EXERCISE = "02.seed_step"
FAILS = ["theta_eq6_old_omega"]
CAUSE = 'theta \\+ omega\\*dt .* with the old omega'

import math  # noqa: E402


def seed_step(theta, omega, alpha, dt, g, L):
    """One step of eqs. (5)-(7) (returns theta_new, omega_new, alpha_new)."""
    # Wrong: a Taylor term 1/2 alpha dt^2 added to eq. (6)
    omega_new = omega + alpha * dt
    theta_new = theta + omega * dt + 0.5 * alpha * dt**2
    alpha_new = -(g / L) * math.sin(theta_new)
    return theta_new, omega_new, alpha_new
