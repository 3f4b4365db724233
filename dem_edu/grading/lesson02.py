"""Checks of lesson 02, the seed's pendulum (``lessons/02_pendulum.ipynb``).

Every expected value is derived here from the physics: the seed's eqs. (5)-(7) as exact
identities between the returned state and the inputs, the seed's printed row at t = 0.02 s, the
small-angle limit and series of the period, the complete elliptic integral by the
arithmetic-geometric mean (an independent method), energy conservation along a motion built from
ω(θ) = ±sqrt(2 (g/L)(cos θ - cos θ0)), and the heights of the bob.  Nothing is copied from the
reference solutions and no package function of the same idea is called.
"""

from __future__ import annotations

import csv
import math
from importlib import resources

import numpy as np

from dem_edu.grading import Call, Check, Exercise, as_array, as_float, as_tuple

# -- 02.seed_step -------------------------------------------------------------------------------
# Inputs (theta, omega, alpha, dt, g, L) with alpha = -(g/L) sin(theta), the state as the scheme
# carries it.  Large angles and g/L != 1 so that sin(theta) != theta and g/L != 1 show.


def _state(theta: float, omega: float, dt: float, g: float, L: float) -> Call:
    return Call(theta, omega, -(g / L) * math.sin(theta), dt, g, L)


SEED_THETA0, SEED_G, SEED_L, SEED_DT = math.pi / 10, 10.0, 1.0, 0.01
# the seed's state at t = 0.01 s, from eqs. (5)-(7) by hand: released from rest, so
# theta1 = theta0 + 0*dt = theta0 and omega1 = alpha0*dt
_ALPHA0 = -(SEED_G / SEED_L) * math.sin(SEED_THETA0)

STEP_CALLS = {
    "seed_t001": Call(SEED_THETA0, _ALPHA0 * SEED_DT, _ALPHA0, SEED_DT, SEED_G, SEED_L),
    "swing": _state(0.7, -1.3, 0.02, 9.81, 0.5),
    "large": _state(2.0, 0.8, 0.05, 9.81, 2.5),
    "moon": _state(-1.1, 2.4, 0.1, 1.62, 0.8),
}


def _steps(r):
    """(inputs, (theta_new, omega_new, alpha_new)) per call, checked to be three floats."""
    out = []
    for name, call in r.calls.items():
        new = as_tuple(r[name], 3, f"seed_step{call.args} returned a value that")
        new = tuple(as_float(v, f"element {i} of the tuple for call {name!r}")
                    for i, v in enumerate(new))
        out.append((call.args, new))
    return out


def _close(a: float, b: float, tol: float = 1e-12) -> bool:
    return abs(a - b) <= tol * (1.0 + abs(b))


def _omega_update(r):
    for (_, omega, alpha, dt, _, _), (_, omega_new, _) in _steps(r):
        expected = omega + alpha * dt                                   # eq. (5)
        assert _close(omega_new, expected), (
            f"from omega = {omega:g} rad/s, alpha = {alpha:.6g} rad/s^2, dt = {dt:g} s the new "
            f"omega must be omega + alpha*dt = {expected:.10g}; got {omega_new:.10g}")


def _theta_update(r):
    for (theta, omega, _, dt, _, _), (theta_new, omega_new, _) in _steps(r):
        expected = theta + omega * dt                                   # eq. (6)
        if _close(theta_new, expected):
            continue
        hint = ""
        if _close(theta_new, theta + omega_new * dt):
            hint = " (you used the NEW omega: that is semi-implicit Euler, not eq. (6))"
        raise AssertionError(
            f"from theta = {theta:g} rad, omega = {omega:g} rad/s, dt = {dt:g} s the new theta "
            f"must be theta + omega*dt = {expected:.10g} with the old omega; got "
            f"{theta_new:.10g}{hint}")


def _alpha_update(r):
    for (theta, _, _, _, g, L), (theta_new, _, alpha_new) in _steps(r):
        expected = -(g / L) * math.sin(theta_new)                       # eq. (7), corrected
        if _close(alpha_new, expected):
            continue
        hint = ""
        if _close(alpha_new, -(g / L) * theta_new):
            hint = " (that is the small-angle -(g/L)*theta: keep sin(theta))"
        elif _close(alpha_new, -(g / L) * math.sin(theta)):
            hint = " (that is alpha at the OLD theta)"
        elif _close(alpha_new, -math.sin(theta_new)):
            hint = " (the factor g/L is missing)"
        raise AssertionError(
            f"at the returned theta_new = {theta_new:.6g} rad with g = {g:g} m/s^2, L = {L:g} m "
            f"the new alpha must be -(g/L) sin(theta_new) = {expected:.10g}; got "
            f"{alpha_new:.10g}{hint}")


