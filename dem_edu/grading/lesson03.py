r"""Checks of lesson 03, the heat bar (seed, "1-D Example (2): Heat Transfer", eqs. (2)-(5)).

Every expected value is derived here from the seed's scheme and its stability condition:

* :math:`\alpha = \kappa\,\Delta t/(\Delta x)^2` in exact rational arithmetic, and its scaling
  (α ∝ κ, α ∝ Δt, α ∝ 1/Δx²);
* FTCS, :math:`T_k^{n+1} = \alpha(T_{k+1}^n + T_{k-1}^n) + (1 - 2\alpha)T_k^n` with Dirichlet ends:
  the seed's printed table (one step from a printed column gives the next column, by hand), the
  exact decay of a discrete sine mode by :math:`G = 1 - 4\alpha\sin^2(\theta/2)` (von Neumann),
  and the heat balance (summed over the interior, FTCS only moves heat between neighbours, so
  the interior's heat changes by the two boundary fluxes alone);
* the largest stable step from α ≤ 1/2, i.e. :math:`\Delta t_{max} = (\Delta x)^2/(2\kappa)`: the
  seed's own (Δt, Δx) = (500 s, 1 m) case sits exactly on the limit, (1 - 2α) = 0;
* the plotted profiles: the returned figure's lines are compared with the rows of the input
  array they must show, with the contract's labels and linear axes;
* the lesson's rules for ``ftcs_step``: no Python loop over grid points (``vectorised``, a 40x
  larger bar must not run more lines) and the input array left as it was (``inputs_unchanged``);
* the predictions: one step at α = 0.51 from the seed's spike puts
  :math:`2\alpha T_d + (1 - 2\alpha) T_c` at the centre (the weights, by hand), and whether the
  11-point grid's modes grow there (the largest :math:`|G_m|` of the grid's sine modes);
* the "break it" threshold: on a Dirichlet bar of :math:`n_x` points the shortest wave the grid
  holds is :math:`\theta_{max} = (n_x - 2)\pi/(n_x - 1)`, so FTCS first grows above
  :math:`\alpha^* = 1/(2\sin^2(\theta_{max}/2))` (0.5125 on the seed's grid), not at ½; the
  student's measured value must agree within :data:`THRESHOLD_TOL`.
"""

from __future__ import annotations

import re
from fractions import Fraction

import numpy as np

from dem_edu.grading import Call, Check, Exercise, as_array, as_float, first_mismatch

# -- 03.alpha -----------------------------------------------------------------------------------

KAPPA_SEED = 1e-3                                  # [m^2/s], the seed's graphite bar
# the seed's six (dt [s], dx [m]) cases, dx = 1/q, with alpha = kappa dt q^2 by hand:
SIX_CASES = ((25.0, 1), (50.0, 1), (500.0, 1), (50.0, 2), (50.0, 3), (25.0, 3))
SIX_ALPHAS = (Fraction(1, 40), Fraction(1, 20), Fraction(1, 2), Fraction(1, 5),
              Fraction(9, 20), Fraction(9, 40))
# other materials and grids [m^2/s, s, m]: nothing like the lesson's example
GENERAL = ((2.3e-5, 12.0, 0.004), (1.17e-4, 0.35, 0.05), (8.0, 1e-3, 2.0), (4.2e-7, 90.0, 7e-3))
BASE = (3.0e-4, 20.0, 0.6)                         # kappa, dt, dx for the scaling probes


def _exact_alpha(kappa: float, dt: float, dx: float) -> Fraction:
    """kappa dt / dx^2 in exact arithmetic on the floats given (the definition, no rounding)."""
    return Fraction(kappa) * Fraction(dt) / Fraction(dx) ** 2


def _seed_six_cases(r):
    for i, ((dt, q), expected) in enumerate(zip(SIX_CASES, SIX_ALPHAS, strict=True)):
        got = as_float(r[f"seed_{i}"], f"alpha for dt = {dt:g} s, dx = 1/{q} m")
        assert abs(got - float(expected)) <= 1e-12 * float(expected), (
            f"the seed's case dt = {dt:g} s, dx = 1/{q} m has alpha = kappa dt/dx^2 = "
            f"1e-3 * {dt:g} * {q * q} = {float(expected):g}; got {got:.6g}")


