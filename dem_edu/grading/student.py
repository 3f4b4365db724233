"""What a student's notebook uses besides ``check``: hints on request and the released stubs.

* :func:`hint` ``("03.ftcs_step")`` prints the next hint of an exercise each time it is called
  (``Hint 1 of 3 for 03.ftcs_step: ...``), then says there are no more. The printed line is
  what the grader counts (:data:`HINT_LINE`) when hints cost points.
* :class:`Unsolved` is what a released stub raises: a ``NotImplementedError`` naming the
  exercise. IPython shows it as one line instead of a traceback (IPython asks an exception
  for ``_render_traceback_``), and the released notebook tags the cells that use it
  ``raises-exception``, so Run All goes on. No code in the notebook is needed for either.

Nothing here is imported by the grading child, except :class:`Unsolved` by a stub that runs.
"""

from __future__ import annotations

import re

__all__ = ["HINT_LINE", "Unsolved", "hint", "reset_hints"]

HINT_LINE = re.compile(r"^Hint ([0-9]+) of ([0-9]+) for ([0-9]{2}\.[A-Za-z_][A-Za-z0-9_]*): ",
                       re.MULTILINE)
_SHOWN: dict[str, int] = {}


class Unsolved(NotImplementedError):
    """Raised by a released exercise stub: ``Unsolved("03.ftcs_step")``."""

    def __init__(self, exercise: str = ""):
        self.exercise = str(exercise)
        super().__init__(f"exercise {self.exercise} is not solved yet: write your solution "
                         f"between ### BEGIN SOLUTION and ### END SOLUTION")

    def _render_traceback_(self) -> list[str]:
        """What IPython shows instead of a traceback: one line."""
        return [f"{type(self).__name__}: {self}"]


def reset_hints(exercise_id: str | None = None) -> None:
    """Start the hints of ``exercise_id`` (or of every exercise) again from the first."""
    if exercise_id is None:
        _SHOWN.clear()
    else:
        _SHOWN.pop(str(exercise_id), None)


def hint(exercise_id: str) -> None:
    """Print the next hint of exercise ``exercise_id`` ("NN.name"); after the last, say that
    there are no more. Hints may cost points (the notebook says how many per hint shown)."""
    from dem_edu.grading.registry import GraderError, NoChecks, load_lesson

    exercise_id = str(exercise_id)
    lesson = exercise_id.split(".", 1)[0]
    try:
        exercise = load_lesson(lesson).exercises.get(exercise_id)
    except (NoChecks, GraderError) as exc:
        print(f"{exercise_id}: no hints available: {exc}.")
        return
    if exercise is None or not exercise.hints:
        print(f"{exercise_id}: this exercise has no hints.")
        return
    n = len(exercise.hints)
    shown = _SHOWN.get(exercise_id, 0)
    if shown >= n:
        print(f"No more hints for {exercise_id}: all {n} have been shown.")
        return
    _SHOWN[exercise_id] = shown + 1
    print(f"Hint {shown + 1} of {n} for {exercise_id}: {exercise.hints[shown]}")
