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
    hints=("Eqs. (5) and (6) are forward differences: each new value is the old one plus the old "
           "rate times dt. Which rate belongs to omega, which to theta?",
           "Use only the old state for omega_new and theta_new; eq. (7) is evaluated afterwards, "
           "at the new angle.",
           "omega_new = omega + alpha*dt, theta_new = theta + omega*dt (the old omega), "
           "alpha_new = -(g/L)*sin(theta_new)."),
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
    hints=("A full swing is four quarter swings, each from rest at theta0 down to the bottom; "
           "the quarter swing's time is the integral above.",
           "The integral is sqrt(L/g) K(k) with k = sin(theta0/2): K is "
           "scipy.special.ellipk, which takes the parameter m = k**2, not k.",
           "T = 4 sqrt(L/g) ellipk(sin(theta0/2)**2)."),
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
    hint = ""
    if np.allclose(E, m * g * L * (1.0 - np.cos(np.deg2rad(_THETA_H))), rtol=1e-9, atol=1e-12):
        hint = " (that is theta read as degrees: the angles are in radians, use them as given)"
    assert np.allclose(E, expected, rtol=1e-12, atol=1e-12), (
        f"at rest at heights h = L(1 - cos theta) = [0, L/2, L, 2L] E must be m g h = "
        f"{np.round(expected.ravel(), 6).tolist()} J; got {np.round(E.ravel(), 6).tolist()}"
        f"{hint}")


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
    hints=("Energy = kinetic + potential. The bob moves on a circle of radius L: its speed is "
           "L |omega|.",
           "The potential energy is m g times the height above the lowest point; at angle theta "
           "the bob is L cos(theta) below the pivot.",
           "E = (1/2) m (L omega)^2 + m g L (1 - cos theta), element by element with NumPy."),
    calls=ENERGY_CALLS,
    hidden=["dem_edu.pendulum.energy"],
    checks=[
        Check("zero_at_rest", 1, _zero_at_rest, "E = 0 with the bob at rest at the bottom"),
        Check("conserved_exact_swing", 3, _conserved,
              "the exact motion conserves kinetic plus potential energy"),
        Check("potential_heights", 2, _potential,
              "potential energy m g h, h the height of the bob above the bottom"),
        Check("kinetic_and_sum", 2, _kinetic, "kinetic energy of the bob, whose speed is L omega"),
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
    hints=("One Figure, one axes (fig.add_subplot()), two calls of ax.plot: run a first.",
           "Give each line its label with label=f\"dt = {dt_a:g} s\" and name both axes.",
           "ax.plot(t_a, theta_a, label=f\"dt = {dt_a:g} s\"), the same for b, then "
           "ax.set_xlabel(\"t [s]\") and ax.set_ylabel(\"theta [rad]\")."),
    calls=PLOT_CALLS,
    hidden=["dem_edu.figures.pendulum.seed_vs_exact_figure"],
    checks=[
        Check("line_data", 3, _line_data, "one line per run: (t_a, theta_a), then (t_b, theta_b)"),
        Check("line_labels", 2, _line_labels, 'each line labelled f"dt = {dt:g} s"'),
        Check("axis_labels_scales", 1, _axis_labels, "x: t, y: theta, linear scales"),
    ],
)


# -- 02.predict_energy_factor (prediction, asked before the energy-growth cell) -----------------
# One step of eqs. (5)-(6) on theta'' = -w0^2 theta is the matrix [[1, dt], [-w0^2 dt, 1]]; in
# the variables (w0 theta, omega) it is 1 + i w0 dt times a rotation, so the energy
# (1/2) omega^2 + (1/2) w0^2 theta^2 (the squared length) grows by |1 + i x|^2 = 1 + x^2 exactly.

X_PREDICT = 0.1                         # w0 dt of the question
ENERGY_FACTOR = 1.0 + X_PREDICT**2
ENERGY_FACTOR_TOL = 5e-4


def _predicted_factor(r):
    f = as_float(r["predict"], what="predict_energy_factor()")
    if abs(f - ENERGY_FACTOR) <= ENERGY_FACTOR_TOL:
        return None
    hint = ""
    if abs(f - math.sqrt(ENERGY_FACTOR)) <= ENERGY_FACTOR_TOL:
        hint = (" (that is the growth of the amplitude, the modulus of the eigenvalue; the "
                "energy is quadratic in the amplitude: square it)")
    elif abs(f - 1.0) <= ENERGY_FACTOR_TOL:
        hint = " (forward Euler does not conserve the energy: it gains some at every step)"
    elif abs(f - (1.0 + X_PREDICT)) <= ENERGY_FACTOR_TOL:
        hint = " (that is 1 + w0 dt: take the squared modulus of 1 + i w0 dt)"
    elif f < 1.0:
        hint = " (below 1: the swing of the seed's scheme grows, it does not decay)"
    return (f"you predicted {f:.6g}; at w0 dt = {X_PREDICT:g} the energy of the linearised "
            f"swing grows by |1 + i w0 dt|^2 = {ENERGY_FACTOR:.6g} per step (accepted: within "
            f"{ENERGY_FACTOR_TOL:g}){hint}")


PREDICT_FACTOR = Exercise(
    "02.predict_energy_factor",
    calls={"predict": Call()},
    hidden=["dem_edu.pendulum.simulate", "dem_edu.pendulum.seed_scheme"],
    checks=[Check("energy_factor", 2, _predicted_factor,
                  "the energy is the squared length of (w0 theta, omega)")],
    hints=("In the variables (w0 theta, omega) the energy is half the squared length of the "
           "state vector.",
           "The eigenvalues of the step matrix are 1 +- i w0 dt: one step multiplies the length "
           "by their modulus.",
           "The energy goes as the length squared: |1 + i w0 dt|^2 at w0 dt = 0.1."),
)

