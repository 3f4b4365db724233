"""dem_edu's scenes run in LAMMPS and read back: the same physics in both engines.

Needs LAMMPS (``pip install "dem_edu[lammps]"``): skipped without it, except where
``DEM_EDU_LAMMPS=required`` (CI), where a missing LAMMPS fails. Expected values: theory (the
damped linear oscillator's e and t_c; a bed at rest carries the weight above each plane) and
dem_edu's own run of the same exported simulation (an independent implementation of the same
laws).
"""

from __future__ import annotations

import math
import os
import sys
from pathlib import Path

import numpy as np
import pytest

from dem_edu.contact.model import ContactModel
from dem_edu.contact.normal import LinearNormal
from dem_edu.contact.parameters import linear_from_restitution
from dem_edu.contact.tangential import TangentialFriction
from dem_edu.dem import measure
from dem_edu.dem.engine import Simulation
from dem_edu.dem.output import run
from dem_edu.dem.particles import particles
from dem_edu.dem.walls import Cylinder, FinitePlane, Plane, Walls
from dem_edu.lammps import LammpsNotFound, export, find_lmp, read_run, run_lmp, snapshot

try:
    find_lmp()
    HAVE_LAMMPS = True
except LammpsNotFound:
    HAVE_LAMMPS = False

if not HAVE_LAMMPS and os.environ.get("DEM_EDU_LAMMPS") == "required":
    raise RuntimeError('DEM_EDU_LAMMPS=required but LAMMPS is not installed: pip install '
                       '"dem_edu[lammps]"')

pytestmark = pytest.mark.skipif(not HAVE_LAMMPS, reason='needs pip install "dem_edu[lammps]"')

D = 1e-3            # [m]
RHO = 2500.0        # [kg/m^3]
M = RHO * math.pi * D**3 / 6


def _lammps(sim, folder, n_steps, every):
    ex = export(sim, folder, n_steps, every=every)
    run_lmp(None, ex.folder, timeout_s=600)
    return read_run(ex.folder)


def test_head_on_collision_restitution_and_contact_time(tmp_path):
    """Two spheres, linear spring-dashpot e = 0.5, Δt = t_c/500: LAMMPS and dem_edu within
    0.2 % of each other in e and t_c, and each within 0.2 % of the damped oscillator."""
    e, t_c = 0.5, 2.6e-4
    lin = linear_from_restitution(e, t_c, M / 2)
    v0, gap = 0.01, 1e-3 * D
    x = np.array([[-(D + gap) / 2, 0.0, 0.0], [(D + gap) / 2, 0.0, 0.0]])
    p = particles(x, D / 2, density=RHO, v=np.array([[v0, 0, 0], [-v0, 0, 0]]))
    sim = Simulation(p, ContactModel(lin.law), dt=t_c / 500)
    steps = int(3 * t_c / sim.dt)
    theirs = measure.pair_collision(_lammps(sim, tmp_path / "lammps", steps, 1).frames)
    ours = measure.pair_collision(run(sim, steps, every=1).frames)
    for got in (theirs, ours):
        assert abs(got.e / e - 1.0) <= 2e-3, got
        assert abs(got.t_c / t_c - 1.0) <= 2e-3, got
    assert abs(theirs.e / ours.e - 1.0) <= 2e-3, (theirs, ours)
    assert abs(theirs.t_c / ours.t_c - 1.0) <= 2e-3, (theirs, ours)
    assert abs(theirs.steps_per_contact - 500.0) <= 2.0


def _load_integrals(e: float) -> tuple[float, float]:
    """∫max(F_n, 0)dt / ∫F_n dt and ∫|F_n|dt / ∫F_n dt over one contact of the damped linear
    oscillator of restitution ``e`` (closed-form δ(t), quadrature; the contact ends at δ = 0,
    t = π/ω_d)."""
    ln_e = math.log(e)
    zeta = -ln_e / math.sqrt(math.pi**2 + ln_e**2)
    w_d = math.sqrt(1.0 - zeta**2)                        # ω0 = 1
    t = np.linspace(0.0, math.pi / w_d, 400_001)
    decay = np.exp(-zeta * t)
    delta = decay * np.sin(w_d * t) / w_d
    rate = decay * (np.cos(w_d * t) - zeta / w_d * np.sin(w_d * t))
    F = delta + 2.0 * zeta * rate                         # k δ + γ δ' per unit m ω0²
    total = np.trapezoid(F, t)
    return (float(np.trapezoid(np.maximum(F, 0.0), t) / total),
            float(np.trapezoid(np.abs(F), t) / total))


