EXERCISE = "06.delta0"

from dem_edu.contact.normal import LudingNormal, luding_branches  # noqa: E402


def delta0(delta_max, k1, k2):
    """Wrong: asks the package (kp chosen so that k2 is reached at delta* = delta_max)."""
    law = LudingNormal(k1=k1, kp=k2, kc=0.0, phi_f=0.05)
    return float(luding_branches(delta_max, law, R_star=1.0).delta0)
