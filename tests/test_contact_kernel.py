"""The per-step contact kernel: the vectorised kinematics and forces against a contact-by-contact
reference written here from the equations (loops are allowed in tests), per-contact parameters
against the same law built one contact at a time, species tables, 2-D padding, the trial state,
and bad input refused when a model or table is built."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dem_edu.contact.geometry import pair_constants
from dem_edu.contact.model import ContactModel, kinematics, wall_kinematics
from dem_edu.contact.normal import HertzNormal, LinearNormal, LudingNormal
from dem_edu.contact.species import pair_type, species_table
from dem_edu.contact.tangential import (
    MindlinFriction,
    RollingResistance,
    TangentialFriction,
    TorsionResistance,
)

M = 40


def _scene(rng, m=M, dim=3):
    a_i = rng.uniform(0.8e-3, 1.2e-3, m)
    a_j = rng.uniform(0.8e-3, 1.2e-3, m)
    n = rng.standard_normal((m, 3))
    if dim == 2:
        n[:, 2] = 0.0
    n /= np.linalg.norm(n, axis=1)[:, None]
    delta = rng.uniform(-2e-6, 8e-6, m)            # some pairs apart
    r_j = rng.uniform(0.0, 0.01, (m, 3))
    if dim == 2:
        r_j[:, 2] = 0.0
    r_i = r_j + n * (a_i + a_j - delta)[:, None]
    v_i, v_j = rng.normal(0, 0.1, (m, 3)), rng.normal(0, 0.1, (m, 3))
    w_i, w_j = rng.normal(0, 10.0, (m, 3)), rng.normal(0, 10.0, (m, 3))
    if dim == 2:
        for x in (v_i, v_j):
            x[:, 2] = 0.0
        for w in (w_i, w_j):
            w[:, :2] = 0.0
    m_i = 2500 * 4 / 3 * np.pi * a_i**3
    m_j = 2500 * 4 / 3 * np.pi * a_j**3
    return dict(r_i=r_i, v_i=v_i, omega_i=w_i, a_i=a_i, m_i=m_i, r_j=r_j, v_j=v_j, omega_j=w_j,
                a_j=a_j, m_j=m_j)


def _reference(s, k, gamma, k_t, mu_s, mu_d, xi0, dt):
    """Force on i, torques on i and j and the new spring, one contact at a time, from the
    equations of dem_edu.contact.geometry and dem_edu.contact.tangential."""
    out_f, out_ti, out_tj, out_xi = [], [], [], []
    for c in range(s["r_i"].shape[0]):
        d = s["r_i"][c] - s["r_j"][c]
        dist = math.sqrt(d @ d)
        n = d / dist
        delta = s["a_i"][c] + s["a_j"][c] - dist
        if delta <= 0.0:
            out_f.append(np.zeros(3))
            out_ti.append(np.zeros(3))
            out_tj.append(np.zeros(3))
            out_xi.append(np.zeros(3))
            continue
        li, lj = s["a_i"][c] - delta / 2, s["a_j"][c] - delta / 2
        v_rel = (s["v_i"][c] - s["v_j"][c] + li * np.cross(n, s["omega_i"][c])
                 + lj * np.cross(n, s["omega_j"][c]))
        v_t = v_rel - n * (n @ v_rel)
        delta_dot = -(s["v_i"][c] - s["v_j"][c]) @ n
        f_n = k * delta + gamma * delta_dot
        load = max(f_n, 0.0)
        xi = xi0[c] - n * (n @ xi0[c]) + v_t * dt
        f0 = -k_t * xi
        if np.linalg.norm(f0) <= mu_s * load:
            f_t = f0
        else:
            f_t = mu_d * load * f0 / np.linalg.norm(f0)
            xi = -f_t / k_t
        out_f.append(f_n * n + f_t)
        out_ti.append(-li * np.cross(n, f_t))
        out_tj.append(-lj * np.cross(n, f_t))
        out_xi.append(xi)
    return [np.array(x) for x in (out_f, out_ti, out_tj, out_xi)]


def _springs(rng, s, k_t, load_scale):
    """Springs in each tangent plane, a fifth of them beyond the Coulomb limit."""
    n = s["r_i"] - s["r_j"]
    n /= np.linalg.norm(n, axis=1)[:, None]
    xi = rng.standard_normal((n.shape[0], 3))
    xi -= n * np.sum(xi * n, axis=1)[:, None]
    xi *= (load_scale / k_t) * rng.uniform(0.1, 2.0, n.shape[0])[:, None] / np.linalg.norm(
        xi, axis=1)[:, None]
    return xi


def test_linear_tangential_kernel_matches_contact_by_contact_reference():
    rng = np.random.default_rng(3)
    s = _scene(rng)
    k, gamma, k_t, mu_s, mu_d, dt = 1e4, 0.02, 3e3, 0.5, 0.4, 1e-6
    xi0 = _springs(rng, s, k_t, 0.5 * k * 5e-6)
    model = ContactModel(LinearNormal(k=k, gamma=gamma),
                         tangential=TangentialFriction(k=k_t, mu_s=mu_s, mu_d=mu_d))
    state = model.initial_state(M)
    state = type(state)(normal=None, parts=(np.asfortranarray(xi0),))
    out = model.forces(kinematics(**s), state, dt)
    f, t_i, t_j, xi = _reference(s, k, gamma, k_t, mu_s, mu_d, xi0, dt)
    scale = np.max(np.abs(f))
    assert np.max(np.abs(out.force_i - f)) <= 1e-9 * scale
    assert np.max(np.abs(out.torque_i - t_i)) <= 1e-9 * scale * 1e-3
    assert np.max(np.abs(out.torque_j - t_j)) <= 1e-9 * scale * 1e-3
    assert np.max(np.abs(out.state.parts[0] - xi)) <= 1e-9 * np.max(np.abs(xi))
    sliding = np.linalg.norm(out.f_t, axis=1) >= mu_d * out.load * (1 - 1e-9)
    assert 0 < np.sum(sliding & (out.load > 0)) < M      # both regimes are exercised


def test_c_ordered_and_column_major_inputs_give_the_same_forces():
    rng = np.random.default_rng(4)
    s = _scene(rng)
    model = ContactModel(LinearNormal(k=1e4), tangential=TangentialFriction(k=3e3))
    a = model.forces(kinematics(**s), model.initial_state(M), 1e-6)
    f_s = {k: (np.asfortranarray(v) if np.ndim(v) == 2 else v) for k, v in s.items()}
    b = model.forces(kinematics(**f_s), model.initial_state(M), 1e-6)
    assert np.array_equal(a.force_i, b.force_i) and np.array_equal(a.torque_i, b.torque_i)
    assert b.force_i.flags["F_CONTIGUOUS"] and b.state.parts[0].flags["F_CONTIGUOUS"]


def test_pair_constants_given_once_equal_those_computed_per_call():
    rng = np.random.default_rng(5)
    s = _scene(rng)
    R_star, m_star = pair_constants(s["a_i"], s["m_i"], s["a_j"], s["m_j"])
    want_R = 1.0 / (1.0 / s["a_i"] + 1.0 / s["a_j"])          # 1/R* = 1/a_i + 1/a_j
    want_m = 1.0 / (1.0 / s["m_i"] + 1.0 / s["m_j"])
    assert np.max(np.abs(R_star / want_R - 1.0)) <= 1e-14
    assert np.max(np.abs(m_star / want_m - 1.0)) <= 1e-14
    model = ContactModel(HertzNormal(E_star=1e9, alpha=0.3),
                         tangential=MindlinFriction(G_star=2e8, mu_s=0.5))
    a = model.forces(kinematics(**s), model.initial_state(M), 1e-6)
    b = model.forces(kinematics(**s, R_star=R_star, m_star=m_star), model.initial_state(M), 1e-6)
    assert np.array_equal(a.force_i, b.force_i) and np.array_equal(a.state.parts[0],
                                                                    b.state.parts[0])
    c = model.forces(kinematics(**s, R_star=2.0 * R_star, m_star=m_star),
                     model.initial_state(M), 1e-6)
    assert not np.allclose(a.force_i, c.force_i)          # the given constants are used


@pytest.mark.parametrize("build", [
    lambda k, g: (LinearNormal(k=k, gamma=g), None),
    lambda k, g: (HertzNormal(E_star=k * 1e4, alpha=g * 10), None),
    lambda k, g: (LudingNormal(k1=k, kp=3 * k, kc=0.1 * k, phi_f=0.05, gamma=g),
                  TangentialFriction(k=0.3 * k, mu_s=0.4)),
])
def test_per_contact_arrays_equal_one_law_per_contact(build):
    rng = np.random.default_rng(5)
    s = _scene(rng)
    k = rng.uniform(5e3, 2e4, M)
    g = rng.uniform(0.0, 0.05, M)
    normal, tang = build(k, g)
    model = ContactModel(normal, tangential=tang)
    out = model.forces(kinematics(**s), model.initial_state(M), 1e-6)
    assert model.n_contacts == M
    for c in range(M):
        normal_c, tang_c = build(float(k[c]), float(g[c]))
        one = ContactModel(normal_c, tangential=tang_c)
        s_c = {key: v[c:c + 1] for key, v in s.items()}
        ref = one.forces(kinematics(**s_c), one.initial_state(1), 1e-6)
        assert np.allclose(out.force_i[c], ref.force_i[0], rtol=1e-12, atol=1e-300)
        assert np.allclose(out.torque_i[c], ref.torque_i[0], rtol=1e-12, atol=1e-300)


def test_rolling_and_torsion_kernel_against_the_equations():
    rng = np.random.default_rng(6)
    s = _scene(rng)
    k_r, k_o, dt = 2e3, 1e3, 1e-6
    model = ContactModel(LinearNormal(k=1e4), rolling=RollingResistance(k=k_r, mu_s=1e3),
                         torsion=TorsionResistance(k=k_o, mu_s=1e3))
    out = model.forces(kinematics(**s), model.initial_state(M), dt)
    for c in range(M):
        d = s["r_i"][c] - s["r_j"][c]
        n = d / np.linalg.norm(d)
        delta = s["a_i"][c] + s["a_j"][c] - np.linalg.norm(d)
        L = s["a_i"][c] * s["a_j"][c] / (s["a_i"][c] + s["a_j"][c])
        w = s["omega_i"][c] - s["omega_j"][c]
        if delta <= 0:
            assert np.all(out.torque_i[c] == 0.0)
            continue
        f_r = -k_r * (-L * np.cross(n, w)) * dt          # sticking: -k ξ, ξ = v_r dt
        f_o = -k_o * L * (n @ w) * n * dt
        want = L * np.cross(n, f_r) + L * f_o
        assert np.allclose(out.torque_i[c], want, rtol=1e-10, atol=0)
        assert np.allclose(out.torque_j[c], -want, rtol=1e-10, atol=0)


def test_mindlin_stiffness_per_contact():
    rng = np.random.default_rng(7)
    s = _scene(rng)
    G = 2.0e9
    model = ContactModel(HertzNormal(E_star=5e9), tangential=MindlinFriction(G_star=G,
                                                                            mu_s=1e6))
    kin = kinematics(**s)
    out = model.forces(kin, model.initial_state(M), 1e-6)
    touching = kin.delta > 0
    a = np.sqrt(kin.R_star * np.maximum(kin.delta, 0))
    want = -8 * G * a[:, None] * kin.v_t * 1e-6           # sticking, first step
    assert np.allclose(out.f_t[touching], want[touching], rtol=1e-9, atol=0)
    assert np.all(out.state.parts[0][~touching] == 0.0)


def test_two_dimensional_disks_padded_stay_in_plane():
    rng = np.random.default_rng(8)
    s = _scene(rng, dim=2)
    model = ContactModel(LinearNormal(k=1e4, gamma=0.01),
                         tangential=TangentialFriction(k=3e3, mu_s=0.3),
                         rolling=RollingResistance(k=1e3, mu_s=0.05))
    out = model.forces(kinematics(**s), model.initial_state(M), 1e-6)
    assert np.all(out.force_i[:, 2] == 0.0)
    assert np.all(out.torque_i[:, :2] == 0.0) and np.all(out.torque_j[:, :2] == 0.0)
    assert np.any(out.torque_i[:, 2] != 0.0)


def test_wall_kinematics_columns_and_lever():
    r = np.array([[0.0, 0.0, 0.9e-3], [0.0, 0.0, 1.1e-3]])
    kin = wall_kinematics(r, np.zeros((2, 3)), [[0, 5.0, 0], [0, 0, 0]], 1e-3, 1e-5,
                          [0, 0, 0], [0, 0, 1], v_wall=[2.0, 0, 0])
    assert kin.delta.tolist() == pytest.approx([1e-4, -1e-4])
    assert np.all(kin.lever_j == 0.0) and bool(np.all(kin.wall))
    # contact point of sphere 0 moves at -a' n x omega ... v_rel = v - v_w + a' n x w
    lever = 1e-3 - 0.5e-4
    assert kin.v_t[0].tolist() == pytest.approx([-2.0 - lever * 5.0, 0.0, 0.0])


def test_zero_step_advances_no_spring_and_reproduces_the_committed_force():
    rng = np.random.default_rng(9)
    s = _scene(rng)
    model = ContactModel(LinearNormal(k=1e4), tangential=TangentialFriction(k=3e3, mu_s=0.5))
    kin = kinematics(**s)
    first = model.forces(kin, model.initial_state(M), 1e-6)
    again = model.forces(kin, first.state, 0.0)           # the same configuration, dt = 0
    assert np.allclose(again.f_t, first.f_t, rtol=1e-12, atol=1e-300)
    assert np.allclose(again.state.parts[0], first.state.parts[0], rtol=1e-12, atol=1e-300)


def test_species_table_gathers_rows_and_refuses_bad_tables():
    soft = ContactModel(LinearNormal(k=1e3, gamma=0.1), tangential=TangentialFriction(k=300.0))
    hard = ContactModel(LinearNormal(k=1e5, gamma=0.2), tangential=TangentialFriction(k=3e4))
    mix = ContactModel(LinearNormal(k=2e4, gamma=0.15), tangential=TangentialFriction(k=6e3))
    table = species_table([[soft, mix], [mix, hard]])
    got = table.gather(np.array([1, 0, 0, 1]), np.array([1, 1, 0, 0]))
    assert got.normal.k.tolist() == [1e5, 2e4, 1e3, 2e4]
    assert got.tangential.k.tolist() == [3e4, 6e3, 300.0, 6e3]
    assert got.n_contacts == 4
    with pytest.raises(ValueError, match="symmetric"):
        species_table([[soft, mix], [hard, hard]])
    with pytest.raises(ValueError, match="same law"):
        hertz = ContactModel(HertzNormal(E_star=1e9), tangential=TangentialFriction(k=1e3))
        species_table([[soft, hertz], [hertz, soft]])
    with pytest.raises(ValueError, match=r"species_j\[1\] = 2 is not allowed"):
        pair_type(np.array([0, 1]), np.array([0, 2]), 2)


def test_bad_per_contact_parameters_are_refused_when_built():
    with pytest.raises(ValueError, match=r"k\[2\] = nan"):
        LinearNormal(k=np.array([1.0, 2.0, np.nan]))
    with pytest.raises(ValueError, match=r"gamma\[0\] = -1.0"):
        LinearNormal(k=1e3, gamma=np.array([-1.0, 0.0]))
    with pytest.raises(ValueError, match="one length"):
        ContactModel(LinearNormal(k=np.ones(3) * 1e3),
                     tangential=TangentialFriction(k=np.ones(4) * 1e2))
    with pytest.raises(ValueError, match="kp"):
        LudingNormal(k1=np.array([1e3, 2e3]), kp=np.array([2e3, 1e3]))
    with pytest.raises(ValueError, match="mu_d"):
        TangentialFriction(k=1e3, mu_s=np.array([0.5, 0.5]), mu_d=np.array([0.4, 0.6]))
    model = ContactModel(LinearNormal(k=np.ones(3) * 1e3))
    rng = np.random.default_rng(1)
    with pytest.raises(ValueError, match="3"):
        model.forces(kinematics(**_scene(rng, m=5)), model.initial_state(5), 1e-6)


def test_time_step_from_the_parts_own_description():
    """Hertz: dF/dδ = 2E* sqrt(R* δ) at the elastic impact's δ_max (theory), Δt_crit = the
    damped limit at ζ = α/√6 over ω; re-checked at a larger current overlap the step shrinks
    as δ^(-1/4); the Mindlin sliding mode k_t(1/m* + a²/I) = 8G*a·3.5/m* for a sphere on a
    wall."""
    from dem_edu.contact.parameters import pair_properties
    from dem_edu.integrate import damped_stability_limit

    pair = pair_properties(1e-3, 2500.0, youngs=7e10, poisson=0.3, target="wall")
    alpha = 0.3
    model = ContactModel(HertzNormal(E_star=pair.E_star, alpha=alpha),
                         tangential=MindlinFriction(G_star=pair.G_star, mu_s=0.3))
    v = 1.0
    d_max = (15 * pair.m_star * v**2 / (16 * pair.E_star * math.sqrt(pair.R_star))) ** 0.4
    w_n = math.sqrt(2 * pair.E_star * math.sqrt(pair.R_star * d_max) / pair.m_star)
    w_t = math.sqrt(8 * pair.G_star * math.sqrt(pair.R_star * d_max) * 3.5 / pair.m_star)
    lim = model.time_step(pair, speed=v)
    modes = {m.name: m for m in lim.modes}
    assert modes["normal"].omega == pytest.approx(w_n, rel=1e-12)
    assert modes["tangential"].omega == pytest.approx(w_t, rel=1e-12)
    zeta = alpha / math.sqrt(6.0)
    assert modes["normal"].dt_critical == pytest.approx(
        damped_stability_limit("velocity_verlet", zeta) / w_n, rel=1e-12)
    assert lim.dt_critical == pytest.approx(min(m.dt_critical for m in lim.modes), rel=0)
    deeper = model.time_step(pair, speed=v, delta=16 * d_max)
    assert deeper.dt_critical == pytest.approx(lim.dt_critical / 2.0, rel=1e-9)