def _printed_row(t: float) -> dict[str, str]:
    path = resources.files("dem_edu") / "data" / "pendulum_dt0.01.csv"
    with path.open(encoding="utf-8") as f:
        for row in csv.DictReader(f):
            if abs(float(row["t"]) - t) < 1e-12:
                return row
    raise AssertionError(f"the seed's table has no row at t = {t} s")   # pragma: no cover


def _seed_row(r):
    # one step from the seed's state at t = 0.01 s must give its printed row t = 0.02 s
    # (the row agrees with eqs. (5)-(7) at the printed digits: +-half a unit of the last digit)
    theta_new, omega_new, alpha_new = as_tuple(r["seed_t001"], 3)
    row = _printed_row(0.02)
    for name, value in (("theta", theta_new), ("omega", omega_new), ("alpha", alpha_new)):
        text = row[name]
        decimals = len(text.split(".")[1]) if "." in text else 0
        value = as_float(value, f"the new {name}")
        assert abs(value - float(text)) <= 0.5 * 10.0**-decimals + 1e-12, (
            f"the seed prints {name} = {text} at t = 0.02 s; one step from its state at "
            f"t = 0.01 s gave {value:.6g}")


SEED_STEP = Exercise(
    "02.seed_step",
    calls=STEP_CALLS,
    hidden=["dem_edu.pendulum.angular_acceleration", "dem_edu.pendulum.seed_scheme",
            "dem_edu.pendulum.seed_table", "dem_edu.pendulum.simulate",
            "dem_edu.pendulum.compare_with_print", "dem_edu.integrate.forward_euler_step",
            "dem_edu.integrate.integrate"],
    checks=[
        Check("omega_eq5", 2, _omega_update, "eq. (5): omega^t = omega^(t-dt) + alpha^(t-dt) dt"),
        Check("theta_eq6_old_omega", 2, _theta_update,
              "eq. (6): theta^t = theta^(t-dt) + omega^(t-dt) dt, the old omega"),
        Check("alpha_eq7_new_theta", 2, _alpha_update,
              "eq. (7) corrected: alpha^t = -(g/L) sin(theta^t), at the new theta"),
        Check("seed_printed_row", 1, _seed_row,
              "the seed's table, Delta t = 0.01 s, row t = 0.02 s"),
    ],
)

# -- 02.exact_period ----------------------------------------------------------------------------
# Expected values: K(0) = pi/2 exactly; T/T0 = 1 + theta0^2/16 + 11 theta0^4/3072
# + 173 theta0^6/737280 + ... (the series of K(sin^2(theta0/2)), derived with SymPy from
# K(m) = pi/2 sum ((2n)!/(2^2n n!^2))^2 m^n); K(k) = pi / (2 AGM(1, sqrt(1 - k^2))) (Gauss).

PERIOD_LIMIT = {"zero": (0.0, 9.81, 0.75), "tiny": (1e-3, 10.0, 2.0)}
PERIOD_SERIES = {"small_a": (0.05, 9.81, 1.3), "small_b": (0.2, 3.7, 0.4),
                 "seed": (math.pi / 10, 10.0, 1.0)}
PERIOD_LARGE = {"one": (1.0, 9.81, 0.6), "minus_one": (-1.0, 9.81, 0.6),
                "two": (2.0, 1.62, 3.0), "near_top": (3.0, 9.81, 1.0)}


def _agm(a: float, b: float) -> float:
    for _ in range(64):          # converges quadratically: a handful of rounds suffice
        if abs(a - b) <= 1e-15 * a:
            break
        a, b = 0.5 * (a + b), math.sqrt(a * b)
    return a


def _period_agm(theta0: float, g: float, L: float) -> float:
    k = math.sin(theta0 / 2.0)
    K = math.pi / (2.0 * _agm(1.0, math.sqrt(1.0 - k * k)))
    return 4.0 * math.sqrt(L / g) * K


def _period(r, name: str) -> float:
    return as_float(r[name], f"exact_period{r.calls[name].args}")


