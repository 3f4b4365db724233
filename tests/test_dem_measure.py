"""Measurements against statics and geometry: the Love-Weber stress of a bed at rest against
the weight above, solid fractions against sphere volumes."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from dem_edu.contact.model import ContactModel
from dem_edu.contact.parameters import linear_from_restitution
from dem_edu.dem import measure
from dem_edu.dem.engine import Simulation
from dem_edu.dem.neighbors import Box
from dem_edu.dem.particles import particles
from dem_edu.dem.walls import Plane

A, RHO, G = 0.5e-3, 2500.0, 9.81
MASS = 4.0 / 3.0 * math.pi * A**3 * RHO
DATA = Path(__file__).with_name("data")


def _resting_column(n_stack: int, L: float = 6 * A):
    """``n_stack`` spheres stacked on the floor, settled (heavily damped, no friction needed)."""
    law = linear_from_restitution(0.05, 1e-4, MASS / 2).law
    x = [[L / 2, L / 2, A + k * (2 * A + 1e-5)] for k in range(n_stack)]
    box = Box(lo=[0, 0, 0], hi=[L, L, 1.0], periodic=[True, True, False])
    sim = Simulation(particles(x, A, density=RHO), ContactModel(law),
                     walls=[Plane((0, 0, 0), (0, 0, 1))], box=box, gravity=(0, 0, -G))
    sim.step(1500 * n_stack)
    assert sum(sim.kinetic_energy()) < 1e-12 * MASS * G * A      # at rest
    return sim, L


def test_love_weber_of_a_resting_sphere_is_its_weight_times_height_over_volume():
    sim, L = _resting_column(1)
    h = 3 * A                                            # the slab holds the whole branch
    sigma = measure.love_weber_stress(sim, axis=2, lo=0.0, hi=h)
    z_c = sim.x[0, 2]                                    # the branch runs from the floor to z_c
    want = MASS * G * z_c / (L * L * h)                  # m g z_c / V, compression positive
    assert abs(sigma[2, 2] / want - 1.0) <= 1e-9
    assert np.max(np.abs(sigma - np.diag(np.diag(sigma)))) <= 1e-9 * want
    # the slab average of the weight above, from positions and masses alone
    z = np.linspace(0.0, h, 300001)
    avg = np.mean(measure.weight_above(sim, z, by="centre"))
    assert abs(sigma[2, 2] / avg - 1.0) <= 1e-4


def test_love_weber_through_a_stack_equals_the_weight_above_in_every_slab():
    sim, L = _resting_column(3)
    for lo in np.arange(0.0, 4.5 * A, 0.7 * A):
        hi = lo + 0.7 * A
        sigma = measure.love_weber_stress(sim, axis=2, lo=lo, hi=hi)[2, 2]
        avg = np.mean(measure.weight_above(sim, np.linspace(lo, hi, 200001), by="centre"))
        assert abs(sigma - avg) <= 1e-4 * 3 * MASS * G / L**2, (lo, sigma, avg)


def _bed_module():
    import importlib.util
    spec = importlib.util.spec_from_file_location("make_bed", DATA / "make_settled_bed.py")
    make = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(make)
    return make


def test_a_settled_bed_carries_the_weight_above_each_slab():
    make = _bed_module()
    bed = np.load(DATA / "settled_bed.npz", allow_pickle=False)
    L = float(bed["box_length"])
    box = Box(lo=[0, 0, 0], hi=[L, L, 1.0], periodic=[True, True, False])

    def scene(**kw):
        return Simulation(particles(bed["x"], bed["radius"], density=RHO), make.model(),
                          walls=[Plane((0, 0, 0), (0, 0, 1))], box=box, gravity=(0, 0, -G),
                          dt=make.DT, allow_overlap=True, **kw)

    quiet = scene(local_damping=make.LOCAL_DAMPING)
    quiet.step(2000)                                     # the springs take up the load again
    sim = scene()                                        # then undamped: no external forces
    sim.restore(quiet.checkpoint())
    sim.step(2000)
    d = 2 * float(np.mean(bed["radius"]))              # one (mean) diameter
    top = float(np.max(sim.x[:, 2]))
    edges = np.arange(0.0, top - 2 * d - d, d)           # floor to two diameters below the top
    assert edges.size >= 5
    mids = 0.5 * (edges[:-1] + edges[1:])
    sigma, weight, slab, floor = [], [], [], []
    for _ in range(80):                                  # time average: the bed rings a little
        sim.step(25)
        sigma.append([measure.love_weber_stress(sim, axis=2, lo=lo, hi=hi)[2, 2]
                      for lo, hi in zip(edges[:-1], edges[1:], strict=True)])
        weight.append(measure.weight_above(sim, mids))
        slab.append([np.mean(measure.weight_above(sim, np.linspace(lo, hi, 2001), by="centre"))
                     for lo, hi in zip(edges[:-1], edges[1:], strict=True)])
        floor.append(-sim.wall_force[0, 2] / (np.sum(sim.mass) * G))
    sigma = np.mean(sigma, axis=0)
    assert abs(np.mean(floor) - 1.0) <= 1e-3            # the floor carries the whole weight
    # the exact statement: a slab's sigma_zz is the slab average of the weight of the point
    # masses above
    assert np.all(np.abs(sigma / np.mean(slab, axis=0) - 1.0) <= 2e-3)
    # the statement: the weight of the material above each slab's mid-plane, the floor
    # slab included (by centres, the floor layer's centres at z = a, a scatter of heights about
    # the mid-plane d/2, would count or miss a whole layer)
    ratio = sigma / np.mean(weight, axis=0)
    assert np.all(np.abs(ratio - 1.0) <= 0.02), ratio


def test_weight_above_spreads_each_mass_over_its_body():
    """A sphere's mass above a plane at height u from its centre: m (2 - 3s + s^3)/4, s = u/a
    (the cap volume pi a^3 (2 - 3s + s^3)/3); a disk's: m (acos s - s sqrt(1 - s^2))/pi."""
    L = 10 * A
    box = Box(lo=[0, 0, 0], hi=[L, L, 1.0], periodic=[True, True, False])
    law = ContactModel(linear_from_restitution(0.5, 1e-4, MASS).law)
    sim = Simulation(particles([[L / 2, L / 2, 3 * A]], A, density=RHO), law, box=box,
                     gravity=(0, 0, -G), dt=1e-6)
    s = np.array([-1.5, -1.0, -0.5, 0.0, 0.3, 1.0, 2.0])
    cap = (2 - 3 * np.clip(s, -1, 1) + np.clip(s, -1, 1) ** 3) / 4
    got = measure.weight_above(sim, 3 * A + s * A)
    assert np.max(np.abs(got / (MASS * G / L**2) - cap)) <= 1e-12
    by_centre = measure.weight_above(sim, 3 * A + s * A, by="centre") / (MASS * G / L**2)
    assert list(by_centre) == [1, 1, 1, 0, 0, 0, 0]       # z < centre only
    box2 = Box(lo=[0, 0], hi=[L, 1.0], periodic=[True, False])
    disk = particles([[L / 2, 3 * A]], A, density=RHO, disc=True)
    sim2 = Simulation(disk, law, box=box2, gravity=(0, -G), dt=1e-6)
    t = np.clip(s, -1, 1)
    area = (np.arccos(t) - t * np.sqrt(1 - t**2)) / np.pi
    got2 = measure.weight_above(sim2, 3 * A + s * A) / (float(disk.mass[0]) * G / L)
    assert np.max(np.abs(got2 - area)) <= 1e-12
    with pytest.raises(ValueError, match="by = 'mass'"):
        measure.weight_above(sim, [0.0], by="mass")


