r"""Checks of lesson 06, memory effects of Luding's adhesive elasto-plastic normal law (seed,
"Adhesive, elasto-plastic normal contact model" and "Memory effects"; Luding, Granular Matter
10 (2008) 235).

Every expected value is derived here from the law's definitions:

* δ0: the un/reloading line of slope k2 leaves the loading line at (δ_max, k1 δ_max), so the
  returned δ0 must satisfy k2(δ_max - δ0) = k1 δ_max (a property, not a copied formula); it is
  0 in the elastic limit k2 = k1 and proportional to δ_max;
* the hysteretic force: sample overlaps placed in each region (above δ_max, between δ_min and
  δ_max, below δ_min, out of contact) where the branch is known from the definition
  f = k1δ if k2(δ - δ0) >= k1δ, -kcδ if k2(δ - δ0) <= -kcδ, k2(δ - δ0) in between; the corner
  points δ0 (zero force) and δ_min = (k2 - k1)/(k2 + kc) δ_max, found in the check by solving
  the two line equations; the seed's "k1 and -kc define the range of possible force values";
* the dissipated energy: piecewise-linear loops whose area is known in closed form (the loading
  triangle minus the unloading triangle, ½ k1 δ_max δ0) or by the shoelace formula on the
  polygon's corners; an elastic there-and-back path (zero); open loading (½ k1 δ²);
* the plotted loop: the line data read back from the figure against the inputs and the lines
  k1δ, -kcδ.
"""

from __future__ import annotations

import re

import numpy as np

from dem_edu.grading import Call, Check, Exercise, as_array, as_float

_HIDE_LAW = ["dem_edu.contact.normal.luding_force", "dem_edu.contact.normal.luding_branches",
             "dem_edu.contact.normal.trace_force", "dem_edu.contact.normal.LudingNormal"]

# -- 06.delta0 ----------------------------------------------------------------------------------

# (delta_max [m], k1 [N/m], k2 [N/m]): the lesson's scale and others far from it
D0_CASES = ((5.0e-5, 1.0e5, 2.6e5), (1.2e-3, 3.0e3, 4.5e3), (2.0e-6, 7.0e6, 7.0e7),
            (0.01, 50.0, 51.0))


def _through_peak(r):
    for i, (dmax, k1, k2) in enumerate(D0_CASES):
        d0 = as_float(r[f"case_{i}"], f"delta0({dmax:g}, {k1:g}, {k2:g})")
        residual = k2 * (dmax - d0) - k1 * dmax
        assert abs(residual) <= 1e-9 * k1 * dmax, (
            f"with delta_max = {dmax:g} m, k1 = {k1:g}, k2 = {k2:g} N/m your delta0 = {d0:.6g} m "
            f"puts the unloading line k2(delta - delta0) at {k2 * (dmax - d0):.6g} N at "
            f"delta_max, but it must leave the loading line there, at k1 delta_max = "
            f"{k1 * dmax:.6g} N")


def _inside(r):
    for i, (dmax, _, _) in enumerate(D0_CASES):
        d0 = as_float(r[f"case_{i}"], "delta0")
        assert 0.0 <= d0 < dmax, (
            f"delta0 = {d0:.6g} m for delta_max = {dmax:g} m: with k2 >= k1 the permanent "
            f"flattening lies in [0, delta_max) (is the ratio k1/k2, not k2/k1?)")


def _elastic(r):
    d0 = as_float(r["elastic"], "delta0 at k2 = k1")
    assert abs(d0) <= 1e-15, (
        f"k2 = k1 (no plasticity) must give delta0 = 0, got {d0:.3g} m: the unloading line is "
        f"then the loading line")


def _proportional(r):
    a = as_float(r["case_0"], "delta0")
    b = as_float(r["double"], "delta0 at twice delta_max")
    assert abs(b - 2.0 * a) <= 1e-12 * abs(b) + 1e-300, (
        f"doubling delta_max (k1, k2 fixed) gave delta0 {a:.6g} -> {b:.6g} m: it must double")


DELTA0 = Exercise(
    "06.delta0",
    calls={**{f"case_{i}": Call(*c) for i, c in enumerate(D0_CASES)},
           "elastic": Call(3.0e-5, 2.0e5, 2.0e5),
           "double": Call(2.0 * D0_CASES[0][0], D0_CASES[0][1], D0_CASES[0][2])},
    hidden=_HIDE_LAW,
    checks=[
        Check("through_peak", 3, _through_peak,
              "delta0 = (1 - k1/k2) delta_max: the k2 line passes through (delta_max, "
              "k1 delta_max)"),
        Check("inside_range", 1, _inside),
        Check("elastic_limit", 1, _elastic),
        Check("proportional", 1, _proportional),
    ],
)

# -- 06.hysteretic_force ------------------------------------------------------------------------

