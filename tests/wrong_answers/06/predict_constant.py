EXERCISE = "06.predict_fast_restitution"
FAILS = ["prediction"]
CAUSE = "06.least_bouncy_impact"


def predict_fast_restitution():
    """Wrong: "k2 stops at kp, so e stays sqrt(k1/kp)" (the loading beyond delta* forgotten)."""
    return "constant"
