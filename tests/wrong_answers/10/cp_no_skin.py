EXERCISE = "10.candidate_pairs"
FAILS = ["random_packings", "hand_built_cases"]
CAUSE = {'random_packings': 'touching now'}

import numpy as np  # noqa: E402


def candidate_pairs(x, a, skin):
    """Wrong: only the pairs touching now, a_i + a_j (the skin forgotten)."""
    x = np.asarray(x, dtype=float)
    a = np.asarray(a, dtype=float)
    d = x[:, None, :] - x[None, :, :]
    r2 = np.einsum("ijk,ijk->ij", d, d)
    cut = a[:, None] + a[None, :]
    i, j = np.nonzero(np.triu(r2 < cut * cut, k=1))
    return i, j
