r"""Checks of lesson 04 (integrators, stability): expected values derived here, from the physics.

Every expected value below is worked out in this module from the schemes' equations, never
copied from the reference solutions and never obtained by calling ``dem_edu.integrate``:

* semi-implicit Euler: the update v' = v + a dt, x' = x + v' dt, and the area preservation
  (det G = 1) of its one-step map on x'' = -omega0^2 x;
* velocity Verlet on the oscillator: its positions satisfy x_{n+1} - 2 x_n + x_{n-1} = -h^2 x_n
  (h = omega0 dt) with x_1 = x_0 (1 - h^2/2) + v_0 dt, solved exactly as
  x_n = x_0 cos(n theta) + (v_0 dt / sin theta) sin(n theta), cos theta = 1 - h^2/2;
  second-order convergence to x_0 cos(omega0 t) + (v_0/omega0) sin(omega0 t);
* spectral radii from the characteristic polynomial lambda^2 - tr(G) lambda + det(G) = 0 of
  each scheme (forward Euler: tr 2, det 1 + h^2; semi-implicit Euler, leapfrog, velocity
  Verlet: tr 2 - h^2, det 1) and, for RK4, the eigenvalues R(+-ih) of the Taylor polynomial
  R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24;
* energy E = v^2/2 + omega0^2 x^2/2: forward Euler multiplies it by exactly 1 + h^2 per step;
  velocity Verlet conserves E~ = v^2/2 + (1 - h^2/4) omega0^2 x^2/2 (G^T diag(1 - h^2/4, 1) G
  = diag(1 - h^2/4, 1)), so from x_0 = 1, v_0 = 0: E_n/E_0 = 1 - (h^2/4) sin^2(n theta);
* the prediction on RK4's energy: its one-step factor on the energy is |R(ih)|^2 =
  1 - h^6/72 + h^8/576, below 1 for 0 < h < 2 sqrt 2, so it decays;
* the "break it" limits, measured by the student from runs: the symplectic methods' trace
  2 - h^2 leaves [-2, 2] at h = 2; RK4's |R(ih)|^2 = 1 where h^6/72 = h^8/576, h = 2 sqrt 2.
  A measured limit must agree within :data:`LIMIT_RTOL`.
"""

from __future__ import annotations

import math

import numpy as np

from dem_edu.grading import Call, Check, Exercise, as_array, as_float, as_tuple, observed_order

# -- 04.semi_implicit_euler_step ------------------------------------------------------------------

# (x [m], v [m/s], a [m/s^2], dt [s]): the lesson's example and unrelated values of every sign
SIE_CALLS = {
    "lesson": Call(1.0, 0.0, -4.0, 0.1),
    "mixed": Call(0.3, -1.7, 2.5, 0.02),
    "large_dt": Call(-2.0, 3.0, -0.75, 0.4),
    "at_rest": Call(0.0, 0.0, 9.81, 0.5),
}
# the oscillator x'' = -omega^2 x, one step from the two basis states: the columns of G
SIE_OMEGA, SIE_DT = 3.0, 0.2
SIE_CALLS["basis_x"] = Call(1.0, 0.0, -SIE_OMEGA**2 * 1.0, SIE_DT)
SIE_CALLS["basis_v"] = Call(0.0, 1.0, -SIE_OMEGA**2 * 0.0, SIE_DT)


def _sie_step(r, name):
    out = as_tuple(r[name], 2, what=f"the result of call {name!r}")
    return (as_float(out[0], what=f"x_new of call {name!r}"),
            as_float(out[1], what=f"v_new of call {name!r}"))


def _sie_kick(r):
    for name in ("lesson", "mixed", "large_dt", "at_rest"):
        x, v, a, dt = r.calls[name].args
        x_new, v_new = _sie_step(r, name)
        expected = v + a * dt
        swapped = ""
        if math.isclose(x_new, expected, rel_tol=1e-12, abs_tol=1e-12):
            swapped = " (your first value is the new velocity: x_new and v_new are swapped)"
        assert math.isclose(v_new, expected, rel_tol=1e-12, abs_tol=1e-12), (
            f"with v = {v}, a = {a}, dt = {dt}: v_new = {v_new:.6g}, but v + a dt = "
            f"{expected:.6g}{swapped}")


