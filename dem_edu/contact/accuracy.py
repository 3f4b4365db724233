r"""Accuracy of the collision driver against theory (Part II's accuracy studies, drawn in
:mod:`dem_edu.figures.contact`).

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
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dem_edu.contact.collision import collide
from dem_edu.contact.model import ContactModel
from dem_edu.contact.normal import HertzNormal
from dem_edu.contact.parameters import (
    hertz_impact,
    linear_collision,
    linear_from_restitution,
    pair_properties,
)
from dem_edu.integrate import EVALS_PER_STEP, METHODS, STABILITY_LIMITS, damped_stability_limit

__all__ = ["RestitutionAccuracy", "restitution_accuracy", "HertzComparison", "hertz_comparison",
           "OverlapAccuracy", "max_overlap_accuracy"]


@dataclass(frozen=True)
class RestitutionAccuracy:
    """Measured e and t_c of a linear spring-dashpot collision against the closed form.

    ``e`` requested restitution; ``e_exact``, ``t_c_exact`` [s] from
    :func:`~dem_edu.contact.parameters.linear_collision`; ``clip``; ``steps_per_contact`` (R,)
    nominal t_c/Δt; ``methods`` (P,) names; ``e_error``, ``t_c_error`` (P, R) the largest
    relative error |measured/exact - 1| over the phases [-]; ``e_bias``, ``t_c_bias`` (P, R)
    the mean signed relative error over the phases [-]; ``cost`` (P, R) force evaluations
    per contact duration; ``dt_ratio`` (P, R) Δt/Δt_crit with the damped limit of each method
    (inf: unstable at every Δt, forward Euler's policy);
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
                         clip: str = "none", phases: int = 4,
                         progress: bool = False) -> RestitutionAccuracy:
    r"""e and t_c measured by :func:`collide` (sphere on a wall, linear law from e and t_c)
    against :math:`e = e^{-\eta t_c}`, :math:`t_c = \pi/\omega` (clip "none") or the
    clipped closed form (:func:`~dem_edu.contact.parameters.linear_collision`).

    For each nominal N in ``steps_per_contact`` and each method, ``phases`` runs place the
    contact's start and end at different points of a step: run q uses
    Δt = t_c/(N + ψ_q) and an initial gap φ_q v Δt, with ψ_q = (q + 1/2)/phases and
    φ_q = (q + 0.3)/phases. Runs beyond Δt_crit use ``allow_unstable=True`` and are flagged
    in ``refused``. ``progress`` shows a bar over the (method, N) points (``tqdm.auto``).
    Returns :class:`RestitutionAccuracy`.
    """
    pair = pair_properties(radius, density, target="wall")
    params = linear_from_restitution(e, t_c, pair.m_star, clip)
    exact = linear_collision(params.k, params.gamma, pair.m_star, clip)
    model = ContactModel(params.law)
    zeta = params.gamma / (2.0 * math.sqrt(params.k * pair.m_star))
    ns = np.asarray(steps_per_contact, dtype=float)
    shape = (len(methods), ns.size)
    e_err, t_err, e_bias, t_bias, cost, ratio = (np.empty(shape) for _ in range(6))
    bar = None
    if progress:
        from tqdm.auto import tqdm
        bar = tqdm(total=len(methods) * ns.size, desc="restitution_accuracy", unit="point")
    for p, method in enumerate(methods):
        for r, n in enumerate(ns):
            if bar is not None:
                bar.update(1)
            de, dtc = [], []
            for q in range(phases):
                dt = exact.t_c / (n + (q + 0.5) / phases)
                res = collide(model, target="wall", radius=radius, density=density, speed=1.0,
                              dt=dt, method=method, allow_unstable=True,
                              allow_coarse=True, gap=(q + 0.3) / phases * dt,
                              t_max=1.5 * exact.t_c + dt)
                de.append(res.restitution / exact.e - 1.0)
                dtc.append(res.contact_time / exact.t_c - 1.0)
            e_err[p, r], t_err[p, r] = np.max(np.abs(de)), np.max(np.abs(dtc))
            e_bias[p, r], t_bias[p, r] = np.mean(de), np.mean(dtc)
            cost[p, r] = EVALS_PER_STEP[method] * n
            limit = damped_stability_limit(method, zeta)      # the dashpot's own limit
            ratio[p, r] = exact.omega0 * exact.t_c / n / limit if (
                STABILITY_LIMITS[method] > 0.0) else math.inf
    if bar is not None:
        bar.close()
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




