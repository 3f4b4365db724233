EXERCISE = "07.coulomb_force"
CAUSE = {'slip_magnitude': 'clipped'}

import numpy as np  # noqa: E402


def coulomb_force(xi, v_t, load, k_t, gamma_t, mu_s, mu_d):
    """Wrong: each component clipped to mu_d F separately (the vector test done per axis)."""
    xi, v_t, load = (np.asarray(a, dtype=float) for a in (xi, v_t, load))
    f0 = -k_t * xi - gamma_t * v_t
    sliding = np.any(np.abs(f0) > mu_s * load[:, None], axis=1)
    cap = mu_d * load[:, None]
    f = np.where(sliding[:, None], np.clip(f0, -cap, cap), f0)
    xi_new = np.where(sliding[:, None], -(f + gamma_t * v_t) / k_t, xi)
    return f, xi_new, sliding
