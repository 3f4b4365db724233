r"""Tangential friction, rolling and torsion resistance: one spring-slider, three degrees of
freedom (seed, "Tangential forces", "Sliding/stick-slip model" and its two "Summary" slides;
Luding, Granular Matter 10 (2008) 235, §2.3-2.5).

The spring-slider (:func:`spring_slider`), per contact and per time step
------------------------------------------------------------------------
A spring :math:`\xi` [m] (the history of the contact) is stretched by the relative velocity u
[m/s] of its degree of freedom and held by a Coulomb slider of static coefficient
:math:`\mu_s` and dynamic coefficient :math:`\mu_d \le \mu_s`:

1. **Project** the previous spring into the current tangent plane (seed: :math:`\xi = \xi' -
   n(n\cdot\xi')`), so that a contact whose normal turns carries its spring along; then
   stretch it, :math:`\xi \leftarrow \xi + u\,\Delta t`.
2. **Test force** :math:`f_0 = -k\,\xi - \gamma\,u` [N].
3. **Stick** if :math:`|f_0| \le \mu_s F` (F the normal load, below): :math:`f = f_0`.
   **Slip** otherwise: :math:`f = \mu_d F\,f_0/|f_0|`, and the spring is **reset** to the
   length that gives this force, :math:`\xi = -(f + \gamma u)/k`, so that
   :math:`-k\xi - \gamma u = f` holds after the step as well.
4. :math:`k = 0` is the viscous-only slider: :math:`f_0 = -\gamma u`, capped the same way; the
   spring is then kept at 0 (it carries no force).

Rolling and torsion reuse it with their own velocities, lengths and parameters (the seed's
"will be used like in the friction law"), and produce torques only:

* rolling (:func:`rolling_velocity`): :math:`v_r = -L\,n\times(\omega_i - \omega_j)`, spring in
  the tangent plane, pseudo-force :math:`f_r`, torque :math:`T = L\,n\times f_r` (+T on i, -T on
  j: no net force, no net torque on the pair);
* torsion (:func:`torsion_velocity`): :math:`v_o = L\,[n\cdot(\omega_i - \omega_j)]\,n`, spring
  kept along n (``mode="normal"``: :math:`\xi \leftarrow [(\xi + v_o\Delta t)\cdot n]\,n`),
  torque :math:`T = L\,f_o` (+ on i, - on j).

The tangential force itself is a force: +f_t on i, -f_t on j, and its torques are
:math:`-a'_i\,n\times f_t` on i and :math:`-a'_j\,n\times f_t` on j (the same sign on both:
the contact point sits at :math:`-a'_i n` from i and :math:`+a'_j n` from j, with
:math:`a'_k = a_k - \delta/2`; contact_laws.md §2.1, MercuryDPM and LAMMPS agree). The contact
model adds these lever-arm torques for every part's force
(:meth:`dem_edu.contact.model.ContactModel.forces`), so :meth:`TangentialFriction.apply`
returns the force only; rolling and torsion return their couples.

Choices where the sources disagree (and why)
--------------------------------------------
* **Projection without rescaling.** LAMMPS (and Luding's eq. 17 as LAMMPS quotes it) rescales
  the projected spring back to :math:`|\xi'|`; MercuryDPM's sphere-sphere path adds a
  first-order rotation term instead. We use the seed's plain projection
  :math:`\xi' - n(n\cdot\xi')`: it is the seed's equation, it needs no division by
  :math:`|\xi' - n(n\cdot\xi')|` (undefined when the old spring lies along the new normal), and
  the length it loses is :math:`|\xi|(1 - \cos\theta) \approx |\xi|\theta^2/2` for a normal that
  turns by θ = |ω_rel|Δt in one step, second order in Δt, below the scheme's own error.
* **Damping sign in the reset.** The reset :math:`\xi = -(f + \gamma u)/k` is the one that
  makes the next test force continuous with the force just applied (:math:`-k\xi - \gamma u =
  f`); LAMMPS's documentation prints the damping term with either sign across versions, its
  source agrees with this form.
* **The lengths L of rolling and torsion: L = R* = a_i a_j/(a_i + a_j)** (LAMMPS ``rolling
  sds``), not MercuryDPM's 2R*. With L = R* a sphere rolling on a flat wall (R* = a) has
  :math:`v_r = -a\,n\times\omega`, which is exactly its centre's velocity when it rolls without
  slipping: the rolling spring measures the distance rolled, and the largest rolling torque
  :math:`L\mu_r F = \mu_r F a` is the textbook definition of a rolling-resistance coefficient
  (torque = μ_r N a). The torque scales as L²k_r, so MercuryDPM's k_r must be divided by 4 to
  give the same contact. Torsion uses the same L for the same reason (largest twisting torque
  μ_o F R*).
* **The normal load F** the Coulomb limit multiplies is passed in by the contact model
  (:mod:`dem_edu.contact.model`): :math:`F = \max(f^n + k_c\delta, 0)`, Luding's and the
  seed's adhesive modification :math:`f^s_c = \mu_s(f^n + k_c\delta)`; separately added
  cohesion (liquid bridges) does not enter it (MercuryDPM's order normal -> friction ->
  adhesion). This module takes F as given and only requires F >= 0.

Hertz with the Mindlin tangential spring (:class:`MindlinFriction`)
---------------------------------------------------------------------
Mindlin's no-slip tangential stiffness of a Hertz contact of radius :math:`a = \sqrt{R^*\delta}`
is :math:`k_t = 8G^*a`, :math:`G^* = ((2-\nu_i)/G_i + (2-\nu_j)/G_j)^{-1}` (Mindlin 1949;
the usual partner of Hertz in published oblique-impact benchmarks: Di Renzo & Di Maio,
Chem. Eng. Sci. 59 (2004) 525; Thornton, Cummins & Cleary, Powder Technol. 210 (2011) 189).
The variant here is the **displacement-accumulating incremental spring** (LAMMPS
``tangential mindlin``): the spring ξ is projected and stretched exactly as above, and the
test force is :math:`f_0 = -8G^*a\,\xi - \gamma u` with the *current* a. So at fixed ξ the
force shrinks in proportion to a as the contact unloads, and it vanishes with the contact,
which keeps it inside any Coulomb cone that shrinks to 0 with the load (a force-accumulating
spring, ``mindlin/force``, can hold a tangential force larger than μF near the end of an
impact and needs an extra rule there; rescaling ξ by a/a_prev, ``mindlin_rescale``, makes the
force fall as a² on unloading, which no-slip Mindlin theory does not give). It is the same
:func:`spring_slider` step with a per-contact stiffness; the reset on slip uses that k_t.

Re-sticking at slow sliding (a property of the rule, shown in lesson 07)
-------------------------------------------------------------------------
After a slip the spring holds :math:`\mu_d F`; one step later the test force has grown by
about :math:`k|u|\Delta t`. If that is below :math:`(\mu_s - \mu_d)F` the contact sticks again
while still sliding, and the force saws between :math:`\mu_d F` and :math:`\mu_s F`. So the
friction of a sliding contact is the dynamic value only above the speed
:math:`u^* = (\mu_s - \mu_d)F/(k\,\Delta t)`; below it the mean friction lies between the
two coefficients (MercuryDPM's test has the same property; it vanishes for μ_d = μ_s).
:func:`dem_edu.contact.demos.incline` reports u* and measures sliding above it.

Slips in the seed
-----------------
* The test force is printed :math:`f^t_o = -k_t\xi + \gamma_t v_t`: with + the dashpot would
  push along the sliding velocity and feed energy in. It must be :math:`-\gamma_t v_t`
  (Luding 2008; MercuryDPM; LAMMPS's source).
* The stick test is printed :math:`f^t_o \le f^s_c`, a vector against a scalar: it is
  :math:`|f^t_o| \le f^s_c`.
* For the adhesive contact the sliding force is printed :math:`f^t = f^d_c + k_c\delta`; the
  adhesion enters the load, not the force: :math:`f^t = \mu_d(f^n + k_c\delta)`.
* The friction parameters are listed as :math:`\phi = u_s/u_d`; Luding's ratio is
  :math:`\phi_d = \mu_d/\mu_s \le 1` (the dynamic limit is :math:`\phi_d` times the static one).
  This package takes μ_s and μ_d directly.
* Rolling is given ":math:`\phi_r = \phi_d`" and torsion ":math:`\phi_r = \phi_o`"; the second
  is a copy slip for :math:`\phi_o = \phi_d` (torsion's own dynamic-to-static ratio). Here each
  resistance has its own optional dynamic coefficient (default: equal to the static one).

>>> import numpy as np
>>> law = TangentialFriction(k=1000.0, gamma=0.0, mu_s=0.5)
>>> n = np.array([[0.0, 0.0, 1.0]])
>>> r = spring_slider(law, np.zeros((1, 3)), np.array([[1.0, 0.0, 0.0]]), np.array([10.0]),
...                   1e-3, n=n)
>>> float(r.f[0, 0]), bool(r.sliding[0])                # stick: f = -k u dt
(-1.0, False)
>>> r = spring_slider(law, np.zeros((1, 3)), np.array([[1.0, 0.0, 0.0]]), np.array([1.0]),
...                   2e-3, n=n)
>>> float(r.f[0, 0]), float(r.xi[0, 0]), bool(r.sliding[0])  # slip: |f| = mu_d F, reset
(-0.5, 0.0005, True)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dem_edu.contact.types import Kinematics, PartResult, SliderResult
from dem_edu.contact.vectors import column, columns, cross, dot
from dem_edu.errors import require_choice, require_parameter, require_positive, require_vectors

__all__ = [
    "MODES",
    "SpringSlider",
    "SliderResult",
    "TangentialFriction",
    "MindlinFriction",
    "RollingResistance",
    "TorsionResistance",
    "spring_slider",
    "rolling_velocity",
    "torsion_velocity",
]

#: How the spring is kept: in the plane normal to n ("tangent": friction, rolling) or along n
#: ("normal": torsion).
MODES = ("tangent", "normal")


@dataclass(frozen=True)
class SpringSlider:
    """A spring-dashpot-slider: stiffness ``k`` [N/m] >= 0, viscosity ``gamma`` [N s/m] >= 0,
    static coefficient ``mu_s`` [-] >= 0, dynamic coefficient ``mu_d`` [-] with
    0 <= mu_d <= mu_s (``None``: mu_d = mu_s); each a scalar or a per-contact (M,) array.

    For rolling and torsion the same numbers act on the pseudo-displacement L·(angle) [m], so
    k, gamma keep their units and the torque is L times the pseudo-force.
    """

    k: float
    gamma: float = 0.0
    mu_s: float = 0.5
    mu_d: float | None = None

    has_history = True
    mode = "tangent"
    stiffness_varies = False        # k depends on the overlap (Mindlin)

    def __post_init__(self):
        object.__setattr__(self, "k", require_parameter("k", self.k))
        object.__setattr__(self, "gamma", require_parameter("gamma", self.gamma))
        object.__setattr__(self, "mu_s", require_parameter("mu_s", self.mu_s))
        mu_d = self.mu_s if self.mu_d is None else require_parameter("mu_d", self.mu_d)
        above = np.asarray(mu_d) > np.asarray(self.mu_s)
        if np.any(above):
            m = int(np.flatnonzero(np.atleast_1d(above))[0])
            value = self.mu_d if np.ndim(mu_d) == 0 else f"[... {np.reshape(mu_d, -1)[m]!r} ...]"
            raise ValueError(f"mu_d = {value} is not allowed: the dynamic coefficient must lie "
                             "in [0, mu_s] (mu_d <= mu_s)")
        object.__setattr__(self, "mu_d", mu_d)
        object.__setattr__(self, "damped", bool(np.any(np.asarray(self.gamma) > 0.0)))
        object.__setattr__(self, "static_differs",
                           bool(np.any(np.asarray(mu_d) != np.asarray(self.mu_s))))
        with np.errstate(divide="ignore"):            # mu_s = 0: every loaded spring slides
            object.__setattr__(self, "_inv_mu_s", np.divide(1.0, self.mu_s))

    def initial_history(self, m: int) -> np.ndarray:
        """The springs of ``m`` new contacts: zeros of shape (m, 3) [m] (column-major)."""
        return np.zeros((int(m), 3), order="F")

    def spring_stiffness(self, kin: Kinematics):
        """The spring's stiffness for these contacts [N/m] (scalar or (M,)): ``k``."""
        return self.k

    def stiffness(self, *, R_star=None, delta=None):
        """The spring's stiffness [N/m] at overlap ``delta``: ``k`` (constant)."""
        return self.k

    def stored_energy(self, xi, *, R_star=None, delta=None):
        """k|ξ|²/2 [J] for springs ``xi`` (M, 3)."""
        return 0.5 * self.stiffness(R_star=R_star, delta=delta) * np.sum(
            np.asarray(xi) ** 2, axis=1)


