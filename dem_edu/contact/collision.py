r"""One collision of two spheres, or of a sphere and a rigid flat wall, stepped by the package's
integrators (seed, "General Principles"; Part II's two-particle experiments).

Set-up (SI units throughout)
----------------------------
The scene lies in the x-z plane; the contact normal is +z. Sphere i (the incoming sphere)
starts above the target with its lowest point a ``gap`` [m] (default 0: just touching, δ = 0)
above it and velocity :math:`v_i = s(\sin\theta, 0, -\cos\theta)`, with ``speed`` s [m/s] and
``angle`` θ [deg] measured **from the normal**. Against a second sphere j, j moves toward i at
the same speed, :math:`v_j = -v_i` (relative speed 2s); against the wall (the plane z = 0,
at rest) only i moves. ``spin`` [rad/s] is i's initial angular velocity about +y, the axis
normal to the plane of incidence; **spin > 0 is the sense in which i rolls forward along +x**
on the target below it (its contact point then moves at :math:`v_x - a\omega_y`).

The state integrated is x = (r_i, r_j, φ_i, φ_j) with velocities (v_i, v_j, ω_i, ω_j), each a
3-vector (the wall case drops j); φ is the integral of ω (spheres need no orientation). The
acceleration function assembles the :class:`~dem_edu.contact.model.ContactModel`'s force
(+F on i, -F on j) and torques (τ/I with I = 2ma²/5) and commits the contact's history: it is
the integrator's a(x, v, t), so :func:`dem_edu.integrate.integrate` calls it exactly once per
step for the methods in ``FORCES_ONCE_PER_STEP`` (plus once at the initial state, where δ <= 0
and nothing happens). A model with history (Luding's δ_max, a tangential spring, a liquid
bridge) is therefore refused with RK4 or forward Euler; a history-free model may use any
method (RK4's forces are then re-evaluated once per stored frame for the record).

Measured quantities
-------------------
* ``restitution`` e = -(v_i - v_j)_z after / before: the normal restitution of the relative
  velocity (after = the last frame, in free flight).
* ``tangential_restitution`` = v_{i,x} after / before: of the incoming sphere's centre
  (``nan`` for a head-on impact).
* ``rebound_angular_velocity`` ω_{i,y} after [rad/s].
* ``contact_time`` the duration of δ > 0 [s]. The end of the contact lies between two steps;
  it is found as the root of the cubic Hermite interpolant of δ through the two frames with
  their slopes δ̇ (fourth-order accurate, so the measurement does not add a Δt-sized error
  of its own; linear interpolation would add O(Δt²), the last frame alone O(Δt)).
* ``max_overlap`` max δ [m], ``max_force`` max f_n [N] over the frames.

Time step and resolution
------------------------
The driver asks the model (:meth:`~dem_edu.contact.model.ContactModel.time_step`): each mode
(normal, with a cohesion part's stiffness in parallel; the tangential sliding mode,
1/m_eff = 1/m* + a_i²/I_i + a_j²/I_j = 3.5/m* for spheres; rolling and torsion) reports its
frequency and damping ratio, and the critical Δt is the smallest
``damped_stability_limit(method, ζ)/ω`` (:func:`dem_edu.integrate.damped_stability_limit`:
the limit of the integrator's own step function on x'' = -ω²x - 2ζωẋ, below the undamped
2/ω). Beyond it :func:`collide` raises :class:`~dem_edu.errors.UnstableTimeStepError` naming
Δt/Δt_crit unless ``allow_unstable=True``; ``growth_per_step`` is the largest spectral radius
over the modes at this Δt, damping included. Hertz's slope (and Mindlin's) is taken at the
largest overlap of an elastic impact at the approach speed. The default Δt is the normal law's
recommendation (t_c/50; 0.2 of the Rayleigh time for Hertz when Young's modulus and Poisson's
ratio are given), shortened in proportion when another mode is the limiting one.

Resolution is a separate limit: with few steps per contact the measured e is wrong even where
the scheme is stable. ``steps_per_contact`` = t_c/Δt (the law's duration estimate) is reported,
and below :data:`~dem_edu.contact.parameters.MIN_STEPS_PER_CONTACT` the run is refused unless
``allow_coarse=True`` (``allow_unstable=True`` implies it: a step beyond the stability limit is
coarser still). The accuracy it buys is measured in :mod:`dem_edu.contact.accuracy`.

History is committed once per step: the model's forces return a trial state, the driver keeps
it after each step's evaluation, and the evaluation at the initial state uses Δt = 0 (no
spring advances before the first step).

Accuracy: :mod:`dem_edu.contact.accuracy` measures e and t_c against the closed forms over
Δt/t_c (and compares Hertz impacts with Hertz theory); :mod:`dem_edu.contact.oblique` compares
oblique impacts with rigid-body impulse theory.

>>> from dem_edu.contact.normal import LinearNormal
>>> res = collide(ContactModel(LinearNormal(k=1.0e3)), target="wall", radius=1e-3,
...               density=2500.0, speed=0.1)
>>> round(res.restitution, 3), res.method, res.dt_ratio < 1
(1.0, 'velocity_verlet', True)
"""

from __future__ import annotations

import math
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np

