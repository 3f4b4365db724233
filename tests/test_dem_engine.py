"""The engine against the two-particle driver, conservation laws, symmetry and rigid-body
theory (expected values from theory or from the independent two-particle driver)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dem_edu.contact.cohesion import LiquidBridge
from dem_edu.contact.collision import collide, collision_model
from dem_edu.contact.model import ContactModel
from dem_edu.contact.normal import LinearNormal
from dem_edu.contact.parameters import linear_from_restitution
from dem_edu.contact.species import species_table
from dem_edu.contact.tangential import RollingResistance, TangentialFriction
from dem_edu.dem.engine import Simulation
from dem_edu.dem.neighbors import Box
from dem_edu.dem.particles import particles
from dem_edu.dem.walls import Cylinder, Plane
from dem_edu.errors import SimulationDiverged, UnstableTimeStepError

A, RHO = 1e-3, 2500.0
MASS = 4.0 / 3.0 * math.pi * A**3 * RHO


@pytest.mark.parametrize("law, extra", [
    ("linear", dict(restitution=0.6)),
    ("hertz", dict(restitution=0.6, youngs=7e10, poisson=0.25)),
    ("plastic", dict(k1=1e4, kp=5e4, kc=1e3)),
])
@pytest.mark.parametrize("target", ["sphere", "wall"])
def test_two_particles_reproduce_the_collision_driver(law, extra, target):
    speed, angle, spin = 0.5, 30.0, 50.0
    model = collision_model(law, radius=A, density=RHO, target=target, friction=0.3, **extra)
    ref = collide(model, target=target, radius=A, density=RHO, speed=speed, angle=angle,
                  spin=spin, youngs=extra.get("youngs"), poisson=extra.get("poisson"))
    th = math.radians(angle)
    v0 = speed * np.array([math.sin(th), 0.0, -math.cos(th)])
    if target == "sphere":
        p = particles([[0, 0, 2 * A], [0, 0, 0]], A, density=RHO, v=[v0, -v0],
                      omega=[[0, spin, 0], [0, 0, 0]])
        sim = Simulation(p, model, dt=ref.dt, speed=2 * speed * math.cos(th))
    else:
        p = particles([[0, 0, A]], A, density=RHO, v=[v0], omega=[[0, spin, 0]])
        sim = Simulation(p, model, walls=[Plane((0, 0, 0), (0, 0, 1))], dt=ref.dt,
                         speed=speed * math.cos(th))
    sim.step(ref.n_steps)
    assert ref.ended and abs(ref.tangential_restitution) > 0.0     # a real oblique impact
    for got, want in ((sim.v[0], ref.v_i[-1]), (sim.omega[0], ref.omega_i[-1]),
                      (sim.x[0], ref.r_i[-1])):
        scale = np.max(np.abs(want))
        assert np.max(np.abs(got - want)) <= 1e-12 * scale, (got, want)
    assert abs(sim.dt_over_dt_crit - ref.dt_ratio) <= 1e-12 * ref.dt_ratio


def _gas(n_side=4, seed=0, spacing=2.4 * A, speed=0.3):
    rng = np.random.default_rng(seed)
    g = np.arange(n_side) * spacing
    x = np.stack(np.meshgrid(g, g, g, indexing="ij"), -1).reshape(-1, 3) + 1.5 * A
    x += rng.uniform(-0.01 * spacing, 0.01 * spacing, x.shape)
    a = A * rng.uniform(0.92, 1.0, x.shape[0])
    v = rng.normal(0.0, speed, x.shape)
    w = rng.normal(0.0, 100.0, x.shape)
    return x, a, v, w


def _frictional(e=0.5):
    t_c = 2e-5
    law = linear_from_restitution(e, t_c, MASS / 2).law
    return ContactModel(law, tangential=TangentialFriction(k=2 / 7 * law.k, mu_s=0.4))


def test_momentum_is_conserved_and_energy_does_not_grow_in_a_periodic_gas():
    x, a, v, w = _gas(spacing=2.1 * A, speed=3.0)
    box = Box(lo=[0, 0, 0], hi=[4 * 2.1 * A] * 3, periodic=[True] * 3)
    p = particles(x, a, density=RHO, v=v, omega=w)
    sim = Simulation(p, _frictional(), box=box, skin=0.3 * A)
    m = p.mass[:, None]
    p0 = np.sum(m * sim.v, axis=0)
    e0 = sum(sim.kinetic_energy()) + sim.stored_energy()
    touched = 0
    energy = []
    for _ in range(600):
        sim.step()
        touched += sim.n_touching
        p1 = np.sum(m * sim.v, axis=0)
        assert np.max(np.abs(p1 - p0)) <= 1e-12 * np.sum(m[:, 0] * np.linalg.norm(v, axis=1))
        energy.append(sum(sim.kinetic_energy()) + sim.stored_energy())
    assert touched > 0                          # collisions happened
    energy = np.array(energy)
    # dissipative contacts: the total never rises above the start beyond velocity Verlet's
    # bounded energy oscillation during a contact, O((omega dt)^2) ~ 1e-3 here
    assert np.all(energy <= e0 * (1 + 1e-3)) and energy[-1] < 0.99 * e0
    assert sim.rebuilds > 1


def test_elastic_frictionless_collisions_keep_the_total_energy():
    x, a, v, w = _gas(spacing=2.1 * A, speed=3.0)
    box = Box(lo=[0, 0, 0], hi=[4 * 2.1 * A] * 3, periodic=[True] * 3)
    law = linear_from_restitution(1.0, 2e-5, MASS / 2).law
    sim = Simulation(particles(x, a, density=RHO, v=v), ContactModel(law), box=box,
                     skin=0.3 * A)
    e0 = sum(sim.kinetic_energy())
    energy, touching = [], 0
    for _ in range(600):
        sim.step()
        touching += sim.n_touching
        energy.append(sum(sim.kinetic_energy()) + sim.stored_energy())
    assert touching > 100
    assert np.max(np.abs(np.array(energy) / e0 - 1.0)) <= 1e-3   # bounded, no drift


def _rotation(seed=3):
    q, _ = np.linalg.qr(np.random.default_rng(seed).normal(size=(3, 3)))
    return q * np.sign(np.linalg.det(q))         # a proper rotation


def test_rotating_the_scene_rotates_the_result():
    x, a, v, w = _gas(n_side=3, spacing=2.1 * A, speed=3.0)
    floor = Plane((0, 0, 0), (0, 0, 1))
    g = np.array([0.0, 0.0, -9.81])
    R = _rotation()
    runs = []
    for rot in (np.eye(3), R):
        p = particles(x @ rot.T, a, density=RHO, v=v @ rot.T, omega=w @ rot.T)
        sim = Simulation(p, _frictional(), walls=[Plane((0, 0, 0), rot @ floor.normal)],
                         gravity=g @ rot.T, skin=0.3 * A)
        touched = 0
        for _ in range(100):
            sim.step()
            touched += sim.n_touching + sim.n_wall_touching
        runs.append(sim)
    base, turned = runs
    assert touched > 100                         # contacts with spheres and the wall
    for got, want, scale in ((turned.x, base.x @ R.T, A), (turned.v, base.v @ R.T, 0.3),
                             (turned.omega, base.omega @ R.T, 100.0)):
        assert np.max(np.abs(got - want)) <= 1e-9 * scale


def _incline(theta_deg, model, steps, **kw):
    th = math.radians(theta_deg)
    g = 9.81 * np.array([math.sin(th), 0.0, -math.cos(th)])
    p = particles([[0.0, 0.0, A]], A, density=RHO)
    sim = Simulation(p, model, walls=[Plane((0, 0, 0), (0, 0, 1))], gravity=g, **kw)
    t, xs, ws = [], [], []
    for _ in range(steps):
        sim.step(20)
        t.append(sim.t)
        xs.append(sim.x[0, 0])
        ws.append(sim.omega[0, 1])
    return sim, np.array(t), np.array(xs), np.array(ws)


def _wall_model(mu, e=0.3, rolling=None, gamma_t=0.0):
    law = linear_from_restitution(e, 5e-5, MASS).law
    return ContactModel(law, tangential=TangentialFriction(k=2 / 7 * law.k, gamma=gamma_t,
                                                           mu_s=mu), rolling=rolling)


@pytest.mark.parametrize("theta, mu", [(20.0, 0.5), (70.0, 0.5)])
def test_a_sphere_on_an_incline_rolls_or_slides_as_rigid_body_theory_says(theta, mu):
    th = math.radians(theta)
    sim, t, x, w = _incline(theta, _wall_model(mu), 150)
    half = t.size // 3                                   # past the landing transient
    acc = 2.0 * np.polyfit(t[half:], x[half:], 2)[0]
    alpha = np.polyfit(t[half:], w[half:], 1)[0]
    if math.tan(th) < 3.5 * mu:                          # rolls without slip
        want, want_alpha = 5.0 / 7.0 * 9.81 * math.sin(th), 5.0 / 7.0 * 9.81 * math.sin(th) / A
    else:                                                # slides: Coulomb at mu
        want = 9.81 * (math.sin(th) - mu * math.cos(th))
        want_alpha = 2.5 * mu * 9.81 * math.cos(th) / A
    assert abs(acc / want - 1.0) <= 0.01, (acc, want)
    assert abs(alpha / want_alpha - 1.0) <= 0.01, (alpha, want_alpha)


def test_a_sphere_held_by_rolling_resistance_stays_put_across_forced_rebuilds():
    theta, mu = 15.0, 0.5                                # tan 15 deg = 0.27 < mu_s, mu_r
    law = linear_from_restitution(0.3, 5e-5, MASS).law
    k_t = 2 / 7 * law.k
    rolling = RollingResistance(k=k_t, gamma=law.gamma, mu_s=0.4)
    model = _wall_model(mu, rolling=rolling, gamma_t=law.gamma)
    sim, t, x, w = _incline(theta, model, 150, rebuild_every=5)
    assert sim.rebuilds >= 150 * 20 // 5                 # rebuilt every five steps
    stretch = MASS * 9.81 * math.sin(math.radians(theta)) / k_t   # the spring holding it
    drift = abs(x[-1] - x[x.size // 2])                  # after landing: held
    assert drift <= 0.01 * stretch, (drift, stretch)     # losing the spring: ~stretch/rebuild
    _, _, x_free, _ = _incline(theta, _wall_model(mu, gamma_t=law.gamma), 50, rebuild_every=5)
    assert x_free[-1] - x_free[0] > 50 * stretch        # without rolling resistance it rolls


@pytest.mark.parametrize("radii", [(1.0, 1.0), (1.0, 2.0), (2.0, 2.0)])
def test_polydisperse_pairs_bounce_with_the_one_restitution(radii):
    e = 0.7
    a_i, a_j = (r * A for r in radii)

    def model_for(info):                                 # k fixed, gamma from e per pair
        law = linear_from_restitution(e, 4e-5 * np.sqrt(info.m_star / (MASS / 2)),
                                      info.m_star).law
        return ContactModel(law)

    measured = []
    for phase in np.linspace(0.0, 0.9, 4):
        speed = 0.2
        gap = (phase + 1.0) * 2 * speed * 1e-6          # the impact's offset from the step grid
        p = particles([[0, 0, a_i + a_j + gap], [0, 0, 0]], [a_i, a_j], density=RHO,
                      v=[[0, 0, -speed], [0, 0, speed]])
        sim = Simulation(p, model_for, dt=1e-6, speed=2 * speed)
        sim.step(300)
        rel = sim.v[0, 2] - sim.v[1, 2]
        measured.append(rel / (2 * speed))
    assert abs(np.mean(measured) / e - 1.0) <= 0.02, measured


def test_a_step_above_the_damped_limit_is_refused_and_divergence_is_caught():
    x, a, v, w = _gas(n_side=3, spacing=1.9 * A, speed=0.1)     # pressed together
    box = Box(lo=[0, 0, 0], hi=[3 * 1.9 * A] * 3, periodic=[True] * 3)
    p = particles(x, a, density=RHO, v=v)
    model = _frictional(e=0.2)
    ok = Simulation(p, model, box=box, allow_overlap=True)
    assert 0.0 < ok.dt_over_dt_crit < 1.0
    with pytest.raises(UnstableTimeStepError, match="dt/dt_crit"):
        Simulation(p, model, box=box, allow_overlap=True, dt=1.05 * ok.limit.dt_critical)
    sim = Simulation(p, model, box=box, allow_overlap=True, dt=3.0 * ok.limit.dt_critical,
                     allow_unstable=True, check_every=4)
    with pytest.raises(SimulationDiverged, match="the run diverged") as err:
        sim.step(2000)
    assert err.value.step is not None and err.value.step < 2000


def test_a_liquid_bridge_keeps_its_pair_listed_until_it_ruptures():
    bridge = LiquidBridge(surface_tension=0.07, contact_angle=0.0, volume=1e-11)
    model = ContactModel(LinearNormal(k=1e3, gamma=0.001), cohesion=bridge)
    rupture = float(bridge.rupture_distance(A / 2))      # Lian: (1 + theta/2) V^(1/3)
    assert abs(rupture / 1e-11 ** (1 / 3) - 1.0) <= 1e-12
    p = particles([[0, 0, 2 * A], [0, 0, 0]], A, density=RHO, v=[[0, 0, -0.1], [0, 0, 0.1]])
    with pytest.raises(ValueError, match=r"skin = .* must be at least"):
        Simulation(p, model, skin=0.5 * rupture)
    sim = Simulation(p, model, skin=1.1 * rupture, dt=2e-6)
    gaps, pulls = [], []
    for _ in range(150):
        sim.step(10)
        gaps.append(sim.x[0, 2] - sim.x[1, 2] - 2 * A)
        pulls.append(sim.A[0, 2] < 0.0)                  # i (above) pulled down toward j
    gaps, pulls = np.array(gaps), np.array(pulls)
    assert gaps[-1] > 2 * rupture                        # they separated
    last_pull = gaps[pulls].max()
    assert 0.9 * rupture <= last_pull <= rupture, (last_pull, rupture)
    assert not np.any(pulls[gaps > rupture])             # ruptured: no force beyond S_c


def test_bad_scenes_are_refused_with_clear_messages():
    model = _frictional()
    with pytest.raises(ValueError, match="overlap"):
        Simulation(particles([[0, 0, 0], [1.5 * A, 0, 0]], A, density=RHO), model)
    with pytest.raises(ValueError, match=r"wall 0 .* cuts through particle 0"):
        Simulation(particles([[0, 0, 0.5 * A]], A, density=RHO), model,
                   walls=[Plane((0, 0, 0), (0, 0, 1))])
    with pytest.raises(ValueError, match=r"radius\[1\] = -0.001"):
        particles([[0, 0, 0], [3 * A, 0, 0]], [A, -A], density=RHO)
    with pytest.raises(ValueError, match="no rows"):
        particles(np.zeros((0, 3)), A, density=RHO)
    table = species_table([[model]])
    p2 = particles([[0, 0, 0], [3 * A, 0, 0]], A, density=RHO, species=[0, 1])
    with pytest.raises(ValueError, match="species"):
        Simulation(p2, table)


def test_a_sphere_dropped_on_a_belt_ends_rolling_at_two_sevenths_of_its_speed():
    # angular momentum about the contact point is conserved while it slides: in the belt's
    # frame v' = -V becomes rolling at (5/7) v', so in the ground frame v = V - (5/7) V
    belt_speed = 0.2
    law = linear_from_restitution(0.3, 4e-4, MASS).law
    model = ContactModel(law, tangential=TangentialFriction(k=2 / 7 * law.k, mu_s=0.5))
    p = particles([[0.0, 0.0, A * (1 + 1e-6)]], A, density=RHO)
    sim = Simulation(p, model, walls=[Plane((0, 0, 0), (0, 0, 1), velocity=(belt_speed, 0, 0))],
                     gravity=(0, 0, -9.81))
    sim.step(int(0.03 / sim.dt))         # sliding ends after (2/7) V / (mu g) = 0.012 s
    v, w = sim.v[0], sim.omega[0]
    assert abs(v[0] / (2 / 7 * belt_speed) - 1.0) <= 0.01, v
    assert abs((v[0] - w[1] * A) / belt_speed - 1.0) <= 1e-3      # contact point moves with it


def test_species_pairs_use_their_own_model_and_the_mixed_one_for_unlike_pairs():
    soft, hard = (ContactModel(LinearNormal(k=k)) for k in (1e3, 9e3))
    mixed = ContactModel(LinearNormal(k=4e3))
    table = species_table([[soft, mixed], [mixed, hard]])
    m_star = MASS / 2
    for species, k in (([0, 0], 1e3), ([0, 1], 4e3), ([1, 1], 9e3)):
        speed, dt = 0.1, 2e-7
        p = particles([[0, 0, 2 * A + 1e-9], [0, 0, 0]], A, density=RHO, species=species,
                      v=[[0, 0, -speed], [0, 0, speed]])
        sim = Simulation(p, table, dt=dt)
        touching = 0
        for _ in range(4000):
            sim.step()
            touching += sim.n_touching
        t_c = math.pi * math.sqrt(m_star / k)              # undamped linear contact
        assert abs(touching * dt / t_c - 1.0) <= 0.01, (species, touching * dt, t_c)
        assert abs(sim.v[0, 2] - speed) <= 1e-4 * speed      # elastic: e = 1 to O(dt²)


def test_two_dimensional_runs_stay_in_the_plane_and_match_the_3d_collision():
    model = _frictional(e=0.6)
    out = []
    for dim in (2, 3):
        x = [[0.3 * A, 2 * A + 1e-9], [0.0, 0.0]]
        v = [[0.05, -0.3], [0.0, 0.3]]
        if dim == 3:
            x = [[0.3 * A, 0.0, 2 * A + 1e-9], [0.0, 0.0, 0.0]]
            v = [[0.05, 0.0, -0.3], [0.0, 0.0, 0.3]]
        sim = Simulation(particles(x, A, density=RHO, v=v), model)
        sim.step(400)
        out.append(sim)
    flat, full = out
    assert np.all(flat.x[:, 2] == 0.0) and np.all(flat.omega[:, :2] == 0.0)
    # the 2-D plane x-y is the 3-D plane x-z: y and z swap, and the spin axis with them
    assert np.allclose(flat.v[:, [0, 1]], full.v[:, [0, 2]], rtol=0, atol=1e-12)
    assert np.allclose(flat.omega[:, 2], -full.omega[:, 1], rtol=0, atol=1e-9)
    assert abs(flat.omega[0, 2]) > 0.0                   # friction spun them


def test_a_two_dimensional_collision_through_a_periodic_boundary_is_the_open_one():
    model = _frictional(e=0.6)
    v = [[0.05, -0.3], [0.0, 0.3]]
    open_plane = Simulation(particles([[0.3 * A, 2 * A + 1e-9], [0.0, 0.0]], A, density=RHO,
                                      v=v), model)
    H = 12 * A                                           # sphere 1 sits below sphere 0's image
    box = Box(lo=[0, 0], hi=[H, H], periodic=[True, True])
    x = [[0.3 * A + 5 * A, 0.5 * A], [5 * A, 0.5 * A - 2 * A - 1e-9 + H]]
    wrapped = Simulation(particles(x, A, density=RHO, v=v), model, box=box)
    for sim in (open_plane, wrapped):
        sim.step(400)
    assert abs(open_plane.v[0, 1] + 0.3) > 0.1            # they did collide
    assert np.allclose(wrapped.v, open_plane.v, rtol=0, atol=1e-9)
    assert np.allclose(wrapped.omega, open_plane.omega, rtol=0, atol=1e-6)


def test_a_box_smaller_than_two_cutoffs_is_refused():
    box = Box(lo=[0, 0, 0], hi=[3 * A, 3 * A, 3 * A], periodic=[True, True, True])
    with pytest.raises(ValueError, match="box length"):
        Simulation(particles([[A, A, A]], A, density=RHO), _frictional(), box=box, dt=1e-6)


def test_a_sphere_settles_at_the_bottom_of_a_drum():
    R = 10 * A
    law = linear_from_restitution(0.3, 1e-4, MASS).law
    model = ContactModel(law, tangential=TangentialFriction(k=2 / 7 * law.k, gamma=law.gamma,
                                                            mu_s=0.5))
    drum = Cylinder((0, 0, 0), (0, 1, 0), radius=R, inside=True)
    p = particles([[0.0, 0.0, -(R - A) + 0.01 * A]], A, density=RHO)
    sim = Simulation(p, model, walls=[drum], gravity=(0, 0, -9.81))
    sim.step(int(40 * 1e-4 / sim.dt))                   # 40 contact times
    x = sim.x[0]
    sag = MASS * 9.81 / law.k                            # the static overlap m g / k
    assert abs(x[0]) <= 1e-9 * A                         # at the bottom
    assert abs(-x[2] - (R - A + sag)) <= 1e-3 * sag, (x, R - A + sag)
    assert abs(sim.wall_force[0, 2] + MASS * 9.81) <= 1e-6 * MASS * 9.81   # it carries m g


@pytest.mark.parametrize("alpha", [0.1, 0.3, 0.6])
def test_local_damping_returns_the_half_cycle_speed_of_theory(alpha):
    # outward the spring acts as (1 + a) k, inward as (1 - a) k: v1/v0 = sqrt((1 - a)/(1 + a))
    law = LinearNormal(k=1e3)
    p = particles([[0.0, 0.0, A * (1 + 1e-9)]], A, density=RHO, v=[[0.0, 0.0, -0.1]])
    sim = Simulation(p, ContactModel(law), walls=[Plane((0, 0, 0), (0, 0, 1))],
                     local_damping=alpha, dt=math.pi * math.sqrt(MASS / 1e3) / 2000)
    sim.step(2600)
    assert sim.n_wall_touching == 0 and sim.v[0, 2] > 0.0      # rebounded, free again
    want = math.sqrt((1 - alpha) / (1 + alpha))
    assert abs(sim.v[0, 2] / 0.1 / want - 1.0) <= 2e-3, (sim.v[0, 2] / 0.1, want)
    with pytest.raises(ValueError, match="local_damping"):
        Simulation(p, ContactModel(law), walls=[Plane((0, 0, 0), (0, 0, 1))],
                   local_damping=1.0)
