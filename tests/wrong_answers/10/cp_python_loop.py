EXERCISE = "10.candidate_pairs"
FAILS = ["vectorised"]
CAUSE = {"vectorised": "not vectorised"}

import numpy as np  # noqa: E402


def candidate_pairs(x, a, skin):
    """Wrong (against the rule, right in its pairs): a double Python loop over the pairs."""
    x = np.asarray(x, dtype=float)
    a = np.asarray(a, dtype=float)
    i_out, j_out = [], []
    for i in range(len(x)):
        for j in range(i + 1, len(x)):
            d = x[i] - x[j]
            cut = a[i] + a[j] + skin
            if d @ d < cut * cut:
                i_out.append(i)
                j_out.append(j)
    return np.array(i_out, dtype=int), np.array(j_out, dtype=int)
