r"""A dem_edu simulation as a LAMMPS input: the same particles, walls, gravity and contact laws.

:func:`translate` turns a :class:`~dem_edu.dem.engine.Simulation` into the text of a LAMMPS data
file and input script (nothing is written, nothing is run); :func:`export` writes them into a
folder, :func:`export_scene` does so for a built scene (:mod:`dem_edu.scenes`) over its
``t_end``. Everything is decided before a file is written: a part of the simulation that
LAMMPS cannot express is refused with :class:`Inexpressible` (a ``ValueError``) naming it.

The mapping (LAMMPS 22 Jul 2025, ``pair_style granular`` / ``gran/hooke/history``, SI units)
---------------------------------------------------------------------------------------------
Contact laws, per pair of atom types (a type is a dem_edu species plus one) and per wall:

=================================  ===========================================================
dem_edu                            LAMMPS
=================================  ===========================================================
``LinearNormal(k, γ)``             ``hooke k_n η`` with ``damping velocity`` (η = γ, one
                                   value [N s/m]) or ``damping mass_velocity`` (η = γ/m*
                                   [1/s], "per unit effective mass"), whichever is the same
                                   for every pair; ``clip="attractive"`` -> ``limit_damping``
``HertzNormal(E*, α)``             ``hertz k_n e damping coeff_restitution``, k_n = (4/3)E*
                                   (F = k_n R*^½ δ^{3/2}); LAMMPS's η = -2 sqrt(5/6) β
                                   sqrt(3/2 k_nd m*) is α sqrt(m* K) δ^{1/4} with
                                   α = -sqrt(5) β, so e = exp(βπ/sqrt(1 - β²)), β = -α/sqrt 5
``TangentialFriction(k_t, γ_t,     ``tangential linear_history k_t x_γt μ`` with
μ)``                               x_γt = γ_t/γ (LAMMPS's η_t = x_γt η_n)
``MindlinFriction(G*, γ_t, μ)``    ``tangential mindlin 8G* x_γt μ`` (k_t a ξ, a = sqrt(R*δ);
                                   the displacement-accumulating variant of both codes)
``RollingResistance(k_r, γ_r,      ``rolling sds k_r γ_r μ_r``: both take the lever L = R*
μ_r)``                             (rolling displacement R* n × Δθ, torque R* n × f_r, limit
                                   μ_r F R*)
``TorsionResistance(k_o, γ_o,      ``twisting sds k_o R*² γ_o R*² μ_o R*``: dem_edu's spring
μ_o)``                             acts on the arc R* θ (torque R* f_o, limit μ_o F R*);
                                   LAMMPS's on the angle θ (torque k_tw θ, limit μ_tw F), so
                                   each coefficient takes its powers of R*
=================================  ===========================================================

**The Coulomb load differs where the dashpot pulls.** The limits of the tangential, rolling
and twisting springs multiply μ by the normal load: max(F_n, 0) here
(:func:`dem_edu.contact.model.coulomb_load`), |F_n| in LAMMPS (``gran/hooke/history`` and
``granular`` alike), damping included in both. They differ only while the dashpot makes F_n
attractive, at the end of a damped contact: a gross-sliding impact's friction impulse is
μ∫max(F_n, 0)dt here and μ∫|F_n|dt there, 3.2 % more in LAMMPS at e = 0.5 (0.1 % at e = 0.9;
``tests/test_lammps_runs.py`` measures both against the damped oscillator's integrals).
``clip="attractive"`` (``limit_damping``) keeps F_n >= 0 and removes the difference. The
export says so in ``notes.txt`` and goes ahead.

When the particle pairs have only ``LinearNormal`` with η per unit effective mass and
``TangentialFriction`` with γ_t/m* the same for every pair, one atom type and no limit,
the script uses the classic ``pair_style gran/hooke/history k_n k_t γ_n γ_t μ 1`` (the same
law in LAMMPS's oldest granular style); otherwise ``pair_style granular`` with one
``pair_coeff`` per pair of types. Walls always use the newer syntax (``fix wall/gran granular``
...): the classic ``wall/gran hooke/history`` of this LAMMPS version scales its tangential
spring by the contact radius (``benchmarks/lammps_settle.py`` measures it). At a wall m* = m_i
and R* = a_i in both codes.

**Refused** (each by name): a parameter that differs between the pairs of one pair of types
(for example k ∝ m* at a fixed contact time with polydisperse radii: LAMMPS's ``hooke`` has
one k_n per pair of types); a dynamic friction coefficient below the static one (LAMMPS has
one μ); tangential damping without normal damping (LAMMPS's η_t is a multiple of η_n);
Luding's elasto-plastic law and every cohesion part (the ratchet, liquid bridges): no LAMMPS
granular sub-model computes them; integrators other than velocity Verlet (``fix nve/sphere``
is velocity Verlet) and Cundall's local damping.

Walls (``fix wall/gran`` for the classic shapes, ``fix wall/gran/region`` otherwise):

* a :class:`~dem_edu.dem.walls.Plane` whose normal is a coordinate axis: ``xplane``/
  ``yplane``/``zplane`` at its position (``lo NULL`` for a normal along +axis, ``NULL hi``
  along -axis); its belt velocity along one axis: ``shear <axis> v``;
* another static plane: ``region plane`` (the particles' side is the region's inside);
* a static :class:`~dem_edu.dem.walls.FinitePlane`: a ``region block`` in the rectangle's own
  frame, rotated into place (``rotate``, the angle in radians), with every face but the
  rectangle itself open (``open 1`` ... ``open 5``), so particles touch the face and its rim
  exactly as here (``tests/test_lammps_runs.py`` compares the forces, to 1e-12);
* a static, infinitely long :class:`~dem_edu.dem.walls.Cylinder` along a coordinate axis:
  ``region cylinder`` (``side in`` for a drum, ``side out`` for a pulley);
* refused: a moving finite plane (a belt's top: LAMMPS moves a region's geometry with its
  surface), a moving plane whose velocity is not along one axis, a turning cylinder, a
  cylinder not along an axis, a finite cylinder (LAMMPS's open region cylinder is touched on
  its end rims, dem_edu's ends are open without a rim).

The surfaces agree wherever a particle's centre is on the wall's side. They differ only past
an overlap as large as the radius: dem_edu pushes a centre that has crossed a plane, or left
a drum, back with a deep overlap, and never touches a centre behind a finite plate's face;
LAMMPS does not see the first two and pushes the third out through the back.

Box: periodic axes of the engine's :class:`~dem_edu.dem.neighbors.Box` are periodic with the
same bounds; the others are shrink-wrapped with a minimum on both sides (``mm``) around the
particles (walls may lie outside the box), so no atom is ever lost. 2-D runs are the plane
z = 0 (``dimension 2``, ``fix enforce2d``, z periodic over ±a_max); 2-D disks
(``disc=True``) use ``fix nve/sphere disc`` (I = m a²/2). Each atom's density is written so
that LAMMPS's mass (4/3)πa³ρ is dem_edu's mass (in 2-D LAMMPS, too, takes a sphere's
volume). Neighbour skin: the engine's, rebuilt when needed (``neigh_modify delay 0 every 1
check yes``).

Output of the script (read back by :mod:`dem_edu.lammps.dump`): every ``every`` steps
``atoms.dump`` (id type radius mass x v ω, sorted by id, 17 digits), ``pairs.dump`` (the
interacting pairs: ids, the force on the first by the second, central and tangential parts
from ``compute pair/local``), and for each wall ``wall<K>.dump`` (the particles touching it,
the force on each and the contact point, from the wall fix's ``contacts`` array).
"""

