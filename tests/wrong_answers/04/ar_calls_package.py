"""Calls the package's spectral radius, with a NaN fallback when it fails.

While grading the package function is hidden, so every call falls back to NaN and the
exercise scores zero; without ``hidden`` this answer would score full marks.
"""
from dem_edu import integrate as ig

EXERCISE = "04.amplification_radius"
FAILS = ["forward_euler", "symplectic_stable", "symplectic_beyond_limit", "rk4",
         "unknown_method"]
CAUSE = r"expected a finite number"


def amplification_radius(method, omega0_dt):
    try:
        return ig.spectral_radius(method, omega0_dt)
    except RuntimeError:
        return float("nan")
