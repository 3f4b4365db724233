EXERCISE = "05.restitution"

from dem_edu.contact.parameters import linear_collision  # noqa: E402


def restitution(k, gamma, m_star):
    """Only calls the package's closed form."""
    return linear_collision(k, gamma, m_star).e