from dem_edu import budget as _budget
from dem_edu.contact.model import ContactModel, ContactState, kinematics, wall_kinematics
from dem_edu.contact.normal import CLIP_CHOICES, LudingNormal
from dem_edu.contact.parameters import (
    MIN_STEPS_PER_CONTACT,
    check_restitution,
    effective_shear_modulus,
    hertz_from_restitution,
    hertz_impact,
    linear_from_restitution,
    linear_from_stiffness,
    pair_properties,
    rayleigh_time_step,
)
from dem_edu.contact.tangential import MindlinFriction, TangentialFriction
from dem_edu.errors import (
    BudgetExceeded,
    SimulationDiverged,
    UnstableTimeStepError,
    require_choice,
    require_finite,
    require_positive,
    require_range,
)
from dem_edu.integrate import FORCES_ONCE_PER_STEP, METHODS, spectral_radius
from dem_edu.integrate import integrate as _integrate

__all__ = [
    "CollisionResult",
    "OverlapScaleError",
    "check_speed",
    "collide",
    "collision_model",
    "stored_energy",
    "MODELS",
    "TANGENTIAL_MODELS",
    "USED_BY",
]

#: Normal laws :func:`collision_model` builds.
MODELS = ("linear", "hertz", "plastic")

#: Tangential springs :func:`collision_model` builds: linear k_t (default for linear and
#: plastic) or Mindlin's k_t = 8G*a (default for hertz).
TANGENTIAL_MODELS = ("linear", "mindlin")

#: The normal laws that use each material keyword of :func:`collision_model`, and why the others
#: do not: a keyword given with another model would be ignored, so it is refused (the
#: ``collide`` command refuses its flags from the same table).
USED_BY: dict[str, tuple[tuple[str, ...], str]] = {
    "restitution": (("linear", "hertz"), "Luding's law has no dashpot: its restitution "
                                         "follows from k1 and kp"),
    "clip": (("linear", "hertz"), "Luding's law has no dashpot whose pull could be clipped"),
    "stiffness": (("linear",), "only the linear spring takes a stiffness"),
    "contact_time": (("linear",), "only the linear spring is set by its contact time"),
    "youngs": (("hertz",), "only the Hertz law takes a Young's modulus"),
    "poisson": (("hertz",), "only the Hertz law takes a Poisson's ratio"),
    "k1": (("plastic",), "it is a stiffness of Luding's law"),
    "kp": (("plastic",), "it is a stiffness of Luding's law"),
    "kc": (("plastic",), "it is the adhesion stiffness of Luding's law"),
    "phi_f": (("plastic",), "it is the flow limit of Luding's law"),
}

_AXIS = 1      # the spin axis (y), normal to the plane of incidence x-z
_N = 2         # the contact normal (z)

#: Cost of one step of :func:`collide` for the budget (:mod:`dem_edu.budget`), integration,
#: contact history and the frames' record together. Measured on the development machine (2
#: shared cores) with a 2 mm gap and a 30° incidence, sphere and wall targets, velocity Verlet,
#: leapfrog and (history-free) RK4, for linear, linear with friction, Hertz-Mindlin and
#: Luding's law with friction (678 to 12971 steps): at most 231 µs per step (Luding with
#: friction) and, by ``tracemalloc``, at most 2.2 KiB per step; the constants are about twice
#: those.
_SECONDS_PER_STEP = 5e-4
_BYTES_PER_STEP = 4096

#: A measured restitution may exceed 1 by the resolution error of a stable scheme: an elastic
#: contact (e = 1, linear and Hertz, velocity Verlet, leapfrog, semi-implicit Euler, RK4, eight
#: phases of the step grid) measures at most 1.004 at 10 steps per contact and 1.04 at 3.
#: Beyond 1 + this the run created energy (forward Euler does: 1.10 at 50 steps per contact),
#: and the result is refused unless ``allow_unstable``.
_RESTITUTION_SLACK = 0.05

#: The largest overlap must exceed this many units of round-off of the centre positions
#: (eps * z, z the distance of the centres), so that the overlap, and the force, carry at least
#: six significant digits.
_ROUNDOFF_UNITS = 1e6

#: Speeds are below the speed of light [m/s] (also keeps v² and the kinetic energy finite).
_SPEED_MAX = 299_792_458.0


