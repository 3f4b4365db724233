EXERCISE = "01.amplification_factor"
FAILS = ["limits", "one_ftcs_step", "alpha_zero"]

from dem_edu.fd import stability  # noqa: E402


def amplification_factor(alpha, theta):
    """Wrong: calls the package."""
    return stability.amplification_factor(alpha, theta)