from __future__ import annotations

import json
import math
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from dem_edu.contact.geometry import pair_constants
from dem_edu.contact.normal import HertzNormal, LinearNormal
from dem_edu.contact.tangential import (
    MindlinFriction,
    RollingResistance,
    TangentialFriction,
    TorsionResistance,
)
from dem_edu.dem.engine import PairInfo, Simulation, _model_for
from dem_edu.dem.walls import Cylinder, FinitePlane, Plane
from dem_edu.errors import require_int
from dem_edu.files import write_atomic
from dem_edu.lammps.dump import META

__all__ = ["DUMPS", "Export", "Inexpressible", "Translation", "export", "export_scene",
           "translate"]

#: The files the script writes (``wall<K>.dump`` once per wall).
DUMPS = ("atoms.dump", "pairs.dump")

#: Relative spread below which a per-contact parameter counts as one value.
UNIFORM = 1e-9

_AXES = "xyz"


class Inexpressible(ValueError):
    """A part of the simulation that LAMMPS cannot express (the message names it)."""


@dataclass(frozen=True)
class Translation:
    """The LAMMPS files as text: ``data`` (``data.lammps``), ``script`` (``in.lammps``),
    ``notes`` one line per mapping choice, ``n_steps`` and ``every`` of the run, ``dt`` [s],
    ``walls`` the number of walls (one ``wall<K>.dump`` each)."""

    data: str
    script: str
    notes: tuple[str, ...]
    n_steps: int
    every: int
    dt: float
    walls: int


@dataclass(frozen=True)
class Export:
    """An exported run: ``folder`` with ``data`` and ``script`` (paths), its
    :class:`Translation`, and ``command`` the line that runs it from inside the folder."""

    folder: Path
    data: Path
    script: Path
    translation: Translation

    @property
    def command(self) -> str:
        """``lmp -in in.lammps`` (one process; README shows ``mpirun``)."""
        return f"lmp -in {self.script.name}"


