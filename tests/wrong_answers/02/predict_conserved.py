EXERCISE = "02.predict_energy_factor"
FAILS = ["energy_factor"]
CAUSE = "does not conserve"


def predict_energy_factor():
    """Wrong: assumes the scheme conserves the energy of the exact motion."""
    return 1.0
