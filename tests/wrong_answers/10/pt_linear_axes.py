EXERCISE = "10.plot_pair_tests"
FAILS = ["log_axes_and_labels"]
CAUSE = 'logarithmic'

import itertools  # noqa: E402

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_pair_tests(xs, radii, skin):
    """Wrong: linear axes, where a power law is not a straight
    line."""
    sizes, brute, cell = [], [], []
    for x, a in zip(xs, radii, strict=True):
        x, a = np.asarray(x, dtype=float), np.asarray(a, dtype=float)
        n, dim = x.shape
        h = 2.0 * a.max() + skin
        c = np.floor((x - x.min(axis=0)) / h).astype(np.int64) + 1
        shape = tuple(c.max(axis=0) + 2)
        keys = np.ravel_multi_index(tuple(c.T), shape)
        cells, count = np.unique(keys, return_counts=True)
        tests = int(np.sum(count * (count - 1) // 2))
        coords = np.stack(np.unravel_index(cells, shape), axis=1)
        for o in itertools.product((-1, 0, 1), repeat=dim):
            if o > (0,) * dim:
                nb = np.ravel_multi_index(tuple((coords + o).T), shape)
                k = np.minimum(np.searchsorted(cells, nb), cells.size - 1)
                hit = cells[k] == nb
                tests += int(np.sum(count[hit] * count[k[hit]]))
        sizes.append(n)
        brute.append((n - 1) / 2)
        cell.append(tests / n)
    fig = Figure()
    ax = fig.subplots()
    ax.plot(sizes, brute, label="brute force")
    ax.plot(sizes, cell, label="cell list")
    ax.set_xscale("linear")
    ax.set_yscale("linear")
    ax.set_xlabel("N")
    ax.set_ylabel("distance tests per particle")
    return fig
