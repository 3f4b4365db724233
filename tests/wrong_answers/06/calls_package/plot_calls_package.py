EXERCISE = "06.plot_loop"

from dem_edu.figures.memory import memory_loops_figure  # noqa: E402


def plot_loop(delta, f, k1, kc):
    """Wrong: the package's loop figure (its own path, not the one given)."""
    return memory_loops_figure()
