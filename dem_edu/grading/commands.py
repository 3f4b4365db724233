"""The ``check``, ``grade`` and ``release`` subcommands of ``dem-edu``.

``dem-edu check NOTEBOOK`` prints a per-check table and the total (``--format json``: one
object); ``dem-edu grade NOTEBOOK|FOLDER... --report scores.csv --gradebook gradebook.csv
--feedback FEEDBACK_DIR`` grades a class, continuing past broken submissions (``--format
json``: a list), into a long report, a wide gradebook and one Markdown feedback file per
submission; every output path is checked before grading starts. ``dem-edu release LESSONS_DIR
--out DIR`` writes the student versions. Exit status: 0 whenever grading completed (whatever
the scores), 2 for bad usage (``ValueError``, printed by :func:`dem_edu.cli.main`), 1 for a
failure of the grader itself (a broken check module, a child process that cannot start).
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

from dem_edu.errors import require_output_file, require_output_folder
from dem_edu.grading.registry import GraderError, load_checks, register_lesson
from dem_edu.grading.safe import safe_line

__all__ = ["jobs", "register", "seconds"]

EXIT_GRADER = 1


def seconds(text: str, flag: str = "--timeout") -> float:
    """A time limit [s] given as ``flag``: a finite number > 0 (``ArgumentTypeError`` naming
    the flag otherwise; the pytest plugin reuses it for ``--dem-edu-timeout``)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{flag} = {text!r}: not a number") from None
    if not math.isfinite(value) or value <= 0:
        raise argparse.ArgumentTypeError(f"{flag} = {text}: must be a number of seconds > 0")
    return value


def jobs(text: str, flag: str = "--jobs") -> int:
    """A worker count given as ``flag``: an integer >= 1."""
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{flag} = {text!r}: not an integer") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"{flag} = {text}: must be an integer >= 1")
    return value


def _points(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"--hint-cost = {text!r}: not a number") from None
    if not math.isfinite(value) or value < 0:
        raise argparse.ArgumentTypeError(f"--hint-cost = {text}: must be a number of points "
                                         f">= 0")
    return value


def _lesson(text: str) -> str:
    if len(text) != 2 or not text.isdigit():
        raise argparse.ArgumentTypeError(f"--lesson = {text!r}: must be a two-digit lesson id "
                                         f"such as 03")
    return text


def _submissions(items: list[str]) -> list[str]:
    """Expand folders into the notebooks they hold (recursively, checkpoints skipped)."""
    out: list[str] = []
    for item in items:
        path = Path(item)
        if path.is_dir():
            found = sorted(str(p) for p in path.rglob("*.ipynb")
                           if ".ipynb_checkpoints" not in p.parts and p.is_file())
            if not found:
                raise ValueError(f"NOTEBOOK = {item!r} is a folder without any .ipynb file")
            out.extend(found)
        elif path.exists():
            out.append(item)
        else:
            raise ValueError(f"NOTEBOOK = {item!r} does not exist")
    return out


def _grader_failure(message: str) -> int:
    print(f"dem-edu: grader error: {safe_line(message)}", file=sys.stderr)
    return EXIT_GRADER


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--format", choices=["table", "json"], default="table",
                   help="output: a table for people (default) or JSON")
    p.add_argument("--timeout", type=seconds, default=None, metavar="SECONDS",
                   help="time limit per call of a student function, replacing each "
                        "exercise's own (default: the exercise's, usually 10 s)")
    p.add_argument("--lesson", type=_lesson, default=None, metavar="NN",
                   help="grade as this lesson, whatever the notebook metadata says")
    p.add_argument("--checks", default=None, metavar="FILE.py|DIR",
                   help="a module of checks (defining EXERCISES), or a folder of such "
                        "modules (one per lesson): each REPLACES the shipped "
                        "dem_edu.grading.lessonNN of its lesson; to add hidden checks to the "
                        "shipped ones, import its EXERCISES in the module and extend them")
    p.add_argument("--hint-cost", type=_points, default=None, metavar="POINTS",
                   help="points deducted per hint shown, replacing the notebook's "
                        "dem_edu.hint_cost (default: the notebook's, else 0)")


def _setup(args) -> None:
    if args.checks:
        for checks in load_checks(args.checks):
            register_lesson(checks)


def _writable_file(flag: str, value: str | None) -> None:
    """A file the command will write: refuse a folder, a missing or unwritable folder
    (:func:`dem_edu.errors.require_output_file`)."""
    if value:
        require_output_file(flag, value)


def _writable_folder(flag: str, value: str | None) -> None:
    """A folder the command will write files into (created if it does not exist;
    :func:`dem_edu.errors.require_output_folder`)."""
    if value:
        require_output_folder(flag, value)