@dataclass(frozen=True)
class OverlapAccuracy:
    """Largest overlap of a linear spring-dashpot collision measured against the closed form.

    ``steps_per_contact`` (R,) t_c/Δt; ``dt`` (R,) [s]; ``max_overlap`` (R,) measured max δ
    over the frames [m]; ``delta_max`` the closed form [m]; ``error`` (R,) measured/closed
    form - 1 [-]; ``predicted`` (R,) the first-order estimate ηΔt [-] (module function);
    ``eta`` = γ/(2m*) [1/s]; ``e`` [-]; ``method``; ``v0`` relative approach speed [m/s].
    """

    steps_per_contact: np.ndarray
    dt: np.ndarray
    max_overlap: np.ndarray
    delta_max: float
    error: np.ndarray
    predicted: np.ndarray
    eta: float
    e: float
    method: str
    v0: float


def max_overlap_accuracy(e: float = 0.5, steps_per_contact=(25, 50, 100, 200), *,
                         t_c: float = 1e-4, radius: float = 1e-3, density: float = 2500.0,
                         speed: float = 0.5, target: str = "sphere",
                         method: str = "velocity_verlet") -> OverlapAccuracy:
    r"""δ_max measured by :func:`collide` at Δt = t_c/N against
    :math:`\delta_{max} = (v_0/\omega)e^{-\eta t_p}\sin\omega t_p`, :math:`\tan\omega t_p =
    \omega/\eta` (:func:`~dem_edu.contact.parameters.linear_collision`), unclipped linear law
    from ``e`` [-] and ``t_c`` [s].

    Why the measured δ_max is high, to first order in Δt: at the first contact the overlap is
    δ = 0 with δ̇ = v_0, where the exact force jumps from 0 to the dashpot's γv_0. The step
    starts from the state δ = 0, which is not in contact (force 0), so velocity Verlet's
    trapezoidal velocity update :math:`v_1 = v_0 + \tfrac12(a_0 + a_1)\Delta t` misses
    :math:`\tfrac12\gamma v_0\Delta t/m^* = \eta\Delta t\,v_0` of the braking: the
    collision runs as if it started at :math:`v_0(1 + \eta\Delta t)`, and δ_max, proportional
    to v_0, is high by ``predicted`` = ηΔt. The error halves with Δt; with γ = 0 (e = 1) there
    is no jump and it is second order. ``speed`` [m/s] each sphere's (``target="sphere"``,
    v_0 = 2 speed) or the sphere's (``"wall"``, v_0 = speed). Returns :class:`OverlapAccuracy`.
    """
    pair = pair_properties(radius, density, target=target)
    params = linear_from_restitution(e, t_c, pair.m_star)
    exact = linear_collision(params.k, params.gamma, pair.m_star)
    model = ContactModel(params.law)
    v0 = 2.0 * speed if target == "sphere" else float(speed)
    ns = np.asarray(steps_per_contact, dtype=float)
    dts = exact.t_c / ns
    measured = np.array([collide(model, target=target, radius=radius, density=density,
                                 speed=speed, dt=float(dt), method=method).max_overlap
                         for dt in dts])
    dmax = exact.delta_max_per_speed * v0
    return OverlapAccuracy(steps_per_contact=ns, dt=dts, max_overlap=measured, delta_max=dmax,
                           error=measured / dmax - 1.0, predicted=exact.eta * dts,
                           eta=exact.eta, e=float(e), method=method, v0=v0)