def _slide(law: SpringSlider, k, xi, u, load, dt: float, n, mode: str, u_damp=None
           ) -> SliderResult:
    """The spring-slider step of :func:`spring_slider`, unchecked (the per-step path).

    In the tangent plane the spring is stretched first and projected after,
    ξ = (ξ' + uΔt) - n(n·(ξ' + uΔt)), which is the seed's ξ' - n(n·ξ') + u_tΔt with the
    tangential part u_t of u: the normal part of u is removed by the same projection, so ``u``
    may be the full relative velocity v_rel (one pass fewer than projecting u first).
    ``u_damp`` is the velocity the dashpot acts on (default ``u``; the tangential part v_t for
    friction). With k > 0 the spring after the step is ξ = -(f + γu)/k on every row: a sticking
    row has f = -kξ - γu, so the same expression returns its ξ (one pass, no mask); without a
    dashpot it is ξ·ratio, with ratio the Coulomb scale of the test force.
    """
    if mode == "tangent":
        if dt:
            stretched = u * dt
            stretched += xi
            xi = stretched
        else:
            xi = xi.copy(order="F")
        xi -= dot(n, xi)[:, np.newaxis] * n
    else:
        xi = dot(n, xi + u * dt)[:, np.newaxis] * n
    k = column(k)
    if law.damped:
        gamma = column(law.gamma)
        u_d = u if u_damp is None else u_damp
        f0 = xi * (-k) if np.ndim(k) or k else np.zeros_like(xi)
        f0 -= gamma * u_d
        size = np.sqrt(dot(f0, f0))
    else:
        size = np.sqrt(dot(xi, xi))
        size *= k.reshape(-1) if np.ndim(k) else k
    with np.errstate(divide="ignore", invalid="ignore"):
        margin = load / size                             # F/|f0|; 0/0 -> nan
        ratio = margin * law.mu_d                        # inf * 0 -> nan
    sliding = margin < law._inv_mu_s                     # |f0| > mu_s F (nan: not sliding)
    np.fmin(ratio, 1.0, out=ratio)                       # nan -> 1 (fmin skips nan)
    if law.static_differs:
        np.fmax(ratio, ~sliding, out=ratio)              # sticking rows keep f0
    ratio = ratio[:, np.newaxis]
    if not law.damped:
        if not np.ndim(k) and k == 0.0:                  # no spring, no dashpot: nothing
            return SliderResult(f=np.zeros_like(xi), xi=np.zeros_like(xi), sliding=sliding)
        xi *= ratio                                      # ξ = -f/k with f = -kξ ratio
        return SliderResult(f=xi * (-k), xi=xi, sliding=sliding)
    f = f0 * ratio
    if np.ndim(k):
        inv_k = np.divide(-1.0, k, out=np.zeros(k.shape), where=k > 0.0)
    else:
        inv_k = -1.0 / k if k else 0.0
    xi = (f + gamma * u_d) * inv_k
    return SliderResult(f=f, xi=xi, sliding=sliding)