def _limit(r):
    for name in ("zero", "tiny", "small_a"):
        theta0, g, L = r.calls[name].args
        T, T0 = _period(r, name), 2.0 * math.pi * math.sqrt(L / g)
        tol = 1e-12 if theta0 == 0.0 else theta0**2 / 16 * 1.01 + 1e-12
        assert abs(T / T0 - 1.0) <= tol, (
            f"at theta0 = {theta0:g} rad (g = {g:g} m/s^2, L = {L:g} m) T must be within "
            f"{tol:.2g} of the small-angle period 2 pi sqrt(L/g) = {T0:.10g} s; got {T:.10g} s "
            f"(T/T0 = {T / T0:.6g})")


def _series(r):
    for name in ("tiny", *PERIOD_SERIES):
        theta0, g, L = r.calls[name].args
        T, T0 = _period(r, name), 2.0 * math.pi * math.sqrt(L / g)
        series = 1.0 + theta0**2 / 16.0 + 11.0 * theta0**4 / 3072.0
        tol = 2.0 * 173.0 * theta0**6 / 737280.0 + 1e-11
        hint = ""
        if abs(T / T0 - 1.0) < 1e-12:
            hint = " (that is the small-angle period: the exact one grows with amplitude)"
        assert abs(T / T0 - series) <= tol, (
            f"at theta0 = {theta0:.6g} rad T/T0 must follow 1 + theta0^2/16 + 11 theta0^4/3072 "
            f"= {series:.10g} (to {tol:.1g}); got {T / T0:.10g}{hint}")


def _large(r):
    for name in PERIOD_LARGE:
        theta0, g, L = r.calls[name].args
        T, expected = _period(r, name), _period_agm(theta0, g, L)
        if abs(T - expected) <= 1e-9 * expected:
            continue
        hint = ""
        k = math.sin(theta0 / 2.0)
        if abs(k) < 1.0:   # K evaluated at m = k instead of k**2: modulus sqrt(k), K(-m) real too
            K_m_is_k = math.pi / (2.0 * _agm(1.0, math.sqrt(1.0 - k)))
            if abs(T - 4.0 * math.sqrt(L / g) * K_m_is_k) <= 1e-9 * expected:
                hint = " (that is K at m = k: scipy's ellipk takes the parameter m = k**2)"
        if abs(T / expected - 0.5) < 1e-9:
            hint = " (half the period: a swing there and back is 4 quarter swings)"
        raise AssertionError(
            f"at theta0 = {theta0:g} rad, g = {g:g} m/s^2, L = {L:g} m the exact period is "
            f"4 sqrt(L/g) K(k), k = sin(theta0/2), = {expected:.10g} s; got {T:.10g} s{hint}")


def _grows(r):
    # scaled by T0, the period depends on |theta0| alone and grows with it
    names = ["zero", "small_a", "small_b", "seed", "one", "two", "near_top"]
    ratios = []
    for name in names:
        theta0, g, L = r.calls[name].args
        ratios.append(_period(r, name) / (2.0 * math.pi * math.sqrt(L / g)))
    steps = np.diff(ratios)
    assert np.all(steps > 0), (
        f"T/T0 at theta0 = {[round(r.calls[n].args[0], 4) for n in names]} rad is "
        f"{[round(x, 6) for x in ratios]}: the period must grow with the amplitude")
    T_plus, T_minus = _period(r, "one"), _period(r, "minus_one")
    assert abs(T_plus - T_minus) <= 1e-12 * T_plus, (
        f"T(theta0 = 1) = {T_plus:.10g} s but T(theta0 = -1) = {T_minus:.10g} s: a swing "
        f"released at -theta0 has the same period")


EXACT_PERIOD = Exercise(
    "02.exact_period",
    calls={name: Call(*args) for name, args in
           {**PERIOD_LIMIT, **PERIOD_SERIES, **PERIOD_LARGE}.items()},
    hidden=["dem_edu.pendulum.exact_period", "dem_edu.pendulum.exact_solution"],
    checks=[
        Check("small_angle_limit", 2, _limit, "T -> 2 pi sqrt(L/g) as theta0 -> 0 (K(0) = pi/2)"),
        Check("amplitude_series", 2, _series,
              "the period's expansion in theta0: is k = sin(theta0/2) and m = k**2?"),
        Check("large_amplitude", 2, _large, "the elliptic integral at large amplitude"),
        Check("grows_and_even", 1, _grows, "a wider swing takes longer; the sign of theta0 "
                                            "does not matter"),
    ],
)

# -- 02.energy ----------------------------------------------------------------------------------

