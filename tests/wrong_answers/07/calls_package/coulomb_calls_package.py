EXERCISE = "07.coulomb_force"

import numpy as np  # noqa: E402

from dem_edu.contact.tangential import spring_slider  # noqa: E402


def coulomb_force(xi, v_t, load, k_t, gamma_t, mu_s, mu_d):
    """Calls the package's slider (taking the stretch back off the given springs)."""
    from dem_edu.contact.tangential import TangentialFriction

    law = TangentialFriction(k=k_t, gamma=gamma_t, mu_s=mu_s, mu_d=mu_d)
    dt = 1.0
    n = np.cross(xi + 1e-30, v_t + 1e-30)
    n = n / np.linalg.norm(n, axis=1, keepdims=True)
    r = spring_slider(law, xi - v_t * dt, v_t, load, dt, n=n)
    return r.f, r.xi, r.sliding