def spring_slider(law: SpringSlider, xi, u, load, dt: float, *, n,
                  mode: str = "tangent") -> SliderResult:
    r"""ξ = ξ' - n(n·ξ') + u Δt; f_0 = -k ξ - γ u; f = f_0 if |f_0| <= μ_s F, else
    f = μ_d F f_0/|f_0| with ξ = -(f + γu)/k (seed, "Sliding/stick-slip model", its "+γ_t v_t"
    sign slip corrected; Luding 2008 eqs. 17-20). Steps in the module docstring.

    Parameters
    ----------
    law : a :class:`SpringSlider` (k [N/m], gamma [N s/m], mu_s, mu_d [-]).
    xi : (M, 3) the springs after the previous step [m].
    u : (M, 3) the relative velocity of the degree of freedom [m/s] (tangential v_t, rolling
        v_r, torsion v_o); in ``mode="tangent"`` it must lie in the tangent plane.
    load : (M,) the normal load F >= 0 [N] that the Coulomb limit multiplies.
    dt : time step Δt [s] > 0.
    n : (M, 3) unit contact normal (j -> i) [-].
    mode : ``"tangent"`` (project ξ into the plane normal to n) or ``"normal"`` (keep ξ along
        n: ξ <- [(ξ + uΔt)·n] n, torsion).

    Returns a :class:`~dem_edu.contact.types.SliderResult`. Vectorised: no loop over contacts.
    This entry point checks its inputs; the contact parts call the unchecked step.
    """
    require_choice("mode", mode, MODES)
    dt = require_positive("dt", dt)
    xi, u, n = (columns(require_vectors(nm, x)) for nm, x in (("xi", xi), ("u", u), ("n", n)))
    load = np.broadcast_to(np.asarray(load, dtype=float), (xi.shape[0],))
    if np.any(load < 0.0) or not np.all(np.isfinite(load)):
        m = int(np.flatnonzero(~(load >= 0.0))[0])
        raise ValueError(f"load[{m}] = {load[m]!r} is not allowed: the normal load must be a "
                         "finite number >= 0")
    return _slide(law, law.k, xi, u, load, dt, n, mode)


