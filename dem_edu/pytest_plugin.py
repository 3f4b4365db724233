"""``pytest --dem-edu``: each check of each graded exercise one pytest item, for classroom CI.

Registered through the ``pytest11`` entry point ``dem_edu`` (``pyproject.toml``), so every
pytest run of an environment where dem_edu is installed loads this module. Without
``--dem-edu`` it adds its options and nothing else: no hook of it collects, runs or reports,
and the module imports only pytest and the standard library (``import dem_edu`` is lazy), so
it costs no NumPy import (``benchmarks/pytest_plugin_import.py`` measures it).

With ``--dem-edu``::

    pytest --dem-edu                          # every *.ipynb under the current folder
    pytest --dem-edu lessons/09_static_relaxation.ipynb -k contact_matrix
    pytest --dem-edu submission/ -x --junitxml=dem-edu.xml

* **Collection.** Notebooks given as paths, or found under a folder given as a path (only
  ``*.ipynb``, ``.ipynb_checkpoints`` skipped), are collected; nothing else is (``test_*.py``
  and doctests under those folders are left alone). Each check of each exercise of the
  notebook's lesson is one item named ``NN.exercise/check`` (``-k contact_matrix``, ``-k
  "09.free_mode/zero_mode"``). Its ``max_points`` is in the item's properties from the start,
  its ``points`` once it ran, so ``--junitxml`` carries both per test case.
* **Grading.** The first item of a notebook to run grades the notebook's selected exercises
  with :func:`dem_edu.grading.grade_notebook`, the function behind ``dem-edu check``: the same
  sandboxed child, the same hidden package functions, the same time limits (exercises in
  parallel, ``--dem-edu-jobs``; ``--dem-edu-timeout`` replaces each exercise's limit as
  ``--timeout`` does). No other path runs student code. Under ``-x`` (``--maxfail``) each
  exercise is graded when its first item runs, so a stop leaves the rest ungraded.
* **Reporting.** A failing item's text is the check's message in physics terms, then its
  points; pytest's exit status is 0 only when every collected check passed. The summary ends
  with the score (per notebook and in all, hint deductions included) and, where the sandbox
  is unavailable, the protections grading lacks here.
* **Bad input.** A path that is not a notebook, a notebook that is not valid JSON, a
  notebook without graded exercises (no lesson id, or no exercise cell of its lesson), an
  unknown lesson or a broken check module: one collection error naming the file and why, no
  traceback. A notebook found under a folder that is not a lesson notebook at all (no
  ``dem_edu`` lesson id and no exercise cell: a scratch notebook) is not collected, and the
  summary names it. A bad ``--dem-edu-*`` value: pytest's one-line usage error.

Scores from CI a student controls are formative: summative grading is ``dem-edu grade`` with
the instructor's checks on the instructor's machine (``docs/instructor_guide.md``).
"""

from __future__ import annotations

from pathlib import Path

import pytest

__all__ = ["pytest_addoption", "pytest_configure"]

_PLUGIN = "dem_edu_grading"


def pytest_addoption(parser: pytest.Parser) -> None:
    group = parser.getgroup("dem-edu", "grading dem_edu lesson notebooks")
    group.addoption("--dem-edu", action="store_true", default=False, dest="dem_edu",
                    help="collect lesson notebooks (*.ipynb) and run each check of each graded "
                         "exercise as one test item NN.exercise/check, graded as by "
                         "'dem-edu check'")
    group.addoption("--dem-edu-timeout", default=None, dest="dem_edu_timeout",
                    metavar="SECONDS",
                    help="with --dem-edu: time limit per call of a student function, replacing "
                         "each exercise's own (as 'dem-edu check --timeout')")
    group.addoption("--dem-edu-jobs", default=None, dest="dem_edu_jobs", metavar="N",
                    help="with --dem-edu: exercises of a notebook graded in parallel (default: "
                         "the CPUs available)")


def pytest_configure(config: pytest.Config) -> None:
    if not config.getoption("dem_edu"):
        for flag, dest in (("--dem-edu-timeout", "dem_edu_timeout"),
                           ("--dem-edu-jobs", "dem_edu_jobs")):
            if config.getoption(dest) is not None:
                raise pytest.UsageError(f"{flag} = {config.getoption(dest)}: only with "
                                        f"--dem-edu")
        return
    config.pluginmanager.register(_Grading(config), _PLUGIN)


