"""``pytest --dem-edu``: the classroom-CI recipe of the instructor guide, run as a student's CI
would run it (a fresh ``python -m pytest`` in a folder holding the notebooks).

Expected values come from the lesson's check module (the ids and points of its checks, its
total) and from the wrong-answer files (the checks each must fail, the cause its message names):
the specification of the grading, not an earlier run of the plugin.
"""

from __future__ import annotations

import json
import os
import re
import shlex
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from dem_edu.grading import load_lesson, release
from dem_edu.grading.notebook import read_notebook, replace_exercise_source, write_notebook
from dem_edu.grading.testing import wrong_answers

ROOT = Path(__file__).resolve().parent.parent
GUIDE = ROOT / "docs" / "instructor_guide.md"
LESSON = "09"                                  # the quickest lesson to grade (~1 s)
NOTEBOOK = next((ROOT / "lessons").glob(f"{LESSON}_*.ipynb"))
WRONG = wrong_answers(Path(__file__).resolve().parent / "wrong_answers" / LESSON)


def _recipe() -> list[str]:
    """The ``pytest --dem-edu`` command of the guide's workflow file."""
    text = GUIDE.read_text(encoding="utf-8")
    blocks = re.findall(r"```yaml\n(.*?)```", text, flags=re.DOTALL)
    runs = [m.group(1).strip() for block in blocks
            for m in re.finditer(r"^\s*run:\s*(.*)$", block, flags=re.MULTILINE)]
    [command] = [r for r in runs if r.startswith("pytest ")]
    return shlex.split(command)


RECIPE = _recipe()


def _run(folder: Path, argv: list[str], **env) -> subprocess.CompletedProcess:
    """``argv`` (starting with ``pytest``) in a fresh interpreter, in ``folder``."""
    assert argv[0] == "pytest"
    environ = {k: v for k, v in os.environ.items()
               if not k.startswith(("PYTEST_", "PYTHONPATH"))}
    environ.update(env)
    return subprocess.run([sys.executable, "-m", "pytest", *argv[1:]], cwd=folder, env=environ,
                          capture_output=True, text=True, timeout=300)


def _junit(folder: Path, argv: list[str]) -> dict[str, dict]:
    """The test cases of the report the command wrote: name -> properties, failure text,
    file."""
    [flag] = [a for a in argv if a.startswith("--junitxml=")]
    cases = {}
    for case in ET.parse(folder / flag.split("=", 1)[1]).getroot().iter("testcase"):
        props = {p.get("name"): float(p.get("value")) for p in case.iter("property")}
        failure = case.find("failure")
        key = (case.get("classname"), case.get("name"))
        cases[key] = {"props": props, "failure": None if failure is None else
                      (failure.get("message", "") + "\n" + (failure.text or ""))}
    return cases


def _checks(lesson: str) -> dict[str, float]:
    """Every check id of the lesson -> its points, from the check module."""
    return {row.id: row.max_points for ex in load_lesson(lesson).exercises.values()
            for row in ex.fail_all("")}


def test_the_guide_has_the_recipe_a_workflow_that_installs_and_runs_pytest_dem_edu():
    text = GUIDE.read_text(encoding="utf-8")
    workflow = re.findall(r"```yaml\n(.*?)```", text, flags=re.DOTALL)
    assert len(workflow) == 1
    assert re.search(r"pip install .*pytest.*dem-edu|pip install .*dem-edu.*pytest", workflow[0])
    assert RECIPE[:2] == ["pytest", "--dem-edu"]
    assert any(a.startswith("--junitxml=") for a in RECIPE)
    assert "formative" in text and "dem-edu grade" in text