def _general_inputs(r):
    for i, (kappa, dt, dx) in enumerate(GENERAL):
        got = as_float(r[f"general_{i}"], f"alpha({kappa:g}, {dt:g}, {dx:g})")
        expected = float(_exact_alpha(kappa, dt, dx))
        assert abs(got - expected) <= 1e-12 * expected, (
            f"kappa = {kappa:g} m^2/s, dt = {dt:g} s, dx = {dx:g} m give kappa dt/dx^2 = "
            f"{expected:.6g}; got {got:.6g}")


def _scaling(r):
    base = as_float(r["base"], "alpha at the base setting")
    assert base > 0, f"alpha = {base:.3g} at kappa, dt, dx > 0: it must be positive"
    probes = (("dx_half", 4.0, "halving dx", "is dx squared, in the denominator?"),
              ("dx_third", 9.0, "dividing dx by 3", "is dx squared, in the denominator?"),
              ("dt_double", 2.0, "doubling dt", "alpha grows in proportion to dt"),
              ("kappa_triple", 3.0, "tripling kappa", "alpha grows in proportion to kappa"))
    for name, factor, what, hint in probes:
        ratio = as_float(r[name], f"alpha after {what}") / base
        if abs(ratio * factor - 1.0) <= 1e-9:
            hint = "that is the inverse: is your alpha upside down?"
        assert abs(ratio - factor) <= 1e-9 * factor, (
            f"{what} multiplied alpha by {ratio:.4g}, expected {factor:g}: {hint}")


ALPHA = Exercise(
    "03.alpha",
    calls={**{f"seed_{i}": Call(KAPPA_SEED, dt, 1.0 / q) for i, (dt, q) in enumerate(SIX_CASES)},
           **{f"general_{i}": Call(*args) for i, args in enumerate(GENERAL)},
           "base": Call(*BASE),
           "dx_half": Call(BASE[0], BASE[1], BASE[2] / 2),
           "dx_third": Call(BASE[0], BASE[1], BASE[2] / 3),
           "dt_double": Call(BASE[0], 2 * BASE[1], BASE[2]),
           "kappa_triple": Call(3 * BASE[0], BASE[1], BASE[2])},
    hidden=["dem_edu.heat.alpha_number"],
    checks=[
        Check("seed_six_cases", 2, _seed_six_cases,
              "alpha = kappa*dt/dx**2 (seed, after eq. 5)"),
        Check("general_inputs", 2, _general_inputs,
              "alpha = kappa*dt/dx**2 for any material and grid"),
        Check("scaling", 2, _scaling, "alpha is proportional to kappa and dt, and to 1/dx^2"),
    ],
    hints=("alpha is the weight one FTCS step puts on each neighbour: it is what multiplies "
           "T[k+1] - 2T[k] + T[k-1] when you solve seed eq. (5) for the new value.",
           "Check the units: kappa [m^2/s] times dt [s] is an area; divide by the one area the "
           "grid gives you.",
           "alpha = kappa*dt/dx**2: mind the brackets, dx squared is in the denominator."),
)

# -- 03.ftcs_step -------------------------------------------------------------------------------

# The seed's table (nx = 11, alpha = 1e-3 * 50 / 1^2 = 0.05), columns n = 1, 2, 3, 4 for the half
# bar k = 1..6 (the bar is symmetric about k = 6). One step from a printed column by hand:
#   column 1 -> 2:  k = 5: 0.05 (20 + 100) + 0.9 * 20 = 24,  k = 6: 0.05 (20 + 20) + 0.9 * 100 = 92
#   column 3 -> 4:  k = 3: 0.05 (20 + 20.2) + 0.9 * 20 = 20.01,
#                   k = 4: 0.05 (20 + 27.2) + 0.9 * 20.2 = 20.54,
#                   k = 5: 0.05 (20.2 + 85.2) + 0.9 * 27.2 = 29.75,
#                   k = 6: 0.05 (27.2 + 27.2) + 0.9 * 85.2 = 79.40,   as the seed prints.
SEED_HALF = {1: (20, 20, 20, 20, 20, 100), 2: (20, 20, 20, 20, 24, 92),
             3: (20, 20, 20, 20.2, 27.2, 85.2), 4: (20, 20, 20.01, 20.54, 29.75, 79.40)}


