r"""Normal contact laws, vectorised over M contacts (seed, "Linear normal contact model" and
"Adhesive, elasto-plastic normal contact model"; sign convention in :mod:`dem_edu.contact`).

Every law is a small frozen dataclass of its parameters (a *species*, MercuryDPM's word) with a
pure method ``force(delta, delta_dot, *, R_star, m_star, history) -> NormalForce``: inputs are
arrays of shape (M,) (or anything broadcastable), the per-contact state (the *interaction*'s
history; Luding's δ_max) goes in and its updated value comes out, nothing is mutated. A law
without memory has ``has_history = False`` and returns ``history=None``: a contact model that
composes it carries no state for it (a null part costs nothing). For δ <= 0 every law returns
f = 0 (no contact) and, for Luding, resets the memory to 0 (the contact has ended).

Laws
----
* :class:`LinearNormal` -- the seed's :math:`f^n = k\delta + \gamma_0 v_n`, i.e.
  :math:`f = k\delta + \gamma\dot\delta` [N].
* :class:`HertzNormal` -- :math:`f = \tfrac43 E^*\sqrt{R^*}\,\delta^{3/2}
  + \alpha\sqrt{m^* K}\,\delta^{1/4}\dot\delta` with :math:`K = \tfrac43 E^*\sqrt{R^*}`
  (Hertz 1882; the damping has Tsuji et al.'s (1992) form).
* :class:`LudingNormal` -- Luding's adhesive elasto-plastic law with memory (Granular Matter
  10 (2008) 235; the seed's k_1, k_2, k_c lines) plus a dashpot :math:`\gamma\dot\delta`.

The dashpot's attractive end (``clip``)
---------------------------------------
During restitution (:math:`\dot\delta < 0`) the dashpot term is negative, and near the end of
the contact it outweighs the spring: :math:`k\delta + \gamma\dot\delta < 0`, a pull between
dry, non-adhesive particles. ``clip="none"`` (the default, as in the seed's equation, LAMMPS
without ``limit_damping`` and MercuryDPM) keeps the pull; the contact ends when δ returns to 0
and for the linear law :math:`e = \exp(-\eta\,t_c)` exactly, with :math:`\eta = \gamma/(2m^*)`,
:math:`\omega = \sqrt{k/m^* - \eta^2}`, :math:`t_c = \pi/\omega`. ``clip="attractive"`` uses
:math:`\max(f, 0)`: the force ends earlier, when f reaches 0, at
:math:`\omega t_f = \pi - 2\chi`, :math:`\chi = \arctan(\eta/\omega)`; the particles then
separate force-free, so :math:`e = \exp(-\eta t_f)` (larger than without clipping) and δ
returns to 0 at :math:`t_c = (\pi - 2\chi + \sin 2\chi)/\omega`. (Derivation in
:func:`dem_edu.contact.parameters.linear_collision`.) The helpers in
:mod:`dem_edu.contact.parameters` take the same ``clip`` and derive the damping for it, so a
requested e is what the collision gives. Luding's law is adhesive by design and is never
clipped.

Hertz damping: the Tsuji form, with e(α) from the collision itself
------------------------------------------------------------------
With damping :math:`\alpha\sqrt{m^*K}\,\delta^{1/4}\dot\delta`, scaling δ by the Hertz overlap
and t by the Hertz time turns the collision into :math:`X'' = -X^{3/2} - \alpha X^{1/4} X'`,
X(0) = 0, X'(0) = 1: the restitution depends on α alone, not on the impact speed (one e
given, one e at every speed; a constant dashpot γ on a Hertz spring gives an e that changes
with speed).
Without clipping, the common closed form (LAMMPS ``damping coeff_restitution`` with hertz,
EDEM's Hertz-Mindlin) :math:`\alpha = -\sqrt5\,\ln e/\sqrt{\ln^2 e + \pi^2}` gives the
requested e: an accurate ODE solve of the scaled collision reproduces e to 1e-9 for
e from 0.05 to 0.99, and the tests measure it again with velocity Verlet. With the attractive
end clipped the same α gives a larger e (0.550 for a requested 0.5, 0.253 for 0.1), which is
why sources disagree (Yade's Chung-Ooi scripts call the closed form inexact when attraction is
suppressed, and use a fit by Thornton, Cummins & Cleary 2013); then α is found by solving the
scaled collision with the clip and a bracketed root find
(:func:`dem_edu.contact.parameters.hertz_alpha_from_restitution`).

Luding's law, as implemented
----------------------------
Parameters k1 (loading), kp (largest un/reloading stiffness), kc (adhesion), φ_f (plastic flow
limit) and γ (dashpot). Per contact, with :math:`d = 2R^*` (:math:`2a_i` against a wall):

1. :math:`\delta^*_{max} = \frac{k_p}{k_p - k_1}\,\varphi_f\,d` (∞ when kp = k1: elastic).
2. Memory grows on loading: if δ > δ_max then :math:`\delta_{max} \leftarrow
   \min(\delta, \delta^*_{max})`.
3. :math:`k_2 = k_1 + (k_p - k_1)\,\delta_{max}/\delta^*_{max}` below δ*_max, kp above.
4. :math:`\delta_0 = (1 - k_1/k_2)\,\delta_{max}`; :math:`f^{hys} = k_2(\delta - \delta_0)`.
   After step 2 this is :math:`k_1\delta` on virgin loading (δ = δ_max <= δ*_max) and the
   k2 line below δ_max; beyond δ*_max loading follows the kp line through
   :math:`(\delta^*_{max}, k_1\delta^*_{max})` (the "fluid limit"), as in MercuryDPM.
5. Attractive limit: where :math:`f^{hys} < -k_c\delta`, :math:`f^{hys} = -k_c\delta` and the
   memory is lowered to the δ_max whose unloading line passes through
   :math:`(\delta, -k_c\delta)`, i.e. the root of :math:`\delta = \frac{k_2(m) - k_1}{k_2(m) +
   k_c}\,m` *with k2 evaluated at the new m* (a quadratic in m below δ*_max). MercuryDPM keeps
   the old k2 here, :math:`m = \frac{k_2 + k_c}{k_2 - k_1}\delta`, which agrees only when k2
   is held at kp (its constant-unloading-stiffness option); otherwise the recomputed line
   misses the point (δ, -kcδ) and the force jumps when the motion reverses. The consistent
   root makes the law continuous on reversal: reloading from the attractive branch starts
   from the force the contact has, and evaluating twice at the same δ changes nothing.
6. :math:`f = f^{hys} + \gamma\dot\delta`.

kp = k1 is handled explicitly (δ*_max = ∞, k2 = k1, δ0 = 0, no attraction): the law is then
the elastic spring :math:`k_1\delta` with no hysteresis; nothing divides by kp - k1.

>>> import numpy as np
>>> law = LudingNormal(k1=1.0e5, kp=5.0e5, kc=1.0e4, phi_f=0.05)
>>> path = overlap_path([0.0, 1e-4, 0.0], n_per_segment=4)
>>> tr = trace_force(law, path, R_star=5e-3)
>>> float(tr.f[4]), float(tr.history[4])                # loaded to δ = 1e-4 on k1
(10.0, 0.0001)
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from dem_edu.contact.types import NormalForce
from dem_edu.errors import require_choice, require_int, require_parameter

__all__ = [
    "CLIP_CHOICES",
    "NormalLaw",
    "NormalForce",
    "LinearNormal",
    "HertzNormal",
    "LudingNormal",
    "LudingBranches",
    "linear_force",
    "hertz_force",
    "luding_force",
    "luding_branches",
    "luding_force_bounds",
    "ForceTrace",
    "trace_force",
    "overlap_path",
    "hertz_max_overlap",
    "contact_phase",
    "HERTZ_TIME_CONSTANT",
    "STEPS_PER_CONTACT",
]

#: How the dashpot's attractive end is treated: kept ("none") or cut at f = 0 ("attractive").
CLIP_CHOICES = ("none", "attractive")

#: The resolution rule of the recommended step: t_c/50 (MercuryDPM's 0.02 t_c).
STEPS_PER_CONTACT = 50.0

#: I = ∫_0^1 (1 - x^{5/2})^{-1/2} dx = (2/5) B(2/5, 1/2): Hertz t_c = 2 I δ_max / v.
HERTZ_TIME_CONSTANT = 0.4 * math.gamma(0.4) * math.gamma(0.5) / math.gamma(0.9)  # 0.4 B(2/5, 1/2)


def _nonnegative(name: str, value):
    return require_parameter(name, value, 0.0)


def _positive(name: str, value):
    return require_parameter(name, value, 0.0, low_open=True)


class NormalLaw(Protocol):
    """What a contact model needs from a normal part (each law below satisfies it).

    ``has_history``; ``initial_history(m)`` the state of ``m`` new contacts (``None`` for
    none); ``force(delta, delta_dot, *, R_star, m_star, history)`` pure and vectorised. The
    self-description a driver uses (no ``isinstance`` in any driver): ``stiffness`` (the
    stiffest slope dF/dδ [N/m] at an impact of relative normal speed ``speed``),
    ``damping_ratio`` [-], ``duration`` (a contact-duration estimate [s]), ``max_overlap``
    [m], ``recommended_dt`` [s] and ``stored_energy`` [J]; ``kc`` its cohesion stiffness
    (the Coulomb load's k_c δ).
    """

    has_history: bool
    stiffness_varies: bool          # the slope dF/dδ depends on the overlap (Hertz)
    kc: float

    def force(self, delta, delta_dot, *, R_star, m_star, history) -> NormalForce: ...

    def initial_history(self, m: int) -> np.ndarray | None: ...

    def stiffness(self, *, R_star, m_star, speed): ...

    def damping_ratio(self, *, R_star, m_star, speed): ...

    def duration(self, *, R_star, m_star, speed): ...

    def stored_energy(self, delta, *, R_star, history): ...


def contact_phase(r, clip: str = "none"):
    r"""(τ, τ_c) of a linear spring-dashpot collision with damping ratio r = η/ω: the force
    lasts ω t_f = τ and the overlap ω t_c = τ_c, so -ln e = r τ.

    No clip: τ = τ_c = π. Clipped at f = 0 (``clip="attractive"``): τ = π - 2χ and
    τ_c = π - 2χ + sin 2χ, χ = arctan r (derivation in :mod:`dem_edu.contact.parameters`).
    ``r`` scalar or array [-]; returns floats or arrays of its shape.

    >>> [round(float(x), 12) for x in contact_phase(0.0, "attractive")]
    [3.14159265359, 3.14159265359]
    """
    r = np.asarray(r, dtype=float)
    if clip == "none":
        tau = np.full(r.shape, np.pi)
        out = (tau, tau.copy())
    else:
        chi = np.arctan(r)
        out = (np.pi - 2.0 * chi, np.pi - 2.0 * chi + np.sin(2.0 * chi))
    return tuple(float(x) for x in out) if r.ndim == 0 else out


def _linear_duration(k, gamma, m_star, clip: str):
    """t_c = τ_c(η/ω)/ω of m*δ̈ = -kδ - γδ̇ from δ = 0 (:func:`contact_phase`); 2π/ω0 if
    overdamped (an estimate for the time a driver runs)."""
    omega0_sq = k / m_star
    eta = gamma / (2.0 * m_star)
    omega_sq = omega0_sq - eta * eta
    with np.errstate(invalid="ignore", divide="ignore"):
        omega = np.sqrt(np.maximum(omega_sq, 0.0))
        tau_c = contact_phase(eta / omega, clip)[1]
        t_c = np.where(omega_sq > 0.0, tau_c / omega, 2.0 * np.pi / np.sqrt(omega0_sq))
    return t_c[()] if np.ndim(t_c) == 0 else t_c


# --------------------------------------------------------------------------------------------
# Linear spring-dashpot
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class LinearNormal:
    """Linear spring-dashpot f = kδ + γδ̇ (seed: f^n = kδ + γ_0 v_n).

    ``k`` stiffness [N/m] > 0; ``gamma`` dashpot γ [N s/m] >= 0, each a scalar or a
    per-contact (M,) array (γ ∝ sqrt(m*) at fixed k and e; build them with
    :func:`dem_edu.contact.parameters.linear_from_restitution`); ``clip`` one of
    ``CLIP_CHOICES`` (module docstring).
    """

    k: float
    gamma: float = 0.0
    clip: str = "none"

    has_history = False
    stiffness_varies = False
    kc = 0.0

    def __post_init__(self):
        object.__setattr__(self, "k", _positive("k", self.k))
        object.__setattr__(self, "gamma", _nonnegative("gamma", self.gamma))
        require_choice("clip", self.clip, CLIP_CHOICES)
        object.__setattr__(self, "damped", bool(np.any(np.asarray(self.gamma) > 0.0)))

    def force(self, delta, delta_dot, *, R_star=None, m_star=None, history=None) -> NormalForce:
        """f = kδ + γδ̇ for δ > 0, else 0; see :func:`linear_force`."""
        return linear_force(delta, delta_dot, self)

    def initial_history(self, m: int) -> None:
        """No per-contact state."""
        return None

    def stiffness(self, *, R_star=None, m_star=None, speed=None, delta=None):
        """dF/dδ = k [N/m]."""
        return self.k

    def damping_ratio(self, *, R_star=None, m_star, speed=None):
        """ζ = γ/(2 sqrt(k m*)) [-]."""
        return self.gamma / (2.0 * np.sqrt(self.k * m_star))

    def duration(self, *, R_star=None, m_star, speed=None):
        """t_c = π/ω, ω = sqrt(k/m* - η²) (the clipped form with ``clip="attractive"``) [s]."""
        return _linear_duration(self.k, self.gamma, m_star, self.clip)

    def max_overlap(self, *, R_star=None, m_star, speed):
        """Upper bound of the largest overlap, v/ω0 = v sqrt(m*/k) [m] (exact without damping)."""
        return speed * np.sqrt(m_star / self.k)

    def recommended_dt(self, *, R_star=None, m_star, speed=None, rayleigh=None):
        """t_c/50 [s] (MercuryDPM's 0.02 t_c)."""
        return self.duration(m_star=m_star) / STEPS_PER_CONTACT

    def stored_energy(self, delta, *, R_star=None, history=None):
        """kδ²/2 for δ > 0 [J]."""
        d = np.maximum(delta, 0.0)
        return 0.5 * self.k * d * d


def linear_force(delta, delta_dot, law: LinearNormal) -> NormalForce:
    r"""f = kδ + γδ̇ for δ > 0 and f = 0 for δ <= 0 (seed: f^n = kδ + γ_0 v_n).

    ``delta`` overlap [m] and ``delta_dot`` overlap rate [m/s], shapes (M,) (broadcastable);
    ``law.k``, ``law.gamma`` scalars or (M,); with ``law.clip == "attractive"`` the force is
    max(f, 0). Returns :class:`NormalForce` with ``f`` (M,) [N] and ``history=None``. The
    per-step path: nothing is checked here (the law was checked when it was built).

    >>> linear_force(np.array([1e-3, -1e-3]), np.array([0.1, 0.1]),
    ...              LinearNormal(k=1e4, gamma=2.0)).f.tolist()
    [10.2, 0.0]
    """
    delta = np.asarray(delta, dtype=float)
    f = np.asarray(law.k * delta)
    if law.damped:
        f += law.gamma * np.asarray(delta_dot, dtype=float)
    if law.clip == "attractive":
        np.maximum(f, 0.0, out=f)
    f *= delta > 0.0
    f += 0.0                       # -0.0 (a pull times "not touching") reads as 0.0
    return NormalForce(f=f)


# --------------------------------------------------------------------------------------------
# Hertz
# --------------------------------------------------------------------------------------------

def hertz_max_overlap(E_star, R_star, m_star, speed):
    """δ_max = (15 m* v²/(16 E* sqrt(R*)))^{2/5} [m] of an elastic Hertz impact at speed v."""
    return (15.0 * m_star * speed**2 / (16.0 * E_star * np.sqrt(R_star))) ** 0.4


@dataclass(frozen=True)
class HertzNormal:
    r"""Hertz with Tsuji-form damping: f = Kδ^{3/2} + α sqrt(m* K) δ^{1/4} δ̇, K = (4/3)E* sqrt(R*).

    ``E_star`` effective modulus E* [Pa] > 0 (1/E* = (1-ν_i²)/E_i + (1-ν_j²)/E_j);
    ``alpha`` dimensionless damping [-] >= 0 (from a restitution coefficient with
    :func:`dem_edu.contact.parameters.hertz_alpha_from_restitution`), each scalar or (M,);
    ``clip`` one of ``CLIP_CHOICES``. R* and m* are per contact (arguments of :meth:`force`).
    Its slope dF/dδ = (3/2)K δ^{1/2} = 2E* sqrt(R* δ) grows with the overlap: the
    self-description takes a characteristic impact speed (an engine re-checks against the
    largest current overlap).
    """

    E_star: float
    alpha: float = 0.0
    clip: str = "none"

    has_history = False
    stiffness_varies = True            # dF/dδ = 2E* sqrt(R* δ)
    kc = 0.0

    def __post_init__(self):
        object.__setattr__(self, "E_star", _positive("E_star", self.E_star))
        object.__setattr__(self, "alpha", _nonnegative("alpha", self.alpha))
        require_choice("clip", self.clip, CLIP_CHOICES)
        object.__setattr__(self, "damped", bool(np.any(np.asarray(self.alpha) > 0.0)))

    def force(self, delta, delta_dot, *, R_star, m_star=None, history=None) -> NormalForce:
        """See :func:`hertz_force`."""
        return hertz_force(delta, delta_dot, self, R_star=R_star, m_star=m_star)

    def initial_history(self, m: int) -> None:
        """No per-contact state."""
        return None

    def max_overlap(self, *, R_star, m_star, speed):
        """δ_max = (15 m* v²/(16 E* sqrt(R*)))^{2/5} [m] (elastic impact at ``speed``)."""
        return hertz_max_overlap(self.E_star, R_star, m_star, speed)

    def stiffness(self, *, R_star, m_star=None, speed=None, delta=None):
        """dF/dδ = 2E* sqrt(R* δ) [N/m] at ``delta`` (default: δ_max of an impact at ``speed``)."""
        if delta is None:
            delta = self.max_overlap(R_star=R_star, m_star=m_star, speed=speed)
        return 2.0 * self.E_star * np.sqrt(R_star * delta)

    def damping_ratio(self, *, R_star=None, m_star=None, speed=None):
        """ζ = α/sqrt(6) [-]: the dashpot α sqrt(m* K) δ^{1/4} against the tangent stiffness
        (3/2)K δ^{1/2}, c/(2 sqrt(k m*)) = α/sqrt(6) at every δ."""
        return self.alpha / math.sqrt(6.0)

    def duration(self, *, R_star, m_star, speed):
        """t_c = 2 I δ_max/v, I = (2/5) B(2/5, 1/2) = 1.4716 (elastic impact at ``speed``) [s]."""
        return 2.0 * HERTZ_TIME_CONSTANT * self.max_overlap(R_star=R_star, m_star=m_star,
                                                  speed=speed) / speed

    def recommended_dt(self, *, R_star, m_star, speed, rayleigh=None):
        """0.2 T_R when the Rayleigh time ``rayleigh`` [s] is given (a material is known),
        else t_c/50 of the impact at ``speed`` [s]."""
        if rayleigh is not None:
            return 0.2 * rayleigh
        return self.duration(R_star=R_star, m_star=m_star, speed=speed) / STEPS_PER_CONTACT

    def stored_energy(self, delta, *, R_star, history=None):
        """(2/5) K δ^{5/2}, K = (4/3)E* sqrt(R*), for δ > 0 [J]."""
        d = np.maximum(delta, 0.0)
        return 0.4 * (4.0 / 3.0) * self.E_star * np.sqrt(R_star) * d**2.5


def hertz_force(delta, delta_dot, law: HertzNormal, *, R_star, m_star=None) -> NormalForce:
    r"""f = (4/3)E* sqrt(R*) δ^{3/2} + α sqrt(m* K) δ^{1/4} δ̇ for δ > 0, else 0.

    Hertz (1882) elastic force; Tsuji, Tanaka & Ishida (1992) damping form.
    ``delta`` [m], ``delta_dot`` [m/s] (M,); ``R_star`` effective radius [m] and ``m_star``
    effective mass [kg] (scalars or (M,); m* is needed only when α > 0). Returns
    :class:`NormalForce` (``f`` (M,) [N], ``history=None``).

    >>> law = HertzNormal(E_star=3.0e6)
    >>> round(float(hertz_force(1e-4, 0.0, law, R_star=1e-2).f[()]), 9)   # (4/3)·3e6·0.1·1e-6
    0.4
    """
    delta = np.asarray(delta, dtype=float)
    d = np.maximum(delta, 0.0)
    K = (4.0 / 3.0) * law.E_star * np.sqrt(R_star)
    root = np.sqrt(d)
    f = K * d * root
    if law.damped:
        if m_star is None:
            raise ValueError("m_star = None is not allowed when alpha > 0: give the effective "
                             "mass [kg]")
        f = f + law.alpha * np.sqrt(m_star * K) * np.sqrt(root) * np.asarray(delta_dot, float)
    if law.clip == "attractive":
        f = np.maximum(f, 0.0)
    return NormalForce(f=f * (delta > 0.0))


# --------------------------------------------------------------------------------------------
# Luding's adhesive elasto-plastic law
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class LudingNormal:
    r"""Luding's adhesive elasto-plastic normal law (seed: k_1δ, k_2(δ - δ_0), -k_cδ).

    ``k1`` loading stiffness [N/m] > 0; ``kp`` largest un/reloading stiffness [N/m] >= k1
    (kp = k1: elastic); ``kc`` adhesion stiffness [N/m] >= 0; ``phi_f`` plastic flow-limit
    overlap as a fraction of 2R* [-] in [0, 1]; ``gamma`` dashpot [N s/m] >= 0; each a scalar
    or a per-contact (M,) array. Per-contact history: δ_max [m], starting at 0. Rules in the
    module docstring. Its stiffest line is kp.
    """

    k1: float
    kp: float
    kc: float = 0.0
    phi_f: float = 0.05
    gamma: float = 0.0

    has_history = True
    stiffness_varies = False

    def __post_init__(self):
        k1 = _positive("k1", self.k1)
        kp = _positive("kp", self.kp)
        low = np.flatnonzero(np.broadcast_to(np.asarray(kp) < np.asarray(k1),
                                             np.broadcast(k1, kp).shape).reshape(-1))
        if low.size:
            m = int(low[0])
            k1_m = float(np.broadcast_to(k1, np.broadcast(k1, kp).shape).reshape(-1)[m])
            bad = self.kp if np.ndim(kp) == 0 else f"[... {float(np.reshape(kp, -1)[m])!r} ...]"
            raise ValueError(f"kp = {bad} is not allowed: it must be >= k1 = {k1_m:g} "
                             "(un/reloading is at least as stiff as loading)")
        object.__setattr__(self, "k1", k1)
        object.__setattr__(self, "kp", kp)
        object.__setattr__(self, "kc", _nonnegative("kc", self.kc))
        object.__setattr__(self, "phi_f", require_parameter("phi_f", self.phi_f, 0.0, 1.0))
        object.__setattr__(self, "gamma", _nonnegative("gamma", self.gamma))

    @property
    def elastic(self) -> bool:
        """kp = k1 (for every contact): no plasticity, no hysteresis."""
        return bool(np.all(np.asarray(self.kp) == np.asarray(self.k1)))

    def delta_star(self, R_star) -> np.ndarray:
        """δ*_max = kp/(kp - k1) · φ_f · 2R* [m] (∞ where kp = k1); ``R_star`` [m], (M,)."""
        d = 2.0 * np.asarray(R_star, dtype=float)
        gap = np.asarray(self.kp - self.k1, dtype=float)
        with np.errstate(divide="ignore", invalid="ignore"):
            d_star = np.where(gap > 0.0, self.kp / np.where(gap > 0.0, gap, 1.0) * self.phi_f
                              * d, np.inf)
        return np.broadcast_to(d_star, np.broadcast(d, gap).shape)

    def k2(self, delta_max, R_star) -> np.ndarray:
        """k2(δ_max) = k1 + (kp - k1) δ_max/δ*_max below δ*_max, kp above [N/m]; (M,)."""
        delta_max = np.asarray(delta_max, dtype=float)
        d_star = self.delta_star(R_star)
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(d_star > 0.0, delta_max / np.where(d_star > 0.0, d_star, 1.0),
                             1.0)
        return self.k1 + (self.kp - self.k1) * np.minimum(ratio, 1.0)

    def force(self, delta, delta_dot, *, R_star, m_star=None, history) -> NormalForce:
        """See :func:`luding_force` (``history`` is δ_max (M,) [m])."""
        return luding_force(delta, delta_dot, history, self, R_star=R_star)

    def initial_history(self, m: int) -> np.ndarray:
        """δ_max = 0 for ``m`` new contacts [m]."""
        return np.zeros(require_int("m", m, minimum=0))

    def stiffness(self, *, R_star=None, m_star=None, speed=None, delta=None):
        """The stiffest line, kp [N/m]."""
        return self.kp

    def damping_ratio(self, *, R_star=None, m_star, speed=None):
        """ζ = γ/(2 sqrt(kp m*)) [-] on the stiffest line."""
        return self.gamma / (2.0 * np.sqrt(self.kp * m_star))

    def duration(self, *, R_star=None, m_star, speed=None):
        """An upper estimate: π sqrt(m*/k1) [s] (loading and unloading on the softest line)."""
        return np.pi * np.sqrt(m_star / self.k1)

    def max_overlap(self, *, R_star=None, m_star, speed):
        """Upper bound of the largest overlap, v sqrt(m*/k1) [m] (loading on k1)."""
        return speed * np.sqrt(m_star / self.k1)

    def recommended_dt(self, *, R_star=None, m_star, speed=None, rayleigh=None):
        """t_c(kp)/50 [s]: the linear rule on the stiffest line (MercuryDPM)."""
        return _linear_duration(self.kp, self.gamma, m_star, "none") / STEPS_PER_CONTACT

    def stored_energy(self, delta, *, R_star, history):
        """k2(δ - δ0)²/2 above δ0, the part the un/reloading line gives back [J]."""
        memory = np.asarray(history, dtype=float)
        d = np.maximum(delta, 0.0)
        k2 = self.k2(memory, R_star)
        delta0 = (1.0 - self.k1 / k2) * memory
        return 0.5 * k2 * np.maximum(d - delta0, 0.0) ** 2


def _lowered_memory(delta, law: LudingNormal, d_star):
    """The m whose unloading line k2(m)(δ - δ0(m)) passes through (δ, -k_c δ).

    Solves δ = (k2(m) - k1)/(k2(m) + kc) · m. In the kp regime (m >= δ*) this is
    m = (kp + kc)/(kp - k1) δ; below, k2 = k1 + c m with c = (kp - k1)/δ*, so
    c m² - c δ m - (k1 + kc) δ = 0 and m = [cδ + sqrt(c²δ² + 4c(k1 + kc)δ)]/(2c).
    Only used where attraction happens, so kp > k1 there.
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        m_kp = (law.kp + law.kc) / (law.kp - law.k1) * delta
        c = (law.kp - law.k1) / d_star
        m_lin = (c * delta + np.sqrt((c * delta) ** 2 + 4.0 * c * (law.k1 + law.kc) * delta)) / (
            2.0 * c)
    return np.where(m_kp >= d_star, m_kp, m_lin)


def luding_force(delta, delta_dot, delta_max, law: LudingNormal, *, R_star) -> NormalForce:
    r"""f = f^hys(δ, δ_max) + γδ̇ with f^hys on k1δ, k2(δ - δ0) or -kcδ (Luding 2008).

    Seed: loading k_1δ, un/reloading k_2(δ - δ_0), attraction -k_cδ, with
    :math:`\delta_0 = (1 - k_1/k_2)\delta_{max}` and δ_max the memory; the rules, including the
    plastic flow limit and the memory lowered on the attractive branch, are in the module
    docstring.

    Parameters
    ----------
    delta : (M,) overlap [m]; delta_dot : (M,) overlap rate [m/s].
    delta_max : (M,) memory δ_max [m] before this evaluation (0 for a new contact).
    law : :class:`LudingNormal` (parameters scalars or (M,)).
    R_star : effective radius [m] (scalar or (M,)); 2R* = 2a_i against a wall.

    Returns :class:`NormalForce` ``(f, delta_max_new)``, both (M,): f [N], and the memory
    after this evaluation (0 where δ <= 0: the contact has ended). Pure: nothing is mutated.
    """
    delta = np.asarray(delta, dtype=float)
    delta_dot = np.asarray(delta_dot, dtype=float)
    delta_max = np.asarray(delta_max, dtype=float)
    touching = delta > 0.0
    shape = np.broadcast(delta, delta_dot, delta_max, np.asarray(R_star)).shape
    d = np.broadcast_to(np.maximum(delta, 0.0), shape)
    d_star = law.delta_star(R_star)
    # 2. memory grows on loading, up to the plastic flow limit
    memory = np.where(d > delta_max, np.minimum(d, d_star), delta_max)
    # 3.-4. the un/reloading line (the loading line k1 δ where δ = δ_max)
    k2 = law.k2(memory, R_star)
    delta0 = (1.0 - law.k1 / k2) * memory
    f_hys = k2 * (d - delta0)
    # 5. attractive limit; lower the memory to the line through (δ, -kc δ)
    pulled = f_hys < -law.kc * d
    if np.any(pulled):
        f = np.where(pulled, -law.kc * d, f_hys)
        memory = np.where(pulled, _lowered_memory(d, law, d_star), memory)
    else:
        f = f_hys
    f = (f + law.gamma * delta_dot) * touching
    return NormalForce(f=f, history=memory * touching)


@dataclass(frozen=True)
class LudingBranches:
    """The lines of Luding's law after loading to ``delta_max`` (theory, for plots and lessons).

    All (M,) or scalar arrays: ``delta_star`` δ*_max [m]; ``k2`` [N/m]; ``delta0`` the
    zero-force overlap (1 - k1/k2)δ_max [m]; ``delta_min`` = (k2 - k1)/(k2 + kc) δ_max, where
    the k2 line meets -kcδ [m]; ``f_min`` = -kc δ_min, the largest attraction [N]; ``f_max``
    the force at δ_max [N].
    """

    delta_max: np.ndarray
    delta_star: np.ndarray
    k2: np.ndarray
    delta0: np.ndarray
    delta_min: np.ndarray
    f_min: np.ndarray
    f_max: np.ndarray


def luding_branches(delta_max, law: LudingNormal, *, R_star) -> LudingBranches:
    r"""k2(δ_max), δ0 = (1 - k1/k2)δ_max, δ_min = (k2 - k1)/(k2 + kc)δ_max, f_min = -kcδ_min.

    ``delta_max`` [m] (M,) the memory (at most δ*_max for the law's own memory);
    ``R_star`` [m]. Returns :class:`LudingBranches`.
    """
    delta_max = np.asarray(delta_max, dtype=float)
    k2 = law.k2(delta_max, R_star)
    delta0 = (1.0 - law.k1 / k2) * delta_max
    delta_min = (k2 - law.k1) / (k2 + law.kc) * delta_max
    return LudingBranches(delta_max=delta_max, delta_star=law.delta_star(R_star), k2=k2,
                          delta0=delta0, delta_min=delta_min, f_min=-law.kc * delta_min,
                          f_max=k2 * (delta_max - delta0))


def luding_force_bounds(delta, law: LudingNormal, *, R_star) -> tuple[np.ndarray, np.ndarray]:
    r"""The range of f^hys of Luding's law at overlap δ > 0, over every memory δ_max:
    :math:`-k_c\delta \le f^{hys} \le \max\big(k_1\delta,\ k_p(\delta - \varphi_f 2R^*)\big)`.

    Below the plastic flow limit δ* the upper bound is the loading line k1δ. The memory stops
    at δ*, so beyond it loading follows the kp line through :math:`(\delta^*, k_1\delta^*)`,
    whose zero is :math:`\delta_0(\delta^*) = (1 - k_1/k_p)\delta^* = \varphi_f 2R^*`: there
    f = kp(δ - φ_f 2R*) > k1δ (e.g. (kp + k1)δ* at 2δ*). ``delta`` (M,) [m] > 0, ``R_star``
    [m]. Returns ``(lower, upper)`` [N], each (M,); the dashpot γδ̇ comes on top.
    """
    d = np.asarray(delta, dtype=float)
    d_star = law.delta_star(R_star)
    k2_star = law.k2(d_star, R_star)
    with np.errstate(invalid="ignore"):
        fluid = np.where(np.isfinite(d_star),
                         k2_star * (d - (1.0 - law.k1 / k2_star) * np.where(
                             np.isfinite(d_star), d_star, 0.0)), -np.inf)
    return -law.kc * d, np.maximum(law.k1 * d, fluid)


# --------------------------------------------------------------------------------------------
# Force against overlap along a prescribed path (the seed's memory-effect loops)
# --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class ForceTrace:
    """Force along a prescribed overlap path.

    ``delta`` (n,) or (n, M) overlap [m]; ``f`` same shape, force [N]; ``history`` same shape,
    the law's memory after each point (Luding: δ_max [m]; ``None`` for a law without memory).
    """

    delta: np.ndarray
    f: np.ndarray
    history: np.ndarray | None


def overlap_path(waypoints, n_per_segment: int = 100) -> np.ndarray:
    """Piecewise-linear overlap path through ``waypoints`` [m], ``n_per_segment`` points each.

    E.g. ``[0, d1, d0, 1.5*d1, -0.1*d1]``: load, unload, reload past δ_max, pull into
    attraction and out of contact. Returns (n_per_segment·(len-1) + 1,) [m], waypoints included.

    >>> overlap_path([0.0, 2.0, 1.0], n_per_segment=2).tolist()
    [0.0, 1.0, 2.0, 1.5, 1.0]
    """
    w = np.asarray(waypoints, dtype=float)
    if w.ndim != 1 or w.size < 2 or not np.all(np.isfinite(w)):
        raise ValueError(f"waypoints = {waypoints!r} is not allowed: give at least two finite "
                         "overlaps [m]")
    n = require_int("n_per_segment", n_per_segment, minimum=1)
    s = np.linspace(0.0, w.size - 1.0, n * (w.size - 1) + 1)
    return np.interp(s, np.arange(w.size), w)


def trace_force(law, delta_path, *, R_star=1.0, m_star=None, delta_dot=None) -> ForceTrace:
    r"""f_k = law.force(δ_k, δ̇_k, history_{k-1}) along a prescribed path δ_0, δ_1, ...

    The same law the engine uses, evaluated point after point so that the memory carries
    over (the loop is over path points, i.e. time, not over contacts). ``delta_path`` (n,) or
    (n, M) [m]; ``R_star`` [m] and ``m_star`` [kg] as the law needs them; ``delta_dot`` the
    overlap rate at each point [m/s] (same shape; default 0, the quasi-static loop without the
    dashpot). The memory starts as ``law.initial_history(M)``. Returns :class:`ForceTrace`.
    """
    path = np.asarray(delta_path, dtype=float)
    if path.ndim not in (1, 2) or path.shape[0] < 1 or not np.all(np.isfinite(path)):
        raise ValueError(f"delta_path of shape {path.shape} is not allowed: it must be a finite "
                         "(n,) or (n, M) array of overlaps [m]")
    rate = np.zeros_like(path) if delta_dot is None else np.broadcast_to(
        np.asarray(delta_dot, dtype=float), path.shape)
    m = 1 if path.ndim == 1 else path.shape[1]
    history = law.initial_history(m)
    forces = np.empty_like(path)
    memory = None if history is None else np.empty_like(path)
    for k in range(path.shape[0]):
        row = np.atleast_1d(path[k])
        res = law.force(row, np.atleast_1d(rate[k]), R_star=R_star, m_star=m_star,
                        history=history)
        history = res.history
        forces[k] = res.f if path.ndim == 2 else res.f[0]
        if memory is not None:
            memory[k] = history if path.ndim == 2 else history[0]
    return ForceTrace(delta=path, f=forces, history=memory)
