EXERCISE = "14.lammps_gamma_n"

from dem_edu.contact.parameters import linear_from_stiffness  # noqa: E402


def lammps_gamma_n(e, k, m_star):
    """Calls the package's linear law from k and e."""
    return linear_from_stiffness(k, e, m_star).gamma / m_star
