"""Collisions stepped by collide() against theory: the linear spring-dashpot closed form, Hertz
impact theory, rigid-body impulse theory for a sliding oblique impact, and the invariants
(equal and opposite forces, momentum, the Coulomb limit, energy). Every expected value is
derived here from the equations, not from a run."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.special import beta

from dem_edu.contact.collision import collide, collision_model
from dem_edu.contact.model import ContactModel, PartResult
from dem_edu.contact.normal import HertzNormal, LinearNormal, LudingNormal
from dem_edu.errors import SimulationDiverged, UnstableTimeStepError
from dem_edu.integrate import damped_stability_limit

A, RHO = 1e-3, 2500.0
MASS = 4.0 / 3.0 * math.pi * A**3 * RHO


def _linear_theory(k, gamma, m_star):
    """m* δ'' = -kδ - γδ' from δ = 0, δ' = v: δ = (v/ω) e^{-ηt} sin ωt, ends at t_c = π/ω with
    δ' = -v e^{-η t_c}: e = exp(-η π/ω), η = γ/(2m*), ω = sqrt(k/m* - η²)."""
    eta = gamma / (2.0 * m_star)
    omega = math.sqrt(k / m_star - eta**2)
    return math.exp(-eta * math.pi / omega), math.pi / omega


@pytest.mark.parametrize("target", ["wall", "sphere"])
def test_linear_restitution_and_contact_time_converge_with_dt(target):
    """t_c converges as Δt² (smooth motion, Hermite end). e converges as Δt: the unclipped
    dashpot's force jumps by γv at δ = 0 and the step that holds the jump misplaces at most
    the impulse γ v_out Δt, a relative error below γΔt/m* = 2ηΔt in e."""
    m_star = MASS if target == "wall" else MASS / 2.0
    k, gamma = 2.0e3, 2.0e-2
    e, t_c = _linear_theory(k, gamma, m_star)
    eta = gamma / (2.0 * m_star)
    model = ContactModel(LinearNormal(k=k, gamma=gamma))
    errors = []
    for n in (25.3, 101.2):                     # the contact's end falls inside a step
        dt = t_c / n
        res = collide(model, target=target, radius=A, density=RHO, speed=0.2, dt=dt)
        assert res.ended
        e_err, t_err = abs(res.restitution / e - 1.0), abs(res.contact_time / t_c - 1.0)
        assert e_err <= 2.0 * eta * dt
        errors.append(t_err)
    assert errors[0] < 1e-3
    # second order: 4x the steps, the error at least 8x smaller (16x in theory)
    assert errors[1] < errors[0] / 8.0


def test_default_dt_is_t_c_over_50_and_accurate():
    k, gamma = 2.0e3, 2.0e-3
    e, t_c = _linear_theory(k, gamma, MASS)
    res = collide(ContactModel(LinearNormal(k=k, gamma=gamma)), target="wall", radius=A,
                  density=RHO, speed=0.2)
    assert res.dt == pytest.approx(t_c / 50.0, rel=1e-12)
    eta = 2.0e-3 / (2.0 * MASS)
    assert abs(res.restitution / e - 1.0) <= 2.0 * eta * res.dt       # see the test above
    assert res.contact_time == pytest.approx(t_c, rel=2e-4)
    # undamped 2/omega0; damped: velocity Verlet's own limit at zeta = gamma/(2 sqrt(k m)),
    # checked against SymPy in test_integrate_damped.py
    assert res.dt_critical_undamped == pytest.approx(2.0 * math.sqrt(MASS / k), rel=1e-12)
    zeta = gamma / (2.0 * math.sqrt(k * MASS))
    assert res.zeta == pytest.approx(zeta, rel=1e-12)
    assert res.dt_critical == pytest.approx(
        damped_stability_limit("velocity_verlet", zeta) * math.sqrt(MASS / k), rel=1e-12)
    assert res.dt_critical < res.dt_critical_undamped
    assert res.steps_per_contact == pytest.approx(50.0, rel=1e-12)


