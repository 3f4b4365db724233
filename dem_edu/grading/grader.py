"""Grade submissions: find the checks from the notebook's ids, run, judge in this process.

:func:`grade_notebooks` grades a class (a small thread pool, each worker driving child
processes), :func:`grade_notebook` one submission, :func:`grade_source` one exercise cell, and
:func:`check` is what a student calls in the notebook. None of them raises for anything a
submission contains: a broken submission scores zero with the reason.
"""

from __future__ import annotations

import ast
import inspect
import linecache
import math
import os
import re
import sys
import textwrap
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor

from dem_edu.grading.checks import CheckResult, Exercise
from dem_edu.grading.codec import CodecError, decode, encode
from dem_edu.grading.notebook import (
    Notebook,
    NotebookError,
    function_name,
    read_notebook,
    runnable_source,
)
from dem_edu.grading.parsing import parse
from dem_edu.grading.registry import GraderError, LessonChecks, NoChecks, load_lesson
from dem_edu.grading.report import SubmissionResult
from dem_edu.grading.safe import safe_line
from dem_edu.grading.sandbox import protections_note, run_calls
from dem_edu.grading.student import format_check

__all__ = ["COMMON_ALIASES", "check", "default_jobs", "explain_name_error", "grade_notebook",
           "grade_notebooks", "grade_source", "hint_deductions", "note_protections"]

#: names a notebook usually imports: a NameError for one of them is explained even when the
#: notebook defining it is not at hand (the in-notebook ``check``)
COMMON_ALIASES = {"np": "import numpy as np", "plt": "import matplotlib.pyplot as plt",
                  "math": "import math", "sp": "import sympy as sp", "pd": "import pandas as pd",
                  "scipy": "import scipy", "mpl": "import matplotlib as mpl",
                  "Figure": "from matplotlib.figure import Figure"}
_NAME_ERROR = re.compile(r"NameError: name '([A-Za-z_][A-Za-z0-9_]*)' is not defined")


def explain_name_error(message: str, names: Mapping[str, str] | None = None) -> str:
    """``message`` in one line saying why a name is missing when the grader runs only the
    exercise and setup cells: if it reports a ``NameError`` for a name bound in another cell
    of the notebook (``names``: name -> the import binding it, or ``""``) or a common module
    alias (np, plt...). Other messages are returned unchanged.

    >>> explain_name_error("NameError: name 'np' is not defined (line 3 of the exercise cell)")
    "name 'np' is not defined (line 3 of the exercise cell): the grader runs only the exercise \
cells and cells tagged setup; import np inside the exercise (import numpy as np) or tag the \
import cell 'setup'"
    """
    m = _NAME_ERROR.search(message or "")
    if m is None:
        return message
    name = m.group(1)
    names = names or {}
    if name not in names and name not in COMMON_ALIASES:
        return message
    how = names.get(name) or COMMON_ALIASES.get(name, "")
    rest = message[m.end():].strip()
    where = f" {rest}" if rest.startswith("(") else ""
    if how:
        todo = f"import {name} inside the exercise ({how}) or tag the import cell 'setup'"
    else:
        todo = f"define {name} inside the exercise or tag the cell that defines it 'setup'"
    return (f"name '{name}' is not defined{where}: the grader runs only the exercise cells and "
            f"cells tagged setup; {todo}")