def test_solid_fraction_and_velocity_profiles_from_geometry():
    L = 10 * A
    x = [[2 * A, 2 * A, 2 * A], [6 * A, 6 * A, 2 * A], [4 * A, 4 * A, 5 * A]]
    v = [[1.0, 0, 0], [3.0, 0, 0], [0, 2.0, 0]]
    box = Box(lo=[0, 0, 0], hi=[L, L, 1.0], periodic=[True, True, False])
    p = particles(x, [A, A, 0.5 * A], density=RHO, v=v)
    sim = Simulation(p, ContactModel(linear_from_restitution(0.5, 1e-4, MASS).law), box=box)
    prof = measure.profiles(sim, [0.0, 2 * A, 4 * A, 5 * A, 6 * A])
    sphere = 4.0 / 3.0 * math.pi * A**3
    small = sphere / 8
    want = np.array([sphere, sphere, small / 2, small / 2]) / (L * L * np.diff(prof.edges))
    assert np.max(np.abs(prof.solid_fraction / want - 1.0)) <= 1e-12
    assert np.allclose(prof.velocity[1], [2.0, 0, 0])    # equal masses: the mean of 1 and 3
    assert np.isnan(prof.velocity[0, 0]) and list(prof.count) == [0, 2, 0, 1]


def test_segment_fractions():
    f = measure.segment_fraction([0.0, 1.0, 2.0, 0.5], [2.0, 3.0, 2.0, 0.5], 0.5, 1.5)
    assert np.allclose(f, [0.5, 0.25, 0.0, 1.0])
    sim = Simulation(particles([[0, 0, 2 * A]], A, density=RHO),
                     ContactModel(linear_from_restitution(0.5, 1e-4, MASS).law),
                     walls=[Plane((0, 0, 0), (0, 0, 1))])
    with pytest.raises(ValueError, match="volume"):
        measure.love_weber_stress(sim)