@dataclass(frozen=True)
class CollisionResult:
    """One collision, frame by frame (n_frames = n_steps + 1) and its measured numbers.

    Frames: ``t`` (n,) [s]; ``delta`` (n,) overlap [m]; ``f_n`` (n,) normal force on i [N]
    (> 0 repulsive); ``f_t`` (n,) |tangential force| [N]; ``load`` (n,) the Coulomb load
    max(f_n^law + k_c δ, 0) [N]; ``r_i``, ``r_j`` (n, 3) centres [m] (the wall's r_j
    is its point at the origin); ``force_i``, ``force_j`` (n, 3) the forces on i and j [N]
    (from the integrator's accelerations; ``force_j`` is zero for a wall); ``v_i``, ``v_j``,
    ``omega_i``, ``omega_j`` (n, 3) [m/s], [rad/s] (j zero for a wall); ``energy`` (n,) kinetic
    + rotational + stored in the springs [J] (:func:`stored_energy`).

    Measured: ``restitution``, ``tangential_restitution`` (``nan`` head-on),
    ``rebound_angular_velocity`` [rad/s], ``contact_time`` [s] (``nan`` if not ended),
    ``max_overlap`` [m], ``max_force`` [N]; ``ended`` whether the contact was over at the last
    frame (δ <= 0 and no part, e.g. a liquid bridge, still active). Run: ``dt`` [s],
    ``dt_critical`` [s] (0: the method is unstable at every Δt),
    ``dt_ratio`` = Δt/Δt_crit (inf then), ``omega_max`` [rad/s] and ``zeta`` [-] of the
    limiting mode ``mode``, ``growth_per_step`` the largest spectral radius of the method over
    the contact's modes at this Δt (damping included), ``dt_critical_undamped`` [s],
    ``steps_per_contact`` t_c/Δt with the law's duration estimate, ``method``, ``n_steps``,
    ``n_evals`` (force
    evaluations), ``masses`` (m_i, m_j) [kg] (m_j inf for a wall), ``target``; ``state`` the
    contact's :class:`~dem_edu.contact.model.ContactState` after the last step.
    """

    t: np.ndarray
    delta: np.ndarray
    f_n: np.ndarray
    f_t: np.ndarray
    load: np.ndarray
    r_i: np.ndarray
    r_j: np.ndarray
    force_i: np.ndarray
    force_j: np.ndarray
    v_i: np.ndarray
    v_j: np.ndarray
    omega_i: np.ndarray
    omega_j: np.ndarray
    energy: np.ndarray
    restitution: float
    tangential_restitution: float
    rebound_angular_velocity: float
    contact_time: float
    max_overlap: float
    max_force: float
    ended: bool
    dt: float
    dt_critical: float
    dt_ratio: float
    omega_max: float
    growth_per_step: float
    method: str
    n_steps: int
    zeta: float
    mode: str
    dt_critical_undamped: float
    steps_per_contact: float
    n_evals: int
    masses: tuple[float, float]
    target: str
    state: ContactState


def stored_energy(model: ContactModel, delta, R_star, state: ContactState) -> np.ndarray:
    """Energy stored in the contact's springs [J], (M,) (the model's own
    :meth:`~dem_edu.contact.model.ContactModel.stored_energy`: normal law plus springs)."""
    return model.stored_energy(np.asarray(delta, dtype=float), R_star, state)


def _hermite_root(d0, d1, s0, s1, dt) -> float:
    """First root in [0, 1] of the cubic Hermite interpolant of δ on one step, as a fraction."""
    coeffs = [2 * d0 + dt * s0 - 2 * d1 + dt * s1, -3 * d0 - 2 * dt * s0 + 3 * d1 - dt * s1,
              dt * s0, d0]
    roots = np.roots(coeffs)
    real = roots[(np.abs(roots.imag) < 1e-9) & (roots.real >= -1e-12) & (roots.real <= 1 + 1e-12)]
    if real.size:
        return float(np.min(real.real))
    return d0 / (d0 - d1)


def _contact_time(t, delta, delta_dot, dt) -> tuple[float, bool]:
    inside = np.flatnonzero(delta > 0.0)
    if inside.size == 0:
        return 0.0, True
    k0, k1 = int(inside[0]), int(inside[-1])
    if k1 == delta.size - 1:
        return math.nan, False
    start = t[0] if k0 == 0 else t[k0 - 1] + dt * _hermite_root(
        delta[k0 - 1], delta[k0], delta_dot[k0 - 1], delta_dot[k0], dt)
    end = t[k1] + dt * _hermite_root(delta[k1], delta[k1 + 1], delta_dot[k1],
                                     delta_dot[k1 + 1], dt)
    return float(end - start), True


