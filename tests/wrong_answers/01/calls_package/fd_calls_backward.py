EXERCISE = "01.forward_difference"
FAILS = ["exact_for_quadratic", "telescopes", "first_order", "leading_error"]

from dem_edu.fd.stencils import backward_difference  # noqa: E402


def forward_difference(u, h):
    """Wrong: the package's backward difference holds the same numbers; still a package call."""
    return backward_difference(u, h)
