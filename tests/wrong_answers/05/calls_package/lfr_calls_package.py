EXERCISE = "05.linear_from_restitution"

from dem_edu.contact.parameters import linear_from_restitution as _package  # noqa: E402


def linear_from_restitution(e, t_c, m_star):
    """Only calls the package's implementation."""
    p = _package(e, t_c, m_star)
    return p.k, p.gamma
