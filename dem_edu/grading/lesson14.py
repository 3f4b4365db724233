r"""Checks of lesson 14, scaling out: the same scene on LAMMPS, and back
(:mod:`dem_edu.lammps`; none of the checks needs LAMMPS).

Every expected value is derived here from theory or computed by an independent method:

* LAMMPS's normal damping per unit effective mass (``hooke k_n γ_n damping mass_velocity``):
  the pair obeys :math:`m^*\ddot\delta = -k\delta - \gamma_n m^*\dot\delta`, whose contact lasts
  :math:`t_c = \pi/\omega_d`, :math:`\omega_d = \sqrt{k/m^* - \gamma_n^2/4}`, and rebounds with
  :math:`e = \exp(-\gamma_n t_c/2)`. The check puts the student's γ_n into that oscillator and
  asks for the e it was given (1e-9), and against
  :func:`dem_edu.contact.parameters.linear_from_restitution` at the student's t_c: its γ/m* and
  k must be the student's γ_n and the given k (1e-9); an elastic pair (e = 1) has no damping;
* the Hertz restitution of LAMMPS's ``coeff_restitution`` from dem_edu's α:
  :math:`e = \exp(\beta\pi/\sqrt{1 - \beta^2})`, :math:`\beta = -\alpha/\sqrt5`; against an
  accurate ODE solve of the damped Hertz collision
  :math:`X'' = -X^{3/2} - \alpha X^{1/4} X'` (:func:`dem_edu.contact.parameters.hertz_restitution`,
  within 1e-7 relative + 1e-8), and the round trip through the closed-form inverse
  :func:`dem_edu.contact.parameters.hertz_alpha_closed_form` (1e-9); α = 0 gives e = 1;
* LAMMPS's twisting coefficients (``twisting sds k_tw γ_tw μ_tw``) from dem_edu's
  ``TorsionResistance(k_o, γ_o, μ_o)``: dem_edu's spring acts on the arc R*θ and its force has
  the lever R*, LAMMPS's acts on the angle θ; so the torques at a twist θ and a twist rate ω,
  R*·k_o·R*θ and R*·γ_o·R*ω, must equal k_tw θ and γ_tw ω, and the largest torque μ_o F R*
  must equal μ_tw F (each 1e-12, at several R* far from 1 m, so a missing power shows).
"""

from __future__ import annotations

import math

from dem_edu.contact.parameters import (
    hertz_alpha_closed_form,
    hertz_restitution,
    linear_from_restitution,
)
from dem_edu.grading import Call, Check, Exercise, as_float
from dem_edu.grading.checks import as_tuple

# -- 14.lammps_gamma_n --------------------------------------------------------------------------

# (e, k [N/m], m* [kg]): the lesson's 1 mm glass pair (k from t_c = 0.26 ms at e = 0.5), a
# softer lively pair, a nearly plastic one, a heavy one
_M_GLASS = 2500.0 * math.pi * 1e-9 / 6 / 2
GN_CASES = {"glass": (0.5, 100.20853161741964, _M_GLASS), "lively": (0.9, 2.0e3, 1.0e-5),
            "plastic": (0.05, 5.0e4, 3.0e-4), "heavy": (0.3, 1.0e6, 2.0)}
GN_ELASTIC = (1.0, 1.0e3, 1.0e-4)


def _gamma_n(e, k, m_star) -> float:
    """The reference: γ_n = 2 ω0 |ln e| / sqrt(π² + ln² e) [1/s]."""
    w0 = math.sqrt(k / m_star)
    le = math.log(e)
    return 2.0 * w0 * abs(le) / math.sqrt(math.pi**2 + le**2)


def _oscillator(k, m_star, g) -> tuple[float, float]:
    """(e, t_c) of m* δ'' = -k δ - g m* δ' (g [1/s] per unit m*), underdamped."""
    wd2 = k / m_star - g * g / 4.0
    if not wd2 > 0:
        return 0.0, math.inf
    t_c = math.pi / math.sqrt(wd2)
    return math.exp(-g * t_c / 2.0), t_c