def _bar(half) -> np.ndarray:
    """The whole bar k = 1..11 from the seed's half k = 1..6 (symmetric about k = 6)."""
    half = np.asarray(half, dtype=float)
    return np.concatenate([half, half[-2::-1]])


# Discrete sine modes on a Dirichlet grid of kx intervals: T_k = sin(m pi k / kx), k = 0..kx,
# zero at both ends, are eigenvectors of FTCS: one step multiplies them by
# G = 1 - 4 alpha sin^2(theta/2), theta = m pi / kx (von Neumann, seed's stability condition).
MODES = ((10, 1, 0.05), (10, 9, 0.45), (16, 5, 0.5), (7, 3, 0.3))   # (kx, m, alpha)
_RNG = np.random.default_rng(20240603)
# uneven profiles with hot or cold ends, for the boundary and balance checks: (T, alpha)
ROUGH = ((_RNG.uniform(-40.0, 250.0, 9), 0.37), (_RNG.uniform(15.0, 30.0, 23), 0.5),
         (np.linspace(80.0, -10.0, 6) + _RNG.normal(0.0, 5.0, 6), 0.125))


def _mode(kx: int, m: int) -> np.ndarray:
    return np.sin(m * np.pi * np.arange(kx + 1) / kx)


def _seed_table(r):
    for start in (1, 3):
        T0 = r.calls[f"seed_{start}"].args[0]
        T1 = as_array(r[f"seed_{start}"], shape=T0.shape,
                      what=f"the step from the seed's column n = {start}")
        expected = _bar(SEED_HALF[start + 1])
        worst = int(np.argmax(np.abs(T1 - expected)))
        assert np.allclose(T1, expected, rtol=0.0, atol=1e-9), (
            f"one step from the seed's column n = {start} (alpha = 0.05) must give its column "
            f"n = {start + 1}; at k = {worst + 1} expected {expected[worst]:.4f} degC, got "
            f"{T1[worst]:.4f} (e.g. the centre: 0.05*(20 + 20) + 0.9*100 = 92 from n = 1)")


def _ftcs_signature(T0: np.ndarray, T1: np.ndarray, G: float, bad: np.ndarray) -> str:
    """A cause for a wrong step of a sine mode, named only when the failure fits it."""
    tol = 1e-12
    if not (abs(T1[0] - T0[0]) <= tol and abs(T1[-1] - T0[-1]) <= tol):
        return ("; the end values changed: the ends are held (Dirichlet), only the interior "
                "k = 1..nx-2 is updated")
    inner = bad[(bad > 0) & (bad < T0.size - 1)]
    stale = [int(k) for k in inner if abs(T1[k] - T0[k]) <= tol]
    if stale and len(stale) == inner.size:
        where = ", ".join(str(k) for k in stale)
        return (f"; index {where} kept its old value: every interior point 1..nx-2 must be "
                f"updated (check where your slices start and stop)")
    if np.allclose(T1[1:-1], (2.0 - G) * T0[1:-1], rtol=0.0, atol=1e-12):
        return (f"; the mode was multiplied by {2.0 - G:.6g} = 1 + (1 - G): it grew where "
                f"diffusion damps it, so the second difference entered with the wrong sign")
    ratio = T1[1:-1] / np.where(T0[1:-1] == 0, np.nan, T0[1:-1])
    if np.nanmax(ratio) - np.nanmin(ratio) <= 1e-9:
        return (f"; the whole mode was multiplied by {np.nanmean(ratio):.6g} instead of "
                f"G = {G:.6g}: the weights of the three values are off (they must sum to 1)")
    return "; the step does not keep the mode's shape: is each new value built from T[k-1], " \
           "T[k], T[k+1] of the same k?"


