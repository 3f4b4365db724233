"""Helpers for the tests that prove each check can fail (``tests/test_grading_lessons.py``).

A wrong answer is a file ``tests/wrong_answers/NN/<name>.py``: a whole replacement exercise
cell (a valid Python module with its imports and the wrong function) with a top-level
``EXERCISE = "NN.short_name"``; optionally a top-level ``FAILS = ["check_name", ...]`` names
checks that must fail, and ``CAUSE = "regex"`` says what the failure message must name: some
failing check's message must match it (``re.search``, case-insensitive), so a test proves the
feedback names the right cause (``CAUSE = {"check_name": "regex", ...}`` asks it of named
checks). Answers that only call the package's own implementation of the graded
idea go in ``tests/wrong_answers/NN/calls_package/`` (:func:`package_calling_answers`): every
call must fail on the hidden function and the exercise score zero. :func:`grade_replaced` puts
a wrong answer in place of the exercise cell of the instructor notebook and grades that
exercise only.
"""

from __future__ import annotations

import ast
import importlib.util
import os
import re
from dataclasses import dataclass, field
from pathlib import Path

from dem_edu.grading.checks import CheckResult
from dem_edu.grading.grader import grade_notebook
from dem_edu.grading.notebook import (
    EXERCISE_ID,
    function_name,
    read_notebook,
    replace_exercise_source,
    write_notebook,
)
from dem_edu.grading.parsing import parse
from dem_edu.grading.registry import _REGISTERED, load_lesson
from dem_edu.grading.sandbox import RunOutcome, run_calls

__all__ = ["WrongAnswer", "cause_problems", "grade_replaced", "has_checks",
           "package_calling_answers", "read_wrong_answer", "run_wrong_answer", "wrong_answers"]


@dataclass(frozen=True)
class WrongAnswer:
    """A stored wrong answer: its file ``path``, the ``exercise`` id it answers, the cell
    ``source``, the checks it must ``fails`` (may be empty: then any lost point will do) and
    the ``cause``: check name (``""``: any failing check) -> regex its message must match."""

    path: Path
    exercise: str
    source: str
    fails: tuple[str, ...] = ()
    cause: dict[str, str] = field(default_factory=dict)


def read_wrong_answer(path: str | os.PathLike) -> WrongAnswer:
    """Read a wrong-answer file; ``ValueError`` if it does not follow the format."""
    path = Path(path)
    source = path.read_text(encoding="utf-8")
    try:
        tree = parse(source)
    except SyntaxError as exc:
        raise ValueError(f"{path}: not valid Python ({exc.msg}, line {exc.lineno})") from None
    found: dict[str, object] = {}
    for node in tree.body:
        if isinstance(node, ast.Assign) and len(node.targets) == 1 and \
                isinstance(node.targets[0], ast.Name) and node.targets[0].id in ("EXERCISE",
                                                                                "FAILS",
                                                                                "CAUSE"):
            try:
                found[node.targets[0].id] = ast.literal_eval(node.value)
            except ValueError:
                raise ValueError(f"{path}: {node.targets[0].id} must be a literal") from None
    exercise = found.get("EXERCISE")
    if not isinstance(exercise, str) or not EXERCISE_ID.match(exercise):
        raise ValueError(f'{path}: needs a top-level EXERCISE = "NN.short_name" '
                         f"(found {exercise!r})")
    fails = found.get("FAILS", ())
    if not isinstance(fails, (list, tuple)) or not all(isinstance(f, str) for f in fails):
        raise ValueError(f"{path}: FAILS must be a list of check names")
    cause = found.get("CAUSE", {})
    if isinstance(cause, str):
        cause = {"": cause}
    if not isinstance(cause, dict) or not all(
            isinstance(k, str) and isinstance(v, str) and v for k, v in cause.items()):
        raise ValueError(f'{path}: CAUSE must be a regex string or a dict {{"check": "regex"}}')
    for regex in cause.values():
        try:
            re.compile(regex)
        except re.error as exc:
            raise ValueError(f"{path}: CAUSE {regex!r} is not a valid regex ({exc})") from None
    return WrongAnswer(path, exercise, source, tuple(fails), dict(cause))


def cause_problems(wrong: WrongAnswer, checks: list[CheckResult]) -> list[str]:
    """What is wrong with the failure messages of ``checks`` against ``wrong.cause`` (empty:
    the messages name the cause, or no cause is declared)."""
    failed = {c.id.split("/", 1)[1]: c for c in checks if not c.passed}
    problems = []
    for name, regex in wrong.cause.items():
        pattern = re.compile(regex, re.IGNORECASE)
        if name:
            if name not in failed:
                problems.append(f"CAUSE names check {name!r}, which did not fail")
            elif not pattern.search(failed[name].message):
                problems.append(f"check {name!r} failed with {failed[name].message!r}, which "
                                f"does not match CAUSE {regex!r}")
        elif not any(pattern.search(c.message) for c in failed.values()):
            problems.append(f"no failing check's message matches CAUSE {regex!r}: "
                            + "; ".join(f"{n}: {c.message}" for n, c in failed.items()))
    return problems


def wrong_answers(folder: str | os.PathLike) -> list[WrongAnswer]:
    """Every wrong answer in ``folder`` (``*.py``, sorted by name)."""
    folder = Path(folder)
    return [read_wrong_answer(p) for p in sorted(folder.glob("*.py"))] if folder.is_dir() else []


def package_calling_answers(folder: str | os.PathLike) -> list[WrongAnswer]:
    """The answers in ``folder/calls_package/``: submissions that only call the package's own
    implementation of the graded idea. Hiding must make every one of their calls fail and score
    zero (run without hiding, they would score full marks)."""
    return wrong_answers(Path(folder) / "calls_package")


def has_checks(lesson: str) -> bool:
    """Whether lesson ``lesson`` has a check module (registered or in the package)."""
    return lesson in _REGISTERED or \
        importlib.util.find_spec(f"dem_edu.grading.lesson{lesson}") is not None


def grade_replaced(notebook: str | os.PathLike, exercise: str, source: str,
                   folder: str | os.PathLike, timeout: float | None = None
                   ) -> list[CheckResult]:
    """Grade only ``exercise`` of ``notebook`` with its cell replaced by ``source``; the
    modified notebook is written into ``folder``."""
    nb = read_notebook(notebook)
    path = Path(folder) / f"replaced_{exercise.replace('.', '_')}.ipynb"
    write_notebook(replace_exercise_source(nb.data, exercise, source), path)
    return list(grade_notebook(path, only=[exercise], timeout=timeout).checks)


def run_wrong_answer(wrong: WrongAnswer, timeout: float | None = None
                     ) -> tuple[RunOutcome, list[CheckResult]]:
    """Run a wrong answer's cell against its exercise's checks: what came back from the child
    and how each check judged it."""
    exercise = load_lesson(wrong.exercise.split(".", 1)[0]).exercises[wrong.exercise]
    name = function_name(wrong.source, prefer=wrong.exercise.split(".", 1)[1])
    outcome = run_calls(exercise.id, wrong.source, name, exercise.calls, exercise.hidden,
                        timeout if timeout is not None else exercise.timeout,
                        traced=exercise.traced_calls, watched=exercise.watched_calls)
    return outcome, exercise.judge(outcome.values, outcome.errors, outcome.lines,
                                   outcome.changed)
