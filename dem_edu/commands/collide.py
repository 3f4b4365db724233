"""The ``collide`` subcommand of ``dem-edu``: one collision from physical inputs (SI units).

``dem-edu collide --model linear --restitution 0.5 --contact-time 1e-4 --speed 1`` builds the
contact model with :func:`dem_edu.contact.collision.collision_model`, runs
:func:`dem_edu.contact.collision.collide` and prints a report (``--format json``: one object).
Before any work: an option the chosen ``--model`` does not use is refused, naming both
(``--restitution`` with ``--model plastic``; the table
:data:`dem_edu.contact.collision.USED_BY`), and so is a ``--plot``
path that cannot be written or whose type matplotlib cannot write. A user mistake or a
refusal (a parameter out of range, Δt beyond the critical value without ``--allow-unstable``,
a run beyond the budget) raises ``ValueError``, a diverged or unphysical run
``SimulationDiverged``; :func:`dem_edu.cli.main` prints either as one line naming the options
as typed (exit status 2 or 3).
"""

from __future__ import annotations

import argparse
import json
import math

from dem_edu.cli import add_budget_options, budget_from, flags_for, number
from dem_edu.contact.collision import (
    MODELS,
    TANGENTIAL_MODELS,
    USED_BY,
    OverlapScaleError,
    check_speed,
    collide,
    collision_model,
)
from dem_edu.errors import require_output_file
from dem_edu.integrate import METHODS

__all__ = ["plot_suffixes", "register", "report"]

_HELP = """\
Run one collision of two spheres (or a sphere and a rigid flat wall) and print its
restitution, contact time, largest overlap and force. Conventions: SI units throughout
(m, kg/m^3, m/s, rad/s, Pa, N/m, s). The contact normal is +z and the plane of incidence x-z.
--speed: for two spheres each moves toward the other at this speed (relative speed 2x);
against a wall, the sphere's speed. --angle: incidence in degrees measured from the normal
(0 = head-on). --spin: the incoming sphere's initial angular velocity about +y, the axis
normal to the plane of incidence; spin > 0 is the sense in which it rolls forward along +x
on the target. restitution = normal restitution of the relative velocity;
tangential_restitution = tangential velocity of the incoming sphere's centre after over
before; rebound_angular_velocity = its angular velocity about +y after the impact [rad/s];
contact_time = duration of overlap > 0 [s]. --dt defaults to the recommended step (t_c/50
for linear and plastic, 0.2 Rayleigh time for Hertz). The critical step is the integrator's
own stability limit with the contact's damping (velocity Verlet and leapfrog: omega dt <=
2(sqrt(1 + 4 zeta^2) - 2 zeta), below the undamped 2), over the normal, tangential, rolling
and torsion modes; a step beyond it is refused unless --allow-unstable. A step that resolves
the contact with fewer than 10 steps (steps_per_contact = t_c/dt) is refused unless
--allow-coarse: the measured restitution is then off by more than about 9 %.
Each material option belongs to the laws that use it (--restitution, --clip: linear, hertz;
--stiffness, --contact-time: linear; --youngs, --poisson: hertz; --k1, --kp, --kc, --phi-f:
plastic); giving it with another --model is refused, as are --tangential and
--tangential-ratio without --friction. A run is refused before it starts if its estimated
memory or time exceeds the budget (--max-memory, --max-seconds), and a result that is not
physical (restitution above 1, a contact never seen, spheres passing through each other) is
an error (exit status 3) unless --allow-unstable."""

#: The defaults of the options that default to "not given" (so that giving one is seen).
_DEFAULTS = {"restitution": 0.5, "clip": "none", "kc": 0.0, "phi_f": 0.05,
             "tangential_ratio": 2.0 / 7.0}