def collide(model: ContactModel, *, target: str = "sphere", radius: float, density: float,
            speed: float, angle: float = 0.0, spin: float = 0.0, dt: float | None = None,
            method: str = "velocity_verlet", allow_unstable: bool = False,
            radius_j: float | None = None, density_j: float | None = None,
            youngs: float | None = None, poisson: float | None = None, gap: float = 0.0,
            t_max: float | None = None, allow_coarse: bool = False,
            budget: _budget.Budget | None = None) -> CollisionResult:
    r"""Step one collision with ``model`` and measure e, e_t, ω', t_c, δ_max, f_max.

    Newton-Euler for each sphere, :math:`m\dot v = \pm F`, :math:`I\dot\omega = \tau`,
    :math:`I = \tfrac25 ma^2`, with F and τ from
    :meth:`~dem_edu.contact.model.ContactModel.forces`; set-up and measurements in the module
    docstring.

    Parameters
    ----------
    model : the :class:`~dem_edu.contact.model.ContactModel` (e.g. from
        :func:`collision_model`).
    target : ``"sphere"`` (sphere j, moving toward i at ``speed``) or ``"wall"`` (at rest).
    radius, density : sphere i's a_i [m] > 0 and ρ_i [kg/m³] > 0 (j's default to them:
        ``radius_j``, ``density_j``).
    speed : each sphere's speed [m/s] > 0 (relative speed 2·speed for two spheres).
    angle : incidence θ from the normal [deg], in [0, 90).
    spin : i's initial ω_y [rad/s] (> 0: rolling forward along +x).
    dt : time step [s] (default: the recommended Δt, module docstring).
    method : one of ``dem_edu.integrate.METHODS``; with contact history only
        ``FORCES_ONCE_PER_STEP``.
    allow_unstable : run a Δt beyond Δt_crit (otherwise ``UnstableTimeStepError``); implies
        ``allow_coarse``.
    allow_coarse : run fewer than ``MIN_STEPS_PER_CONTACT`` steps per contact (otherwise
        ``ValueError`` naming the resolution).
    youngs, poisson : E [Pa] and ν of the material, only for the Hertz default Δt (Rayleigh).
    gap : initial gap between the surfaces [m] >= 0 (< 0, overlapping, is refused).
    t_max : how long to run [s] (default: the gap's flight time plus twice the estimated
        contact duration, plus 4 rupture distances / v_n with a liquid bridge); a contact that
        has not ended by then raises ``ValueError`` naming ``t_max``.
    budget : the :class:`~dem_edu.budget.Budget` of the run (default 2 GiB, 60 s): a run
        whose steps (t_max/dt, at the measured cost per step) exceed it is refused before it
        starts (:class:`~dem_edu.errors.BudgetExceeded`).

    Checked before the run: every input (NaN, inf, out of range), a speed below the speed of
    light, a largest overlap (the law's estimate) below the radius and above the round-off of
    the positions, time scales that are finite numbers. Checked after: every measured number
    finite, and, unless ``allow_unstable``, e in [0, 1] (up to the resolution slack
    ``_RESTITUTION_SLACK``), an overlap seen and below the radius; otherwise
    :class:`~dem_edu.errors.SimulationDiverged` says what went wrong.

    Returns a :class:`CollisionResult`.
    """
    if not isinstance(model, ContactModel):
        raise ValueError(f"model = {model!r} is not allowed: it must be a ContactModel "
                         "(see collision_model)")
    target = require_choice("target", target, ("sphere", "wall"))
    method = require_choice("method", method, METHODS)
    speed = check_speed(speed)
    angle = require_range("angle", angle, 0.0, 90.0, high_open=True)
    spin = require_finite("spin", spin)
    gap = require_finite("gap", gap)
    if gap < 0.0:
        raise ValueError(f"gap = {gap!r} is not allowed: the initial positions overlap; the gap "
                         "between the surfaces must be >= 0 m")
    if dt is not None:
        dt = require_positive("dt", dt)
    if t_max is not None:
        t_max = require_positive("t_max", t_max)
    if model.has_history and method not in FORCES_ONCE_PER_STEP:
        raise ValueError(f"method = {method!r} is not allowed for a contact model with history "
                         f"(it would advance the history more than once per step, or with an "
                         f"unstable scheme): use one of {FORCES_ONCE_PER_STEP}")
    pair_kw = dict(radius=radius, density=density, youngs=youngs, poisson=poisson,
                   target=target, radius_j=radius_j, density_j=density_j)
    pair = pair_properties(**pair_kw)
    a_i, m_i = pair.radius_i, pair.mass_i
    I_i = 0.4 * m_i * a_i**2
    sphere = target == "sphere"
    a_j = pair.radius_j if sphere else math.inf
    m_j = pair.mass_j if sphere else math.inf
    theta = math.radians(angle)
    v_i0 = speed * np.array([math.sin(theta), 0.0, -math.cos(theta)])
    v_n = speed * math.cos(theta) * (2.0 if sphere else 1.0)     # relative approach speed
    if v_n <= 0.0:
        raise ValueError(f"angle = {angle!r} gives no normal approach: it must be < 90 deg")
    _check_energy(m_i, I_i, speed, spin, sphere)
    z0 = a_i + (a_j if sphere else 0.0) + gap
    _check_overlap_scale(model.normal, pair, v_n, z0, speed=speed, radius=radius,
                         gap=gap if gap > 0.0 else None)

    rayleigh = None
    with _jointly(radius=radius, density=density, speed=speed, youngs=youngs, poisson=poisson):
        if youngs is not None and poisson is not None:
            rayleigh = rayleigh_time_step(a_i, pair.density[0], youngs, poisson)
            if sphere:
                rayleigh = min(rayleigh, rayleigh_time_step(pair.radius_j, pair.density[1],
                                                            youngs, poisson))
        limits = model.time_step(pair, speed=v_n, method=method, rayleigh=rayleigh)
    scales = {"dt_critical": limits.dt_critical, "dt_recommended": limits.dt_recommended,
              "duration": limits.duration}
    if not all(math.isfinite(v) and v >= 0.0 for v in scales.values()) or \
            limits.dt_recommended <= 0.0 or limits.duration <= 0.0:
        raise ValueError(f"radius = {radius!r}, density = {density!r}, speed = {speed!r} are not "
                         "allowed with this contact law: its time scales ("
                         + ", ".join(f"{k} = {v:.3g} s" for k, v in scales.items())
                         + ") are not finite numbers > 0 in double precision")
    dt_crit = limits.dt_critical
    if dt is None:
        dt = limits.dt_recommended
    ratio = limits.ratio(dt)
    if dt_crit > 0.0 and ratio > 1.0 and not allow_unstable:
        raise UnstableTimeStepError("dt/dt_crit", ratio, 1.0, dt_crit, method, dt=dt)
    steps = limits.steps_per_contact(dt)
    if steps < MIN_STEPS_PER_CONTACT and not (allow_coarse or allow_unstable):
        raise ValueError(f"dt = {dt!r} is not allowed: it resolves the contact (estimated "
                         f"duration {limits.duration:.4g} s) with {steps:.3g} steps; at least "
                         f"{MIN_STEPS_PER_CONTACT:g} are needed for a restitution measured "
                         "within about 9 % (dt <= "
                         f"{limits.duration / MIN_STEPS_PER_CONTACT:.4g} s), or pass "
                         "allow_coarse=True")
    growth = max(spectral_radius(method, mo.omega * dt, min(mo.zeta, 0.999))
                 for mo in limits.modes)
    t_max_given = t_max is not None
    if t_max is None:
        t_max = gap / v_n + 2.0 * limits.duration
        rupture = getattr(model.cohesion, "rupture_distance", None)
        if rupture is not None:            # a bridge keeps pulling until it breaks
            t_max += 4.0 * float(np.max(rupture(pair.R_star))) / v_n
    steps_needed = max(t_max / dt, 2.0)    # a float: inf or 1e300 must not become an int
    _budget.check(f"a collision of {steps_needed:.4g} steps (t_max = {t_max:.4g} s, "
                  f"dt = {dt:.4g} s)", memory=steps_needed * _BYTES_PER_STEP,
                  seconds=steps_needed * _SECONDS_PER_STEP, budget=budget)
    n_steps = max(int(math.ceil(t_max / dt)), 2)

    w_i0 = np.array([0.0, spin, 0.0])
    if sphere:
        x0 = np.array([[0.0, 0.0, z0], [0.0, 0.0, 0.0], [0.0] * 3, [0.0] * 3])
        v0 = np.array([v_i0, -v_i0, w_i0, np.zeros(3)])
        inv = np.array([1.0 / m_i, 1.0 / m_j, 1.0 / I_i, 1.0 / (0.4 * m_j * a_j**2)])
    else:
        x0 = np.array([[0.0, 0.0, z0], [0.0] * 3])
        v0 = np.array([v_i0, w_i0])
        inv = np.array([1.0 / m_i, 1.0 / I_i])
    inv = inv[:, np.newaxis]
    wall_point, wall_normal = np.zeros(3), np.array([0.0, 0.0, 1.0])

    def kin_of(x, v):
        """Kinematics of the frames in x, v of shape (F, rows, 3)."""
        if sphere:
            return kinematics(x[:, 0], v[:, 0], v[:, 2], a_i, m_i, x[:, 1], v[:, 1], v[:, 3],
                              a_j, m_j)
        return wall_kinematics(x[:, 0], v[:, 0], v[:, 1], a_i, m_i, wall_point, wall_normal)

    def split(out):
        if sphere:
            return np.stack([out.force_i, -out.force_i, out.torque_i, out.torque_j], axis=1)
        return np.stack([out.force_i, out.torque_i], axis=1)

    record = method != "rk4"
    state = [model.initial_state(1)]
    frames: list = []

    def accel(x, v, t):
        # the initial evaluation advances no spring (Δt = 0); each step's commits its trial
        out = model.forces(kin_of(x[np.newaxis], v[np.newaxis]), state[0],
                           dt if frames or not record else 0.0)
        if record:
            state[0] = out.state
            frames.append(out)
        return split(out)[0] * inv

    traj = _integrate(accel, x0, v0, dt, n_steps, method, allow_unstable=True, budget=budget)
    kin = kin_of(traj.x, traj.v)
    if record:
        f_n = np.array([o.f_n[0] for o in frames])
        f_t = np.array([o.f_t[0] for o in frames])
        load = np.array([o.load[0] for o in frames])
        active = np.array([o.active[0] for o in frames])
        states = [o.state for o in frames]
        stored = np.array([model.stored_energy(kin.delta[k:k + 1], kin.R_star, s)[0]
                           for k, s in enumerate(states)])
    else:                               # history-free: one vectorised evaluation of all frames
        out = model.forces(kin, model.initial_state(traj.t.size), dt)
        f_n, f_t, load, active = out.f_n, out.f_t, out.load, out.active
        stored = model.stored_energy(kin.delta, kin.R_star, out.state)

    v_i, w_i = traj.v[:, 0], traj.v[:, 2 if sphere else 1]
    zeros = np.zeros_like(v_i)
    v_j = traj.v[:, 1] if sphere else zeros
    w_j = traj.v[:, 3] if sphere else zeros
    kinetic = 0.5 * m_i * np.einsum("fd,fd->f", v_i, v_i) + 0.5 * I_i * np.einsum(
        "fd,fd->f", w_i, w_i)
    if sphere:
        kinetic = kinetic + 0.5 * m_j * np.einsum("fd,fd->f", v_j, v_j) + 0.5 * (
            0.4 * m_j * a_j**2) * np.einsum("fd,fd->f", w_j, w_j)
    force_i = m_i * traj.a[:, 0]
    force_j = m_j * traj.a[:, 1] if sphere else zeros

    v_rel_z = v_i[:, _N] - v_j[:, _N]
    contact_time, ended = _contact_time(traj.t, kin.delta, -v_rel_z, dt)
    ended = ended and not bool(active[-1])
    if not ended:
        chosen = "" if t_max_given else (" (the default: the flight over the gap plus twice "
                                         f"the estimated duration {limits.duration:.4g} s)")
        last = float(kin.delta[-1])
        state_now = (f"the spheres still overlap by {last:.3g} m" if last > 0.0 else
                     "a bridge or adhesion still holds the spheres")
        raise ValueError(f"t_max = {t_max:.6g} s is too short: the contact did not end within "
                         f"t_max{chosen}; at the last step {state_now}. Give a longer t_max "
                         "(or the spheres stuck together: no rebound to measure)")
    vx0 = v_i[0, 0]
    res = CollisionResult(
        t=traj.t, delta=kin.delta, f_n=f_n, f_t=np.linalg.norm(f_t, axis=1), load=load,
        r_i=traj.x[:, 0], r_j=traj.x[:, 1] if sphere else np.zeros_like(v_i),
        force_i=force_i, force_j=force_j, v_i=v_i, v_j=v_j, omega_i=w_i, omega_j=w_j,
        energy=kinetic + stored, restitution=float(-v_rel_z[-1] / v_rel_z[0]),
        tangential_restitution=float(v_i[-1, 0] / vx0) if vx0 != 0.0 else math.nan,
        rebound_angular_velocity=float(w_i[-1, _AXIS]), contact_time=contact_time,
        max_overlap=float(np.max(kin.delta)), max_force=float(np.max(f_n)), ended=ended,
        dt=dt, dt_critical=dt_crit, dt_ratio=ratio, omega_max=limits.omega_max,
        growth_per_step=float(growth), method=method, n_steps=n_steps, zeta=limits.zeta,
        mode=limits.mode, dt_critical_undamped=limits.dt_critical_undamped,
        steps_per_contact=float(steps),
        n_evals=traj.n_evals, masses=(m_i, m_j), target=target, state=state[0])
    _check_result(res, min(a_i, a_j) if sphere else a_i, allow_unstable)
    return res


