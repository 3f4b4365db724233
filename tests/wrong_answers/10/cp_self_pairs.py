EXERCISE = "10.candidate_pairs"
FAILS = ["each_pair_once"]
CAUSE = 'pairs with itself'

import numpy as np  # noqa: E402


def candidate_pairs(x, a, skin):
    """Wrong: the diagonal kept (np.triu with k=0): every particle paired with itself."""
    x = np.asarray(x, dtype=float)
    a = np.asarray(a, dtype=float)
    d = x[:, None, :] - x[None, :, :]
    r2 = np.einsum("ijk,ijk->ij", d, d)
    cut = a[:, None] + a[None, :] + skin
    i, j = np.nonzero(np.triu(r2 < cut * cut))
    return i, j
