"""Unit tests of the grading parts that run without a child process: notebook reading,
release, the codec, the check API, the registry and the reports."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest
from matplotlib.figure import Figure

from dem_edu.grading import (
    Call,
    Check,
    CheckResult,
    Exercise,
    as_array,
    as_float,
    as_tuple,
    observed_order,
)
from dem_edu.grading.codec import CodecError, FigureData, decode, encode
from dem_edu.grading.notebook import (
    NotebookError,
    function_name,
    parse_notebook,
    read_notebook,
    runnable_source,
)
from dem_edu.grading.registry import NoChecks, load_checks_file, load_lesson
from dem_edu.grading.release import release, release_data, strip_solution
from dem_edu.grading.report import CSV_COLUMNS, SubmissionResult, format_table, to_json, write_csv

FIXTURE = Path(__file__).resolve().parent / "grading_fixtures" / "lesson00.ipynb"


# -- notebook ------------------------------------------------------------------------------------

@pytest.mark.parametrize(("text", "why"), [
    ("print('hi')", "not valid JSON"),
    ("[1, 2]", "no list of cells"),
    ('{"cells": [], "nbformat": 3}', "format 4"),
    ('{"cells": [1], "nbformat": 4}', "not a JSON object"),
    ('{"cells": [], "nbformat": 4, "metadata": {"dem_edu": {"lesson": "../x"}}}', "lesson id"),
])
def test_a_broken_notebook_is_refused_with_the_reason(text, why):
    with pytest.raises(NotebookError, match=why):
        parse_notebook(text)


def test_reading_a_missing_file_says_so(tmp_path):
    with pytest.raises(NotebookError, match="cannot be read"):
        read_notebook(tmp_path / "nope.ipynb")


def test_fixture_exercises_are_found_by_metadata():
    nb = read_notebook(FIXTURE)
    assert nb.lesson == "00"
    assert list(nb.exercises()) == ["00.forward_difference", "00.euler_decay", "00.plot_decay"]
    assert nb.exercises()["00.plot_decay"].function == "plot_decay"


def test_a_repeated_exercise_id_keeps_the_last_cell():
    cell = {"cell_type": "code", "metadata": {"dem_edu": {"exercise": "01.f"}}}
    nb = parse_notebook(json.dumps({"nbformat": 4, "cells": [
        {**cell, "source": "def f():\n    return 1\n"},
        {**cell, "source": "def f():\n    return 2\n"}]}))
    assert nb.exercises()["01.f"].index == 1


def test_function_name_prefers_the_exercise_name_and_reports_problems():
    assert function_name("def helper():\n    pass\ndef f():\n    pass\n", prefer="f") == "f"
    assert function_name("%matplotlib inline\ndef g(x):\n    return x\n") == "g"
    with pytest.raises(NotebookError, match="syntax error at line 1"):
        function_name("def f(:\n")
    with pytest.raises(NotebookError, match="no function"):
        function_name("x = 1\n")
    assert runnable_source("!ls\nx = 1").splitlines()[0].strip().startswith("pass")


# -- release -------------------------------------------------------------------------------------

def test_stub_keeps_the_indent_and_the_markers():
    source = ("def f(x):\n    if x:\n        ### BEGIN SOLUTION\n        return 1\n"
              "        ### END SOLUTION\n    return 0\n")
    lines = strip_solution(source, "01.f").splitlines()
    assert lines[3:5] == ["        from dem_edu.grading import Unsolved",
                          '        raise Unsolved("01.f")']
    assert lines[2].strip() == "### BEGIN SOLUTION" and lines[5].strip() == "### END SOLUTION"
    assert "return 1" not in "\n".join(lines) and lines[-1] == "    return 0"


def test_the_stub_raises_a_not_implemented_error_naming_the_exercise():
    namespace: dict = {}
    exec(strip_solution("def f(x):\n    ### BEGIN SOLUTION\n    return x\n"  # noqa: S102
                        "    ### END SOLUTION\n", "07.f"), namespace)
    with pytest.raises(NotImplementedError, match="exercise 07.f is not solved yet") as info:
        namespace["f"](1.0)
    assert type(info.value).__name__ == "Unsolved" and info.value.exercise == "07.f"


@pytest.mark.parametrize(("source", "why"), [
    ("def f():\n    return 1\n", "no solution"),
    ("def f():\n    ### BEGIN SOLUTION\n    return 1\n", "never closed"),
    ("def f():\n    ### END SOLUTION\n", "never opened"),
    ("### BEGIN SOLUTION\n### BEGIN SOLUTION\n", "inside another"),
])
def test_bad_markers_are_refused(source, why):
    with pytest.raises(NotebookError, match=why):
        strip_solution(source, "01.f")


def test_release_changes_only_solutions_outputs_and_tags(tmp_path):
    original = json.loads(FIXTURE.read_text())
    original["cells"][1]["outputs"] = [{"output_type": "stream", "name": "stdout",
                                        "text": ["x\n"]}]
    original["cells"][1]["execution_count"] = 3
    released = release_data(original)
    assert release_data(released) == released                       # idempotent
    for before, after in zip(original["cells"], released["cells"], strict=True):
        if after["cell_type"] == "code":
            assert after["outputs"] == [] and after["execution_count"] is None
        exercise = before.get("metadata", {}).get("dem_edu", {}).get("exercise")
        if exercise:
            assert f'raise Unsolved("{exercise}")' in "".join(after["source"])
        else:
            assert after["source"] == before["source"]
        tags = after["metadata"].pop("tags", [])
        # the last cell prints forward_difference(...): it raises in the student version
        uses = "forward_difference(" in "".join(before["source"]) and not exercise
        assert tags == (["raises-exception"] if uses and before["cell_type"] == "code" else [])
        assert after["metadata"] == before["metadata"]
    assert released["metadata"] == original["metadata"]
    # the file on disk differs from the instructor's only in the solution lines and the tags
    [path] = release(FIXTURE, tmp_path)
    old, new = FIXTURE.read_text().splitlines(), path.read_text().splitlines()
    removed = [line for line in old if line not in new]
    assert removed and all(line.startswith('    "    ') for line in removed)


def test_release_refuses_to_overwrite_the_instructor_folder():
    with pytest.raises(ValueError, match="instructor folder"):
        release(FIXTURE.parent, FIXTURE.parent)


# -- codec ---------------------------------------------------------------------------------------

@pytest.mark.parametrize("value", [
    1.5, -0.0, 7, True, None, "text", 2 + 3j, (1.0, (2, "a")), [1.0, 2.0], {"a": 1.0},
    np.arange(6.0).reshape(2, 3), np.array([1, 2], dtype=np.int32), np.array([True, False]),
    np.array([1 + 2j]), np.zeros((0, 3)),
])
def test_plain_data_round_trips(value):
    back = decode(json.loads(json.dumps(encode(value))))
    if isinstance(value, np.ndarray):
        assert back.dtype == value.dtype and back.shape == value.shape
        assert np.array_equal(back, value)
    else:
        assert back == value and type(back) is type(value)


def test_nan_and_inf_cross_as_such():
    back = decode(json.loads(json.dumps(encode(np.array([np.nan, np.inf, -np.inf])))))
    assert np.isnan(back[0]) and back[1] == np.inf and back[2] == -np.inf


@pytest.mark.parametrize("value", [lambda: 0, object(), np.array([object()]), {1: 2}, json])
def test_non_plain_data_is_refused(value):
    with pytest.raises(CodecError, match="expected|dtype|non-string"):
        encode(value)


@pytest.mark.parametrize("node", [
    [1, 2], {"__tuple__": 3}, {"__ndarray__": "<f8", "shape": [2], "data": [1.0]},
    {"__ndarray__": "|O", "shape": [1], "data": [1]}, {"__float__": "1e400"}, {"x": 1},
    {"__ndarray__": "<f8", "shape": [10**9], "data": []},
])
def test_malformed_data_is_refused(node):
    with pytest.raises(CodecError):
        decode(node)


def test_a_figure_becomes_its_line_data():
    fig = Figure()
    ax = fig.add_subplot()
    ax.plot([0, 1, 2], [0, 1, 4], label="u")
    ax.scatter([1.0], [2.0], label="points")
    ax.set(xlabel="x [m]", ylabel="u", title="T", yscale="log")
    ax.legend()
    data = decode(json.loads(json.dumps(encode(fig))))
    assert isinstance(data, FigureData)
    [axd] = data.axes
    assert (axd.xlabel, axd.ylabel, axd.title, axd.yscale) == ("x [m]", "u", "T", "log")
    assert np.array_equal(data.line("U").y, [0, 1, 4]) and axd.labels == ("u",)
    assert axd.scatters[0].offsets.tolist() == [[1.0, 2.0]] and "points" in axd.legend
    with pytest.raises(AssertionError, match="no line labelled 'v'"):
        data.line("v")
    with pytest.raises(CodecError, match="return the Figure"):
        encode(ax)


# -- check API -----------------------------------------------------------------------------------

def _judge(test, value, message="hint"):
    ex = Exercise("00.f", calls={"a": Call(1.0)}, checks=[Check("c", 2, test, message)])
    return ex.judge({"a": value})[0]


def test_check_verdicts():
    assert _judge(lambda r: None, 1.0).passed and _judge(lambda r: True, 1.0).passed
    assert _judge(lambda r: np.bool_(True), 1.0).points == 2
    assert _judge(lambda r: False, 1.0).message == "hint"
    assert _judge(lambda r: "off by 3", 1.0).message == "off by 3: hint"

    def asserting(r):
        assert r["a"] == 2.0, f"got {r['a']}"
    assert _judge(asserting, 1.0).message == "got 1.0: hint"
    wrong_type = _judge(lambda r: r["a"] + 1.0, "text")
    assert not wrong_type.passed and "could not be judged (TypeError" in wrong_type.message
    failed = Exercise("00.f", calls={"a": Call(1.0)},
                      checks=[Check("c", 1, lambda r: r["a"])]).judge({}, {"a": "it hung"})
    assert failed == [CheckResult("00.f/c", 0, 1, False, "it hung")]


@pytest.mark.parametrize(("kwargs", "why"), [
    ({"id": "1.f"}, "NN.short_name"),
    ({"calls": {}}, "non-empty dict"),
    ({"checks": []}, "non-empty list"),
    ({"checks": [Check("c", 1, bool), Check("c", 1, bool)]}, "share a name"),
    ({"hidden": "dem_edu.heat.ftcs_step"}, "dotted names"),
    ({"timeout": 0}, "timeout"),
])
def test_exercise_declarations_are_validated(kwargs, why):
    base = {"id": "00.f", "calls": {"a": Call(1.0)}, "checks": [Check("c", 1, bool)]}
    with pytest.raises(ValueError, match=why):
        Exercise(**{**base, **kwargs})


def test_check_and_call_declarations_are_validated():
    with pytest.raises(ValueError, match="points"):
        Check("c", 0, bool)
    with pytest.raises(ValueError, match="name"):
        Check("has space", 1, bool)
    with pytest.raises(ValueError, match="plain data"):
        Call(lambda x: x)


def test_value_helpers_say_what_came_back():
    assert as_float(np.float64(2.5)) == 2.5 and as_float(np.array([3.0])) == 3.0
    with pytest.raises(AssertionError, match="is a str, expected a float"):
        as_float("1.0")
    with pytest.raises(AssertionError, match="is nan"):
        as_float(float("nan"))
    with pytest.raises(AssertionError, match=r"shape \(3,\), expected \(4,\)"):
        as_array(np.zeros(3), shape=(4,))
    with pytest.raises(AssertionError, match="NaN or inf"):
        as_array(np.array([1.0, np.nan]))
    assert as_array(np.zeros((2, 5)), shape=(2, None)).shape == (2, 5)
    with pytest.raises(AssertionError, match="tuple of 3 values, expected 2"):
        as_tuple((1, 2, 3), 2)


def test_observed_order_recovers_a_known_power():
    h = np.array([0.1, 0.05, 0.025])
    assert observed_order(h, 3.0 * h**1.5) == pytest.approx(1.5)
    with pytest.raises(AssertionError, match="zero"):
        observed_order(h, [1.0, 0.0, 1.0])


# -- registry ------------------------------------------------------------------------------------

def test_a_lesson_without_a_module_has_no_checks():
    with pytest.raises(NoChecks, match="no checks exist yet for lesson 96"):
        load_lesson("96")


def test_a_check_file_is_loaded_and_validated(tmp_path):
    good = load_checks_file(FIXTURE.parent / "lesson00_checks.py")
    assert good.lesson == "00" and good.max_score == 11
    with pytest.raises(ValueError, match="no such file"):
        load_checks_file(tmp_path / "none.py")


# -- reports -------------------------------------------------------------------------------------

RESULTS = [SubmissionResult("a.ipynb", "00", (CheckResult("00.f/c", 1.5, 2, False, "x, \"y\""),
                                               CheckResult("00.f/d", 1, 1, True, ""))),
           SubmissionResult("b.ipynb", "", (CheckResult("submission", 0, 0, False, "bad"),))]


def test_csv_report_has_the_exact_columns_and_one_row_per_check(tmp_path):
    path = write_csv(tmp_path / "scores.csv", RESULTS)
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    assert rows[0] == CSV_COLUMNS == ["submission", "lesson", "check", "points", "max_points",
                                      "message"]
    assert rows[1] == ["a.ipynb", "00", "00.f/c", "1.5", "2", 'x, "y"'] and len(rows) == 4
    assert [p.name for p in tmp_path.iterdir()] == ["scores.csv"]   # no temporary file left


def test_json_and_table_reports():
    data = json.loads(to_json(RESULTS[0]))
    assert data == {"submission": "a.ipynb", "lesson": "00", "score": 2.5, "max_score": 3,
                    "checks": [{"id": "00.f/c", "points": 1.5, "max_points": 2, "passed": False,
                                "message": 'x, "y"'},
                               {"id": "00.f/d", "points": 1, "max_points": 1, "passed": True,
                                "message": ""}]}
    assert isinstance(json.loads(to_json(RESULTS)), list)
    table = format_table(RESULTS[0])
    assert "total: 2.5/3" in table and "FAIL" in table and "pass" in table


def test_the_grading_process_parses_only_behind_the_lock():
    """CPython 3.11's ast.parse is not thread-safe (:mod:`dem_edu.grading.parsing`) and the
    grader parses in a thread pool: no grading module calls it but ``parsing.parse``."""
    import ast
    import pathlib

    import dem_edu.grading

    def calls(path):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        return sum(isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute)
                   and node.func.attr == "parse" and isinstance(node.func.value, ast.Name)
                   and node.func.value.id == "ast" for node in ast.walk(tree))

    found = {p.name: calls(p) for p in pathlib.Path(dem_edu.grading.__file__).parent.glob("*.py")}
    assert found.pop("parsing.py") == 1
    assert not {name: n for name, n in found.items() if n}
