"""Bad input on the command line and the API: one line, the option as typed, bounded work.

For every command, a table of bad inputs (non-numbers, NaN, inf, negative, zero, huge, tiny,
options that do not go together, bad output paths, runs over their budget) goes through
``dem_edu.cli.main`` in-process: each must print exactly one line on stderr naming the option
as typed, nothing on stdout, no traceback, and exit 2 (bad input) or 3 (a run that diverged
or gave an unphysical result). A budget refusal is made before the run starts, so these rows
are fast by construction (none starts a long run). A few cases run in a real process to show
the exit statuses and the one line there too. The API half checks the nonsense cases of the
issue (NaN in, NaN out; e = -0.95 from a run cut short; T_c = 1e308) end in an error naming
the argument.

``python tests/test_cli_bad_input.py`` runs the whole table and prints, per command, how many
inputs were tried, tracebacks, runs past a minute and non-zero exits, for the record.
"""

from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from dem_edu import cli, heat, pendulum
from dem_edu.budget import Budget
from dem_edu.contact.collision import collide, collision_model
from dem_edu.errors import BudgetExceeded, SimulationDiverged
from dem_edu.integrate import energy_history, integrate, stability_curves

HERE = Path(__file__).parent
NOTEBOOK = HERE / "grading_fixtures" / "lesson00.ipynb"
LESSONS = HERE.parent / "lessons"

BAD, DIVERGED = 2, 3

# Placeholders in argv, filled per test: {file} an existing file, {dir} an existing folder,
# {missing} a folder that does not exist, {ro} a folder nothing can be written in, {empty} an
# empty folder, {lessons} the lessons folder, {nb} a lesson notebook.

PENDULUM = [
    (["--dt", "abc"], BAD, "--dt"),
    (["--dt", "nan"], BAD, "--dt"),
    (["--dt", "inf"], BAD, "--dt"),
    (["--dt", "-0.01"], BAD, "--dt"),
    (["--dt", "0"], BAD, "--dt"),
    (["--dt", "1e300"], DIVERGED, "--dt"),            # overflows at step 2: SimulationDiverged
    (["--rows", "0"], BAD, "--rows"),
    (["--rows", "-5"], BAD, "--rows"),
    (["--rows", "1.5"], BAD, "--rows"),
    (["--rows", "ten"], BAD, "--rows"),
    (["--rows", "100000000"], BAD, "--max-memory"),   # 2.2 GiB of arrays, refused at once
    (["--rows", "99999999999999999999"], BAD, "--max-memory"),
    (["--rows", "1000000", "--max-seconds", "1"], BAD, "--max-seconds"),
    (["--max-memory", "0"], BAD, "--max-memory"),
    (["--max-seconds", "nan"], BAD, "--max-seconds"),
    (["--format", "xml"], BAD, "--format"),
    (["--nope"], BAD, "--nope"),
]

HEAT = [
    (["--dt", "abc"], BAD, "--dt"),
    (["--dt", "nan"], BAD, "--dt"),
    (["--dt", "inf"], BAD, "--dt"),
    (["--dt", "-50"], BAD, "--dt"),
    (["--dt", "0"], BAD, "--dt"),
    (["--dt", "600"], BAD, "--allow-unstable"),        # alpha = 0.6 > 1/2
    (["--dt", "1e308", "--allow-unstable"], DIVERGED, "--dt"),
    (["--dx", "3"], BAD, "--dx"),                      # does not divide L = 10 m evenly
    (["--dx", "0"], BAD, "--dx"),
    (["--dx", "1e-300"], BAD, "--dx"),
    (["--dx", "1e-9"], BAD, "--dt"),                   # alpha = 5e16: unstable first
    (["--dx", "1e-9", "--allow-unstable"], BAD, "--max-memory"),
    (["--levels", "0"], BAD, "--levels"),
    (["--levels", "100000000"], BAD, "--max-memory"),
    (["--levels", "2000000", "--max-seconds", "5"], BAD, "--max-seconds"),
    (["--max-memory", "-1"], BAD, "--max-memory"),
    (["--format", "xml"], BAD, "--format"),
    # --method: the particle chain refuses and budgets what FTCS does
    (["--method", "xyz"], BAD, "--method"),
    (["--method", "FD"], BAD, "--method"),
    (["--method"], BAD, "--method"),
    (["--method", "particles", "--dt", "600"], BAD, "--allow-unstable"),
    (["--method", "particles", "--dt", "1e308", "--allow-unstable"], DIVERGED, "--dt"),
    (["--method", "particles", "--dx", "3"], BAD, "--dx"),
    (["--method", "particles", "--dx", "1e-300"], BAD, "--dx"),
    (["--method", "particles", "--dx", "1e-9"], BAD, "--dt"),
    (["--method", "particles", "--dx", "1e-9", "--allow-unstable"], BAD, "--max-memory"),
    (["--method", "particles", "--levels", "0"], BAD, "--levels"),
    (["--method", "particles", "--levels", "100000000"], BAD, "--max-memory"),
    (["--method", "particles", "--levels", "2000000", "--max-seconds", "5"], BAD,
     "--max-seconds"),
    (["--method", "particles", "--format", "xml"], BAD, "--format"),
]

