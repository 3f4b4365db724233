EXERCISE = "01.central_second_difference"
FAILS = ["exact_for_cubic", "leading_error", "second_order", "difference_of_differences"]

import dem_edu.fd as fd  # noqa: E402


def central_second_difference(u, h):
    """Wrong: applies the package's stencil table instead of writing the formula."""
    return fd.apply_stencil(u, h, "central_second")