def _sine_mode(r):
    for kx, m, alpha in MODES:
        T0 = r.calls[f"mode_{kx}_{m}"].args[0]
        T1 = as_array(r[f"mode_{kx}_{m}"], shape=T0.shape,
                      what=f"the step of the sine mode m = {m} on {kx} intervals")
        G = 1.0 - 4.0 * alpha * np.sin(m * np.pi / (2 * kx)) ** 2
        want = G * T0
        problem = first_mismatch(T1, want, rtol=0.0, atol=1e-12,
                                 input_desc=f"T = sin({m} pi k/{kx}), alpha = {alpha:g}")
        if problem is None:
            continue
        bad = np.flatnonzero(~(np.abs(T1 - want) <= 1e-12))
        raise AssertionError(
            f"{problem} (a grid sine mode is multiplied by G = 1 - 4 alpha sin^2(theta/2) = "
            f"{G:.6g})" + _ftcs_signature(T0, T1, G, bad))


def _dirichlet_ends(r):
    for i, (T0, _) in enumerate(ROUGH):
        T1 = as_array(r[f"rough_{i}"], shape=T0.shape, what="the new temperatures")
        held = [abs(T1[j] - T0[j]) <= 1e-12 * max(1.0, abs(T0[j])) for j in (0, -1)]
        assert all(held), (
            f"the end values {T0[0]:.4g}, {T0[-1]:.4g} degC became {T1[0]:.4g}, {T1[-1]:.4g}: "
            f"Dirichlet ends are held, update only the interior k = 1..nx-2 (no np.roll)")


def _heat_balance(r):
    for i, (T0, alpha) in enumerate(ROUGH):
        T1 = as_array(r[f"rough_{i}"], shape=T0.shape, what="the new temperatures")
        # sum over the interior of alpha (T[k+1] - 2T[k] + T[k-1]) telescopes to the two
        # boundary fluxes alpha ((T[0] - T[1]) + (T[-1] - T[-2]))
        flux = alpha * ((T0[0] - T0[1]) + (T0[-1] - T0[-2]))
        change = T1[1:-1].sum() - T0[1:-1].sum()
        scale = np.abs(T0).sum()
        assert abs(change - flux) <= 1e-10 * scale, (
            f"the interior's heat (sum of T) changed by {change:.6g}, but the boundary fluxes "
            f"alpha((T0 - T1) + (Tn - Tn-1)) bring {flux:.6g} (nx = {T0.size}, alpha = {alpha:g})"
            + _balance_signature(change, flux))


def _balance_signature(change: float, flux: float) -> str:
    if flux != 0 and abs(change / flux - 2.0) <= 1e-6:
        return "; twice the boundary fluxes: is alpha counted twice?"
    if flux != 0 and abs(change / flux + 1.0) <= 1e-6:
        return ("; the heat flowed against the boundary fluxes, from cold to hot: the second "
                "difference entered with the wrong sign")
    return ""


# the rules: a 40x longer bar must not run more lines of the student's code
VEC_SMALL = 20.0 + 5.0 * np.sin(np.linspace(0.0, 3.0, 12))
VEC_LARGE = 20.0 + 5.0 * np.sin(np.linspace(0.0, 3.0, 480))

FTCS_STEP = Exercise(
    "03.ftcs_step",
    calls={"seed_1": Call(_bar(SEED_HALF[1]), 0.05), "seed_3": Call(_bar(SEED_HALF[3]), 0.05),
           **{f"mode_{kx}_{m}": Call(_mode(kx, m), alpha) for kx, m, alpha in MODES},
           **{f"rough_{i}": Call(T, alpha) for i, (T, alpha) in enumerate(ROUGH)},
           "vec_small": Call(VEC_SMALL, 0.2), "vec_large": Call(VEC_LARGE, 0.2)},
    hidden=["dem_edu.heat.ftcs", "dem_edu.fd.stencils.central_second_difference",
            "dem_edu.fd.central_second_difference", "dem_edu.fd.stencils.apply_stencil",
            "dem_edu.fd.apply_stencil"],
    checks=[
        Check("seed_table", 2, _seed_table,
              "seed eq. (5): alpha(T[k+1] + T[k-1]) + (1 - 2 alpha) T[k]"),
        Check("sine_mode_factor", 3, _sine_mode),
        Check("dirichlet_ends", 1, _dirichlet_ends, "the two end values are kept as they are"),
        Check("heat_balance", 2, _heat_balance,
              "FTCS only moves heat between neighbours: the three weights sum to 1"),
    ],
    vectorised=("vec_small", "vec_large"),
    unchanged_inputs=True,
    hints=("Write the forward difference in time equal to kappa times the central second "
           "difference in space, and solve for T[k] at the new level; the ends are not "
           "updated.",
           "The result is a weighted average of T[k-1], T[k], T[k+1]: two weights are alpha, "
           "and the three sum to 1. Slices T[2:], T[1:-1], T[:-2] are the right neighbour, "
           "the point and the left neighbour of every interior point at once.",
           "new = T.copy(); new[1:-1] = alpha*(T[2:] + T[:-2]) + (1 - 2*alpha)*T[1:-1]."),
)

