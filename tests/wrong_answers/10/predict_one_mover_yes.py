EXERCISE = "10.predict_one_mover"
FAILS = ["one_particle_cannot"]
CAUSE = "at most its own\\s+displacement"


def predict_one_mover():
    """Wrong: one particle moving the full skin would seem enough."""
    return "yes"