def _sie_drift(r):
    for name in ("lesson", "mixed", "large_dt", "at_rest"):
        x, v, a, dt = r.calls[name].args
        x_new, _ = _sie_step(r, name)
        # x_new - x = v_new dt = v dt + a dt^2: the a dt^2 term is what the new velocity adds
        moved, old_v_part, kick_part = x_new - x, v * dt, a * dt**2
        if math.isclose(moved, old_v_part + kick_part, rel_tol=1e-12, abs_tol=1e-12):
            continue
        hint = ""
        if math.isclose(moved, old_v_part, rel_tol=1e-12, abs_tol=1e-12):
            hint = " (that is x + v dt with the old velocity: forward Euler)"
        elif math.isclose(moved, old_v_part + 0.5 * kick_part, rel_tol=1e-12, abs_tol=1e-12):
            hint = " (that is x + v dt + a dt^2/2: a Taylor step, not semi-implicit Euler)"
        raise AssertionError(
            f"with x = {x}, v = {v}, a = {a}, dt = {dt}: x_new - x = {moved:.6g}, expected "
            f"(v + a dt) dt = {old_v_part + kick_part:.6g}{hint}")


def _sie_area(r):
    # columns of G in (x, v): one step from (1, 0) and (0, 1) with a = -omega^2 x
    (x1, v1), (x2, v2) = _sie_step(r, "basis_x"), _sie_step(r, "basis_v")
    det = x1 * v2 - x2 * v1
    h = SIE_OMEGA * SIE_DT
    assert abs(det - 1.0) < 1e-12, (
        f"on x'' = -omega0^2 x at omega0 dt = {h:g} the step maps phase-space area by "
        f"det G = {det:.6g}; semi-implicit Euler is symplectic, det G = 1 (forward Euler gives "
        f"1 + h^2 = {1 + h * h:.6g})")


SEMI_IMPLICIT = Exercise(
    "04.semi_implicit_euler_step",
    calls=SIE_CALLS,
    hidden=["dem_edu.integrate.semi_implicit_euler_step", "dem_edu.integrate.integrate",
            "dem_edu.pendulum.simulate"],
    checks=[
        Check("velocity_kick", 1, _sie_kick, "the velocity takes the full kick v + a dt, and "
              "the result is the tuple (x_new, v_new)"),
        Check("position_uses_new_velocity", 2, _sie_drift,
              "semi-implicit Euler moves the position with the NEW velocity: x + v_new dt"),
        Check("symplectic_area", 2, _sie_area,
              "update v first, then x with the new v"),
    ],
    hints=("Forward Euler moves x with the velocity at the start of the step. Semi-implicit "
           "Euler differs in one place only: which velocity moves the position.",
           "First the velocity takes the whole step's kick from a; then the position moves with "
           "the velocity you just computed.",
           "v_new = v + a*dt; x_new = x + v_new*dt; return (x_new, v_new)."),
)

# -- 04.velocity_verlet_oscillator ----------------------------------------------------------------

VV_T = 3.0                       # [s] span of the convergence runs
VV_N = (24, 48, 96, 192)         # steps over VV_T
VV_CALLS = {
    "lesson": Call(1.0, 0.5, 2.0, 0.05, 200),
    "one_step": Call(-0.8, 2.0, 3.0, 0.1, 1),
    "coarse": Call(0.25, -1.5, 1.7, 0.9, 40),          # h = 1.53, still stable (< 2)
    "long": Call(0.4, 1.1, 2.5, 0.2, 2500),             # h = 0.5, ~200 periods
    **{f"conv_{n}": Call(0.7, -0.4, 1.3, VV_T / n, n) for n in VV_N},
}


def _vv_positions(r, name):
    x0, v0, omega0, dt, n = r.calls[name].args
    x = as_array(r[name], shape=(n + 1,), what=f"the positions of call {name!r}")
    return x, x0, v0, omega0, dt, n