def check_speed(value, name: str = "speed") -> float:
    """``value`` as a speed [m/s]: a finite number > 0 below the speed of light, else a
    ``ValueError`` naming it ``name``."""
    v = require_positive(name, value)
    if v >= _SPEED_MAX:
        raise ValueError(f"{name} = {value!r} is not allowed: it must be below the speed of "
                         f"light, {_SPEED_MAX:.9g} m/s")
    return v


def _check_energy(m_i: float, I_i: float, speed: float, spin: float, sphere: bool) -> None:
    """Refuse a spin whose kinetic energy I ω²/2 is not a finite number [J]."""
    try:
        energy = (2.0 if sphere else 1.0) * 0.5 * m_i * speed**2 + 0.5 * I_i * spin**2
    except OverflowError:
        energy = math.inf
    if not math.isfinite(energy):
        raise ValueError(f"spin = {spin!r} is not allowed: the sphere's rotational energy "
                         "I spin²/2 is not a finite number in double precision")


class OverlapScaleError(ValueError):
    """An impact whose largest overlap would reach the radius or be lost in round-off (it
    names the inputs that set it; raised by :func:`collide` and :func:`collision_model`)."""


def _check_overlap_scale(law, pair, v_n: float, z0: float, **inputs) -> None:
    """Refuse an impact whose largest overlap (the normal ``law``'s estimate at the relative
    approach speed ``v_n`` [m/s]) would reach the smaller radius (the spheres would pass
    through each other) or be lost in the round-off of the centre positions (``z0`` [m] apart).
    The refusal names ``inputs`` (``name=value``; None left out), the ones that set it."""
    with np.errstate(all="ignore"):
        try:
            delta = float(np.max(law.max_overlap(R_star=pair.R_star, m_star=pair.m_star,
                                                 speed=v_n)))
        except OverflowError:
            delta = math.inf
    shown = ", ".join(f"{k} = {v!r}" for k, v in inputs.items() if v is not None)
    at = f"at the relative normal speed {v_n:.3g} m/s the largest overlap would be about"
    smallest = pair.radius_i if pair.radius_j is None else min(pair.radius_i, pair.radius_j)
    if not delta < smallest:
        raise OverlapScaleError(
            f"{shown} are not allowed together: {at} {delta:.3g} m, beyond the radius "
            f"{smallest:.3g} m (the spheres would pass through each other; a contact law holds "
            "for overlaps much smaller than the radius): lower the speed or stiffen the contact")
    eps = float(np.finfo(float).eps)
    floor = _ROUNDOFF_UNITS * eps * z0
    if not delta >= floor:
        raise OverlapScaleError(
            f"{shown} are not allowed together: {at} {delta:.3g} m, lost in the round-off of "
            f"the centre positions ({z0:.3g} m apart, stored to about {eps * z0:.2g} m; at "
            f"least {floor:.2g} m is needed): raise the speed or soften the contact")


