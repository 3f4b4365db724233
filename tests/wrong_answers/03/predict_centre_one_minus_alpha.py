EXERCISE = "03.predict_centre"
FAILS = ["centre_after_one_step"]
CAUSE = r"weight 1 - alpha on the centre"


def predict_centre():
    """Wrong: the centre keeps the weight 1 - alpha (as if only one neighbour took a share)."""
    return 2 * 0.51 * 20.0 + (1 - 0.51) * 100.0