def _vv_discrete(x0, v0, omega0, dt, n):
    """The exact discrete solution of velocity Verlet's positions (module docstring)."""
    h = omega0 * dt
    theta = math.acos(1.0 - 0.5 * h * h)           # h < 2: eigenvalues exp(+-i theta)
    k = np.arange(n + 1)
    return x0 * np.cos(k * theta) + (v0 * dt / math.sin(theta)) * np.sin(k * theta)


def _vv_candidates(x0, v0, omega0, dt, n):
    """Positions of the usual slips, by their own recursions, to name a failure's cause."""
    def run(kind):
        x = np.empty(n + 1)
        x[0], v = x0, v0
        for k in range(n):
            a = -omega0**2 * x[k]
            if kind == "sie":
                v = v + a * dt
                x[k + 1] = x[k] + v * dt
                continue
            x[k + 1] = x[k] + v * dt + (1.0 if kind == "full_drift" else 0.5) * a * dt**2
            a_new = -omega0**2 * x[k + 1]
            v = v + (a * dt if kind == "old_kick" else 0.5 * (a + a_new) * dt)
        return x
    return {
        "old_kick": (run("old_kick"), "the velocity was kicked with the old acceleration only "
                     "(v + a_n dt): velocity Verlet's second half kick uses the acceleration "
                     "at the new position"),
        "full_drift": (run("full_drift"), "the drift took a_n dt^2 instead of a_n dt^2/2: the "
                       "position moves with the half-kicked velocity v_n + a_n dt/2"),
        "sie": (run("sie"), "these are semi-implicit Euler's positions (a whole kick, then the "
                "drift): velocity Verlet splits the kick in two halves around the drift"),
    }


def _vv_cause(x, x0, v0, omega0, dt, n) -> str:
    with np.errstate(all="ignore"):
        for want, cause in _vv_candidates(x0, v0, omega0, dt, n).values():
            scale = max(1.0, float(np.max(np.abs(want))))
            if x.shape == want.shape and np.all(np.abs(x - want) <= 1e-9 * scale):
                return f"; {cause}"
    return ""


def _vv_lesson_cause(r) -> str:
    """The cause named from the long call "lesson" (a one-step call cannot tell the slips
    apart), or nothing when that call did not return positions."""
    try:
        x, x0, v0, omega0, dt, n = _vv_positions(r, "lesson")
    except Exception:  # noqa: BLE001 - no cause to name; the check reports its own failure
        return ""
    return _vv_cause(x, x0, v0, omega0, dt, n)


def _vv_shape(r):
    for name in ("lesson", "one_step", "coarse"):
        x, x0, *_ = _vv_positions(r, name)
        assert x[0] == x0, f"x[0] = {x[0]:.6g} in call {name!r}, but it must be x0 = {x0}"


def _vv_exact_discrete(r):
    for name in ("one_step", "lesson", "coarse", "long"):
        x, x0, v0, omega0, dt, n = _vv_positions(r, name)
        expected = _vv_discrete(x0, v0, omega0, dt, n)
        if not abs(x[1] - expected[1]) <= 1e-12 * (1 + abs(expected[1])):
            raise AssertionError(
                f"first step of call {name!r}: x_1 = {x[1]:.10g}, expected x0 + v0 dt - "
                f"omega0^2 x0 dt^2/2 = {expected[1]:.10g}" + _vv_lesson_cause(r))
        scale = max(1.0, float(np.max(np.abs(expected))))
        bad = np.flatnonzero(~(np.abs(x - expected) <= 1e-8 * scale))      # NaN is bad
        if bad.size:
            j = int(bad[0])
            raise AssertionError(
                f"call {name!r} (omega0 dt = {omega0 * dt:.3g}): x_{j} = {x[j]:.10g}, but "
                f"velocity Verlet's positions obey x_(n+1) - 2 x_n + x_(n-1) = -(omega0 dt)^2 "
                f"x_n, i.e. x_{j} = {expected[j]:.10g}" + _vv_lesson_cause(r))