def test_hertz_impact_against_hertz_theory():
    E_star, v = 1.0e9, 0.5
    res = collide(ContactModel(HertzNormal(E_star=E_star)), target="wall", radius=A,
                  density=RHO, speed=v, dt=2e-8)
    # Hertz: m v²/2 = (8/15) E* sqrt(R) δ^{5/2}; t_c = 2 δ_max/v ∫0^1 (1 - x^{5/2})^{-1/2} dx
    delta_max = (15.0 * MASS * v**2 / (16.0 * E_star * math.sqrt(A))) ** 0.4
    f_max = 4.0 / 3.0 * E_star * math.sqrt(A) * delta_max**1.5
    t_c = 2.0 * delta_max / v * 0.4 * beta(0.4, 0.5)
    assert res.max_overlap == pytest.approx(delta_max, rel=1e-4)
    assert res.max_force == pytest.approx(f_max, rel=2e-4)
    assert res.contact_time == pytest.approx(t_c, rel=1e-4)
    assert res.restitution == pytest.approx(1.0, abs=1e-4)


def test_oblique_sliding_impact_follows_impulse_theory():
    """Sliding throughout: J_t = μ J_n with J_n = m(1 + e) v_n, so
    v_x' = v_x - μ(1 + e) v_n and ω_y' = ω_y + a J_t/I = ω_y + (5/2) μ (1 + e) v_n/a.
    Sliding holds while the contact point's slip v_x - aω_y stays > 0 at the end:
    tan θ > (7/2) μ (1 + e); here tan 60° = 1.73 > 0.525."""
    mu, theta, v = 0.1, 60.0, 0.5
    model = collision_model("linear", radius=A, density=RHO, target="wall", restitution=0.5,
                            contact_time=1e-4, friction=mu, clip="attractive",
                            tangential_ratio=20.0)
    # a stiff tangential spring slides from the first step (with k_t = 2k_n/7 the spring
    # would stick while the dashpot's γv_n makes the load at δ ≈ 0)
    res = collide(model, target="wall", radius=A, density=RHO, speed=v, angle=theta,
                  dt=1e-6)
    e = res.restitution
    assert e == pytest.approx(0.5, rel=2e-2)
    v_n, v_x = v * math.cos(math.radians(theta)), v * math.sin(math.radians(theta))
    assert res.tangential_restitution == pytest.approx(1.0 - mu * (1 + e) * v_n / v_x,
                                                       rel=1e-10)
    # lever arm a' = a - δ/2 instead of a: a relative difference of order δ_max/a ~ 1e-3
    assert res.rebound_angular_velocity == pytest.approx(2.5 * mu * (1 + e) * v_n / A,
                                                         rel=3e-3)
    # impulses from the recorded forces (trapezoid): tangential = μ × normal
    j_n = np.trapezoid(res.f_n, res.t)
    j_t = np.trapezoid(res.f_t, res.t)
    assert j_t == pytest.approx(mu * j_n, rel=1e-10)


def test_spin_sign_convention():
    """spin > 0 about +y rolls forward along +x: a spinning sphere dropped on a wall with
    friction is pushed toward +x (the contact point moves at -aω_y, friction opposes it)."""
    model = collision_model("linear", radius=A, density=RHO, target="wall", restitution=0.8,
                            contact_time=1e-4, friction=0.3)
    res = collide(model, target="wall", radius=A, density=RHO, speed=0.2, spin=100.0)
    assert res.v_i[-1, 0] > 0.0
    assert res.rebound_angular_velocity < 100.0
    assert math.isnan(res.tangential_restitution)       # head-on: v_x before is 0