# --------------------------------------------------------------------------------------------
# Contact laws


def _g(x: float) -> str:
    return f"{float(x):.17g}"


def _one(name: str, value, where: str, why: str = "") -> float:
    """The single value of a per-contact parameter, or :class:`Inexpressible`."""
    arr = np.asarray(value, dtype=float).ravel()
    lo, hi = float(np.min(arr)), float(np.max(arr))
    if not hi - lo <= UNIFORM * max(abs(lo), abs(hi)):
        raise Inexpressible(f"{where}: {name} differs between the pairs ({lo:.6g} to {hi:.6g}); "
                            f"LAMMPS takes one value per pair of atom types{why}")
    return 0.5 * (lo + hi)


_STIFFNESS_WHY = (" (a stiffness k ∝ m* comes from a fixed contact time with polydisperse "
                  "radii: export a monodisperse scene, e.g. --spread 0)")


def _damping_words(gamma, m_star, where: str) -> tuple[str, float, float]:
    """(LAMMPS damping model, its coefficient, the coefficient per unit m* or NaN)."""
    g = np.asarray(gamma, dtype=float).ravel()
    if np.all(g == 0.0):
        return "mass_velocity", 0.0, 0.0
    per_mass = g / np.asarray(m_star, dtype=float).ravel()
    if np.ptp(per_mass) <= UNIFORM * np.max(np.abs(per_mass)):
        return "mass_velocity", float(np.mean(per_mass)), float(np.mean(per_mass))
    if np.ptp(g) <= UNIFORM * np.max(np.abs(g)):
        return "velocity", float(np.mean(g)), math.nan
    raise Inexpressible(f"{where}: the normal damping gamma differs between the pairs and is "
                        "not proportional to m* either; LAMMPS's damping is one value "
                        "('damping velocity') or one value per unit effective mass "
                        "('damping mass_velocity') per pair of atom types")


@dataclass(frozen=True)
class _Law:
    """One LAMMPS granular model (the words after ``pair_coeff I J`` or ``wall/gran``)."""

    words: str
    classic: str | None          # gran/hooke/history's six numbers, when they apply
    notes: tuple[str, ...]


