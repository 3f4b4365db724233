"""The LAMMPS export without LAMMPS: the numbers in the script, the refusals, the dump reader.

Expected values come from the laws' own formulas (LAMMPS's damping per unit effective mass
γ_n = γ/m*, the Hertz coeff_restitution inversion, the twisting lengths) and from geometry (a
rotation that carries the block's axes onto the rectangle's), never from a previous export.
"""

from __future__ import annotations

import math
import re
import sys
from pathlib import Path

import numpy as np
import pytest

from dem_edu import cli
from dem_edu.contact.model import ContactModel
from dem_edu.contact.normal import HertzNormal, LinearNormal, LudingNormal
from dem_edu.contact.parameters import hertz_alpha_from_restitution, linear_from_restitution
from dem_edu.contact.tangential import (
    RollingResistance,
    TangentialFriction,
    TorsionResistance,
)
from dem_edu.dem.engine import Simulation
from dem_edu.dem.particles import particles
from dem_edu.dem.walls import Cylinder, FinitePlane, Plane
from dem_edu.lammps import Inexpressible, export, read_dump
from dem_edu.lammps.export import _axis_angle, translate
from dem_edu.scenes import belt, decline

D, RHO = 1e-3, 2500.0
M = RHO * math.pi * D**3 / 6


def _pair(model, *, walls=(), wall_models=None, dim=3, **kw):
    x = np.array([[0.0, 0.0, 0.0], [2.0 * D, 0.0, 0.0]])
    p = particles(x if dim == 3 else x[:, :2], D / 2, density=RHO, dim=dim)
    return Simulation(p, model, walls=walls, wall_models=wall_models, dt=1e-7, **kw)


def _numbers(script: str, start: str) -> list[float]:
    line = next(ln for ln in script.splitlines() if ln.startswith(start))
    return [float(w) for w in line.split() if re.fullmatch(r"[-+0-9.eE]+", w)]


def test_linear_law_is_gran_hooke_history_with_damping_per_unit_mass():
    e, t_c = 0.5, 2.6e-4
    lin = linear_from_restitution(e, t_c, M / 2)
    model = ContactModel(lin.law, tangential=TangentialFriction(k=2 / 7 * lin.k,
                                                                gamma=lin.gamma / 2, mu_s=0.4))
    script = translate(_pair(model), 10).script
    k_n, k_t, g_n, g_t, mu, damp = _numbers(script, "pair_style gran/hooke/history")
    w0 = math.sqrt(lin.k / (M / 2))
    want = 2 * w0 * abs(math.log(e)) / math.sqrt(math.pi**2 + math.log(e) ** 2)
    assert abs(k_n / lin.k - 1) <= 1e-12 and abs(k_t / (2 / 7 * lin.k) - 1) <= 1e-12
    assert abs(g_n / want - 1) <= 1e-9           # LAMMPS's gamma_n from e, k and m*
    assert abs(g_t / (want / 2) - 1) <= 1e-9
    assert mu == 0.4 and damp == 1


def test_rolling_and_torsion_use_the_granular_style_with_their_lengths():
    lin = linear_from_restitution(0.5, 2.6e-4, M / 2)
    k_o, g_o, mu_o = 3.0, 1e-3, 0.2
    model = ContactModel(lin.law, tangential=TangentialFriction(k=10.0, gamma=lin.gamma / 2,
                                                                mu_s=0.3),
                         rolling=RollingResistance(k=5.0, gamma=2e-4, mu_s=0.1),
                         torsion=TorsionResistance(k=k_o, gamma=g_o, mu_s=mu_o))
    script = translate(_pair(model), 10).script
    line = next(ln for ln in script.splitlines() if ln.startswith("pair_coeff 1 1"))
    assert "pair_style granular" in script and "gran/hooke" not in script
    roll = [float(v) for v in line.split("rolling sds")[1].split()[:3]]
    twist = [float(v) for v in line.split("twisting sds")[1].split()[:3]]
    tang = [float(v) for v in line.split("linear_history")[1].split()[:3]]
    R = D / 4                                                   # R* of two equal spheres
    assert roll == [5.0, 2e-4, 0.1]
    assert np.allclose(twist, [k_o * R**2, g_o * R**2, mu_o * R], rtol=1e-12, atol=0)
    assert np.allclose(tang, [10.0, 0.5, 0.3], rtol=1e-12, atol=0)   # x_gammat = gamma_t/gamma


