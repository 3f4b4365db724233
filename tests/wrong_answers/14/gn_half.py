EXERCISE = "14.lammps_gamma_n"
FAILS = ["restitution_recovered", "matches_dem_edu"]
CAUSE = "exp\\(-gamma_n t/2\\)"

import math  # noqa: E402


def lammps_gamma_n(e, k, m_star):
    """Wrong: half the damping, as if the amplitude decayed as exp(-gamma_n t)."""
    w0 = math.sqrt(k / m_star)
    ln_e = math.log(e)
    return w0 * abs(ln_e) / math.sqrt(math.pi**2 + ln_e**2)