@pytest.mark.parametrize("version", ["instructor", "released"])
def test_the_recipe_on_an_instructor_notebook_passes_all_and_on_a_released_one_fails_all(
        tmp_path, version):
    """Instructor: every check passes, full points. Released: every check fails with the
    stub's NotImplementedError named, zero points."""
    if version == "instructor":
        shutil.copy(NOTEBOOK, tmp_path / NOTEBOOK.name)
    else:
        release(NOTEBOOK, tmp_path)
    solved = version == "instructor"
    done = _run(tmp_path, RECIPE)
    assert done.returncode == (0 if solved else 1), done.stdout + done.stderr
    cases = _junit(tmp_path, RECIPE)
    want = _checks(LESSON)
    assert {name for _, name in cases} == set(want)
    for (_, name), case in cases.items():
        if solved:
            assert case["failure"] is None, (name, case["failure"])
        else:
            assert case["failure"] is not None and "NotImplementedError" in case["failure"], name
        assert case["props"]["max_points"] == want[name]
        assert case["props"]["points"] == (want[name] if solved else 0)
    total = load_lesson(LESSON).max_score
    score, passed = (total, len(want)) if solved else (0, 0)
    assert f"dem-edu score: {score:g}/{total:g} points, {passed} of {len(want)} checks " \
           f"passed" in done.stdout
    assert "Traceback" not in done.stdout + done.stderr


def test_the_recipe_fails_the_checks_each_wrong_answer_names(tmp_path):
    """Every stored wrong answer of the lesson, each in its own notebook, in one run."""
    assert len(WRONG) >= 5
    nb = read_notebook(NOTEBOOK)
    for wrong in WRONG:
        write_notebook(replace_exercise_source(nb.data, wrong.exercise, wrong.source),
                       tmp_path / f"{wrong.path.stem}.ipynb")
    done = _run(tmp_path, RECIPE)
    assert done.returncode == 1, done.stdout + done.stderr
    cases = _junit(tmp_path, RECIPE)
    want = _checks(LESSON)
    for wrong in WRONG:
        mine = {name: case for (file, name), case in cases.items()
                if file == f"{wrong.path.stem}.ipynb"}
        assert set(mine) == set(want), wrong.path.name
        failed = {name for name, case in mine.items() if case["failure"] is not None}
        assert failed, f"{wrong.path.name} lost no point"
        for name in failed:            # only the replaced exercise can fail
            assert name.startswith(wrong.exercise + "/"), (wrong.path.name, name)
        for check in wrong.fails:
            assert f"{wrong.exercise}/{check}" in failed, (wrong.path.name, check)
        for check, regex in wrong.cause.items():
            texts = [mine[n]["failure"] for n in failed
                     if not check or n == f"{wrong.exercise}/{check}"]
            assert any(re.search(regex, t, re.IGNORECASE) for t in texts), \
                (wrong.path.name, regex, texts)
        lost = sum(want[n] for n in failed)
        line = f"{wrong.path.stem}.ipynb: {sum(want.values()) - lost:g}/" \
               f"{sum(want.values()):g} points"
        assert line in done.stdout, line


def test_k_and_x_select_and_stop_and_missing_protections_are_in_the_summary(tmp_path):
    release(NOTEBOOK, tmp_path)
    exercise = next(iter(load_lesson(LESSON).exercises.values()))
    short = exercise.id.split(".", 1)[1]
    selected = [row.id for row in exercise.fail_all("")]
    done = _run(tmp_path, ["pytest", "--dem-edu", "-q", "-x", "-k", short],
                DEM_EDU_SANDBOX="off")
    assert done.returncode == 1, done.stdout + done.stderr
    failed = re.findall(r"^FAILED \S+::(\S+)", done.stdout, flags=re.MULTILINE)
    assert failed == [selected[0]]                      # -x: the first failure stops the run
    assert "stopping after 1 failures" in done.stdout
    assert f"{len(selected) - 1} of {len(selected)} not run" in done.stdout
    note = [line for line in done.stdout.splitlines() if "missing protections" in line]
    assert len(note) == 1 and "DEM_EDU_SANDBOX=off" in note[0]
    for protection in ("file system view", "writable places", "network", "process lifetime"):
        assert protection in note[0]

    listed = _run(tmp_path, ["pytest", "--dem-edu", "--collect-only", "-q", "-k", short])
    ids = re.findall(r"::(\S+)$", listed.stdout, flags=re.MULTILINE)
    assert ids == selected