def _vv_second_order(r):
    errors, dts = [], []
    for n in VV_N:
        x, x0, v0, omega0, dt, _ = _vv_positions(r, f"conv_{n}")
        t = dt * np.arange(n + 1)
        exact = x0 * np.cos(omega0 * t) + (v0 / omega0) * np.sin(omega0 * t)
        errors.append(float(np.max(np.abs(x - exact))))
        dts.append(dt)
    p = observed_order(dts, errors)
    x, x0, v0, omega0, dt, n = _vv_positions(r, f"conv_{VV_N[0]}")
    assert 1.8 < p < 2.2, (
        f"max |x_n - x(t_n)| over {VV_T} s falls with observed order {p:.2f} as dt halves, "
        f"expected 2" + _vv_cause(x, x0, v0, omega0, dt, n))


def _vv_bounded(r):
    x, x0, v0, omega0, dt, n = _vv_positions(r, "long")
    amplitude = math.hypot(x0, v0 / omega0)
    tenth = (n + 1) // 10
    first, last = np.max(np.abs(x[:tenth])), np.max(np.abs(x[-tenth:]))
    ratio = last / first if first > 0 else math.inf
    assert 0.99 < ratio < 1.01, (
        f"over {n} steps at omega0 dt = {omega0 * dt:g} the swing's amplitude changed by a "
        f"factor {ratio:.4g} (initial amplitude {amplitude:.3g} m); velocity Verlet keeps the "
        f"energy bounded, with no drift" + _vv_cause(x, x0, v0, omega0, dt, n))


VELOCITY_VERLET = Exercise(
    "04.velocity_verlet_oscillator",
    calls=VV_CALLS,
    hidden=["dem_edu.integrate.velocity_verlet_step", "dem_edu.integrate.leapfrog_step",
            "dem_edu.integrate.integrate", "dem_edu.integrate.energy_history",
            "dem_edu.pendulum.simulate"],
    checks=[
        Check("shape_and_start", 1, _vv_shape,
              "return the n_steps + 1 positions x_0..x_N, starting with x0"),
        Check("exact_discrete_solution", 3, _vv_exact_discrete,
              "x_(n+1) = x_n + v_n dt + a_n dt^2/2, then v_(n+1) = v_n + (a_n + a_(n+1)) dt/2"),
        Check("second_order", 2, _vv_second_order, "velocity Verlet is second order"),
        Check("no_energy_drift", 1, _vv_bounded),
    ],
    hints=("Velocity Verlet is leapfrog with whole-step velocities: split leapfrog's kick "
           "a_n dt into two half kicks, one before the drift (old acceleration) and one after "
           "it (new acceleration).",
           "Half kick v + a_n dt/2, drift x + (that velocity) dt, new acceleration "
           "-omega0**2 x_new, second half kick with it. Loop over time steps only.",
           "x_new = x + v*dt + 0.5*a*dt**2; a_new = -omega0**2*x_new; "
           "v = v + 0.5*(a + a_new)*dt; a = a_new."),
)

# -- 04.amplification_radius -----------------------------------------------------------------------

SYMPLECTIC = ("semi_implicit_euler", "leapfrog", "velocity_verlet")
H_FE = (0.0, 0.1, 0.7, 1.5, 3.0)
H_STABLE = (0.3, 1.2, 1.9)
H_BEYOND = (2.1, 2.5, 3.2)
H_RK4 = (0.5, 1.5, 2.5, 2.9)
UNKNOWN = "backward_euler"

AR_CALLS = {
    **{f"forward_euler_{h}": Call("forward_euler", h) for h in H_FE},
    **{f"{m}_{h}": Call(m, h) for m in SYMPLECTIC for h in H_STABLE + H_BEYOND},
    **{f"rk4_{h}": Call("rk4", h) for h in H_RK4},
    "unknown": Call(UNKNOWN, 0.5),
}


def _max_root_modulus(trace: float, det: float) -> float:
    """max |lambda| over the roots of lambda^2 - trace lambda + det = 0."""
    disc = complex(trace * trace - 4.0 * det)
    root = disc ** 0.5
    return max(abs((trace + root) / 2.0), abs((trace - root) / 2.0))


