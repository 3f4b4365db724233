r"""Contact geometry and kinematics (seed, "General Principles"), vectorised over M contacts.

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

Kinematics at the contact point (contact_laws.md §2.1, MercuryDPM and LAMMPS agree)
-----------------------------------------------------------------------------------
The contact point is the middle of the overlap, c = r_i - a'_i n, with the corrected (branch)
radii :math:`a'_k = a_k - \delta/2` (against a wall :math:`a'_j = 0`). The relative velocity
of i with respect to j at c is

.. math:: v_{rel} = v_i - v_j + a'_i\,n\times\omega_i + a'_j\,n\times\omega_j,
   \qquad v_t = v_{rel} - n\,(n\cdot v_{rel}) = v_{rel} + \dot\delta\, n

(the rotational terms are normal to n, so :math:`n\cdot v_{rel} = (v_i - v_j)\cdot n =
-\dot\delta`). The kinematics carry v_rel; v_t is computed when asked for
(:attr:`~dem_edu.contact.types.Kinematics.v_t`).

Checked and per-step entry points
---------------------------------
:func:`pair_geometry` and :func:`wall_geometry` check their inputs (shapes, coincident centres,
a zero wall normal) and are for lessons and set-up code. :func:`kinematics` and
:func:`wall_kinematics` are **the per-step path**: they check only the shapes (O(1), no pass
over the data) and compute with column-major (M, 3) arrays (:func:`~dem_edu.contact.types.
columns`; a C-ordered input is converted with one copy). Coincident centres give NaN there:
an engine never builds such a pair (a neighbour search returns distinct particles).

>>> import numpy as np
>>> g = pair_geometry(np.array([[1.5, 0.0]]), np.array([[0.0, 0.0]]),
...                   np.array([[-1.0, 0.0]]), np.array([[1.0, 0.0]]), 1.0, 1.0)
>>> g.n.tolist(), g.delta.tolist(), g.delta_dot.tolist()
([[1.0, 0.0]], [0.5], [2.0])
"""

from __future__ import annotations

import numpy as np

from dem_edu.contact.types import ContactGeometry, Kinematics
from dem_edu.contact.vectors import columns, cross, dot
from dem_edu.errors import require_unit_vector, require_vector, require_vectors

__all__ = [
    "pair_geometry",
    "wall_geometry",
    "kinematics",
    "wall_kinematics",
    "pair_constants",
]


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
    j to i; see the module docstring).  Vectorised over M pairs, no loops; checked.

    Parameters
    ----------
    r_i, r_j : (M, dim) centres [m] (a single pair may be given as (dim,)), dim 2 or 3.
    v_i, v_j : (M, dim) velocities [m/s].
    a_i, a_j : radii [m], scalars or (M,).

    Returns a :class:`~dem_edu.contact.types.ContactGeometry`.  Coincident centres (n
    undefined) raise ``ValueError`` naming the first such pair.
    """
    r_i = _pairs("r_i", r_i)
    dim = r_i.shape[1]
    r_j, v_i, v_j = (_pairs(name, x, dim) for name, x in (("r_j", r_j), ("v_i", v_i),
                                                          ("v_j", v_j)))
    r_ij = r_i - r_j
    distance = np.sqrt(np.sum(r_ij * r_ij, axis=1))
    if np.any(distance == 0.0):
        m = int(np.flatnonzero(distance == 0.0)[0])
        raise ValueError(f"r_i[{m}] = r_j[{m}] = {r_i[m].tolist()} is not allowed: coincident "
                         "centres leave the normal n undefined")
    n = r_ij / distance[:, np.newaxis]
    delta = np.asarray(a_i, dtype=float) + np.asarray(a_j, dtype=float) - distance
    delta_dot = -np.sum((v_i - v_j) * n, axis=1)
    return ContactGeometry(n=n, delta=np.broadcast_to(delta, distance.shape).copy(),
                           delta_dot=delta_dot, distance=distance)


def _wall_normal(point, normal, dim: int) -> tuple[np.ndarray, np.ndarray]:
    """The wall's point p (dim,) and unit normal (dim,), checked."""
    return require_vector("point", point, (dim,)), require_unit_vector("normal", normal, (dim,))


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
    p, nw = _wall_normal(point, normal, dim)
    vw = np.zeros(dim) if v_wall is None else np.asarray(v_wall, dtype=float).reshape(dim)
    distance = (r - p) @ nw
    delta = np.asarray(a, dtype=float) - distance
    return ContactGeometry(n=np.broadcast_to(nw, r.shape).copy(),
                           delta=np.broadcast_to(delta, distance.shape).copy(),
                           delta_dot=-((v - vw) @ nw), distance=distance)