_PLASTIC = ["--model", "plastic", "--k1", "1e3", "--kp", "1e4"]
_HERTZ = ["--model", "hertz", "--youngs", "7e10", "--poisson", "0.3"]

COLLIDE = [
    # non-numbers, NaN, inf: every numeric option
    *[([opt, v], BAD, opt) for opt in (
        "--radius", "--density", "--speed", "--angle", "--spin", "--gap", "--restitution",
        "--friction", "--friction-dynamic", "--tangential-ratio", "--youngs", "--poisson",
        "--stiffness", "--contact-time", "--k1", "--kp", "--kc", "--phi-f", "--dt", "--t-max",
        "--max-memory", "--max-seconds") for v in ("abc", "nan", "inf")],
    # negative, zero
    *[([opt, v], BAD, opt) for opt in ("--radius", "--density", "--speed", "--stiffness",
                                       "--contact-time", "--dt", "--t-max")
      for v in ("-1", "0")],
    (["--angle", "-10"], BAD, "--angle"), (["--angle", "90"], BAD, "--angle"),
    (["--gap", "-1e-4"], BAD, "--gap"), (["--restitution", "0"], BAD, "--restitution"),
    (["--restitution", "-0.5"], BAD, "--restitution"), (["--friction", "-0.1"], BAD, "--friction"),
    (["--friction", "0.3", "--friction-dynamic", "-0.1"], BAD, "--friction-dynamic"),
    (["--friction", "0.3", "--tangential-ratio", "0"], BAD, "--tangential-ratio"),
    ([*_PLASTIC, "--kc", "-1"], BAD, "--kc"), ([*_PLASTIC, "--phi-f", "-0.1"], BAD, "--phi-f"),
    (["--model", "hertz", "--youngs", "-1", "--poisson", "0.3"], BAD, "--youngs"),
    (["--model", "hertz", "--youngs", "7e10", "--poisson", "-1"], BAD, "--poisson"),
    # out of range, huge, tiny
    (["--restitution", "2"], BAD, "--restitution"),
    (["--friction", "0.3", "--friction-dynamic", "0.5"], BAD, "--friction-dynamic"),
    (["--model", "hertz", "--youngs", "7e10", "--poisson", "0.7"], BAD, "--poisson"),
    (["--model", "plastic", "--k1", "5", "--kp", "1"], BAD, "--kp"),
    ([*_PLASTIC, "--phi-f", "2"], BAD, "--phi-f"),
    (["--radius", "1e300"], BAD, "--radius"), (["--radius", "1e-300"], BAD, "--radius"),
    (["--density", "1e300"], BAD, "--density"), (["--density", "1e-300"], BAD, "--density"),
    (["--speed", "1e10"], BAD, "--speed"), (["--speed", "1e5"], BAD, "--speed"),
    (["--speed", "1e-300"], BAD, "--speed"), (["--spin", "1e300"], BAD, "--spin"),
    (["--gap", "1e300"], BAD, "--gap"), (["--stiffness", "1e300"], BAD, "--stiffness"),
    (["--stiffness", "1e-300"], BAD, "--stiffness"),
    (["--contact-time", "1e-300"], BAD, "--contact-time"),
    (["--contact-time", "1e300"], BAD, "--contact-time"),
    (["--model", "hertz", "--youngs", "1e300", "--poisson", "0.3"], BAD, "--youngs"),
    (["--model", "hertz", "--youngs", "1e-300", "--poisson", "0.3"], BAD, "--youngs"),
    (["--model", "plastic", "--k1", "1e-300", "--kp", "1e4"], BAD, "--k1"),
    (["--model", "plastic", "--k1", "1e300", "--kp", "1e4"], BAD, "--kp"),
    (["--restitution", "0.1", "--clip", "attractive"], BAD, "--restitution"),
    (["--dt", "1e300"], BAD, "--dt"),
    (["--dt", "3e-5"], BAD, "--dt"),                   # fewer than 10 steps per contact
    (["--t-max", "1e-12"], BAD, "--t-max"),            # the contact is not over by then
    (["--t-max", "1e-300"], BAD, "--t-max"),
    # options another model would ignore: every model-specific option with every other model
    *[([*model, opt, "1e3"], BAD, opt)
      for model, opts in (
          (["--model", "linear"], ("--youngs", "--poisson", "--k1", "--kp", "--kc", "--phi-f")),
          (_HERTZ, ("--stiffness", "--contact-time", "--k1", "--kp", "--kc", "--phi-f")),
          (_PLASTIC, ("--restitution", "--stiffness", "--contact-time", "--youngs",
                      "--poisson")))
      for opt in opts],
    ([*_PLASTIC, "--clip", "attractive"], BAD, "--clip"),
    (["--tangential", "linear"], BAD, "--tangential"),            # no friction, no spring
    (["--tangential-ratio", "3"], BAD, "--tangential-ratio"),
    ([*_HERTZ, "--friction", "0.3", "--tangential-ratio", "3"], BAD, "--tangential-ratio"),
    (["--tangential", "mindlin", "--friction", "0.3"], BAD, "--tangential"),
    (["--stiffness", "1e3", "--contact-time", "1e-4"], BAD, "--contact-time"),
    (["--model", "hertz"], BAD, "--youngs"),
    (["--model", "hertz", "--youngs", "7e10"], BAD, "--poisson"),
    (["--model", "plastic", "--k1", "1e3"], BAD, "--kp"),
    (["--friction", "0.3", "--method", "rk4"], BAD, "--method"),
    (["--method", "verlet"], BAD, "--method"),
    (["--model", "elastic"], BAD, "--model"),
    (["--target", "floor"], BAD, "--target"),
    # output paths, checked before the run
    (["--plot", "{dir}"], BAD, "--plot"),
    (["--plot", "{dir}/out.txt"], BAD, "--plot"),
    (["--plot", "{dir}/out"], BAD, "--plot"),
    (["--plot", "{missing}/out.png"], BAD, "--plot"),
    (["--plot", "{file}/out.png"], BAD, "--plot"),
    (["--plot", "{ro}/out.png"], BAD, "--plot"),
    # budgets: refused before the run starts
    (["--dt", "1e-12"], BAD, "--max-memory"),
    (["--dt", "1e-15"], BAD, "--max-memory"),
    (["--gap", "1"], BAD, "--max-seconds"),
    (["--gap", "1e6"], BAD, "--gap"),                  # 1e6 m apart: the overlap is round-off
    (["--t-max", "1e3"], BAD, "--max-"),
    (["--dt", "1e-7", "--max-seconds", "0.01"], BAD, "--max-seconds"),
    # unphysical results: forward Euler inflates an elastic impact to e > 1
    (["--restitution", "1", "--method", "forward_euler"], DIVERGED, "--dt"),
]

