r"""Stick-slip demonstrations: one sphere on a rigid plane (seed, "Tangential forces" and
"Sliding/stick-slip model"), stepped by velocity Verlet through the same
:class:`~dem_edu.contact.model.ContactModel` the engine uses.

The scene
---------
A sphere (radius a [m], density ρ [kg/m³], mass m = (4/3)πa³ρ, moment of inertia
I = (2/5) m a²) rests on the plane z = 0 (normal n = +z). The plane is inclined at θ; the
demos work in the **incline frame**: x down the slope, z normal to it, so gravity is
:math:`g = g(\sin\theta, 0, -\cos\theta)`. Contact: a linear spring-dashpot from a restitution
coefficient e and a contact time t_c (:func:`~dem_edu.contact.parameters.linear_from_restitution`)
plus the seed's spring-slider friction (:mod:`dem_edu.contact.tangential`) with
k_t = (2/7) k_n: a sphere's tangential oscillation (effective mass (2/7) m, since
1/m_t = 1/m + a²/I = 7/(2m)) then has the normal one's frequency, so one Δt resolves both.
Rolling and torsion resistance use k_r = k_o = (2/7) k_n. Δt defaults to t_c/50; the stability
number is ω_max Δt with ω_max² bounded by the trace of M⁻¹K over the coupled degrees of freedom,
:math:`\max(k_n/m,\ k_t/m + (k_t + k_r)a^2/I,\ k_o a^2/I)`, and Δt > 2/ω_max is refused unless
``allow_unstable=True``.

Placed gently: the sphere starts at rest at its static overlap δ = mg cosθ/k_n, and (with
``preload=True``) with the tangential spring stretched to the force the theory needs (below).
Without the preload an undamped spring released from zero overshoots to twice its static
force, and a block with tanθ > μ_s/2 may slip during that transient: static friction depends
on how the contact was made (``preload=False`` shows it).

Theory the demos are measured against (rigid sphere, a' = a)
-------------------------------------------------------------
* **Block** (rotation locked): sticks while tanθ <= μ_s (friction mg sinθ <= μ_s mg cosθ),
  above that slides at :math:`g(\sin\theta - \mu_d\cos\theta)`.
* **Free sphere**: rolling without slipping needs m\dot v = mg sinθ - F, I\dot\omega = Fa,
  \dot v = a\dot\omega, so :math:`\dot v = \tfrac57 g\sin\theta` with F = (2/7) mg sinθ; this
  holds while F <= μ_s mg cosθ, i.e. **tanθ <= (7/2)μ_s**; above it slips at
  :math:`g(\sin\theta - \mu_d\cos\theta)` with ω growing at μ_d mg cosθ a/I.
* **Rolling resistance** on a flat plane: once the rolling spring slides, a constant torque
  T = μ_r F L with L = R* = a (the package's choice, :mod:`~dem_edu.contact.tangential`) and
  F = mg resists the rolling; with rolling kept by friction, (I + ma²)\dot\omega = -T:
  :math:`\dot v = -\tfrac57\mu_r g`, so a sphere rolling at v0 stops after
  :math:`t = v_0/(\tfrac57\mu_r g)` and :math:`s = v_0^2/(\tfrac{10}{7}\mu_r g)`.
* **Torsion resistance**: a spin ω0 about the normal meets T = μ_o mg a once the torsion spring
  slides: :math:`\dot\omega = -\tfrac52\mu_o g/a`, stopping after :math:`t = \omega_0 a/
  (\tfrac52\mu_o g)`.

The soft contact makes the lever a' = a - δ/2 slightly shorter than a (δ/a ~ 0.5 % for the
defaults), which moves the rolling results by O(δ/a); the tests' tolerances say so.

>>> r = incline(10.0, rotation_locked=True, mu_s=0.5, duration=0.02)
>>> r.regime, abs(r.acceleration) < 1e-9                 # tan 10° = 0.18 < 0.5: sticks
('stick', True)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dem_edu.contact.model import ContactModel, ContactState, wall_kinematics
from dem_edu.contact.parameters import linear_from_restitution
from dem_edu.contact.tangential import (
    RollingResistance,
    TangentialFriction,
    TorsionResistance,
    _slide,
    spring_slider,
)
from dem_edu.errors import UnstableTimeStepError, require_int, require_positive, require_range
from dem_edu.integrate import STABILITY_LIMITS, integrate

__all__ = [
    "PlaneContact",
    "PlaneRun",
    "InclineResult",
    "InclineSweep",
    "RollingStop",
    "SpinDown",
    "plane_contact",
    "incline_theory",
    "incline",
    "incline_sweep",
    "rolling_resistance_stop",
    "torsion_spin_down",
    "StickSlip",
    "stick_slip",
    "DashpotSign",
    "dashpot_sign",
]

_ORIGIN = np.zeros(3)
_NORMAL = np.array([0.0, 0.0, 1.0])
_METHOD = "velocity_verlet"


@dataclass(frozen=True)
class PlaneContact:
    """A sphere and its contact with the plane.

    ``model`` the :class:`ContactModel`; ``a`` radius [m]; ``m`` mass [kg]; ``I`` moment of
    inertia (2/5)ma² [kg m²]; ``k_n`` [N/m], ``gamma_n`` [N s/m] the normal law; ``k_t`` [N/m]
    the friction spring; ``t_c`` [s], ``e`` [-] the normal collision; ``omega_max`` [rad/s]
    the bound on the fastest frequency (module docstring); ``dt`` [s] the step used;
    ``dt_critical`` = 2/ω_max [s]; ``stability_number`` ω_max Δt [-].
    """

    model: ContactModel
    a: float
    m: float
    I: float
    k_n: float
    gamma_n: float
    k_t: float
    t_c: float
    e: float
    omega_max: float
    dt: float
    dt_critical: float
    stability_number: float


def plane_contact(*, radius: float = 5e-3, density: float = 2500.0, restitution: float = 0.5,
                  contact_time: float = 5e-3, mu_s: float = 0.5, mu_d: float | None = None,
                  mu_r: float | None = None, mu_o: float | None = None, dt: float | None = None,
                  allow_unstable: bool = False) -> PlaneContact:
    """The contact model of the scene: linear normal law from (e, t_c) with m* = m (a wall),
    friction k_t = (2/7)k_n, γ_t = sqrt(2/7) γ_n (the normal damping ratio), μ_s, μ_d; rolling
    (μ_r) and torsion (μ_o) resistance when given, with k = (2/7)k_n and no viscosity.

    ``radius`` [m], ``density`` [kg/m³], ``restitution`` e ∈ (0, 1], ``contact_time`` t_c [s],
    friction coefficients [-], ``dt`` [s] (default t_c/50). Raises
    :class:`~dem_edu.errors.UnstableTimeStepError` for Δt > 2/ω_max unless ``allow_unstable``.
    """
    a = require_positive("radius", radius)
    rho = require_positive("density", density)
    m = 4.0 / 3.0 * math.pi * a**3 * rho
    inertia = 0.4 * m * a**2
    p = linear_from_restitution(restitution, contact_time, m)
    k_t = 2.0 / 7.0 * p.k
    friction = TangentialFriction(k=k_t, gamma=math.sqrt(2.0 / 7.0) * p.gamma, mu_s=mu_s,
                                  mu_d=mu_d)
    rolling = None if mu_r is None else RollingResistance(k=k_t, mu_s=mu_r)
    torsion = None if mu_o is None else TorsionResistance(k=k_t, mu_s=mu_o)
    k_r = 0.0 if rolling is None else rolling.k
    k_o = 0.0 if torsion is None else torsion.k
    omega_max = math.sqrt(max(p.k / m, k_t / m + (k_t + k_r) * a**2 / inertia,
                              k_o * a**2 / inertia))
    dt = p.t_c / 50.0 if dt is None else require_positive("dt", dt)
    limit = STABILITY_LIMITS[_METHOD]
    if omega_max * dt > limit and not allow_unstable:
        raise UnstableTimeStepError("omega_max*dt", omega_max * dt, limit, limit / omega_max,
                                    _METHOD)
    model = ContactModel(p.law, tangential=friction, rolling=rolling, torsion=torsion)
    return PlaneContact(model=model, a=a, m=m, I=inertia, k_n=p.k, gamma_n=p.gamma, k_t=k_t,
                        t_c=p.t_c, e=p.e, omega_max=omega_max, dt=dt,
                        dt_critical=limit / omega_max, stability_number=omega_max * dt)


@dataclass(frozen=True)
class PlaneRun:
    """A sphere's motion on the plane (incline frame), n_frames = n_steps + 1 samples.

    ``t`` (n,) [s]; ``x`` (n, 3) centre [m]; ``v`` (n, 3) velocity [m/s]; ``omega`` (n, 3)
    angular velocity [rad/s]; ``f_n`` (n,) normal force [N]; ``f_t`` (n, 3) tangential force on
    the sphere [N]; ``load`` (n,) the Coulomb load [N]; ``slip`` (n, 3) velocity of the
    sphere's contact point relative to the plane [m/s] (0 when rolling without slipping);
    ``contact`` the :class:`PlaneContact` (Δt, stability number).
    """

    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    omega: np.ndarray
    f_n: np.ndarray
    f_t: np.ndarray
    load: np.ndarray
    slip: np.ndarray
    contact: PlaneContact


def _run(pc: PlaneContact, *, gravity: np.ndarray, v0, omega0, springs: dict, duration: float,
         rotation_locked: bool) -> PlaneRun:
    """Step the sphere with velocity Verlet: the state (2, 3) holds the centre and the
    integrated rotation vector; forces (and the contact history) once per step."""
    a, m, model = pc.a, pc.m, pc.model
    delta0 = -float(gravity[2]) * m / pc.k_n
    x0 = np.array([[0.0, 0.0, a - delta0], [0.0, 0.0, 0.0]])
    v_init = np.array([np.asarray(v0, dtype=float), np.asarray(omega0, dtype=float)])
    state0 = model.initial_state(1)
    parts = tuple(np.asarray(springs[name], dtype=float).reshape(1, 3) if name in springs
                  else h for name, h in zip(model.part_names, state0.parts, strict=True))
    memory = {"state": ContactState(normal=state0.normal, parts=parts)}
    rec = {"f_n": [], "f_t": [], "load": [], "slip": []}
    spin = 0.0 if rotation_locked else 1.0 / pc.I

    def accel(x, v, t):
        # forces at the initial state advance no spring (dt = 0); each step commits its trial
        kin = wall_kinematics(x[0:1], v[0:1], v[1:2], a, m, _ORIGIN, _NORMAL)
        out = model.forces(kin, memory["state"], pc.dt if rec["f_n"] else 0.0)
        memory["state"] = out.state
        rec["f_n"].append(out.f_n[0])
        rec["f_t"].append(out.f_t[0])
        rec["load"].append(out.load[0])
        rec["slip"].append(kin.v_t[0])
        return np.array([out.force_i[0] / m + gravity, out.torque_i[0] * spin])

    n_steps = max(1, int(round(require_positive("duration", duration) / pc.dt)))
    traj = integrate(accel, x0, v_init, pc.dt, n_steps, _METHOD)
    return PlaneRun(t=traj.t, x=traj.x[:, 0], v=traj.v[:, 0], omega=traj.v[:, 1],
                    f_n=np.array(rec["f_n"]), f_t=np.array(rec["f_t"]),
                    load=np.array(rec["load"]), slip=np.array(rec["slip"]), contact=pc)


def _slope(t: np.ndarray, y: np.ndarray) -> float:
    """Least-squares slope dy/dt [units of y / s]."""
    return float(np.polyfit(t, y, 1)[0])


# --------------------------------------------------------------------------------------------
# The incline: block and free sphere
# --------------------------------------------------------------------------------------------

def incline_theory(theta_deg, *, mu_s: float = 0.5, mu_d: float | None = None,
                   g: float = 9.81, rotation_locked: bool) -> np.ndarray:
    r"""Down-slope acceleration [m/s²] of a body released at rest on an incline (module
    docstring): block 0 for tanθ <= μ_s else g(sinθ - μ_d cosθ); free sphere (5/7)g sinθ for
    tanθ <= (7/2)μ_s else g(sinθ - μ_d cosθ). ``theta_deg`` [deg], scalar or array."""
    mu_d = mu_s if mu_d is None else mu_d
    th = np.radians(np.asarray(theta_deg, dtype=float))
    slide = g * (np.sin(th) - mu_d * np.cos(th))
    if rotation_locked:
        return np.where(np.tan(th) <= mu_s, 0.0, slide)
    return np.where(np.tan(th) <= 3.5 * mu_s, 5.0 / 7.0 * g * np.sin(th), slide)


@dataclass(frozen=True)
class InclineResult:
    """One release on the incline.

    ``theta`` [deg]; ``rotation_locked``; ``acceleration`` measured down-slope [m/s²] (a
    least-squares slope of v_x over the second half of the run, where v_x > 2u* if there are
    at least 10 such samples); ``resticking_speed`` u* = (μ_s - μ_d) mg cosθ/(k_t Δt) [m/s],
    below which a sliding contact re-sticks every few steps and its mean friction lies
    between μ_d and μ_s (:mod:`~dem_edu.contact.tangential`); ``theory`` the
    :func:`incline_theory` value [m/s²]; ``regime`` measured: "stick" / "slide" (block) or
    "roll" / "slip" (sphere), from the contact point's slip velocity at the end;
    ``rolling_ratio`` v_x/(ω_y a) at the end (1 when rolling on a rigid sphere; NaN for the
    block); ``slip_velocity`` [m/s] contact-point speed at the end; ``run`` the
    :class:`PlaneRun`.
    """

    theta: float
    rotation_locked: bool
    acceleration: float
    theory: float
    regime: str
    rolling_ratio: float
    slip_velocity: float
    resticking_speed: float
    run: PlaneRun


def incline(theta_deg: float, *, rotation_locked: bool, mu_s: float = 0.5,
            mu_d: float | None = None, duration: float = 0.1, preload: bool = True,
            g: float = 9.81, **contact) -> InclineResult:
    """Release a sphere (``rotation_locked=True``: a block) at rest on an incline at
    ``theta_deg`` [deg] and measure its acceleration [m/s²] against :func:`incline_theory`.

    ``mu_s``, ``mu_d`` [-]; ``duration`` [s]; ``preload`` start the friction spring at the
    force the theory needs (mg sinθ for the block, (2/7)mg sinθ for the sphere; module
    docstring); ``g`` [m/s²]; ``contact`` keywords of :func:`plane_contact` (radius, density,
    restitution, contact_time, dt, allow_unstable).
    """
    theta = require_range("theta_deg", theta_deg, 0.0, 90.0, high_open=True)
    g = require_positive("g", g)
    pc = plane_contact(mu_s=mu_s, mu_d=mu_d, **contact)
    th = math.radians(theta)
    gravity = g * np.array([math.sin(th), 0.0, -math.cos(th)])
    share = 1.0 if rotation_locked else 2.0 / 7.0
    xi0 = np.array([share * pc.m * g * math.sin(th) / pc.k_t, 0.0, 0.0])
    springs = {"tangential": xi0} if preload else {}
    run = _run(pc, gravity=gravity, v0=np.zeros(3), omega0=np.zeros(3), springs=springs,
               duration=duration, rotation_locked=rotation_locked)
    fr = pc.model.tangential
    u_star = (fr.mu_s - fr.mu_d) * pc.m * g * math.cos(th) / (pc.k_t * pc.dt)
    window = (run.t >= 0.5 * run.t[-1]) & (run.v[:, 0] > 2.0 * u_star)
    if np.count_nonzero(window) < 10:
        window = run.t >= 0.5 * run.t[-1]
    acc = _slope(run.t[window], run.v[window, 0])
    slip = float(np.linalg.norm(run.slip[-1]))
    speed = float(np.linalg.norm(run.v[-1]))
    slipping = slip > 1e-3 * max(speed, 1e-12) and slip > 1e-9
    if rotation_locked:
        regime, ratio = ("slide" if slipping else "stick"), math.nan
    else:
        regime = "slip" if slipping else "roll"
        w = float(run.omega[-1, 1])
        ratio = float(run.v[-1, 0]) / (w * pc.a) if w != 0.0 else math.nan
    theory = float(incline_theory(theta, mu_s=fr.mu_s, mu_d=fr.mu_d, g=g,
                                  rotation_locked=rotation_locked))
    return InclineResult(theta=theta, rotation_locked=rotation_locked, acceleration=acc,
                         theory=theory, regime=regime, rolling_ratio=ratio,
                         slip_velocity=slip, resticking_speed=u_star, run=run)


@dataclass(frozen=True)
class InclineSweep:
    """Measured and theoretical accelerations against the incline angle (friction figure).

    ``theta`` (k,) [deg] the released angles; ``block``, ``sphere`` (k,) measured
    accelerations [m/s²]; ``theta_fine`` (p,) [deg]; ``block_theory``, ``sphere_theory``
    (p,) [m/s²]; ``friction_angle`` atan μ_s [deg]; ``rolling_limit`` atan((7/2)μ_s) [deg];
    ``mu_s``, ``mu_d`` [-]; ``g`` [m/s²].
    """

    theta: np.ndarray
    block: np.ndarray
    sphere: np.ndarray
    theta_fine: np.ndarray
    block_theory: np.ndarray
    sphere_theory: np.ndarray
    friction_angle: float
    rolling_limit: float
    mu_s: float
    mu_d: float
    g: float


def incline_sweep(theta_deg, *, mu_s: float = 0.3, mu_d: float | None = 0.25,
                  duration: float = 0.1, g: float = 9.81, **contact) -> InclineSweep:
    """Release a block and a free sphere at each angle of ``theta_deg`` [deg] (1-D) and
    collect the measured accelerations with the theory curves (:func:`incline`)."""
    thetas = np.asarray(theta_deg, dtype=float).reshape(-1)
    mu_d = mu_s if mu_d is None else mu_d
    block = np.array([incline(t, rotation_locked=True, mu_s=mu_s, mu_d=mu_d,
                              duration=duration, g=g, **contact).acceleration for t in thetas])
    sphere = np.array([incline(t, rotation_locked=False, mu_s=mu_s, mu_d=mu_d,
                               duration=duration, g=g, **contact).acceleration for t in thetas])
    fine = np.linspace(0.0, max(float(thetas.max()), 1.0), 721)
    return InclineSweep(
        theta=thetas, block=block, sphere=sphere, theta_fine=fine,
        block_theory=incline_theory(fine, mu_s=mu_s, mu_d=mu_d, g=g, rotation_locked=True),
        sphere_theory=incline_theory(fine, mu_s=mu_s, mu_d=mu_d, g=g, rotation_locked=False),
        friction_angle=math.degrees(math.atan(mu_s)),
        rolling_limit=math.degrees(math.atan(3.5 * mu_s)), mu_s=mu_s, mu_d=mu_d, g=g)


# --------------------------------------------------------------------------------------------
# Rolling and torsion resistance on a flat plane
# --------------------------------------------------------------------------------------------

def _first_crossing(t: np.ndarray, y: np.ndarray) -> float:
    """The first time y falls to 0 (linear interpolation) [s]; NaN if it never does."""
    below = np.flatnonzero(y <= 0.0)
    if below.size == 0 or below[0] == 0:
        return math.nan
    k = int(below[0])
    return float(t[k - 1] + (t[k] - t[k - 1]) * y[k - 1] / (y[k - 1] - y[k]))


@dataclass(frozen=True)
class RollingStop:
    """A sphere rolling on a flat plane, stopped by rolling resistance.

    ``v0`` [m/s]; ``mu_r`` [-]; ``stop_time`` [s] first time v_x = 0; ``stop_distance`` [m]
    distance rolled by then; ``deceleration`` [m/s²] measured (least squares over 20-80 %
    of the stop, after the springs' ramp); the theory ``theory_time`` v0/((5/7)μ_r g),
    ``theory_distance`` v0²/((10/7)μ_r g), ``theory_deceleration`` (5/7)μ_r g; ``run`` the
    :class:`PlaneRun`.
    """

    v0: float
    mu_r: float
    stop_time: float
    stop_distance: float
    deceleration: float
    theory_time: float
    theory_distance: float
    theory_deceleration: float
    run: PlaneRun


def rolling_resistance_stop(v0: float = 0.1, *, mu_r: float = 0.05, mu_s: float = 0.5,
                            duration: float | None = None, g: float = 9.81,
                            **contact) -> RollingStop:
    """Launch a sphere rolling without slipping (v_x = v0 [m/s], ω_y = v0/a') on a flat plane
    with rolling resistance ``mu_r`` [-] and friction ``mu_s`` [-]; measure where and when it
    stops against the constant-torque theory (module docstring). ``duration`` [s] default
    1.2× the theoretical stop time; ``contact`` keywords of :func:`plane_contact`."""
    v0 = require_positive("v0", v0)
    mu_r = require_positive("mu_r", mu_r)
    g = require_positive("g", g)
    pc = plane_contact(mu_s=mu_s, mu_r=mu_r, **contact)
    decel = 5.0 / 7.0 * mu_r * g
    t_stop = v0 / decel
    duration = 1.2 * t_stop if duration is None else duration
    a_contact = pc.a - 0.5 * pc.m * g / pc.k_n
    run = _run(pc, gravity=np.array([0.0, 0.0, -g]), v0=[v0, 0.0, 0.0],
               omega0=[0.0, v0 / a_contact, 0.0], springs={}, duration=duration,
               rotation_locked=False)
    t_meas = _first_crossing(run.t, run.v[:, 0])
    if math.isnan(t_meas):
        distance = decel_meas = math.nan
    else:
        distance = float(np.interp(t_meas, run.t, run.x[:, 0]))
        window = (run.t >= 0.2 * t_meas) & (run.t <= 0.8 * t_meas)
        decel_meas = -_slope(run.t[window], run.v[window, 0])
    return RollingStop(v0=v0, mu_r=mu_r, stop_time=t_meas, stop_distance=distance,
                       deceleration=decel_meas, theory_time=t_stop,
                       theory_distance=v0**2 / (2.0 * decel), theory_deceleration=decel,
                       run=run)


@dataclass(frozen=True)
class SpinDown:
    """A sphere spinning about the plane's normal, stopped by torsion resistance.

    ``omega0`` [rad/s]; ``mu_o`` [-]; ``stop_time`` [s] first time ω_z = 0;
    ``angular_deceleration`` [rad/s²] measured (least squares over 20-80 % of the stop);
    ``theory_time`` ω0 a/((5/2)μ_o g), ``theory_deceleration`` (5/2)μ_o g/a; ``run``.
    """

    omega0: float
    mu_o: float
    stop_time: float
    angular_deceleration: float
    theory_time: float
    theory_deceleration: float
    run: PlaneRun


def torsion_spin_down(omega0: float = 20.0, *, mu_o: float = 0.05, mu_s: float = 0.5,
                      duration: float | None = None, g: float = 9.81, **contact) -> SpinDown:
    """Spin a sphere at ``omega0`` [rad/s] about the normal on a flat plane with torsion
    resistance ``mu_o`` [-]; measure the spin-down against T = μ_o mg a (module docstring).
    ``duration`` [s] default 1.2× the theoretical stop time."""
    omega0 = require_positive("omega0", omega0)
    mu_o = require_positive("mu_o", mu_o)
    g = require_positive("g", g)
    pc = plane_contact(mu_s=mu_s, mu_o=mu_o, **contact)
    decel = 2.5 * mu_o * g / pc.a
    t_stop = omega0 / decel
    duration = 1.2 * t_stop if duration is None else duration
    run = _run(pc, gravity=np.array([0.0, 0.0, -g]), v0=np.zeros(3), omega0=[0.0, 0.0, omega0],
               springs={}, duration=duration, rotation_locked=False)
    t_meas = _first_crossing(run.t, run.omega[:, 2])
    if math.isnan(t_meas):
        decel_meas = math.nan
    else:
        window = (run.t >= 0.2 * t_meas) & (run.t <= 0.8 * t_meas)
        decel_meas = -_slope(run.t[window], run.omega[window, 2])
    return SpinDown(omega0=omega0, mu_o=mu_o, stop_time=t_meas,
                    angular_deceleration=decel_meas, theory_time=t_stop,
                    theory_deceleration=decel, run=run)


# --------------------------------------------------------------------------------------------
# Stick-slip in time: one contact pulled at a constant slip velocity
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class StickSlip:
    """The force history of one spring-slider pulled at a constant slip velocity.

    ``t`` (n,) [s] the times t_k = kΔt, k = 1..n_steps, after each step; ``f_t`` (n,) the
    force magnitude |f_t| after step k [N]; ``sliding`` (n,) bool, the slider slipped in step
    k; ``static_limit`` μ_s F [N]; ``dynamic_limit`` μ_d F [N]; ``resticking_speed``
    u* = (μ_s - μ_d)F/(k_t Δt) [m/s], below which a sliding contact re-sticks (0 for
    μ_d = μ_s);
    ``mean_friction`` the mean of |f_t|/F over the second half of the run [-]; the inputs
    ``v`` [m/s], ``load`` F [N], ``k_t`` [N/m], ``gamma_t`` [N s/m], ``mu_s``, ``mu_d`` [-],
    ``dt`` [s].
    """

    t: np.ndarray
    f_t: np.ndarray
    sliding: np.ndarray
    static_limit: float
    dynamic_limit: float
    resticking_speed: float
    mean_friction: float
    v: float
    load: float
    k_t: float
    gamma_t: float
    mu_s: float
    mu_d: float
    dt: float


def stick_slip(v: float, load: float, k_t: float, mu_s: float, mu_d: float | None, dt: float,
               n_steps: int, *, gamma_t: float = 0.0) -> StickSlip:
    r"""Per step :math:`\xi \leftarrow \xi + u\Delta t`, :math:`f_0 = -k_t\xi - \gamma_t u`;
    stick if :math:`|f_0| \le \mu_s F`, else :math:`|f| = \mu_d F` and the spring is reset
    (seed, "Sliding/stick-slip model"; :func:`~dem_edu.contact.tangential.spring_slider`,
    stepped ``n_steps`` times at a fixed load).

    One contact (normal +z) starts with a relaxed spring (ξ = 0) and is sheared at the constant
    slip velocity u = (``v``, 0, 0) [m/s], v > 0, under the constant normal load ``load``
    F [N] > 0, with the slider :class:`~dem_edu.contact.tangential.TangentialFriction`
    (``k_t`` [N/m] > 0, ``gamma_t`` [N s/m] >= 0, ``mu_s`` >= ``mu_d`` >= 0 [-]; ``mu_d`` None:
    μ_s); ``dt`` Δt [s] > 0. With γ_t = 0, while it sticks the force grows by k_t vΔt per
    step; a slip drops it to μ_d F. Below u* = (μ_s - μ_d)F/(k_tΔt) the next step sticks again
    and the force saws between μ_d F and μ_s F; above it the contact slides at μ_d F.

    Returns a :class:`StickSlip` (arrays of shape (n_steps,)). The loop is over time steps.

    >>> r = stick_slip(0.01, 1.0, 2.0e3, 0.5, 0.4, 1.0e-3, 30)
    >>> float(r.f_t[0]), int(r.sliding.sum()) > 0, bool(r.f_t.max() <= 0.5)
    (0.02, True, True)
    """
    v = require_positive("v", v)
    load = require_positive("load", load)
    dt = require_positive("dt", dt)
    n_steps = require_int("n_steps", n_steps, minimum=1)
    law = TangentialFriction(k=require_positive("k_t", k_t), gamma=gamma_t, mu_s=mu_s,
                             mu_d=mu_d)
    xi = np.zeros((1, 3))
    u = np.array([[v, 0.0, 0.0]])
    n = _NORMAL.reshape(1, 3)
    F = np.array([load])
    f_t = np.empty(n_steps)
    sliding = np.empty(n_steps, dtype=bool)
    for k in range(n_steps):
        step = spring_slider(law, xi, u, F, dt, n=n)
        xi = step.xi
        f_t[k] = float(np.linalg.norm(step.f[0]))
        sliding[k] = bool(step.sliding[0])
    half = f_t[n_steps // 2:]
    return StickSlip(t=dt * np.arange(1, n_steps + 1), f_t=f_t, sliding=sliding,
                     static_limit=law.mu_s * load, dynamic_limit=law.mu_d * load,
                     resticking_speed=(law.mu_s - law.mu_d) * load / (law.k * dt),
                     mean_friction=float(np.mean(half)) / load, v=v, load=load, k_t=law.k,
                     gamma_t=law.gamma, mu_s=law.mu_s, mu_d=law.mu_d, dt=dt)


# --------------------------------------------------------------------------------------------
# The sign of the tangential dashpot: the seed's "+γ_t v_t" against the package's "-γ_t v_t"
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class DashpotSign:
    """A block held on a plane by one tangential spring-dashpot-slider, kicked along x.

    ``t`` (n+1,) [s]; ``x``, ``v`` (n+1,) the block's displacement [m] and velocity [m/s];
    ``f_t`` (n+1,) the tangential force on the block along x [N]; ``energy`` (n+1,)
    mv²/2 + k_t|ξ|²/2 [J]; ``sliding`` (n+1,) bool, the slider slipped at that state;
    ``sign`` ``"package"`` (f_0 = -k_tξ - γ_t v_t) or ``"seed"`` (f_0 = -k_tξ + γ_t v_t, as
    printed); ``rate`` the theory's energy rate while it sticks, ∓γ_t/m [1/s]
    (E ∝ exp(rate·t) at whole periods); ``rate_stepped`` = rate - k_tΔt/(2m), the same for
    the stepped contact: velocity Verlet stretches the spring by the predicted velocity
    v_n + a_nΔt, which leads the displacement by about Δt/2 and acts as an extra dashpot
    k_tΔt/2 (first order in Δt); ``first_slip`` the time of the first slip [s] (nan:
    none); ``mass`` [kg], ``k_t`` [N/m], ``gamma_t`` [N s/m], ``load`` [N], ``mu_s``,
    ``mu_d`` [-], ``dt`` [s].
    """

    t: np.ndarray
    x: np.ndarray
    v: np.ndarray
    f_t: np.ndarray
    energy: np.ndarray
    sliding: np.ndarray
    sign: str
    rate: float
    rate_stepped: float
    first_slip: float
    mass: float
    k_t: float
    gamma_t: float
    load: float
    mu_s: float
    mu_d: float
    dt: float


def dashpot_sign(sign: str = "package", *, mass: float = 1.0e-3, k_t: float = 2.0e3,
                 gamma_t: float = 0.28, v0: float = 0.01, load: float = 0.1,
                 mu_s: float = 0.5, mu_d: float | None = 0.4, dt: float = 1.5e-5,
                 n_steps: int = 1200) -> DashpotSign:
    r"""Kick a block of ``mass`` m [kg] held by a sticking tangential contact (spring ``k_t``
    [N/m], dashpot ``gamma_t`` [N s/m], Coulomb slider ``mu_s`` >= ``mu_d`` at the fixed normal
    ``load`` F [N]) with ``v0`` [m/s] along the plane and step it ``n_steps`` of ``dt`` [s]
    with velocity Verlet (forces and the spring once per step, as the engine does).

    ``sign="package"``: the slider of :func:`~dem_edu.contact.tangential.spring_slider`,
    :math:`f_0 = -k_t\xi - \gamma_t v_t`. ``sign="seed"``: the seed's printed
    :math:`f_0 = -k_t\xi + \gamma_t v_t`, the same slider with the dashpot acting on
    :math:`-v_t`. While the contact sticks, :math:`m\ddot x = -k_t x \mp \gamma_t\dot x`, so
    :math:`dE/dt = \mp\gamma_t\dot x^2` and, at whole periods of the damped oscillation,
    :math:`E(t) = E(0)\,e^{\mp\gamma_t t/m}` (``rate``): the package's dashpot takes energy
    out, the seed's feeds it in, until the spring force passes μ_s F and the contact slips;
    sliding, the seed's friction points along f_0 ≈ +γ_t v_t, along the motion, and pushes the
    block on. Returns :class:`DashpotSign` (arrays (n_steps+1,)). Loop over time steps only.
    """
    if sign not in ("package", "seed"):
        raise ValueError(f"sign = {sign!r} is not allowed: it must be 'package' or 'seed'")
    mass = require_positive("mass", mass)
    dt = require_positive("dt", dt)
    n_steps = require_int("n_steps", n_steps, minimum=1)
    law = TangentialFriction(k=require_positive("k_t", k_t), gamma=gamma_t, mu_s=mu_s,
                             mu_d=mu_d)
    F = np.array([require_positive("load", load)])
    n = _NORMAL.reshape(1, 3)
    damp = -1.0 if sign == "seed" else 1.0
    memory = {"xi": np.zeros((1, 3)), "started": False}
    rec = {"f": [], "xi": [], "sliding": []}

    def accel(x, v, t):
        u = v.reshape(1, 3)
        step = _slide(law, law.k, memory["xi"], u, F, dt if memory["started"] else 0.0, n,
                      "tangent", u_damp=damp * u)
        memory["xi"], memory["started"] = step.xi, True
        rec["f"].append(float(step.f[0, 0]))
        rec["xi"].append(float(np.linalg.norm(step.xi[0])))
        rec["sliding"].append(bool(step.sliding[0]))
        return step.f[0] / mass

    traj = integrate(accel, np.zeros(3), np.array([require_positive("v0", v0), 0.0, 0.0]), dt,
                     n_steps, _METHOD)
    f_t, xi = np.array(rec["f"]), np.array(rec["xi"])
    sliding = np.array(rec["sliding"])
    vx = traj.v[:, 0]
    slips = np.flatnonzero(sliding)
    return DashpotSign(t=traj.t, x=traj.x[:, 0], v=vx, f_t=f_t,
                       energy=0.5 * mass * vx**2 + 0.5 * law.k * xi**2, sliding=sliding,
                       sign=sign, rate=-damp * float(law.gamma) / mass,
                       rate_stepped=-(damp * float(law.gamma) + 0.5 * float(law.k) * dt) / mass,
                       first_slip=float(traj.t[slips[0]]) if slips.size else math.nan,
                       mass=mass, k_t=float(law.k), gamma_t=float(law.gamma), load=float(load),
                       mu_s=float(law.mu_s), mu_d=float(law.mu_d), dt=dt)