def _compare(r, name: str, expected: float, why: str) -> None:
    method, h = r.calls[name].args
    got = as_float(r[name], what=f"rho for {method} at h = {h}")
    assert math.isclose(got, expected, rel_tol=1e-7, abs_tol=1e-9), (
        f"{method} at omega0 dt = {h}: rho = {got:.8g}, expected {expected:.8g} ({why})")


def _ar_forward_euler(r):
    for h in H_FE:
        # G = [[1, h], [-h, 1]]: tr 2, det 1 + h^2, eigenvalues 1 +- i h
        _compare(r, f"forward_euler_{h}", _max_root_modulus(2.0, 1.0 + h * h),
                 f"eigenvalues 1 +- ih, modulus sqrt(1 + h^2) = {math.sqrt(1 + h * h):.8g}")


def _ar_stable(r):
    for m in SYMPLECTIC:
        for h in H_STABLE:
            # tr 2 - h^2, det 1: a complex pair on the unit circle while |2 - h^2| <= 2
            _compare(r, f"{m}_{h}", _max_root_modulus(2.0 - h * h, 1.0),
                     "det G = 1 and |tr G| = |2 - h^2| <= 2 put both eigenvalues on the unit "
                     "circle")


def _ar_beyond(r):
    for m in SYMPLECTIC:
        for h in H_BEYOND:
            c = (h * h - 2.0) / 2.0                # tr G = 2 - h^2 < -2: real roots, product 1
            expected = _max_root_modulus(2.0 - h * h, 1.0)
            assert math.isclose(expected, c + math.sqrt(c * c - 1.0), rel_tol=1e-12)
            _compare(r, f"{m}_{h}", expected,
                     "beyond h = 2 the eigenvalues are real with product 1: rho = "
                     "(h^2-2)/2 + sqrt(((h^2-2)/2)^2 - 1) > 1")


def _ar_rk4(r):
    for h in H_RK4:
        z = 1j * h                                 # RK4's eigenvalues are R(+-ih)
        radius = abs(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24)
        _compare(r, f"rk4_{h}", radius,
                 "rho = |R(ih)| with R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24, i.e. "
                 "sqrt(1 - h^6/72 + h^8/576)")


def _ar_unknown(r):
    err = r.error("unknown")
    if err is None:
        return (f"amplification_radius({UNKNOWN!r}, 0.5) returned {r['unknown']!r}; an unknown "
                f"method name must raise ValueError")
    assert err.startswith("ValueError"), (
        f"amplification_radius({UNKNOWN!r}, 0.5) raised {err}, expected ValueError")


AMPLIFICATION = Exercise(
    "04.amplification_radius",
    calls=AR_CALLS,
    hidden=["dem_edu.integrate.spectral_radius", "dem_edu.integrate.amplification_matrix",
            "dem_edu.integrate.stability_curves", "dem_edu.integrate.integrate",
            "dem_edu.integrate.energy_history"],
    checks=[
        Check("forward_euler", 2, _ar_forward_euler,
              "forward Euler grows at every dt: G = [[1, h], [-h, 1]]"),
        Check("symplectic_stable", 2, _ar_stable,
              "semi-implicit Euler, leapfrog and velocity Verlet are stable up to h = 2"),
        Check("symplectic_beyond_limit", 2, _ar_beyond,
              "beyond h = 2 these methods blow up: rho is the modulus of the larger real "
              "eigenvalue"),
        Check("rk4", 2, _ar_rk4, "build G = I + Z + Z^2/2 + Z^3/6 + Z^4/24, Z = h [[0, 1], "
              "[-1, 0]]"),
        Check("unknown_method", 1, _ar_unknown,
              "raise ValueError naming the method and the allowed names"),
    ],
    hints=("Take one step of the method from the state (x, v/omega0) = (1, 0) and from (0, 1) "
           "with omega0 = 1 and dt = h: the two results are the columns of G. Then "
           "rho = max(abs(np.linalg.eigvals(G))).",
           "Forward Euler: G = [[1, h], [-h, 1]]. Semi-implicit Euler and leapfrog (state "
           "(x_n, v_(n-1/2))): the new v feeds the new x, which puts 1 - h^2 in a corner. "
           "Velocity Verlet: section 4.",
           "RK4 on y' = J y with J = [[0, 1], [-1, 0]]: G = I + Z + Z@Z/2 + Z@Z@Z/6 + "
           "Z@Z@Z@Z/24 with Z = h J. Anything else: raise ValueError."),
)

