EXERCISE = "03.predict_growth"
FAILS = ["growth_at_0_51"]
CAUSE = r"shortest wave is theta = 9pi/10, not pi"


def predict_growth():
    """Wrong: von Neumann's alpha <= 1/2 read as the bound of the 11-point bar too."""
    return "grows"
