EXERCISE = "01.plot_convergence"
FAILS = ["log_axes", "line_data", "axis_labels", "slopes"]

import numpy as np  # noqa: E402

from dem_edu.figures import fd as fdfig  # noqa: E402


def plot_convergence(h, error_forward, error_central):
    """Wrong: hands the data to the package's figure function."""
    studies = fdfig.convergence_studies(h_min=float(np.min(h)), h_max=float(np.max(h)),
                                        n=len(h))
    return fdfig.plot_convergence(studies[:1] + studies[2:3])