FIGURES = [
    (["--out", "{file}"], BAD, "--out"),
    (["--out", "{missing}/figs"], BAD, "--out"),
    (["--out", "{file}/figs"], BAD, "--out"),
    (["--out", "{ro}/figs"], BAD, "--out"),
    (["--out", "{ro}"], BAD, "--out"),
    (["--out", ""], BAD, "--out"),
    (["--out", "{dir}", "--only", "nope.png"], BAD, "--only"),
    (["--out", "{dir}", "--only", "fd_convergence.png", "nope.csv"], BAD, "--only"),
    (["--only"], BAD, "--only"),
    (["--fast", "yes"], BAD, "yes"),
    (["--nope"], BAD, "--nope"),
]

CHECK = [
    (["{missing}/a.ipynb"], BAD, "NOTEBOOK"),
    (["{dir}"], BAD, "NOTEBOOK"),
    (["{nb}", "--timeout", "abc"], BAD, "--timeout"),
    (["{nb}", "--timeout", "nan"], BAD, "--timeout"),
    (["{nb}", "--timeout", "inf"], BAD, "--timeout"),
    (["{nb}", "--timeout", "-1"], BAD, "--timeout"),
    (["{nb}", "--timeout", "0"], BAD, "--timeout"),
    (["{nb}", "--jobs", "0"], BAD, "--jobs"),
    (["{nb}", "--jobs", "two"], BAD, "--jobs"),
    (["{nb}", "--lesson", "3"], BAD, "--lesson"),
    (["{nb}", "--hint-cost", "-1"], BAD, "--hint-cost"),
    (["{nb}", "--hint-cost", "nan"], BAD, "--hint-cost"),
    (["{nb}", "--checks", "{missing}/checks.py"], BAD, "--checks"),
    (["{nb}", "--format", "xml"], BAD, "--format"),
]

