EXERCISE = "14.hertz_restitution"

from dem_edu.contact.parameters import hertz_restitution as _package  # noqa: E402


def hertz_restitution(alpha):
    """Calls the package's Hertz restitution (an ODE solve)."""
    return _package(alpha)