def _law(model, info: PairInfo, where: str) -> _Law:
    """The granular words of ``model`` for the pairs of ``info`` (module docstring)."""
    k_n = info.R_star.size
    R, m = info.R_star, info.m_star
    notes = []
    if model.cohesion is not None:
        parts = getattr(model.cohesion, "parts", (model.cohesion,))
        names = ", ".join(type(p).__name__ for p in parts if p is not None)
        raise Inexpressible(f"{where}: the cohesion part ({names}) has no LAMMPS granular "
                            "sub-model (LAMMPS's granular cohesion is JKR or DMT adhesion only)")
    normal = model.normal
    limit = getattr(normal, "clip", "none") == "attractive"
    if isinstance(normal, LinearNormal):
        k = _one("the normal stiffness k", np.broadcast_to(normal.k, (k_n,)), where,
                 _STIFFNESS_WHY)
        kind, eta, per_mass = _damping_words(np.broadcast_to(normal.gamma, (k_n,)), m, where)
        words = f"hooke {_g(k)} {_g(eta)} damping {kind}"
        gamma_n = np.broadcast_to(normal.gamma, (k_n,))
        notes.append(f"{where}: LinearNormal -> hooke k_n = {k:.6g} N/m, damping {kind} "
                     f"{eta:.6g} {'1/s' if kind == 'mass_velocity' else 'N s/m'}")
    elif isinstance(normal, HertzNormal):
        E = _one("E*", np.broadcast_to(normal.E_star, (k_n,)), where)
        alpha = _one("the Hertz damping alpha", np.broadcast_to(normal.alpha, (k_n,)), where)
        beta = -alpha / math.sqrt(5.0)
        if not beta > -1.0:
            raise Inexpressible(f"{where}: Hertz damping alpha = {alpha:.6g} is beyond "
                                "LAMMPS's coeff_restitution range (alpha < sqrt 5)")
        e = math.exp(beta * math.pi / math.sqrt(1.0 - beta * beta)) if alpha > 0 else 1.0
        words = f"hertz {_g(4.0 / 3.0 * E)} {_g(e)} damping coeff_restitution"
        kind, per_mass = "coeff_restitution", math.nan
        gamma_n = alpha * np.sqrt(m)          # proportional to η_n at one overlap
        notes.append(f"{where}: HertzNormal -> hertz k_n = 4/3 E* = {4 * E / 3:.6g} Pa, damping "
                     f"coeff_restitution e = {e:.9g} (alpha = {alpha:.6g})")
    else:
        raise Inexpressible(f"{where}: the normal law {type(normal).__name__} has no LAMMPS "
                            "granular sub-model (LinearNormal -> hooke and HertzNormal -> hertz "
                            "are mapped)")
    classic = None
    t = model.tangential
    if t is None:
        words += " tangential linear_nohistory 0 0"
    else:
        if not isinstance(t, TangentialFriction):
            raise Inexpressible(f"{where}: the tangential law {type(t).__name__} has no "
                                "LAMMPS granular sub-model")
        if t.static_differs:
            raise Inexpressible(f"{where}: tangential mu_d differs from mu_s; LAMMPS's "
                                "sliding friction has one coefficient mu")
        mu = _one("mu_s", np.broadcast_to(t.mu_s, (k_n,)), where)
        x_gamma = _ratio("gamma_t", t.gamma, gamma_n, k_n, where, kind)
        if isinstance(t, MindlinFriction):
            G = _one("G*", np.broadcast_to(t.G_star, (k_n,)), where)
            words += f" tangential mindlin {_g(8.0 * G)} {_g(x_gamma)} {_g(mu)}"
            notes.append(f"{where}: MindlinFriction -> tangential mindlin k_t = 8 G* = "
                         f"{8 * G:.6g} Pa, x_gammat = {x_gamma:.6g}, mu = {mu:g}")
        else:
            k_t = _one("the tangential stiffness k_t", np.broadcast_to(t.k, (k_n,)), where,
                       _STIFFNESS_WHY)
            words += f" tangential linear_history {_g(k_t)} {_g(x_gamma)} {_g(mu)}"
            notes.append(f"{where}: TangentialFriction -> tangential linear_history k_t = "
                         f"{k_t:.6g} N/m, x_gammat = gamma_t/gamma = {x_gamma:.6g}, mu = {mu:g}")
            if kind == "mass_velocity" and model.rolling is None and model.torsion is None \
                    and not limit:
                classic = (f"{_g(k)} {_g(k_t)} {_g(per_mass)} {_g(x_gamma * per_mass)} "
                           f"{_g(mu)} 1")
    r = model.rolling
    if r is not None:
        if not isinstance(r, RollingResistance):
            raise Inexpressible(f"{where}: the rolling law {type(r).__name__} has no LAMMPS "
                                "sub-model")
        if r.static_differs:
            raise Inexpressible(f"{where}: rolling mu_d differs from mu_s; LAMMPS's rolling "
                                "sds has one coefficient")
        k_r = _one("the rolling stiffness k_r", np.broadcast_to(r.k, (k_n,)), where,
                   _STIFFNESS_WHY)
        g_r = _one("the rolling damping gamma_r", np.broadcast_to(r.gamma, (k_n,)), where,
                   _STIFFNESS_WHY)
        mu_r = _one("the rolling friction mu_r", np.broadcast_to(r.mu_s, (k_n,)), where)
        words += f" rolling sds {_g(k_r)} {_g(g_r)} {_g(mu_r)}"
        notes.append(f"{where}: RollingResistance -> rolling sds k_roll = {k_r:.6g} N/m, "
                     f"gamma_roll = {g_r:.6g} N s/m, mu_roll = {mu_r:g} (lever R* in both)")
    o = model.torsion
    if o is not None:
        if not isinstance(o, TorsionResistance):
            raise Inexpressible(f"{where}: the torsion law {type(o).__name__} has no LAMMPS "
                                "sub-model")
        if o.static_differs:
            raise Inexpressible(f"{where}: torsion mu_d differs from mu_s; LAMMPS's twisting "
                                "sds has one coefficient")
        k_o = _one("the twisting stiffness k_o R*^2", o.k * R**2, where)
        g_o = _one("the twisting damping gamma_o R*^2", o.gamma * R**2, where)
        mu_o = _one("the twisting limit mu_o R*", o.mu_s * R, where)
        words += f" twisting sds {_g(k_o)} {_g(g_o)} {_g(mu_o)}"
        notes.append(f"{where}: TorsionResistance -> twisting sds k_twist = k_o R*^2 = "
                     f"{k_o:.6g} N m/rad, gamma_twist = {g_o:.6g} N m s/rad, mu_twist = "
                     f"mu_o R* = {mu_o:.6g} m")
    if limit:
        words += " limit_damping"
        notes.append(f"{where}: clip='attractive' -> limit_damping")
    elif np.any(gamma_n > 0.0) and (t is not None or r is not None or o is not None):
        notes.append(f"{where}: the Coulomb limits take max(F_n, 0) in dem_edu and |F_n| in "
                     "LAMMPS, damping included: they differ while the dashpot makes F_n "
                     "attractive at the end of a contact (a sliding impact's friction impulse: "
                     "3.2 % more in LAMMPS at e = 0.5); clip='attractive' removes the "
                     "difference")
    return _Law(words=words, classic=classic, notes=tuple(notes))