GRADE = [
    (["{missing}/a.ipynb"], BAD, "NOTEBOOK"),
    (["{empty}"], BAD, "NOTEBOOK"),
    (["{nb}", "--report", "{dir}"], BAD, "--report"),
    (["{nb}", "--report", "{missing}/r.csv"], BAD, "--report"),
    (["{nb}", "--report", "{ro}/r.csv"], BAD, "--report"),
    (["{nb}", "--report", "{file}/r.csv"], BAD, "--report"),
    (["{nb}", "--gradebook", "{dir}"], BAD, "--gradebook"),
    (["{nb}", "--report", "{dir}/r.csv", "--gradebook", "{dir}/r.csv"], BAD, "--gradebook"),
    (["{nb}", "--feedback", "{file}"], BAD, "--feedback"),
    (["{nb}", "--feedback", "{missing}/fb"], BAD, "--feedback"),
    (["{nb}", "--feedback", "{ro}"], BAD, "--feedback"),
    (["{nb}", "--jobs", "-1"], BAD, "--jobs"),
    (["{nb}", "--timeout", "nan"], BAD, "--timeout"),
    (["{nb}", "--hint-cost", "inf"], BAD, "--hint-cost"),
    (["{nb}", "--format", "csv"], BAD, "--format"),
]

RELEASE = [
    (["{missing}", "--out", "{dir}/student"], BAD, "LESSONS_DIR"),
    (["{empty}", "--out", "{dir}/student"], BAD, "LESSONS_DIR"),
    (["{lessons}", "--out", "{file}"], BAD, "--out"),
    (["{lessons}", "--out", "{missing}/student"], BAD, "--out"),
    (["{lessons}", "--out", "{file}/student"], BAD, "--out"),
    (["{lessons}", "--out", "{ro}/student"], BAD, "--out"),
    (["{lessons}", "--out", "{ro}"], BAD, "--out"),
    (["{lessons}", "--out", "{lessons}"], BAD, "--out"),
    (["{lessons}", "--out", ""], BAD, "--out"),
    (["{lessons}"], BAD, "--out"),
    (["{lessons}", "--out", "{dir}", "--nope"], BAD, "--nope"),
]

RUN = [
    # unknown scene or preset, a missing scene
    (["drum"], BAD, "SCENE"),
    ([], BAD, "SCENE"),
    (["decline", "--preset", "damp"], BAD, "--preset"),
    # an incline or a belt speed that is not a number, NaN, inf, or out of range
    *[([scene, opt, v], BAD, opt) for scene, opt in (("decline", "--incline"),
                                                     ("belt", "--belt-speed"),
                                                     ("hopper", "--outlet"))
      for v in ("abc", "nan", "inf", "-inf")],
    (["decline", "--incline", "75"], BAD, "--incline"),          # outside (0, 60) deg
    (["decline", "--incline", "0"], BAD, "--incline"),
    (["decline", "--incline", "-20"], BAD, "--incline"),
    (["belt", "--belt-speed", "fast"], BAD, "--belt-speed"),
    (["belt", "--belt-speed", "0"], BAD, "--belt-speed"),          # outside (0, 20] m/s
    (["belt", "--belt-speed", "50"], BAD, "--belt-speed"),
    (["hopper", "--outlet", "-0.01"], BAD, "--outlet"),
    (["hopper", "--outlet", "1"], BAD, "--outlet"),                # wider than the bin
    # particles, time, dimension, seed
    (["decline", "--n", "0"], BAD, "--n"),
    (["decline", "--n", "1.5"], BAD, "--n"),
    (["decline", "--n", "100000000"], BAD, "--n"),                 # a feed out of all size
    (["hopper", "--n", "100000000"], BAD, "--max-memory"),
    (["decline", "--t-end", "1e6"], BAD, "--max-seconds"),         # out of proportion
    (["decline", "--n", "100", "--max-seconds", "1"], BAD, "--max-seconds"),
    (["decline", "--t-end", "0"], BAD, "--t-end"),
    (["decline", "--t-end", "nan"], BAD, "--t-end"),
    (["decline", "--dim", "4"], BAD, "--dim"),
    (["decline", "--seed", "-1"], BAD, "--seed"),
    (["decline", "--seed", "x"], BAD, "--seed"),
    # output folders, checked before the run
    (["decline", "--out", "{file}"], BAD, "--out"),
    (["decline", "--out", "{missing}/run"], BAD, "--out"),
    (["decline", "--out", "{file}/run"], BAD, "--out"),
    (["decline", "--out", "{ro}/run"], BAD, "--out"),
    (["decline", "--out", ""], BAD, "--out"),
    # options the scene does not use
    (["belt", "--incline", "20"], BAD, "--incline"),
    (["hopper", "--incline", "20"], BAD, "--incline"),
    (["decline", "--belt-speed", "2"], BAD, "--belt-speed"),
    (["hopper", "--belt-speed", "2"], BAD, "--belt-speed"),
    (["decline", "--outlet", "0.01"], BAD, "--outlet"),
    (["belt", "--outlet", "0.01"], BAD, "--outlet"),
    # the command's own options
    (["decline", "--format", "xml"], BAD, "--format"),
    (["decline", "--max-seconds", "0"], BAD, "--max-seconds"),
    (["decline", "--max-memory", "nan"], BAD, "--max-memory"),
    (["decline", "--animate", "yes"], BAD, "yes"),
    (["decline", "--nope"], BAD, "--nope"),
]

