EXERCISE = "03.alpha"
FAILS = ["general_inputs", "scaling"]
CAUSE = {"scaling": r"is dx squared, in the denominator"}


def alpha(kappa, dt, dx):
    """Wrong: kappa*dt/dx*dx is (kappa*dt/dx)*dx = kappa*dt, an operator-precedence slip
    (right by accident whenever dx = 1)."""
    return float(kappa * dt / dx * dx)