# -- 04.plot_energy (plotted) --------------------------------------------------------------------

PE_CALLS = {
    "lesson": Call(1.0, 0.1, 300),
    "fast": Call(2.5, 0.04, 150),        # h = 0.1, omega0 != 1
    "coarse": Call(0.7, 0.5, 60),        # h = 0.35
    "stiff": Call(4.0, 0.3, 40),         # h = 1.2, velocity Verlet still stable
}
FE_LABEL, VV_LABEL = "forward Euler", "velocity Verlet"


def _pe_lines(r):
    for name in PE_CALLS:
        omega0, dt, n = r.calls[name].args
        fig = r[name]
        assert len(fig.axes) == 1, f"the figure has {len(fig.axes)} axes, expected one"
        ax = fig.axes[0]
        labels = [line.label for line in ax.lines]
        assert len(ax.lines) == 2, f"the axes holds {len(ax.lines)} lines {labels}, expected 2"
        for label in (FE_LABEL, VV_LABEL):
            line = ax.line(label)
            t = as_array(line.x, shape=(n + 1,), what=f"the x data of {label!r}")
            as_array(line.y, shape=(n + 1,), what=f"the y data of {label!r}")
            worst = float(np.max(np.abs(t - dt * np.arange(n + 1))))
            assert worst < 1e-9 * max(1.0, n * dt), (
                f"the x data of {label!r} is off t_n = n dt (n = 0..{n}, dt = {dt}) by "
                f"{worst:.3g} s")


def _pe_labels(r):
    ax = r["lesson"].axes[0]
    assert "t" in ax.xlabel, f"x label {ax.xlabel!r} should name the time t"
    assert "E" in ax.ylabel, f"y label {ax.ylabel!r} should name the energy ratio E/E0"


def _pe_line_y(r, name, label):
    omega0, dt, n = r.calls[name].args
    return as_array(r[name].line(label).y, shape=(n + 1,), what=f"the y data of {label!r}")


def _pe_forward_euler(r):
    for name in PE_CALLS:
        omega0, dt, n = r.calls[name].args
        y = _pe_line_y(r, name, FE_LABEL)
        h = omega0 * dt
        expected = (1.0 + h * h) ** np.arange(n + 1)
        assert abs(y[0] - 1.0) < 1e-12, (
            f"omega0 = {omega0}: the forward Euler line starts at {y[0]:.6g}; E_0/E_0 = 1 "
            f"(divide by the initial energy, E = v^2/2 + omega0^2 x^2/2)")
        rel = np.abs(y / expected - 1.0)
        j = int(np.argmax(rel))
        swapped = ""
        if np.all(y <= 1.0 + 1e-9) and np.all(y >= 1.0 - h * h / 4.0 - 1e-9):
            swapped = (" (this line stays in velocity Verlet's band [1 - h^2/4, 1]: are the two "
                       "labels swapped?)")
        assert rel[j] < 1e-9, (
            f"omega0 = {omega0}, dt = {dt}: forward Euler's E_{j}/E_0 = {y[j]:.8g}, but its "
            f"energy grows by exactly 1 + (omega0 dt)^2 per step: (1 + {h * h:.4g})^{j} = "
            f"{expected[j]:.8g}{swapped}")


