r"""Finite-difference stencils: forward, backward, central, and the central second difference.

The seed's "Finite Difference Scheme" section approximates a derivative by differences of
samples a step h apart:

* forward   :math:`u'(x) \approx \frac{u(x+h)-u(x)}{h}`
* backward  :math:`u'(x) \approx \frac{u(x)-u(x-h)}{h}`
* central   :math:`u'(x) \approx \frac{u(x+h)-u(x-h)}{2h}`
* central second difference :math:`u''(x) \approx \frac{u(x+h)-2u(x)+u(x-h)}{h^2}`
  (the seed's heat-bar eq. (4), a difference of two first differences).

Each stencil is defined once, in :data:`STENCILS`, as offsets :math:`o_j` and weights
:math:`w_j` with :math:`D_h u(x) = h^{-d}\sum_j w_j\,u(x+o_j h)` (d the derivative order). The
same table drives the sampled-array functions, the callable functions (:func:`derivative`,
:func:`second_derivative`) and the SymPy truncation-error derivation in
:mod:`dem_edu.fd.truncation`.

Which point a result belongs to (samples ``u[i] = u(x_i)``, ``x_i = x_0 + i h``, n samples):

=====================  ===================================  ===========  ==================
function               value                                length       belongs to
=====================  ===================================  ===========  ==================
forward_difference     (u[1:] - u[:-1]) / h                 n - 1        x[:-1] (left end)
backward_difference    (u[1:] - u[:-1]) / h                 n - 1        x[1:] (right end)
central_difference     (u[2:] - u[:-2]) / (2h)              n - 2        x[1:-1]
central_second_diff.   (u[2:] - 2u[1:-1] + u[:-2]) / h^2    n - 2        x[1:-1]
=====================  ===================================  ===========  ==================

Forward and backward differences hold the same numbers; they differ in the point they are
attributed to, and that is what makes one an approximation of :math:`u'(x_i)` with error
:math:`+\tfrac{h}{2}u''` and the other with :math:`-\tfrac{h}{2}u''`.

>>> import numpy as np
>>> u = np.array([0.0, 1.0, 4.0, 9.0])          # u = x**2 at x = 0, 1, 2, 3
>>> forward_difference(u, 1.0)
array([1., 3., 5.])
>>> central_difference(u, 1.0)                    # exact for a quadratic: u' = 2x at x = 1, 2
array([2., 4.])
>>> central_second_difference(u, 1.0)
array([2., 2.])
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from dem_edu.errors import require_choice, require_positive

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


@dataclass(frozen=True)
class Stencil:
    r"""One difference formula :math:`D_h u(x) = h^{-d}\sum_j w_j\,u(x + o_j h)`.

    ``offsets`` are the integers :math:`o_j` (in units of h), ``weights`` the exact rationals
    :math:`w_j`, ``order`` the derivative d it approximates, ``formula`` the seed-style text.
    """

    name: str
    offsets: tuple[int, ...]
    weights: tuple[Fraction, ...]
    order: int
    formula: str

    @property
    def span(self) -> int:
        """Number of grid intervals the stencil covers (max offset - min offset)."""
        return max(self.offsets) - min(self.offsets)

    @property
    def anchor(self) -> int:
        """Index shift of the point a result belongs to: result ``i`` is at ``x[i + anchor]``."""
        return -min(self.offsets)


STENCILS: dict[str, Stencil] = {
    "forward": Stencil("forward", (0, 1), (Fraction(-1), Fraction(1)), 1,
                       "(u(x+h) - u(x))/h"),
    "backward": Stencil("backward", (-1, 0), (Fraction(-1), Fraction(1)), 1,
                        "(u(x) - u(x-h))/h"),
    "central": Stencil("central", (-1, 1), (Fraction(-1, 2), Fraction(1, 2)), 1,
                       "(u(x+h) - u(x-h))/(2h)"),
    "central_second": Stencil("central_second", (-1, 0, 1),
                              (Fraction(1), Fraction(-2), Fraction(1)), 2,
                              "(u(x+h) - 2u(x) + u(x-h))/h^2"),
}
"""The stencil table: the one definition of every difference formula in the package."""

FIRST_DERIVATIVE_SCHEMES = ("forward", "backward", "central")


def _stencil(scheme: str, allowed=None) -> Stencil:
    require_choice("scheme", scheme, allowed if allowed is not None else STENCILS)
    return STENCILS[scheme]


def _as_samples(u) -> np.ndarray:
    arr = np.asarray(u)
    if arr.dtype == object or not (np.issubdtype(arr.dtype, np.number)):
        raise ValueError(f"u = {u!r} is not allowed: it must be an array of real numbers")
    if np.iscomplexobj(arr):
        raise ValueError("u is not allowed: it must hold real numbers, not complex ones")
    if arr.ndim == 0:
        raise ValueError(f"u = {u!r} is not allowed: it must be an array with at least one axis")
    return arr.astype(float, copy=False)


def apply_stencil(u, h: float, scheme: str, axis: int = -1) -> np.ndarray:
    r"""Apply a stencil to samples: :math:`(D_h u)_i = h^{-d}\sum_j w_j\,u_{i+o_j-o_{min}}`.

    ``u`` [any unit], shape ``(..., n, ...)`` sampled at spacing ``h`` [unit of x] along
    ``axis``; ``scheme`` a key of :data:`STENCILS`. Returns shape ``(..., n - span, ...)``;
    result ``i`` belongs to ``x[i + stencil.anchor]`` (see the module table).
    """
    stencil = _stencil(scheme)
    h = require_positive("h", h)
    arr = _as_samples(u)
    if not -arr.ndim <= axis < arr.ndim:
        raise ValueError(f"axis = {axis!r} is not allowed: u has {arr.ndim} axes")
    arr = np.moveaxis(arr, axis, -1)
    n = arr.shape[-1]
    if n < stencil.span + 1:
        raise ValueError(f"u has {n} samples along axis {axis}, which is not allowed: the "
                         f"{scheme} stencil needs at least {stencil.span + 1}")
    m = n - stencil.span
    lo = min(stencil.offsets)
    out = np.zeros(arr.shape[:-1] + (m,))
    for o, w in zip(stencil.offsets, stencil.weights, strict=True):   # loop over stencil points
        start = o - lo
        out += float(w) * arr[..., start:start + m]
    out /= h ** stencil.order
    return np.moveaxis(out, -1, axis)


def forward_difference(u, h: float, axis: int = -1) -> np.ndarray:
    r"""Forward difference :math:`(u_{i+1}-u_i)/h \approx u'(x_i)` (seed, "Finite Difference
    Scheme"); error :math:`+\tfrac{h}{2}u''`.

    ``u`` shape ``(..., n, ...)``, spacing ``h``; returns length n - 1 along ``axis``,
    the values belonging to ``x[:-1]``.
    """
    return apply_stencil(u, h, "forward", axis)


def backward_difference(u, h: float, axis: int = -1) -> np.ndarray:
    r"""Backward difference :math:`(u_i-u_{i-1})/h \approx u'(x_i)` (seed); error
    :math:`-\tfrac{h}{2}u''`.

    ``u`` shape ``(..., n, ...)``, spacing ``h``; returns length n - 1 along ``axis``,
    the values belonging to ``x[1:]`` (same numbers as the forward difference, shifted label).
    """
    return apply_stencil(u, h, "backward", axis)


def central_difference(u, h: float, axis: int = -1) -> np.ndarray:
    r"""Central difference :math:`(u_{i+1}-u_{i-1})/(2h) \approx u'(x_i)` (seed, "Centered
    difference"); error :math:`+\tfrac{h^2}{6}u'''`.

    ``u`` shape ``(..., n, ...)``, spacing ``h``; returns length n - 2 along ``axis``,
    the values belonging to ``x[1:-1]``.
    """
    return apply_stencil(u, h, "central", axis)


def central_second_difference(u, h: float, axis: int = -1) -> np.ndarray:
    r"""Central second difference :math:`(u_{i+1}-2u_i+u_{i-1})/h^2 \approx u''(x_i)` (seed,
    heat bar eq. (4)); error :math:`+\tfrac{h^2}{12}u''''`.

    ``u`` shape ``(..., n, ...)``, spacing ``h``; returns length n - 2 along ``axis``,
    the values belonging to ``x[1:-1]``.
    """
    return apply_stencil(u, h, "central_second", axis)


def difference_points(x, scheme: str) -> np.ndarray:
    """The sample points the results of ``apply_stencil(u(x), h, scheme)`` belong to.

    ``x`` shape ``(n,)`` [unit of x]; returns shape ``(n - span,)``.

    >>> difference_points([0.0, 1.0, 2.0, 3.0], "backward")
    array([1., 2., 3.])
    """
    stencil = _stencil(scheme)
    x = _as_samples(x)
    if x.ndim != 1 or x.size < stencil.span + 1:
        raise ValueError(f"x of shape {x.shape} is not allowed: it must be 1-D with at least "
                         f"{stencil.span + 1} points")
    return x[stencil.anchor:x.size - stencil.span + stencil.anchor]


def _evaluate(f: Callable, x, h: float, stencil: Stencil) -> np.ndarray | float:
    if not callable(f):
        raise ValueError(f"f = {f!r} is not allowed: it must be a callable f(x)")
    if np.ndim(h) == 0:
        h = require_positive("h", h)
    else:
        h = _as_samples(h)
        if not np.all(np.isfinite(h) & (h > 0)):
            raise ValueError(f"h = {h!r} is not allowed: every step must be a finite number > 0")
    xa = _as_samples(np.atleast_1d(x))
    if not np.all(np.isfinite(xa)):
        raise ValueError(f"x = {x!r} is not allowed: it must hold finite numbers")
    try:
        xa, ha = np.broadcast_arrays(xa, h)
    except ValueError:
        raise ValueError(f"x of shape {np.shape(x)} and h of shape {np.shape(h)} are not "
                         "allowed together: they must broadcast") from None
    total = np.zeros(xa.shape)
    for o, w in zip(stencil.offsets, stencil.weights, strict=True):   # loop over stencil points
        total = total + float(w) * np.asarray(f(xa + o * ha), dtype=float)
    total = total / ha ** stencil.order
    return float(total[0]) if np.ndim(x) == 0 and np.ndim(h) == 0 else total


def derivative(f: Callable, x, h: float, scheme: str = "central") -> np.ndarray | float:
    r"""First derivative of a callable, :math:`u'(x) \approx h^{-1}\sum_j w_j f(x + o_j h)`.

    ``f`` a vectorised function of x; ``x`` [unit of x] scalar or any shape; ``h`` the step
    [unit of x], scalar or an array broadcasting with ``x`` (a convergence study passes many
    h at once); ``scheme`` one of ``"forward"``, ``"backward"``, ``"central"``. Returns the
    broadcast shape of ``x`` and ``h`` (a float when both are scalars).

    >>> round(derivative(lambda x: x**2, 1.0, 0.5, "forward"), 12)   # 2x + h
    2.5
    >>> round(derivative(lambda x: x**2, 1.0, 0.5, "central"), 12)   # exact for a quadratic
    2.0
    """
    return _evaluate(f, x, h, _stencil(scheme, FIRST_DERIVATIVE_SCHEMES))


def second_derivative(f: Callable, x, h: float) -> np.ndarray | float:
    r"""Second derivative of a callable, :math:`u''(x)\approx (f(x+h)-2f(x)+f(x-h))/h^2`.

    ``f`` a vectorised function of x; ``x`` scalar or any shape, ``h`` scalar or an array
    broadcasting with ``x``; returns their broadcast shape (a float when both are scalars).

    >>> round(second_derivative(lambda x: x**3, 2.0, 0.1), 10)      # exact: 6x = 12
    12.0
    """
    return _evaluate(f, x, h, STENCILS["central_second"])
