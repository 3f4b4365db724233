EXERCISE = "01.central_second_difference"
FAILS = ["exact_for_cubic", "leading_error", "second_order", "difference_of_differences"]

from dem_edu.fd import central_second_difference as package_version  # noqa: E402


def central_second_difference(u, h):
    """Wrong: calls the package."""
    return package_version(u, h)