# -- 03.largest_stable_dt -----------------------------------------------------------------------

# alpha = kappa dt/dx^2 <= 1/2  <=>  dt <= dx^2/(2 kappa). The seed's bar (kappa = 1e-3 m^2/s):
# dx = 1 m -> 500 s (the seed's own marginal case), dx = 1/2 m -> 125 s, dx = 1/3 m -> 500/9 s.
SEED_DT = ((1, 500.0), (2, 125.0), (3, 500.0 / 9.0))           # (q, dt_max) with dx = 1/q
OTHER = ((2.3e-5, 0.004), (1.17e-4, 0.05), (8.0, 2.0), (4.2e-7, 7e-3), (0.3, 13.0))


def _seed_marginal(r):
    for q, expected in SEED_DT:
        got = as_float(r[f"seed_{q}"], f"dt_max for dx = 1/{q} m")
        assert abs(got - expected) <= 1e-9 * expected, (
            f"the seed's bar (kappa = 1e-3 m^2/s, dx = 1/{q} m) is stable up to "
            f"dt = dx^2/(2 kappa) = {expected:.6g} s; got {got:.6g} s")


def _alpha_half(r):
    for i, (kappa, dx) in enumerate(OTHER):
        dt = as_float(r[f"other_{i}"], f"dt_max for kappa = {kappa:g}, dx = {dx:g}")
        a = kappa * dt / dx**2
        cause = ""
        if abs(a - 1.0) <= 1e-9:
            cause = " (alpha = 1: the factor 1/2 is missing)"
        elif abs(a - 0.25) <= 1e-9:
            cause = " (alpha = 1/4 is the limit of the 2-D five-point scheme, not of the bar)"
        assert abs(a - 0.5) <= 1e-9, (
            f"at your dt_max = {dt:.6g} s (kappa = {kappa:g} m^2/s, dx = {dx:g} m) "
            f"alpha = kappa dt/dx^2 = {a:.6g}{cause}; the limit is alpha = 1/2, where the "
            f"shortest grid wave's factor 1 - 4 alpha reaches -1")


def _scaling_dt(r):
    base = as_float(r["other_1"], "dt_max")
    for name, factor, what in (("dx_half", 0.25, "halving dx"), ("kappa_double", 0.5,
                                                                 "doubling kappa")):
        ratio = as_float(r[name], f"dt_max after {what}") / base
        assert abs(ratio - factor) <= 1e-9, (
            f"{what} multiplied dt_max by {ratio:.4g}, expected {factor:g}: dt_max = "
            f"dx^2/(2 kappa) grows with dx squared and falls with kappa")


LARGEST_STABLE_DT = Exercise(
    "03.largest_stable_dt",
    calls={**{f"seed_{q}": Call(KAPPA_SEED, 1.0 / q) for q, _ in SEED_DT},
           **{f"other_{i}": Call(kappa, dx) for i, (kappa, dx) in enumerate(OTHER)},
           "dx_half": Call(OTHER[1][0], OTHER[1][1] / 2),
           "kappa_double": Call(2 * OTHER[1][0], OTHER[1][1])},
    hidden=["dem_edu.heat.largest_stable_dt"],
    checks=[
        Check("seed_marginal", 2, _seed_marginal,
              "the seed's condition 1 - 2 alpha >= 0 gives dt_max = dx^2/(2 kappa)"),
        Check("alpha_is_half", 2, _alpha_half, "dt_max is where alpha = 1/2"),
        Check("scaling", 1, _scaling_dt, "dt_max is proportional to dx^2 and to 1/kappa"),
    ],
    hints=("Von Neumann's worst mode (theta = pi) is multiplied by 1 - 4 alpha per step: "
           "stability needs that factor to stay >= -1.",
           "That gives the largest alpha; alpha = kappa*dt/dx**2, so solve it for dt.",
           "dt_max = dx**2/(2*kappa)."),
)