@pytest.mark.parametrize("e", [0.3, 0.7, 0.95])
def test_hertz_damping_inverts_to_the_restitution_it_came_from(e):
    model = ContactModel(HertzNormal(E_star=1e7, alpha=hertz_alpha_from_restitution(e)))
    line = next(ln for ln in translate(_pair(model), 10).script.splitlines()
                if ln.startswith("pair_coeff"))
    words = line.split()
    assert words[3] == "hertz" and "coeff_restitution" in words
    assert abs(float(words[4]) / (4 / 3 * 1e7) - 1) <= 1e-12
    assert abs(float(words[5]) - e) <= 1e-9


def test_walls_map_to_planes_regions_and_shear():
    lin = linear_from_restitution(0.5, 2.6e-4, M)
    walls = [Plane((0, 0, -0.1), (0, 0, 1)), Plane((0.2, 0, 0), (-1, 0, 0)),
             Plane((0, 0, 0.3), (0, 0, -1), velocity=(0.5, 0, 0)),
             Plane((0, 0, 0), (0.6, 0.8, 0)),
             FinitePlane((0, 0, 0), (0, 0, 1), (1, 0, 0), (0, 0.1), (-0.1, 0.1)),
             Cylinder((0, 0, 0), (0, 0, 1), 0.5, inside=True)]
    script = translate(_pair(ContactModel(lin.law), walls=walls, allow_overlap=True), 10).script
    fixes = [ln for ln in script.splitlines() if ln.startswith(("fix wall", "region wall"))]
    assert fixes[0].endswith("zplane -0.10000000000000001 NULL contacts")
    assert fixes[1].endswith("xplane NULL 0.20000000000000001 contacts")
    assert "zplane NULL 0.29999999999999999 shear x 0.5 contacts" in fixes[2]
    assert fixes[3].startswith("region wall3 plane 0 0 0 0.59999999999999998 0.80000000000000004 "
                               "0 side in")
    assert "region wall4 block 0 0.10000000000000001" in script and "rotate" not in fixes[5]
    assert "region wall5 cylinder z 0 0 0.5 INF INF side in" in script
    # every wall uses the granular syntax (the classic wall's tangential spring is scaled)
    assert all("granular hooke" in ln for ln in fixes if ln.startswith("fix"))


def test_rotation_carries_the_block_axes_onto_the_rectangle():
    rng = np.random.default_rng(3)
    for _ in range(20):
        n = rng.normal(size=3)
        n /= np.linalg.norm(n)
        u = np.cross(n, rng.normal(size=3))
        u /= np.linalg.norm(u)
        R = np.column_stack([u, np.cross(n, u), n])
        angle, axis = _axis_angle(R)
        th = math.radians(angle)
        K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
        rodrigues = np.eye(3) + math.sin(th) * K + (1 - math.cos(th)) * K @ K
        assert np.max(np.abs(rodrigues - R)) <= 1e-9


@pytest.mark.parametrize("build, part", [
    (lambda: decline.build("dry", n=30, t_end=0.01), "normal stiffness k differs"),
    (lambda: decline.build("wet", n=30, spread=0.0, t_end=0.01), "LiquidBridge"),
    (lambda: belt.build("dry", n=20, spread=0.0, t_end=0.01), "moving finite plane"),
])
def test_scene_parts_lammps_cannot_express_are_refused_by_name(build, part, tmp_path):
    from dem_edu.lammps import export_scene

    with pytest.raises(Inexpressible, match=part):
        export_scene(build(), tmp_path / "out")
    assert not (tmp_path / "out").exists()                   # nothing written


