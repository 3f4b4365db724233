EXERCISE = "10.minimum_image"

import numpy as np  # noqa: E402

from dem_edu.dem import neighbors  # noqa: E402


def minimum_image(d, length, periodic):
    """Calls the package's minimum image on a Box."""
    d = np.array(d, dtype=float)
    L = np.asarray(length, dtype=float)
    box = neighbors.Box(np.zeros(L.size), L, np.asarray(periodic, dtype=bool))
    neighbors._minimum_image(d, box)
    return d
