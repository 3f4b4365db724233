EXERCISE = "06.least_bouncy_impact"
FAILS = ["speed"]
CAUSE = {"speed": r"R\* = a/2"}

import math  # noqa: E402

import numpy as np  # noqa: E402

from dem_edu.contact.normal import LudingNormal, overlap_path, trace_force  # noqa: E402


def least_bouncy_impact(radius, density, k1, kp, phi_f):
    """Wrong: traces the law with R* = a, the radius of one sphere, not a/2 for the pair."""
    m_star = 0.5 * 4.0 / 3.0 * math.pi * radius**3 * density
    law = LudingNormal(k1=k1, kp=kp, kc=0.0, phi_f=phi_f)
    deep = trace_force(law, np.array([0.0, 40.0 * phi_f * radius]), R_star=radius)
    d_lim = float(deep.history[-1])
    tr = trace_force(law, overlap_path([0.0, d_lim, 0.0], n_per_segment=20), R_star=radius)
    w = 0.5 * (tr.f[1:] + tr.f[:-1]) * np.diff(tr.delta)
    w_in, w_out = w[w > 0].sum(), -w[w < 0].sum()
    return float(math.sqrt(2.0 * w_in / m_star)), float(math.sqrt(w_out / w_in))
