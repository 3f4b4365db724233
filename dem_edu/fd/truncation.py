r"""Truncation error of each stencil, derived with SymPy from Taylor series, and measured.

The seed ("Truncation Error") expands

.. math:: u(x \pm h) = u(x) \pm h u'(x) + \tfrac12 h^2 u''(x) \pm \tfrac16 h^3 u'''(x) + \dots

and calls the forward and backward differences first order accurate because the leading error
has the first power of h. :func:`truncation_error` does that derivation for any stencil of
:data:`dem_edu.fd.stencils.STENCILS`: it substitutes the Taylor series into
:math:`h^{-d}\sum_j w_j u(x+o_j h)`, subtracts the exact derivative
:math:`u^{(d)}(x)` and returns the lowest surviving power of h (the order) and its term:

* forward   :math:`+\tfrac{h}{2}u''`    (order 1)
* backward  :math:`-\tfrac{h}{2}u''`    (order 1)
* central   :math:`+\tfrac{h^2}{6}u'''` (order 2)
* central second difference :math:`+\tfrac{h^2}{12}u''''` (order 2)

:func:`observed_order` measures the order instead: the slope of :math:`\log|e|` against
:math:`\log h`. :func:`convergence_study` runs a stencil on a smooth function at many h and
holds both the measurement and the prediction, so the two can be compared.

>>> te = truncation_error("backward")
>>> te.order, te.leading_term
(1, -h*Derivative(u(x), (x, 2))/2)
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
import sympy as sp

from dem_edu.errors import require_choice, require_finite, require_int
from dem_edu.fd.convergence import ObservedOrder, observed_order
from dem_edu.fd.stencils import FIRST_DERIVATIVE_SCHEMES, STENCILS, derivative, second_derivative

__all__ = [
    "SMOOTH_FUNCTIONS",
    "ConvergenceStudy",
    "ObservedOrder",
    "TruncationError",
    "convergence_study",
    "observed_order",
    "optimal_step",
    "roundoff_estimate",
    "taylor_expansion",
    "truncation_error",
]

x_sym, h_sym = sp.symbols("x h", real=True)
u_fun = sp.Function("u")

SMOOTH_FUNCTIONS: dict[str, sp.Expr] = {
    "sin": sp.sin(x_sym),
    "exp": sp.exp(x_sym),
    "cos": sp.cos(x_sym),
    "gauss": sp.exp(-x_sym**2),
}
"""Smooth test functions u(x) (SymPy, so their exact derivatives are exact)."""


@dataclass(frozen=True)
class TruncationError:
    r"""Truncation error :math:`\tau = D_h u - u^{(d)} = C\,h^p\,u^{(q)}(x) + O(h^{p+1})`.

    ``order`` p, ``coefficient`` C (SymPy Rational), ``derivative_order`` q,
    ``leading_term`` the SymPy expression :math:`C h^p u^{(q)}(x)`, ``series`` the error
    expanded to ``terms`` powers of h (symbols: ``x``, ``h``, function ``u``).
    """

    scheme: str
    order: int
    coefficient: sp.Rational
    derivative_order: int
    leading_term: sp.Expr
    series: sp.Expr


@dataclass(frozen=True)
class ConvergenceStudy:
    r"""A stencil applied to a smooth function at many steps.

    ``h`` shape ``(n,)``; ``error`` the signed error :math:`D_h u(x_0) - u^{(d)}(x_0)`, shape
    ``(n,)``; ``fit`` the :class:`ObservedOrder` over the steps where truncation dominates
    (``fit_mask``); ``predicted_order`` and ``predicted_coefficient`` from SymPy, i.e.
    :math:`e \approx C u^{(q)}(x_0) h^p` (signed).
    """

    scheme: str
    function: str
    x0: float
    h: np.ndarray
    error: np.ndarray
    fit: ObservedOrder
    fit_mask: np.ndarray
    predicted_order: int
    predicted_coefficient: float


def taylor_expansion(offset, terms: int = 5) -> sp.Expr:
    r"""Taylor series :math:`u(x + o h) = \sum_{k<K} \frac{(o h)^k}{k!} u^{(k)}(x)` (SymPy).

    ``offset`` o (an int or rational, in units of h), ``terms`` K. The seed's "Forward" and
    "Backward" rows are ``taylor_expansion(1)`` and ``taylor_expansion(-1)``.

    >>> taylor_expansion(-1, 3)
    h**2*Derivative(u(x), (x, 2))/2 - h*Derivative(u(x), x) + u(x)
    """
    terms = require_int("terms", terms, 1)
    o = sp.nsimplify(offset)
    return sp.Add(*[(o * h_sym) ** k / sp.factorial(k) * sp.Derivative(u_fun(x_sym), (x_sym, k))
                    for k in range(terms)])


@cache
def truncation_error(scheme: str, terms: int = 4) -> TruncationError:
    r"""Derive :math:`\tau = h^{-d}\sum_j w_j u(x+o_j h) - u^{(d)}(x)` from Taylor series.

    ``scheme`` a key of ``STENCILS``; ``terms`` how many powers of h to keep in ``series``
    beyond the exact derivative. Returns a :class:`TruncationError` whose ``leading_term`` is
    the lowest non-vanishing power of h.

    >>> truncation_error("central_second").leading_term
    h**2*Derivative(u(x), (x, 4))/12
    """
    require_choice("scheme", scheme, STENCILS)
    terms = require_int("terms", terms, 1)
    st = STENCILS[scheme]
    d = st.order
    K = d + terms + 1                     # Taylor terms needed to see `terms` powers of h
    approx = sp.Add(*[sp.Rational(w.numerator, w.denominator) * taylor_expansion(o, K)
                      for o, w in zip(st.offsets, st.weights, strict=True)]) / h_sym**d
    exact = sp.Derivative(u_fun(x_sym), (x_sym, d))
    tau = sp.expand(approx - exact)
    poly = sp.Poly(tau, h_sym)
    powers = sorted(p for (p,) in poly.monoms())
    if not powers or powers[0] == 0:
        raise RuntimeError(f"stencil {scheme} is not consistent: error {tau} has an h**0 term")
    p = powers[0]
    lead = poly.coeff_monomial(h_sym**p)
    # lead is C * Derivative(u(x), (x, q)): read C and q off it
    derivs = lead.atoms(sp.Derivative)
    (der,) = derivs
    q = int(der.derivative_count)
    C = sp.Rational(sp.simplify(lead / der))
    series = sp.Add(*[poly.coeff_monomial(h_sym**k) * h_sym**k for k in powers
                      if k < p + terms])
    return TruncationError(scheme, int(p), C, q, C * h_sym**p * der, series)


def _smooth(function: str):
    require_choice("function", function, SMOOTH_FUNCTIONS)
    return SMOOTH_FUNCTIONS[function]


def convergence_study(scheme: str, h, function: str = "sin", x0: float = 1.0,
                      fit_below: float | None = None) -> ConvergenceStudy:
    r"""Error :math:`e(h) = D_h u(x_0) - u^{(d)}(x_0)` of a stencil on a smooth function.

    ``scheme`` a key of ``STENCILS``; ``h`` shape ``(n,)`` steps [unit of x] (> 0);
    ``function`` a key of :data:`SMOOTH_FUNCTIONS`; ``x0`` the point; ``fit_below`` an optional
    largest step for the fit. The fit uses the steps where the error exceeds ten times the
    round-off estimate (:func:`roundoff_estimate`), so the round-off regime at tiny h is left
    out (unless fewer than two steps qualify: then all steps with a non-zero error are used).

    >>> s = convergence_study("central", [0.1, 0.05, 0.025])
    >>> round(s.fit.order, 2), s.predicted_order
    (2.0, 2)
    """
    expr = _smooth(function)
    x0 = require_finite("x0", x0)
    h = np.asarray(h, dtype=float)
    if h.ndim != 1 or h.size < 2 or not np.all(np.isfinite(h) & (h > 0)):
        raise ValueError(f"h = {h!r} is not allowed: it must be 1-D, length >= 2, every step a "
                         "finite number > 0")
    st = STENCILS[require_choice("scheme", scheme, STENCILS)]
    f = sp.lambdify(x_sym, expr, "numpy")
    if scheme in FIRST_DERIVATIVE_SCHEMES:
        approx = derivative(f, x0, h, scheme)
    else:
        approx = second_derivative(f, x0, h)
    exact = float(sp.diff(expr, x_sym, st.order).subs(x_sym, x0))
    error = np.asarray(approx, dtype=float) - exact
    te = truncation_error(scheme)
    pred_C = float(te.coefficient * sp.diff(expr, x_sym, te.derivative_order).subs(x_sym, x0))
    mask = (np.abs(error) > 10 * roundoff_estimate(scheme, h, abs(float(expr.subs(x_sym, x0)))))
    if fit_below is not None:
        mask &= h <= fit_below
    if mask.sum() < 2:
        mask = error != 0
    fit = observed_order(h[mask], error[mask])
    return ConvergenceStudy(scheme, function, x0, h, error, fit, mask, te.order, pred_C)


def roundoff_estimate(scheme: str, h, scale: float = 1.0,
                      eps: float = float(np.finfo(float).eps)) -> np.ndarray:
    r"""Round-off error of a stencil, :math:`\varepsilon\,|u|\,\sum_j |w_j| / h^d`.

    Each sample :math:`u(x+o_j h)` carries a relative rounding error of about ε; the stencil
    sums them with weights :math:`w_j` and divides by :math:`h^d`. ``h`` [unit of x] any shape,
    ``scale`` the size of |u| [unit of u]; returns the shape of ``h`` [unit of u / x^d].
    """
    st = STENCILS[require_choice("scheme", scheme, STENCILS)]
    h = np.asarray(h, dtype=float)
    return eps * abs(scale) * float(sum(abs(w) for w in st.weights)) / h**st.order


def optimal_step(scheme: str, function: str = "sin", x0: float = 1.0,
                 eps: float = float(np.finfo(float).eps)) -> float:
    r"""Step minimising truncation plus round-off, :math:`E(h) = a h^p + b h^{-d}`.

    :math:`a = |C u^{(q)}(x_0)|` from :func:`truncation_error`, :math:`b = \varepsilon |u(x_0)|
    \sum_j |w_j|` (each sample rounded by about ε relative); then
    :math:`h^* = (d\,b / (p\,a))^{1/(p+d)}` [unit of x] — about :math:`\sqrt{\varepsilon}` for a
    first-order first difference and :math:`\varepsilon^{1/3}` for the central one.
    """
    expr = _smooth(function)
    x0 = require_finite("x0", x0)
    te = truncation_error(require_choice("scheme", scheme, STENCILS))
    st = STENCILS[scheme]
    a = abs(float(te.coefficient * sp.diff(expr, x_sym, te.derivative_order).subs(x_sym, x0)))
    b = float(roundoff_estimate(scheme, 1.0, float(expr.subs(x_sym, x0)), eps))
    if a == 0 or b == 0:
        raise ValueError(f"x0 = {x0!r} is not allowed for {function}: the error model "
                         "degenerates there (a derivative or the value vanishes)")
    p, d = te.order, st.order
    return float((d * b / (p * a)) ** (1.0 / (p + d)))
