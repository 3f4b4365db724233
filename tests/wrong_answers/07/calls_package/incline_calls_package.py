EXERCISE = "07.incline_acceleration"

from dem_edu.contact.demos import incline_theory  # noqa: E402


def incline_acceleration(theta, mu_s, mu_d, g, rolling):
    """Calls the package's theory."""
    return float(incline_theory(theta, mu_s=mu_s, mu_d=mu_d, g=g, rotation_locked=not rolling))
