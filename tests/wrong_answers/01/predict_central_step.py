EXERCISE = "01.predict_forward_step"
FAILS = ["best_step"]
CAUSE = "central difference's eps"


def predict_forward_step():
    """Wrong: the central difference's eps^(1/3) remembered for the forward difference."""
    return 6e-6