# An exact motion built from conservation alone: released from rest at THETA0_E, the bob at
# angle theta moves with omega = +-sqrt(2 (g/L)(cos theta - cos theta0)), both directions.
M_E, G_E, L_E, THETA0_E = 0.3, 9.81, 0.8, 1.2
_theta_swing = THETA0_E * np.sin(np.linspace(-0.5 * np.pi, 1.5 * np.pi, 41))
_omega_swing = np.sign(np.cos(np.linspace(-0.5 * np.pi, 1.5 * np.pi, 41))) * np.sqrt(
    np.clip(2.0 * (G_E / L_E) * (np.cos(_theta_swing) - math.cos(THETA0_E)), 0.0, None))

# heights of the bob above the bottom: L(1 - cos theta) = 0, L/2, L, 2L at 0, pi/3, pi/2, pi
_THETA_H = np.array([[0.0, np.pi / 3, np.pi / 2], [np.pi, -np.pi / 3, -np.pi / 2]])
_HEIGHT_OVER_L = np.array([[0.0, 0.5, 1.0], [2.0, 0.5, 1.0]])
_OMEGA_K = np.array([[0.0, 1.5, -2.0], [3.0, -0.5, 4.0]])

ENERGY_CALLS = {
    "rest": Call(np.zeros(7), np.zeros(7), 2.0, 9.81, 1.5),
    "swing": Call(_theta_swing, _omega_swing, M_E, G_E, L_E),
    "heights": Call(_THETA_H, np.zeros((2, 3)), 0.5, 9.81, 1.2),
    "kinetic": Call(np.zeros((2, 3)), _OMEGA_K, 1.7, 9.81, 0.6),
    "mixed": Call(_THETA_H, _OMEGA_K, 0.9, 1.62, 2.0),
}


def _energy(r, name: str) -> np.ndarray:
    theta = r.calls[name].args[0]
    return as_array(r[name], shape=theta.shape, what=f"the energy for call {name!r}")


def _zero_at_rest(r):
    E = _energy(r, "rest")
    assert np.all(np.abs(E) <= 1e-12), (
        f"at rest at the bottom (theta = 0, omega = 0) E must be 0; got {E[0]:.6g} J: is the "
        f"potential energy m g L (1 - cos theta)?")


def _conserved(r):
    E = _energy(r, "swing")
    E0 = M_E * G_E * L_E * (1.0 - math.cos(THETA0_E))     # all potential at the turning point
    worst = float(np.max(np.abs(E - E0)))
    assert worst <= 1e-9 * E0, (
        f"along an exact swing from theta0 = {THETA0_E} rad (m = {M_E} kg, g = {G_E} m/s^2, "
        f"L = {L_E} m) E must stay m g L (1 - cos theta0) = {E0:.8g} J; yours ranges over "
        f"{E.min():.8g}..{E.max():.8g} J")


def _potential(r):
    m, g, L = r.calls["heights"].args[2:]
    E = _energy(r, "heights")
    expected = m * g * L * _HEIGHT_OVER_L
    assert np.allclose(E, expected, rtol=1e-12, atol=1e-12), (
        f"at rest at heights h = L(1 - cos theta) = [0, L/2, L, 2L] E must be m g h = "
        f"{np.round(expected.ravel(), 6).tolist()} J; got {np.round(E.ravel(), 6).tolist()}")


def _kinetic(r):
    m, g, L = r.calls["kinetic"].args[2:]
    E = _energy(r, "kinetic")
    expected = 0.5 * m * (L * _OMEGA_K) ** 2                 # speed of the bob v = L omega
    assert np.allclose(E, expected, rtol=1e-12, atol=1e-12), (
        f"at the bottom the energy is all kinetic, (1/2) m v^2 with v = L omega: "
        f"{np.round(expected.ravel(), 6).tolist()} J; got {np.round(E.ravel(), 6).tolist()}")
    # kinetic and potential add: the mixed state is the sum of the two separate parts
    m, g, L = r.calls["mixed"].args[2:]
    E = _energy(r, "mixed")
    expected = 0.5 * m * (L * _OMEGA_K) ** 2 + m * g * L * _HEIGHT_OVER_L
    assert np.allclose(E, expected, rtol=1e-12, atol=1e-12), (
        f"E = kinetic + potential, element by element: expected "
        f"{np.round(expected.ravel(), 6).tolist()} J; got {np.round(E.ravel(), 6).tolist()}")