def _ratio(name, gamma_t, gamma_n, k_n, where, kind) -> float:
    """x_γt = γ_t/γ_n, one value, or Inexpressible."""
    g_t = np.broadcast_to(np.asarray(gamma_t, dtype=float), (k_n,))
    g_n = np.broadcast_to(np.asarray(gamma_n, dtype=float), (k_n,))
    if np.all(g_t == 0.0):
        return 0.0
    if np.any(g_n == 0.0):
        raise Inexpressible(f"{where}: {name} > 0 with no normal damping; LAMMPS's tangential "
                            "damping is x_gammat times the normal one")
    if kind == "coeff_restitution":
        raise Inexpressible(f"{where}: {name} [N s/m] with Hertz damping; LAMMPS's tangential "
                            "damping is x_gammat times the overlap-dependent normal one")
    return _one(f"{name}/gamma", g_t / g_n, where)


# --------------------------------------------------------------------------------------------
# Pairs of particles to evaluate the models on


def _extremes(sim: Simulation, species: int) -> np.ndarray:
    """The lightest and the heaviest particle of a species (indices)."""
    idx = np.flatnonzero(sim.particles.species == species)
    m = sim.mass[idx]
    return np.unique([idx[np.argmin(m)], idx[np.argmax(m)]])


def _pair_info(sim: Simulation, a: np.ndarray, b: np.ndarray) -> PairInfo:
    p = sim.particles
    i, j = (g.ravel() for g in np.meshgrid(a, b, indexing="ij"))
    R, m = pair_constants(p.radius[i], p.mass[i], p.radius[j], p.mass[j])
    return PairInfo(i=i, j=j, species_i=p.species[i], species_j=p.species[j],
                    radius_i=p.radius[i], radius_j=p.radius[j], mass_i=p.mass[i],
                    mass_j=p.mass[j], R_star=R, m_star=m)


# --------------------------------------------------------------------------------------------
# Walls


def _axis_of(vector, tol: float = 1e-12) -> tuple[int, float] | None:
    """(axis, sign) when ``vector`` lies along a coordinate axis, else None."""
    v = np.asarray(vector, dtype=float)
    k = int(np.argmax(np.abs(v)))
    rest = np.delete(v, k)
    if np.all(np.abs(rest) <= tol * abs(v[k])) and v[k] != 0.0:
        return k, float(np.sign(v[k]))
    return None


def _axis_angle(R: np.ndarray) -> tuple[float, np.ndarray]:
    """The rotation angle [deg] and unit axis of the proper rotation matrix ``R``."""
    c = max(-1.0, min(1.0, (np.trace(R) - 1.0) / 2.0))
    theta = math.acos(c)
    if theta < 1e-12:
        return 0.0, np.array([0.0, 0.0, 1.0])
    if math.pi - theta < 1e-6:                       # a half turn: axis from R + I
        B = (R + np.eye(3)) / 2.0
        k = int(np.argmax(np.diag(B)))
        axis = B[:, k] / math.sqrt(B[k, k])
        return 180.0, axis / np.linalg.norm(axis)
    axis = np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    return math.degrees(theta), axis / np.linalg.norm(axis)


