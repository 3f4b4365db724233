r"""A contact model composed of the parts a scene names (seed, "General Principles"; DESIGN.md
principle 4), vectorised over M contacts.

Kinematics at the contact point (contact_laws.md §2.1, MercuryDPM and LAMMPS agree)
-----------------------------------------------------------------------------------
In the package's sign convention (:mod:`dem_edu.contact`: n points from j to i, δ > 0 in
contact) the contact point is the middle of the overlap, c = r_i - a'_i n, with the corrected
(branch) radii :math:`a'_k = a_k - \delta/2` (against a wall :math:`a'_j = 0`). The relative
velocity of i with respect to j at c is

.. math:: v_{rel} = v_i - v_j + a'_i\,n\times\omega_i + a'_j\,n\times\omega_j,
   \qquad v_t = v_{rel} - n\,(n\cdot v_{rel}).

Parts and what each returns
---------------------------
A :class:`ContactModel` holds a normal law (``force(delta, delta_dot, ...)`` of
:mod:`dem_edu.contact.normal`) and optionally a tangential friction, a rolling resistance, a
torsion resistance and a cohesion part. Each optional part has ``has_history``,
``initial_history(m)`` and ``apply(kin, load, history, dt) -> PartResult``. Absent parts
(``None``) are dropped when the model is built: the model keeps a tuple of the present parts
and :meth:`ContactModel.forces` loops over that tuple (a handful of parts), never over
contacts, so an absent part costs nothing.

* ``PartResult.force`` is a force on i **applied at the contact point c** (j gets -force).
  The model adds its lever-arm torques, the same for both particles (contact_laws.md §2.1):
  :math:`\tau_i = -a'_i\,n\times F`, :math:`\tau_j = -a'_j\,n\times F`. A force along n
  (cohesion) has none. A part must therefore **not** include the lever-arm torque of its own
  force in ``torque_i``/``torque_j``.
* ``PartResult.torque_i`` / ``torque_j`` are the interaction's own couples (rolling and
  torsion resistance: +T on i, -T on j), added as given.
* ``PartResult.active`` (cohesion): the pair still interacts at δ <= 0 (a liquid bridge that
  has not ruptured). A contact is active where δ > 0 or any part says so.

The Coulomb load (a choice; contact_laws.md §2.2 lists three conventions)
--------------------------------------------------------------------------
The friction, rolling and torsion parts multiply their coefficients by

.. math:: \text{load} = \max(f_n + k_c\,\delta,\ 0),

with :math:`f_n` the normal law's force (dashpot included) and :math:`k_c` the normal law's
cohesion stiffness (Luding's ``kc``; 0 for the linear and Hertz laws, which then give
:math:`\max(f_n, 0)`). This is the seed's :math:`f_c^s = \mu_s(f^n + k_c\delta)` (Luding 2008;
WooDEM). It is >= 0 for Luding's law because its hysteretic force is never below
:math:`-k_c\delta`; the max only removes the dashpot's pull at the end of a contact (a
repulsive-only law has no friction while it pulls). Cohesion parts (liquid bridge, ratchet)
do **not** enter the load: MercuryDPM's order is normal -> friction -> adhesion, and a
capillary pull is not a contact pressure in these models.

>>> import numpy as np
>>> from dem_edu.contact.normal import LinearNormal
>>> model = ContactModel(LinearNormal(k=1.0e4))
>>> kin = kinematics([[0, 0, 0.0019]], [[0, 0, -1.0]], [[0, 0, 0]], 1e-3, 1e-5,
...                  [[0, 0, 0]], [[0, 0, 0]], [[0, 0, 0]], 1e-3, 1e-5)
>>> out = model.forces(kin, model.initial_state(1), 1e-6)
>>> np.round(out.force_i, 9).tolist(), out.active.tolist()      # k δ = 1e4 · 1e-4 along +z
([[0.0, 0.0, 1.0]], [True])
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from dem_edu.contact import pair_geometry, wall_geometry
from dem_edu.contact.normal import NormalLaw
from dem_edu.errors import require_vectors

__all__ = [
    "Kinematics",
    "PartResult",
    "ContactState",
    "ContactForces",
    "ContactModel",
    "PART_NAMES",
    "kinematics",
    "wall_kinematics",
    "coulomb_load",
]

#: The optional parts of a contact model, in the order they are evaluated.
PART_NAMES = ("tangential", "rolling", "torsion", "cohesion")


@dataclass(frozen=True)
class Kinematics:
    r"""Everything a contact part needs, for M contacts (module docstring for the formulas).

    ``n`` (M, 3) unit normal from j to i [-]; ``delta`` (M,) overlap [m] (> 0 in contact, < 0 a
    gap); ``delta_dot`` (M,) overlap rate -(v_i - v_j)·n [m/s]; ``v_t`` (M, 3) tangential
    relative velocity at the contact point [m/s]; ``omega_i``, ``omega_j`` (M, 3) angular
    velocities [rad/s] (a wall's is 0); ``a_i``, ``a_j`` (M,) radii [m] (a wall: ``a_j = inf``);
    ``R_star`` (M,) effective radius [m]; ``m_star`` (M,) effective mass [kg].
    """

    n: np.ndarray
    delta: np.ndarray
    delta_dot: np.ndarray
    v_t: np.ndarray
    omega_i: np.ndarray
    omega_j: np.ndarray
    a_i: np.ndarray
    a_j: np.ndarray
    R_star: np.ndarray
    m_star: np.ndarray

    @property
    def lever_i(self) -> np.ndarray:
        """a'_i = a_i - δ/2 (M,) [m], the branch length from i's centre to the contact point."""
        return self.a_i - 0.5 * self.delta

    @property
    def lever_j(self) -> np.ndarray:
        """a'_j = a_j - δ/2 (M,) [m]; 0 against a wall (a_j = inf)."""
        return np.where(np.isfinite(self.a_j), self.a_j - 0.5 * self.delta, 0.0)


@dataclass(frozen=True)
class PartResult:
    """What one optional part returns for M contacts (module docstring for the rules).

    ``force`` (M, 3) force on i at the contact point [N] (j gets -force) or ``None``;
    ``torque_i``, ``torque_j`` (M, 3) the part's own couples on i and j [N m] (not the lever arm
    of ``force``, which the model adds) or ``None``; ``history`` the updated per-contact state
    or ``None``; ``active`` (M,) bool, the pair still interacts (cohesion) or ``None``.
    """

    force: np.ndarray | None = None
    torque_i: np.ndarray | None = None
    torque_j: np.ndarray | None = None
    history: np.ndarray | None = None
    active: np.ndarray | None = None


@dataclass(frozen=True)
class ContactState:
    """Per-contact state of M contacts: ``normal`` the normal law's history (Luding: δ_max (M,)
    [m]; ``None`` for a law without memory) and ``parts`` one entry per present optional part,
    in the model's order (``ContactModel.part_names``), each its history or ``None``."""

    normal: np.ndarray | None
    parts: tuple[Any, ...] = ()


@dataclass(frozen=True)
class ContactForces:
    """The model's output for M contacts.

    ``force_i`` (M, 3) total force on i [N] (j gets -force_i); ``torque_i``, ``torque_j``
    (M, 3) total torques [N m]; ``f_n`` (M,) normal component n·force_i [N] (> 0 repulsive;
    cohesion included); ``f_t`` (M, 3) tangential component force_i - f_n n [N]; ``load`` (M,)
    the Coulomb load max(f_n^law + k_c δ, 0) [N] the parts used; ``state`` the updated
    :class:`ContactState`; ``active`` (M,) bool, δ > 0 or a part still acting.
    """

    force_i: np.ndarray
    torque_i: np.ndarray
    torque_j: np.ndarray
    f_n: np.ndarray
    f_t: np.ndarray
    load: np.ndarray
    state: ContactState
    active: np.ndarray


def coulomb_load(f_n, delta, kc: float = 0.0) -> np.ndarray:
    r"""load = max(f_n + k_c δ, 0) [N] (seed: f_c^s = μ_s(f^n + k_cδ); module docstring).

    ``f_n`` (M,) the normal law's force [N]; ``delta`` (M,) overlap [m]; ``kc`` the normal
    law's cohesion stiffness [N/m] (0 for linear and Hertz). Returns (M,).

    >>> coulomb_load(np.array([-2.0, 3.0]), np.array([1e-3, 1e-3]), kc=1e3).tolist()
    [0.0, 4.0]
    """
    return np.maximum(np.asarray(f_n, dtype=float) + kc * np.asarray(delta, dtype=float), 0.0)


def _check_part(name: str, part) -> None:
    for attr in ("has_history", "initial_history", "apply"):
        if not hasattr(part, attr):
            raise ValueError(f"{name} = {part!r} is not allowed: a contact part needs "
                             "has_history, initial_history(m) and apply(kin, load, history, dt)")


@dataclass(frozen=True)
class ContactModel:
    """Normal law plus the optional parts a scene names; absent parts (``None``) are dropped.

    ``normal`` a normal law (:class:`~dem_edu.contact.normal.LinearNormal`, ``HertzNormal``,
    ``LudingNormal``); ``tangential``, ``rolling``, ``torsion``, ``cohesion`` optional parts
    (``apply(kin, load, history, dt) -> PartResult``). Rules in the module docstring.
    """

    normal: NormalLaw
    tangential: Any = None
    rolling: Any = None
    torsion: Any = None
    cohesion: Any = None
    _parts: tuple = field(init=False, repr=False, compare=False, default=())
    _kc: float = field(init=False, repr=False, compare=False, default=0.0)

    def __post_init__(self):
        if not hasattr(self.normal, "force"):
            raise ValueError(f"normal = {self.normal!r} is not allowed: it must be a normal "
                             "law with force(delta, delta_dot, ...)")
        present = []
        for name in PART_NAMES:
            part = getattr(self, name)
            if part is not None:
                _check_part(name, part)
                present.append((name, part))
        object.__setattr__(self, "_parts", tuple(present))
        object.__setattr__(self, "_kc", float(getattr(self.normal, "kc", 0.0)))

    @property
    def part_names(self) -> tuple[str, ...]:
        """Names of the present optional parts, in evaluation order."""
        return tuple(name for name, _ in self._parts)

    @property
    def kc(self) -> float:
        """The normal law's cohesion stiffness k_c [N/m] used in the Coulomb load (0 if none)."""
        return self._kc

    @property
    def has_history(self) -> bool:
        """True when any part (normal included) keeps per-contact state."""
        return bool(getattr(self.normal, "has_history", False)) or any(
            bool(p.has_history) for _, p in self._parts)

    def initial_state(self, m: int) -> ContactState:
        """The state of ``m`` new contacts (every part's ``initial_history(m)``)."""
        return ContactState(normal=self.normal.initial_history(m),
                            parts=tuple(p.initial_history(m) for _, p in self._parts))

    def forces(self, kin: Kinematics, state: ContactState, dt: float) -> ContactForces:
        r"""F_i = f_n n + Σ parts' forces; τ_k = Σ(-a'_k n × F_part) + parts' couples.

        ``kin`` :class:`Kinematics` of M contacts; ``state`` their :class:`ContactState`;
        ``dt`` the time step [s] (the springs advance by v dt). Pure: returns the updated state
        in :class:`ContactForces`; call it exactly once per time step for a model with history.
        """
        n = kin.n
        normal = self.normal.force(kin.delta, kin.delta_dot, R_star=kin.R_star,
                                   m_star=kin.m_star, history=state.normal)
        f_law = np.asarray(normal.f, dtype=float)
        load = coulomb_load(f_law, kin.delta, self._kc)
        force = f_law[:, np.newaxis] * n
        torque_i = np.zeros_like(n)
        torque_j = np.zeros_like(n)
        active = kin.delta > 0.0
        lever_i = kin.lever_i[:, np.newaxis]
        lever_j = kin.lever_j[:, np.newaxis]
        histories = []
        for (_, part), history in zip(self._parts, state.parts, strict=True):
            res = part.apply(kin, load, history, dt)
            if res.force is not None:
                force = force + res.force
                arm = np.cross(n, res.force)
                torque_i = torque_i - lever_i * arm
                torque_j = torque_j - lever_j * arm
            if res.torque_i is not None:
                torque_i = torque_i + res.torque_i
            if res.torque_j is not None:
                torque_j = torque_j + res.torque_j
            if res.active is not None:
                active = active | res.active
            histories.append(res.history)
        f_n = np.einsum("md,md->m", force, n)
        return ContactForces(force_i=force, torque_i=torque_i, torque_j=torque_j, f_n=f_n,
                             f_t=force - f_n[:, np.newaxis] * n, load=load,
                             state=ContactState(normal=normal.history, parts=tuple(histories)),
                             active=active)


def _tangential(n, v_rel) -> np.ndarray:
    return v_rel - np.einsum("md,md->m", v_rel, n)[:, np.newaxis] * n


def kinematics(r_i, v_i, omega_i, a_i, m_i, r_j, v_j, omega_j, a_j, m_j) -> Kinematics:
    r"""Sphere-sphere :class:`Kinematics`: n, δ, δ̇ (:func:`~dem_edu.contact.pair_geometry`) and
    :math:`v_t` of :math:`v_{rel} = v_i - v_j + a'_i n\times\omega_i + a'_j n\times\omega_j`.

    ``r_*`` (M, 3) centres [m], ``v_*`` (M, 3) velocities [m/s], ``omega_*`` (M, 3) angular
    velocities [rad/s], ``a_*`` radii [m] and ``m_*`` masses [kg] (scalars or (M,)).
    R* = a_i a_j/(a_i + a_j), m* = m_i m_j/(m_i + m_j).
    """
    r_i, v_i, w_i, r_j, v_j, w_j = (require_vectors(nm, x) for nm, x in (
        ("r_i", r_i), ("v_i", v_i), ("omega_i", omega_i), ("r_j", r_j), ("v_j", v_j),
        ("omega_j", omega_j)))
    g = pair_geometry(r_i, r_j, v_i, v_j, a_i, a_j)
    shape = g.delta.shape
    a_i = np.broadcast_to(np.asarray(a_i, dtype=float), shape)
    a_j = np.broadcast_to(np.asarray(a_j, dtype=float), shape)
    m_i = np.broadcast_to(np.asarray(m_i, dtype=float), shape)
    m_j = np.broadcast_to(np.asarray(m_j, dtype=float), shape)
    half = 0.5 * g.delta[:, np.newaxis]
    v_rel = (v_i - v_j + (a_i[:, np.newaxis] - half) * np.cross(g.n, w_i)
             + (a_j[:, np.newaxis] - half) * np.cross(g.n, w_j))
    return Kinematics(n=g.n, delta=g.delta, delta_dot=g.delta_dot, v_t=_tangential(g.n, v_rel),
                      omega_i=np.broadcast_to(w_i, g.n.shape), omega_j=np.broadcast_to(
                          w_j, g.n.shape), a_i=a_i, a_j=a_j, R_star=a_i * a_j / (a_i + a_j),
                      m_star=m_i * m_j / (m_i + m_j))


def wall_kinematics(r, v, omega, a, m, point, normal, v_wall=None) -> Kinematics:
    r"""Sphere-wall :class:`Kinematics` (the wall is j: rigid, flat, not rotating).

    n the wall's unit normal on the sphere's side, δ = a - (r - p)·n, δ̇ = -(v - v_w)·n
    (:func:`~dem_edu.contact.wall_geometry`); :math:`v_{rel} = v - v_w + a'\,n\times\omega`
    with a' = a - δ/2 (a'_j = 0); R* = a, m* = m, a_j = inf, ω_j = 0.
    ``r``, ``v``, ``omega`` (M, 3) [m], [m/s], [rad/s]; ``a`` [m], ``m`` [kg] scalars or (M,);
    ``point`` (3,) [m]; ``normal`` (3,); ``v_wall`` (3,) [m/s] (default at rest).
    """
    r, v, w = require_vectors("r", r), require_vectors("v", v), require_vectors("omega", omega)
    g = wall_geometry(r, v, a, point, normal, v_wall)
    shape = g.delta.shape
    a = np.broadcast_to(np.asarray(a, dtype=float), shape)
    m = np.broadcast_to(np.asarray(m, dtype=float), shape)
    vw = np.zeros(3) if v_wall is None else np.asarray(v_wall, dtype=float).reshape(3)
    v_rel = v - vw + (a - 0.5 * g.delta)[:, np.newaxis] * np.cross(g.n, w)
    return Kinematics(n=g.n, delta=g.delta, delta_dot=g.delta_dot, v_t=_tangential(g.n, v_rel),
                      omega_i=np.broadcast_to(w, g.n.shape), omega_j=np.zeros(g.n.shape),
                      a_i=a, a_j=np.full(shape, np.inf), R_star=a.copy(), m_star=m.copy())