ENERGY = Exercise(
    "02.energy",
    calls=ENERGY_CALLS,
    hidden=["dem_edu.pendulum.energy"],
    checks=[
        Check("zero_at_rest", 1, _zero_at_rest, "E = 0 with the bob at rest at the bottom"),
        Check("conserved_exact_swing", 3, _conserved,
              "the exact motion conserves (1/2) m L^2 omega^2 + m g L (1 - cos theta)"),
        Check("potential_heights", 2, _potential, "potential energy m g L (1 - cos theta)"),
        Check("kinetic_and_sum", 2, _kinetic, "kinetic energy (1/2) m L^2 omega^2"),
    ],
)

# -- 02.plot_theta ------------------------------------------------------------------------------
# Two runs of unequal length and time step per call, the data made up (a growing oscillation
# like the seed's scheme), so that each line can be told from the other.


def _run(dt: float, n: int, theta0: float, growth: float) -> tuple[np.ndarray, np.ndarray]:
    t = dt * np.arange(n + 1)
    return t, theta0 * np.cos(np.sqrt(10.0) * t) * np.exp(growth * t)


_A1, _B1 = _run(0.01, 600, np.pi / 10, 0.05), _run(0.001, 6000, np.pi / 10, 0.005)
_A2, _B2 = _run(0.05, 80, 0.4, 0.25), _run(0.0025, 1500, 0.4, 0.0125)
PLOT_CALLS = {
    "seed": Call(_A1[0], _A1[1], 0.01, _B1[0], _B1[1], 0.001),
    "other": Call(_A2[0], _A2[1], 0.05, _B2[0], _B2[1], 0.0025),
}


def _axes(r, name: str):
    fig = r[name]
    assert hasattr(fig, "axes"), f"plot_theta returned {type(fig).__name__}, expected a Figure"
    assert len(fig.axes) == 1, f"the figure has {len(fig.axes)} axes, expected exactly one"
    ax = fig.axes[0]
    assert len(ax.lines) == 2, (f"the axes hold {len(ax.lines)} lines (labels "
                                f"{list(ax.labels)}), expected exactly two: run a, then run b")
    return ax


def _same(line, x, y) -> bool:
    return line.x.shape == x.shape and line.y.shape == y.shape and \
        np.allclose(line.x, x, rtol=0, atol=1e-12) and np.allclose(line.y, y, rtol=0, atol=1e-12)


def _line_data(r):
    for name, call in r.calls.items():
        ax = _axes(r, name)
        t_a, theta_a, _, t_b, theta_b, _ = call.args
        first, second = ax.lines
        if _same(first, t_b, theta_b) and _same(second, t_a, theta_a):
            raise AssertionError("the lines are in the wrong order: first run a, then run b")
        for which, line, t, theta in (("first", first, t_a, theta_a),
                                      ("second", second, t_b, theta_b)):
            assert _same(line, t, theta), (
                f"the {which} line must plot theta ({theta.size} values) against t "
                f"({t.size} values, {t[0]:g}..{t[-1]:g} s); its data are {line.x.size} points "
                f"with x in {line.x.min():.4g}..{line.x.max():.4g}")


def _line_labels(r):
    for name, call in r.calls.items():
        ax = _axes(r, name)
        want = [f"dt = {call.args[2]:g} s", f"dt = {call.args[5]:g} s"]
        got = [line.label for line in ax.lines]
        assert got == want, f"the line labels must be {want} (in that order); got {got}"


def _axis_labels(r):
    for name in r.calls:
        ax = _axes(r, name)
        assert "t" in ax.xlabel and not any(s in ax.xlabel for s in ("theta", "θ")), (
            f"x label {ax.xlabel!r}: the horizontal axis is the time t")
        assert any(s in ax.ylabel for s in ("theta", "θ")), (
            f"y label {ax.ylabel!r}: the vertical axis is the angle theta")
        assert ax.xscale == "linear" and ax.yscale == "linear", (
            f"scales x: {ax.xscale}, y: {ax.yscale}: theta swings through negative values and "
            f"t starts at 0, both axes must be linear")


PLOT_THETA = Exercise(
    "02.plot_theta",
    calls=PLOT_CALLS,
    hidden=["dem_edu.figures.pendulum.seed_vs_exact_figure"],
    checks=[
        Check("line_data", 3, _line_data, "one line per run: (t_a, theta_a), then (t_b, theta_b)"),
        Check("line_labels", 2, _line_labels, 'each line labelled f"dt = {dt:g} s"'),
        Check("axis_labels_scales", 1, _axis_labels, "x: t, y: theta, linear scales"),
    ],
)

EXERCISES = [SEED_STEP, EXACT_PERIOD, ENERGY, PLOT_THETA]