def _wall_lines(k: int, wall, law: _Law, depth: float, dim: int) -> tuple[list[str], str]:
    """(LAMMPS lines, note) of wall ``k``."""
    fix = f"fix wall{k} all"
    where = f"wall {k} ({type(wall).__name__})"
    if isinstance(wall, Plane):
        moving = bool(np.any(wall.velocity))
        along = _axis_of(wall.normal)
        if along is not None and not (dim == 2 and along[0] == 2):
            ax, sign = along
            pos = _g(wall.point[ax])
            bounds = f"{pos} NULL" if sign > 0 else f"NULL {pos}"
            shear = ""
            if moving:
                vel = _axis_of(wall.velocity)
                if vel is None:
                    raise Inexpressible(f"{where}: its belt velocity {wall.velocity.tolist()} "
                                        "is not along one axis; LAMMPS's 'shear' moves a wall "
                                        "along x, y or z")
                shear = f" shear {_AXES[vel[0]]} {_g(wall.velocity[vel[0]])}"
            return ([f"{fix} wall/gran granular {law.words} {_AXES[ax]}plane {bounds}{shear} "
                     "contacts"], f"{where}: {_AXES[ax]}plane {bounds}{shear}")
        if moving:
            raise Inexpressible(f"{where}: a moving plane whose normal {wall.normal.tolist()} is "
                                "not along an axis; LAMMPS's shear walls are xplane/yplane/zplane")
        p, n = wall.point, wall.normal
        return ([f"region wall{k} plane {_g(p[0])} {_g(p[1])} {_g(p[2])} {_g(n[0])} {_g(n[1])} "
                 f"{_g(n[2])} side in units box",
                 f"{fix} wall/gran/region granular {law.words} region wall{k} contacts"],
                f"{where}: region plane through {p.tolist()}, normal {n.tolist()}")
    if isinstance(wall, FinitePlane):
        if np.any(wall.velocity):
            raise Inexpressible(f"{where}: a moving finite plane (a belt's surface); LAMMPS "
                                "moves a region's geometry with its surface, so a surface "
                                "velocity on a fixed rectangle has no LAMMPS wall")
        u, v, n, p = wall.u_axis, wall.v_axis, wall.normal, wall.point
        R = np.column_stack([u, v, n])
        angle, axis = _axis_angle(R)
        (s0, s1), (t0, t1) = wall.u_range, wall.v_range
        lines = []
        rotate = ""
        if angle != 0.0:
            lines.append(f"variable wall{k}_angle equal {_g(math.radians(angle))}")
            rotate = (f" rotate v_wall{k}_angle {_g(p[0])} {_g(p[1])} {_g(p[2])} "
                      f"{_g(axis[0])} {_g(axis[1])} {_g(axis[2])}")
        lines.append(f"region wall{k} block {_g(p[0] + s0)} {_g(p[0] + s1)} {_g(p[1] + t0)} "
                     f"{_g(p[1] + t1)} {_g(p[2] - depth)} {_g(p[2])} side out open 1 open 2 "
                     f"open 3 open 4 open 5{rotate} units box")
        lines.append(f"{fix} wall/gran/region granular {law.words} region wall{k} contacts")
        return lines, (f"{where}: region block, only its top face kept (the rectangle), "
                       f"rotated {angle:.6g} deg about {np.round(axis, 12).tolist()}")
    if isinstance(wall, Cylinder):
        if wall.angular_velocity != 0.0:
            raise Inexpressible(f"{where}: a turning cylinder (angular_velocity = "
                                f"{wall.angular_velocity:g} rad/s); not mapped to LAMMPS")
        along = _axis_of(wall.axis)
        if along is None:
            raise Inexpressible(f"{where}: its axis {wall.axis.tolist()} is not along x, y or "
                                "z; LAMMPS's region cylinder is axis-aligned")
        if wall.length_range is not None:
            raise Inexpressible(f"{where}: a finite cylinder (length_range = "
                                f"{wall.length_range}); LAMMPS's open-ended region cylinder "
                                "is touched on its end rims, dem_edu's is not")
        ax, _ = along
        c = [float(wall.point[i]) for i in range(3) if i != ax]
        side = "in" if wall.inside else "out"
        return ([f"region wall{k} cylinder {_AXES[ax]} {_g(c[0])} {_g(c[1])} "
                 f"{_g(wall.radius)} INF INF side {side} units box",
                 f"{fix} wall/gran/region granular {law.words} region wall{k} contacts"],
                f"{where}: region cylinder along {_AXES[ax]}, side {side}")
    raise Inexpressible(f"{where}: this wall kind has no LAMMPS wall")


# --------------------------------------------------------------------------------------------
# The translation


def _check_engine(sim: Simulation) -> None:
    if sim.method != "velocity_verlet":
        raise Inexpressible(f"method = {sim.method!r}: LAMMPS's fix nve/sphere is velocity "
                            "Verlet (method='velocity_verlet')")
    if sim.local_damping != 0.0:
        raise Inexpressible(f"local_damping = {sim.local_damping!r}: Cundall's local damping "
                            "has no LAMMPS fix (fix viscous is a dashpot to the lab frame)")
    if sim.steps != 0:
        raise Inexpressible(f"the simulation has run {sim.steps} steps: export it before it "
                            "runs (its contact history cannot be written to a data file)")


def _box(sim: Simulation, dim: int, skin: float) -> tuple[list[str], np.ndarray, np.ndarray]:
    """(boundary words, lo (3,), hi (3,))."""
    x, a = sim.x, sim.radius
    points = x
    a_max = float(np.max(a))
    lo = np.min(points, axis=0) - 2.0 * a_max - skin
    hi = np.max(points, axis=0) + 2.0 * a_max + skin
    span = hi - lo
    lo, hi = lo - 0.05 * span, hi + 0.05 * span
    bound = ["mm", "mm", "mm"]
    if sim.box is not None:
        for ax in np.flatnonzero(sim.box.periodic):
            bound[ax] = "p"
            lo[ax], hi[ax] = float(sim.box.lo[ax]), float(sim.box.hi[ax])
    if dim == 2:
        bound[2] = "p"
        lo[2], hi[2] = -a_max, a_max
    return bound, lo, hi


