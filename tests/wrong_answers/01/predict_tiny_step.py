EXERCISE = "01.predict_forward_step"
FAILS = ["best_step"]
CAUSE = "round-off|cancels"


def predict_forward_step():
    """Wrong: truncation only in mind, so the smallest step one dares to write."""
    return 1e-12