def _gn_diagnosis(got, e, k, m_star) -> str:
    want = _gamma_n(e, k, m_star)
    w0 = math.sqrt(k / m_star)
    le = abs(math.log(e))
    signatures = [
        (want * m_star, "that is gamma in N s/m (gamma_n times m*): 'damping mass_velocity' "
                        "takes the damping per unit effective mass, gamma/m* [1/s]"),
        (want / 2.0, "that is half of it: the dashpot force is gamma_n m* v, and the "
                     "amplitude decays as exp(-gamma_n t/2), so e = exp(-gamma_n t_c/2)"),
        (-want, "the sign: ln e < 0, so gamma_n = -2 w0 ln e/sqrt(pi^2 + ln^2 e) is positive"),
        (2.0 * w0 * le / math.pi, "that is 2 w0 |ln e|/pi, with t_c = pi/w0: the damping "
                                  "slows the oscillation, t_c = pi/sqrt(k/m* - gamma_n^2/4)"),
    ]
    for sig, why in signatures:
        if abs(got - sig) <= 1e-6 * abs(sig) and not abs(sig - want) <= 1e-6 * want:
            return why
    return ""


def _gn_restitution(r):
    for name, (e, k, m_star) in GN_CASES.items():
        got = as_float(r[name], f"gamma_n for the {name} pair")
        back, _ = _oscillator(k, m_star, got)
        if not abs(back - e) <= 1e-9:                     # NaN fails
            why = _gn_diagnosis(got, e, k, m_star)
            raise AssertionError(
                f"the {name} pair (e = {e:g}, k = {k:.6g} N/m, m* = {m_star:.4g} kg): with "
                f"gamma_n = {got:.6g} 1/s the oscillator m* d'' = -k d - gamma_n m* d' rebounds "
                f"with e = {back:.9g}, not {e:g} (expected gamma_n = "
                f"{_gamma_n(e, k, m_star):.6g} 1/s)" + (f": {why}" if why else ""))


def _gn_dem_edu(r):
    for name, (e, k, m_star) in GN_CASES.items():
        got = as_float(r[name], f"gamma_n for the {name} pair")
        _, t_c = _oscillator(k, m_star, got)
        assert math.isfinite(t_c), (f"the {name} pair: gamma_n = {got:.6g} 1/s overdamps the "
                                    f"contact (gamma_n^2/4 >= k/m*): it never rebounds")
        lin = linear_from_restitution(e, t_c, m_star)
        per_mass = lin.gamma / m_star
        assert abs(per_mass - got) <= 1e-9 * per_mass and abs(lin.k - k) <= 1e-9 * k, (
            f"the {name} pair: dem_edu's LinearNormal for e = {e:g} and your t_c = {t_c:.6g} s "
            f"has gamma/m* = {per_mass:.6g} 1/s and k = {lin.k:.6g} N/m; yours are {got:.6g} "
            f"1/s and k = {k:.6g} N/m: the two codes would not run the same collision")


def _gn_elastic(r):
    got = as_float(r["elastic"], "gamma_n for e = 1")
    assert abs(got) <= 1e-12, (f"e = 1 gave gamma_n = {got:.6g} 1/s: an elastic pair "
                               "(ln e = 0) has no damping")


LAMMPS_GAMMA_N = Exercise(
    "14.lammps_gamma_n",
    calls={**{name: Call(*args) for name, args in GN_CASES.items()},
           "elastic": Call(*GN_ELASTIC)},
    hidden=["dem_edu.contact.parameters.linear_from_stiffness",
            "dem_edu.contact.parameters.linear_from_restitution",
            "dem_edu.contact.parameters.linear_collision"],
    hints=("Divide the pair's equation by m*: d'' + gamma_n d' + (k/m*) d = 0, a damped "
           "oscillator. How fast does its amplitude decay, and how long is half a period?",
           "The amplitude decays as exp(-gamma_n t/2); the contact lasts t_c = pi/w_d with "
           "w_d = sqrt(k/m* - gamma_n^2/4). So ln e = -gamma_n t_c/2.",
           "Square ln e = -gamma_n pi/(2 w_d) and solve for gamma_n: gamma_n = 2 w0 |ln e| / "
           "sqrt(pi^2 + ln^2 e), w0 = sqrt(k/m*)."),
    checks=[
        Check("restitution_recovered", 3, _gn_restitution),
        Check("matches_dem_edu", 2, _gn_dem_edu),
        Check("elastic_pair", 1, _gn_elastic),
    ],
)