EXPORT = [
    # the engine, the scene, the options of dem-edu run
    (["gromacs", "decline", "--out", "{dir}"], BAD, "ENGINE"),
    (["lammps", "drum", "--out", "{dir}"], BAD, "SCENE"),
    (["lammps", "decline"], BAD, "--out"),
    (["lammps", "decline", "--preset", "damp", "--out", "{dir}"], BAD, "--preset"),
    (["lammps", "decline", "--incline", "75", "--out", "{dir}"], BAD, "--incline"),
    (["lammps", "hopper", "--incline", "20", "--out", "{dir}"], BAD, "--incline"),
    (["lammps", "decline", "--n", "0", "--out", "{dir}"], BAD, "--n"),
    (["lammps", "decline", "--n", "100000000", "--out", "{dir}"], BAD, "--n"),
    (["lammps", "decline", "--spread", "nan", "--out", "{dir}"], BAD, "--spread"),
    (["lammps", "decline", "--spread", "1.5", "--out", "{dir}"], BAD, "--spread"),
    (["lammps", "decline", "--spread", "0", "--every", "0", "--out", "{dir}"], BAD, "--every"),
    (["lammps", "decline", "--spread", "0", "--every", "x", "--out", "{dir}"], BAD, "--every"),
    # parts LAMMPS cannot express, refused by name before anything is written
    (["lammps", "decline", "--out", "{dir}"], BAD, "--spread"),             # k per pair
    (["lammps", "decline", "--preset", "wet", "--spread", "0", "--out", "{dir}"], BAD,
     "LiquidBridge"),
    (["lammps", "belt", "--spread", "0", "--out", "{dir}"], BAD, "moving finite plane"),
    # output folders
    (["lammps", "decline", "--spread", "0", "--out", "{file}"], BAD, "--out"),
    (["lammps", "decline", "--spread", "0", "--out", "{missing}/run"], BAD, "--out"),
    (["lammps", "decline", "--spread", "0", "--out", "{ro}/run"], BAD, "--out"),
    (["lammps", "decline", "--spread", "0", "--out", ""], BAD, "--out"),
]

TABLE = {
    "tables pendulum": PENDULUM, "tables heat": HEAT, "collide": COLLIDE,
    "figures": FIGURES, "check": CHECK, "grade": GRADE, "release": RELEASE, "run": RUN,
    "export": EXPORT,
}
CASES = [(command, argv, code, flag) for command, rows in TABLE.items()
         for argv, code, flag in rows]


def _read_only_folder(base: Path) -> Path | None:
    """A folder nothing can be written in: /sys for the superuser (its permission bits do not
    stop root), a 0o500 folder otherwise; None where neither holds."""
    import tempfile

    candidates = [Path("/sys")] if os.geteuid() == 0 else []
    locked = base / "locked"
    locked.mkdir(exist_ok=True)
    locked.chmod(0o500)
    candidates.append(locked)
    for folder in candidates:
        try:
            with tempfile.TemporaryFile(dir=folder):
                pass
        except OSError:
            return folder
    return None


def _fill(argv: list[str], base: Path) -> list[str]:
    places = {"{file}": base / "a_file.txt", "{dir}": base / "out",
              "{missing}": base / "no" / "such", "{empty}": base / "empty", "{lessons}": LESSONS,
              "{nb}": NOTEBOOK}
    places["{file}"].write_text("x")
    places["{dir}"].mkdir(exist_ok=True)
    places["{empty}"].mkdir(exist_ok=True)
    out = []
    for arg in argv:
        if "{ro}" in arg:
            ro = _read_only_folder(base)
            if ro is None:
                pytest.skip("no folder here refuses writes")
            arg = arg.replace("{ro}", str(ro))
        for key, value in places.items():
            arg = arg.replace(key, str(value))
        out.append(arg)
    return out


def _argv(command: str, argv: list[str]) -> list[str]:
    return [*command.split(), *argv]


@pytest.mark.parametrize("command, argv, code, flag", CASES,
                         ids=[f"{c}:{' '.join(a)}" for c, a, _, _ in CASES])
def test_bad_input_is_one_line_naming_the_option(capsys, tmp_path, monkeypatch, command, argv,
                                                 code, flag):
    monkeypatch.chdir(tmp_path)                       # a mistaken write lands here, not in the repo
    got = cli.main(_argv(command, _fill(argv, tmp_path)))
    out, err = capsys.readouterr()
    assert got == code, err
    assert out == "" and "Traceback" not in err
    assert err.count("\n") == 1 and err.startswith("dem-edu: error: "), err
    assert flag in err, err
    assert not (tmp_path / "no").exists()             # nothing created for a refused path