def _data(sim: Simulation, lo, hi, title: str) -> str:
    n = sim.n
    p = sim.particles
    types = p.species + 1
    density = sim.mass / (4.0 / 3.0 * math.pi * sim.radius**3)
    x = sim.x
    v, w = sim.v, sim.omega
    lines = [f"LAMMPS data file: {title} (dem_edu export, SI units)", "",
             f"{n} atoms", f"{int(types.max())} atom types", ""]
    for axis, (a, b) in zip(_AXES, zip(lo, hi, strict=True), strict=True):
        lines.append(f"{_g(a)} {_g(b)} {axis}lo {axis}hi")
    lines += ["", "Atoms # sphere", ""]
    # one row per particle: string formatting of the data file, written once before the run
    lines += [f"{k + 1} {t} {_g(2 * r)} {_g(d)} {_g(xx)} {_g(yy)} {_g(zz)}"
              for k, (t, r, d, (xx, yy, zz)) in enumerate(zip(types, sim.radius, density, x,
                                                              strict=True))]
    lines += ["", "Velocities", ""]
    lines += [f"{k + 1} {_g(vv[0])} {_g(vv[1])} {_g(vv[2])} {_g(ww[0])} {_g(ww[1])} {_g(ww[2])}"
              for k, (vv, ww) in enumerate(zip(v, w, strict=True))]
    return "\n".join(lines) + "\n"


def translate(sim: Simulation, n_steps: int, *, every: int = 100, title: str = "a dem_edu run",
              dumps: bool = True, contacts: bool = True) -> Translation:
    """The LAMMPS data file and input script of ``sim`` over ``n_steps`` steps of its Δt
    (module docstring for the mapping), dumps every ``every`` steps (``dumps`` False: none;
    ``contacts`` False: atoms only). Raises :class:`Inexpressible` naming the first part LAMMPS
    cannot express."""
    n_steps = require_int("n_steps", n_steps, minimum=0)
    every = require_int("every", every, minimum=1)
    _check_engine(sim)
    p = sim.particles
    dim = p.dim
    species = np.unique(p.species)
    if not np.array_equal(species, np.arange(species.size)):
        raise Inexpressible(f"species {species.tolist()}: LAMMPS atom types are 1..T, so the "
                            "species must be 0..T-1 with none missing")
    notes = []
    # the particle pairs, one model per pair of types
    pair_lines = []
    classic = []
    for s1 in species:
        for s2 in species[species >= s1]:
            a, b = _extremes(sim, int(s1)), _extremes(sim, int(s2))
            info = _pair_info(sim, a, b)
            where = f"particle pairs of species {s1} and {s2}"
            law = _law(_model_for(sim._pair_spec, info), info, where)
            notes += law.notes
            classic.append(law.classic)
            pair_lines.append(f"pair_coeff {s1 + 1} {s2 + 1} {law.words}")
    if species.size == 1 and classic[0] is not None:
        pair = [f"pair_style gran/hooke/history {classic[0]}", "pair_coeff * *"]
        notes.append("particle pairs: the classic pair_style gran/hooke/history (k_n k_t gamma_n "
                     "gamma_t mu dampflag), gamma per unit effective mass")
    else:
        pair = ["pair_style granular", *pair_lines]
    # the walls, one model for every species
    skin = float(sim.skin)
    depth = 2.0 * float(np.max(sim.radius)) + skin
    wall_lines = []
    for k, wall in enumerate(sim.walls):
        words = None
        for s in species:
            info = sim._wall_info(_extremes(sim, int(s)), k)   # the engine's own
            law = _law(_model_for(sim._wall_specs[k], info), info,
                       f"wall {k} ({type(wall).__name__})")
            if words is not None and law.words != words.words:
                raise Inexpressible(f"wall {k}: its contact model differs between species; "
                                    "one LAMMPS wall fix takes one model")
            words = law
        if words is None:
            continue
        notes += words.notes
        lines, note = _wall_lines(k, wall, words, depth, dim)
        wall_lines += lines
        notes.append(note)
    bound, lo, hi = _box(sim, dim, skin)
    g = sim.gravity
    g_norm = float(np.linalg.norm(g))
    lines = [f"# {title}: written by dem_edu (dem_edu.lammps.export); SI units",
             "units si", f"dimension {dim}", f"boundary {' '.join(bound)}",
             "atom_style sphere", "atom_modify map array", "newton off", "comm_modify vel yes",
             "read_data data.lammps",
             f"neighbor {_g(skin)} bin", "neigh_modify delay 0 every 1 check yes",
             *pair, *wall_lines]
    if g_norm > 0.0:
        gv = g / g_norm
        lines.append(f"fix gravity all gravity {_g(g_norm)} vector {_g(gv[0])} {_g(gv[1])} "
                     f"{_g(gv[2])}")
    lines.append("fix integrate all nve/sphere" + (" disc" if p.disc else ""))
    if dim == 2:
        lines.append("fix plane all enforce2d")
    lines += [f"timestep {_g(sim.dt)}", "thermo_style custom step atoms ke",
              "thermo_modify norm no", f"thermo {max(n_steps // 10, 1)}"]
    if dumps:
        lines += [f"dump atoms all custom {every} atoms.dump id type radius mass x y z vx vy vz "
                  "omegax omegay omegaz",
                  "dump_modify atoms sort id format float %.17g"]
        if contacts:
            lines += ["compute pair_force all pair/local fx fy fz p1 p2 p3",
                      "compute pair_ids all property/local patom1 patom2",
                      f"dump pairs all local {every} pairs.dump index c_pair_ids[1] "
                      "c_pair_ids[2] c_pair_force[1] c_pair_force[2] c_pair_force[3] "
                      "c_pair_force[4] c_pair_force[5] c_pair_force[6]",
                      "dump_modify pairs format float %.17g"]
            for k in range(len(sim.walls)):
                cols = " ".join(f"f_wall{k}[{c}]" for c in range(1, 8))
                lines += [f"dump wall{k} all custom {every} wall{k}.dump id {cols}",
                          f"dump_modify wall{k} sort id format float %.17g thresh f_wall{k}[1] "
                          "> 0"]
    lines += [f"run {n_steps}", 'print "DEMEDU done steps $(step) atoms $(atoms)"']
    notes.insert(0, f"{sim.n} atoms, {species.size} type(s), dim {dim}, dt = {sim.dt:.6g} s, "
                    f"{n_steps} steps, boundary {' '.join(bound)}")
    return Translation(data=_data(sim, lo, hi, title), script="\n".join(lines) + "\n",
                       notes=tuple(notes), n_steps=n_steps, every=every, dt=float(sim.dt),
                       walls=len(sim.walls))


