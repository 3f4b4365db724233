"""The ``dem-edu`` command.

Subcommands: ``tables`` (the seed's hand-calculation tables), ``figures`` (the main job:
regenerate every figure and table), ``collide`` (:mod:`dem_edu.commands.collide`), ``run``
(a granular-flow scene, :mod:`dem_edu.commands.run`) and, from :mod:`dem_edu.grading.commands`,
``check``, ``grade`` and ``release``.

Errors: one line, one exit status
---------------------------------
:func:`main` is the one place that turns the package's exceptions into a message and an exit
status; a new command gets this by registering (``register(sub)`` adding a parser whose
defaults carry ``func``):

* ``0`` -- the command did its work;
* ``2`` -- bad input, refused before (or instead of) the work: a ``ValueError`` of the package
  (an input out of range, NaN or inf, options that do not go together, an output path that
  cannot be written, :class:`~dem_edu.errors.UnstableTimeStepError`,
  :class:`~dem_edu.errors.BudgetExceeded`) or a usage error of the command line;
* ``3`` -- the run diverged or produced an unphysical result
  (:class:`~dem_edu.errors.SimulationDiverged`);
* ``130`` -- interrupted (Ctrl-C);
* ``1`` -- a failure of the program itself: one line ``dem-edu: internal error: <Type>: <msg>
  (set DEM_EDU_DEBUG=1 for the traceback)``; with ``DEM_EDU_DEBUG=1`` in the environment the
  exception is re-raised with its traceback. (``grade``/``check`` also use 1 for a failure of
  the grader, :mod:`dem_edu.grading.commands`.)

Every message is one line on stderr, ``dem-edu: error: ...``, and names the option as it is
typed: the library names its parameters (``restitution = 2.0 is not allowed: ...``), and each
command declares, when it registers, how its library names map to its flags
(``set_defaults(flags={"restitution": "--restitution", ...})``, see :func:`flags_for`); the
message is printed with them (``--restitution = 2.0 is not allowed: ...``). A name followed
by `` = `` or ``=`` is replaced wherever it stands; a symbol (a name with an underscore or a
digit, or of at most two letters, e.g. ``t_max``, ``k1``, ``dt``) wherever it stands as a word.
The opt-in keywords ``allow_unstable=True``, ``allow_coarse=True`` become their flags, and a
budget refusal names ``--max-memory`` or ``--max-seconds``.

Budgets: the commands that run work (``tables``, ``collide``) estimate memory and run time
before they start and refuse more than 2 GiB or 60 s (:mod:`dem_edu.budget`);
``--max-memory GIB`` and ``--max-seconds S`` raise the limits. Output paths (``--plot``,
``--out``, ``--report``, ``--gradebook``, ``--feedback``) are checked before any work.
Warnings raised while a command runs are printed after it, one line each
(``dem-edu: warning: ...``), and dropped when the command fails (its one line is the error).
"""

from __future__ import annotations

import argparse
import importlib
import math
import os
import re
import sys
import warnings

__all__ = ["add_budget_options", "budget_from", "flags_for", "main", "number"]

EXIT_OK = 0
EXIT_FAILURE = 1
EXIT_USAGE = 2
EXIT_DIVERGED = 3
EXIT_INTERRUPTED = 130

#: The library's opt-in keywords as the command line spells them (in refusal messages).
_OPT_INS = {"allow_unstable=True": "--allow-unstable", "allow_coarse=True": "--allow-coarse"}

#: The budget flags, by the budget they raise (:class:`~dem_edu.errors.BudgetExceeded`).
_BUDGET_FLAGS = {"memory": "--max-memory GIB", "seconds": "--max-seconds S"}