def rolling_velocity(n, omega_i, omega_j, L) -> np.ndarray:
    r"""v_r = -L n × (ω_i - ω_j), the objective rolling velocity (Luding 2008 eq. 15).

    ``n`` (M, 3) unit normal (j -> i) [-]; ``omega_i``, ``omega_j`` (M, 3) angular velocities
    [rad/s]; ``L`` (M,) or scalar length [m] (this package: L = R*, module docstring).
    Returns (M, 3) [m/s], in the tangent plane.
    """
    n = columns(require_vectors("n", n))
    w = columns(require_vectors("omega_i", omega_i) - require_vectors("omega_j", omega_j))
    return _rolling_velocity(n, w, L)


def _rolling_velocity(n, w, L):
    v = cross(n, w)
    v *= -np.reshape(L, (-1, 1)) if np.ndim(L) else -L
    return v


def torsion_velocity(n, omega_i, omega_j, L) -> np.ndarray:
    r"""v_o = L [n·(ω_i - ω_j)] n, the torsion (twisting) velocity (Luding 2008 eq. 16).

    ``n`` (M, 3) unit normal [-]; ``omega_i``, ``omega_j`` (M, 3) [rad/s]; ``L`` (M,) or
    scalar [m] (L = R*). Returns (M, 3) [m/s], along n.
    """
    n = columns(require_vectors("n", n))
    w = columns(require_vectors("omega_i", omega_i) - require_vectors("omega_j", omega_j))
    return (L * dot(n, w))[:, np.newaxis] * n