def test_sliding_impact_friction_impulse_follows_each_codes_coulomb_load(tmp_path):
    """A sphere sliding fast onto a plane (e = 0.5, μ = 0.3, |v_t| = 250 |v_n|: it slides all
    through the contact). Impulse theory: the tangential impulse is μ times the impulse of the
    Coulomb load, so Δv_t / (μ Δv_n) is ∫load/∫F_n, with load = max(F_n, 0) in dem_edu and
    |F_n| in LAMMPS (the export's notes say so). Each code is within 0.2 % of its own integral;
    the two differ by the 3.2 % of the attractive dashpot tail."""
    e, t_c, mu = 0.5, 2.6e-4, 0.3
    lin = linear_from_restitution(e, t_c, M)
    v_n, v_t = 0.02, 5.0
    p = particles(np.array([[0.0, 0.0, D / 2 + 1e-3 * D]]), D / 2, density=RHO,
                  v=np.array([[v_t, 0.0, -v_n]]))
    model = ContactModel(lin.law, tangential=TangentialFriction(k=2 / 7 * lin.law.k, mu_s=mu))
    sim = Simulation(p, model, walls=[Plane((0.0, 0.0, 0.0), (0.0, 0.0, 1.0))], dt=t_c / 500)
    steps = int(2.5 * t_c / sim.dt)
    ex = export(sim, tmp_path / "slide", steps, every=steps)
    assert any("|F_n| in LAMMPS" in note for note in ex.translation.notes)
    run_lmp(None, ex.folder, timeout_s=600)
    c_max, c_abs = _load_integrals(e)
    assert abs(c_abs / c_max - 1.0 - 0.032) <= 0.001         # the integrals themselves
    for frames, want in ((read_run(ex.folder).frames, c_abs),
                         (run(sim, steps, every=steps).frames, c_max)):
        v = np.asarray(frames["v"])[:, 0]
        dv_n, dv_t = v[-1, 2] - v[0, 2], v[-1, 0] - v[0, 0]
        assert abs(v[-1, 2] / v_n - e) <= 2e-3 * e                 # the normal rebound
        assert abs(-dv_t / (mu * dv_n) / want - 1.0) <= 2e-3, (want, dv_t, dv_n)


def _near(rng, wall, a):
    """A point whose sphere of radius ``a`` touches ``wall`` or nearly does, on its front (a
    centre behind a plane or outside a drum is a deep overlap here, which LAMMPS does not
    list: the placements avoid it)."""
    if isinstance(wall, FinitePlane):
        (s0, s1), (t0, t1) = wall.u_range, wall.v_range
        s = rng.uniform(s0 - 2 * a, s1 + 2 * a)
        t = rng.uniform(t0 - 2 * a, t1 + 2 * a)
        over = s0 <= s <= s1 and t0 <= t <= t1
        h = rng.uniform(0.2 * a, 1.2 * a) if over else rng.uniform(-0.3 * a, 1.2 * a)
        return wall.point + s * wall.u_axis + t * wall.v_axis + h * wall.normal
    if isinstance(wall, Plane):
        q = wall.point + rng.normal(size=3) * 0.005
        q -= ((q - wall.point) @ wall.normal) * wall.normal
        return q + rng.uniform(0.2 * a, 1.2 * a) * wall.normal
    e = wall.axis
    r = rng.normal(size=3)
    r -= (r @ e) * e
    r /= np.linalg.norm(r)
    r[1] = abs(r[1])                      # in front of the plane y = -0.2
    gap = rng.uniform(0.2 * a, 1.2 * a)
    return wall.point + rng.uniform(-0.01, 0.01) * e + (wall.radius + (-gap if wall.inside
                                                                      else gap)) * r