def _vectors(name: str, value) -> np.ndarray:
    """(M, 3) column-major, or a ValueError naming the shape (an O(1) check)."""
    arr = value if isinstance(value, np.ndarray) and value.ndim == 2 else require_vectors(
        name, value)
    if arr.shape[1] != 3:
        raise ValueError(f"{name} has shape {arr.shape}: it must have shape (M, 3)")
    return columns(arr)


def kinematics(r_i, v_i, omega_i, a_i, m_i, r_j, v_j, omega_j, a_j, m_j, *, R_star=None,
               m_star=None) -> Kinematics:
    r"""Sphere-sphere :class:`~dem_edu.contact.types.Kinematics`: n, δ, δ̇ and
    :math:`v_t` of :math:`v_{rel} = v_i - v_j + a'_i n\times\omega_i + a'_j n\times\omega_j`.

    ``r_*`` (M, 3) centres [m], ``v_*`` (M, 3) velocities [m/s], ``omega_*`` (M, 3) angular
    velocities [rad/s] (column-major arrays are used without a copy), ``a_*`` radii [m] and
    ``m_*`` masses [kg] (scalars or (M,)). R* = a_i a_j/(a_i + a_j), m* = m_i m_j/(m_i + m_j),
    computed here unless given: they are constants of the pair, which an engine computes once
    per neighbour list (:func:`pair_constants`) rather than at every step. ``r_j = None``:
    ``r_i`` is then the separation r_i - r_j itself (a periodic box's minimum image, which an
    engine has already computed to find the touching pairs).
    2-D disks are the plane z = 0 with spins about z (padding; the benchmark measures it).
    The per-step path: shapes are checked, values are not (module docstring).
    """
    separation = r_j is None
    r_i, v_i, w_i, v_j, w_j = (_vectors(nm, x) for nm, x in (
        ("r_i", r_i), ("v_i", v_i), ("omega_i", omega_i), ("v_j", v_j), ("omega_j", omega_j)))
    if not separation:
        r_j = _vectors("r_j", r_j)
    m = r_i.shape[0]
    for name, arr in (("r_j", r_i if separation else r_j), ("v_i", v_i), ("v_j", v_j),
                      ("omega_i", w_i), ("omega_j", w_j)):
        if arr.shape[0] != m:
            raise ValueError(f"{name} has {arr.shape[0]} rows but r_i has {m}: every (M, 3) "
                             "input must have the same M")
    a_i = a_i if isinstance(a_i, np.ndarray) else float(a_i)
    a_j = a_j if isinstance(a_j, np.ndarray) else float(a_j)
    n = r_i.copy(order="F") if separation else r_i - r_j   # r_ij, normalised in place
    distance = np.sqrt(dot(n, n))
    n *= (1.0 / distance)[:, np.newaxis]
    delta = (a_i + a_j) - distance
    v_rel = v_i - v_j                                    # v_ij, plus the spins' part below
    v_n = dot(v_rel, n)                                  # = -δ̇
    half = 0.5 * delta
    lever_i = a_i - half
    lever_j = a_j - half
    w = lever_i[:, np.newaxis] * w_i
    w += lever_j[:, np.newaxis] * w_j
    v_rel += cross(n, w)
    if R_star is None or m_star is None:
        R_star, m_star = pair_constants(a_i, m_i, a_j, m_j)
    return Kinematics(n=n, delta=delta, delta_dot=-v_n, v_rel=v_rel, omega_i=w_i, omega_j=w_j,
                      a_i=a_i, a_j=a_j, R_star=R_star, m_star=m_star, lever_i=lever_i,
                      lever_j=lever_j, wall=False)