#: Library names and their flags (every keyword of collision_model and collide is a flag).
FLAGS = flags_for("model", "target", "radius", "density", "speed", "angle", "spin", "gap",
                  "restitution", "friction", "friction_dynamic", "tangential",
                  "tangential_ratio", "youngs", "poisson", "stiffness", "contact_time", "clip",
                  "k1", "kp", "kc", "phi_f", "dt", "t_max", "method", "plot",
                  mu_s="--friction", mu_d="--friction-dynamic")


def plot_suffixes() -> tuple[str, ...]:
    """The file types ``--plot`` can write: those matplotlib saves here, less ``.pgf`` (it
    needs a TeX installation) and ``.raw``/``.rgba`` (headerless pixel buffers)."""
    from matplotlib.figure import Figure

    types = Figure().canvas.get_supported_filetypes()
    return tuple(f".{t}" for t in sorted(types) if t not in ("pgf", "raw", "rgba"))


def _check_options(args) -> None:
    """Refuse, in one line naming both, an option that ``--model`` (or the missing friction)
    would ignore."""
    for name, (models, why) in USED_BY.items():
        if getattr(args, name) is not None and args.model not in models:
            flag = FLAGS[name]
            uses = " or ".join(f"--model {m}" for m in models)
            raise ValueError(f"{flag} is not used by --model {args.model}: {why} (it is used "
                             f"with {uses}); leave {flag} out")
    frictionless = not args.friction and args.friction_dynamic is None
    for name in ("tangential", "tangential_ratio"):
        if getattr(args, name) is not None and frictionless:
            raise ValueError(f"{FLAGS[name]} is not used without --friction > 0: there is no "
                             "tangential spring without friction; give --friction or leave "
                             f"{FLAGS[name]} out")
    kind = args.tangential or ("mindlin" if args.model == "hertz" else "linear")
    if args.tangential_ratio is not None and kind == "mindlin":
        raise ValueError("--tangential-ratio is not used with --tangential mindlin (the default "
                         "of --model hertz): Mindlin's k_t = 8 G* a follows from --youngs and "
                         "--poisson; give --tangential linear to use the ratio")