def test_walls_are_the_same_surfaces(tmp_path):
    """Static spheres near a rotated finite plane, a tilted plane, an axis plane, a pulley and a
    drum: after ``run 0`` LAMMPS's force on each touching sphere is k δ n of dem_edu's own
    wall geometry (:meth:`~dem_edu.dem.walls.Walls.contacts`), to rounding."""
    rng = np.random.default_rng(7)
    a, k = 1e-3, 1000.0
    n = rng.normal(size=3)
    n /= np.linalg.norm(n)
    u = np.cross(n, rng.normal(size=3))
    u /= np.linalg.norm(u)
    walls = [FinitePlane(point=(0.01, 0.02, 0.03), normal=n, u_axis=u, u_range=(-0.004, 0.006),
                         v_range=(-0.003, 0.005)),
             Plane((0.0, 0.0, -0.5), (0.3, 0.4, 0.866)), Plane((0.0, -0.2, 0.0), (0, 1, 0)),
             Cylinder((0.1, 0.1, 0.0), (0, 0, 1), 0.01, inside=False),
             Cylinder((0.0, 0.0, 0.0), (0, 0, 1), 0.3, inside=True)]     # a drum around all
    points = np.array([_near(rng, w, a) for w in walls for _ in range(150)])
    keep = [0]
    for i in range(1, len(points)):            # a few hundred candidates, once: no overlaps
        if np.min(np.linalg.norm(points[keep] - points[i], axis=1)) > 2.2 * a:
            keep.append(i)
    p = particles(points[keep], a, density=RHO)
    sim = Simulation(p, ContactModel(LinearNormal(k=k)), walls=walls, dt=1e-6,
                     allow_overlap=True)
    got = _lammps(sim, tmp_path / "walls", 0, 1).contacts[0]
    want = Walls(walls).contacts(sim.x, sim.radius)
    touching = want.delta > 0.0
    expected = {(int(w), int(i)): k * d * nn for w, i, d, nn in zip(
        want.wall[touching], want.index[touching], want.delta[touching], want.n[touching],
        strict=True)}
    found = {(int(w), int(i)): f for w, i, f in zip(got.wall, got.wall_i, got.wall_force,
                                                    strict=True)}
    assert set(found) == set(expected)
    assert all(np.sum(np.array([w for w, _ in expected]) == k) >= 5 for k in range(len(walls)))
    worst = max(float(np.linalg.norm(found[c] - expected[c]) / np.linalg.norm(expected[c]))
                for c in expected)
    assert worst <= 1e-9


def _settle_bed():
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))
    import settle  # the engine's settling benchmark scene

    return settle.build(3, 1000, 12345)


def test_settled_bed_stress_profile_and_solid_fraction(tmp_path):
    """The settling benchmark's bed (3-D, N = 1000, e = 0.5, mu = 0.5) after 40 000 steps
    (0.21 s): in four slabs between one diameter above the floor and 1.5 diameters below the
    top, LAMMPS's and dem_edu's Love-Weber σ_zz and solid fractions agree within 2 %, and each
    σ_zz is the weight above per unit area (a bed at rest) within 2 %."""
    steps = 40_000
    sim = _settle_bed()
    theirs = snapshot(_lammps(sim, tmp_path / "bed", steps, steps))
    sim.step(steps)
    top = min(float(np.max(theirs.x[:, 2])), float(np.max(sim.x[:, 2])))
    edges = np.linspace(D, top - 1.5 * D, 5)
    result = {}
    for name, state in (("lammps", theirs), ("dem_edu", sim)):
        sigma = measure.stress_profile(state, edges)
        weight = np.array([np.mean(measure.weight_above(state, np.linspace(lo, hi, 64),
                                                        by="centre"))
                           for lo, hi in zip(edges[:-1], edges[1:], strict=True)])
        assert np.all(np.abs(sigma / weight - 1.0) <= 0.02), (name, sigma, weight)
        result[name] = (sigma, measure.profiles(state, edges).solid_fraction)
    (s_l, phi_l), (s_d, phi_d) = result["lammps"], result["dem_edu"]
    assert np.all(np.abs(s_l / s_d - 1.0) <= 0.02), (s_l, s_d)
    assert np.all(np.abs(phi_l / phi_d - 1.0) <= 0.02), (phi_l, phi_d)
    assert np.all((phi_l > 0.5) & (phi_l < 0.66)), phi_l     # a random packing, not a lattice
