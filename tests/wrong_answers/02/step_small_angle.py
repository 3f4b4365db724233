EXERCISE = "02.seed_step"
FAILS = ["alpha_eq7_new_theta"]
CAUSE = 'small-angle'


def seed_step(theta, omega, alpha, dt, g, L):
    """One step of eqs. (5)-(7) (returns theta_new, omega_new, alpha_new)."""
    # Wrong: sin omitted, the small-angle alpha = -(g/L) theta
    omega_new = omega + alpha * dt
    theta_new = theta + omega * dt
    alpha_new = -(g / L) * theta_new
    return theta_new, omega_new, alpha_new
