EXERCISE = "07.coulomb_force"
FAILS = ["slip_magnitude"]
CAUSE = 'static limit mu_s F; a sliding contact carries the dynamic'

import numpy as np  # noqa: E402


def coulomb_force(xi, v_t, load, k_t, gamma_t, mu_s, mu_d):
    """Wrong: a sliding contact held at the static limit mu_s F instead of mu_d F."""
    xi, v_t, load = (np.asarray(a, dtype=float) for a in (xi, v_t, load))
    f0 = -k_t * xi - gamma_t * v_t
    size = np.linalg.norm(f0, axis=1)
    sliding = size > mu_s * load
    scale = np.where(sliding, mu_s * load / np.where(sliding, size, 1.0), 1.0)
    f = f0 * scale[:, None]
    xi_new = np.where(sliding[:, None], -(f + gamma_t * v_t) / k_t, xi)
    return f, xi_new, sliding