def _notebook(path: Path, metadata: dict, exercise: str | None = None) -> None:
    cell = {"cell_type": "code", "metadata": {}, "outputs": [], "execution_count": None,
            "source": ["x = 1\n"]}
    if exercise:
        cell["metadata"] = {"dem_edu": {"exercise": exercise}}
    path.write_text(json.dumps({"cells": [cell], "metadata": metadata, "nbformat": 4,
                                "nbformat_minor": 5}), encoding="utf-8")


def test_what_cannot_be_graded_is_one_collection_error_naming_the_file_and_why(tmp_path):
    (tmp_path / "README.md").write_text("# notes\n")
    (tmp_path / "test_mine.py").write_text("def test_mine():\n    assert False, 'RAN'\n")
    (tmp_path / "broken.ipynb").write_text("{not json")
    _notebook(tmp_path / "nolesson.ipynb", {})
    _notebook(tmp_path / "unknown.ipynb", {"dem_edu": {"lesson": "99"}}, "99.anything")
    _notebook(tmp_path / "noexercise.ipynb", {"dem_edu": {"lesson": LESSON}})
    why = {"README.md": "not a notebook", "test_mine.py": "not a notebook",
           "broken.ipynb": "not valid JSON", "nolesson.ipynb": "no lesson id",
           "unknown.ipynb": "lesson 99", "noexercise.ipynb": "no graded exercises"}
    done = _run(tmp_path, ["pytest", "--dem-edu", *why])
    out = done.stdout + done.stderr
    assert done.returncode == 2, out                     # pytest: errors during collection
    assert "Traceback" not in out and "RAN" not in out
    for name, reason in why.items():
        [header] = re.findall(rf"ERROR collecting {re.escape(name)} _", out)
        section = out.split(header, 1)[1].split("\n_", 1)[0]
        assert name in section and reason in section, (name, section)
    assert f"{len(why)} errors during collection" in out


def test_a_folder_is_searched_for_notebooks_only(tmp_path):
    repo = tmp_path / "repo"
    (repo / "work").mkdir(parents=True)
    (repo / ".ipynb_checkpoints").mkdir()
    shutil.copy(NOTEBOOK, repo / "work" / NOTEBOOK.name)
    (repo / "test_mine.py").write_text("def test_mine():\n    assert False, 'RAN'\n")
    _notebook(repo / "scratch.ipynb", {})
    _notebook(repo / ".ipynb_checkpoints" / "old-checkpoint.ipynb", {"dem_edu": {"lesson": "99"}})
    done = _run(repo, ["pytest", "--dem-edu", "--collect-only", "-q"])
    assert done.returncode == 0, done.stdout + done.stderr
    ids = re.findall(r"^(\S+::\S+)$", done.stdout, flags=re.MULTILINE)
    assert sorted(ids) == sorted(f"work/{NOTEBOOK.name}::{c}" for c in _checks(LESSON))
    assert "not graded: scratch.ipynb (not a lesson notebook" in done.stdout


def test_bad_options_are_one_line_usage_errors(tmp_path):
    for argv, said in ((["--dem-edu-timeout", "5"], "--dem-edu-timeout = 5: only with "
                                                    "--dem-edu"),
                       (["--dem-edu", "--dem-edu-timeout", "0"], "--dem-edu-timeout = 0: must "
                                                                 "be a number of seconds > 0"),
                       (["--dem-edu", "--dem-edu-timeout", "nan"], "--dem-edu-timeout = nan"),
                       (["--dem-edu", "--dem-edu-jobs", "two"], "--dem-edu-jobs = 'two': not "
                                                                "an integer")):
        done = _run(tmp_path, ["pytest", *argv])
        lines = [line for line in done.stderr.splitlines() if line.strip()]
        assert done.returncode == 4 and len(lines) == 1 and said in lines[0], \
            (argv, done.stderr)


def test_without_the_option_the_plugin_is_loaded_and_does_nothing(tmp_path):
    shutil.copy(NOTEBOOK, tmp_path / NOTEBOOK.name)
    (tmp_path / "test_mine.py").write_text("def test_mine():\n    assert 1 + 1 == 2\n")
    done = _run(tmp_path, ["pytest", "-q"])
    assert done.returncode == 0, done.stdout + done.stderr
    assert re.search(r"^1 passed", done.stdout, flags=re.MULTILINE)
    assert "dem-edu" not in done.stdout
    helped = _run(tmp_path, ["pytest", "--help"])        # registered by the entry point
    assert "--dem-edu" in helped.stdout and "--dem-edu-timeout" in helped.stdout
    probe = ("import sys, dem_edu.pytest_plugin; "
             "print(sorted(m for m in sys.modules if m == 'numpy' or "
             "m.startswith('dem_edu.') and m != 'dem_edu.pytest_plugin'))")
    loaded = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True,
                            check=True).stdout.strip()
    assert loaded == "[]"