# -- 14.hertz_restitution -----------------------------------------------------------------------

HR_CASES = {"light": 0.05, "glass": 0.2, "medium": 0.5, "strong": 1.0, "heavy": 1.8}


def _hr_diagnosis(got, alpha) -> str:
    want = math.exp(-alpha / math.sqrt(5) * math.pi / math.sqrt(1 - alpha**2 / 5))
    b5 = -alpha / 5.0
    b1 = -alpha
    signatures = [
        (math.exp(-alpha / math.sqrt(5) * math.pi), "the square root sqrt(1 - beta^2) is "
         "missing: ln e = beta pi/sqrt(1 - beta^2), the damped oscillation's period"),
        (1.0 / want, "e > 1: the sign of beta; beta = -alpha/sqrt 5 is negative, so ln e < 0"),
        (math.exp(b5 * math.pi / math.sqrt(1 - b5**2)) if b5**2 < 1 else math.nan,
         "beta = -alpha/5: it is beta = -alpha/sqrt 5 (alpha = -sqrt 5 beta)"),
        (math.exp(b1 * math.pi / math.sqrt(1 - b1**2)) if b1**2 < 1 else math.nan,
         "beta = -alpha: the factor sqrt 5 between LAMMPS's beta and dem_edu's alpha is "
         "missing"),
    ]
    for sig, why in signatures:
        if math.isfinite(sig) and abs(got - sig) <= 1e-6 * abs(sig) and \
                not abs(sig - want) <= 1e-6 * want:
            return why
    return ""


def _hr_ode(r):
    for name, alpha in HR_CASES.items():
        got = as_float(r[name], f"e for alpha = {alpha:g}")
        want = hertz_restitution(alpha)
        if not abs(got - want) <= 1e-7 * want + 1e-8:      # NaN fails
            why = _hr_diagnosis(got, alpha)
            raise AssertionError(
                f"alpha = {alpha:g}: got e = {got:.9g}, the damped Hertz collision "
                f"X'' = -X^1.5 - alpha X^0.25 X' (an ODE solve) rebounds with e = {want:.9g}"
                + (f": {why}" if why else ""))


def _hr_round_trip(r):
    for name, alpha in HR_CASES.items():
        got = as_float(r[name], f"e for alpha = {alpha:g}")
        assert 0.0 < got < 1.0, f"alpha = {alpha:g}: e = {got:.6g} is not in (0, 1)"
        back = hertz_alpha_closed_form(got)
        assert abs(back - alpha) <= 1e-9 * alpha, (
            f"alpha = {alpha:g}: your e = {got:.9g} gives back alpha = {back:.9g} through "
            f"alpha = -sqrt(5) ln e/sqrt(ln^2 e + pi^2), which is what LAMMPS's "
            f"coeff_restitution computes: the exported collision would not be dem_edu's")


def _hr_undamped(r):
    got = as_float(r["undamped"], "e for alpha = 0")
    assert abs(got - 1.0) <= 1e-12, f"alpha = 0 gave e = {got:.9g}: no damping rebounds with e = 1"


