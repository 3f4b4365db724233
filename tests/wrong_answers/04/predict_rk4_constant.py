EXERCISE = "04.predict_rk4_energy"
FAILS = ["rk4_energy_trend"]
CAUSE = r"RK4 is not symplectic"


def predict_rk4_energy():
    """Wrong: a fourth-order method taken to conserve the energy."""
    return "constant"
