"""The computations behind three lesson notes: the measured δ_max of a damped linear impact
(first order in Δt, ηΔt), Luding's force range above δ*, and the sign of the seed's
tangential dashpot."""

from __future__ import annotations

import math

import numpy as np

from dem_edu.contact.accuracy import max_overlap_accuracy
from dem_edu.contact.demos import dashpot_sign
from dem_edu.contact.normal import LudingNormal, luding_force_bounds, overlap_path, trace_force


def test_max_overlap_is_high_by_eta_dt():
    # the first step misses half the dashpot's jump: v0 -> v0 (1 + eta dt), delta_max with it
    e, t_c = 0.5, 1e-4
    eta = -math.log(e) / t_c
    acc = max_overlap_accuracy(e, (100, 200, 400), t_c=t_c)
    assert np.allclose(acc.predicted, eta * t_c / np.array([100, 200, 400]), rtol=1e-12)
    assert np.all(np.abs(acc.error / acc.predicted - 1.0) <= 0.02)
    assert abs(acc.error[0] / acc.error[2] - 4.0) <= 0.1        # first order: halves with dt


def test_max_overlap_without_dashpot_is_second_order():
    acc = max_overlap_accuracy(1.0, (50, 100))
    assert np.all(np.abs(acc.error) <= (math.pi / acc.steps_per_contact) ** 2)


def test_luding_force_exceeds_k1_delta_beyond_delta_star():
    law = LudingNormal(k1=1.0e5, kp=5.0e5, kc=2.0e4, phi_f=0.05)
    R = 1e-3
    d_star = law.kp / (law.kp - law.k1) * law.phi_f * 2 * R            # 1.25e-4 m
    assert abs(float(law.delta_star(R)) - d_star) <= 1e-15
    tr = trace_force(law, overlap_path([0.0, 2 * d_star], n_per_segment=100), R_star=R)
    f_end = tr.f[-1]
    want = (law.kp + law.k1) * d_star                                 # kp(2δ* - φ_f 2R*)
    assert abs(f_end / want - 1.0) <= 1e-12
    assert f_end > law.k1 * 2 * d_star                                # above k1 δ
    lo, hi = luding_force_bounds(np.array([0.5 * d_star, 2 * d_star]), law, R_star=R)
    assert abs(hi[0] - law.k1 * 0.5 * d_star) <= 1e-9 and abs(hi[1] - want) <= 1e-9
    assert np.allclose(lo, -law.kc * np.array([0.5 * d_star, 2 * d_star]))
    elastic = LudingNormal(k1=1.0e5, kp=1.0e5, kc=0.0)
    _, hi_e = luding_force_bounds(np.array([1e-3]), elastic, R_star=R)
    assert abs(hi_e[0] - 100.0) <= 1e-12


def test_dashpot_sign_takes_or_feeds_energy():
    m, k, g = 1.0e-3, 2.0e3, 0.28
    eta = g / (2 * m)
    period = 2 * math.pi / math.sqrt(k / m - eta**2)
    for sign, rate in (("package", -g / m), ("seed", +g / m)):
        r = dashpot_sign(sign, mass=m, k_t=k, gamma_t=g, dt=2.5e-6, n_steps=1800, load=10.0)
        assert r.rate == rate and not r.sliding.any()
        i = int(round(period / r.dt))
        # theory of the continuous contact, E(T) = E(0) exp(-+gamma T/m), to O(k dt/gamma)
        assert abs(r.energy[i] / r.energy[0] / math.exp(rate * r.t[i]) - 1.0) <= 0.03
    seed = dashpot_sign("seed")
    assert seed.energy[-1] > 10 * seed.energy[0] and seed.sliding.any()   # breaks loose
    assert np.all(np.abs(seed.f_t) <= seed.mu_s * seed.load * (1 + 1e-12))
    ok = dashpot_sign("package")
    assert ok.energy[-1] < 0.01 * ok.energy[0] and not ok.sliding.any()
