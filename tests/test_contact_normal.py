"""Normal contact laws against theory: collisions stepped with dem_edu.integrate, Luding's
lines from the piecewise formulas, and a plain-Python loop of Luding's rules.

Theory used below (all derived here, never read off the code's output):

* Linear spring-dashpot, relative coordinate m* δ'' = -kδ - γδ', δ(0) = 0, δ'(0) = v:
  δ = (v/ω) e^{-ηt} sin ωt with η = γ/(2m*), ω = sqrt(k/m* - η²). The contact ends at
  t_c = π/ω with δ'(t_c) = -v e^{-ηπ/ω}: e = exp(-ηπ/ω).
* The same with f clipped at 0: f = -m*δ'' ∝ e^{-ηt} sin(ωt + 2χ), χ = atan(η/ω), so the force
  ends at ωt_f = π - 2χ with δ' = -v e^{-ηt_f} (from δ' = (v ω0/ω) e^{-ηt} cos(ωt + χ) and
  cos(π - χ) = -ω/ω0): e = exp(-η(π - 2χ)/ω); the free flight that follows lasts
  δ(t_f)/|δ'(t_f)| = sin(2χ)/ω.
* Hertz, elastic: m* δ'' = -Kδ^{3/2}, K = (4/3)E* sqrt(R*): energy gives
  δ_max = (5m*v²/(4K))^{2/5} = (15 m* v²/(16 E* sqrt(R*)))^{2/5}, f_max = K δ_max^{3/2},
  t_c = 2 (δ_max/v) ∫_0^1 (1 - x^{5/2})^{-1/2} dx (the integral by quadrature here).
* Luding: virgin loading k1δ; after loading to δ_max < δ*: k2 = k1 + (kp - k1)δ_max/δ*,
  δ* = kp/(kp - k1) φ_f 2R*, zero force at δ0 = (1 - k1/k2)δ_max, the k2 line meets -kcδ at
  δ_min = (k2 - k1)/(k2 + kc) δ_max (solve k2(δ - δ0) = -kcδ).
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from scipy.integrate import quad
from scipy.optimize import brentq

from dem_edu.contact import (
    HertzNormal,
    LinearNormal,
    LudingNormal,
    NormalForce,
    hertz_alpha_from_restitution,
    hertz_force,
    linear_force,
    luding_branches,
    luding_force,
    overlap_path,
    pair_geometry,
    trace_force,
    wall_geometry,
)
from dem_edu.integrate import integrate

# --------------------------------------------------------------------------------------------
# A head-on two-sphere collision, stepped with the package's integrator (test helper)
# --------------------------------------------------------------------------------------------


def collide(law, *, m_i=2e-3, m_j=3e-3, a_i=1e-3, a_j=1.5e-3, speed=0.5, dt, t_c_guess,
            method="velocity_verlet"):
    """Two spheres on the x axis approach at relative speed ``speed``; returns the measured
    restitution, contact time (duration of δ > 0, crossings interpolated), δ_max, f_max and
    the total momentum before/after. The force is applied +f n to i and -f n to j."""
    R_star = a_i * a_j / (a_i + a_j)
    m_star = m_i * m_j / (m_i + m_j)
    gap = 0.25 * speed * dt  # contact starts inside the first step
    x0 = np.array([[a_i + a_j + gap], [0.0]])
    v0 = np.array([[-speed * m_j / (m_i + m_j)], [speed * m_i / (m_i + m_j)]])
    masses = np.array([[m_i], [m_j]])
    memory = {"history": law.initial_history(1)}  # updated once per step (one evaluation)

    def accel(x, v, t):
        g = pair_geometry(x[:1], x[1:], v[:1], v[1:], a_i, a_j)
        res = law.force(g.delta, g.delta_dot, R_star=R_star, m_star=m_star,
                        history=memory["history"])
        memory["history"] = res.history
        force = res.f[:, None] * g.n
        return np.concatenate([force, -force]) / masses

    n_steps = int(math.ceil(2.0 * t_c_guess / dt)) + 2
    traj = integrate(accel, x0, v0, dt, n_steps, method)
    delta = a_i + a_j - (traj.x[:, 0, 0] - traj.x[:, 1, 0])
    inside = np.flatnonzero(delta > 0)
    k0, k1 = inside[0], inside[-1]
    assert k1 < n_steps, "the run ended before the spheres separated"
    t_in = traj.t[k0 - 1] + dt * (-delta[k0 - 1]) / (delta[k0] - delta[k0 - 1])
    t_out = traj.t[k1] + dt * delta[k1] / (delta[k1] - delta[k1 + 1])
    v_rel = traj.v[:, 0, 0] - traj.v[:, 1, 0]
    g = delta.clip(min=0.0)
    f_max = float(np.max(np.abs(traj.a[:, 0, 0]) * m_i))
    p = (traj.v[:, :, 0] * masses[:, 0]).sum(axis=1)
    return dict(e=-v_rel[-1] / v_rel[0], t_c=t_out - t_in, delta_max=float(g.max()),
                f_max=f_max, p0=p[0], p1=p[-1])


M_I, M_J = 2e-3, 3e-3
M_STAR = M_I * M_J / (M_I + M_J)


def linear_theory(k, gamma, clip):
    eta = gamma / (2 * M_STAR)
    omega = math.sqrt(k / M_STAR - eta**2)
    if clip == "none":
        return math.exp(-eta * math.pi / omega), math.pi / omega
    chi = math.atan(eta / omega)
    return (math.exp(-eta * (math.pi - 2 * chi) / omega),
            (math.pi - 2 * chi + math.sin(2 * chi)) / omega)


# --------------------------------------------------------------------------------------------
# Geometry and sign convention
# --------------------------------------------------------------------------------------------

def test_pair_geometry_sign_convention_against_a_loop():
    rng = np.random.default_rng(1)
    r_i, r_j = rng.normal(size=(20, 3)), rng.normal(size=(20, 3))
    v_i, v_j = rng.normal(size=(20, 3)), rng.normal(size=(20, 3))
    a_i, a_j = rng.uniform(0.5, 1.0, 20), rng.uniform(0.5, 1.0, 20)
    g = pair_geometry(r_i, r_j, v_i, v_j, a_i, a_j)
    for m in range(20):
        d = r_i[m] - r_j[m]
        dist = math.sqrt(sum(c * c for c in d))
        n = d / dist
        assert np.allclose(g.n[m], n)
        assert g.delta[m] == pytest.approx(a_i[m] + a_j[m] - dist)
        assert g.delta_dot[m] == pytest.approx(-float(np.dot(v_i[m] - v_j[m], n)))
        assert g.distance[m] == pytest.approx(dist)


def test_approach_has_positive_overlap_rate_and_n_points_from_j_to_i():
    # i to the right of j, moving left: approaching
    g = pair_geometry([[1.0, 0.0]], [[0.0, 0.0]], [[-1.0, 0.0]], [[0.0, 0.0]], 0.6, 0.6)
    assert g.n.tolist() == [[1.0, 0.0]] and g.delta[0] == pytest.approx(0.2)
    assert g.delta_dot[0] == pytest.approx(1.0)
    with pytest.raises(ValueError, match="coincident"):
        pair_geometry([[1.0, 1.0]], [[1.0, 1.0]], [[0.0, 0.0]], [[0.0, 0.0]], 1.0, 1.0)


def test_wall_geometry():
    g = wall_geometry([[0.3, 0.9], [2.0, 1.5]], [[0.0, -2.0], [1.0, 0.0]], 1.0, [0.0, 0.0],
                      [0.0, 2.0])
    assert g.n.tolist() == [[0.0, 1.0], [0.0, 1.0]]
    assert g.delta.tolist() == pytest.approx([0.1, -0.5])
    assert g.delta_dot.tolist() == pytest.approx([2.0, 0.0])
    with pytest.raises(ValueError, match="normal"):
        wall_geometry([[0.0, 0.0]], [[0.0, 0.0]], 1.0, [0.0, 0.0], [0.0, 0.0])


# --------------------------------------------------------------------------------------------
# Linear spring-dashpot
# --------------------------------------------------------------------------------------------

def test_linear_force_values_and_no_contact():
    law = LinearNormal(k=100.0, gamma=2.0)
    f = linear_force(np.array([0.01, 0.01, 0.0, -0.1]), np.array([0.5, -1.0, 1.0, 1.0]), law).f
    assert f.tolist() == pytest.approx([100 * 0.01 + 2 * 0.5, 100 * 0.01 - 2.0, 0.0, 0.0])
    clipped = LinearNormal(k=100.0, gamma=2.0, clip="attractive")
    assert linear_force(0.01, -1.0, clipped).f == pytest.approx(0.0)
    assert linear_force(0.01, 0.5, clipped).f == pytest.approx(2.0)


@pytest.mark.parametrize("clip", ["none", "attractive"])
def test_linear_collision_restitution_and_contact_time(clip):
    k, gamma = 2.0e3, 0.66  # e ≈ 0.5 without clipping (η ≈ 275 1/s, ω ≈ 1261 rad/s)
    e, t_c = linear_theory(k, gamma, clip)
    r = collide(LinearNormal(k, gamma, clip), dt=t_c / 1000, t_c_guess=t_c)
    assert r["e"] == pytest.approx(e, rel=2e-3)
    assert r["t_c"] == pytest.approx(t_c, rel=2e-3)
    assert r["p1"] == pytest.approx(r["p0"], abs=1e-15)  # equal and opposite forces


def test_clipping_raises_restitution_and_shortens_the_force():
    k, gamma = 2.0e3, 0.66
    e_none, t_c = linear_theory(k, gamma, "none")
    r_none = collide(LinearNormal(k, gamma, "none"), dt=t_c / 500, t_c_guess=t_c)
    r_clip = collide(LinearNormal(k, gamma, "attractive"), dt=t_c / 500, t_c_guess=t_c)
    assert r_clip["e"] > r_none["e"] + 0.03
    assert r_clip["t_c"] < r_none["t_c"]
    assert r_none["e"] == pytest.approx(e_none, rel=3e-3)


def test_linear_collision_converges_as_dt_shrinks():
    k, gamma = 2.0e3, 0.66
    e, t_c = linear_theory(k, gamma, "none")
    errors_e, errors_t = [], []
    for n in (25, 50, 100, 200, 400):
        r = collide(LinearNormal(k, gamma), dt=t_c / n, t_c_guess=t_c)
        errors_e.append(abs(r["e"] - e) / e)
        errors_t.append(abs(r["t_c"] - t_c) / t_c)
    assert all(b < a for a, b in zip(errors_e, errors_e[1:], strict=False)), errors_e
    assert errors_e[-1] < 2e-3 and max(errors_t[-2:]) < 2e-3
    # at least first order: halving Δt at least nearly halves the error in e
    order = np.polyfit(np.log([25, 50, 100, 200, 400]), np.log(errors_e), 1)[0]
    assert order < -0.9


# --------------------------------------------------------------------------------------------
# Hertz
# --------------------------------------------------------------------------------------------

def hertz_theory(E_star, R_star, m_star, v):
    K = 4.0 / 3.0 * E_star * math.sqrt(R_star)
    dmax = (5.0 * m_star * v**2 / (4.0 * K)) ** 0.4
    integral = quad(lambda x: (1.0 - x**2.5) ** -0.5, 0.0, 1.0)[0]
    return dmax, K * dmax**1.5, 2.0 * dmax / v * integral


def test_hertz_force_value():
    law = HertzNormal(E_star=1e8, alpha=0.5)
    R, m, d, dd = 1e-3, 1e-3, 1e-5, 0.2
    K = 4 / 3 * 1e8 * math.sqrt(R)
    expected = K * d**1.5 + 0.5 * math.sqrt(m * K) * d**0.25 * dd
    assert hertz_force(d, dd, law, R_star=R, m_star=m).f == pytest.approx(expected)
    assert hertz_force(-d, dd, law, R_star=R, m_star=m).f == 0.0
    with pytest.raises(ValueError, match="m_star"):
        hertz_force(d, dd, law, R_star=R)


def test_hertz_elastic_impact_against_hertz_theory():
    E_star, a_i, a_j, v = 1.0e8, 1e-3, 1.5e-3, 0.5
    R_star = a_i * a_j / (a_i + a_j)
    dmax, fmax, t_c = hertz_theory(E_star, R_star, M_STAR, v)
    r = collide(HertzNormal(E_star), dt=t_c / 1000, t_c_guess=t_c, speed=v)
    assert r["delta_max"] == pytest.approx(dmax, rel=1e-4)
    assert r["f_max"] == pytest.approx(fmax, rel=1e-3)
    assert r["t_c"] == pytest.approx(t_c, rel=2e-3)
    assert r["e"] == pytest.approx(1.0, abs=2e-3)


@pytest.mark.parametrize("speed", [0.1, 2.0])
def test_hertz_damping_restitution_is_independent_of_speed(speed):
    # α = -sqrt(5) ln e/sqrt(ln² e + π²) for e = 0.5, written out: the law should give e = 0.5
    L = math.log(0.5)
    alpha = -math.sqrt(5) * L / math.sqrt(L * L + math.pi**2)
    law = HertzNormal(1.0e8, alpha)
    t_c = hertz_theory(1.0e8, 6e-4, M_STAR, speed)[2] * 1.2
    r = collide(law, dt=t_c / 1000, t_c_guess=t_c, speed=speed)
    assert r["e"] == pytest.approx(0.5, rel=5e-3)


@pytest.mark.parametrize("speed", [0.1, 2.0])
def test_clipped_hertz_damping_from_the_package_gives_the_requested_e(speed):
    # α for the clipped law comes from the package's scaled-collision solve (scipy); measured
    # here with velocity Verlet on the dimensional problem, at two speeds
    alpha = hertz_alpha_from_restitution(0.5, clip="attractive")
    law = HertzNormal(1.0e8, alpha, clip="attractive")
    t_c = hertz_theory(1.0e8, 6e-4, M_STAR, speed)[2] * 1.2
    r = collide(law, dt=t_c / 1000, t_c_guess=t_c, speed=speed)
    assert r["e"] == pytest.approx(0.5, rel=5e-3)
    # the unclipped closed form would have missed: the same α without the clip gives less
    assert collide(HertzNormal(1.0e8, alpha), dt=t_c / 1000, t_c_guess=t_c,
                   speed=speed)["e"] < 0.48


# --------------------------------------------------------------------------------------------
# Luding's adhesive elasto-plastic law
# --------------------------------------------------------------------------------------------

K1, KP, KC, PHI, R = 1.0e4, 5.0e4, 2.0e3, 0.05, 1.0e-3
D_STAR = KP / (KP - K1) * PHI * 2 * R          # 1.25e-4 m
LAW = LudingNormal(k1=K1, kp=KP, kc=KC, phi_f=PHI)


def k2_of(dmax):
    return KP if dmax >= D_STAR else K1 + (KP - K1) * dmax / D_STAR


def test_virgin_loading_follows_k1():
    path = overlap_path([0.0, 0.8 * D_STAR], 50)
    tr = trace_force(LAW, path, R_star=R)
    assert tr.f == pytest.approx(K1 * path, rel=1e-12, abs=1e-15)
    assert tr.history == pytest.approx(path)        # memory = δ on virgin loading


def test_unloading_line_zero_at_delta0_and_largest_attraction():
    dmax = 0.6 * D_STAR
    k2 = k2_of(dmax)
    delta0 = (1 - K1 / k2) * dmax
    delta_min = (k2 - K1) / (k2 + KC) * dmax
    path = np.concatenate([overlap_path([0.0, dmax], 40),
                           np.array([delta0, delta_min]), overlap_path([delta_min, 0.0], 40)])
    tr = trace_force(LAW, path, R_star=R)
    i0 = 41
    assert abs(tr.f[i0]) < 1e-12 * K1 * dmax
    assert tr.f[i0 + 1] == pytest.approx(-KC * delta_min, rel=1e-9)
    assert tr.f.min() == pytest.approx(-KC * delta_min, rel=1e-9)
    # memory unchanged down to δ_min, then lowered on the attractive branch
    assert tr.history[i0 + 1] == pytest.approx(dmax)
    assert np.all(np.diff(tr.history[i0 + 2:-1]) < 0)
    assert tr.f[-1] == 0.0 and tr.history[-1] == 0.0   # δ = 0: contact over, memory reset
    b = luding_branches(dmax, LAW, R_star=R)
    assert (b.k2, b.delta0, b.delta_min, b.f_min) == pytest.approx(
        (k2, delta0, delta_min, -KC * delta_min))


def test_unload_and_reload_on_the_same_line_then_k1_past_delta_max():
    d1 = 0.5 * D_STAR
    k2 = k2_of(d1)
    path = overlap_path([0.0, d1, 0.7 * d1, d1, 1.4 * d1], 50)
    tr = trace_force(LAW, path, R_star=R)
    down, up = slice(50, 101), slice(100, 151)
    assert tr.f[down] == pytest.approx(k2 * (path[down] - (1 - K1 / k2) * d1), rel=1e-10)
    assert tr.f[up] == pytest.approx(k2 * (path[up] - (1 - K1 / k2) * d1), rel=1e-10)
    assert tr.f[150:] == pytest.approx(K1 * path[150:], rel=1e-10)
    # memory grows only on loading past the old maximum
    assert np.all(tr.history[50:151] == tr.history[50])
    assert np.all(np.diff(tr.history[150:]) > 0)
    assert np.all(np.diff(tr.history) >= 0)


def test_branches_meet_at_delta_star_and_delta0():
    path = overlap_path([0.0, 2 * D_STAR, 0.0], 800)
    tr = trace_force(LAW, path, R_star=R)
    step = path[1] - path[0]
    jumps = np.abs(np.diff(tr.f))
    assert jumps.max() <= max(KP, KC) * step * (1 + 1e-9)      # no jump anywhere
    # the kp line past δ* passes through (δ*, k1 δ*)
    beyond = (path > D_STAR) & (np.arange(path.size) <= 800)
    delta0_star = (1 - K1 / KP) * D_STAR
    assert tr.f[beyond] == pytest.approx(KP * (path[beyond] - delta0_star), rel=1e-10)
    assert KP * (D_STAR - delta0_star) == pytest.approx(K1 * D_STAR)
    assert tr.history.max() == pytest.approx(D_STAR)            # memory capped at δ*


def test_attractive_branch_lowers_memory_consistently_not_with_a_frozen_k2():
    # From δ_max = δ* (k2 = kp), pull below δ_min. MercuryDPM freezes k2 = kp and sets
    # δ_max = (kp + kc)/(kp - k1) δ, which lies below δ*, where k2 is no longer kp: the point
    # (δ, -kc δ) is then off the recomputed line. The law's memory keeps it on the line.
    delta_min = (KP - K1) / (KP + KC) * D_STAR
    d = 0.9 * delta_min
    f, dmax = luding_force([d], [0.0], [D_STAR], LAW, R_star=R)
    assert f[0] == pytest.approx(-KC * d)
    m = brentq(lambda m: (k2_of(m) - K1) / (k2_of(m) + KC) * m - d, d, D_STAR)
    assert dmax[0] == pytest.approx(m, rel=1e-10)
    assert k2_of(m) * (d - (1 - K1 / k2_of(m)) * m) == pytest.approx(-KC * d, rel=1e-9)
    m_frozen = (KP + KC) / (KP - K1) * d
    off = k2_of(m_frozen) * (d - (1 - K1 / k2_of(m_frozen)) * m_frozen) + KC * d
    assert abs(off) > 1e-3 * KC * d
    f_again, dmax_again = luding_force([d], [0.0], dmax, LAW, R_star=R)
    assert f_again[0] == pytest.approx(-KC * d, rel=1e-9)
    assert dmax_again[0] == pytest.approx(dmax[0], rel=1e-12)


def test_reversal_on_the_attractive_branch_is_continuous():
    dmax = 0.6 * D_STAR
    delta_min = (k2_of(dmax) - K1) / (k2_of(dmax) + KC) * dmax
    d_a = 0.5 * delta_min
    path = np.concatenate([overlap_path([0.0, dmax, d_a], 200),
                           d_a + np.array([1e-10, 2e-10])])
    tr = trace_force(LAW, path, R_star=R)
    # the lowered memory m solves (k2(m) - k1)/(k2(m) + kc) m = d_a (independent root find)
    m = brentq(lambda m: (k2_of(m) - K1) / (k2_of(m) + KC) * m - d_a, d_a, dmax)
    assert tr.history[400] == pytest.approx(m, rel=1e-9)
    # reloading from (d_a, -kc d_a) leaves along the k2(m) line: no jump in force
    assert tr.f[401] - tr.f[400] == pytest.approx(k2_of(m) * 1e-10, rel=1e-3)


def test_plastic_impact_restitution_is_sqrt_k1_over_k2():
    """Luding's elasto-plastic impact (kc = 0, γ = 0), stepped with velocity Verlet.

    Loading on k1 stores m* v²/2 = k1 δ_max²/2; unloading on k2 returns
    k2 (δ_max - δ0)²/2 = (k1 δ_max)²/(2 k2), so e² = k1/k2 with k2 = k2(δ_max) (Luding 2008).
    Duration of δ > 0: a quarter period on k1, a quarter period on k2, then free flight over
    δ0 = (1 - k1/k2) δ_max at speed e v.
    """
    k1, kp, phi = 1.0e4, 5.0e4, 0.2
    law = LudingNormal(k1=k1, kp=kp, kc=0.0, phi_f=phi)
    v, R_star = 0.5, 6e-4
    dmax = v * math.sqrt(M_STAR / k1)
    d_star = kp / (kp - k1) * phi * 2 * R_star
    assert dmax < d_star
    k2 = k1 + (kp - k1) * dmax / d_star
    e = math.sqrt(k1 / k2)
    t_c = 0.5 * math.pi * (math.sqrt(M_STAR / k1) + math.sqrt(M_STAR / k2)) + (
        (1 - k1 / k2) * dmax / (e * v))
    r = collide(law, dt=t_c / 2000, t_c_guess=t_c, speed=v)
    assert r["delta_max"] == pytest.approx(dmax, rel=1e-4)
    assert r["e"] == pytest.approx(e, rel=2e-3)
    assert r["t_c"] == pytest.approx(t_c, rel=2e-3)
    assert r["p1"] == pytest.approx(r["p0"], abs=1e-15)


def test_closed_loop_dissipates_the_polygon_area():
    """Load to d1, pull to d_a (past δ_min), reload to d1: ∮ f dδ = the loop polygon's area.

    Vertices: (d1, k1 d1) → along k2 to (δ_min, -kc δ_min) → along -kc δ to (d_a, -kc d_a) →
    along k2(m) (m the lowered memory) to (m, k1 m) → along k1 back to (d1, k1 d1).
    """
    d1 = 0.6 * D_STAR
    k2 = k2_of(d1)
    dmin = (k2 - K1) / (k2 + KC) * d1
    d_a = 0.4 * dmin
    m = brentq(lambda m: (k2_of(m) - K1) / (k2_of(m) + KC) * m - d_a, d_a, d1)
    xs = np.array([d1, dmin, d_a, m])
    ys = np.array([K1 * d1, -KC * dmin, -KC * d_a, K1 * m])
    area = 0.5 * abs(np.dot(xs, np.roll(ys, -1)) - np.dot(ys, np.roll(xs, -1)))
    path = overlap_path([0.0, d1, d_a, d1], 1000)
    tr = trace_force(LAW, path, R_star=R)
    cycle = slice(1000, None)
    work = np.sum(0.5 * (tr.f[cycle][1:] + tr.f[cycle][:-1]) * np.diff(path[cycle]))
    assert work == pytest.approx(area, rel=2e-3)
    assert tr.f[-1] == pytest.approx(K1 * d1)                    # back on the loading line


def test_elastic_limit_kp_equals_k1():
    law = LudingNormal(k1=K1, kp=K1, kc=KC, phi_f=PHI)
    path = overlap_path([0.0, 1e-4, 2e-5, 3e-4, 0.0, -1e-5], 100)
    with warnings.catch_warnings(), np.errstate(all="raise"):
        warnings.simplefilter("error")
        tr = trace_force(law, path, R_star=R)
    assert np.all(np.isfinite(tr.f)) and np.all(np.isfinite(tr.history))
    assert tr.f == pytest.approx(K1 * path.clip(min=0.0), rel=1e-12, abs=1e-15)


def test_dashpot_adds_gamma_delta_dot_and_result_unpacks():
    law = LudingNormal(k1=K1, kp=KP, kc=KC, phi_f=PHI, gamma=3.0)
    res = luding_force([1e-5, 1e-5], [0.2, -0.2], [0.0, 0.0], law, R_star=R)
    assert isinstance(res, NormalForce)
    f, dmax = res
    assert f.tolist() == pytest.approx([K1 * 1e-5 + 0.6, K1 * 1e-5 - 0.6])
    assert dmax.tolist() == pytest.approx([1e-5, 1e-5])
    assert res.delta_max is res.history


def luding_scalar(delta, delta_dot, delta_max, k1, kp, kc, phi_f, gamma, R_star):
    """Luding's rules for one contact, written plainly (lowering by an independent root find)."""
    if delta <= 0:
        return 0.0, 0.0
    d_star = math.inf if kp == k1 else kp / (kp - k1) * phi_f * 2 * R_star

    def k2(m):
        return kp if m >= d_star else k1 + (kp - k1) * m / d_star

    if delta > delta_max:
        delta_max = min(delta, d_star)
    f = k2(delta_max) * (delta - (1 - k1 / k2(delta_max)) * delta_max)
    if f < -kc * delta:
        f = -kc * delta

        def g(m):
            return (k2(m) - k1) / (k2(m) + kc) * m - delta

        delta_max = brentq(g, delta, delta_max, xtol=1e-300, rtol=1e-14)
    return f + gamma * delta_dot, delta_max


