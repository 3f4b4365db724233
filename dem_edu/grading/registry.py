"""Which checks apply: the check module of a lesson, found by the lesson id in the notebook.

The checks of lesson ``NN`` live in ``dem_edu.grading.lessonNN`` (a module defining
``EXERCISES``, a list of :class:`~dem_edu.grading.checks.Exercise`). A module of checks can also
be given from a file (``dem-edu check --checks FILE.py``, or :func:`load_checks_file`) or
registered in-process with :func:`register_lesson` (the tests do this for their fixture lesson).
"""

from __future__ import annotations

import importlib
import importlib.util
import os
import re
import sys
from dataclasses import dataclass
from pathlib import Path
from types import ModuleType

from dem_edu.grading.checks import Exercise

__all__ = ["GraderError", "LessonChecks", "NoChecks", "load_checks", "load_checks_file",
           "load_lesson", "register_lesson", "unregister_lesson"]

_LESSON = re.compile(r"^[0-9]{2}$")
_REGISTERED: dict[str, LessonChecks] = {}


class NoChecks(LookupError):
    """No check module exists (yet) for a lesson."""


class GraderError(RuntimeError):
    """A fault of the grader itself (a broken check module), not of a submission."""


@dataclass(frozen=True)
class LessonChecks:
    """The checks of one ``lesson``: its ``exercises`` by id, in declaration order, and the
    ``source`` they came from (a module name or a file)."""

    lesson: str
    exercises: dict[str, Exercise]
    source: str

    @property
    def max_score(self) -> float:
        return sum(ex.max_points for ex in self.exercises.values())


def _resolvable(dotted: str) -> bool:
    module_name, _, attr = dotted.rpartition(".")
    try:
        module = importlib.import_module(module_name)
    except ImportError:
        return False
    return hasattr(module, attr)


def _from_module(module: ModuleType, source: str, lesson: str | None = None) -> LessonChecks:
    exercises = getattr(module, "EXERCISES", None)
    if not isinstance(exercises, (list, tuple)) or not exercises or \
            not all(isinstance(e, Exercise) for e in exercises):
        raise GraderError(f"{source}: EXERCISES must be a non-empty list of Exercise")
    lessons = {e.lesson for e in exercises}
    if len(lessons) != 1 or (lesson is not None and lessons != {lesson}):
        raise GraderError(f"{source}: every exercise id must start with the lesson id "
                          f"{lesson or ''} (found lessons {sorted(lessons)})")
    ids = [e.id for e in exercises]
    if len(set(ids)) != len(ids):
        raise GraderError(f"{source}: an exercise id is declared twice: {ids}")
    for e in exercises:
        for name in e.hidden:
            if not _resolvable(name):
                raise GraderError(f"{source}: exercise {e.id} hides {name!r}, which does not "
                                  f"exist")
    return LessonChecks(lessons.pop(), {e.id: e for e in exercises}, source)


def register_lesson(module: ModuleType | str | os.PathLike) -> LessonChecks:
    """Use the checks of ``module`` (a module object or a ``.py`` file) for its lesson, in this
    process, instead of ``dem_edu.grading.lessonNN``. Returns them."""
    checks = module if isinstance(module, LessonChecks) else (
        load_checks_file(module) if not isinstance(module, ModuleType)
        else _from_module(module, module.__name__))
    _REGISTERED[checks.lesson] = checks
    return checks


def unregister_lesson(lesson: str) -> None:
    """Forget a lesson registered with :func:`register_lesson`."""
    _REGISTERED.pop(lesson, None)


def load_checks_file(path: str | os.PathLike) -> LessonChecks:
    """The checks defined in the Python file ``path`` (a module defining ``EXERCISES``)."""
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"--checks = {str(path)!r}: no such file")
    name = f"_dem_edu_checks_{abs(hash(str(path.resolve())))}"
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise ValueError(f"--checks = {str(path)!r} is not a Python file")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    try:
        spec.loader.exec_module(module)
    except Exception as exc:
        sys.modules.pop(name, None)
        raise GraderError(f"{path}: the check module failed to load "
                          f"({type(exc).__name__}: {exc})") from exc
    return _from_module(module, str(path))


def load_checks(path: str | os.PathLike) -> list[LessonChecks]:
    """The checks in ``path``: one ``.py`` file, or a folder whose ``*.py`` files (not those
    starting with ``_``) are each a check module of one lesson. Each replaces the shipped
    checks of its lesson when registered (to add to them, a module imports the shipped
    ``EXERCISES`` and extends them). ``ValueError`` for a missing path, an empty folder or two
    files of one lesson; :class:`GraderError` for a broken module."""
    path = Path(path)
    if path.is_file():
        return [load_checks_file(path)]
    if not path.is_dir():
        raise ValueError(f"--checks = {str(path)!r}: no such file or folder")
    files = sorted(p for p in path.glob("*.py") if p.is_file() and not p.name.startswith("_"))
    if not files:
        raise ValueError(f"--checks = {str(path)!r} is a folder without any .py check module")
    found: dict[str, LessonChecks] = {}
    for file in files:
        checks = load_checks_file(file)
        if checks.lesson in found:
            raise ValueError(f"--checks = {str(path)!r}: {found[checks.lesson].source} and "
                             f"{file} both hold checks of lesson {checks.lesson}; keep one")
        found[checks.lesson] = checks
    return list(found.values())


def load_lesson(lesson: str) -> LessonChecks:
    """The checks of ``lesson`` ("NN"): registered ones first, else ``dem_edu.grading.lessonNN``.

    Raises :class:`NoChecks` if there is none, :class:`GraderError` if the module is broken.
    """
    if not isinstance(lesson, str) or not _LESSON.match(lesson):
        raise NoChecks(f"{lesson!r} is not a lesson id (two digits)")
    if lesson in _REGISTERED:
        return _REGISTERED[lesson]
    name = f"dem_edu.grading.lesson{lesson}"
    if importlib.util.find_spec(name) is None:
        raise NoChecks(f"no checks exist yet for lesson {lesson} (there is no module {name})")
    try:
        module = importlib.import_module(name)
    except Exception as exc:
        raise GraderError(f"{name}: the check module failed to load "
                          f"({type(exc).__name__}: {exc})") from exc
    return _from_module(module, name, lesson)