# -- 03.plot_profiles ---------------------------------------------------------------------------

# Runs with uneven temperatures, so that every row, every column and every neighbour level
# differ; (x, T, levels), levels in any order, all below the last row. The square run comes
# first: there, rows and columns have the same length, so plotting a column still draws.
_PLOT_RNG = np.random.default_rng(303)
PLOTS = {
    "square": (np.linspace(0.0, 2.0, 9), _PLOT_RNG.normal(50.0, 10.0, (9, 9)),
               np.array([7, 2, 0])),
    "bar": (np.linspace(0.0, 10.0, 11), 20.0 + 80.0 * _PLOT_RNG.random((31, 11)),
            np.array([5, 0, 12, 3, 29])),
    "single": (np.linspace(-1.0, 1.0, 21) ** 3, _PLOT_RNG.normal(0.0, 30.0, (6, 21)),
               np.array([4])),
}


def _norm(text: str) -> str:
    return re.sub(r"\s+", "", text)


def _axes(r, name):
    fig = r[name]
    assert hasattr(fig, "axes"), f"plot_profiles returned {type(fig).__name__}, not a Figure"
    assert len(fig.axes) == 1, f"the figure has {len(fig.axes)} axes, expected one"
    return fig.axes[0]


def _line_per_level(r):
    for name, (_, _, levels) in PLOTS.items():
        ax = _axes(r, name)
        want = [f"n = {n}" for n in levels]
        got = list(ax.labels)
        assert len(got) == len(want), (
            f"{len(got)} lines for the levels {levels.tolist()}: draw exactly one per level")
        assert [_norm(g) for g in got] == [_norm(w) for w in want], (
            f"for levels {levels.tolist()} the line labels are {got}, expected {want}, in the "
            f"order given")


def _which_row(T: np.ndarray, y: np.ndarray) -> str:
    rows = [n for n in range(T.shape[0]) if y.shape == T[n].shape and np.allclose(y, T[n])]
    if rows:
        return f"it shows T[{rows[0]}]"
    cols = [k for k in range(T.shape[1]) if y.shape == T[:, k].shape and np.allclose(y, T[:, k])]
    if cols:
        return f"it shows the column T[:, {cols[0]}] (a row is one time level)"
    return "it matches no row of T"


def _profiles_data(r):
    for name, (x, T, levels) in PLOTS.items():
        ax = _axes(r, name)
        assert len(ax.lines) == len(levels), (
            f"{len(ax.lines)} lines for {len(levels)} levels: draw exactly one per level")
        for i, (line, n) in enumerate(zip(ax.lines, levels, strict=True)):
            assert line.x.shape == x.shape and np.allclose(line.x, x, rtol=0, atol=1e-12), (
                f"line {i} (level {n}) is not drawn against the grid x [m]")
            assert line.y.shape == T[n].shape and np.allclose(line.y, T[n], rtol=0,
                                                              atol=1e-9), (
                f"line {i} must be the profile T[{n}] at time level n = {n}; "
                f"{_which_row(T, line.y)}")


def _axis_labels(r):
    for name in PLOTS:
        ax = _axes(r, name)
        assert _norm(ax.xlabel) == _norm("x [m]") and _norm(ax.ylabel) == _norm("T [°C]"), (
            f"axis labels are x: {ax.xlabel!r}, y: {ax.ylabel!r}; expected x: 'x [m]', "
            f"y: 'T [°C]' (position on x, temperature on y)")


def _linear_axes(r):
    for name in PLOTS:
        ax = _axes(r, name)
        assert ax.xscale == "linear" and ax.yscale == "linear", (
            f"the axes are {ax.xscale} in x and {ax.yscale} in y: a temperature profile in "
            f"degC (which can be zero or negative) along the bar is drawn on linear axes")