# (delta_max [m], k1, k2, kc [N/m])
HF_CASES = {"lesson": (5.0e-5, 1.0e5, 2.6e5, 2.0e4), "stiff": (2.0e-6, 4.0e6, 3.0e7, 1.0e7),
            "weak_adhesion": (8.0e-4, 3.0e3, 5.0e3, 1.0e2)}
HF_NO_ADHESION = (6.0e-5, 2.0e5, 5.0e5, 0.0)
HF_ELASTIC = (6.0e-5, 2.0e5, 2.0e5, 3.0e4)


def _corners(dmax, k1, k2, kc):
    """δ0 and δ_min from the two line equations: k2(δ_max - δ0) = k1 δ_max gives
    δ0 = δ_max - k1 δ_max/k2; k2(δ - δ0) = -kc δ gives δ_min = k2 δ0/(k2 + kc)."""
    d0 = dmax - k1 * dmax / k2
    return float(d0), float(k2 * d0 / (k2 + kc))


def _samples(dmax, k1, k2, kc):
    """Overlaps in every region, with the branch each is on: (delta (n,), branch names)."""
    d0, dmin = _corners(dmax, k1, k2, kc)
    pts = [(-0.3 * dmax, "none"), (0.0, "none"), (0.2 * dmin, "attract"),
           (0.7 * dmin, "attract"), (dmin + 0.4 * (d0 - dmin), "unload"), (d0, "unload"),
           (0.5 * (d0 + dmax), "unload"), (0.9 * dmax + 0.1 * d0, "unload"),
           (dmax, "unload"), (1.3 * dmax, "load"), (2.5 * dmax, "load")]
    return np.array([p for p, _ in pts]), [b for _, b in pts]


def _branch_value(d, branch, dmax, k1, k2, kc):
    d0, _ = _corners(dmax, k1, k2, kc)
    return {"none": 0.0, "attract": -kc * d, "unload": k2 * (d - d0), "load": k1 * d}[branch]


def _force(r, name):
    delta = r.calls[name].args[0]
    return delta, as_array(r[name], shape=delta.shape, what=f"the forces for case {name!r}")


def _branch_check(wanted, hint):
    def test(r):
        for name, params in HF_CASES.items():
            delta, f = _force(r, name)
            _, branches = _samples(*params)
            for d, b, got in zip(delta, branches, f, strict=True):
                if b not in wanted:
                    continue
                exp = _branch_value(d, b, *params)
                dmax, k1, k2, kc = params
                assert abs(got - exp) <= 1e-9 * k1 * dmax, (
                    f"delta_max = {dmax:g} m, k1 = {k1:g}, k2 = {k2:g}, kc = {kc:g} N/m: at "
                    f"delta = {d:.6g} m the force is {exp:.6g} N on the {b} branch, got "
                    f"{got:.6g} N: {hint}")
    return test


def _zero_at_delta0(r):
    for name, params in HF_CASES.items():
        delta, f = _force(r, name)
        d0, _ = _corners(*params)
        j = int(np.argmin(np.abs(delta - d0)))
        assert abs(f[j]) <= 1e-9 * params[1] * params[0], (
            f"at delta0 = {d0:.6g} m (case {name}) the unloading force must vanish, got "
            f"{f[j]:.6g} N")


def _range(r):
    for name in ("lesson", "stiff", "weak_adhesion", "no_adhesion", "elastic"):
        delta, f = _force(r, name)
        k1, kc = r.calls[name].args[2], r.calls[name].args[4]
        touch = delta > 0
        tol = 1e-9 * np.max(np.abs(k1 * delta))
        ok = (f[touch] <= k1 * delta[touch] + tol) & (f[touch] >= -kc * delta[touch] - tol)
        assert np.all(ok), (
            f"case {name}: at delta = {delta[touch][~ok][0]:.6g} m the force "
            f"{f[touch][~ok][0]:.6g} N lies outside -kc delta <= f <= k1 delta (seed: k1 and -kc "
            f"define the range of possible force values)")


def _no_adhesion(r):
    delta, f = _force(r, "no_adhesion")
    dmax, k1, k2, _ = HF_NO_ADHESION
    d0, _ = _corners(dmax, k1, k2, 0.0)
    exp = np.where(delta <= 0, 0.0, np.where(delta >= dmax, k1 * delta,
                                             np.maximum(k2 * (delta - d0), 0.0)))
    assert np.allclose(f, exp, rtol=0.0, atol=1e-9 * k1 * dmax), (
        "with kc = 0 the force is k1 delta above delta_max, k2(delta - delta0) down to delta0 "
        "and 0 below (no attraction)")


def _elastic_force(r):
    delta, f = _force(r, "elastic")
    k1 = HF_ELASTIC[1]
    exp = np.where(delta > 0, k1 * delta, 0.0)
    assert np.allclose(f, exp, rtol=0.0, atol=1e-9 * k1 * HF_ELASTIC[0]), (
        "k2 = k1 is the elastic limit: f = k1 delta for every delta > 0, no attraction")


