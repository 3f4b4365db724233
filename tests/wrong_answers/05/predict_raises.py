EXERCISE = "05.predict_damped_limit"
FAILS = ["prediction"]
CAUSE = "05.unstable_step"


def predict_damped_limit():
    """Wrong: "damping stabilises", true of the physics, not of the step."""
    return "raises"