PLOT_PROFILES = Exercise(
    "03.plot_profiles",
    calls={name: Call(x, T, levels) for name, (x, T, levels) in PLOTS.items()},
    hidden=["dem_edu.figures.heat.profiles_figure"],
    checks=[
        Check("line_per_level", 2, _line_per_level,
              'one line per level, in the order given, labelled "n = <level>"'),
        Check("profiles_data", 3, _profiles_data, "line i is x against the row T[levels[i]]"),
        Check("axis_labels", 1, _axis_labels),
        Check("linear_axes", 1, _linear_axes),
    ],
    hints=("Row n of T is the whole bar at time level n; a column is one point through time.",
           "Make the figure with matplotlib.figure.Figure and fig.subplots(); loop over the "
           "levels (a loop over a few lines is fine) and pass label= to ax.plot.",
           'for n in levels: ax.plot(x, T[n], label=f"n = {n}"); then ax.set_xlabel("x [m]") '
           'and ax.set_ylabel("T [°C]").'),
)

# -- 03.predict_centre (a prediction, asked before the lesson shows it) ---------------------------

PREDICT_ALPHA = 0.51
T_CENTRE, T_DOMAIN = 100.0, 20.0            # the seed's spike: centre and its neighbours [degC]


def _predict_centre(r):
    got = as_float(r["predict"], "your predicted centre temperature")
    a = PREDICT_ALPHA
    want = a * (T_DOMAIN + T_DOMAIN) + (1.0 - 2.0 * a) * T_CENTRE   # the weights, by hand
    if abs(got - want) <= 1e-6:
        return None
    cause = ""
    if abs(got - (2.0 * a * T_DOMAIN + (1.0 - a) * T_CENTRE)) <= 1e-6:
        cause = ("; that puts the weight 1 - alpha on the centre, so the weights sum to "
                 "1 + alpha: the centre keeps what its two neighbours do not take")
    elif T_DOMAIN <= got <= T_CENTRE:
        cause = ("; with all weights >= 0 the new value would stay between 20 and 100 degC, "
                 "but at alpha > 1/2 the centre's own weight is negative")
    raise AssertionError(
        f"one step at alpha = {a} from the seed's spike puts the centre at {want:.4g} degC, "
        f"you predicted {got:.6g}" + cause)


PREDICT_CENTRE = Exercise(
    "03.predict_centre",
    calls={"predict": Call()},
    checks=[Check("centre_after_one_step", 1, _predict_centre,
                  "the new centre is alpha*(left + right) + (its own weight)*centre")],
    hints=("The centre's neighbours are at 20 degC, the centre at 100 degC; one FTCS step "
           "is a weighted average of the three.",
           "The centre's own weight is what is left of 1 after the two neighbour weights: at "
           "alpha = 0.51 it is negative.",
           "2*0.51*20 + (1 - 2*0.51)*100."),
)

# -- 03.predict_growth ----------------------------------------------------------------------------

GROWTH_CHOICES = ("grows", "decays")
SEED_NX = 11


def _grid_factors(alpha: float, nx: int) -> np.ndarray:
    """G_m = 1 - 4 alpha sin^2(m pi/(2(nx - 1))) of the modes m = 1..nx-2 of a Dirichlet bar."""
    m = np.arange(1, nx - 1)
    return 1.0 - 4.0 * alpha * np.sin(m * np.pi / (2 * (nx - 1))) ** 2


def _predict_growth(r):
    got = r["predict"]
    assert isinstance(got, str) and got.strip().lower() in GROWTH_CHOICES, (
        f"predict_growth() returned {got!r}; answer one of {GROWTH_CHOICES}")
    G = _grid_factors(PREDICT_ALPHA, SEED_NX)
    want = "grows" if np.max(np.abs(G)) > 1.0 else "decays"
    if got.strip().lower() == want:
        return None
    return (f"at alpha = {PREDICT_ALPHA} on the seed's {SEED_NX}-point grid the run {want}: "
            f"the largest |G| of the modes the grid holds is {np.max(np.abs(G)):.4f} (the "
            f"shortest wave is theta = {SEED_NX - 2}pi/{SEED_NX - 1}, not pi, so von Neumann's "
            f"1/2 is not where this grid starts to grow)")


