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

Time step
---------
The critical Δt is the integrator's stability limit over the stiffest mode,
:math:`\Delta t_{crit} = \text{limit}/\omega_{max}` (2/ω for leapfrog and velocity Verlet):
ω_max is the normal law's sqrt(k/m*) (Luding: kp; Hertz: the tangent stiffness
2E* sqrt(R* δ_max) at the impact speed) or, if stiffer, the tangential spring's
sqrt(3.5 k_t/m*) (the sliding mode of two spheres, whose contact point moves with the centres
and the rotations: 1/m_eff = (1/m_i + 1/m_j)(1 + a²m/I) = 3.5/m*). Rolling and torsion springs
are not counted. Beyond Δt_crit :func:`collide` raises
:class:`~dem_edu.errors.UnstableTimeStepError` naming Δt/Δt_crit unless
``allow_unstable=True``. The default Δt is the recommendation of
:mod:`dem_edu.contact.parameters`: t_c/50 for the linear and Luding laws
(:func:`~dem_edu.contact.parameters.linear_time_step`), 0.2 of the Rayleigh time for Hertz
when Young's modulus and Poisson's ratio are given
(:func:`~dem_edu.contact.parameters.hertz_time_step`), else t_c/50 of the Hertz impact; it is
shortened in proportion when the tangential mode is the stiffer one.

Accuracy against a reference engine, measured honestly
------------------------------------------------------
A reference engine (LAMMPS gran/hooke, velocity Verlet) gives, for e = 0.5 at Δt = t_c/50,
e 1.4 % high and t_c 0.7 % short, errors proportional to Δt. :func:`restitution_accuracy`
measures ours over several phases of the step grid (where in a step the contact starts and
ends), because the phase matters: the unclipped dashpot's force jumps by γv at δ = 0, at the
start and at the end of the contact, and the step that holds a jump misplaces part of the
impulse γv_outΔt. So the restitution has a phase-dependent first-order **scatter**, at
most γΔt/m* = 2ηΔt (2.8 % at t_c/50 for e = 0.5; measured worst case over four phases
1.2 %), the same mechanism and size in every fixed-step engine. Its **bias** (the mean over
phases) is what the reference's 1.4 % is, and ours is second order: -0.15 % at t_c/50,
-0.0015 % at t_c/500. The reason is velocity Verlet's dashpot, evaluated at the predictor
v_n + a_nΔt (:func:`dem_edu.integrate.velocity_verlet_step`), a second-order estimate of
v_{n+1}, where the reference uses the half-step velocity v_{n+1/2}, a first-order one. The
contact time beats it further: the end of the contact is located by Hermite interpolation
instead of the first step with δ < 0, so t_c is 0.006 % long on average at t_c/50 (worst
phase 0.009 %) against the reference's 0.7 % short, and converges as Δt². (An earlier
measurement of ours, e 0.16 % low and t_c 0.006 % long, is the bias: it ran one phase in
which the two jumps cancel, the contact starting on a step with t_c a whole number of steps.)
With ``clip="attractive"`` the force is continuous at the end of the contact, and only the
start's jump remains.

>>> from dem_edu.contact.normal import LinearNormal
>>> res = collide(ContactModel(LinearNormal(k=1.0e3)), target="wall", radius=1e-3,
...               density=2500.0, speed=0.1)
>>> round(res.restitution, 3), res.method, res.dt_ratio < 1
(1.0, 'velocity_verlet', True)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dem_edu.contact.model import ContactModel, ContactState, kinematics, wall_kinematics
from dem_edu.contact.normal import HertzNormal, LinearNormal, LudingNormal
from dem_edu.contact.parameters import (
    hertz_from_restitution,
    hertz_impact,
    hertz_time_step,
    linear_collision,
    linear_from_restitution,
    linear_from_stiffness,
    linear_time_step,
    pair_properties,
)
from dem_edu.errors import (
    UnstableTimeStepError,
    require_choice,
    require_finite,
    require_positive,
    require_range,
)
from dem_edu.integrate import EVALS_PER_STEP, FORCES_ONCE_PER_STEP, METHODS, STABILITY_LIMITS
from dem_edu.integrate import integrate as _integrate

