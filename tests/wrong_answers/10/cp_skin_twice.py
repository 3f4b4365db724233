EXERCISE = "10.candidate_pairs"
FAILS = ["random_packings"]
CAUSE = {'random_packings': 'added once'}

import numpy as np  # noqa: E402


def candidate_pairs(x, a, skin):
    """Wrong: the skin added once per particle, a_i + a_j + 2 skin."""
    x = np.asarray(x, dtype=float)
    a = np.asarray(a, dtype=float)
    d = x[:, None, :] - x[None, :, :]
    r2 = np.einsum("ijk,ijk->ij", d, d)
    cut = (a[:, None] + skin) + (a[None, :] + skin)
    i, j = np.nonzero(np.triu(r2 < cut * cut, k=1))
    return i, j