def test_invariants_two_spheres_with_adhesive_plastic_law_and_friction():
    mu = 0.4
    k1, kp, kc = 1.0e3, 5.0e3, 5.0e2
    law = LudingNormal(k1=k1, kp=kp, kc=kc, phi_f=0.05)
    model = collision_model("plastic", radius=A, density=RHO, target="sphere", k1=k1, kp=kp,
                            kc=kc, phi_f=0.05, friction=mu)
    assert model.normal == law
    res = collide(model, target="sphere", radius=A, density=RHO, speed=0.1, angle=40.0,
                  spin=-50.0)
    # equal and opposite forces, momentum conserved (equal masses)
    np.testing.assert_allclose(res.force_i + res.force_j, 0.0, atol=1e-15)
    p = MASS * (res.v_i + res.v_j)
    np.testing.assert_allclose(p, np.broadcast_to(p[0], p.shape), atol=1e-18)
    # the Coulomb limit with adhesion: |f_t| <= μ_s (f_n + k_c δ), and the load is that
    load = np.maximum(res.f_n + kc * res.delta, 0.0)
    np.testing.assert_allclose(res.load, load, rtol=1e-12, atol=1e-15)
    assert np.all(res.f_t <= mu * load * (1 + 1e-12) + 1e-15)
    assert np.any(res.f_t > 0.99 * mu * load)            # it did slide
    # plastic: e = sqrt(k1/k2) < 1 and energy after <= before
    assert res.restitution < 1.0
    assert res.energy[-1] <= res.energy[0]


def test_energy_never_above_its_start_in_a_dissipative_collision():
    model = collision_model("linear", radius=A, density=RHO, target="sphere", restitution=0.7,
                            contact_time=1e-4, friction=0.2)
    res = collide(model, target="sphere", radius=A, density=RHO, speed=0.3, angle=30.0,
                  spin=200.0)
    assert res.energy[-1] < res.energy[0]
    # during the contact the stored energy is counted; the integrator's O(dt²) energy error
    # at t_c/50 is far below 1e-3
    assert np.max(res.energy) <= res.energy[0] * (1 + 1e-3)


def test_refused_beyond_dt_crit_with_the_ratio_in_the_message():
    k = 1.0e3
    model = ContactModel(LinearNormal(k=k))
    dt_crit = 2.0 * math.sqrt(MASS / 2.0 / k)                 # 2/ω, ω = sqrt(k/m*)
    with pytest.raises(UnstableTimeStepError, match=r"dt/dt_crit = 1\.5 "):
        collide(model, target="sphere", radius=A, density=RHO, speed=0.1, dt=1.5 * dt_crit)
    # the opt-in shows what happens: the elastic collision gains energy (e > 1) ...
    res = collide(model, target="sphere", radius=A, density=RHO, speed=0.1,
                  dt=1.05 * dt_crit, allow_unstable=True)
    assert res.dt_ratio == pytest.approx(1.05)
    assert res.restitution > 1.5 and res.energy[-1] > 2.0 * res.energy[0]
    # ... and with a step in which the spheres move more than a diameter they pass through
    res = collide(model, target="sphere", radius=A, density=RHO, speed=0.1,
                  dt=100.0 * dt_crit, allow_unstable=True)
    assert res.r_i[-1, 2] < res.r_j[-1, 2]


def test_forward_euler_is_never_refused_and_reports_growth():
    """Forward Euler runs at any dt (its growth per step is reported); what it returns is
    judged like any result: an elastic contact it inflates to e > 1 is refused as unphysical
    unless opted in, a damped one whose e stays below 1 is returned."""
    k = 1.0e3
    model = ContactModel(LinearNormal(k=k))
    with pytest.raises(SimulationDiverged, match="created energy"):
        collide(model, target="wall", radius=A, density=RHO, speed=0.1, method="forward_euler")
    res = collide(model, target="wall", radius=A, density=RHO, speed=0.1,
                  method="forward_euler", allow_unstable=True)
    h = math.sqrt(k / MASS) * res.dt
    assert res.dt_critical == 0.0 and math.isinf(res.dt_ratio)
    assert res.growth_per_step == pytest.approx(math.sqrt(1 + h * h), rel=1e-12)
    assert res.restitution > 1.0
    damped = collision_model("linear", radius=A, density=RHO, target="wall", restitution=0.5,
                             contact_time=1e-4)
    res = collide(damped, target="wall", radius=A, density=RHO, speed=0.1,
                  method="forward_euler")
    assert 0.5 < res.restitution < 1.0            # inflated by the growth, still below 1


class _Counter:
    """A part whose history counts its evaluations."""

    has_history = True

    def initial_history(self, m):
        return np.zeros(m)

    def apply(self, kin, load, history, dt):
        return PartResult(history=history + 1.0)


