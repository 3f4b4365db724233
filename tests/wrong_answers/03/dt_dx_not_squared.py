EXERCISE = "03.largest_stable_dt"
FAILS = ["seed_marginal", "alpha_is_half", "scaling"]
CAUSE = {"scaling": r"grows with dx squared"}


def largest_stable_dt(kappa, dx):
    """Wrong: dt_max = dx/(2 kappa), dx not squared (right by accident at dx = 1)."""
    return float(0.5 * dx / kappa)