def pair_constants(a_i, m_i, a_j, m_j):
    """(R*, m*) = (a_i a_j/(a_i + a_j), m_i m_j/(m_i + m_j)) [m], [kg] of sphere pairs.

    Radii [m] and masses [kg] scalars or (M,). They do not change while a pair is listed, so a
    caller that keeps a neighbour list computes them once per list and passes them to
    :func:`kinematics` (``R_star=``, ``m_star=``).

    >>> pair_constants(1.0, 2.0, 1.0, 2.0)
    (0.5, 1.0)
    """
    return a_i * a_j / (a_i + a_j), m_i * m_j / (m_i + m_j)


def wall_kinematics(r, v, omega, a, m, point, normal, v_wall=None) -> Kinematics:
    r"""Sphere-wall :class:`~dem_edu.contact.types.Kinematics` (the wall is j: rigid, not
    rotating at the contact point's scale).

    n the wall's unit normal on the sphere's side, δ = a - (r - p)·n, δ̇ = -(v - v_w)·n;
    :math:`v_{rel} = v - v_w + a'\,n\times\omega` with a' = a - δ/2 (a'_j = 0); R* = a, m* = m,
    a_j = inf, ω_j = 0. ``r``, ``v``, ``omega`` (M, 3) [m], [m/s], [rad/s]; ``a`` [m], ``m``
    [kg] scalars or (M,). One flat wall: ``point`` (3,) [m], ``normal`` (3,) (normalised
    here), ``v_wall`` (3,) [m/s] (default at rest, or moving in its own plane: a belt). Curved
    or bounded walls (:mod:`dem_edu.dem.walls`): ``point`` (M, 3) the wall's point nearest to
    each centre, ``normal`` (M, 3) unit normals (used as given) and ``v_wall`` (M, 3) the wall's
    velocity there (a drum's Ω × r). Shapes checked only.
    """
    r, v, w = _vectors("r", r), _vectors("v", v), _vectors("omega", omega)
    m_rows = r.shape[0]
    a = a if isinstance(a, np.ndarray) else float(a)
    if np.ndim(normal) == 2:                   # one normal and point per contact
        n, p = _vectors("normal", normal), _vectors("point", point)
        if n.shape[0] != m_rows or p.shape[0] != m_rows:
            raise ValueError(f"normal has {n.shape[0]} rows and point {p.shape[0]}, but r has "
                             f"{m_rows}: per-contact walls need one row per contact")
        distance = dot(r - p, n)
        v_rel = v if v_wall is None else v - _vectors("v_wall", v_wall)
        v_n = dot(v_rel, n)
    else:
        p, nw = _wall_normal(point, normal, 3)
        distance = r @ nw - p @ nw
        v_rel = v if v_wall is None else v - np.asarray(v_wall, dtype=float).reshape(3)
        v_n = v_rel @ nw
        n = np.empty((m_rows, 3), order="F")
        n[:] = nw
    delta = a - distance
    lever = a - 0.5 * delta
    v_c = cross(n, lever[:, np.newaxis] * w)
    v_c += v_rel
    mass = m if isinstance(m, np.ndarray) else float(m)
    return Kinematics(n=n, delta=delta, delta_dot=-v_n, v_rel=v_c, omega_i=w,
                      omega_j=np.zeros((m_rows, 3), order="F"), a_i=a, a_j=np.inf, R_star=a,
                      m_star=mass, lever_i=lever, lever_j=np.zeros(m_rows), wall=True)
