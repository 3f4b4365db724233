EXERCISE = "10.candidate_pairs"
FAILS = ["strict_at_the_skin"]
CAUSE = 'criterion is strict'

import numpy as np  # noqa: E402


def candidate_pairs(x, a, skin):
    """Wrong: a gap equal to the skin counted as a candidate (<= instead of <)."""
    x = np.asarray(x, dtype=float)
    a = np.asarray(a, dtype=float)
    d = x[:, None, :] - x[None, :, :]
    r2 = np.einsum("ijk,ijk->ij", d, d)
    cut = a[:, None] + a[None, :] + skin
    i, j = np.nonzero(np.triu(r2 <= cut * cut, k=1))
    return i, j