def test_every_command_has_at_least_ten_bad_inputs():
    commands = {name for name in cli.build_parser()._subparsers._group_actions[0].choices}
    assert commands == {"tables", "figures", "collide", "check", "grade", "release", "run",
                        "export"}
    for name, rows in TABLE.items():
        assert len(rows) >= 10, name
    assert len(COLLIDE) >= 100


# -- the error layer ------------------------------------------------------------------------------

def test_an_unexpected_exception_is_one_line_with_status_1(capsys, monkeypatch):
    def broken(**kwargs):
        raise RuntimeError("a bug\nover two lines")

    monkeypatch.setattr("dem_edu.tables.pendulum_table", broken)
    monkeypatch.delenv("DEM_EDU_DEBUG", raising=False)
    assert cli.main(["tables", "pendulum"]) == 1
    err = capsys.readouterr().err
    assert err == ("dem-edu: internal error: RuntimeError: a bug over two lines (set "
                   "DEM_EDU_DEBUG=1 for the traceback)\n")
    monkeypatch.setenv("DEM_EDU_DEBUG", "1")
    with pytest.raises(RuntimeError, match="a bug"):
        cli.main(["tables", "pendulum"])


def test_ctrl_c_is_one_line_with_status_130(capsys, monkeypatch):
    def interrupted(**kwargs):
        raise KeyboardInterrupt

    monkeypatch.setattr("dem_edu.tables.heat_table", interrupted)
    assert cli.main(["tables", "heat"]) == 130
    assert capsys.readouterr().err.count("\n") == 1


def test_a_warning_during_a_failed_command_does_not_add_a_line(capsys, monkeypatch):
    import warnings

    def warns_then_fails(**kwargs):
        warnings.warn("something odd", RuntimeWarning, stacklevel=1)
        raise ValueError("dt = 5 is not allowed: for the test")

    monkeypatch.setattr("dem_edu.tables.pendulum_table", warns_then_fails)
    assert cli.main(["tables", "pendulum"]) == 2
    assert capsys.readouterr().err == "dem-edu: error: --dt = 5 is not allowed: for the test\n"


def test_translation_replaces_names_not_words():
    flags = {"dt": "--dt", "t_max": "--t-max", "radius": "--radius", "k1": "--k1"}
    text = cli.translate("dt = 2 gives dt/dt_crit = 3; the radius 1 m; radius = 1; k1 > 0 and "
                         "t_max, pass allow_coarse=True", flags)
    assert text == ("--dt = 2 gives dt/dt_crit = 3; the radius 1 m; --radius = 1; --k1 > 0 "
                    "and --t-max, pass --allow-coarse")


def _run(*argv, timeout=120, **kw):
    env = dict(os.environ)
    env.pop("DEM_EDU_DEBUG", None)
    return subprocess.run([sys.executable, "-m", "dem_edu.cli", *argv], capture_output=True,
                          text=True, timeout=timeout, env=env, **kw)


@pytest.mark.parametrize("argv, code, flag", [
    (["tables", "pendulum", "--dt", "1e300"], DIVERGED, "--dt"),
    (["tables", "heat", "--levels", "100000000"], BAD, "--max-memory"),
    (["collide", "--dt", "1e-12"], BAD, "--max-memory"),
    (["collide", "--model", "linear", "--k1", "100"], BAD, "--k1"),
    (["figures", "--out", __file__], BAD, "--out"),
])
def test_process_exit_status_and_one_line(argv, code, flag):
    proc = _run(*argv)
    assert proc.returncode == code, proc.stderr
    assert proc.stdout == "" and "Traceback" not in proc.stderr
    assert proc.stderr.count("\n") == 1 and flag in proc.stderr


