EXERCISE = "02.predict_energy_factor"
FAILS = ["energy_factor"]
CAUSE = "amplitude.*square"


def predict_energy_factor():
    """Wrong: the modulus of the eigenvalue, the growth of the amplitude, not of the energy."""
    return (1.0 + 0.1**2) ** 0.5
