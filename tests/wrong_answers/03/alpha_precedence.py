EXERCISE = "03.alpha"
FAILS = ["general_inputs", "scaling"]


def alpha(kappa, dt, dx):
    """Wrong: kappa*dt/dx*dx is (kappa*dt/dx)*dx = kappa*dt, an operator-precedence slip
    (right by accident whenever dx = 1)."""
    return float(kappa * dt / dx * dx)