@contextmanager
def _jointly(**inputs):
    """A context in which the failure of a quantity derived from several inputs (an overflow
    past 1.8e308, a division by zero, a ``ValueError`` a helper raises for a derived
    parameter) becomes one ``ValueError`` naming those inputs (``name=value`` keywords; None
    left out). An error that already names one of them passes unchanged; NumPy's overflow
    warnings are silenced inside (the failure is reported instead)."""
    given = {k: v for k, v in inputs.items() if v is not None}
    try:
        with np.errstate(all="ignore"):
            yield
    except (OverflowError, ZeroDivisionError):
        reason = "the quantities derived from them overflow double precision"
    except (UnstableTimeStepError, BudgetExceeded):
        raise
    except ValueError as exc:
        if str(exc).startswith(tuple(f"{k} = " for k in given)):
            raise
        reason = str(exc)
    else:
        return
    shown = ", ".join(f"{k} = {v!r}" for k, v in given.items())
    raise ValueError(f"{shown} are not allowed together: {reason}") from None


def _check_result(res: CollisionResult, radius: float, allow_unstable: bool) -> None:
    """A result is finite and physical, or an error: non-finite numbers and, unless
    ``allow_unstable`` (the "break it" runs), a restitution outside [0, 1] (beyond the
    resolution slack), a contact never seen, an overlap reaching the radius."""
    numbers = {"restitution": res.restitution, "max_overlap": res.max_overlap,
               "max_force": res.max_force, "contact_time": res.contact_time,
               "rebound_angular_velocity": res.rebound_angular_velocity,
               "energy": float(np.max(np.abs(res.energy)))}
    if not math.isnan(res.tangential_restitution):
        numbers["tangential_restitution"] = res.tangential_restitution
    bad = [k for k, v in numbers.items() if not math.isfinite(v)]
    if bad:
        raise SimulationDiverged(f"the collision diverged at dt = {res.dt:.6g} s: {bad[0]} = "
                                 f"{numbers[bad[0]]} is not a finite number")
    if allow_unstable:
        return
    where = f"at dt = {res.dt:.6g} s ({res.method}, growth per step {res.growth_per_step:.4g})"
    if res.restitution > 1.0 + _RESTITUTION_SLACK:
        raise SimulationDiverged(
            f"the collision created energy {where}: the measured restitution "
            f"{res.restitution:.4g} exceeds 1; use a method stable at this dt or a smaller dt "
            "(pass allow_unstable=True to see such a run anyway)")
    if res.contact_time <= 0.0 or res.max_overlap <= 0.0:
        raise SimulationDiverged(
            f"the contact was never resolved {where}: no step saw an overlap (the step jumps "
            "over the contact); use a smaller dt")
    if res.restitution < 0.0 or res.max_overlap >= radius:
        raise SimulationDiverged(
            f"the spheres passed through each other {where}: the largest overlap "
            f"{res.max_overlap:.3g} m reached the radius {radius:.3g} m (measured restitution "
            f"{res.restitution:.4g}); lower the speed, stiffen the contact or use a smaller dt")


