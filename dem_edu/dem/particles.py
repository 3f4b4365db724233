r"""Particle properties and initial state as arrays: spheres in 3-D, disks (or spheres) in 2-D.

Newton-Euler for each particle k (seed, "General Principles"):

.. math:: m_k \dot v_k = \sum_c F_{kc} + m_k g, \qquad I_k \dot\omega_k = \sum_c \tau_{kc},

with the contact forces and torques of :mod:`dem_edu.contact` (spheres need no orientation: the
engine integrates φ = ∫ω dt only to keep one state array).

Shapes and units: N particles; ``x``, ``v``, ``omega`` (N, 3) [m], [m/s], [rad/s]; ``radius``,
``mass``, ``inertia`` (N,) [m], [kg], [kg m²]; ``species`` (N,) int64 in [0, S).

**2-D** is the plane z = 0 with spins about z (the contact layer's padding: in-plane normals and
forces give exactly zero out-of-plane components, so nothing leaves the plane). A 2-D particle
is by default a sphere confined to the plane, m = (4/3)πa³ρ and I = (2/5)ma² (LAMMPS's
``atom_style sphere`` under ``dimension 2``); ``disc=True`` makes it a disk of unit areal
density ρ [kg/m²], m = πa²ρ and I = ma²/2 (LAMMPS ``set density/disc``).

>>> p = particles([[0.0, 0.0, 1e-3]], 1e-3, density=2500.0)
>>> round(float(p.mass[0]) * 1e6, 6), round(float(p.inertia[0] / (p.mass[0] * 1e-6)), 6)
(10.471976, 0.4)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["Particles", "particles"]


@dataclass(frozen=True, eq=False)
class Particles:
    """N particles: initial ``x``, ``v``, ``omega`` (N, 3); ``radius``, ``mass``, ``inertia``
    (N,); ``species`` (N,) int64; ``dim`` 2 or 3; ``disc`` 2-D disks, not spheres (module
    docstring). Read-only arrays."""

    x: np.ndarray
    v: np.ndarray
    omega: np.ndarray
    radius: np.ndarray
    mass: np.ndarray
    inertia: np.ndarray
    species: np.ndarray
    dim: int
    disc: bool = False

    @property
    def n(self) -> int:
        """The number of particles N."""
        return int(self.radius.size)

    @property
    def n_species(self) -> int:
        """S = max(species) + 1."""
        return int(self.species.max()) + 1


def _rows(name: str, value, n: int | None, dim: int | None) -> np.ndarray:
    arr = np.array(value, dtype=float)
    if arr.ndim == 1 and n in (None, 1) and arr.size in (2, 3):
        arr = arr[np.newaxis, :]
    if arr.ndim != 2 or arr.shape[1] not in (2, 3) or (n is not None and arr.shape[0] != n) or (
            dim is not None and arr.shape[1] not in (dim, 3)):
        rows = "N" if n is None else str(n)
        raise ValueError(f"{name} has shape {np.shape(value)}: it must have shape ({rows}, 2) or "
                         f"({rows}, 3)")
    bad = np.flatnonzero(~np.all(np.isfinite(arr), axis=1))
    if bad.size:
        k = int(bad[0])
        raise ValueError(f"{name}[{k}] = {arr[k].tolist()} is not allowed: it must be finite")
    return arr


def _per_particle(name: str, value, n: int, *, low_open: bool = True) -> np.ndarray:
    arr = np.array(value, dtype=float)
    if arr.ndim == 0:
        arr = np.full(n, float(arr))
    if arr.shape != (n,):
        raise ValueError(f"{name} has shape {np.shape(value)}: it must be a scalar or ({n},)")
    bad = np.flatnonzero(~(arr > 0.0) | ~np.isfinite(arr)) if low_open else np.flatnonzero(
        ~(arr >= 0.0) | ~np.isfinite(arr))
    if bad.size:
        k = int(bad[0])
        what = "> 0" if low_open else ">= 0"
        raise ValueError(f"{name}[{k}] = {float(arr[k])!r} is not allowed: it must be finite "
                         f"and {what}")
    return arr


def _pad(arr: np.ndarray, what: str, name: str) -> np.ndarray:
    """(N, 2) -> (N, 3) with z = 0 (2-D positions and velocities)."""
    if arr.shape[1] == 3:
        if np.any(arr[:, 2] != 0.0):
            k = int(np.flatnonzero(arr[:, 2] != 0.0)[0])
            raise ValueError(f"{name}[{k}] has z = {arr[k, 2]!r}: in 2-D {what} lies in the plane "
                             "z = 0")
        return arr
    return np.concatenate([arr, np.zeros((arr.shape[0], 1))], axis=1)


def particles(x, radius, *, density=None, mass=None, v=None, omega=None, species=None,
              dim: int | None = None, disc: bool = False) -> Particles:
    """:class:`Particles` from positions, radii and a density (or masses), checked.

    ``x`` (N, 3) or (N, 2) centres [m] (2 columns: 2-D); ``radius`` scalar or (N,) [m] > 0;
    ``density`` ρ [kg/m³] (``disc``: [kg/m²]) scalar or (N,), or ``mass`` [kg] (one of the two);
    ``v`` (N, dim) [m/s] and ``omega`` [rad/s] ((N, 3), or (N,) spins about z in 2-D), default
    zero; ``species`` scalar or (N,) ints >= 0 (default 0); ``dim`` 2 or 3 (default: from
    ``x``; 3-column positions with ``dim=2`` must have z = 0); ``disc`` 2-D disks (module
    docstring). Moments of inertia: I = c m a² with c = 2/5 (sphere) or 1/2 (disk).
    """
    pos = _rows("x", x, None, None)
    n = pos.shape[0]
    if n < 1:
        raise ValueError("x has no rows: N must be >= 1")
    if dim is None:
        dim = pos.shape[1]
    if dim not in (2, 3):
        raise ValueError(f"dim = {dim!r} is not allowed: choose 2 or 3")
    if pos.shape[1] == 2 and dim == 3:
        raise ValueError("x has 2 columns but dim = 3: give (N, 3) positions")
    if disc and dim != 2:
        raise ValueError("disc = True is not allowed with dim = 3: disks are 2-D")
    if dim == 2:
        pos = _pad(pos, "every centre", "x")
    a = _per_particle("radius", radius, n)
    if (density is None) == (mass is None):
        raise ValueError("give one of density and mass (both or neither were given)")
    if mass is None:
        rho = _per_particle("density", density, n)
        m = math.pi * a**2 * rho if disc else 4.0 / 3.0 * math.pi * a**3 * rho
    else:
        m = _per_particle("mass", mass, n)
    c = 0.5 if disc else 0.4
    vel = np.zeros((n, 3)) if v is None else _rows("v", v, n, dim)
    if dim == 2:
        vel = _pad(vel, "every velocity", "v")
    if omega is None:
        w = np.zeros((n, 3))
    elif dim == 2 and np.ndim(omega) <= 1:
        spin = np.array(np.broadcast_to(np.asarray(omega, dtype=float), (n,)))
        if not np.all(np.isfinite(spin)):
            raise ValueError("omega is not allowed: every spin must be finite")
        w = np.zeros((n, 3))
        w[:, 2] = spin
    else:
        w = _rows("omega", omega, n, 3)
        if dim == 2 and np.any(w[:, :2] != 0.0):
            k = int(np.flatnonzero(np.any(w[:, :2] != 0.0, axis=1))[0])
            raise ValueError(f"omega[{k}] = {w[k].tolist()} is not allowed: in 2-D a spin is "
                             "about z only")
    s = np.zeros(n, dtype=np.int64) if species is None else np.array(
        np.broadcast_to(np.asarray(species), (n,)))
    if s.shape != (n,) or not np.issubdtype(s.dtype, np.integer) or np.any(s < 0):
        raise ValueError(f"species = {species!r} is not allowed: give integers >= 0, a scalar or "
                         f"({n},)")
    arrays = [pos, vel, w, a, m, c * m * a**2, s.astype(np.int64)]
    for arr in arrays:
        arr.setflags(write=False)
    return Particles(*arrays, dim=dim, disc=bool(disc))
