EXERCISE = "03.largest_stable_dt"
FAILS = ["seed_marginal", "alpha_is_half"]
CAUSE = {"alpha_is_half": r"2-D five-point scheme"}


def largest_stable_dt(kappa, dx):
    """Wrong: alpha <= 1/4, the limit of the 2-D five-point scheme, not the 1-D bar's 1/2."""
    return float(0.25 * dx**2 / kappa)