def register(sub) -> None:
    """Add ``dem-edu collide`` to the subparsers ``sub`` (each sets ``func``)."""
    p = sub.add_parser("collide", help="run one two-particle collision and report e, t_c, ...",
                       description=_HELP, formatter_class=argparse.RawDescriptionHelpFormatter)
    g = p.add_argument_group("scene")
    g.add_argument("--model", choices=MODELS, default="linear",
                   help="normal law: linear spring-dashpot, Hertz, or Luding's adhesive "
                        "elasto-plastic law (default linear)")
    g.add_argument("--target", choices=("sphere", "wall"), default="sphere",
                   help="a second, equal sphere moving toward the first, or a rigid wall at "
                        "rest (default sphere)")
    g.add_argument("--radius", type=number("--radius"), default=1e-3,
                   help="sphere radius a [m] (default 1e-3)")
    g.add_argument("--density", type=number("--density"), default=2500.0,
                   help="density rho [kg/m^3] (default 2500)")
    g.add_argument("--speed", type=number("--speed"), default=1.0,
                   help="speed [m/s]: each sphere's toward the other, or the sphere's toward "
                        "the wall (default 1)")
    g.add_argument("--angle", type=number("--angle"), default=0.0,
                   help="incidence angle from the normal [deg], 0 <= angle < 90 (default 0)")
    g.add_argument("--spin", type=number("--spin"), default=0.0,
                   help="initial angular velocity about +y [rad/s]; > 0 rolls forward along "
                        "+x (default 0)")
    g.add_argument("--gap", type=number("--gap"), default=0.0,
                   help="initial gap between the surfaces [m] >= 0 (default 0: touching)")
    m = p.add_argument_group("material and contact law")
    m.add_argument("--restitution", type=number("--restitution"), default=None,
                   help="normal restitution e in (0, 1] (linear, hertz; default 0.5)")
    m.add_argument("--friction", type=number("--friction"), default=0.0,
                   help="static friction coefficient mu_s >= 0 (default 0: no friction)")
    m.add_argument("--friction-dynamic", type=number("--friction-dynamic"), default=None,
                   help="dynamic friction coefficient mu_d, 0 <= mu_d <= mu_s (default mu_s)")
    m.add_argument("--tangential", choices=TANGENTIAL_MODELS, default=None,
                   help="tangential spring: linear k_t = ratio * k_n, or Mindlin's k_t = "
                        "8 G* sqrt(R* delta) (hertz only; needs --youngs, --poisson). Default: "
                        "mindlin for hertz, linear otherwise")
    m.add_argument("--tangential-ratio", type=number("--tangential-ratio"), default=None,
                   help="tangential stiffness k_t / normal stiffness (with --friction and the "
                        "linear tangential spring; default 2/7)")
    m.add_argument("--youngs", type=number("--youngs"), default=None,
                   help="Young's modulus E [Pa] (hertz; with --poisson)")
    m.add_argument("--poisson", type=number("--poisson"), default=None,
                   help="Poisson's ratio nu in (-1, 0.5) (hertz)")
    lin = m.add_mutually_exclusive_group()
    lin.add_argument("--stiffness", type=number("--stiffness"), default=None,
                     help="linear: spring stiffness k [N/m] > 0 (damping from e)")
    lin.add_argument("--contact-time", type=number("--contact-time"), default=None,
                     help="linear: contact duration t_c [s] > 0 (default 1e-4; k and the "
                          "damping from e and t_c)")
    m.add_argument("--clip", choices=("none", "attractive"), default=None,
                   help="linear, hertz: keep the dashpot's pull at the end of the contact "
                        "(none) or cut the force at 0 (attractive); the damping is derived "
                        "for the choice so e is what is asked (default none)")
    m.add_argument("--k1", type=number("--k1"), default=None,
                   help="plastic: loading stiffness k1 [N/m] > 0")
    m.add_argument("--kp", type=number("--kp"), default=None,
                   help="plastic: largest un/reloading stiffness kp [N/m] >= k1")
    m.add_argument("--kc", type=number("--kc"), default=None,
                   help="plastic: adhesion stiffness kc [N/m] >= 0 (default 0)")
    m.add_argument("--phi-f", type=number("--phi-f"), default=None,
                   help="plastic: flow-limit overlap as a fraction of 2R*, in [0, 1] "
                        "(default 0.05)")
    r = p.add_argument_group("run and output")
    r.add_argument("--dt", type=number("--dt"), default=None,
                   help="time step [s] (default: the recommended one)")
    r.add_argument("--allow-unstable", action="store_true",
                   help="run a dt beyond the critical one anyway (energy gain, "
                        "pass-through)")
    r.add_argument("--allow-coarse", action="store_true",
                   help="run fewer than 10 steps per contact anyway (inaccurate restitution)")
    r.add_argument("--method", choices=METHODS, default="velocity_verlet",
                   help="time integrator (default velocity_verlet; with friction or the "
                        "plastic law only methods that evaluate forces once per step)")
    r.add_argument("--t-max", type=number("--t-max"), default=None, metavar="S",
                   help="how long to run [s] (default: the flight over the gap plus twice the "
                        "estimated contact duration); a contact not over by then is an error")
    r.add_argument("--plot", metavar="FILE", default=None,
                   help="save overlap and force against time, and force against overlap, "
                        "written atomically; the type follows the suffix (.png, .pdf, .svg, "
                        "...); the path is checked before the run")
    r.add_argument("--format", choices=("text", "json"), default="text",
                   help="report format (default text)")
    add_budget_options(r)
    p.set_defaults(func=_cmd_collide, flags=FLAGS)


def _value(x: float):
    return None if x is None or not math.isfinite(x) else float(x)