def default_jobs() -> int:
    """Worker count for a class: the CPUs this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not on Linux
        return max(1, os.cpu_count() or 1)


def grade_source(exercise: Exercise, source: str, function: str | None = None,
                 timeout: float | None = None, *, setup: Sequence[tuple[int, str]] = (),
                 names: Mapping[str, str] | None = None
                 ) -> tuple[list[CheckResult], list[str]]:
    """Run one exercise cell's ``source`` in a child (after the ``setup`` cells: (cell number,
    source)) and judge it here. ``names``: the names bound in the notebook's other cells, to
    explain a ``NameError`` (:func:`explain_name_error`).

    Returns the check results and the grader errors (empty unless the grader itself failed).
    """
    try:
        source = runnable_source(source)
        name = function or function_name(source, prefer=exercise.id.split(".", 1)[1])
    except NotebookError as exc:
        return exercise.fail_all(str(exc)), []
    outcome = run_calls(exercise.id, source, name, exercise.calls, exercise.hidden,
                        timeout if timeout is not None else exercise.timeout,
                        setup=setup, traced=exercise.traced_calls,
                        watched=exercise.watched_calls)
    if outcome.grader_error:
        return exercise.fail_all(f"not graded: {outcome.grader_error}"), [outcome.grader_error]
    errors = {k: explain_name_error(v, names) for k, v in outcome.errors.items()}
    return exercise.judge(outcome.values, errors, outcome.lines, outcome.changed), []


def hint_deductions(nb: Notebook, exercises: Sequence[Exercise],
                    results: Sequence[CheckResult], cost: float | None = None
                    ) -> list[CheckResult]:
    """One row ``NN.name/hints`` per exercise whose hints were shown in ``nb`` (counted from
    the hint outputs left in the cells), when hints cost points: ``cost`` per hint (default:
    the notebook's ``dem_edu.hint_cost``), never taking an exercise below 0. The row has
    ``max_points`` 0 and negative ``points``."""
    cost = nb.hint_cost() if cost is None else cost
    if not cost > 0:
        return []
    shown = nb.hints_shown()
    rows = []
    for ex in exercises:
        numbers = {k for k in shown.get(ex.id, ()) if 1 <= k <= len(ex.hints)}
        if not numbers:
            continue
        earned = sum(r.points for r in results if r.id.startswith(ex.id + "/"))
        deduct = min(cost * len(numbers), max(earned, 0.0))
        plural = "s" if len(numbers) != 1 else ""
        rows.append(CheckResult(f"{ex.id}/hints", -deduct, 0, True,
                                f"{len(numbers)} hint{plural} shown at {cost:g} point"
                                f"{'s' if cost != 1 else ''} each: -{deduct:g}"
                                + (" (the exercise cannot go below 0)"
                                   if deduct < cost * len(numbers) else "")))
    return rows


def _whole(checks: LessonChecks, reason: str) -> tuple[CheckResult, ...]:
    return tuple(r for ex in checks.exercises.values() for r in ex.fail_all(reason))


def _submission_row(reason: str) -> tuple[CheckResult, ...]:
    return (CheckResult("submission", 0, 0, False, reason),)


def _plan(path: str, lesson: str | None, checks: dict[str, LessonChecks]):
    """Read one submission: ``(lesson, LessonChecks | None, Notebook | None, reason)``."""
    try:
        nb: Notebook | None = read_notebook(path)
        reason = ""
    except NotebookError as exc:
        nb, reason = None, str(exc)
    use = lesson or (nb.lesson if nb else None)
    if use is None:
        return "", None, nb, reason or (f"{path}: the notebook has no lesson id (metadata "
                                        f"dem_edu.lesson); pass --lesson NN to grade it")
    if use not in checks:
        try:
            checks[use] = load_lesson(use)
        except NoChecks as exc:
            return use, None, nb, reason or str(exc)
    return use, checks[use], nb, reason


_NOTED: list[str] = []


def _say_stderr(note: str) -> None:
    print(f"dem-edu: note: {note}", file=sys.stderr, flush=True)


def note_protections(say: Callable[[str], None] | None = _say_stderr) -> str | None:
    """The protections grading lacks here (:func:`dem_edu.grading.sandbox.protections_note`;
    None inside the sandbox), handed to ``say`` once per process: by default a line on stderr,
    which the pytest plugin replaces by its summary (``say=None``). With
    ``DEM_EDU_SANDBOX=required`` and no sandbox, a :class:`GraderError`."""
    if _NOTED:
        return _NOTED[0] or None
    try:
        note = protections_note()
    except RuntimeError as exc:
        raise GraderError(str(exc)) from None
    _NOTED.append(note or "")
    if note and say is not None:
        say(note)
    return note


def grade_notebooks(paths: Sequence[str | os.PathLike], *, lesson: str | None = None,
                    timeout: float | None = None, jobs: int | None = None,
                    only: Sequence[str] | None = None,
                    progress: Callable[[SubmissionResult], None] | None = None,
                    hint_cost: float | None = None) -> list[SubmissionResult]:
    """Grade every notebook in ``paths`` (in that order) and return one result each.

    ``lesson`` forces the lesson (else each notebook's metadata decides; an unreadable
    submission takes the lesson the others agree on); ``timeout`` [s] overrides every
    exercise's time limit; ``jobs`` is the number of workers (default: the CPUs available);
    ``only`` restricts grading to these exercise ids; ``hint_cost`` [points per hint shown]
    replaces each notebook's ``dem_edu.hint_cost``. Raises :class:`GraderError` only for a
    broken check module (or a sandbox required but unavailable). Says once per process which
    protections are missing where the sandbox is unavailable.
    """
    if hint_cost is not None and (isinstance(hint_cost, bool) or
                                  not isinstance(hint_cost, (int, float)) or
                                  not (0 <= hint_cost < math.inf)):
        raise ValueError(f"hint_cost = {hint_cost!r} must be a number of points >= 0")
    note_protections()
    paths = [str(p) for p in paths]
    checks: dict[str, LessonChecks] = {}
    plans = [_plan(p, lesson, checks) for p in paths]
    found = {p[0] for p in plans if p[2] is not None and p[0]}
    if lesson is None and len(found) == 1:   # an unreadable file of a one-lesson class
        agreed = found.pop()
        plans = [_plan(p, agreed, checks) if plan[2] is None else plan
                 for p, plan in zip(paths, plans, strict=True)]

    tasks = []   # (submission index, exercise, source or None, reason, setup, names)
    for i, (_, lc, nb, _reason) in enumerate(plans):
        if lc is None or nb is None:
            continue
        setup, names = nb.setup_cells(), nb.other_names()
        for ex in lc.exercises.values():
            if only is not None and ex.id not in only:
                continue
            cell = nb.find_exercise(ex.id)
            tasks.append((i, ex, cell.source if cell else None,
                          "" if cell else f"no exercise cell {ex.id} in the notebook (cell "
                                              f"metadata dem_edu.exercise)", setup, names))

    def work(task):
        i, ex, source, reason, setup, names = task
        if source is None:
            return i, ex.fail_all(reason), []
        try:
            return (i, *grade_source(ex, source, timeout=timeout, setup=setup, names=names))
        except Exception as exc:  # noqa: BLE001 - a grader fault must not stop the class
            msg = f"grader error while grading {ex.id}: {type(exc).__name__}: {exc}"
            return i, ex.fail_all(msg), [msg]

    per: dict[int, list] = {i: [] for i in range(len(paths))}
    errors: dict[int, list[str]] = {i: [] for i in range(len(paths))}
    workers = max(1, min(jobs or default_jobs(), len(tasks) or 1))
    with ThreadPoolExecutor(max_workers=workers) as pool:
        for i, results, errs in pool.map(work, tasks):
            per[i].extend(results)
            errors[i].extend(errs)

    out = []
    for i, (use, lc, nb, reason) in enumerate(plans):
        if lc is None:
            rows = _submission_row(reason)
        elif nb is None:
            rows = _whole(lc, reason) if only is None else tuple(
                r for ex in lc.exercises.values() if ex.id in only
                for r in ex.fail_all(reason))
        else:
            graded = [ex for ex in lc.exercises.values() if only is None or ex.id in only]
            rows = tuple(per[i])
            deductions = hint_deductions(nb, graded, rows, hint_cost)
            if deductions:      # each deduction right after its exercise's checks
                after = {d.id.rsplit("/", 1)[0]: d for d in deductions}
                ordered = []
                for ex in graded:
                    ordered += [r for r in rows if r.id.startswith(ex.id + "/")]
                    if ex.id in after:
                        ordered.append(after[ex.id])
                rows = tuple(ordered)
        result = SubmissionResult(paths[i], use, rows, tuple(errors[i]))
        if progress is not None:
            progress(result)
        out.append(result)
    return out


def grade_notebook(path: str | os.PathLike, **options) -> SubmissionResult:
    """Grade one notebook (options as for :func:`grade_notebooks`)."""
    return grade_notebooks([path], **options)[0]


# -- in the notebook ---------------------------------------------------------------------------

def _is_released_stub(func, exercise_id: str) -> bool:
    """True when ``func`` is exactly the released stub of ``exercise_id``: its body (after a
    docstring) is ``from dem_edu.grading import Unsolved`` and ``raise Unsolved("<id>")``, so
    every call raises and nothing needs to run."""
    try:
        tree = parse(textwrap.dedent(inspect.getsource(func)))
    except (OSError, TypeError, SyntaxError):
        return False
    if len(tree.body) != 1 or not isinstance(tree.body[0], ast.FunctionDef):
        return False
    body = tree.body[0].body
    if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
            and isinstance(body[0].value.value, str):
        body = body[1:]
    if len(body) != 2:
        return False
    imp, rai = body
    return (isinstance(imp, ast.ImportFrom) and imp.module == "dem_edu.grading"
            and [a.name for a in imp.names] == ["Unsolved"] and imp.names[0].asname is None
            and isinstance(rai, ast.Raise) and isinstance(rai.exc, ast.Call)
            and isinstance(rai.exc.func, ast.Name) and rai.exc.func.id == "Unsolved"
            and len(rai.exc.args) == 1 and not rai.exc.keywords
            and isinstance(rai.exc.args[0], ast.Constant)
            and rai.exc.args[0].value == exercise_id)


def _function_source(func) -> str | None:
    """The code to run in the child for ``func``: its whole notebook cell, or (a function in a
    file) the file's top-level imports and the function's definition."""
    code = getattr(func, "__code__", None)
    if code is None or "<locals>" in getattr(func, "__qualname__", "<locals>"):
        return None
    filename = code.co_filename
    lines = linecache.getlines(filename)
    if not lines:
        return None
    text = "".join(lines)
    if not os.path.isfile(filename):     # a notebook cell (IPython keeps it in linecache)
        return text
    try:
        tree = parse(text)
        imports = [ast.get_source_segment(text, node) for node in tree.body
                   if isinstance(node, (ast.Import, ast.ImportFrom))]
        body = textwrap.dedent(inspect.getsource(func))
    except (SyntaxError, OSError, TypeError):
        return None
    return "\n".join([*(s for s in imports if s), body])


def _kernel_context() -> tuple[list[tuple[int, str]], dict[str, str]]:
    """In a notebook: the setup cells of the saved notebook (when the kernel knows its file:
    ``__session__``, ``__vsc_ipynb_file__`` or ``JPY_SESSION_NAME``) and the names the student
    defined in the kernel (to explain a ``NameError``)."""
    ipython = sys.modules.get("IPython")
    shell = ipython.get_ipython() if ipython is not None and \
        hasattr(ipython, "get_ipython") else None
    user_ns = getattr(shell, "user_ns", None) or {}
    names = {k: "" for k in user_ns if isinstance(k, str) and not k.startswith("_")}
    setup: list[tuple[int, str]] = []
    for candidate in (user_ns.get("__session__"), user_ns.get("__vsc_ipynb_file__"),
                      os.environ.get("JPY_SESSION_NAME")):
        if isinstance(candidate, str) and candidate.endswith(".ipynb") and \
                os.path.isfile(candidate):
            try:
                nb = read_notebook(candidate)
            except NotebookError:
                continue
            setup = nb.setup_cells()
            names.update(nb.other_names())
            break
    return setup, names


def _in_process(exercise: Exercise, func) -> list[CheckResult]:
    values, errors = {}, {}
    for name, call in exercise.calls.items():
        try:
            values[name] = decode(encode(func(*decode(encode(call.args)),
                                              **decode(encode(call.kwargs)))))
        except CodecError as exc:
            errors[name] = f"the function returned {exc}"
        except Exception as exc:  # noqa: BLE001
            errors[name] = f"{type(exc).__name__}: {exc}"
    return exercise.judge(values, errors)


def check(exercise_id: str, func, *, timeout: float | None = None) -> None:
    """Grade ``func`` as the answer to exercise ``exercise_id`` ("NN.name") and print, per
    check, pass/fail, the points and the message, then the total.

    The function's cell runs in a separate process, exactly as when the instructor grades the
    notebook (same checks, same time limits, same hidden package functions). If no checks
    exist yet for the lesson, it says so.
    """
    exercise_id = safe_line(exercise_id)
    lesson = exercise_id.split(".", 1)[0]
    try:
        checks = load_lesson(lesson)
    except NoChecks as exc:
        print(f"{exercise_id}: cannot be checked yet: {safe_line(exc)}.")
        return
    except GraderError as exc:
        print(f"{exercise_id}: the grader is broken, tell your instructor: {safe_line(exc)}")
        return
    exercise = checks.exercises.get(exercise_id)
    if exercise is None:
        print(f"{exercise_id}: lesson {lesson} has no checks for this exercise "
              f"(exercises with checks: {', '.join(checks.exercises) or 'none'}).")
        return
    if not callable(func):
        print(f"{exercise_id}: check needs your function itself, got "
              f"{safe_line(type(func).__name__)}.")
        return
    source = _function_source(func)
    note = ""
    if source is not None and _is_released_stub(func, exercise_id):
        # the released stub raises at every call: the grader's verdict is known without a
        # child process (every call fails with Unsolved), so say it at once
        reason = f"NotImplementedError: exercise {exercise_id} is not solved yet"
        results = exercise.judge({}, {name: reason for name in exercise.calls})
        note = "  (not solved yet: write your solution between ### BEGIN SOLUTION and " \
               "### END SOLUTION)"
    elif source is None:
        note = "  (run in this process: your function's source could not be found)"
        results = _in_process(exercise, func)
    else:
        setup, names = _kernel_context()
        results, errors = grade_source(exercise, source, getattr(func, "__name__", None),
                                       timeout, setup=setup, names=names)
        if errors:
            note = f"  (grader error: {errors[0]})"
    print(format_check(exercise_id, results, note), end="")