class UsageError(Exception):
    """Bad command-line usage: printed as one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line and no usage dump, and a negative number in
    exponent form (``--gap -1e-4``) is a value, not an option (argparse knows only ``-1``
    and ``-0.5``)."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = re.compile(r"^-(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?$")

    def error(self, message):  # noqa: D401 - argparse hook
        raise UsageError(message)


# -- shared option parsers ---------------------------------------------------------------------

def number(flag: str, *, positive: bool = False, integer: bool = False):
    """An argparse ``type`` for ``flag``: a finite number (``positive``: > 0; ``integer``: an
    integer >= 1), else a one-line error naming the flag and the text typed."""
    def parse(text: str):
        try:
            value = int(text) if integer else float(text)
        except ValueError:
            what = "an integer" if integer else "a number"
            raise argparse.ArgumentTypeError(f"{flag} = {text!r} is not {what}") from None
        if integer:
            if value < 1:
                raise argparse.ArgumentTypeError(f"{flag} = {text} is not allowed: it must be "
                                                 "an integer >= 1")
            return value
        if not math.isfinite(value):
            raise argparse.ArgumentTypeError(f"{flag} = {text} is not allowed: it must be a "
                                             "finite number")
        if positive and value <= 0:
            raise argparse.ArgumentTypeError(f"{flag} = {text} is not allowed: it must be a "
                                             "finite number > 0")
        return value
    return parse


def add_budget_options(parser: argparse.ArgumentParser) -> None:
    """``--max-memory GIB`` and ``--max-seconds S`` (:mod:`dem_edu.budget`) on ``parser``."""
    parser.add_argument("--max-memory", type=number("--max-memory", positive=True),
                        default=None, metavar="GIB",
                        help="refuse a run whose arrays need more than this many GiB "
                             "(estimated before it starts; default 2)")
    parser.add_argument("--max-seconds", type=number("--max-seconds", positive=True),
                        default=None, metavar="S",
                        help="refuse a run estimated to take longer than S seconds "
                             "(default 60)")


def budget_from(args):
    """The :class:`~dem_edu.budget.Budget` of ``--max-memory``/``--max-seconds``."""
    from dem_edu.budget import DEFAULT, Budget

    return Budget(memory=DEFAULT.memory if args.max_memory is None else
                  args.max_memory * 2**30,
                  seconds=DEFAULT.seconds if args.max_seconds is None else args.max_seconds)


def flags_for(*names: str, **renamed: str) -> dict[str, str]:
    """The library-name-to-flag map of a command: each of ``names`` is its own flag
    (``"t_max"`` -> ``"--t-max"``), each of ``renamed`` maps to the flag given
    (``fmt="--format"``)."""
    out = {name: "--" + name.replace("_", "-") for name in names}
    out.update(renamed)
    return out


# -- tables ------------------------------------------------------------------------------------

def _cmd_tables(args) -> int:
    from dem_edu import tables

    if args.which == "pendulum":
        text = tables.pendulum_table(dt=args.dt, rows=args.rows, fmt=args.format,
                                     budget=budget_from(args))
    else:
        text = tables.heat_table(dt=args.dt, dx=args.dx, levels=args.levels,
                                 allow_unstable=args.allow_unstable, fmt=args.format,
                                 method=args.method, budget=budget_from(args))
    sys.stdout.write(text)
    return 0


def _register_tables(sub) -> None:
    from dem_edu.tables import HEAT_METHODS

    p = sub.add_parser("tables", help="print the seed's hand-calculation tables",
                       description="Print the seed's hand-calculation tables, computed (never "
                                   "copied): the pendulum by its forward scheme, eqs. (5)-(7); "
                                   "the heat bar by FTCS (--method particles: the same bar as "
                                   "a chain of particles exchanging heat through contacts).")
    tsub = p.add_subparsers(dest="which", required=True, metavar="{pendulum,heat}",
                            parser_class=_Parser)
    pp = tsub.add_parser("pendulum", help="theta, omega, alpha of the seed's pendulum")
    pp.add_argument("--dt", type=number("--dt", positive=True), default=0.01,
                    help="time step [s] (default 0.01; the seed also tabulates 0.001)")
    pp.add_argument("--rows", type=number("--rows", integer=True), default=10,
                    help="number of rows, starting at t = 0 (default 10)")
    pp.add_argument("--format", choices=["csv", "markdown"], default="csv")
    add_budget_options(pp)
    pp.set_defaults(func=_cmd_tables, flags=flags_for("dt", "rows", n_steps="--rows",
                                                      fmt="--format"))
    ph = tsub.add_parser("heat", help="the seed's heat-bar table (half bar, k = 1..centre)")
    ph.add_argument("--dt", type=number("--dt", positive=True), default=50.0,
                    help="time step [s] (default 50)")
    ph.add_argument("--dx", type=number("--dx", positive=True), default=1.0,
                    help="grid spacing [m]; must divide L = 10 m (default 1)")
    ph.add_argument("--levels", type=number("--levels", integer=True), default=7,
                    help="number of time levels n = 1..levels; n = 1 is t = 0 (default 7)")
    ph.add_argument("--allow-unstable", action="store_true",
                    help="run even if alpha = kappa*dt/dx^2 > 1/2 (the 'break it' case)")
    ph.add_argument("--format", choices=["csv", "markdown"], default="csv")
    ph.add_argument("--method", choices=list(HEAT_METHODS), default="fd",
                    help="fd: FTCS on the grid (default); particles: a chain of particles "
                         "exchanging heat through their contacts (the same scheme)")
    add_budget_options(ph)
    ph.set_defaults(func=_cmd_tables, flags=flags_for("dt", "dx", "levels", "method",
                                                      nt="--levels", fmt="--format"))


# -- figures -----------------------------------------------------------------------------------

def _cmd_figures(args) -> int:
    from dem_edu.figures import generate

    for product, path in generate(args.out, fast=args.fast, only=args.only or None):
        print(f"wrote {path}  ({product.description})", flush=True)
    return 0


def _register_figures(sub) -> None:
    p = sub.add_parser("figures", help="regenerate every figure and table (the main job)")
    p.add_argument("--out", default="figures",
                   help="output folder, created if it does not exist (default: figures)")
    p.add_argument("--fast", action="store_true", help="cheap versions (for quick checks)")
    p.add_argument("--only", nargs="+", metavar="NAME", help="only these products (file names)")
    p.set_defaults(func=_cmd_figures, flags=flags_for("out", "only"))


# -- main --------------------------------------------------------------------------------------

_PLUGINS = ["dem_edu.grading.commands", "dem_edu.commands.collide", "dem_edu.commands.run",
            "dem_edu.commands.export"]


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="dem-edu", description="dem_edu: the Discrete Element Method, "
                     "from a forward difference to a granular flow.",
                     epilog="Exit status: 0 done, 2 bad input (one line naming the option), "
                            "3 the run diverged, 130 interrupted, 1 a failure of the program.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)
    _register_tables(sub)
    _register_figures(sub)
    for name in _PLUGINS:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name != name:
                raise
            continue
        module.register(sub)
    return parser


def _is_symbol(name: str) -> bool:
    return "_" in name or any(c.isdigit() for c in name) or len(name) <= 2


def translate(message: str, flags: dict[str, str]) -> str:
    """``message`` with the library's parameter names replaced by the command's ``flags``
    (module docstring), the opt-in keywords by their flags, and on one line.

    >>> translate("e = 2.0 is not allowed (pass allow_unstable=True); t_max too short",
    ...           {"e": "--restitution", "t_max": "--t-max"})
    '--restitution = 2.0 is not allowed (pass --allow-unstable); --t-max too short'
    """
    for keyword, flag in _OPT_INS.items():
        message = message.replace(keyword, flag)
    for name in sorted(flags, key=len, reverse=True):
        flag, quoted = flags[name], re.escape(name)
        # `name = ...`, `name[3] = ...`, `name=...`: the parameter wherever it is given a value
        message = re.sub(rf"(?<![\w.\-/]){quoted}(?:\[[^\]]*\])?(?= = |=)", flag, message)
        if _is_symbol(name):
            message = re.sub(rf"(?<![\w.\-/]){quoted}(?![\w/(\-])", flag, message)
    return re.sub(r"\s*\n\s*", " ", message).strip()


def _say(kind: str, message: str) -> None:
    print(f"dem-edu: {kind}: {message}", file=sys.stderr, flush=True)


def _run(argv) -> int:
    from dem_edu.errors import BudgetExceeded, SimulationDiverged

    flags: dict[str, str] = {}
    budgeted = False
    try:
        args = build_parser().parse_args(argv)
        flags = getattr(args, "flags", None) or {}
        budgeted = hasattr(args, "max_memory")
        return int(args.func(args) or 0)
    except UsageError as exc:
        _say("error", translate(str(exc), flags))
        return EXIT_USAGE
    except BudgetExceeded as exc:
        text = exc.message(_BUDGET_FLAGS[exc.budget]) if budgeted else str(exc)
        _say("error", translate(text, flags))
        return EXIT_USAGE
    except ValueError as exc:        # bad input, a refusal (UnstableTimeStepError included)
        _say("error", translate(str(exc), flags))
        return EXIT_USAGE
    except SimulationDiverged as exc:
        _say("error", translate(str(exc), flags))
        return EXIT_DIVERGED


def main(argv: list[str] | None = None) -> int:
    """Run ``dem-edu`` with ``argv`` (default: the process's); return the exit status
    (module docstring)."""
    try:
        with warnings.catch_warnings(record=True) as caught:
            code = _run(argv)
        if code == EXIT_OK:
            for w in caught:
                _say("warning", re.sub(r"\s*\n\s*", " ", str(w.message)).strip())
        return code
    except KeyboardInterrupt:
        _say("error", "interrupted")
        return EXIT_INTERRUPTED
    except BrokenPipeError:          # the reader went away (dem-edu tables ... | head)
        try:
            devnull = os.open(os.devnull, os.O_WRONLY)
            os.dup2(devnull, sys.stdout.fileno())
        except (OSError, ValueError):
            pass
        return EXIT_OK
    except SystemExit:               # --help, --version
        raise
    except Exception as exc:         # a failure of the program itself
        if os.environ.get("DEM_EDU_DEBUG"):
            raise
        text = re.sub(r"\s*\n\s*", " ", str(exc)).strip()
        _say("internal error", f"{type(exc).__name__}: {text} (set DEM_EDU_DEBUG=1 for the "
                               "traceback)")
        return EXIT_FAILURE


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