PREDICT_GROWTH = Exercise(
    "03.predict_growth",
    calls={"predict": Call()},
    checks=[Check("growth_at_0_51", 1, _predict_growth)],
    hints=("Von Neumann's alpha <= 1/2 comes from the wave theta = pi, the zig-zag of "
           "neighbouring points. Does an 11-point bar with both ends held hold that wave?",
           "The bar holds sin(m pi k/10) for m = 1..9 only; each is multiplied by "
           "1 - 4 alpha sin^2(m pi/20) per step. Evaluate the worst one at alpha = 0.51."),
)

# -- 03.growth_threshold (break it yourself) -------------------------------------------------------

THRESHOLD_NX = (11, 5, 21)
THRESHOLD_TOL = 1e-3                 # [-] on alpha: the stated accuracy of the measurement


def _alpha_star(nx: int) -> float:
    """Where the shortest wave of a Dirichlet bar of nx points, theta = (nx-2)pi/(nx-1), gets
    |G| = |1 - 4 alpha sin^2(theta/2)| > 1."""
    theta = (nx - 2) * np.pi / (nx - 1)
    return float(1.0 / (2.0 * np.sin(theta / 2.0) ** 2))


def _threshold_for(r, nx: int) -> None:
    got = as_float(r[f"nx_{nx}"], f"your growth threshold for nx = {nx}")
    want = _alpha_star(nx)
    if abs(got - want) <= THRESHOLD_TOL:
        return
    if abs(got - 0.5) <= THRESHOLD_TOL:
        cause = ("that is von Neumann's 1/2, the bound of a grid that holds the wave theta = pi; "
                 "a bar of nx points with held ends holds only the waves up to "
                 "theta = (nx-2)pi/(nx-1): measure where your runs grow")
    elif got < 0.5:
        cause = ("below alpha = 1/2 every mode decays: your test calls a decaying run growing "
                 "(an undershoot below the end temperature is not growth; compare the "
                 "amplitude late in a run with the amplitude earlier in the same run)")
    elif got > want:
        cause = ("just above the threshold the growth per step is close to 1: your runs are too "
                 "short, or your growth test too lax, to see it")
    else:
        cause = ("between 1/2 and the threshold the weights are no longer all positive, but no "
                 "mode of this grid grows yet")
    raise AssertionError(
        f"nx = {nx}: you found growth from alpha = {got:.5f}; the grid's shortest wave grows "
        f"from alpha = {want:.5f} (within {THRESHOLD_TOL:g}): {cause}")


def _threshold_seed(r):
    _threshold_for(r, SEED_NX)


def _threshold_others(r):
    for nx in THRESHOLD_NX:
        if nx != SEED_NX:
            _threshold_for(r, nx)


GROWTH_THRESHOLD = Exercise(
    "03.growth_threshold",
    calls={f"nx_{nx}": Call(nx) for nx in THRESHOLD_NX},
    hidden=["dem_edu.fd.stability.ftcs_grid_modes"],
    checks=[
        Check("seed_grid", 3, _threshold_seed),
        Check("other_grids", 2, _threshold_others),
    ],
    hints=("Decide 'grows' from a run: start from a profile that holds the zig-zag, e.g. "
           "(-1)**k inside and 0 at the held ends, take a few hundred FTCS steps and compare "
           "max|T| at the end with max|T| half-way.",
           "Below 1/2 nothing grows, at 0.6 the zig-zag does (section 5): bisect alpha in "
           "[0.5, 0.6] until the bracket is narrower than 1e-4.",
           "Write the FTCS step inside your function (the one line of 03.ftcs_step), or run "
           "heat.ftcs(dt=alpha*dx**2/kappa, dx=..., allow_unstable=True) on a bar of nx points."),
)

EXERCISES = [ALPHA, FTCS_STEP, LARGEST_STABLE_DT, PLOT_PROFILES, PREDICT_CENTRE,
             PREDICT_GROWTH, GROWTH_THRESHOLD]