@pytest.mark.parametrize("method", ["velocity_verlet", "leapfrog", "semi_implicit_euler"])
def test_history_advances_once_per_step(method):
    model = ContactModel(LinearNormal(k=1.0e3), tangential=_Counter())
    res = collide(model, target="wall", radius=A, density=RHO, speed=0.1, method=method)
    assert res.state.parts[0].tolist() == [res.n_steps + 1.0]       # + the initial state


def test_history_refuses_rk4_but_history_free_rk4_runs():
    with pytest.raises(ValueError, match="method = 'rk4' is not allowed"):
        collide(ContactModel(LinearNormal(k=1.0e3), tangential=_Counter()), target="wall",
                radius=A, density=RHO, speed=0.1, method="rk4")
    k, gamma = 2.0e3, 2.0e-3
    e, t_c = _linear_theory(k, gamma, MASS)
    res = collide(ContactModel(LinearNormal(k=k, gamma=gamma)), target="wall", radius=A,
                  density=RHO, speed=0.2, method="rk4")
    assert res.n_evals == 1 + 4 * res.n_steps
    assert res.contact_time == pytest.approx(t_c, rel=1e-4)


@pytest.mark.parametrize("kwargs, match", [
    (dict(gap=-1e-5), "gap = -1e-05 is not allowed"),
    (dict(angle=90.0), "angle"),
    (dict(speed=-1.0), "speed"),
    (dict(target="floor"), "target"),
])
def test_bad_input(kwargs, match):
    args = dict(target="wall", radius=A, density=RHO, speed=0.1) | kwargs
    with pytest.raises(ValueError, match=match):
        collide(ContactModel(LinearNormal(k=1.0e3)), **args)


@pytest.mark.parametrize("kwargs, match", [   # each named as the caller spelled it
    (dict(model="linear", stiffness=-1.0), "^stiffness = -1"),
    (dict(model="linear", restitution=1.5), "^restitution = 1.5"),
    (dict(model="linear", restitution=0.1, clip="attractive"), "^restitution = 0.1 .*exp"),
    (dict(model="linear", friction=0.2, friction_dynamic=0.3), "^friction_dynamic = 0.3"),
    (dict(model="linear", contact_time=float("nan")), "^contact_time = nan"),
    (dict(model="linear", contact_time=1e-300), "contact_time = 1e-300.* together"),
    (dict(model="plastic", k1=2.0, kp=1.0), "^kp = 1"),
    (dict(model="plastic", k1=2.0, kp=3.0, phi_f=2.0), "^phi_f = 2"),
    (dict(model="hertz", youngs=1e9, poisson=0.6), "poisson = 0.6"),
    (dict(model="linear", radius=1e300), "^radius = 1e[+]?300"),
    (dict(model="linear", radius=1e-300), "^radius = 1e-300"),
    # a keyword the model would ignore is refused, naming it and the model
    (dict(model="linear", k1=1e4), "^k1 = 10000.0 is not used by model = 'linear'"),
    (dict(model="linear", youngs=1e9), "^youngs = 1000000000.0 is not used by model = 'linear'"),
    (dict(model="hertz", youngs=1e9, poisson=0.3, stiffness=1e4),
     "^stiffness = 10000.0 is not used by model = 'hertz'"),
    (dict(model="plastic", k1=1e4, kp=2e4, restitution=0.5),
     "^restitution = 0.5 is not used by model = 'plastic'.*k1 and kp"),
    (dict(model="plastic", k1=1e4, kp=2e4, clip="attractive"),
     "^clip = 'attractive' is not used by model = 'plastic'"),
    (dict(model="hertz", youngs=1e9, poisson=0.3, phi_f=0.1),
     "^phi_f = 0.1 is not used by model = 'hertz'"),
])
def test_collision_model_bad_input(kwargs, match):
    kwargs = dict(radius=A) | kwargs
    with pytest.raises(ValueError, match=match):
        collision_model(density=RHO, **kwargs)


