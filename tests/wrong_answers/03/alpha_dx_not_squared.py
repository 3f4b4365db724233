EXERCISE = "03.alpha"
FAILS = ["seed_six_cases", "general_inputs", "scaling"]


def alpha(kappa, dt, dx):
    """Wrong: alpha = kappa*dt/dx, the square of dx forgotten."""
    return float(kappa * dt / dx)
