r"""Von Neumann stability of FTCS for :math:`u_t = \kappa u_{xx}`, derived with SymPy.

The seed's heat bar (eq. 5) updates

.. math:: T_k^{n+1} = \alpha\,(T_{k+1}^n + T_{k-1}^n) + (1-2\alpha)\,T_k^n,
          \qquad \alpha = \frac{\kappa\,\Delta t}{\Delta x^2}.

Von Neumann's method substitutes one Fourier mode :math:`T_k^n = G^n e^{i k\theta}`
(:math:`\theta = \text{wavenumber}\cdot\Delta x`) and solves for the amplification factor per
step, :math:`G = 1 - 4\alpha\sin^2(\theta/2)`. Every mode stays bounded iff
:math:`|G| \le 1` for all θ, i.e. :math:`0 \le \alpha \le 1/2` (:func:`ftcs_von_neumann`
derives the limit; it is not typed in).

A finite Dirichlet bar of nx points holds only the modes :math:`\sin(m\pi k/(n_x-1))`,
m = 1 .. nx-2, so its highest angle is :math:`\theta_{max} = (n_x-2)\pi/(n_x-1) < \pi` and growth
starts only above :math:`\alpha = 1/(2\sin^2(\theta_{max}/2))` (:func:`ftcs_grid_modes`):
on the seed's 11-point grid :math:`1/(2\sin^2(9\pi/20)) \approx 0.513`.

>>> vn = ftcs_von_neumann()
>>> vn.G
-4*alpha*sin(theta/2)**2 + 1
>>> vn.alpha_max
1/2
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
import sympy as sp

from dem_edu.errors import require_finite, require_int

__all__ = [
    "FTCSGridModes",
    "VonNeumann",
    "amplification_factor",
    "ftcs_grid_modes",
    "ftcs_von_neumann",
]

alpha_sym = sp.Symbol("alpha", nonnegative=True)
theta_sym = sp.Symbol("theta", real=True)


@dataclass(frozen=True)
class VonNeumann:
    r"""Von Neumann analysis of FTCS (SymPy).

    ``update`` the substituted scheme as an equation in G; ``G_exponential`` its solution as
    solved; ``G`` the same in the form :math:`1 - 4\alpha\sin^2(\theta/2)` (checked equal);
    ``G_min`` the smallest G over θ (at θ = π); ``stable_alphas`` the set of α ≥ 0 with
    :math:`|G| \le 1` for all θ; ``alpha_max`` its supremum (SymPy number, 1/2).
    Symbols: ``alpha``, ``theta``.
    """

    update: sp.Eq
    G_exponential: sp.Expr
    G: sp.Expr
    G_min: sp.Expr
    stable_alphas: sp.Set
    alpha_max: sp.Expr


@dataclass(frozen=True)
class FTCSGridModes:
    r"""The modes a Dirichlet bar of ``nx`` points holds and their growth per FTCS step.

    ``theta`` shape ``(nx-2,)`` the angles :math:`m\pi/(n_x-1)`, ``G`` shape ``(nx-2,)`` their
    amplification factors at ``alpha``; ``theta_max`` the highest angle, ``G_max_mode`` its
    factor (the one that grows first), ``alpha_growth`` the α above which it grows
    (:math:`|G| > 1`), ``growing`` whether any mode grows at this α, ``alpha_von_neumann`` 1/2.
    """

    nx: int
    alpha: float
    theta: np.ndarray
    G: np.ndarray
    theta_max: float
    G_max_mode: float
    alpha_growth: float
    growing: bool
    alpha_von_neumann: float


@cache
def ftcs_von_neumann() -> VonNeumann:
    r"""Derive :math:`G(\alpha,\theta)` of FTCS and its stability limit with SymPy.

    Substitute :math:`T_k^n = G^n e^{ik\theta}` into
    :math:`T_k^{n+1} = \alpha(T_{k+1}^n + T_{k-1}^n) + (1-2\alpha)T_k^n`, divide by
    :math:`G^n e^{ik\theta}`, solve for G; then find the α ≥ 0 for which the smallest G over θ
    is ≥ -1 (the largest is 1 at θ = 0). Returns :class:`VonNeumann`.
    """
    G, n, k = sp.symbols("G n k")
    I = sp.I

    def T(kk, nn):
        return G**nn * sp.exp(I * kk * theta_sym)

    update = sp.Eq(T(k, n + 1), alpha_sym * (T(k + 1, n) + T(k - 1, n))
                   + (1 - 2 * alpha_sym) * T(k, n))
    divided = sp.expand(sp.powsimp(sp.expand((update.lhs - update.rhs) / T(k, n)),
                                   force=True))
    (G_exp,) = sp.solve(sp.simplify(divided), G)
    G_cos = sp.simplify(G_exp.rewrite(sp.cos))
    G_sin = 1 - 4 * alpha_sym * sp.sin(theta_sym / 2) ** 2
    if sp.simplify(sp.expand_trig(G_cos - G_sin.rewrite(sp.cos))) != 0:
        raise RuntimeError(f"von Neumann derivation disagrees: {G_cos} != {G_sin}")
    # G depends on theta only through s = sin^2(theta/2) in [0, 1], linearly with slope -4 alpha
    s = sp.Symbol("s", nonnegative=True)
    G_s = G_sin.subs(sp.sin(theta_sym / 2) ** 2, s)
    slope = sp.diff(G_s, s)                    # -4 alpha <= 0: the minimum is at s = 1
    if not (slope <= 0) == sp.true:
        raise RuntimeError(f"expected G to fall with sin^2(theta/2), slope {slope}")
    G_min = G_s.subs(s, 1)
    G_max = G_s.subs(s, 0)
    stable = sp.solve_univariate_inequality(
        sp.And(G_min >= -1, G_max <= 1), alpha_sym, relational=False)
    stable = sp.Intersection(stable, sp.Interval(0, sp.oo))
    return VonNeumann(update, G_exp, G_sin, G_min, stable, stable.sup)


@cache
def _G_numeric():
    return sp.lambdify((alpha_sym, theta_sym), ftcs_von_neumann().G, "numpy")


def amplification_factor(alpha, theta) -> np.ndarray:
    r"""FTCS amplification factor :math:`G = 1 - 4\alpha\sin^2(\theta/2)` (von Neumann).

    ``alpha`` [-] and ``theta`` [rad] scalars or arrays that broadcast; returns their broadcast
    shape. Evaluates the SymPy-derived expression of :func:`ftcs_von_neumann`.

    >>> float(amplification_factor(0.5, np.pi))
    -1.0
    """
    a = np.asarray(alpha, dtype=float)
    t = np.asarray(theta, dtype=float)
    if not (np.all(np.isfinite(a)) and np.all(np.isfinite(t))):
        raise ValueError("alpha and theta are not allowed to hold NaN or inf: they must be "
                         "finite numbers")
    return np.asarray(_G_numeric()(a, t), dtype=float) * np.ones(np.broadcast(a, t).shape)


def ftcs_grid_modes(alpha: float, nx: int) -> FTCSGridModes:
    r"""Growth of the modes :math:`\sin(m\pi k/(n_x-1))`, m = 1..nx-2, of a Dirichlet bar.

    :math:`\theta_m = m\pi/(n_x-1)`, :math:`G_m = 1 - 4\alpha\sin^2(\theta_m/2)`; the highest
    mode grows once :math:`\alpha > 1/(2\sin^2(\theta_{max}/2))` with
    :math:`\theta_{max} = (n_x-2)\pi/(n_x-1)`. ``alpha`` [-] (≥ 0), ``nx`` grid points (≥ 3).

    >>> round(ftcs_grid_modes(0.5, 11).alpha_growth, 4)      # the seed's grid
    0.5125
    """
    alpha = require_finite("alpha", alpha)
    if alpha < 0:
        raise ValueError(f"alpha = {alpha!r} is not allowed: it must be >= 0 "
                         "(alpha = kappa*dt/dx**2)")
    nx = require_int("nx", nx, 3)
    m = np.arange(1, nx - 1)
    theta = m * np.pi / (nx - 1)
    G = amplification_factor(alpha, theta)
    theta_max = float(theta[-1])
    alpha_growth = 1.0 / (2.0 * np.sin(theta_max / 2) ** 2)
    vn = ftcs_von_neumann()
    return FTCSGridModes(nx, alpha, theta, G, theta_max, float(G[-1]), float(alpha_growth),
                         bool(np.any(np.abs(G) > 1)), float(vn.alpha_max))
