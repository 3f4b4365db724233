EXERCISE = "14.lammps_gamma_n"
FAILS = ["restitution_recovered", "matches_dem_edu"]
CAUSE = "the damping slows the oscillation"

import math  # noqa: E402


def lammps_gamma_n(e, k, m_star):
    """Wrong: t_c = pi/w0, the undamped half period, in e = exp(-gamma_n t_c/2)."""
    return 2.0 * math.sqrt(k / m_star) * abs(math.log(e)) / math.pi
