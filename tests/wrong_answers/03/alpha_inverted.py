EXERCISE = "03.alpha"
FAILS = ["seed_six_cases", "general_inputs", "scaling"]
CAUSE = {"scaling": r"upside down"}


def alpha(kappa, dt, dx):
    """Wrong: alpha = kappa*dx**2/dt, dt and dx**2 swapped."""
    return float(kappa * dx**2 / dt)