HYSTERETIC_FORCE = Exercise(
    "06.hysteretic_force",
    calls={**{name: Call(_samples(*p)[0], *p) for name, p in HF_CASES.items()},
           "no_adhesion": Call(_samples(*HF_NO_ADHESION)[0], *HF_NO_ADHESION),
           "elastic": Call(_samples(*HF_ELASTIC)[0], *HF_ELASTIC)},
    hidden=_HIDE_LAW,
    checks=[
        Check("loading_branch", 2, _branch_check({"load"}, "beyond delta_max the force "
              "follows k1 delta (k2 only on un/reloading)"), "virgin loading: k1 delta"),
        Check("unloading_branch", 3, _branch_check({"unload"}, "between delta_min and "
              "delta_max it is k2 (delta - delta0), delta0 = (1 - k1/k2) delta_max"),
              "un/reloading: k2 (delta - delta0)"),
        Check("attractive_limit", 2, _branch_check({"attract"}, "below delta_min the force "
              "is -kc delta, which vanishes as delta -> 0 (not the constant -kc delta_min)"),
              "attractive limit: -kc delta"),
        Check("no_contact", 1, _branch_check({"none"}, "no force for delta <= 0"),
              "f = 0 out of contact"),
        Check("zero_at_delta0", 1, _zero_at_delta0),
        Check("force_range", 1, _range),
        Check("no_adhesion", 1, _no_adhesion),
        Check("elastic_limit", 1, _elastic_force),
    ],
)

# -- 06.dissipated_energy -----------------------------------------------------------------------

_K1, _K2, _KC, _DMAX = 1.0e5, 2.6e5, 2.0e4, 5.0e-5
_D0 = (1.0 - _K1 / _K2) * _DMAX


def _polyline(corners, n):
    """Straight segments between the corners, n points each (the force linear on each)."""
    c = np.asarray(corners, dtype=float)
    s = np.linspace(0.0, len(c) - 1.0, n * (len(c) - 1) + 1)
    idx = np.arange(len(c))
    return np.interp(s, idx, c[:, 0]), np.interp(s, idx, c[:, 1])


# load on k1 to δ_max, unload on k2 to zero force at δ0 (few points: the rule must be exact)
TRIANGLE = [(0.0, 0.0), (_DMAX, _K1 * _DMAX), (_D0, 0.0)]
# the adhesive loop of the lesson: from (δ_max, k1 δ_max) down the k2 line to δ_min, along
# -kc δ to δ_a, straight back up to (δ_max, k1 δ_max)
_DMIN = (_K2 - _K1) / (_K2 + _KC) * _DMAX
_DA = 0.5 * _DMIN
ADHESIVE = [(_DMAX, _K1 * _DMAX), (_DMIN, -_KC * _DMIN), (_DA, -_KC * _DA),
            (_DMAX, _K1 * _DMAX)]


def _shoelace(corners) -> float:
    """∮ f dδ of a closed polygon from the shoelace formula: the counter-clockwise area is
    ½ Σ (x_k y_k+1 - x_k+1 y_k), and ∮ f dδ (clockwise positive) is minus that."""
    x, y = np.asarray(corners, dtype=float).T
    return float(-0.5 * np.sum(x[:-1] * y[1:] - x[1:] * y[:-1]))


def _triangle(r):
    for name in ("triangle_3", "triangle_fine"):
        w = as_float(r[name], "the dissipated energy")
        exp = 0.5 * _K1 * _DMAX * _D0           # ½ k1 δmax² - ½ k2 (δmax - δ0)² = ½ k1 δmax δ0
        assert abs(w - exp) <= 1e-9 * exp, (
            f"loading on k1 = {_K1:g} N/m to {_DMAX:g} m and unloading on k2 = {_K2:g} N/m to "
            f"delta0 dissipates 1/2 k1 delta_max delta0 = {exp:.6g} J; got {w:.6g} J "
            f"(trapezoids (f_k + f_k+1)/2 (d_k+1 - d_k), with the sign of d_k+1 - d_k)")


def _adhesive(r):
    w = as_float(r["adhesive"], "the dissipated energy")
    exp = _shoelace(ADHESIVE)
    assert abs(w - exp) <= 1e-9 * abs(exp), (
        f"the adhesive loop (k2 line, -kc line, back up) has area {exp:.6g} J by the shoelace "
        f"formula, got {w:.6g} J")


def _elastic_zero(r):
    w = as_float(r["elastic"], "the work of an elastic there-and-back path")
    scale = 0.5 * _K1 * _DMAX**2
    assert abs(w) <= 1e-9 * scale, (
        f"loading and unloading on the same line k1 delta returns all the work: W = 0, got "
        f"{w:.6g} J (do you add |d delta|?)")