def export(sim: Simulation, out, n_steps: int, *, every: int = 100,
           title: str = "a dem_edu run", contacts: bool = True,
           option: str = "out") -> Export:
    """Write ``data.lammps`` and ``in.lammps`` of :func:`translate` into the folder ``out``
    (created if missing; a file there is refused, naming ``option``). Nothing is written when
    the translation is refused. Each file is complete or absent
    (:func:`dem_edu.files.write_atomic`)."""
    t = translate(sim, n_steps, every=every, title=title, contacts=contacts)
    folder = Path(out)
    if folder.exists() and not folder.is_dir():
        raise ValueError(f"{option} = {os.fspath(out)!r} is not allowed: it is a file; give a "
                         "folder for the LAMMPS input")
    folder.mkdir(parents=True, exist_ok=True)
    data = write_atomic(folder / "data.lammps", t.data, option=option)
    script = write_atomic(folder / "in.lammps", t.script, option=option)
    write_atomic(folder / "notes.txt", "\n".join(t.notes) + "\n", option=option)
    box = None if sim.box is None else {"lo": sim.box.lo.tolist(), "hi": sim.box.hi.tolist(),
                                        "periodic": sim.box.periodic.tolist()}
    meta = {"title": title, "n": sim.n, "dim": sim.particles.dim, "disc": sim.particles.disc,
            "dt": float(sim.dt), "gravity": sim.gravity.tolist(), "box": box,
            "walls": len(sim.walls), "n_steps": t.n_steps, "every": t.every}
    write_atomic(folder / META, json.dumps(meta, indent=2) + "\n", option=option)
    return Export(folder=folder, data=data, script=script, translation=t)


def export_scene(scene, out, *, every: int | None = None, contacts: bool = True,
                 option: str = "out") -> Export:
    """:func:`export` of a built scene (:mod:`dem_edu.scenes`) over its ``t_end``
    (``scene.n_steps`` steps), dumping every ``every`` steps (default the scene's frame
    interval); the scene's notes on its preset head ``notes.txt``."""
    ex = export(scene.sim, out, scene.n_steps, every=scene.every if every is None else every,
                title=f"the {scene.name} scene, preset {scene.preset.name!r}", contacts=contacts,
                option=option)
    text = "\n".join([*scene.notes, *ex.translation.notes]) + "\n"
    write_atomic(ex.folder / "notes.txt", text, option=option)
    return ex
