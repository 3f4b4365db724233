EXERCISE = "10.candidate_pairs"

import numpy as np  # noqa: E402

from dem_edu.dem.neighbors import Pairs, touching  # noqa: E402


def candidate_pairs(x, a, skin):
    """Calls the package's touching test on all pairs, the radii grown by half the skin."""
    n = len(a)
    i, j = np.triu_indices(n, k=1)
    every = Pairs(i=i, j=j, n_particles=n, skin=0.0, cutoff=0.0, method="all")
    keep = touching(every, x, np.asarray(a, dtype=float) + 0.5 * skin)
    return i[keep], j[keep]