@pytest.mark.parametrize("make, part", [
    (lambda lin: dict(model=ContactModel(LudingNormal(k1=lin.k, kp=2 * lin.k))), "LudingNormal"),
    (lambda lin: dict(model=ContactModel(lin.law, tangential=TangentialFriction(
        k=1.0, gamma=0.0, mu_s=0.5, mu_d=0.3))), "mu_d differs"),
    (lambda lin: dict(model=ContactModel(LinearNormal(k=lin.k), tangential=TangentialFriction(
        k=1.0, gamma=1e-3, mu_s=0.5))), "no normal damping"),
    (lambda lin: dict(model=ContactModel(lin.law), method="leapfrog"), "velocity Verlet"),
    (lambda lin: dict(model=ContactModel(lin.law), local_damping=0.2), "local damping"),
    (lambda lin: dict(model=ContactModel(lin.law), walls=[Cylinder(
        (0, 0, 0), (0, 0, 1), 0.5, angular_velocity=2.0)]), "turning cylinder"),
    (lambda lin: dict(model=ContactModel(lin.law), walls=[Cylinder(
        (0, 0, 0), (1, 1, 0), 0.5)]), "not along x, y or z"),
    (lambda lin: dict(model=ContactModel(lin.law), walls=[Cylinder(
        (0, 0, 0), (0, 0, 1), 0.5, length_range=(-0.1, 0.1))]), "finite cylinder"),
    (lambda lin: dict(model=ContactModel(lin.law), walls=[Plane(
        (0, 0, 0), (0.6, 0.8, 0), velocity=(0, 0, 1))]), "moving plane"),
])
def test_engine_parts_lammps_cannot_express_are_refused_by_name(make, part, tmp_path):
    lin = linear_from_restitution(0.5, 2.6e-4, M / 2)
    kw = make(lin)
    model = kw.pop("model")
    sim = _pair(model, allow_overlap=True, **kw)
    with pytest.raises(Inexpressible, match=part):
        export(sim, tmp_path / "out", 10)
    assert not (tmp_path / "out").exists()


def test_a_stepped_simulation_is_refused(tmp_path):
    sim = _pair(ContactModel(linear_from_restitution(0.5, 2.6e-4, M / 2).law))
    sim.step(1)
    with pytest.raises(Inexpressible, match="has run 1 steps"):
        export(sim, tmp_path / "out", 10)


def test_data_file_gives_lammps_the_same_masses_and_velocities(tmp_path):
    lin = linear_from_restitution(0.5, 2.6e-4, M / 2)
    x = np.array([[0.0, 0.0], [2.0 * D, 0.0]])
    p = particles(x, [D / 2, 0.4 * D], density=800.0, dim=2, disc=True,
                  v=np.array([[1.0, 2.0], [3.0, 4.0]]), omega=np.array([5.0, 6.0]))
    sim = Simulation(p, ContactModel(lin.law), dt=1e-7)
    ex = export(sim, tmp_path / "out", 10)
    data = ex.data.read_text().splitlines()
    atoms = [ln.split() for ln in data[data.index("Atoms # sphere") + 2:][:2]]
    vel = [ln.split() for ln in data[data.index("Velocities") + 2:][:2]]
    for row, m, a in zip(atoms, p.mass, p.radius, strict=True):
        diameter, density = float(row[2]), float(row[3])
        assert abs(density * math.pi * diameter**3 / 6 / m - 1) <= 1e-12   # LAMMPS's mass
        assert abs(diameter / (2 * a) - 1) <= 1e-15
    assert [float(v) for v in vel[1][1:]] == [3.0, 4.0, 0.0, 0.0, 0.0, 6.0]
    script = ex.script.read_text()
    assert "dimension 2" in script and "nve/sphere disc" in script
    assert "boundary mm mm p" in script and "enforce2d" in script


def test_dump_reader_sorts_by_id_and_drops_a_truncated_step(tmp_path):
    head = "ITEM: TIMESTEP\n{s}\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp pp\n" \
           "0 1\n0 1\n0 1\nITEM: ATOMS id x\n"
    text = (head.format(s=0) + "3 0.3\n1 0.1\n2 0.2\n" + head.format(s=5) + "2 0.25\n")
    path = tmp_path / "atoms.dump"
    path.write_text(text)
    frames = read_dump(path)
    assert [f.step for f in frames] == [0]
    order = np.argsort(frames[0].column("id"))
    assert frames[0].column("x")[order].tolist() == [0.1, 0.2, 0.3]


def test_command_writes_the_input_and_says_how_to_run_it(tmp_path, capsys):
    code = cli.main(["export", "lammps", "decline", "--spread", "0", "--n", "40",
                     "--t-end", "0.01", "--out", str(tmp_path / "decline")])
    out = capsys.readouterr().out
    assert code == 0
    assert {"in.lammps", "data.lammps", "notes.txt", "dem_edu.json"} <= {
        p.name for p in (tmp_path / "decline").iterdir()}
    assert "lmp -in in.lammps" in out
    notes = (tmp_path / "decline" / "notes.txt").read_text()
    assert "RollingResistance -> rolling sds" in notes and "preset 'dry'" in notes


if __name__ == "__main__":
    sys.exit(pytest.main([str(Path(__file__))]))
