r"""Observed order of convergence: the slope of :math:`\log|e|` against :math:`\log h`.

If an error behaves as :math:`|e| \approx C h^p`, then :math:`\log|e| = \log C + p\log h`
and a least-squares line through the measured points gives p. This is the one measurement of
an order in the package: stencils (``fd.truncation``), integrators (``integrate``), the
pendulum and the graders all use it. NumPy only (no SymPy), so it is cheap to import.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

__all__ = ["ObservedOrder", "observed_order"]


@dataclass(frozen=True)
class ObservedOrder:
    r"""Fit :math:`|e| \approx C h^p`: ``order`` p and ``coefficient`` C [unit of e / h^p]
    from a least-squares line through :math:`(\log h, \log|e|)`; ``local`` the slopes between
    neighbouring h, shape ``(n-1,)``."""

    order: float
    coefficient: float
    local: np.ndarray


def observed_order(h, error) -> ObservedOrder:
    r"""Observed order p from :math:`\log|e| = \log C + p \log h` (least squares).

    ``h`` shape ``(n,)`` steps [unit of x], ``error`` shape ``(n,)`` errors (sign ignored),
    n >= 2, all non-zero and finite. Returns :class:`ObservedOrder`.

    >>> round(observed_order([0.1, 0.05, 0.025], [0.02, 0.005, 0.00125]).order, 12)
    2.0
    """
    h = np.asarray(h, dtype=float)
    e = np.abs(np.asarray(error, dtype=float))
    if h.ndim != 1 or h.size < 2 or e.shape != h.shape:
        raise ValueError(f"h of shape {h.shape} and error of shape {e.shape} are not allowed: "
                         "both must be 1-D of the same length >= 2")
    if not np.all(np.isfinite(h) & (h > 0)):
        raise ValueError(f"h = {h!r} is not allowed: every step must be a finite number > 0")
    if not np.all(np.isfinite(e) & (e > 0)):
        raise ValueError(f"error = {error!r} is not allowed: every error must be finite and "
                         "non-zero (a zero error has no logarithm)")
    if np.unique(h).size < 2:
        raise ValueError("h is not allowed: it needs at least two different steps")
    lh, le = np.log(h), np.log(e)
    p, logC = np.polyfit(lh, le, 1)
    local = np.diff(le) / np.diff(lh)
    return ObservedOrder(float(p), float(np.exp(logC)), local)