HERTZ_RESTITUTION = Exercise(
    "14.hertz_restitution",
    calls={**{name: Call(alpha) for name, alpha in HR_CASES.items()}, "undamped": Call(0.0)},
    hidden=["dem_edu.contact.parameters.hertz_restitution",
            "dem_edu.contact.parameters.hertz_alpha_closed_form",
            "dem_edu.contact.parameters.hertz_alpha_from_restitution",
            "dem_edu.contact.parameters.hertz_from_restitution"],
    hints=("LAMMPS's Hertz dashpot is eta = -2 sqrt(5/6) beta sqrt(3/2 k_nd m*); dem_edu's is "
           "alpha sqrt(m* K) delta^(1/4). Match them: beta = -alpha/sqrt 5.",
           "beta is ln e/sqrt(ln^2 e + pi^2): solve that for ln e.",
           "ln e = beta pi/sqrt(1 - beta^2); beta < 0, so e < 1."),
    checks=[
        Check("matches_hertz_collision", 3, _hr_ode),
        Check("round_trip", 2, _hr_round_trip),
        Check("undamped", 1, _hr_undamped),
    ],
)

# -- 14.twisting_coefficients -------------------------------------------------------------------

# (k_o [N/m], gamma_o [N s/m], mu_o [-], R* [m]): 1 mm glass beads, 5 mm, a 4 cm pebble pair
TW_CASES = {"beads": (28.6, 1.0e-3, 0.1, 2.5e-4), "grains": (400.0, 2.0e-2, 0.05, 2.5e-3),
            "pebbles": (5.0e3, 0.3, 0.2, 2.0e-2)}
TW_THETA, TW_OMEGA, TW_FORCE = 0.01, 3.0, 0.7       # a twist [rad], a twist rate [rad/s], F [N]


def _tw_values(r, name):
    got = as_tuple(r[name], 3, f"the coefficients for the {name} pair")
    return tuple(as_float(v, f"coefficient {k + 1} for the {name} pair")
                 for k, v in enumerate(got))


def _power_cause(got, value, R, right: int) -> str:
    for p in (0, 1, 2, 3, -1):
        if p != right and abs(got - value * R**p) <= 1e-9 * abs(value * R**p):
            return f"that is the dem_edu value times R*^{p}; the right power is R*^{right}"
    return ""


def _tw_case(slot, right, what, torque):
    def test(r):
        for name, (k_o, g_o, mu_o, R) in TW_CASES.items():
            value = (k_o, g_o, mu_o)[slot]
            got = _tw_values(r, name)[slot]
            want_torque = torque(value, R)             # dem_edu's torque at the test state
            lammps_torque = got * (TW_THETA, TW_OMEGA, TW_FORCE)[slot]
            if not abs(lammps_torque - want_torque) <= 1e-12 * abs(want_torque):  # NaN fails
                why = _power_cause(got, value, R, right)
                raise AssertionError(
                    f"the {name} pair (R* = {R:g} m): {what}: dem_edu gives "
                    f"{want_torque:.6g} N m, LAMMPS with your {got:.6g} gives "
                    f"{lammps_torque:.6g} N m" + (f": {why}" if why else ""))
    return test


TWISTING_COEFFICIENTS = Exercise(
    "14.twisting_coefficients",
    calls={name: Call(*args) for name, args in TW_CASES.items()},
    hints=("dem_edu's twisting spring stretches by the arc s = R* theta and its force acts at "
           "the lever R*; LAMMPS's twisting torque is k_tw theta.",
           "Write dem_edu's torque at a twist theta: R* (k_o R* theta). Do the same for the "
           "dashpot (twist rate) and for the sliding limit (mu_o F at the lever R*).",
           "Each coefficient takes its powers of R*: k_o R*^2, gamma_o R*^2, mu_o R*."),
    checks=[
        Check("spring_torque", 2, _tw_case(0, 2, f"the spring torque at a twist of "
                                              f"{TW_THETA:g} rad",
                                           lambda k, R: R * k * R * TW_THETA)),
        Check("damping_torque", 1, _tw_case(1, 2, f"the dashpot torque at {TW_OMEGA:g} rad/s",
                                            lambda g, R: R * g * R * TW_OMEGA)),
        Check("largest_torque", 2, _tw_case(2, 1, f"the largest twisting torque at "
                                               f"F = {TW_FORCE:g} N",
                                            lambda mu, R: mu * TW_FORCE * R)),
    ],
)

EXERCISES = [LAMMPS_GAMMA_N, HERTZ_RESTITUTION, TWISTING_COEFFICIENTS]