def _touching(law: SpringSlider, kin: Kinematics, xi: np.ndarray) -> np.ndarray:
    """The springs where the pair touches (δ > 0), zero elsewhere (M, 3) [m].

    Without a dashpot the step already gives 0 there: the normal laws return no force and so
    no load at δ <= 0, the Coulomb ratio is 0 and the reset ξ = -f/k is 0. A dashpot leaves
    ξ = -γu/k, and a stiffness that vanishes with the contact (Mindlin's) leaves the stretched
    spring: both are cleared here."""
    if law.damped or law.stiffness_varies:
        xi *= (kin.delta > 0.0)[:, np.newaxis]
    return xi


@dataclass(frozen=True)
class TangentialFriction(SpringSlider):
    """Sliding friction: k_t [N/m], gamma_t [N s/m], mu_s, mu_d [-] (the seed's four
    parameters, with φ_d = mu_d/mu_s). The spring is in the tangent plane."""

    mode_name = "tangential"

    def apply(self, kin: Kinematics, load, history, dt: float) -> PartResult:
        r"""f_t from the spring-slider with u = v_t, as a force on i at the contact point.

        ``kin`` a :class:`~dem_edu.contact.types.Kinematics` of M contacts, ``load`` (M,) [N],
        ``history`` (M, 3) springs [m], ``dt`` [s]. Returns a ``PartResult`` with ``force``
        (M, 3) [N] and the updated springs (zero where δ <= 0: a spring lives only while the
        particles touch). The lever-arm torques -a'_k n × f_t are added by the contact model
        (:meth:`~dem_edu.contact.model.ContactModel.forces`), so ``torque_i``/``torque_j`` are
        ``None`` here. Unchecked (the per-step path).
        """
        r = _slide(self, self.spring_stiffness(kin), history, kin.v_rel, load, dt, kin.n,
                   "tangent", kin.v_t if self.damped else None)
        return PartResult(force=r.f, history=_touching(self, kin, r.xi))