class _Grading:
    """The hooks that act with ``--dem-edu`` (registered only then)."""

    def __init__(self, config: pytest.Config) -> None:
        import argparse

        from dem_edu.grading.commands import jobs, seconds
        from dem_edu.grading.grader import note_protections
        from dem_edu.grading.registry import GraderError

        try:
            raw = config.getoption("dem_edu_timeout")
            self.timeout = None if raw is None else seconds(raw, "--dem-edu-timeout")
            raw = config.getoption("dem_edu_jobs")
            self.jobs = None if raw is None else jobs(raw, "--dem-edu-jobs")
        except argparse.ArgumentTypeError as exc:
            raise pytest.UsageError(str(exc)) from None
        try:
            self.note = note_protections(say=None)
        except GraderError as exc:
            raise pytest.UsageError(str(exc)) from None
        self.session: pytest.Session | None = None
        self.scratch: list[str] = []          # notebooks under a folder that are not lessons
        self.notebooks: dict[str, dict] = {}  # nodeid -> points, max_points, checks, passed

    # -- collection ----------------------------------------------------------------------------

    def pytest_sessionstart(self, session: pytest.Session) -> None:
        self.session = session

    def _given(self, path: Path) -> bool:
        return self.session is not None and self.session.isinitpath(path)

    @pytest.hookimpl(tryfirst=True)
    def pytest_ignore_collect(self, collection_path: Path, config: pytest.Config):
        if collection_path.name == ".ipynb_checkpoints" and not self._given(collection_path):
            return True
        if collection_path.is_dir() or self._given(collection_path):
            return None
        return True if collection_path.suffix != ".ipynb" else None

    def pytest_collect_file(self, file_path: Path, parent: pytest.Collector):
        if file_path.suffix == ".ipynb":
            return NotebookFile.from_parent(parent, path=file_path)
        if file_path.suffix != ".py":     # a .py given as a path: pytest_pycollect_makemodule
            return NotANotebook.from_parent(parent, path=file_path)
        return None

    @pytest.hookimpl(tryfirst=True)
    def pytest_pycollect_makemodule(self, module_path: Path, parent: pytest.Collector):
        return NotANotebook.from_parent(parent, path=module_path)

    # -- reporting -----------------------------------------------------------------------------

    def pytest_report_header(self, config: pytest.Config) -> str:
        where = f"without the sandbox: {self.note}" if self.note else "in the sandbox"
        return f"dem-edu: grading lesson notebooks {where}"

    def pytest_runtest_logreport(self, report: pytest.TestReport) -> None:
        if report.when != "call":
            return
        props = dict(report.user_properties)
        if "max_points" not in props:
            return
        notebook = report.nodeid.split("::", 1)[0]
        tally = self.notebooks.setdefault(notebook, {"points": 0.0, "max_points": 0.0,
                                                     "checks": 0, "passed": 0, "hints": 0.0})
        hints = float(props.get("hint_points", 0.0))
        tally["points"] += float(props.get("points", 0.0)) + hints
        tally["hints"] += hints
        tally["max_points"] += float(props["max_points"])
        tally["checks"] += 1
        tally["passed"] += report.passed

    def pytest_terminal_summary(self, terminalreporter) -> None:
        tr = terminalreporter
        listing = tr.config.option.collectonly          # the items listed are the report
        if listing and not (self.scratch or self.note):
            return
        tr.write_sep("=", "dem-edu")
        for path in self.scratch:
            tr.write_line(f"not graded: {path} (not a lesson notebook: no dem_edu lesson id and "
                          f"no exercise cell)")
        collected = sum(isinstance(i, CheckItem) for i in (self.session.items
                                                            if self.session else ()))
        for notebook, t in self.notebooks.items():
            hints = f", {t['hints']:g} for hints" if t["hints"] else ""
            tr.write_line(f"{notebook}: {t['points']:g}/{t['max_points']:g} points "
                          f"({t['passed']} of {t['checks']} checks passed{hints})")
        run = sum(t["checks"] for t in self.notebooks.values())
        points = sum(t["points"] for t in self.notebooks.values())
        top = sum(t["max_points"] for t in self.notebooks.values())
        passed = sum(t["passed"] for t in self.notebooks.values())
        rest = f"; {collected - run} of {collected} not run" if collected > run else ""
        if run and not listing:
            tr.write_line(f"dem-edu score: {points:g}/{top:g} points, {passed} of {run} checks "
                          f"passed{rest}", bold=True, green=passed == run, red=passed < run)
        elif not listing:
            tr.write_line("dem-edu score: no check ran", bold=True, red=True)
        if self.note:
            tr.write_line(f"dem-edu: note: {self.note}", yellow=True)