__all__ = [
    "CollisionResult",
    "collide",
    "collision_model",
    "stored_energy",
    "MODELS",
    "RestitutionAccuracy",
    "restitution_accuracy",
    "HertzComparison",
    "hertz_comparison",
    "ObliqueTheory",
    "oblique_impact_theory",
    "ObliqueSweep",
    "oblique_sweep",
]

#: Normal laws :func:`collision_model` builds.
MODELS = ("linear", "hertz", "plastic")

_AXIS = 1      # the spin axis (y), normal to the plane of incidence x-z
_N = 2         # the contact normal (z)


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
    ``dt_ratio`` = Δt/Δt_crit (inf then), ``omega_max`` [rad/s], ``growth_per_step`` of the
    method on x'' = -ω_max² x at this Δt, ``method``, ``n_steps``, ``n_evals`` (force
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
    n_evals: int
    masses: tuple[float, float]
    target: str
    state: ContactState


def stored_energy(model: ContactModel, delta, R_star, state: ContactState) -> np.ndarray:
    r"""Energy stored in the contact's springs [J], (M,).

    Normal: linear :math:`k\delta^2/2`; Hertz :math:`\tfrac25 K\delta^{5/2}`,
    :math:`K = \tfrac43 E^*\sqrt{R^*}`; Luding :math:`k_2(\delta - \delta_0)^2/2` above δ0 (the
    part the un/reloading line gives back), for δ > 0. Each optional part with a stiffness
    ``k`` and a vector spring ξ (M, 3) as history adds :math:`k|\xi|^2/2`. Cohesion's
    potential is not counted. ``delta`` (M,) [m]; ``R_star`` (M,) [m]; ``state`` the
    :class:`~dem_edu.contact.model.ContactState` after the force evaluation at ``delta``.
    """
    d = np.maximum(np.asarray(delta, dtype=float), 0.0)
    law = model.normal
    if isinstance(law, LinearNormal):
        e = 0.5 * law.k * d**2
    elif isinstance(law, HertzNormal):
        e = 0.4 * (4.0 / 3.0) * law.E_star * np.sqrt(R_star) * d**2.5
    elif isinstance(law, LudingNormal):
        memory = np.asarray(state.normal, dtype=float)
        k2 = law.k2(memory, R_star)
        delta0 = (1.0 - law.k1 / k2) * memory
        e = 0.5 * k2 * np.maximum(d - delta0, 0.0) ** 2
    else:
        e = np.zeros_like(d)
    for (_name, part), xi in zip(model._parts, state.parts, strict=True):
        k = getattr(part, "k", None)
        if k is not None and isinstance(xi, np.ndarray) and xi.ndim == 2:
            e = e + 0.5 * k * np.einsum("md,md->m", xi, xi)
    return e


def _omega_normal(model: ContactModel, m_star: float, R_star: float, v_n: float,
                  wall: bool = False) -> float:
    """The stiffest normal frequency [rad/s]: the normal law's stiffest slope plus a cohesion
    part's (the ratchet's second spring c k, a liquid bridge's steepest |dF/dS|), which act in
    parallel with it on unloading."""
    law = model.normal
    cohesion = model.cohesion
    if hasattr(cohesion, "max_stiffness"):
        k_coh = float(cohesion.max_stiffness(R_star, wall))
    else:
        k_coh = float(getattr(cohesion, "stiffness", 0.0) or 0.0)
    if isinstance(law, LinearNormal):
        return math.sqrt((law.k + k_coh) / m_star)
    if isinstance(law, LudingNormal):
        return math.sqrt((law.kp + k_coh) / m_star)
    if isinstance(law, HertzNormal):
        k_n = hertz_impact(law.E_star, R_star, m_star, v_n).k_tangent_max
        return math.sqrt((k_n + k_coh) / m_star)
    raise ValueError(f"model.normal = {law!r} is not allowed: collide knows the linear, Hertz "
                     "and Luding laws")


def _duration_estimate(model: ContactModel, m_star: float, R_star: float, v_n: float) -> float:
    """An upper estimate of the contact duration [s] (how long to run)."""
    law = model.normal
    if isinstance(law, LinearNormal):
        return math.pi / math.sqrt(law.k / m_star)
    if isinstance(law, LudingNormal):
        return math.pi * math.sqrt(m_star / law.k1)
    return hertz_impact(law.E_star, R_star, m_star, v_n).t_c


def _recommended_dt(model, method, pair_kw, m_star, R_star, v_n) -> float:
    law = model.normal
    if isinstance(law, LinearNormal):
        return linear_time_step(law.k, m_star, law.gamma, method=method, clip=law.clip
                                ).dt_recommended
    if isinstance(law, LudingNormal):
        return linear_time_step(law.kp, m_star, law.gamma, method=method).dt_recommended
    if pair_kw.get("youngs") is not None:
        return hertz_time_step(pair_properties(**pair_kw), v_n, method=method).dt_recommended
    return hertz_impact(law.E_star, R_star, m_star, v_n).t_c / 50.0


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
            t_max: float | None = None) -> CollisionResult:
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
    allow_unstable : run a Δt beyond Δt_crit (otherwise ``UnstableTimeStepError``).
    youngs, poisson : E [Pa] and ν of the material, only for the Hertz default Δt (Rayleigh).
    gap : initial gap between the surfaces [m] >= 0 (< 0, overlapping, is refused).
    t_max : how long to run [s] (default: the gap's flight time plus twice the estimated
        contact duration, plus 4 rupture distances / v_n with a liquid bridge).

    Returns a :class:`CollisionResult`.
    """
    if not isinstance(model, ContactModel):
        raise ValueError(f"model = {model!r} is not allowed: it must be a ContactModel "
                         "(see collision_model)")
    target = require_choice("target", target, ("sphere", "wall"))
    method = require_choice("method", method, METHODS)
    speed = require_positive("speed", speed)
    angle = require_range("angle", angle, 0.0, 90.0, high_open=True)
    spin = require_finite("spin", spin)
    gap = require_finite("gap", gap)
    if gap < 0.0:
        raise ValueError(f"gap = {gap!r} is not allowed: the initial positions overlap; the gap "
                         "between the surfaces must be >= 0 m")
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

    omega_n = _omega_normal(model, pair.m_star, pair.R_star, v_n, wall=not sphere)
    omega_max = omega_n
    k_t = getattr(model.tangential, "k", None)
    if k_t:
        omega_max = max(omega_max, math.sqrt(3.5 * k_t / pair.m_star))
    limit = STABILITY_LIMITS[method]
    dt_crit = limit / omega_max if limit > 0.0 else 0.0
    if dt is None:
        dt = _recommended_dt(model, method if method in METHODS else "velocity_verlet",
                             pair_kw, pair.m_star, pair.R_star, v_n) * omega_n / omega_max
    dt = require_positive("dt", dt)
    ratio = dt / dt_crit if dt_crit > 0.0 else math.inf
    if dt_crit > 0.0 and ratio > 1.0 and not allow_unstable:
        raise UnstableTimeStepError("dt/dt_crit", ratio, 1.0, dt_crit, method)
    if t_max is None:
        t_max = gap / v_n + 2.0 * _duration_estimate(model, pair.m_star, pair.R_star, v_n)
        rupture = getattr(model.cohesion, "rupture_distance", None)
        if rupture is not None:            # a bridge keeps pulling until it breaks
            t_max += 4.0 * float(np.max(rupture(pair.R_star))) / v_n
    t_max = require_positive("t_max", t_max)
    n_steps = max(int(math.ceil(t_max / dt)), 2)

    z0 = a_i + (a_j if sphere else 0.0) + gap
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
        out = model.forces(kin_of(x[np.newaxis], v[np.newaxis]), state[0], dt)
        state[0] = out.state
        if record:
            frames.append(out)
        return split(out)[0] * inv

    traj = _integrate(accel, x0, v0, dt, n_steps, method, omega0=omega_max,
                      allow_unstable=True)
    kin = kin_of(traj.x, traj.v)
    if record:
        f_n = np.array([o.f_n[0] for o in frames])
        f_t = np.array([o.f_t[0] for o in frames])
        load = np.array([o.load[0] for o in frames])
        active = np.array([o.active[0] for o in frames])
        states = [o.state for o in frames]
        stored = np.array([stored_energy(model, kin.delta[k:k + 1], kin.R_star[k:k + 1], s)[0]
                           for k, s in enumerate(states)])
    else:                               # history-free: one vectorised evaluation of all frames
        out = model.forces(kin, model.initial_state(traj.t.size), dt)
        f_n, f_t, load, active = out.f_n, out.f_t, out.load, out.active
        stored = stored_energy(model, kin.delta, kin.R_star, out.state)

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
    vx0 = v_i[0, 0]
    return CollisionResult(
        t=traj.t, delta=kin.delta, f_n=f_n, f_t=np.linalg.norm(f_t, axis=1), load=load,
        r_i=traj.x[:, 0], r_j=traj.x[:, 1] if sphere else np.zeros_like(v_i),
        force_i=force_i, force_j=force_j, v_i=v_i, v_j=v_j, omega_i=w_i, omega_j=w_j,
        energy=kinetic + stored, restitution=float(-v_rel_z[-1] / v_rel_z[0]),
        tangential_restitution=float(v_i[-1, 0] / vx0) if vx0 != 0.0 else math.nan,
        rebound_angular_velocity=float(w_i[-1, _AXIS]), contact_time=contact_time,
        max_overlap=float(np.max(kin.delta)), max_force=float(np.max(f_n)), ended=ended,
        dt=dt, dt_critical=dt_crit, dt_ratio=ratio, omega_max=omega_max,
        growth_per_step=float(traj.growth_per_step), method=method, n_steps=n_steps,
        n_evals=traj.n_evals, masses=(m_i, m_j), target=target, state=state[0])


# --------------------------------------------------------------------------------------------
# A contact model from physical inputs (the CLI and the lessons use this one place)
# --------------------------------------------------------------------------------------------

def collision_model(model: str = "linear", *, radius: float, density: float,
                    target: str = "sphere", restitution: float = 0.5, friction: float = 0.0,
                    friction_dynamic: float | None = None, contact_time: float | None = None,
                    stiffness: float | None = None, youngs: float | None = None,
                    poisson: float | None = None, k1: float | None = None,
                    kp: float | None = None, kc: float = 0.0, phi_f: float = 0.05,
                    clip: str = "none", tangential_ratio: float = 2.0 / 7.0,
                    radius_j: float | None = None, density_j: float | None = None,
                    speed: float | None = None) -> ContactModel:
    r"""A :class:`ContactModel` from physical inputs, via :mod:`dem_edu.contact.parameters`.

    * ``"linear"``: k and γ from e = ``restitution`` ∈ (0, 1] and ``contact_time`` t_c [s]
      (:func:`~dem_edu.contact.parameters.linear_from_restitution`) or ``stiffness`` k [N/m]
      (:func:`~dem_edu.contact.parameters.linear_from_stiffness`); default t_c = 1e-4 s.
    * ``"hertz"``: E* from ``youngs`` E [Pa] and ``poisson`` ν ∈ (-1, 0.5), α from e
      (:func:`~dem_edu.contact.parameters.hertz_from_restitution`).
    * ``"plastic"``: Luding's law with ``k1`` [N/m], ``kp`` >= k1 [N/m], ``kc`` [N/m],
      ``phi_f`` [-] (no dashpot: its dissipation is the plastic hysteresis).

    ``friction`` μ_s >= 0 adds a tangential spring-slider
    (:class:`~dem_edu.contact.tangential.TangentialFriction`) with μ_d = ``friction_dynamic``
    (default μ_s), stiffness k_t = ``tangential_ratio`` · k_n (default 2/7, which makes the
    sliding mode's frequency sqrt(3.5 k_t/m*) equal the normal sqrt(k_n/m*); k_n is k, kp, or
    Hertz's tangent stiffness at ``speed``, the relative normal impact speed [m/s], default
    1 m/s) and no tangential dashpot. m* and R* come from ``radius``, ``density``, ``target``
    (and ``radius_j``, ``density_j``) by :func:`~dem_edu.contact.parameters.pair_properties`.
    """
    model = require_choice("model", model, MODELS)
    pair = pair_properties(radius, density, youngs=youngs, poisson=poisson, target=target,
                           radius_j=radius_j, density_j=density_j)
    friction = require_range("friction", friction, 0.0, math.inf)
    if model == "linear":
        if stiffness is not None and contact_time is not None:
            raise ValueError("stiffness and contact_time are both given: give one of them")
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
        law = hertz_from_restitution(pair.E_star, restitution, clip).law
        v = 1.0 if speed is None else require_positive("speed", speed)
        k_n = hertz_impact(pair.E_star, pair.R_star, pair.m_star, v).k_tangent_max
    else:
        if k1 is None or kp is None:
            raise ValueError(f"k1 = {k1!r}, kp = {kp!r} is not allowed for model = 'plastic': "
                             "give both stiffnesses [N/m] (kp >= k1 > 0)")
        law = LudingNormal(k1=k1, kp=kp, kc=kc, phi_f=phi_f)
        k_n = law.kp
    tangential = None
    if friction > 0.0 or friction_dynamic is not None:
        from dem_edu.contact.tangential import TangentialFriction

        ratio = require_positive("tangential_ratio", tangential_ratio)
        tangential = TangentialFriction(k=ratio * k_n, gamma=0.0, mu_s=friction,
                                        mu_d=friction_dynamic)
    return ContactModel(law, tangential=tangential)


# --------------------------------------------------------------------------------------------
# Accuracy data (drawn in dem_edu.figures.contact)
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class RestitutionAccuracy:
    """Measured e and t_c of a linear spring-dashpot collision against the closed form.

    ``e`` requested restitution; ``e_exact``, ``t_c_exact`` [s] from
    :func:`~dem_edu.contact.parameters.linear_collision`; ``clip``; ``steps_per_contact`` (R,)
    nominal t_c/Δt; ``methods`` (P,) names; ``e_error``, ``t_c_error`` (P, R) the largest
    relative error |measured/exact - 1| over the phases [-]; ``e_bias``, ``t_c_bias`` (P, R)
    the mean signed relative error over the phases [-]; ``cost`` (P, R) force evaluations
    per contact duration; ``dt_ratio`` (P, R) Δt/Δt_crit (inf: unstable at every Δt);
    ``refused`` (P, R) bool, Δt beyond a finite Δt_crit (run with the opt-in; forward Euler,
    unstable at every Δt, is never refused); ``phases`` runs per point.
    """

    e: float
    e_exact: float
    t_c_exact: float
    clip: str
    steps_per_contact: np.ndarray
    methods: tuple[str, ...]
    e_error: np.ndarray
    t_c_error: np.ndarray
    e_bias: np.ndarray
    t_c_bias: np.ndarray
    cost: np.ndarray
    dt_ratio: np.ndarray
    refused: np.ndarray
    phases: int


def restitution_accuracy(e: float = 0.5, steps_per_contact=(5, 10, 20, 50, 100, 200, 500),
                         methods: tuple[str, ...] = METHODS, *, t_c: float = 1e-4,
                         radius: float = 1e-3, density: float = 2500.0,
                         clip: str = "none", phases: int = 4) -> RestitutionAccuracy:
    r"""e and t_c measured by :func:`collide` (sphere on a wall, linear law from e and t_c)
    against :math:`e = e^{-\eta t_c}`, :math:`t_c = \pi/\omega` (clip "none") or the
    clipped closed form (:func:`~dem_edu.contact.parameters.linear_collision`).

    For each nominal N in ``steps_per_contact`` and each method, ``phases`` runs place the
    contact's start and end at different points of a step: run q uses
    Δt = t_c/(N + ψ_q) and an initial gap φ_q v Δt, with ψ_q = (q + 1/2)/phases and
    φ_q = (q + 0.3)/phases. Runs beyond Δt_crit use ``allow_unstable=True`` and are flagged
    in ``refused``. Returns :class:`RestitutionAccuracy`.
    """
    pair = pair_properties(radius, density, target="wall")
    params = linear_from_restitution(e, t_c, pair.m_star, clip)
    exact = linear_collision(params.k, params.gamma, pair.m_star, clip)
    model = ContactModel(params.law)
    ns = np.asarray(steps_per_contact, dtype=float)
    shape = (len(methods), ns.size)
    e_err, t_err, e_bias, t_bias, cost, ratio = (np.empty(shape) for _ in range(6))
    for p, method in enumerate(methods):
        for r, n in enumerate(ns):
            de, dtc = [], []
            for q in range(phases):
                dt = exact.t_c / (n + (q + 0.5) / phases)
                res = collide(model, target="wall", radius=radius, density=density, speed=1.0,
                              dt=dt, method=method, allow_unstable=True,
                              gap=(q + 0.3) / phases * dt, t_max=1.5 * exact.t_c + dt)
                de.append(res.restitution / exact.e - 1.0)
                dtc.append(res.contact_time / exact.t_c - 1.0)
            e_err[p, r], t_err[p, r] = np.max(np.abs(de)), np.max(np.abs(dtc))
            e_bias[p, r], t_bias[p, r] = np.mean(de), np.mean(dtc)
            cost[p, r] = EVALS_PER_STEP[method] * n
            ratio[p, r] = exact.omega0 * exact.t_c / n / STABILITY_LIMITS[method] if (
                STABILITY_LIMITS[method] > 0.0) else math.inf
    return RestitutionAccuracy(e=e, e_exact=exact.e, t_c_exact=exact.t_c, clip=clip,
                               steps_per_contact=ns, methods=tuple(methods), e_error=e_err,
                               t_c_error=t_err, e_bias=e_bias, t_c_bias=t_bias, cost=cost,
                               dt_ratio=ratio, refused=np.isfinite(ratio) & (ratio > 1.0),
                               phases=phases)


@dataclass(frozen=True)
class HertzComparison:
    """Hertz collisions (no damping) measured against Hertz theory at several speeds.

    ``speed`` (S,) relative normal impact speeds [m/s]; measured ``max_overlap`` [m],
    ``max_force`` [N], ``contact_time`` [s] and theory's ``delta_max``, ``f_max``, ``t_c``
    (:func:`~dem_edu.contact.parameters.hertz_impact`), all (S,); ``dt`` (S,) [s] the
    recommended Δt used; ``t``, ``delta``, ``f_n`` lists of the frames of each run.
    """

    speed: np.ndarray
    max_overlap: np.ndarray
    max_force: np.ndarray
    contact_time: np.ndarray
    delta_max: np.ndarray
    f_max: np.ndarray
    t_c: np.ndarray
    dt: np.ndarray
    t: tuple[np.ndarray, ...]
    delta: tuple[np.ndarray, ...]
    f_n: tuple[np.ndarray, ...]


def hertz_comparison(speeds=(0.1, 0.3, 1.0, 3.0), *, radius: float = 1e-3,
                     density: float = 2500.0, youngs: float = 7.0e10, poisson: float = 0.25,
                     target: str = "wall") -> HertzComparison:
    r"""Hertz impacts (α = 0) by :func:`collide` at the default Δt against theory:
    :math:`\delta_{max} = (15m^*v^2/(16E^*\sqrt{R^*}))^{2/5}`,
    :math:`f_{max} = \tfrac43E^*\sqrt{R^*}\delta_{max}^{3/2}`, :math:`t_c = 2.9432\,
    \delta_{max}/v`. ``speeds`` relative normal speeds [m/s] (against a wall, the sphere's).
    Returns :class:`HertzComparison`.
    """
    pair = pair_properties(radius, density, youngs=youngs, poisson=poisson, target=target)
    model = ContactModel(HertzNormal(E_star=pair.E_star))
    rows = []
    for v in speeds:
        res = collide(model, target=target, radius=radius, density=density,
                      speed=v if target == "wall" else v / 2.0, youngs=youngs, poisson=poisson)
        th = hertz_impact(pair.E_star, pair.R_star, pair.m_star, v)
        rows.append((res, th))
    def col(f):
        return np.array([f(res, th) for res, th in rows])
    return HertzComparison(
        speed=np.asarray(speeds, dtype=float), max_overlap=col(lambda r, t: r.max_overlap),
        max_force=col(lambda r, t: r.max_force), contact_time=col(lambda r, t: r.contact_time),
        delta_max=col(lambda r, t: t.delta_max), f_max=col(lambda r, t: t.f_max),
        t_c=col(lambda r, t: t.t_c), dt=col(lambda r, t: r.dt),
        t=tuple(r.t for r, _ in rows), delta=tuple(r.delta for r, _ in rows),
        f_n=tuple(r.f_n for r, _ in rows))


# --------------------------------------------------------------------------------------------
# Oblique impacts against rigid-body impulse theory (drawn in dem_edu.figures.contact)
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class ObliqueTheory:
    """Rigid-body impulse theory of a sphere's oblique impact on a wall, per angle.

    ``angle`` (k,) [deg] from the normal; ``tangential_restitution`` e_t = v_t'/v_t (k,) [-];
    ``spin_ratio`` aω'/v_t (k,) [-]; ``sliding`` (k,) bool, the contact slides throughout;
    ``sliding_limit`` [deg] the angle above which it does,
    atan((7/2)μ(1 + e)/(1 + β)); ``mu``, ``e``, ``beta`` the parameters [-].
    """

    angle: np.ndarray
    tangential_restitution: np.ndarray
    spin_ratio: np.ndarray
    sliding: np.ndarray
    sliding_limit: float
    mu: float
    e: float
    beta: float


def oblique_impact_theory(angle, *, mu: float, e, beta: float = 0.0) -> ObliqueTheory:
    r"""Rigid-body impulse theory of an oblique impact (Walton 1993, Numerical simulation of
    inelastic, frictional particle-particle interactions, in Particulate Two-Phase Flow,
    ch. 25; Maw, Barber & Fawcett, Wear 38 (1976) 101 for the elastic sphere; Thornton,
    Granular Dynamics, Contact Mechanics and Particle System Simulations (2015), ch. 3).

    A sphere of mass m, radius a, I = (2/5)ma², without spin, hits a wall at ``angle`` θ from
    the normal: :math:`v_n = s\cos\theta`, :math:`v_t = s\sin\theta`. The normal impulse is
    :math:`P_n = m(1 + e)v_n`. A tangential impulse P_t (against the slip) gives
    :math:`m\,\Delta v_t = -P_t` and :math:`I\,\Delta\omega = aP_t`, so the contact point's
    slip :math:`v_c = v_t - a\omega` changes by :math:`\Delta v_c = -\tfrac72 P_t/m`.

    * **Sliding throughout**: :math:`P_t = \mu P_n`, so
      :math:`e_t = 1 - \mu(1 + e)/\tan\theta` and :math:`a\omega'/v_t =
      \tfrac52\mu(1 + e)/\tan\theta`.
    * **Sticking** (the slip stops, or reverses with a tangential restitution β of the contact
      point, :math:`v_c' = -\beta v_c`): :math:`P_t = \tfrac27 m(1 + \beta)v_t`, so
      :math:`e_t = 1 - \tfrac27(1 + \beta)` and :math:`a\omega'/v_t = \tfrac57(1 + \beta)`.
      β = 0: the sphere leaves rolling, e_t = 5/7; β = 1: a fully elastic tangential recoil,
      e_t = 3/7, aω'/v_t = 10/7 (overspin).

    P_t is the smaller of the two (Coulomb's bound), so the contact slides throughout for
    :math:`\tan\theta > \tfrac72\mu(1 + e)/(1 + \beta)`.

    ``angle`` [deg] in (0, 90), scalar or (k,); ``mu`` μ >= 0; ``e`` normal restitution in
    [0, 1], scalar or (k,) (e.g. measured per angle); ``beta`` β in [-1, 1]. Returns
    :class:`ObliqueTheory` (arrays (k,)).
    """
    th = np.radians(np.atleast_1d(np.asarray(angle, dtype=float)))
    if np.any((th <= 0.0) | (th >= 0.5 * math.pi)) or not np.all(np.isfinite(th)):
        raise ValueError(f"angle = {angle!r} is not allowed: angles from the normal must lie "
                         "in (0, 90) deg")
    mu = require_range("mu", mu, 0.0, math.inf)
    beta = require_range("beta", beta, -1.0, 1.0)
    e_arr = np.broadcast_to(np.asarray(e, dtype=float), th.shape)
    if np.any((e_arr < 0.0) | (e_arr > 1.0)) or not np.all(np.isfinite(e_arr)):
        raise ValueError(f"e = {e!r} is not allowed: the normal restitution must lie in [0, 1]")
    # impulses per unit m v_t
    slide = mu * (1.0 + e_arr) / np.tan(th)
    stick = 2.0 / 7.0 * (1.0 + beta)
    p_t = np.minimum(slide, stick)
    e_mean = float(np.mean(e_arr))
    limit = math.degrees(math.atan(3.5 * mu * (1.0 + e_mean) / (1.0 + beta))) if (
        beta > -1.0) else 90.0
    return ObliqueTheory(angle=np.degrees(th), tangential_restitution=1.0 - p_t,
                         spin_ratio=2.5 * p_t, sliding=slide < stick, sliding_limit=limit,
                         mu=mu, e=e_mean, beta=beta)


@dataclass(frozen=True)
class ObliqueSweep:
    """Oblique sphere-wall impacts measured by :func:`collide` against impulse theory.

    Measured, per angle (k,): ``angle`` [deg] from the normal; ``restitution`` e [-];
    ``tangential_restitution`` e_t = v_t'/v_t [-]; ``rebound_spin`` ω' [rad/s] (about +y,
    the rolling sense); ``spin_ratio`` aω'/v_t [-]; ``beta`` the contact point's tangential
    restitution -v_c'/v_c [-]. Theory (:func:`oblique_impact_theory`) at the measured angles
    with the measured e: ``theory`` (β = 0, sticking ends in rolling) and ``theory_elastic``
    (β = 1, the elastic tangential recoil). Curves on ``angle_fine`` (p,) [deg] with the
    nominal e: ``curve`` (β = 0) and ``curve_elastic`` (β = 1). Inputs: ``mu``, ``e_nominal``
    [-], ``radius`` [m], ``speed`` [m/s]; ``dt`` [s] and ``dt_ratio`` Δt/Δt_crit of the runs;
    ``model`` the :class:`ContactModel` used.
    """

    angle: np.ndarray
    restitution: np.ndarray
    tangential_restitution: np.ndarray
    rebound_spin: np.ndarray
    spin_ratio: np.ndarray
    beta: np.ndarray
    theory: ObliqueTheory
    theory_elastic: ObliqueTheory
    angle_fine: np.ndarray
    curve: ObliqueTheory
    curve_elastic: ObliqueTheory
    mu: float
    e_nominal: float
    radius: float
    speed: float
    dt: float
    dt_ratio: float
    model: ContactModel


def oblique_sweep(angles=(10.0, 30.0, 50.0, 65.0, 70.0, 80.0), *, radius: float = 1e-3,
                  density: float = 2500.0, restitution: float = 0.8, friction: float = 0.3,
                  speed: float = 1.0, dt: float | None = None,
                  **model_kwargs) -> ObliqueSweep:
    r"""A sphere (no spin) hits a wall at each of ``angles`` [deg] from the normal; measure
    e, e_t = v_t'/v_t, ω' by :func:`collide` and compare with the rigid-body impulse theory
    :math:`e_t = 1 - \mu(1 + e)/\tan\theta` (sliding, :math:`\tan\theta >
    \tfrac72\mu(1 + e)`) and its sticking limits (:func:`oblique_impact_theory`).

    The contact is :func:`collision_model` ("linear", target wall) from ``radius`` a [m],
    ``density`` [kg/m³], ``restitution`` e in (0, 1], ``friction`` μ > 0 and any further
    keywords of :func:`collision_model` (``contact_time``, ``friction_dynamic``,
    ``tangential_ratio``, ``clip``, ...); ``speed`` s [m/s] > 0; ``dt`` [s] (default: the
    recommended one). Returns :class:`ObliqueSweep` (arrays (k,)).
    """
    thetas = np.atleast_1d(np.asarray(angles, dtype=float)).reshape(-1)
    if thetas.size == 0 or np.any((thetas <= 0.0) | (thetas >= 90.0)):
        raise ValueError(f"angles = {angles!r} is not allowed: give angles from the normal in "
                         "(0, 90) deg")
    mu = require_positive("friction", friction)
    model = collision_model("linear", radius=radius, density=density, target="wall",
                            restitution=restitution, friction=mu, **model_kwargs)
    runs = [collide(model, target="wall", radius=radius, density=density, speed=speed,
                    angle=float(th), dt=dt) for th in thetas]
    v_t = speed * np.sin(np.radians(thetas))
    e = np.array([r.restitution for r in runs])
    e_t = np.array([r.tangential_restitution for r in runs])
    spin = np.array([r.rebound_angular_velocity for r in runs])
    ratio = radius * spin / v_t
    fine = np.linspace(1.0, 89.0, 353)
    mu_d = model.tangential.mu_d
    return ObliqueSweep(
        angle=thetas, restitution=e, tangential_restitution=e_t, rebound_spin=spin,
        spin_ratio=ratio, beta=-(e_t - ratio),
        theory=oblique_impact_theory(thetas, mu=mu_d, e=e, beta=0.0),
        theory_elastic=oblique_impact_theory(thetas, mu=mu_d, e=e, beta=1.0),
        angle_fine=fine,
        curve=oblique_impact_theory(fine, mu=mu_d, e=restitution, beta=0.0),
        curve_elastic=oblique_impact_theory(fine, mu=mu_d, e=restitution, beta=1.0),
        mu=mu_d, e_nominal=restitution, radius=radius, speed=speed, dt=runs[0].dt,
        dt_ratio=max(r.dt_ratio for r in runs), model=model)