def report(args, res) -> dict:
    """The JSON report of one collision (``None`` for a quantity that is not defined)."""
    out = {
        "model": args.model, "target": args.target, "speed": args.speed, "angle": args.angle,
        "spin": args.spin, "restitution": _value(res.restitution),
        "contact_time": _value(res.contact_time), "max_overlap": res.max_overlap,
        "max_force": res.max_force, "rebound_angular_velocity": res.rebound_angular_velocity,
        "ended": res.ended, "dt": res.dt, "dt_critical": res.dt_critical,
        "dt_critical_undamped": res.dt_critical_undamped, "dt_ratio": _value(res.dt_ratio),
        "limiting_mode": res.mode, "zeta": res.zeta, "growth_per_step": res.growth_per_step,
        "steps_per_contact": res.steps_per_contact, "method": res.method,
        "n_steps": res.n_steps,
    }
    if args.angle > 0.0:
        out["tangential_restitution"] = _value(res.tangential_restitution)
    return out


def _cmd_collide(args) -> int:
    if args.plot is not None:                          # before any work
        require_output_file("--plot", args.plot, suffixes=plot_suffixes())
    _check_options(args)
    given = {name: getattr(args, name) for name in _DEFAULTS}
    for name, default in _DEFAULTS.items():
        if given[name] is None:
            setattr(args, name, default)
    check_speed(args.speed)
    sphere = args.target == "sphere"
    v_n = args.speed * math.cos(math.radians(args.angle)) * (2.0 if sphere else 1.0)
    try:
        model = collision_model(       # the options as given: None where left out
            args.model, radius=args.radius, density=args.density, target=args.target,
            restitution=given["restitution"], friction=args.friction,
            friction_dynamic=args.friction_dynamic, contact_time=args.contact_time,
            stiffness=args.stiffness, youngs=args.youngs, poisson=args.poisson, k1=args.k1,
            kp=args.kp, kc=given["kc"], phi_f=given["phi_f"], clip=given["clip"],
            tangential_ratio=given["tangential_ratio"], tangential=args.tangential,
            speed=v_n if 0.0 <= args.angle < 90.0 and v_n > 0.0 else None)
    except OverlapScaleError as exc:      # judged at the relative normal speed: name --speed
        raise ValueError(f"speed = {args.speed!r}, {exc}") from None
    res = collide(model, target=args.target, radius=args.radius, density=args.density,
                  speed=args.speed, angle=args.angle, spin=args.spin, dt=args.dt,
                  method=args.method, allow_unstable=args.allow_unstable,
                  youngs=args.youngs, poisson=args.poisson, gap=args.gap,
                  allow_coarse=args.allow_coarse, t_max=args.t_max, budget=budget_from(args))
    out = report(args, res)
    if args.plot:
        from dem_edu.figures.contact import collision_figure
        from dem_edu.plotting import save_figure

        save_figure(collision_figure(res, title=f"{args.model}, {args.target}"), args.plot,
                    option="--plot")
        out["plot"] = args.plot
    if args.format == "json":
        print(json.dumps(out, indent=2))
        return 0
    rows = [("restitution e", out["restitution"], ""),
            ("contact time", out["contact_time"], "s"),
            ("max overlap", out["max_overlap"], "m"),
            ("max force", out["max_force"], "N")]
    if "tangential_restitution" in out:
        rows.append(("tangential restitution", out["tangential_restitution"], ""))
    rows += [("rebound angular velocity", out["rebound_angular_velocity"], "rad/s"),
             ("dt", out["dt"], "s"), ("dt_critical", out["dt_critical"], "s"),
             ("dt/dt_crit", out["dt_ratio"], ""), ("steps per contact",
                                                   out["steps_per_contact"], ""),
             ("growth per step", out["growth_per_step"], ""), ("steps", out["n_steps"], "")]
    print(f"collide: {args.model} sphere against {args.target}, speed {args.speed:g} m/s, "
          f"angle {args.angle:g} deg, spin {args.spin:g} rad/s, {res.method}")
    for name, value, unit in rows:
        text = "n/a" if value is None else f"{value:.6g}"
        print(f"  {name:<26} {text} {unit}".rstrip())
    if "plot" in out:
        print(f"  plot written to {args.plot}")
    return 0