def test_vectorised_law_agrees_with_a_scalar_loop():
    rng = np.random.default_rng(7)
    M, n = 30, 120
    law = LudingNormal(k1=K1, kp=KP, kc=KC, phi_f=PHI, gamma=0.5)
    R_star = rng.uniform(0.5e-3, 2e-3, M)
    # random walks in overlap that load, unload, pull and leave contact
    steps = rng.normal(scale=0.08 * D_STAR, size=(n, M))
    path = np.cumsum(steps, axis=0) + 0.3 * D_STAR
    rate = rng.normal(size=(n, M)) * 0.01
    hist = np.zeros(M)
    ref_hist = [0.0] * M
    for k in range(n):
        f, hist = luding_force(path[k], rate[k], hist, law, R_star=R_star)
        for c in range(M):
            f_ref, ref_hist[c] = luding_scalar(path[k, c], rate[k, c], ref_hist[c], K1, KP, KC,
                                               PHI, 0.5, R_star[c])
            assert f[c] == pytest.approx(f_ref, rel=1e-9, abs=1e-12)
            assert hist[c] == pytest.approx(ref_hist[c], rel=1e-9, abs=1e-18)
    assert (path < 0).any() and (hist > 0).any()


# --------------------------------------------------------------------------------------------
# Bad input
# --------------------------------------------------------------------------------------------