def test_a_required_sandbox_that_is_missing_is_a_usage_error_before_any_grading(tmp_path):
    shutil.copy(NOTEBOOK, tmp_path / NOTEBOOK.name)
    empty = tmp_path / "bin"                  # a PATH without bwrap
    empty.mkdir()
    done = _run(tmp_path, ["pytest", "--dem-edu"], PATH=str(empty), DEM_EDU_SANDBOX="required")
    lines = [line for line in done.stderr.splitlines() if line.strip()]
    assert done.returncode == 4 and len(lines) == 1, done.stdout + done.stderr
    assert "DEM_EDU_SANDBOX=required" in lines[0] and "bwrap" in lines[0]
    assert "passed" not in done.stdout and "failed" not in done.stdout


def test_hints_shown_cost_their_points_in_the_score_and_the_report(tmp_path):
    """Two hints of the first exercise left in the outputs at 0.5 points each: -1 point in the
    summary and one ``hint_points`` of -1 on one item of that exercise (the check module's
    rule: a deduction never takes an exercise below 0, which full marks do not reach here)."""
    nb = read_notebook(NOTEBOOK)
    exercise = next(iter(load_lesson(LESSON).exercises.values()))
    data = json.loads(json.dumps(nb.data))
    data["metadata"]["dem_edu"]["hint_cost"] = 0.5
    shown = "".join(f"Hint {k} of {len(exercise.hints)} for {exercise.id}: ...\n"
                    for k in (1, 2))
    data["cells"][nb.find_exercise(exercise.id).index + 1]["outputs"] = [
        {"output_type": "stream", "name": "stdout", "text": [shown]}]
    write_notebook(data, tmp_path / "hinted.ipynb")
    done = _run(tmp_path, RECIPE)
    assert done.returncode == 0, done.stdout + done.stderr
    cases = _junit(tmp_path, RECIPE)
    hints = {name: c["props"]["hint_points"] for (_, name), c in cases.items()
             if "hint_points" in c["props"]}
    assert list(hints.values()) == [-1.0] and next(iter(hints)).startswith(exercise.id + "/")
    total = load_lesson(LESSON).max_score
    assert f"hinted.ipynb: {total - 1:g}/{total:g} points" in done.stdout
    assert f"dem-edu score: {total - 1:g}/{total:g} points" in done.stdout


@pytest.mark.parametrize("stop", [False, True])
def test_under_x_the_exercises_after_the_first_failure_are_not_graded(tmp_path, stop):
    """Every exercise cell of a released notebook leaves a marker file when it runs (without the
    sandbox, which would keep the file inside it). Without -x all of them are graded; with -x
    only the first, which fails."""
    nb = read_notebook(NOTEBOOK)
    marks = tmp_path / "marks"
    marks.mkdir()
    data = json.loads(json.dumps(nb.data))
    exercises = list(load_lesson(LESSON).exercises)
    for exercise in exercises:
        cell = data["cells"][nb.find_exercise(exercise).index]
        cell["source"] = [f"open({str(marks / exercise)!r}, 'w').close()\n",
                          f"def {exercise.split('.', 1)[1]}(*args, **kwargs):\n",
                          "    raise NotImplementedError('not solved yet')\n"]
    folder = tmp_path / "repo"
    folder.mkdir()
    write_notebook(data, folder / "released.ipynb")
    done = _run(folder, ["pytest", "--dem-edu", "-q", *(["-x"] if stop else [])],
                DEM_EDU_SANDBOX="off")
    assert done.returncode == 1, done.stdout + done.stderr
    graded = sorted(p.name for p in marks.iterdir())
    assert graded == (exercises[:1] if stop else sorted(exercises)), graded