def test_process_interrupted_exits_130():
    # a 20-second table, interrupted after it has started: one line, status 130
    proc = subprocess.Popen([sys.executable, "-m", "dem_edu.cli", "tables", "pendulum",
                             "--rows", "5000000", "--max-seconds", "600",
                             "--max-memory", "1"], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    time.sleep(3.0)
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130 and out == "" and err.count("\n") == 1, err


# -- the API: NaN in, an error out; every result physical or an error ----------------------------

NAN = float("nan")


@pytest.mark.parametrize("call, name", [
    (lambda: heat.analytical([NAN, 1.0], [10.0], [0, 5, 10], [20, 100, 20]), "x"),
    (lambda: heat.analytical([1.0], [10.0], [0, NAN, 10], [20, 100, 20]), "x0"),
    (lambda: heat.analytical([1.0], [10.0], [0, 5, 10], [20, math.inf, 20]), "T0"),
    (lambda: heat.analytical([1.0], [NAN], [0, 5, 10], [20, 100, 20]), "t"),
    (lambda: heat.initial_profile([0.0, NAN, 10.0]), "x"),
    (lambda: heat.ftcs(T_c=NAN), "T_c"),
    (lambda: heat.work_precision(dxs=(NAN,)), "dxs"),
    (lambda: pendulum.energy(NAN, 0.0), "theta"),
    (lambda: pendulum.energy(0.1, [0.0, math.inf]), "omega"),
    (lambda: pendulum.energy(0.1, 1e200), "omega"),             # overflows: refused too
    (lambda: pendulum.angular_acceleration([0.1, NAN]), "theta"),
    (lambda: pendulum.exact_solution([0.0, NAN]), "t"),
    (lambda: pendulum.simulate(NAN, 10), "dt"),
    (lambda: integrate(lambda x, v, t: -x, [1.0, NAN], [0.0, 0.0], 0.1, 5), "x0"),
])
def test_nan_and_inf_inputs_are_refused_by_name(call, name):
    with pytest.raises(ValueError, match=rf"^{name}(\[[\d, ]+\])? = "):
        call()


def test_ftcs_overflow_is_an_error_not_inf():
    # stable alpha = 0.05, but T_c = 1e308: the sums of eq. (5) overflow double precision
    with pytest.raises(SimulationDiverged, match="step 1 .*too large") as info:
        heat.ftcs(T_c=1e308)
    assert info.value.step == 1


def test_a_collision_cut_short_is_an_error_naming_t_max():
    model = collision_model("linear", radius=1e-3, density=2500.0, restitution=0.95)
    with pytest.raises(ValueError, match=r"^t_max = 1e-12 s is too short: the contact did "
                                         r"not end"):
        collide(model, radius=1e-3, density=2500.0, speed=1.0, t_max=1e-12)


@pytest.mark.parametrize("kwargs, name", [
    (dict(speed=1e10), "speed"), (dict(speed=1e-300), "speed"), (dict(speed=NAN), "speed"),
    (dict(spin=math.inf), "spin"), (dict(gap=NAN), "gap"), (dict(angle=NAN), "angle"),
    (dict(radius=NAN), "radius"), (dict(dt=NAN), "dt"), (dict(t_max=-1.0), "t_max"),
])
def test_collide_refuses_nonsense_by_name(kwargs, name):
    model = collision_model("linear", radius=1e-3, density=2500.0)
    args = dict(radius=1e-3, density=2500.0, speed=1.0) | kwargs
    with pytest.raises(ValueError, match=rf"^{name} = "):
        collide(model, **args)


def test_a_stiff_or_fast_contact_is_refused_not_reported_as_e_minus_one():
    stiff = collision_model("linear", radius=1e-3, density=2500.0, stiffness=1e300)
    with pytest.raises(ValueError, match="round-off"):
        collide(stiff, radius=1e-3, density=2500.0, speed=1.0)
    with pytest.raises(ValueError, match="^stiffness = 1e[+]?300.*round-off"):
        collision_model("linear", radius=1e-3, density=2500.0, stiffness=1e300, speed=2.0)
    soft = collision_model("linear", radius=1e-3, density=2500.0)
    with pytest.raises(ValueError, match="pass through"):
        collide(soft, radius=1e-3, density=2500.0, speed=1e5)


def test_every_returned_restitution_is_physical():
    # resolved impacts at several speeds and both targets: e in [0, 1], t_c > 0, delta < a
    model = collision_model("linear", radius=1e-3, density=2500.0, restitution=0.7)
    for speed in (1e-6, 1e-3, 1.0, 5.0):
        for target in ("sphere", "wall"):
            res = collide(model, target=target, radius=1e-3, density=2500.0, speed=speed)
            assert 0.0 <= res.restitution <= 1.0 and res.contact_time > 0.0
            assert 0.0 < res.max_overlap < 1e-3 and res.ended


# Each estimate, from the constants next to each kernel, is over its default budget (2 GiB,
# 60 s), so none of these starts: 3 x 1e8 x 8 B = 2.4 GB; 1e7 x 10.2 us = 102 s; 8 x 1e8 x 11 B;
# 8 x 1e10 B; 8 x 3 x 4000 x 20000 B = 1.9 GB + 8 x 20000 x 4000 B; 3 repeats x (150000 +
# 60000 + 33334) steps x 150 us = 110 s; 3 x 1e6 x 1000 x 8 B; 2e8 steps x 4 KiB;
# 250100 steps x 0.5 ms = 125 s.
@pytest.mark.parametrize("call, budget", [
    (lambda b: pendulum.simulate(1e-3, 10**8, budget=b), "memory"),
    (lambda b: pendulum.seed_table(rows=10**7, budget=b), "seconds"),
    (lambda b: heat.ftcs(nt=10**8, budget=b), "memory"),
    (lambda b: heat.grid(10.0, 1e-9, budget=b), "memory"),
    (lambda b: heat.analytical([1.0] * 4000, [1.0] * 4000, [0, 5, 10], [20, 100, 20],
                               n_terms=20000, budget=b), "memory"),
    (lambda b: heat.work_precision(dxs=(1 / 100,), budget=b), "seconds"),
    (lambda b: integrate(lambda x, v, t: -x, [1.0] * 1000, [0.0] * 1000, 0.1, 10**6,
                         budget=b), "memory"),
    (lambda b: collide(collision_model("linear", radius=1e-3, density=2500.0), radius=1e-3,
                       density=2500.0, speed=1.0, dt=1e-12, budget=b), "memory"),
    (lambda b: collide(collision_model("linear", radius=1e-3, density=2500.0), radius=1e-3,
                       density=2500.0, speed=1.0, gap=1.0, budget=b), "seconds"),
    # 4e7 steps of dt = 25 s x 11 points x 8 B = 3.5 GB; 1e6 x 5 points x 100 us = 500 s;
    # 5 methods x 3 x 1e8 x 8 B; the modes of a 31 x 11 run against a 1 kB budget
    (lambda b: heat.six_cases(t_final=1e9, budget=b), "memory"),
    (lambda b: stability_curves(np.linspace(0.0, 3.0, 10**6), budget=b), "seconds"),
    (lambda b: energy_history(n_steps=10**8, budget=b), "memory"),
    (lambda b: heat.mode_amplitudes(heat.ftcs(), budget=b or Budget(memory=1000.0)), "memory"),
])
def test_api_budget_refusal_names_the_keyword(call, budget):
    with pytest.raises(BudgetExceeded) as info:
        call(None)
    exc = info.value
    assert exc.budget == budget and exc.estimate > exc.limit and exc.keyword == "budget"
    assert f"budget=Budget({budget}=" in str(exc)


def test_api_output_folders_are_checked_before_any_work(tmp_path):
    from dem_edu.figures import generate
    from dem_edu.grading.release import release

    file = tmp_path / "a_file"
    file.write_text("x")
    with pytest.raises(ValueError, match="^out = .*existing file"):
        next(generate(file, fast=True))
    with pytest.raises(ValueError, match="^out = .*does not exist"):
        next(generate(tmp_path / "no" / "figs", fast=True))
    with pytest.raises(ValueError, match="^--out = .*existing file"):
        release(LESSONS, file)
    assert not (tmp_path / "no").exists() and file.read_text() == "x"


def test_a_raised_budget_lets_the_run_through():
    # 200000 rows are estimated at 200000 x 10.2 us = 2 s: over a 1 s budget, under 10 s
    small = pendulum.seed_table(rows=10, budget=Budget(seconds=1.0))
    assert small.theta.shape == (10,)
    with pytest.raises(BudgetExceeded):
        pendulum.seed_table(rows=200_000, budget=Budget(seconds=1.0))
    assert pendulum.seed_table(rows=200_000, budget=Budget(seconds=10.0)).theta.size == 200_000


# -- the record: every row, timed, per command ----------------------------------------------------

def summary() -> dict[str, dict[str, int]]:
    """Run every row of the table in-process; per command: tried, tracebacks, runs past a
    minute, zero exits (nonsense accepted), one-line-naming-the-option failures."""
    import contextlib
    import io
    import tempfile

    counts = {}
    for command, rows in TABLE.items():
        c = dict(tried=0, tracebacks=0, past_a_minute=0, exit_0=0, wrong=0, slowest=0.0)
        for argv, code, flag in rows:
            with tempfile.TemporaryDirectory() as tmp, contextlib.chdir(tmp):
                try:
                    args = _argv(command, _fill(argv, Path(tmp)))
                except pytest.skip.Exception:
                    continue
                err = io.StringIO()
                start = time.perf_counter()
                with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
                    try:
                        got = cli.main(args)
                    except BaseException:      # noqa: BLE001 - counted, not raised
                        got = None
                seconds = time.perf_counter() - start
            text = err.getvalue()
            c["tried"] += 1
            c["tracebacks"] += got is None or "Traceback" in text
            c["past_a_minute"] += seconds > 60.0
            c["exit_0"] += got == 0
            c["wrong"] += not (got == code and text.count("\n") == 1 and flag in text)
            c["slowest"] = max(c["slowest"], seconds)
        counts[command] = c
    return counts


if __name__ == "__main__":   # python tests/test_cli_bad_input.py
    for name, c in summary().items():
        print(f"{name:16s} {c['tried']:3d} tried, {c['tracebacks']} tracebacks, "
              f"{c['past_a_minute']} past a minute, {c['exit_0']} nonsense with exit 0, "
              f"{c['wrong']} not one line naming the option; slowest {c['slowest']:.2f} s")
