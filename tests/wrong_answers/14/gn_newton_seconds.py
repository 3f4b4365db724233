EXERCISE = "14.lammps_gamma_n"
FAILS = ["restitution_recovered", "matches_dem_edu"]
CAUSE = "per unit effective mass"

import math  # noqa: E402


def lammps_gamma_n(e, k, m_star):
    """Wrong: dem_edu's gamma [N s/m], not the damping per unit effective mass."""
    w0 = math.sqrt(k / m_star)
    ln_e = math.log(e)
    return m_star * 2.0 * w0 * abs(ln_e) / math.sqrt(math.pi**2 + ln_e**2)
