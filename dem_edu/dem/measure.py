r"""What a granular run measures: energies, coordination, wall forces, the Love-Weber stress of
a region, and solid-fraction and velocity profiles.

The Love-Weber stress (Love 1927; Weber 1966; Christoffersen, Mehrabadi & Nemat-Nasser 1981)
of a region of volume V is the average of the contact forces' dyads,

.. math:: \sigma_{ab} = \frac{1}{V} \sum_c w_c\, f_{c,a}\, l_{c,b},

with :math:`f_c` the force on i by j [N] and :math:`l_c = x_i - x_j` the branch vector [m]
(against a wall: :math:`l_c = x_i - q`, q the contact point). **Sign convention: compression is
positive** (a repulsive f is parallel to l, so f·l > 0), as in soil mechanics; the
continuum-mechanics stress is :math:`-\sigma`. The kinetic (streaming) part is left out: it is
negligible in a dense bed at rest, and it is reported apart by :func:`kinetic_stress`.

Slab regions (``axis``, ``lo``, ``hi``): each contact counts with the fraction :math:`w_c` of
its branch segment that lies in the slab (the segment from x_j to x_i, or from q to x_i). For a
horizontal plane this makes :math:`\sum_c w_c f_{c,z} l_{c,z}` the integral over the slab of
the force carried across each plane, so in static equilibrium σ_zz averaged over a slab is the
slab average of the weight (of the particles whose centres are above) per unit area,
:func:`weight_above` with ``by="centre"``, an independent quantity computed from positions and
masses alone; where the bed is not layered across the slab, that is also the weight of the
material above the slab's mid-plane (:func:`weight_above`'s default, each mass spread over its
particle's volume).

Shapes and units: N particles, (N, 3) arrays, SI units; 2-D runs are the plane z = 0, where a
"volume" is an area [m²] (a slab is lo <= y < hi times the box's width).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from dem_edu.dem.engine import Contacts, Simulation

__all__ = [
    "Collision",
    "Energies",
    "Profiles",
    "coordination",
    "energies",
    "kinetic_stress",
    "love_weber_stress",
    "pair_collision",
    "stress_profile",
    "profiles",
    "segment_fraction",
    "slice_volume",
    "weight_above",
]


@dataclass(frozen=True)
class Energies:
    """``kinetic`` Σ m v²/2 and ``rotational`` Σ I ω²/2 [J] at one step."""

    kinetic: float
    rotational: float


def energies(sim: Simulation) -> Energies:
    """Translational and rotational kinetic energy [J] of the particles now."""
    return Energies(*sim.kinetic_energy())


def coordination(sim: Simulation) -> tuple[float, np.ndarray]:
    """(2 x touching particle pairs / N, contacts per particle (N,) int), walls excluded
    (LAMMPS ``compute contact/atom``'s average); touching is δ > 0."""
    c = sim.contacts()
    touching = c.delta > 0.0
    per = np.bincount(c.i[touching], minlength=sim.n) + np.bincount(c.j[touching],
                                                                    minlength=sim.n)
    return 2.0 * float(np.count_nonzero(touching)) / sim.n, per


def segment_fraction(z_a, z_b, lo: float, hi: float) -> np.ndarray:
    """The fraction (M,) of each segment [z_a, z_b] (either order) inside [lo, hi); a segment of
    zero length counts 1 if its point is inside. Vectorised."""
    z_a, z_b = np.asarray(z_a, dtype=float), np.asarray(z_b, dtype=float)
    low, high = np.minimum(z_a, z_b), np.maximum(z_a, z_b)
    length = high - low
    inside = np.clip(np.minimum(high, hi) - np.maximum(low, lo), 0.0, None)
    point = (low >= lo) & (low < hi)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(length > 0.0, inside / np.where(length > 0.0, length, 1.0),
                        point.astype(float))


def _region_volume(sim: Simulation, axis: int, lo: float, hi: float) -> float:
    box = sim.box
    if box is None:
        raise ValueError("a slab's volume needs the box's lateral size: give volume=...")
    dims = [k for k in range(sim.particles.dim) if k != axis]
    return (hi - lo) * math.prod(float(box.length[k]) for k in dims)


def love_weber_stress(sim: Simulation, *, axis: int | None = None, lo: float = -math.inf,
                      hi: float = math.inf, volume: float | None = None,
                      contacts: Contacts | None = None) -> np.ndarray:
    """σ (3, 3) [Pa] (2-D: [N/m]) of the region, compression positive (module docstring).

    ``axis`` (0, 1, 2) and ``lo`` <= coordinate < ``hi`` [m] a slab (default: every contact,
    w = 1); ``volume`` [m³] of the region (default for a slab: its thickness times the box's
    lateral lengths); ``contacts`` the evaluation to use (default: the last one).
    """
    c = sim.contacts() if contacts is None else contacts
    x = sim.x
    f = np.concatenate([c.force, c.wall_force])
    branch = np.concatenate([c.branch, c.wall_branch])
    if axis is None:
        weight = np.ones(f.shape[0])
        if volume is None:
            raise ValueError("volume = None is not allowed without a slab: give the region's "
                             "volume [m^3]")
    else:
        if axis not in (0, 1, 2):
            raise ValueError(f"axis = {axis!r} is not allowed: choose 0, 1 or 2")
        top = np.concatenate([x[c.i, axis], x[c.wall_i, axis]])
        bottom = top - branch[:, axis]
        weight = segment_fraction(bottom, top, lo, hi)
        if volume is None:
            volume = _region_volume(sim, axis, lo, hi)
    if not volume > 0.0:
        raise ValueError(f"volume = {volume!r} is not allowed: it must be > 0")
    return np.einsum("m,ma,mb->ab", weight, f, branch) / volume


def kinetic_stress(sim: Simulation, *, axis: int, lo: float, hi: float,
                   volume: float | None = None) -> np.ndarray:
    """The streaming part Σ m v'v'/V (3, 3) [Pa] of particles with centres in the slab (v' the
    velocity relative to the slab's mass-weighted mean), compression positive."""
    x, v, m = sim.x, sim.v, sim.mass
    inside = (x[:, axis] >= lo) & (x[:, axis] < hi)
    if volume is None:
        volume = _region_volume(sim, axis, lo, hi)
    if not np.any(inside):
        return np.zeros((3, 3))
    vm = np.average(v[inside], axis=0, weights=m[inside])
    dv = v[inside] - vm
    return np.einsum("m,ma,mb->ab", m[inside], dv, dv) / volume


def weight_above(sim: Simulation, z, *, axis: int | None = None,
                 by: str = "volume") -> np.ndarray:
    """The weight per unit area [Pa] (2-D: per unit length) above each height ``z`` (M,) [m]
    along ``axis`` (default: against gravity), from positions and masses alone:
    Σ_k m_k f_k(z) |g| / A, with A the box's lateral area and f_k the fraction of particle k's
    mass above z.

    ``by="volume"`` (default): the weight of the material above the plane, each particle's mass
    spread over its body (f_k its volume fraction above z; a 2-D disk's area fraction), which is
    what a continuum calls the weight above a plane. ``by="centre"``: each mass at its centre
    (f_k = 1 if x_k > z, else 0), the point masses the Love-Weber stress of a bed at rest
    balances exactly: its slab average equals the slab average of this weight (module docstring).
    The two agree on average over a slab; in a layered bed (next to a flat floor) they differ
    at a plane, because the centres of a layer all sit at one height."""
    g = float(np.linalg.norm(sim.gravity))
    if axis is None:
        if g == 0.0:
            raise ValueError("no gravity: give the axis")
        axis = int(np.argmax(np.abs(sim.gravity)))
    if by not in ("volume", "centre"):
        raise ValueError(f"by = {by!r} is not allowed: use 'volume' or 'centre'")
    up = -np.sign(sim.gravity[axis]) if g else 1.0
    h = up * sim.x[:, axis]
    z = up * np.atleast_1d(np.asarray(z, dtype=float))
    area = _region_volume(sim, axis, 0.0, 1.0)
    if by == "volume":
        a = sim.radius
        dim = 2 if sim.particles.disc else 3
        whole = slice_volume(np.zeros(1), a, -np.inf, np.inf, dim)
        share = sim.mass / whole                           # mass per unit volume (area)
        # a loop over the M heights only (N-vectors per height)
        above = np.array([float(np.sum(share * slice_volume(h, a, zz, np.inf, dim)))
                          for zz in z])
        return above * g / area
    order = np.argsort(h)
    cum = np.concatenate([[0.0], np.cumsum(sim.mass[order][::-1])])   # mass above, from top
    above = cum[h.size - np.searchsorted(h[order], z, side="right")]
    return above * g / area


@dataclass(frozen=True)
class Profiles:
    """Slab profiles along ``axis``: ``edges`` (B+1,) [m]; ``centres`` (B,) [m];
    ``solid_fraction`` (B,) [-] (exact sphere-slab, or disk-strip, intersections); ``velocity``
    (B, 3) [m/s] the mass-weighted mean velocity of the particles whose centres are in each bin
    (NaN where a bin has none); ``count`` (B,) particles per bin (by centre)."""

    axis: int
    edges: np.ndarray
    centres: np.ndarray
    solid_fraction: np.ndarray
    velocity: np.ndarray
    count: np.ndarray


def slice_volume(c, a, lo, hi, dim: int) -> np.ndarray:
    """Volume (3-D) or area (2-D) of each particle (centre c, radius a) between lo and hi."""
    u0 = np.clip(lo - c, -a, a)
    u1 = np.clip(hi - c, -a, a)
    if dim == 3:            # ∫ π (a² - u²) du
        def prim(u):
            return np.pi * (a**2 * u - u**3 / 3.0)
    else:                   # ∫ 2 sqrt(a² - u²) du
        def prim(u):
            r = np.clip(u / a, -1.0, 1.0)
            return a**2 * (r * np.sqrt(1.0 - r**2) + np.arcsin(r))
    return prim(u1) - prim(u0)


def profiles(sim: Simulation, edges, *, axis: int | None = None) -> Profiles:
    """Solid fraction and mean velocity in slabs ``edges`` (B+1,) [m] along ``axis`` (default:
    against gravity, else the last axis of the dimension). A loop over the B bins only."""
    dim = sim.particles.dim
    if axis is None:
        axis = int(np.argmax(np.abs(sim.gravity))) if np.any(sim.gravity) else dim - 1
    edges = np.asarray(edges, dtype=float)
    if edges.ndim != 1 or edges.size < 2 or np.any(np.diff(edges) <= 0.0):
        raise ValueError("edges must be an increasing 1-D array of at least two heights [m]")
    x, a, m, v = sim.x[:, axis], sim.radius, sim.mass, sim.v
    fraction = np.empty(edges.size - 1)
    velocity = np.full((edges.size - 1, 3), np.nan)
    count = np.zeros(edges.size - 1, dtype=np.int64)
    for b, (lo, hi) in enumerate(zip(edges[:-1], edges[1:], strict=True)):
        fraction[b] = float(np.sum(slice_volume(x, a, lo, hi, dim))) / _region_volume(
            sim, axis, lo, hi)
        inside = (x >= lo) & (x < hi)
        count[b] = int(np.count_nonzero(inside))
        if count[b]:
            velocity[b] = np.average(v[inside], axis=0, weights=m[inside])
    return Profiles(axis=axis, edges=edges, centres=0.5 * (edges[:-1] + edges[1:]),
                    solid_fraction=fraction, velocity=velocity, count=count)


@dataclass(frozen=True)
class Collision:
    """A two-particle impact measured from frames: ``e`` = -u_n(after)/u_n(before) the normal
    restitution [-], ``t_c`` the contact duration [s] (from the interpolated zero crossings of
    the overlap), ``t_start`` [s] when the contact began, ``steps_per_contact`` t_c/Δt."""

    e: float
    t_c: float
    t_start: float
    steps_per_contact: float


def _crossing(t, d, k) -> float:
    """Time where d crosses 0 between samples k-1 and k (linear interpolation)."""
    return float(t[k - 1] + (t[k] - t[k - 1]) * d[k - 1] / (d[k - 1] - d[k]))


def pair_collision(frames: dict, i: int = 0, j: int = 1) -> Collision:
    r"""The impact of particles ``i`` and ``j`` in ``frames`` (the format of
    :mod:`dem_edu.dem.output`, a frame every step or so): the overlap
    δ(t) = a_i + a_j - |x_i - x_j| is sampled at each frame, the contact runs from its first
    zero crossing upwards to the next downwards (each interpolated linearly between frames,
    so the frame interval's error on t_c is second order), and

    .. math:: e = -\frac{u_n(t_{end})}{u_n(t_{start})},\qquad u_n = (v_i - v_j)\cdot n,\quad
              n = (x_i - x_j)/|x_i - x_j|,

    taken at the first frame before and the first frame after the contact (no other force
    acts then). Raises ``ValueError`` when the frames hold no complete contact."""
    x = np.asarray(frames["x"], dtype=float)
    v = np.asarray(frames["v"], dtype=float)
    t = np.asarray(frames["t"], dtype=float)
    a = np.asarray(frames["radius"], dtype=float)
    b = x[:, i] - x[:, j]
    r = np.linalg.norm(b, axis=1)
    d = a[i] + a[j] - r
    on = np.flatnonzero(d > 0.0)
    if on.size == 0 or on[0] == 0:
        raise ValueError("the frames hold no contact that starts after the first frame")
    k0 = int(on[0])
    off = np.flatnonzero(d[k0:] <= 0.0)
    if off.size == 0:
        raise ValueError("the contact has not ended by the last frame: run longer")
    k1 = k0 + int(off[0])
    n = b / r[:, np.newaxis]
    u = np.einsum("fc,fc->f", v[:, i] - v[:, j], n)
    t0, t1 = _crossing(t, d, k0), _crossing(t, d, k1)
    dt = float(np.asarray(frames["dt"]))
    return Collision(e=float(-u[k1] / u[k0 - 1]), t_c=t1 - t0, t_start=t0,
                     steps_per_contact=(t1 - t0) / dt)


def stress_profile(sim: Simulation, edges, *, axis: int | None = None,
                   contacts: Contacts | None = None) -> np.ndarray:
    """σ_aa (B,) [Pa] (2-D: [N/m]) of slabs ``edges`` (B+1,) [m] along ``axis`` (default:
    against gravity): the Love-Weber stress (:func:`love_weber_stress`) of each slab, its
    component along the axis, compression positive. A loop over the B slabs only."""
    if axis is None:
        axis = int(np.argmax(np.abs(sim.gravity)))
    edges = np.asarray(edges, dtype=float)
    c = sim.contacts() if contacts is None else contacts
    return np.array([love_weber_stress(sim, axis=axis, lo=lo, hi=hi, contacts=c)[axis, axis]
                     for lo, hi in zip(edges[:-1], edges[1:], strict=True)])
