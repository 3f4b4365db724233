"""Finite differences: stencils, their truncation error (SymPy), and von Neumann stability.

The first chapter of the package (DESIGN.md principle 2: DEM is a finite-difference scheme).
"""

from dem_edu.fd.stencils import (
    STENCILS,
    Stencil,
    apply_stencil,
    backward_difference,
    central_difference,
    central_second_difference,
    derivative,
    difference_points,
    forward_difference,
    second_derivative,
)

__all__ = [
    "STENCILS",
    "Stencil",
    "apply_stencil",
    "backward_difference",
    "central_difference",
    "central_second_difference",
    "derivative",
    "difference_points",
    "forward_difference",
    "second_derivative",
]
