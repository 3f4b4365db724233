EXERCISE = "10.candidate_pairs"
FAILS = ["random_packings", "hand_built_cases"]
CAUSE = {'random_packings': 'own cutoff'}

import numpy as np  # noqa: E402


def candidate_pairs(x, a, skin):
    """Wrong: one cutoff for every pair, the largest, 2 max(a) + skin."""
    x = np.asarray(x, dtype=float)
    a = np.asarray(a, dtype=float)
    d = x[:, None, :] - x[None, :, :]
    r2 = np.einsum("ijk,ijk->ij", d, d)
    cut = 2.0 * a.max() + skin
    i, j = np.nonzero(np.triu(r2 < cut * cut, k=1))
    return i, j