@pytest.mark.parametrize("kwargs, name", [
    (dict(k1=-1.0, kp=2.0), "k1"),
    (dict(k1=2.0, kp=1.0), "kp"),
    (dict(k1=1.0, kp=2.0, kc=-1.0), "kc"),
    (dict(k1=1.0, kp=2.0, phi_f=1.5), "phi_f"),
    (dict(k1=1.0, kp=2.0, phi_f=-0.1), "phi_f"),
    (dict(k1=1.0, kp=2.0, gamma=-1.0), "gamma"),
])
def test_luding_bad_parameters(kwargs, name):
    with pytest.raises(ValueError, match=rf"^{name} = .* not allowed"):
        LudingNormal(**kwargs)


def test_linear_and_hertz_bad_parameters():
    with pytest.raises(ValueError, match=r"k = -1.0 is not allowed.*> 0"):
        LinearNormal(k=-1.0)
    with pytest.raises(ValueError, match=r"gamma = -0.5 is not allowed.*\[0, inf\]"):
        LinearNormal(k=1.0, gamma=-0.5)
    with pytest.raises(ValueError, match="clip = 'half'.*'none', 'attractive'"):
        LinearNormal(k=1.0, clip="half")
    with pytest.raises(ValueError, match="E_star"):
        HertzNormal(E_star=0.0)
    with pytest.raises(ValueError, match="waypoints"):
        overlap_path([1.0])
