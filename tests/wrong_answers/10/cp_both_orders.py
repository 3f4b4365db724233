EXERCISE = "10.candidate_pairs"
FAILS = ["each_pair_once"]
CAUSE = 'no \\(j, i\\)'

import numpy as np  # noqa: E402


def candidate_pairs(x, a, skin):
    """Wrong: every pair listed twice, as (i, j) and as (j, i) (the whole table, diagonal
    excluded)."""
    x = np.asarray(x, dtype=float)
    a = np.asarray(a, dtype=float)
    d = x[:, None, :] - x[None, :, :]
    r2 = np.einsum("ijk,ijk->ij", d, d)
    cut = a[:, None] + a[None, :] + skin
    mask = (r2 < cut * cut) & ~np.eye(len(x), dtype=bool)
    i, j = np.nonzero(mask)
    return i, j