# -- 02.over_the_top (break it: count the steps until the seed's scheme goes over the top) ------
# Theory: to leading order in dt, one forward-Euler step raises E = (1/2) omega^2 + w0^2 (1 -
# cos theta) by (dt^2 w0^2 / 2)(w0^2 sin^2 theta + omega^2 cos theta) <= x^2 E, x = w0 dt (as
# sin^2 theta <= 2 (1 - cos theta) and cos theta <= 1), with equality for small swings. Going over
# the top needs E >= 2 w0^2, from E0 = w0^2 (1 - cos theta0): at least
#     n_lin = ln(2 / (1 - cos theta0)) / ln(1 + x^2) steps.
# Near the top the pump is weaker (sin theta < theta), so the count exceeds n_lin, by less than
# a factor OVER_FACTOR for starts |theta0| <= 0.6 rad; halving dt multiplies the count by
# ln(1 + x^2) / ln(1 + x^2 / 4) (-> 4) to leading order: accepted within OVER_SCALE_TOL.

OVER_CALLS = {
    "seed": Call(math.pi / 10, 0.05, 10.0, 1.0),
    "seed_half": Call(math.pi / 10, 0.025, 10.0, 1.0),
    "moon": Call(0.5, 0.1, 1.62, 0.4),
    "left": Call(-0.6, 0.04, 9.81, 0.7),
}
OVER_FACTOR = 2.0
OVER_SCALE_TOL = 0.1
N_MAX_OVER = 100_000


def _n_lin(theta0: float, dt: float, g: float, L: float, height: float = 2.0) -> float:
    x2 = (g / L) * dt * dt
    return math.log(height / (1.0 - math.cos(theta0))) / math.log1p(x2)


def _count(r, name: str) -> float:
    n = as_float(r[name], what=f"steps_over_the_top{r.calls[name].args}")
    return n


def _integer_count(r):
    for name, call in r.calls.items():
        n = _count(r, name)
        if n == -1:
            return (f"at theta0 = {call.args[0]:g} rad, dt = {call.args[1]:g} s your bob never "
                    f"went over the top in {N_MAX_OVER} steps: the seed's scheme gains energy at "
                    f"every step; did you use the NEW omega in the theta update (that is "
                    f"semi-implicit Euler, whose energy stays bounded)?")
        if not (n >= 1 and n == round(n)):
            return (f"at theta0 = {call.args[0]:g} rad, dt = {call.args[1]:g} s you returned "
                    f"{n:.6g}: the answer is a count of steps, a whole number >= 1, not a time")
    return None


def _energy_bound(r):
    for name, (theta0, dt, g, L) in ((n, c.args) for n, c in r.calls.items()):
        n = _count(r, name)
        lo = _n_lin(theta0, dt, g, L)
        if lo <= n <= OVER_FACTOR * lo:
            continue
        hint = ""
        if n == -1:
            hint = " (-1: it never went over; forward Euler must)"
        elif n > 0 and abs(n - _n_lin(theta0, dt, g, L, height=1.0)) <= 0.5 * lo and n < lo:
            hint = (" (that is about where the energy reaches m g L, the bob horizontal at "
                    "|theta| = pi/2: over the top means |theta| > pi)")
        elif n > 0 and n != round(n):
            hint = " (not a whole number: return the count of steps, not the time)"
        return (f"at theta0 = {theta0:g} rad, dt = {dt:g} s, g/L = {g / L:.4g} 1/s^2: the energy "
                f"grows by at most 1 + (w0 dt)^2 per step and must reach 2 m g L, so the bob "
                f"needs at least {lo:.1f} steps to go over, and (weaker pumping near the top) "
                f"fewer than {OVER_FACTOR:g} times that; you found {n:.6g}{hint}")
    return None


def _dt_scaling(r):
    theta0, dt, g, L = r.calls["seed"].args
    ratio = _count(r, "seed_half") / _count(r, "seed")
    x2 = (g / L) * dt * dt
    want = math.log1p(x2) / math.log1p(x2 / 4.0)
    assert abs(ratio - want) <= OVER_SCALE_TOL * want, (
        f"halving dt from {dt:g} s multiplied your count by {ratio:.4g}; the energy gain per "
        f"step goes as (w0 dt)^2, so the count must grow by ln(1 + x^2)/ln(1 + x^2/4) = "
        f"{want:.4g} (within {100 * OVER_SCALE_TOL:g} %)")


OVER_THE_TOP = Exercise(
    "02.over_the_top",
    calls=OVER_CALLS,
    hidden=["dem_edu.figures.animations.pendulum_blowup_animation"],
    checks=[
        Check("integer_count", 1, _integer_count, "the first step n with |theta_n| > pi"),
        Check("energy_bound", 3, _energy_bound,
              "forward Euler's energy gain per step, at most a factor 1 + (w0 dt)^2"),
        Check("dt_scaling", 1, _dt_scaling, "the count grows as 1/dt^2"),
    ],
    hints=("Run the seed's scheme from rest at theta0 (your own loop of eqs. (5)-(7), or "
           "pendulum.simulate with enough steps) and watch |theta|.",
           "Going over the top means passing the highest point, |theta| > pi; return the index "
           "of the first step where that happens (the state at step n is the one after n "
           "updates).",
           "Loop: theta, omega = theta + omega*dt, omega - (g/L)*sin(theta)*dt, counting n; stop "
           "when abs(theta) > pi, or return -1 after 100 000 steps."),
)

EXERCISES = [SEED_STEP, EXACT_PERIOD, ENERGY, PREDICT_FACTOR, OVER_THE_TOP, PLOT_THETA]
