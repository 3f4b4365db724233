"""Every check of every lesson can fail (data-driven: one set of tests for all lessons).

For each ``lessons/NN_*.ipynb`` whose lesson has a check module ``dem_edu/grading/lessonNN.py``:

1. the instructor notebook scores full marks;
2. the released student version scores zero on every check, each failing on the stub's
   ``NotImplementedError`` (so the cells themselves run: no collection errors);
3. every exercise cell has checks and every checked exercise has a cell;
4. every wrong answer in ``tests/wrong_answers/NN/*.py`` runs, returns values and loses points
   (and fails the checks its ``FAILS`` names, with a message matching its ``CAUSE`` when it
   declares one); a lesson has at least five;
5. every answer in ``tests/wrong_answers/NN/calls_package/*.py``, which only calls the package's
   own implementation, fails each call on the hidden function and scores zero.

The wrong-answer format is described in :mod:`dem_edu.grading.testing`. Lessons without a check
module are skipped; the grader's own fixture lesson "00" is tested the same way in
``tests/test_grading_isolation.py``.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from dem_edu.grading import grade_notebook, load_lesson, release
from dem_edu.grading.notebook import NotebookError, read_notebook
from dem_edu.grading.testing import (
    cause_problems,
    has_checks,
    package_calling_answers,
    run_wrong_answer,
    wrong_answers,
)

ROOT = Path(__file__).resolve().parent.parent
LESSONS_DIR = ROOT / "lessons"
WRONG_DIR = Path(__file__).resolve().parent / "wrong_answers"
MIN_WRONG_ANSWERS = 5


def _graded_lessons() -> list[tuple[Path, str]]:
    found = []
    for path in sorted(LESSONS_DIR.glob("[0-9][0-9]_*.ipynb")):
        try:
            lesson = read_notebook(path).lesson
        except NotebookError:
            continue          # tests/test_lessons.py reports a broken lesson
        if lesson and has_checks(lesson):
            found.append((path, lesson))
    return found


GRADED = _graded_lessons()
IDS = [lesson for _, lesson in GRADED]
WRONG = [(path, lesson, wrong) for path, lesson in GRADED
         for wrong in wrong_answers(WRONG_DIR / lesson)]
CALLS_PACKAGE = [(lesson, wrong) for _, lesson in GRADED
                 for wrong in package_calling_answers(WRONG_DIR / lesson)]


def _describe(checks) -> str:
    return "\n".join(f"  {c.id}: {c.points:g}/{c.max_points:g} {c.message}" for c in checks)


def test_some_lesson_is_graded():
    if not GRADED:
        pytest.skip("no lesson has a check module (dem_edu/grading/lessonNN.py) yet")


@pytest.mark.parametrize(("path", "lesson"), GRADED, ids=IDS)
def test_instructor_notebook_scores_full_marks(path, lesson):
    result = grade_notebook(path)
    assert result.lesson == lesson and result.checks
    assert not result.grader_errors, result.grader_errors
    failed = [c for c in result.checks if not c.passed]
    assert not failed, f"the reference solutions of {path.name} fail:\n{_describe(failed)}"
    assert result.score == result.max_score > 0


@pytest.mark.parametrize(("path", "lesson"), GRADED, ids=IDS)
def test_student_version_scores_zero(path, lesson, tmp_path):
    [released] = release(path, tmp_path)
    result = grade_notebook(released)
    assert not result.grader_errors, result.grader_errors
    assert result.score == 0, f"the stubs of {path.name} score:\n" + _describe(
        [c for c in result.checks if c.points])
    wrong_reason = [c for c in result.checks if "NotImplementedError" not in c.message]
    assert not wrong_reason, ("these checks fail for another reason than the stub (a cell that "
                              "does not run?):\n" + _describe(wrong_reason))


@pytest.mark.parametrize(("path", "lesson"), GRADED, ids=IDS)
def test_every_exercise_has_checks(path, lesson):
    cells = set(read_notebook(path).exercises())
    checked = set(load_lesson(lesson).exercises)
    assert cells - checked == set(), f"exercise cells without checks: {sorted(cells - checked)}"
    assert checked - cells == set(), f"checks without an exercise cell: {sorted(checked - cells)}"


@pytest.mark.parametrize("lesson", IDS)
def test_lesson_has_enough_wrong_answers(lesson):
    found = wrong_answers(WRONG_DIR / lesson)
    assert len(found) >= MIN_WRONG_ANSWERS, (
        f"lesson {lesson} has {len(found)} wrong answers in tests/wrong_answers/{lesson}/, "
        f"at least {MIN_WRONG_ANSWERS} are expected")


@pytest.mark.parametrize(("path", "lesson", "wrong"), WRONG,
                         ids=[f"{w.exercise}:{w.path.stem}" for _, _, w in WRONG])
def test_wrong_answer_is_caught(path, lesson, wrong):
    exercises = load_lesson(lesson).exercises
    assert wrong.exercise in exercises, f"{wrong.path.name}: no exercise {wrong.exercise}"
    outcome, checks = run_wrong_answer(wrong)
    assert outcome.cell_error is None, f"{wrong.path.name}: the cell fails: {outcome.cell_error}"
    assert outcome.values, (f"{wrong.path.name}: no call returned a value ({outcome.errors}); "
                            f"a wrong answer should be wrong in its physics, not crash")
    lost = sum(c.max_points - c.points for c in checks)
    assert lost > 0, f"{wrong.path.name} is not caught by any check of {wrong.exercise}"
    names = {c.id.split("/", 1)[1]: c for c in checks}
    for name in wrong.fails:
        assert name in names, f"{wrong.path.name}: FAILS names an unknown check {name!r}"
        assert not names[name].passed, f"{wrong.path.name}: check {name!r} should fail"
    problems = cause_problems(wrong, checks)
    assert not problems, f"{wrong.path.name}: the feedback does not name the cause: {problems}"


@pytest.mark.parametrize(("lesson", "wrong"), CALLS_PACKAGE,
                         ids=[f"{w.exercise}:{w.path.stem}" for _, w in CALLS_PACKAGE])
def test_package_calling_answer_scores_zero(lesson, wrong):
    outcome, checks = run_wrong_answer(wrong)
    assert outcome.cell_error is None, f"{wrong.path.name}: the cell fails: {outcome.cell_error}"
    assert not outcome.values, (f"{wrong.path.name}: calls returned values although the package "
                                f"functions are hidden: {sorted(outcome.values)}")
    assert outcome.errors and all("not available while grading" in m
                                  for m in outcome.errors.values()), outcome.errors
    assert checks and all(c.points == 0 for c in checks), _describe(checks)
