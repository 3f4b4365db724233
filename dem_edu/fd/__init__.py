"""Finite differences: stencils, their truncation error (SymPy), and von Neumann stability.

The first chapter of the package (DESIGN.md principle 2: DEM is a finite-difference scheme).
The stencils are imported here; the SymPy modules are imported on their own so that code which
only needs a stencil does not pay for SymPy::

    from dem_edu.fd.truncation import truncation_error, observed_order, convergence_study
    from dem_edu.fd.stability import ftcs_von_neumann, ftcs_grid_modes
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