def test_critical_step_counts_the_ratchet_spring():
    """The ratchet's second spring c k acts in parallel with k on unloading, so the stiffest
    normal frequency is sqrt((1 + c) k / m*) and Δt_crit = 2/that for velocity Verlet."""
    from dem_edu.contact.cohesion import RatchetCohesion

    k, c, a, rho = 1e4, 0.25, 1e-3, 2500.0
    m = rho * 4.0 / 3.0 * math.pi * a**3                  # sphere against a wall: m* = m
    model = ContactModel(LinearNormal(k, 0.0), cohesion=RatchetCohesion(k, c))
    res = collide(model, target="wall", radius=a, density=rho, speed=0.1)
    assert res.dt_critical == pytest.approx(2.0 / math.sqrt((1 + c) * k / m), rel=1e-12)
    dt_between = 0.5 * (2.0 / math.sqrt((1 + c) * k / m) + 2.0 / math.sqrt(k / m))
    with pytest.raises(UnstableTimeStepError):
        collide(model, target="wall", radius=a, density=rho, speed=0.1, dt=dt_between)


@pytest.mark.parametrize("e", [0.5, 0.1])
def test_damped_contact_refused_just_above_its_own_limit(e):
    """The dashpot lowers velocity Verlet's limit to 2(sqrt(1 + 4 zeta^2) - 2 zeta)/omega0
    (derived with SymPy in test_integrate_damped.py; zeta = -ln e/sqrt(pi^2 + ln^2 e) for the
    linear law). Just above it collide refuses; just below it the scheme is stable (growth per
    step at most 1), but with about 2-4 steps per contact the run is refused again, for its
    resolution, unless opted in."""
    model = collision_model("linear", radius=A, density=RHO, target="wall", restitution=e,
                            contact_time=1e-4)
    k, gamma = model.normal.k, model.normal.gamma
    zeta = gamma / (2.0 * math.sqrt(k * MASS))
    assert zeta == pytest.approx(-math.log(e) / math.sqrt(math.pi**2 + math.log(e) ** 2),
                                 rel=1e-9)
    limit = 2.0 * (math.sqrt(1.0 + 4.0 * zeta**2) - 2.0 * zeta) * math.sqrt(MASS / k)
    with pytest.raises(UnstableTimeStepError):
        collide(model, target="wall", radius=A, density=RHO, speed=0.2, dt=1.001 * limit)
    with pytest.raises(ValueError, match="allow_coarse"):
        collide(model, target="wall", radius=A, density=RHO, speed=0.2, dt=0.999 * limit)
    res = collide(model, target="wall", radius=A, density=RHO, speed=0.2, dt=0.999 * limit,
                  allow_unstable=True)
    assert res.dt_critical == pytest.approx(limit, rel=1e-9)
    assert res.growth_per_step <= 1.0 and res.steps_per_contact < 10
    # opting in to the coarse resolution only: the result is physical (e in [0, 1] up to the
    # resolution slack) or refused as unphysical, never returned as nonsense
    try:
        res = collide(model, target="wall", radius=A, density=RHO, speed=0.2,
                      dt=0.999 * limit, allow_coarse=True)
    except SimulationDiverged as exc:
        assert "restitution" in str(exc)
    else:
        assert 0.0 <= res.restitution <= 1.05


def test_coarse_resolution_refused_below_ten_steps_per_contact():
    model = collision_model("linear", radius=A, density=RHO, target="wall", restitution=0.9,
                            contact_time=1e-4)
    t_c = model.normal.duration(m_star=MASS)
    with pytest.raises(ValueError, match="allow_coarse"):
        collide(model, target="wall", radius=A, density=RHO, speed=0.2, dt=t_c / 9.5)
    res = collide(model, target="wall", radius=A, density=RHO, speed=0.2, dt=t_c / 9.5,
                  allow_coarse=True)
    assert res.steps_per_contact == pytest.approx(9.5, rel=1e-9)
    ok = collide(model, target="wall", radius=A, density=RHO, speed=0.2, dt=t_c / 10.5)
    assert ok.steps_per_contact == pytest.approx(10.5, rel=1e-9)
