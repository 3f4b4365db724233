EXERCISE = "03.alpha"
FAILS = ["seed_six_cases", "general_inputs", "scaling"]
CAUSE = {"scaling": r"is dx squared, in the denominator"}


def alpha(kappa, dt, dx):
    """Wrong: alpha = kappa*dt/dx, the square of dx forgotten."""
    return float(kappa * dt / dx)