def _cmd_check(args) -> int:
    from dem_edu.grading.grader import grade_notebook
    from dem_edu.grading.report import format_table, to_json

    if Path(args.notebook).is_dir():
        raise ValueError(f"NOTEBOOK = {args.notebook!r} is a folder; 'dem-edu grade' grades "
                         f"folders")
    [path] = _submissions([args.notebook])
    try:
        _setup(args)
        result = grade_notebook(path, lesson=args.lesson, timeout=args.timeout, jobs=args.jobs,
                                hint_cost=args.hint_cost)
    except GraderError as exc:
        return _grader_failure(str(exc))
    sys.stdout.write(to_json(result) if args.format == "json" else format_table(result))
    if result.grader_errors:
        return _grader_failure(result.grader_errors[0])
    return 0


def _cmd_grade(args) -> int:
    from dem_edu.grading.grader import grade_notebooks
    from dem_edu.grading.report import (
        format_summary,
        to_json,
        write_csv,
        write_feedback,
        write_gradebook,
    )

    paths = _submissions(args.notebooks)
    _writable_file("--report", args.report)
    _writable_file("--gradebook", args.gradebook)
    _writable_folder("--feedback", args.feedback)
    if args.report and args.gradebook and \
            Path(args.report).resolve() == Path(args.gradebook).resolve():
        raise ValueError(f"--gradebook = {args.gradebook!r} is the --report file; give two "
                         f"file names")
    progress = None
    if args.format == "table" and not args.quiet:
        def progress(r):
            print(f"graded {safe_line(r.submission)}: {r.score:g}/{r.max_score:g}",
                  file=sys.stderr, flush=True)
    try:
        _setup(args)
        results = grade_notebooks(paths, lesson=args.lesson, timeout=args.timeout,
                                  jobs=args.jobs, progress=progress, hint_cost=args.hint_cost)
    except GraderError as exc:
        return _grader_failure(str(exc))
    if args.report:
        write_csv(args.report, results)
    if args.gradebook:
        write_gradebook(args.gradebook, results)
    if args.feedback:
        write_feedback(args.feedback, results)
    sys.stdout.write(to_json(results) if args.format == "json" else format_summary(results))
    errors = [e for r in results for e in r.grader_errors]
    if errors:
        return _grader_failure(f"{len(errors)} grader error(s), the first: {errors[0]}")
    return 0


def _cmd_release(args) -> int:
    from dem_edu.grading.release import release

    for path in release(args.lessons_dir, args.out):
        print(f"wrote {path}")
    return 0


def register(sub) -> None:
    """Add ``check``, ``grade`` and ``release`` to the ``dem-edu`` subcommands."""
    p = sub.add_parser("check", help="grade one notebook and print a per-check table",
                       description="Grade one lesson notebook: the checks are chosen by the "
                                   "lesson and exercise ids in its metadata, the student code "
                                   "runs in a separate, time-limited process.")
    p.add_argument("notebook", metavar="NOTEBOOK")
    _common(p)
    p.add_argument("--jobs", type=jobs, default=None, help="exercises graded in parallel")
    p.set_defaults(func=_cmd_check)

    g = sub.add_parser("grade", help="grade a class's submissions into a CSV report",
                       description="Grade many submissions (notebooks, or folders of them, "
                                   "searched recursively), continuing past broken ones, into "
                                   "a long CSV report, a gradebook and feedback files. Bad "
                                   "output paths are refused before grading starts.")
    g.add_argument("notebooks", nargs="+", metavar="NOTEBOOK")
    g.add_argument("--report", default=None, metavar="CSV",
                   help="write the long report here (columns submission,lesson,check,points,"
                        "max_points,message; one row per submission and check), atomically")
    g.add_argument("--gradebook", default=None, metavar="CSV",
                   help="write the gradebook here: one row per submission (column "
                        "submission = the file stem), one column per exercise with its "
                        "points, and total")
    g.add_argument("--feedback", default=None, metavar="DIR",
                   help="write one Markdown feedback file per submission into this folder "
                        "(created if needed): per check PASS/FAIL, points and message, hints "
                        "deducted, total")
    _common(g)
    g.add_argument("--jobs", type=jobs, default=None,
                   help="worker processes at a time (default: the CPUs available)")
    g.add_argument("--quiet", action="store_true", help="no progress lines on stderr")
    g.set_defaults(func=_cmd_grade)

    r = sub.add_parser("release", help="write the student versions of the lessons",
                       description="Write the student version of every notebook in "
                                   "LESSONS_DIR: each solution replaced by a stub raising "
                                   "NotImplementedError, outputs stripped, all else unchanged.")
    r.add_argument("lessons_dir", metavar="LESSONS_DIR")
    r.add_argument("--out", required=True, metavar="DIR",
                   help="folder for the student versions (created if it does not exist; "
                        "checked before any notebook is read)")
    r.set_defaults(func=_cmd_release, flags={"out": "--out"})
