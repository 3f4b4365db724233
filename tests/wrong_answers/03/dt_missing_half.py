EXERCISE = "03.largest_stable_dt"
FAILS = ["seed_marginal", "alpha_is_half"]
CAUSE = {"alpha_is_half": r"the factor 1/2 is missing"}


def largest_stable_dt(kappa, dx):
    """Wrong: dt_max = dx**2/kappa, the factor 1/2 of alpha <= 1/2 missing."""
    return float(dx**2 / kappa)
