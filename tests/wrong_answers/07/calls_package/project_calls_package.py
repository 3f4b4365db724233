EXERCISE = "07.project_spring"

import numpy as np  # noqa: E402

from dem_edu.contact.tangential import TangentialFriction, spring_slider  # noqa: E402


def project_spring(xi, n):
    """Calls the package's slider with no stretch and an infinite limit."""
    m = np.shape(xi)[0]
    return spring_slider(TangentialFriction(k=1.0, mu_s=1.0), xi, np.zeros((m, 3)),
                         np.full(m, 1e300), 1.0, n=n).xi
