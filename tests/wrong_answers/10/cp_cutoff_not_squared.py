EXERCISE = "10.candidate_pairs"
FAILS = ["random_packings", "hand_built_cases"]
CAUSE = {'random_packings': 'squared cutoff'}

import numpy as np  # noqa: E402


def candidate_pairs(x, a, skin):
    """Wrong: the squared distance compared with the cutoff itself, not its square."""
    x = np.asarray(x, dtype=float)
    a = np.asarray(a, dtype=float)
    d = x[:, None, :] - x[None, :, :]
    r2 = np.einsum("ijk,ijk->ij", d, d)
    cut = a[:, None] + a[None, :] + skin
    i, j = np.nonzero(np.triu(r2 < cut, k=1))
    return i, j
