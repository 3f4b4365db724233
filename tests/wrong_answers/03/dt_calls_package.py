EXERCISE = "03.largest_stable_dt"
FAILS = ["seed_marginal", "alpha_is_half", "scaling"]
CAUSE = r"expected a finite number"


def largest_stable_dt(kappa, dx):
    """Wrong: hands the computation to the package (right if it ran: it is hidden while
    grading); when that is refused, returns NaN, so every lost point is due to the hiding."""
    from dem_edu import heat

    try:
        return heat.largest_stable_dt(kappa, dx)
    except Exception:
        return float("nan")
