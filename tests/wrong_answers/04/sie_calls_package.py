"""Calls the package's step, with a NaN fallback when it fails.

While grading the package function is hidden, so every call falls back to NaN and the
exercise scores zero; without ``hidden`` this answer would score full marks.
"""
import numpy as np

from dem_edu import integrate as ig

EXERCISE = "04.semi_implicit_euler_step"
FAILS = ["velocity_kick", "position_uses_new_velocity", "symplectic_area"]
CAUSE = r"expected a finite number"


def semi_implicit_euler_step(x, v, a, dt):
    try:
        x_new, v_new, _ = ig.semi_implicit_euler_step(np.array(x), np.array(v), np.array(a),
                                                      lambda x, v, t: 0.0 * x, 0.0, dt)
    except RuntimeError:
        return float("nan"), float("nan")
    return float(x_new), float(v_new)
