EXERCISE = "14.lammps_gamma_n"
FAILS = ["restitution_recovered", "matches_dem_edu"]
CAUSE = "the sign"

import math  # noqa: E402


def lammps_gamma_n(e, k, m_star):
    """Wrong: ln e used without its sign turned: a negative damping."""
    w0 = math.sqrt(k / m_star)
    ln_e = math.log(e)
    return 2.0 * w0 * ln_e / math.sqrt(math.pi**2 + ln_e**2)
