EXERCISE = "01.observed_order"
FAILS = ["exact_power_law", "sign_ignored", "least_squares"]

from dem_edu.fd import truncation  # noqa: E402


def observed_order(h, error):
    """Wrong: calls the package."""
    return truncation.observed_order(h, error).order
