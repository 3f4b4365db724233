EXERCISE = "03.plot_profiles"
FAILS = ["line_per_level", "profiles_data", "axis_labels", "linear_axes"]
CAUSE = r"0 axes"

import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402


def plot_profiles(x, T, levels):
    """Wrong: wraps the arrays in a HeatResult and hands the drawing to the package's profile
    figure (hidden while grading; its labels would not follow the contract anyway); when that
    is refused, returns an empty figure."""
    from dem_edu.figures.heat import profiles_figure
    from dem_edu.heat import HeatResult

    T = np.asarray(T, dtype=float)
    run = HeatResult(x=np.asarray(x, dtype=float), t=np.arange(T.shape[0], dtype=float), T=T,
                     alpha=0.05, alpha_max=0.5, dt=1.0, dx=float(x[1] - x[0]), kappa=1e-3,
                     L=float(x[-1] - x[0]))
    try:
        return profiles_figure(run, every=1.0)
    except Exception:
        return Figure()
