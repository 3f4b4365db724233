"""Stick-slip demonstrations against rigid-body theory (derivations in dem_edu.contact.demos).

Tolerances:
* sliding at a constant friction force is a constant acceleration, which velocity Verlet
  integrates exactly; the sphere starts at its static overlap, so the normal force is mg cosθ
  with no oscillation: the measured acceleration agrees to round-off (1e-9 relative);
* rolling: the soft contact shortens the lever to a' = a - δ/2 with δ/a ≈ 0.5 % here, so the
  rigid (5/7) results hold to 0.5 % and the a'-corrected ones (derived below) to 1e-4/1e-3;
* rolling and torsion resistance start from empty springs: the ramp to the sliding value takes
  a few steps (ξ = μF/k ~ 1e-6 m of rolling), so stop times agree to 0.5 % (rigid lever).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from dem_edu.contact.demos import (
    incline,
    incline_sweep,
    incline_theory,
    plane_contact,
    rolling_resistance_stop,
    torsion_spin_down,
)
from dem_edu.errors import UnstableTimeStepError

G = 9.81


def deg(tan_value: float) -> float:
    return math.degrees(math.atan(tan_value))


def test_block_sticks_below_the_friction_angle_and_slides_above_it():
    below = incline(deg(0.95 * 0.5), rotation_locked=True, mu_s=0.5, duration=0.02)
    assert below.regime == "stick" and abs(below.acceleration) < 1e-9 * G
    theta = deg(1.05 * 0.5)
    above = incline(theta, rotation_locked=True, mu_s=0.5, duration=0.02)
    th = math.radians(theta)
    assert above.regime == "slide"
    assert above.acceleration == pytest.approx(G * (math.sin(th) - 0.5 * math.cos(th)),
                                               rel=1e-9)


def test_block_slides_at_the_dynamic_coefficient_above_the_resticking_speed():
    r = incline(45.0, rotation_locked=True, mu_s=0.5, mu_d=0.4, duration=0.06)
    th = math.radians(45.0)
    assert r.run.v[-1, 0] > 2.0 * r.resticking_speed      # the fit window is continuous sliding
    assert r.acceleration == pytest.approx(G * (math.sin(th) - 0.4 * math.cos(th)), rel=1e-6)


def test_released_from_an_empty_spring_a_block_below_the_friction_angle_can_slip():
    # tanθ = 0.4 < μ_s = 0.5, but the spring released from zero overshoots (damping ratio 0.22:
    # peak ≈ 1.5 × mg sinθ = 0.6 mg cosθ > μ_s mg cosθ), slips, and μ_d = 0.3 < 0.4 keeps it going
    gentle = incline(deg(0.4), rotation_locked=True, mu_s=0.5, mu_d=0.3, duration=0.02)
    dropped = incline(deg(0.4), rotation_locked=True, mu_s=0.5, mu_d=0.3, duration=0.02,
                      preload=False)
    assert gentle.regime == "stick" and dropped.regime == "slide"


def test_free_sphere_rolls_without_slipping_at_five_sevenths_g_sin_theta():
    theta = 30.0
    r = incline(theta, rotation_locked=False, mu_s=0.5, duration=0.03)
    th = math.radians(theta)
    assert r.regime == "roll"
    assert r.acceleration == pytest.approx(5 / 7 * G * math.sin(th), rel=5e-3)
    # lever a' = a - δ/2: m dv/dt = mg sinθ - F, I dω/dt = F a', dv/dt = a' dω/dt
    # => dv/dt = g sinθ / (1 + I/(m a'²)), I = (2/5) m a²
    pc = r.run.contact
    a_p = pc.a - 0.5 * pc.m * G * math.cos(th) / pc.k_n
    assert r.acceleration == pytest.approx(G * math.sin(th) / (1 + 0.4 * (pc.a / a_p) ** 2),
                                           rel=1e-4)
    assert r.run.v[-1, 0] / (r.run.omega[-1, 1] * a_p) == pytest.approx(1.0, abs=1e-3)
    # static friction used: (2/7) mg sinθ of μ_s mg cosθ available
    assert np.all(np.linalg.norm(r.run.f_t, axis=1) <= 0.5 * r.run.load * (1 + 1e-12))


def test_free_sphere_slips_above_seven_halves_mu_s():
    mu = 0.2
    below = incline(deg(0.95 * 3.5 * mu), rotation_locked=False, mu_s=mu, duration=0.02)
    theta = deg(1.05 * 3.5 * mu)
    above = incline(theta, rotation_locked=False, mu_s=mu, duration=0.02)
    th = math.radians(theta)
    assert below.regime == "roll" and above.regime == "slip"
    assert above.acceleration == pytest.approx(G * (math.sin(th) - mu * math.cos(th)), rel=1e-9)
    # spin-up by the friction torque μ mg cosθ a' on I = (2/5) m a²
    pc = above.run.contact
    a_p = pc.a - 0.5 * pc.m * G * math.cos(th) / pc.k_n
    half = above.run.t >= 0.5 * above.run.t[-1]
    alpha = np.polyfit(above.run.t[half], above.run.omega[half, 1], 1)[0]
    assert alpha == pytest.approx(mu * pc.m * G * math.cos(th) * a_p / pc.I, rel=1e-9)


def test_incline_theory_thresholds_and_sweep():
    # tan 10° = 0.18 and tan 16° = 0.29 are below μ_s = 0.3 (stick); tan 40° = 0.84 above it
    a = incline_theory([10.0, 16.0, 40.0], mu_s=0.3, mu_d=0.25, rotation_locked=True)
    assert a[0] == 0.0 and a[1] == 0.0
    s = incline_sweep([30.0], mu_s=0.3, mu_d=0.3, duration=0.01)
    assert s.friction_angle == pytest.approx(math.degrees(math.atan(0.3)))
    assert s.rolling_limit == pytest.approx(math.degrees(math.atan(1.05)))
    th = math.radians(30.0)
    assert s.block[0] == pytest.approx(G * (math.sin(th) - 0.3 * math.cos(th)), rel=1e-9)
    assert s.sphere[0] == pytest.approx(5 / 7 * G * math.sin(th), rel=5e-3)
    assert a[2] == pytest.approx(G * (math.sin(math.radians(40)) - 0.25 * math.cos(
        math.radians(40))))


def test_rolling_resistance_stops_a_rolling_sphere():
    r = rolling_resistance_stop(0.05, mu_r=0.1)
    assert r.theory_time == pytest.approx(0.05 / (5 / 7 * 0.1 * G))
    assert r.theory_distance == pytest.approx(0.05**2 / (10 / 7 * 0.1 * G))
    assert r.stop_time == pytest.approx(r.theory_time, rel=5e-3)
    assert r.stop_distance == pytest.approx(r.theory_distance, rel=5e-3)
    # lever a' for friction, L = a for the rolling torque μ_r mg a:
    # (I + m a'²) dω/dt = -μ_r mg a, dv/dt = a' dω/dt
    pc = r.run.contact
    a_p = pc.a - 0.5 * pc.m * G / pc.k_n
    decel = a_p * 0.1 * pc.m * G * pc.a / (pc.I + pc.m * a_p**2)
    assert r.deceleration == pytest.approx(decel, rel=1e-3)
    # friction never reaches its limit while it slows down: it rolls, it does not slide
    # (the contact point only moves elastically with the tangential spring)
    moving = r.run.t < 0.8 * r.stop_time
    assert np.all(np.linalg.norm(r.run.f_t[moving], axis=1) < 0.5 * r.run.load[moving])


def test_torsion_resistance_decays_a_spin_about_the_normal():
    r = torsion_spin_down(10.0, mu_o=0.1)
    pc = r.run.contact
    assert r.theory_deceleration == pytest.approx(2.5 * 0.1 * G / pc.a)
    assert r.angular_deceleration == pytest.approx(r.theory_deceleration, rel=1e-6)
    assert r.stop_time == pytest.approx(r.theory_time, rel=5e-3)
    assert np.max(np.abs(r.run.omega[:, :2])) < 1e-12     # a pure spin stays a pure spin


def test_time_step_beyond_the_critical_value_is_refused():
    pc = plane_contact()
    with pytest.raises(UnstableTimeStepError, match="omega_max"):
        plane_contact(dt=1.1 * pc.dt_critical)
    assert plane_contact(dt=1.1 * pc.dt_critical, allow_unstable=True).stability_number > 2.0
    assert pc.stability_number == pytest.approx(pc.omega_max * pc.dt)
    with pytest.raises(ValueError, match="theta_deg"):
        incline(95.0, rotation_locked=True)
