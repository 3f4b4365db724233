r"""Contact laws between two particles (seed, "General Principles"), vectorised over contacts.

Sign convention (stated once, used by every module of the package)
-------------------------------------------------------------------
For a pair (i, j) with centres r_i, r_j [m], radii a_i, a_j [m] and velocities v_i, v_j [m/s]:

* the unit normal **points from j to i**: :math:`n = (r_i - r_j)/|r_i - r_j|`;
* the overlap is :math:`\delta = a_i + a_j - |r_i - r_j|` [m], **> 0 in contact**;
* the overlap rate is :math:`\dot\delta = -(v_i - v_j)\cdot n` [m/s], **> 0 while the
  particles approach** (loading) and < 0 while they separate;
* a normal force f [N] is **positive when repulsive**; the force on i is :math:`+f\,n` and the
  force on j is :math:`-f\,n` (equal and opposite).

A particle touching a flat wall is the pair (i, wall): n is the wall's unit normal on the
particle's side (it points from the wall to the particle), :math:`\delta = a_i - (r_i - p)\cdot
n` with p a point of the wall plane, and :math:`\dot\delta = -(v_i - v_w)\cdot n`.

Slips in the seed
-----------------
The seed defines :math:`n = (r_i - r_j)/|r_i - r_j|` but calls it the "vector pointing from i
to j": that vector points from **j to i** (r_i - r_j is the arrow whose tip is at r_i). It
writes the overlap as :math:`\delta = (a_i + a_j) - (r_i - r_j)\cdot n`, which with its own n
is the same number as :math:`a_i + a_j - |r_i - r_j|` (because
:math:`(r_i - r_j)\cdot n = |r_i - r_j|`); the package uses the distance form. The seed's normal
law :math:`f^n = k\delta + \gamma_0 v_n` needs :math:`v_n = \dot\delta` (approach speed,
positive on loading) for the dashpot to resist the motion, which is the convention above.

Modules
-------
* :mod:`dem_edu.contact.normal` -- normal laws (linear spring-dashpot, Hertz, Luding's
  adhesive elasto-plastic law with memory) as parameter dataclasses, each with a pure,
  vectorised ``force(delta, delta_dot, ...)`` returning the force and the updated per-contact
  history; and the force-overlap tracer for prescribed overlap paths.
* :mod:`dem_edu.contact.model` -- the contact model composed of a normal law and the optional
  parts a scene names (tangential, rolling, torsion, cohesion), and the contact kinematics.
* :mod:`dem_edu.contact.tangential` -- the stick-slip spring-slider: sliding friction, rolling
  and torsion resistance.
* :mod:`dem_edu.contact.cohesion` -- liquid bridges and the ratchet effect's pull-back spring.
* :mod:`dem_edu.contact.collision` -- one two-particle collision stepped by the integrators,
  with its measured restitution, contact time, largest overlap and force.
* :mod:`dem_edu.contact.parameters` -- physical parameters in (restitution, contact time,
  Young's modulus, Poisson's ratio, density, radius), stiffness, damping, contact time and the
  critical and recommended Δt out, each with its derivation.

>>> import numpy as np
>>> g = pair_geometry(np.array([[1.5, 0.0]]), np.array([[0.0, 0.0]]),
...                   np.array([[-1.0, 0.0]]), np.array([[1.0, 0.0]]), 1.0, 1.0)
>>> g.n.tolist(), g.delta.tolist(), g.delta_dot.tolist()
([[1.0, 0.0]], [0.5], [2.0])
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dem_edu.contact.normal import (
    CLIP_CHOICES,
    ForceTrace,
    HertzNormal,
    LinearNormal,
    LudingBranches,
    LudingNormal,
    NormalForce,
    NormalLaw,
    hertz_force,
    linear_force,
    luding_branches,
    luding_force,
    overlap_path,
    trace_force,
)
from dem_edu.contact.parameters import (
    HertzImpact,
    HertzParameters,
    LinearCollision,
    LinearParameters,
    PairProperties,
    TimeStep,
    effective_mass,
    effective_modulus,
    effective_radius,
    hertz_alpha_closed_form,
    hertz_alpha_from_restitution,
    hertz_from_restitution,
    hertz_impact,
    hertz_restitution,
    hertz_time_step,
    linear_collision,
    linear_from_restitution,
    linear_from_stiffness,
    linear_time_step,
    pair_properties,
    rayleigh_time_step,
)

__all__ = [
    "CLIP_CHOICES",
    "ContactGeometry",
    "ForceTrace",
    "HertzImpact",
    "HertzNormal",
    "HertzParameters",
    "LinearCollision",
    "LinearNormal",
    "LinearParameters",
    "LudingBranches",
    "LudingNormal",
    "NormalForce",
    "NormalLaw",
    "PairProperties",
    "TimeStep",
    "effective_mass",
    "effective_modulus",
    "effective_radius",
    "hertz_alpha_closed_form",
    "hertz_alpha_from_restitution",
    "hertz_force",
    "hertz_from_restitution",
    "hertz_impact",
    "hertz_restitution",
    "hertz_time_step",
    "linear_collision",
    "linear_force",
    "linear_from_restitution",
    "linear_from_stiffness",
    "linear_time_step",
    "luding_branches",
    "luding_force",
    "overlap_path",
    "pair_geometry",
    "pair_properties",
    "rayleigh_time_step",
    "trace_force",
    "wall_geometry",
]


@dataclass(frozen=True)
class ContactGeometry:
    """Normal geometry of M pairs in the package's sign convention (module docstring).

    ``n`` (M, dim) unit normal from j to i [-]; ``delta`` (M,) overlap [m] (> 0 in contact);
    ``delta_dot`` (M,) overlap rate [m/s] (> 0 approaching); ``distance`` (M,) centre
    distance |r_i - r_j| [m] (for a wall: the signed distance (r_i - p)·n).
    """

    n: np.ndarray
    delta: np.ndarray
    delta_dot: np.ndarray
    distance: np.ndarray


def _pairs(name: str, value, dim: int | None = None) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.ndim == 1:
        arr = arr[np.newaxis, :]
    if arr.ndim != 2 or (dim is not None and arr.shape[1] != dim):
        want = f"(M, {dim})" if dim is not None else "(M, dim)"
        raise ValueError(f"{name} has shape {np.shape(value)}: it must have shape {want}")
    return arr


def pair_geometry(r_i, r_j, v_i, v_j, a_i, a_j) -> ContactGeometry:
    r"""n = (r_i - r_j)/|r_i - r_j|, δ = a_i + a_j - |r_i - r_j|, δ̇ = -(v_i - v_j)·n.

    Seed, "Linear normal contact model" (with its "from i to j" slip corrected: n points from
    j to i; see the module docstring).  Vectorised over M pairs, no loops.

    Parameters
    ----------
    r_i, r_j : (M, dim) centres [m] (a single pair may be given as (dim,)).
    v_i, v_j : (M, dim) velocities [m/s].
    a_i, a_j : radii [m], scalars or (M,).

    Returns a :class:`ContactGeometry`.  Coincident centres (n undefined) raise ``ValueError``
    naming the first such pair.
    """
    r_i = _pairs("r_i", r_i)
    dim = r_i.shape[1]
    r_j, v_i, v_j = (_pairs(name, x, dim) for name, x in (("r_j", r_j), ("v_i", v_i),
                                                          ("v_j", v_j)))
    r_ij = r_i - r_j
    distance = np.sqrt(np.einsum("md,md->m", r_ij, r_ij))
    if np.any(distance == 0.0):
        m = int(np.flatnonzero(distance == 0.0)[0])
        raise ValueError(f"r_i[{m}] = r_j[{m}] = {r_i[m].tolist()} is not allowed: coincident "
                         "centres leave the normal n undefined")
    n = r_ij / distance[:, np.newaxis]
    delta = np.asarray(a_i, dtype=float) + np.asarray(a_j, dtype=float) - distance
    delta_dot = -np.einsum("md,md->m", v_i - v_j, n)
    return ContactGeometry(n=n, delta=np.broadcast_to(delta, distance.shape).copy(),
                           delta_dot=delta_dot, distance=distance)


def wall_geometry(r, v, a, point, normal, v_wall=None) -> ContactGeometry:
    r"""δ = a - (r - p)·n, δ̇ = -(v - v_w)·n for M spheres against one flat wall.

    ``r``, ``v`` (M, dim) centres [m] and velocities [m/s]; ``a`` radii [m] (scalar or (M,));
    ``point`` (dim,) a point p of the wall plane [m]; ``normal`` (dim,) the wall's normal on the
    particles' side (normalised here) [-]; ``v_wall`` (dim,) the wall's velocity [m/s]
    (default at rest).  n (from the wall, j, to the sphere, i) is the same for every pair.
    """
    r = _pairs("r", r)
    dim = r.shape[1]
    v = _pairs("v", v, dim)
    p = np.asarray(point, dtype=float).reshape(-1)
    nw = np.asarray(normal, dtype=float).reshape(-1)
    if p.shape != (dim,) or nw.shape != (dim,):
        raise ValueError(f"point {np.shape(point)} and normal {np.shape(normal)} must have "
                         f"shape ({dim},)")
    length = float(np.linalg.norm(nw))
    if not np.isfinite(length) or length == 0.0:
        raise ValueError(f"normal = {normal!r} is not allowed: it must be a finite non-zero "
                         "vector")
    nw = nw / length
    vw = np.zeros(dim) if v_wall is None else np.asarray(v_wall, dtype=float).reshape(dim)
    distance = (r - p) @ nw
    delta = np.asarray(a, dtype=float) - distance
    return ContactGeometry(n=np.broadcast_to(nw, r.shape).copy(),
                           delta=np.broadcast_to(delta, distance.shape).copy(),
                           delta_dot=-((v - vw) @ nw), distance=distance)


# The composition imports pair_geometry/wall_geometry from this module, so it comes last.
from dem_edu.contact.model import (  # noqa: E402
    ContactForces,
    ContactModel,
    ContactState,
    Kinematics,
    PartResult,
    coulomb_load,
    kinematics,
    wall_kinematics,
)

__all__ += [
    "ContactForces",
    "ContactModel",
    "ContactState",
    "Kinematics",
    "PartResult",
    "coulomb_load",
    "kinematics",
    "wall_kinematics",
]

from dem_edu.contact.cohesion import (  # noqa: E402
    LiquidBridge,
    RatchetCohesion,
    capillary_force,
    rupture_distance,
)
from dem_edu.contact.collision import (  # noqa: E402
    CollisionResult,
    collide,
    collision_model,
)
from dem_edu.contact.tangential import (  # noqa: E402
    RollingResistance,
    SpringSlider,
    TangentialFriction,
    TorsionResistance,
    rolling_velocity,
    spring_slider,
    torsion_velocity,
)

__all__ += [
    "CollisionResult",
    "LiquidBridge",
    "RatchetCohesion",
    "RollingResistance",
    "SpringSlider",
    "TangentialFriction",
    "TorsionResistance",
    "capillary_force",
    "collide",
    "collision_model",
    "rolling_velocity",
    "rupture_distance",
    "spring_slider",
    "torsion_velocity",
]
