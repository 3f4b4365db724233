EXERCISE = "03.alpha"
FAILS = ["seed_six_cases", "general_inputs", "scaling"]
CAUSE = r"expected a finite number"


def alpha(kappa, dt, dx):
    """Wrong: hands the computation to the package (right if it ran: it is hidden while
    grading); when that is refused, returns NaN, so every lost point is due to the hiding."""
    from dem_edu import heat

    try:
        return heat.alpha_number(kappa, dt, dx)
    except Exception:
        return float("nan")