# --------------------------------------------------------------------------------------------
# A contact model from physical inputs (the CLI and the lessons use this one place)
# --------------------------------------------------------------------------------------------

def collision_model(model: str = "linear", *, radius: float, density: float,
                    target: str = "sphere", restitution: float | None = None,
                    friction: float = 0.0, friction_dynamic: float | None = None,
                    contact_time: float | None = None, stiffness: float | None = None,
                    youngs: float | None = None, poisson: float | None = None,
                    k1: float | None = None, kp: float | None = None, kc: float | None = None,
                    phi_f: float | None = None, clip: str | None = None,
                    tangential_ratio: float | None = None,
                    radius_j: float | None = None, density_j: float | None = None,
                    speed: float | None = None, tangential: str | None = None
                    ) -> ContactModel:
    r"""A :class:`ContactModel` from physical inputs, via :mod:`dem_edu.contact.parameters`.

    * ``"linear"``: k and γ from e = ``restitution`` ∈ (0, 1] (default 0.5) and
      ``contact_time`` t_c [s]
      (:func:`~dem_edu.contact.parameters.linear_from_restitution`) or ``stiffness`` k [N/m]
      (:func:`~dem_edu.contact.parameters.linear_from_stiffness`); default t_c = 1e-4 s.
    * ``"hertz"``: E* from ``youngs`` E [Pa] and ``poisson`` ν ∈ (-1, 0.5), α from e
      (:func:`~dem_edu.contact.parameters.hertz_from_restitution`).
    * ``"plastic"``: Luding's law with ``k1`` [N/m], ``kp`` >= k1 [N/m], ``kc`` [N/m]
      (default 0), ``phi_f`` [-] (default 0.05) (no dashpot: its dissipation is the plastic
      hysteresis).

    ``clip`` (default ``"none"``) applies to the dashpots of ``"linear"`` and ``"hertz"``. A
    keyword the chosen model does not use (``k1`` with ``"linear"``, ``restitution`` with
    ``"plastic"``: the table :data:`USED_BY`) is refused by name, not ignored.

    ``friction`` μ_s >= 0 adds a tangential spring-slider
    (:class:`~dem_edu.contact.tangential.TangentialFriction`) with μ_d = ``friction_dynamic``
    (default μ_s), stiffness k_t = ``tangential_ratio`` · k_n (default 2/7, which makes the
    sliding mode's frequency sqrt(3.5 k_t/m*) equal the normal sqrt(k_n/m*); k_n is k, kp, or
    Hertz's tangent stiffness at ``speed``, the relative normal impact speed [m/s], default
    1 m/s) and no tangential dashpot. ``tangential`` = ``"mindlin"`` (the default for
    ``"hertz"``, the usual partner of Hertz in published oblique-impact benchmarks) uses
    :class:`~dem_edu.contact.tangential.MindlinFriction` instead, k_t = 8G*sqrt(R*δ) with G*
    from ``youngs`` and ``poisson`` (hertz only); ``"linear"`` is the default otherwise.
    m* and R* come from ``radius``, ``density``, ``target``
    (and ``radius_j``, ``density_j``) by :func:`~dem_edu.contact.parameters.pair_properties`.
    Every input is checked by the name given here (``restitution = 2.0 is not allowed``);
    inputs whose derived law is not representable (a stiffness that overflows) are refused
    together, by name. With ``speed`` the impact's largest overlap is checked too: below the
    radius and above the round-off of the positions (the error names the law's inputs).
    """
    model = require_choice("model", model, MODELS)
    given = dict(restitution=restitution, clip=clip, stiffness=stiffness,
                 contact_time=contact_time, youngs=youngs, poisson=poisson, k1=k1, kp=kp, kc=kc,
                 phi_f=phi_f)
    for name, (models, why) in USED_BY.items():
        if given[name] is not None and model not in models:
            uses = " or ".join(f"model = {m!r}" for m in models)
            raise ValueError(f"{name} = {given[name]!r} is not used by model = {model!r}: {why} "
                             f"(it is used with {uses}); leave {name} out")
    restitution = 0.5 if restitution is None else restitution
    clip = "none" if clip is None else clip
    kc = 0.0 if kc is None else kc
    phi_f = 0.05 if phi_f is None else phi_f
    tangential_ratio = 2.0 / 7.0 if tangential_ratio is None else tangential_ratio
    pair = pair_properties(radius, density, youngs=youngs, poisson=poisson, target=target,
                           radius_j=radius_j, density_j=density_j)
    # every input by the name it was given here (the helpers below name their own symbols)
    friction = require_range("friction", friction, 0.0, math.inf)
    if friction_dynamic is not None:
        friction_dynamic = require_range("friction_dynamic", friction_dynamic, 0.0, math.inf)
        if friction_dynamic > friction:
            raise ValueError(f"friction_dynamic = {friction_dynamic!r} is not allowed: the "
                             f"dynamic coefficient must lie in [0, friction = {friction!r}] (at "
                             "most the static one)")
    clip = require_choice("clip", clip, CLIP_CHOICES)
    tangential_ratio = require_positive("tangential_ratio", tangential_ratio)
    if model in ("linear", "hertz"):
        restitution = check_restitution(restitution, name="restitution")
    if contact_time is not None:
        contact_time = require_positive("contact_time", contact_time)
    if stiffness is not None:
        stiffness = require_positive("stiffness", stiffness)
    if speed is not None:
        speed = check_speed(speed)
    if model == "plastic":
        for name, value in (("k1", k1), ("kp", kp)):
            if value is not None:
                require_positive(name, value)
        require_range("kc", kc, 0.0, math.inf)
        require_range("phi_f", phi_f, 0.0, 1.0)
        if k1 is not None and kp is not None and kp < k1:
            raise ValueError(f"kp = {kp!r} is not allowed: the un/reloading stiffness must be "
                             f">= k1 = {k1!r} N/m")
    if model == "linear":
        if stiffness is not None and contact_time is not None:
            raise ValueError("stiffness and contact_time are both given: give one of them")
        check_restitution(restitution, clip, name="restitution")
        with _jointly(restitution=restitution, contact_time=contact_time, stiffness=stiffness,
                      radius=radius, density=density):
            if stiffness is not None:
                law = linear_from_stiffness(stiffness, restitution, pair.m_star, clip).law
            else:
                t_c = 1e-4 if contact_time is None else contact_time
                law = linear_from_restitution(restitution, t_c, pair.m_star, clip).law
        k_n = law.k
    elif model == "hertz":
        if pair.E_star is None:
            raise ValueError("youngs = None is not allowed for model = 'hertz': give Young's "
                             "modulus [Pa] and Poisson's ratio")
        v = 1.0 if speed is None else speed
        with _jointly(restitution=restitution, youngs=youngs, poisson=poisson, radius=radius,
                      density=density, speed=speed):
            law = hertz_from_restitution(pair.E_star, restitution, clip).law
            k_n = hertz_impact(pair.E_star, pair.R_star, pair.m_star, v).k_tangent_max
    else:
        if k1 is None or kp is None:
            raise ValueError(f"k1 = {k1!r}, kp = {kp!r} is not allowed for model = 'plastic': "
                             "give both stiffnesses [N/m] (kp >= k1 > 0)")
        law = LudingNormal(k1=k1, kp=kp, kc=kc, phi_f=phi_f)
        k_n = law.kp
    if speed is not None:       # the overlap scale, named by the inputs that set the law
        law_inputs = {"linear": dict(stiffness=stiffness) if stiffness is not None else
                      dict(contact_time=1e-4 if contact_time is None else contact_time),
                      "hertz": dict(youngs=youngs, poisson=poisson),
                      "plastic": dict(k1=k1)}[model]
        _check_overlap_scale(law, pair, speed, pair.radius_i + (pair.radius_j or 0.0),
                             **law_inputs, radius=radius, density=density)
    kind = ("mindlin" if model == "hertz" else "linear") if tangential is None else (
        require_choice("tangential", tangential, TANGENTIAL_MODELS))
    if kind == "mindlin" and model != "hertz":
        raise ValueError(f"tangential = 'mindlin' is not allowed with model = {model!r}: the "
                         "Mindlin stiffness 8G*a needs the Hertz contact radius (model 'hertz')")
    part = None
    if friction > 0.0 or friction_dynamic is not None:
        if kind == "mindlin":
            G_star = float(effective_shear_modulus(youngs, poisson) if target == "wall" else
                           effective_shear_modulus(youngs, poisson, youngs, poisson))
            part = MindlinFriction(G_star=G_star, mu_s=friction, mu_d=friction_dynamic)
        else:
            part = TangentialFriction(k=tangential_ratio * k_n, gamma=0.0, mu_s=friction,
                                      mu_d=friction_dynamic)
    return ContactModel(law, tangential=part)


