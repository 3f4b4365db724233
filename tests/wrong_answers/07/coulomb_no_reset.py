EXERCISE = "07.coulomb_force"
FAILS = ["reset_reproduces_force"]
CAUSE = 'kept as it was'

import numpy as np  # noqa: E402


def coulomb_force(xi, v_t, load, k_t, gamma_t, mu_s, mu_d):
    """Wrong: the force is capped but the spring keeps its full length when sliding."""
    xi, v_t, load = (np.asarray(a, dtype=float) for a in (xi, v_t, load))
    f0 = -k_t * xi - gamma_t * v_t
    size = np.linalg.norm(f0, axis=1)
    sliding = size > mu_s * load
    scale = np.where(sliding, mu_d * load / np.where(sliding, size, 1.0), 1.0)
    return f0 * scale[:, None], xi.copy(), sliding