class NotANotebook(pytest.File):
    """A path given to ``pytest --dem-edu`` that is not a notebook: one collection error."""

    def collect(self):
        raise self.CollectError(f"{self.path.name}: not a notebook; pytest --dem-edu grades "
                                f"lesson notebooks (.ipynb files, or the folders holding them)")


class NotebookFile(pytest.File):
    """One lesson notebook: an item per check of each of its lesson's exercises."""

    def collect(self):
        from dem_edu.grading.notebook import NotebookError, read_notebook
        from dem_edu.grading.registry import GraderError, NoChecks, load_lesson
        from dem_edu.grading.safe import safe_line

        name = safe_line(self.path.name)
        try:
            nb = read_notebook(self.path)
        except NotebookError as exc:
            text = safe_line(exc).removeprefix(f"{safe_line(self.path)}: ")
            raise self.CollectError(f"{name}: {text}") from None
        cells = nb.exercises()
        if nb.lesson is None:
            if not cells and not self.session.isinitpath(self.path):
                self.config.pluginmanager.get_plugin(_PLUGIN).scratch.append(self.nodeid)
                return []
            raise self.CollectError(
                f"{name}: no graded exercises: the notebook has no lesson id (metadata "
                f"dem_edu.lesson); grade it with 'dem-edu check {name} --lesson NN'")
        try:
            checks = load_lesson(nb.lesson)
        except NoChecks as exc:
            raise self.CollectError(f"{name}: lesson {nb.lesson} is not graded: "
                                    f"{safe_line(exc)}") from None
        except GraderError as exc:
            raise self.CollectError(f"{name}: the grader is broken: {safe_line(exc)}") from None
        if not any(nb.find_exercise(ex_id) for ex_id in checks.exercises):
            raise self.CollectError(
                f"{name}: no graded exercises: none of lesson {nb.lesson}'s exercises "
                f"({', '.join(checks.exercises)}) has a cell here (cell metadata "
                f"dem_edu.exercise)")
        self.graded, self.errors, self.done = {}, [], set()
        for ex in checks.exercises.values():
            for row in ex.fail_all(""):
                yield CheckItem.from_parent(self, name=row.id, exercise=ex.id,
                                            max_points=row.max_points)

    def result(self, item: CheckItem):
        """The row of ``item`` and its exercise's hint deduction (with the exercise's first
        item to run). The notebook's selected exercises not graded yet are graded together,
        in parallel (one :func:`grade_notebook`); under ``-x``/``--maxfail`` only the item's
        own exercise, so a stop leaves the rest ungraded."""
        if item.exercise not in self.done:
            from dem_edu.grading.grader import grade_notebook

            plugin = self.config.pluginmanager.get_plugin(_PLUGIN)
            selected = dict.fromkeys(i.exercise for i in self.session.items
                                     if isinstance(i, CheckItem) and i.parent is self)
            only = [item.exercise] if self.config.option.maxfail else \
                [ex for ex in selected if ex not in self.done]
            result = grade_notebook(self.path, only=only, timeout=plugin.timeout,
                                    jobs=plugin.jobs)
            self.graded.update((r.id, r) for r in result.checks)
            self.errors.extend(result.grader_errors)
            self.done.update(only)
        hints = self.graded.pop(f"{item.exercise}/hints", None)
        return self.graded.get(item.name), hints


class CheckItem(pytest.Item):
    """One check of one exercise, ``NN.exercise/check``; ``max_points`` and (once run)
    ``points`` are in its ``user_properties``."""

    def __init__(self, *, exercise: str, max_points: float, **kwargs) -> None:
        super().__init__(**kwargs)
        self.exercise = exercise
        self.user_properties.append(("max_points", max_points))

    def runtest(self) -> None:
        from dem_edu.grading.safe import safe_line

        row, hints = self.parent.result(self)
        if row is None:
            errors = "; ".join(self.parent.errors) or "the grader returned no result"
            self.user_properties.append(("points", 0.0))
            pytest.fail(f"not graded: {safe_line(errors)}", pytrace=False)
        self.user_properties.append(("points", row.points))
        if hints is not None:
            self.user_properties.append(("hint_points", hints.points))
        if not row.passed:
            pytest.fail(f"{safe_line(row.message)} [{row.points:g}/{row.max_points:g} points]",
                        pytrace=False)

    def reportinfo(self):
        return self.path, None, self.name