def _open_loading(r):
    w = as_float(r["loading"], "the loading work")
    exp = 0.5 * _K1 * _DMAX**2
    assert abs(w - exp) <= 1e-9 * exp, (
        f"loading on k1 from 0 to {_DMAX:g} m does the work 1/2 k1 delta^2 = {exp:.6g} J on the "
        f"contact; got {w:.6g} J")


DISSIPATED_ENERGY = Exercise(
    "06.dissipated_energy",
    calls={"triangle_3": Call(*_polyline(TRIANGLE, 1)),
           "triangle_fine": Call(*_polyline(TRIANGLE, 37)),
           "adhesive": Call(*_polyline(ADHESIVE, 5)),
           "elastic": Call(*_polyline([(0.0, 0.0), (_DMAX, _K1 * _DMAX), (0.0, 0.0)], 3)),
           "loading": Call(*_polyline([(0.0, 0.0), (_DMAX, _K1 * _DMAX)], 4))},
    checks=[
        Check("triangle_loop", 3, _triangle, "W = integral of f d(delta) around the loop"),
        Check("adhesive_loop", 2, _adhesive),
        Check("elastic_path", 1, _elastic_zero),
        Check("open_loading", 1, _open_loading, "sign: work done on the contact is positive "
              "while it is compressed against a repulsive force"),
    ],
)

# -- 06.plot_loop -------------------------------------------------------------------------------

_RNG = np.random.default_rng(606)
PLOT_CASES = {
    "lesson": (np.array([0.0, 5e-5, 3e-5, 8e-5, 2e-5, 1e-5]),
               np.array([0.0, 5.0, 0.4, 8.0, -0.4, -0.2]), 1.0e5, 2.0e4),
    "other": (np.sort(_RNG.uniform(1e-6, 3e-6, 9)), _RNG.normal(0.0, 2.0, 9), 4.0e6, 1.0e6),
}


def _norm(text: str) -> str:
    return re.sub(r"\s+", "", text).lower()


def _ax(r, name):
    fig = r[name]
    assert hasattr(fig, "axes"), f"plot_loop returned {type(fig).__name__}, not a Figure"
    assert len(fig.axes) == 1, f"the figure has {len(fig.axes)} axes, expected one"
    return fig.axes[0]


def _loop_line(r):
    for name, (d, f, _, _) in PLOT_CASES.items():
        line = _ax(r, name).line("f")
        assert line.x.shape == d.shape and np.allclose(line.x, d, rtol=1e-12, atol=0), (
            "the line 'f' must have the overlaps delta on x, as given")
        assert np.allclose(line.y, f, rtol=1e-12, atol=1e-15), (
            "the line 'f' must have the forces f on y, as given")


def _limit_lines(r):
    for name, (d, _, k1, kc) in PLOT_CASES.items():
        ax = _ax(r, name)
        for label, slope in (("k1 delta", k1), ("-kc delta", -kc)):
            line = ax.line(label)
            assert line.x.size >= 2, f"the line {label!r} needs at least two points"
            assert abs(np.min(line.x)) <= 1e-12 * np.max(d) and abs(
                np.max(line.x) - np.max(d)) <= 1e-9 * np.max(d), (
                f"the line {label!r} must run from delta = 0 to max(delta) = {np.max(d):.4g} m, "
                f"it runs from {np.min(line.x):.4g} to {np.max(line.x):.4g} m")
            assert np.allclose(line.y, slope * line.x, rtol=1e-9, atol=1e-12 * abs(slope)), (
                f"the line {label!r} must be y = {slope:g} * delta (N/m times m)")


def _labels(r):
    for name in PLOT_CASES:
        ax = _ax(r, name)
        assert _norm(ax.xlabel) == _norm("delta [m]") and _norm(ax.ylabel) == _norm("f [N]"), (
            f"axis labels are x: {ax.xlabel!r}, y: {ax.ylabel!r}; expected 'delta [m]' on x and "
            f"'f [N]' on y")
        assert ax.xscale == "linear" and ax.yscale == "linear", (
            "forces change sign: linear axes")


PLOT_LOOP = Exercise(
    "06.plot_loop",
    calls={name: Call(*args) for name, args in PLOT_CASES.items()},
    hidden=["dem_edu.figures.memory.memory_loops_figure", "dem_edu.figures.memory.loop_trace"],
    checks=[
        Check("loop_line", 2, _loop_line, "line 'f': (delta, f) as given"),
        Check("limit_lines", 2, _limit_lines, "k1 delta and -kc delta over [0, max(delta)]"),
        Check("axis_labels", 1, _labels),
    ],
)

EXERCISES = [DELTA0, HYSTERETIC_FORCE, DISSIPATED_ENERGY, PLOT_LOOP]