def _pe_velocity_verlet(r):
    for name in PE_CALLS:
        omega0, dt, n = r.calls[name].args
        y = _pe_line_y(r, name, VV_LABEL)
        h = omega0 * dt
        floor = 1.0 - h * h / 4.0
        growth = (1.0 + h * h) ** np.arange(n + 1)
        swapped = ""
        if np.all(np.abs(y / growth - 1.0) < 1e-9):
            swapped = " (this line grows by 1 + h^2 per step like forward Euler: are the two " \
                      "labels swapped?)"
        assert np.all(y > floor - 1e-9) and np.all(y < 1.0 + 1e-9), (
            f"omega0 dt = {h:.3g}: velocity Verlet's E/E0 spans {y.min():.6g}..{y.max():.6g}; "
            f"it conserves v^2/2 + (1 - h^2/4) omega0^2 x^2/2, so from x0 = 1, v0 = 0 it must "
            f"stay in [1 - h^2/4, 1] = [{floor:.6g}, 1]{swapped}")
        theta = math.acos(1.0 - h * h / 2.0)
        expected = 1.0 - (h * h / 4.0) * np.sin(np.arange(n + 1) * theta) ** 2
        worst = float(np.max(np.abs(y - expected)))
        assert worst < 1e-8, (
            f"omega0 dt = {h:.3g}: velocity Verlet's E_n/E_0 is off 1 - (h^2/4) sin^2(n theta), "
            f"cos theta = 1 - h^2/2, by {worst:.3g}")


PLOT_ENERGY = Exercise(
    "04.plot_energy",
    calls=PE_CALLS,
    hidden=["dem_edu.figures.integrators.plot_energy", "dem_edu.integrate.energy_history",
            "dem_edu.integrate.oscillator_energy", "dem_edu.integrate.integrate",
            "dem_edu.integrate.forward_euler_step", "dem_edu.integrate.velocity_verlet_step",
            "dem_edu.integrate.leapfrog_step", "dem_edu.pendulum.simulate"],
    checks=[
        Check("lines_and_time", 1, _pe_lines,
              'one axes, two lines labelled "forward Euler" and "velocity Verlet", x data '
              "t_n = n dt for n = 0..n_steps"),
        Check("axis_labels", 1, _pe_labels, 'x label with "t", y label with "E"'),
        Check("forward_euler_growth", 2, _pe_forward_euler,
              "plot E_n/E_0 with E = v^2/2 + omega0^2 x^2/2; forward Euler updates x and v from "
              "the old values"),
        Check("velocity_verlet_bounded", 2, _pe_velocity_verlet,
              "velocity Verlet: x_(n+1) = x_n + v_n dt + a_n dt^2/2, v_(n+1) = v_n + "
              "(a_n + a_(n+1)) dt/2, E relative to E_0"),
    ],
    hints=("Run each method from x0 = 1, v0 = 0, store x and v at every step, then compute "
           "E = v**2/2 + omega0**2*x**2/2 and divide by its first value.",
           "Forward Euler updates x and v both from the old values; velocity Verlet as in "
           "04.velocity_verlet_oscillator. The time axis is t = dt*np.arange(n_steps + 1).",
           'ax.plot(t, E/E[0], label="forward Euler") and the same for "velocity Verlet"; '
           'ax.set_xlabel("t [s]"), ax.set_ylabel("E / E0").'),
)

# -- 04.predict_rk4_energy (a prediction, asked before the energy figure) ------------------------

ENERGY_CHOICES = ("grows", "constant", "decays")
PREDICT_H = 0.1                      # the lesson's energy figure: omega0 dt = 0.1


def _rk4_energy_factor(h: float) -> float:
    """|R(ih)|^2: RK4's factor on v^2 + omega0^2 x^2 per step, R the Taylor polynomial."""
    z = 1j * h
    return abs(1 + z + z**2 / 2 + z**3 / 6 + z**4 / 24) ** 2


def _predict_rk4(r):
    got = r["predict"]
    assert isinstance(got, str) and got.strip().lower() in ENERGY_CHOICES, (
        f"predict_rk4_energy() returned {got!r}; answer one of {ENERGY_CHOICES}")
    factor = _rk4_energy_factor(PREDICT_H)
    want = "grows" if factor > 1 + 1e-15 else "decays" if factor < 1 - 1e-15 else "constant"
    if got.strip().lower() == want:
        return None
    return (f"at omega0 dt = {PREDICT_H} RK4's energy {want}: each step multiplies it by "
            f"|R(ih)|^2 = 1 - {1 - factor:.3g}, a little below 1 (a high order makes the error "
            f"per step small, not zero, and RK4 is not symplectic: its error does not average "
            f"out, it accumulates as a slow loss)")