@dataclass(frozen=True)
class MindlinFriction(TangentialFriction):
    r"""Hertz-Mindlin sliding friction: k_t = 8 G* a, a = sqrt(R* δ) (module docstring).

    ``G_star`` effective shear modulus G* [Pa] > 0
    (:func:`dem_edu.contact.parameters.effective_shear_modulus`); ``mu_s``, ``mu_d`` [-];
    ``gamma`` [N s/m] >= 0 the tangential dashpot; each scalar or (M,). The spring ξ [m] is
    history, the stiffness follows the contact radius at every step.
    """

    k: float = 0.0
    G_star: float = 1.0

    stiffness_varies = True

    def __post_init__(self):
        super().__post_init__()
        object.__setattr__(self, "G_star", require_parameter("G_star", self.G_star,
                                                            low_open=True))

    def spring_stiffness(self, kin: Kinematics):
        """k_t = 8 G* sqrt(R* δ) per contact [N/m] (0 where δ <= 0)."""
        return 8.0 * self.G_star * np.sqrt(kin.R_star * np.maximum(kin.delta, 0.0))

    def stiffness(self, *, R_star, delta):
        """k_t = 8 G* sqrt(R* δ) [N/m] at overlap ``delta`` [m]."""
        return 8.0 * self.G_star * np.sqrt(R_star * np.maximum(delta, 0.0))


@dataclass(frozen=True)
class RollingResistance(SpringSlider):
    """Rolling resistance: k_r [N/m], gamma_r [N s/m], mu_r (= mu_s) and its dynamic value
    mu_d [-], acting on v_r = -R* n × (ω_i - ω_j); torque T = R* n × f_r (+T on i, -T on j)."""

    mode_name = "rolling"

    def apply(self, kin: Kinematics, load, history, dt: float) -> PartResult:
        """Rolling torques for M contacts (``PartResult`` with ``force=None``); arguments as in
        :meth:`TangentialFriction.apply`."""
        L = kin.R_star
        u = _rolling_velocity(kin.n, kin.omega_i - kin.omega_j, L)
        r = _slide(self, self.k, history, u, load, dt, kin.n, "tangent")
        torque = cross(kin.n, r.f)
        torque *= np.reshape(L, (-1, 1)) if np.ndim(L) else L
        return PartResult(torque_i=torque, torque_j=-torque, history=_touching(self, kin, r.xi))


@dataclass(frozen=True)
class TorsionResistance(SpringSlider):
    """Torsion resistance: k_o [N/m], gamma_o [N s/m], mu_o (= mu_s) and its dynamic value
    mu_d [-], acting on v_o = R* [n·(ω_i - ω_j)] n; torque T = R* f_o (+ on i, - on j)."""

    mode = "normal"
    mode_name = "torsion"

    def apply(self, kin: Kinematics, load, history, dt: float) -> PartResult:
        """Torsion torques for M contacts (``PartResult`` with ``force=None``); arguments as in
        :meth:`TangentialFriction.apply`."""
        L = kin.R_star
        u = (L * dot(kin.n, kin.omega_i - kin.omega_j))[:, np.newaxis] * kin.n
        r = _slide(self, self.k, history, u, load, dt, kin.n, "normal")
        torque = r.f * (np.reshape(L, (-1, 1)) if np.ndim(L) else L)
        return PartResult(torque_i=torque, torque_j=-torque, history=_touching(self, kin, r.xi))
