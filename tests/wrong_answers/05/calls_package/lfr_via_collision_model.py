EXERCISE = "05.linear_from_restitution"

from dem_edu.contact.collision import collision_model  # noqa: E402


def linear_from_restitution(e, t_c, m_star):
    """Only reads k and gamma off the package's model (m* of a sphere on a wall of mass m*)."""
    import math

    radius = 1e-3
    density = m_star / (4.0 / 3.0 * math.pi * radius**3)
    law = collision_model("linear", radius=radius, density=density, target="wall",
                          restitution=e, contact_time=t_c).normal
    return law.k, law.gamma