PREDICT_RK4 = Exercise(
    "04.predict_rk4_energy",
    calls={"predict": Call()},
    checks=[Check("rk4_energy_trend", 1, _predict_rk4)],
    hints=("Forward Euler's energy factor per step is 1 + h^2 > 1. RK4's factor is |R(ih)|^2 "
           "with R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24, the Taylor polynomial of e^z.",
           "|e^(ih)| = 1 exactly; the polynomial stops at z^4, and the first term it misses "
           "decides the sign of |R(ih)|^2 - 1. Work it out for small h."),
)

# -- 04.stability_limit (break it yourself) -------------------------------------------------------

LIMIT_METHODS = ("leapfrog", "semi_implicit_euler", "rk4")
LIMIT_RTOL = 0.01                    # [-] relative accuracy asked of the measured limit


def _symplectic_limit() -> float:
    """tr G = 2 - h^2, det G = 1: the eigenvalues leave the unit circle when |tr G| > 2."""
    return math.sqrt(4.0)


def _rk4_limit() -> float:
    """|R(ih)|^2 = 1 - h^6/72 + h^8/576 = 1 at h > 0 where h^2 = 576/72."""
    return math.sqrt(576.0 / 72.0)


def _limit_for(r, method: str, want: float) -> None:
    got = as_float(r[method], f"your stability limit of {method}")
    if abs(got - want) <= LIMIT_RTOL * want:
        return
    if got < want:
        cause = ("below the limit the runs stay bounded: your test calls a bounded run "
                 "growing (near the limit a stable oscillation can swing well past x0; compare "
                 "the amplitude late in a run with the amplitude earlier in the same run)")
    else:
        cause = ("just above the limit the growth per step is close to 1: your runs are too "
                 "short, or your growth test too lax, to see it")
    if method == "rk4" and abs(got - _symplectic_limit()) <= LIMIT_RTOL * want:
        cause = "2 is the limit of the once-per-step methods; RK4's own stays bounded further"
    raise AssertionError(
        f"{method}: you found growth from omega0 dt = {got:.5g}; theory puts its limit at "
        f"{want:.5g} (within {LIMIT_RTOL:.0%}): {cause}")


def _limit_symplectic(r):
    for method in ("leapfrog", "semi_implicit_euler"):
        _limit_for(r, method, _symplectic_limit())


def _limit_rk4(r):
    _limit_for(r, "rk4", _rk4_limit())


STABILITY_LIMIT = Exercise(
    "04.stability_limit",
    calls={m: Call(m) for m in LIMIT_METHODS},
    hidden=["dem_edu.integrate.integrate",
            "dem_edu.integrate.stability_limit", "dem_edu.integrate.spectral_radius",
            "dem_edu.integrate.amplification_matrix", "dem_edu.integrate.stability_curves",
            "dem_edu.integrate.damped_stability_limit", "dem_edu.integrate.STABILITY_LIMITS"],
    timeout=20.0,
    checks=[
        Check("symplectic_limit", 2, _limit_symplectic),
        Check("rk4_limit", 2, _limit_rk4),
    ],
    hints=("Decide 'grows' from a run, not from |x| going past x0 (near its limit a stable "
           "semi-implicit Euler run swings well beyond its start): compare max|x| over the "
           "second half of a run with max|x| over the first half.",
           "Run step = ig.step_function(method) a thousand times on a(x, v, t) = -x from "
           "x = 1, v = 0 with dt = h (omega0 = 1), and bisect h in [0, 4]: bounded below the "
           "limit, growing above. A run that overflows (inf or NaN) grew.",
           "In the loop: x, v, a = step(x, v, a, accel, 0.0, h); amp[k] = abs(x). Then grows = "
           "amp[n//2:].max() > 2*amp[:n//2].max(); while hi - lo > 1e-5: mid = (lo + hi)/2; "
           "lo, hi = (lo, mid) if grows(mid) else (mid, hi); return hi."),
)

EXERCISES = [SEMI_IMPLICIT, VELOCITY_VERLET, AMPLIFICATION, PLOT_ENERGY, PREDICT_RK4,
             STABILITY_LIMIT]
