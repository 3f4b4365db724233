"""The grading features an exercise can ask for: setup cells, hints and their cost, feedback
that locates an error, the rules "vectorised" and "inputs unchanged", the released notebook's
stubs and tags, and grading a course into a report, a gradebook and feedback files.

Expected values come from the definitions (the line events Python reports for a loop, the
points declared, the hints printed), never from running the code under test."""

from __future__ import annotations

import csv
import json
import os
import textwrap
from pathlib import Path

import numpy as np
import pytest

from dem_edu import cli
from dem_edu.grading import (
    Call,
    CallFailed,
    Check,
    CheckResult,
    Exercise,
    assert_close,
    first_mismatch,
    grade_notebooks,
    hint,
)
from dem_edu.grading.grader import explain_name_error, grade_source, hint_deductions
from dem_edu.grading.notebook import parse_notebook, read_notebook, write_notebook
from dem_edu.grading.registry import load_checks, register_lesson, unregister_lesson
from dem_edu.grading.release import RAISES_TAG, tag_unsolved_uses
from dem_edu.grading.report import feedback_markdown, gradebook_text, submission_keys
from dem_edu.grading.sandbox import run_calls
from dem_edu.grading.student import Unsolved, reset_hints

HERE = Path(__file__).resolve().parent / "grading_fixtures"
NOTEBOOK = HERE / "lesson00.ipynb"
CHECKS = HERE / "lesson00_checks.py"
FD, EULER, PLOT = "00.forward_difference", "00.euler_decay", "00.plot_decay"
FD_NO_IMPORT = '''  # line 1 is empty: np is used on line 5
def forward_difference(u, h):
    """Forward difference, using np from a setup cell and SCALE from two of them."""
    ### BEGIN SOLUTION
    u = np.asarray(u, dtype=float)
    return SCALE * (u[1:] - u[:-1]) / h
    ### END SOLUTION
'''


@pytest.fixture(scope="module", autouse=True)
def fixture_lesson():
    checks = register_lesson(CHECKS)
    yield checks
    unregister_lesson("00")


def _code(source: str, tags=(), **dem) -> dict:
    meta = {"tags": list(tags)} if tags else {}
    if dem:
        meta["dem_edu"] = dem
    return {"cell_type": "code", "metadata": meta, "source": textwrap.dedent(source),
            "outputs": [], "execution_count": None}


def _notebook(tmp_path: Path, name: str, cells_before: list[dict], replace: dict[str, str],
              outputs: dict[str, list] | None = None, **settings) -> Path:
    """The fixture notebook with ``cells_before`` put first, exercise sources replaced and
    outputs added to exercise cells; ``settings`` go into the dem_edu metadata."""
    data = read_notebook(NOTEBOOK).data
    for cell in data["cells"]:
        ex = cell.get("metadata", {}).get("dem_edu", {}).get("exercise")
        if ex in replace:
            cell["source"] = textwrap.dedent(replace[ex])
        if outputs and ex in outputs:
            cell["outputs"] = outputs[ex]
    data["cells"][:0] = cells_before
    data["metadata"]["dem_edu"].update(settings)
    return write_notebook(data, tmp_path / name)


# -- setup cells ---------------------------------------------------------------------------------

def test_setup_cells_run_first_in_order_and_a_missing_import_is_explained(tmp_path):
    setup = [_code("import numpy as np\nSCALE = 2.0\n", tags=["setup"]),
             _code("SCALE = SCALE / 2\n", tags=["setup"])]      # in order: SCALE = 1
    tagged = _notebook(tmp_path, "tagged.ipynb", setup, {FD: FD_NO_IMPORT})
    untagged = _notebook(tmp_path, "untagged.ipynb",
                         [_code("import numpy as np\nSCALE = 1.0\n")], {FD: FD_NO_IMPORT})
    good, bad = grade_notebooks([tagged, untagged], only=[FD], jobs=2)
    assert good.score == good.max_score == 5, [c.message for c in good.checks]
    assert bad.score == 0
    message = bad.checks[0].message
    assert message.startswith("name 'np' is not defined (line 5 of the exercise cell): the "
                              "grader runs only the exercise cells and cells tagged setup; "
                              "import np inside the exercise (import numpy as np) or tag the "
                              "import cell 'setup'"), message
    assert "\n" not in message


def test_explaining_a_name_error():
    names = {"g": "", "fd": "import dem_edu.fd as fd"}
    assert explain_name_error("NameError: name 'g' is not defined", names).endswith(
        "define g inside the exercise or tag the cell that defines it 'setup'")
    assert "(import dem_edu.fd as fd)" in explain_name_error(
        "NameError: name 'fd' is not defined", names)
    other = "NameError: name 'typo' is not defined"
    assert explain_name_error(other, names) == other
    assert explain_name_error("ValueError: x", names) == "ValueError: x"


def test_a_setup_cell_cannot_bring_back_a_hidden_function():
    setup = textwrap.dedent("""
        import importlib, runpy, sys
        import dem_edu.heat as heat
        heat = importlib.reload(heat)                   # the module runs again
        held = heat.alpha_number                        # a reference taken after the reload
        from dem_edu.heat import alpha_number as imported
        del sys.modules["dem_edu.heat"]
        import dem_edu.heat as fresh                    # a fresh import
        """)
    source = textwrap.dedent("""
        import runpy
        def f(how):
            if how == "reloaded":
                return heat.alpha_number(1e-3, 1.0, 0.1)
            if how == "held":
                return held(1e-3, 1.0, 0.1)
            if how == "imported":
                return imported(1e-3, 1.0, 0.1)
            if how == "fresh":
                return fresh.alpha_number(1e-3, 1.0, 0.1)
            if how == "runpy":
                return runpy.run_path(heat.__file__)["alpha_number"](1e-3, 1.0, 0.1)
            return 1e-3 * 1.0 / 0.1**2                  # written by hand: allowed
        """)
    calls = {k: Call(k) for k in ("reloaded", "held", "imported", "fresh", "runpy", "own")}
    outcome = run_calls("03.alpha", source, "f", calls, ["dem_edu.heat.alpha_number"],
                        timeout=20, setup=[(1, setup)])
    assert outcome.cell_error is None, outcome.cell_error
    assert outcome.values == {"own": pytest.approx(0.1)}
    assert set(outcome.errors) == set(calls) - {"own"}
    assert all("not available while grading" in m for m in outcome.errors.values()), \
        outcome.errors


# -- hints ---------------------------------------------------------------------------------------

def test_hints_are_declared_in_order_and_validated():
    base = {"id": "00.f", "calls": {"a": Call(1.0)}, "checks": [Check("c", 1, bool)]}
    assert Exercise(**base, hints=["one", "two"]).hints == ("one", "two")
    for bad in ("a single string", ["ok", ""], ["ok", 3]):
        with pytest.raises(ValueError, match="hints must be a list of non-empty strings"):
            Exercise(**base, hints=bad)


def test_hint_prints_the_next_hint_then_says_there_are_no_more(capsys, fixture_lesson):
    reset_hints()
    hints = fixture_lesson.exercises[FD].hints
    for _ in range(3):
        hint(FD)
    out = capsys.readouterr().out.splitlines()
    assert out == [f"Hint 1 of 2 for {FD}: {hints[0]}", f"Hint 2 of 2 for {FD}: {hints[1]}",
                   f"No more hints for {FD}: all 2 have been shown."]
    hint(PLOT)
    hint("97.nothing")
    out = capsys.readouterr().out
    assert "this exercise has no hints" in out and "no hints available" in out
    reset_hints()


def _stream(text: str) -> dict:
    return {"output_type": "stream", "name": "stdout", "text": [text]}


def test_hints_left_in_the_outputs_cost_points_never_below_zero(fixture_lesson):
    data = read_notebook(NOTEBOOK).data
    data["metadata"]["dem_edu"]["hint_cost"] = 0.5
    cells = {c.get("metadata", {}).get("dem_edu", {}).get("exercise"): c for c in data["cells"]}
    cells[FD]["outputs"] = [_stream(f"Hint 1 of 2 for {FD}: a\nHint 2 of 2 for {FD}: b\n"),
                            _stream(f"Hint 1 of 2 for {FD}: a\n"),          # shown again
                            _stream(f"No more hints for {FD}: all 2 have been shown.\n")]
    cells[EULER]["outputs"] = [{"output_type": "execute_result", "execution_count": 1,
                                "metadata": {}, "data": {"text/plain": f"Hint 1 of 1 for "
                                                                       f"{EULER}: c"}}]
    nb = parse_notebook(json.dumps(data))
    assert nb.hint_cost() == 0.5
    assert nb.hints_shown() == {FD: {1, 2}, EULER: {1}}
    exercises = list(fixture_lesson.exercises.values())
    results = [CheckResult(f"{FD}/exact_for_linear", 2, 2, True, ""),
               CheckResult(f"{FD}/first_order", 2, 2, True, ""),
               CheckResult(f"{EULER}/euler_recursion", 0, 2, False, "x"),
               CheckResult(f"{EULER}/first_order", 0.25, 1, False, "x")]
    rows = {r.id: r for r in hint_deductions(nb, exercises, results)}
    assert set(rows) == {f"{FD}/hints", f"{EULER}/hints"}
    assert rows[f"{FD}/hints"].points == -1.0            # 2 distinct hints x 0.5
    assert rows[f"{EULER}/hints"].points == -0.25        # capped at the 0.25 it earned
    assert all(r.max_points == 0 for r in rows.values())
    assert hint_deductions(nb, exercises, results, cost=0.0) == []
    assert hint_deductions(nb, exercises, results, cost=2.0)[0].points == -4.0
    data["metadata"]["dem_edu"]["hint_cost"] = "free"     # not a number: no cost
    assert parse_notebook(json.dumps(data)).hint_cost() == 0.0


# -- feedback that locates the error -------------------------------------------------------------

def test_first_mismatch_names_the_place_the_values_and_the_input():
    want = np.zeros(12)
    want[10] = 0.3125
    assert first_mismatch(np.zeros(12), want, input_desc="T = bump") == \
        "at T = bump, index 10: got 0, expected 0.3125"
    assert first_mismatch(want.copy(), want) is None
    nan = want.copy()
    nan[3] = np.nan
    assert first_mismatch(nan, want) == "index 3: got nan, expected 0"
    assert first_mismatch(np.ones((2, 2)), np.array([[1.0, 1.0], [1.0, 2.0]])) == \
        "index (1, 1): got 1, expected 2"
    assert first_mismatch(np.ones(3), np.ones(4)) == "got shape (3,), expected (4,)"
    assert first_mismatch(1.0 + 1e-6, 1.0, rtol=1e-9, input_desc="x = 1") == \
        "at x = 1: got 1, expected 1"
    assert first_mismatch([np.inf], [np.inf]) is None


def test_assert_close_fails_with_the_location():
    with pytest.raises(AssertionError, match=r"^at h = 0\.1, index 1: got 5, expected 4$"):
        assert_close([1.0, 5.0], [1.0, 4.0], input_desc="h = 0.1")
    with pytest.raises(AssertionError, match="is a str, expected a float"):
        assert_close("1.0", 1.0)
    assert assert_close((1.0, 2.0), np.array([1.0, 2.0])).tolist() == [1.0, 2.0]


# -- rules: vectorised, inputs unchanged ----------------------------------------------------------

def _doubles(r):
    for name in ("small", "large"):
        x = r.calls[name].args[0]
        assert_close(r[name], 2.0 * x, input_desc=f"x = {name}")


RULES = Exercise("00.double", calls={"small": Call(np.arange(10.0)),
                                     "large": Call(np.arange(1000.0))},
                 checks=[Check("doubles", 1, _doubles)],
                 vectorised=("small", "large"), unchanged_inputs=True)

RULE_ANSWERS = {
    "vectorised": ("def double(x):\n    return 2.0 * x\n", set(), ""),
    # settrace reports a line event for "out = []", for the for line at each of the n + 1
    # times it is evaluated, for the body n times and for the return: 2n + 3 lines
    "loop": ("def double(x):\n    out = []\n    for v in x:\n        out.append(2.0 * v)\n"
             "    return __import__('numpy').array(out)\n", {"vectorised"},
             "ran 2003 lines for call 'large' but 23 for the smaller input 'small'"),
    "in_place": ("def double(x):\n    x *= 2.0\n    return x\n", {"inputs_unchanged"},
                 "call 'small' changed its input argument 'x' in place"),
    "untraced": ("import sys\ndef double(x):\n    sys.settrace(None)\n    return 2.0 * x\n",
                 {"vectorised"}, "could not be counted"),
}


def test_rule_checks_are_added_once_and_validated():
    assert [c.name for c in RULES.checks] == ["doubles", "vectorised", "inputs_unchanged"]
    assert RULES.traced_calls == ("small", "large") and RULES.watched_calls == ("small", "large")
    from dataclasses import replace

    assert [c.name for c in replace(RULES, timeout=5.0).checks] == \
        ["doubles", "vectorised", "inputs_unchanged"]
    with pytest.raises(ValueError, match="vectorised = .* must name two of the calls"):
        Exercise("00.f", calls={"a": Call(1.0)}, checks=[Check("c", 1, bool)],
                 vectorised=("a", "b"))
    with pytest.raises(ValueError, match="unchanged_inputs"):
        Exercise("00.f", calls={"a": Call(1.0)}, checks=[Check("c", 1, bool)],
                 unchanged_inputs=["zz"])
    # a failed call: the rule reads it and fails with the call's reason
    judged = RULES.judge({}, {"small": "NotImplementedError: x", "large": "NotImplementedError"})
    assert all(not c.passed and "NotImplementedError" in c.message for c in judged)
    with pytest.raises(CallFailed):
        from dem_edu.grading.checks import Results

        Results({}, {"a": "it hung"}, {"a": Call(1.0)}, {"a": 3}).line_count("a")


@pytest.mark.parametrize("answer", list(RULE_ANSWERS))
def test_rules_judge_what_the_child_measured(answer):
    source, failing, cause = RULE_ANSWERS[answer]
    results, errors = grade_source(RULES, source)
    assert errors == []
    failed = {c.id.split("/", 1)[1]: c.message for c in results if not c.passed}
    assert set(failed) == failing, failed
    if cause:
        assert any(cause in m for m in failed.values()), failed


# -- the release: stubs and tags ----------------------------------------------------------------

def test_cells_using_an_unsolved_function_are_tagged():
    cells = [_code("def f(x):\n    return x\n", exercise="00.f"),
             _code("from dem_edu.grading import check, hint\ncheck('00.f', f)\nhint('00.f')\n"),
             _code("y = f(2.0)\n"),
             _code("print(y + 1)\n"),                      # uses what f produced
             _code("z = 3\nprint(z)\n"),
             _code("g = lambda: f\n", tags=["keep"]),
             _code("def broken(:\n"),
             {"cell_type": "markdown", "metadata": {}, "source": "f(1)"}]
    assert tag_unsolved_uses(cells, {"f"}) == [2, 3, 5]
    assert cells[5]["metadata"]["tags"] == ["keep", RAISES_TAG]
    assert "tags" not in cells[1]["metadata"] and "tags" not in cells[0]["metadata"]
    assert tag_unsolved_uses(cells, {"f"}) == [2, 3, 5]       # no tag twice
    assert cells[5]["metadata"]["tags"] == ["keep", RAISES_TAG]


def test_an_unsolved_exercise_shows_as_one_line_in_ipython():
    exc = Unsolved("03.ftcs_step")
    assert isinstance(exc, NotImplementedError)
    assert exc._render_traceback_() == ["Unsolved: exercise 03.ftcs_step is not solved yet: "
                                        "write your solution between ### BEGIN SOLUTION and "
                                        "### END SOLUTION"]


# -- grading a course ----------------------------------------------------------------------------

ONLY_EULER = '''
from dataclasses import replace

from dem_edu.grading import Check
from dem_edu.grading.lesson00_shipped import EULER

def _positive(r):
    assert r["basic"][-1] > 0, "y went negative"

# instructor checks: the shipped exercise plus one hidden check
EXERCISES = [replace(EULER, checks=(*EULER.checks, Check("stays_positive", 1, _positive)))]
'''


@pytest.fixture()
def instructor_checks(tmp_path):
    folder = tmp_path / "instructor_checks"
    folder.mkdir()
    (folder / "lesson00_only_euler.py").write_text(
        ONLY_EULER.replace("dem_edu.grading.lesson00_shipped", "lesson00_shipped"))
    # the shipped module, importable by name for the instructor module above
    shipped = tmp_path / "shipped"
    shipped.mkdir()
    (shipped / "lesson00_shipped.py").write_text(CHECKS.read_text())
    import sys

    sys.path.insert(0, str(shipped))
    yield folder
    sys.path.remove(str(shipped))
    sys.modules.pop("lesson00_shipped", None)
    register_lesson(CHECKS)


def test_grading_a_course_writes_report_gradebook_and_feedback(tmp_path, instructor_checks,
                                                              capsys):
    wrong_euler = "import numpy as np\ndef euler_decay(y0, k, dt, n):\n" \
                  "    return y0 * (1.0 + k * dt) ** np.arange(n + 1)\n"
    cls = tmp_path / "class"
    (cls / "a").mkdir(parents=True)
    (cls / "b").mkdir()
    hints_out = {EULER: [_stream(f"Hint 1 of 1 for {EULER}: start\n")]}
    _notebook(cls / "a", "alice.ipynb", [], {}, hints_out, hint_cost=0.5)
    _notebook(cls / "b", "alice.ipynb", [], {EULER: wrong_euler})     # the same stem
    _notebook(cls, "=bob.ipynb", [], {EULER: wrong_euler}, hints_out, hint_cost=0.5)
    report, book, feedback = tmp_path / "scores.csv", tmp_path / "book.csv", tmp_path / "fb"
    code = cli.main(["grade", str(cls), "--report", str(report), "--gradebook", str(book),
                     "--feedback", str(feedback), "--checks", str(instructor_checks),
                     "--jobs", "2", "--quiet"])
    assert code == 0, capsys.readouterr().err
    with open(report, newline="") as fh:
        long = list(csv.DictReader(fh))
    with open(book, newline="") as fh:
        wide = list(csv.reader(fh))
    # the instructor folder replaced the shipped lesson: one exercise, 3 + 1 points
    assert wide[0] == ["submission", EULER, "total"]
    keys = {row[0]: row for row in wide[1:]}
    assert set(keys) == {"a/alice", "b/alice", "'=bob"}
    assert keys["a/alice"][1:] == ["3.5", "3.5"]          # 4 points, one hint at 0.5
    assert keys["b/alice"][1:] == ["1", "1"]              # only stays_positive passes
    assert keys["'=bob"][1:] == ["0.5", "0.5"]            # 1 point, one hint at 0.5
    sums: dict[str, float] = {}
    for row in long:
        sums[row["submission"]] = sums.get(row["submission"], 0.0) + float(row["points"])
    totals = {Path(s.lstrip("'")).parent.name + "/" + Path(s).stem if "alice" in s
              else "'" + Path(s.lstrip("'")).stem: t for s, t in sums.items()}
    assert {k: float(v[-1]) for k, v in keys.items()} == totals
    assert any(r["check"] == f"{EULER}/hints" and r["points"] == "-0.5" for r in long)
    files = sorted(p.name for p in feedback.iterdir())
    assert files == ["=bob.md", "a__alice.md", "b__alice.md"]
    text = (feedback / "a__alice.md").read_text()
    assert f"## {EULER.replace('_', chr(92) + '_')}: 3.5/4 points" in text
    assert "- PASS euler\\_recursion (2/2)" in text and "- HINTS -0.5 points: 1 hint" in text
    assert text.rstrip().endswith("**Total: 3.5/4 points**")
    assert "- FAIL euler\\_recursion (0/2): at y0 = 1.5" in (feedback / "b__alice.md").read_text()
    assert not [p for p in tmp_path.iterdir() if ".tmp" in p.name]


def test_gradebook_totals_are_the_sums_and_keys_stay_unique():
    results = [SubmissionLike("x/s.ipynb", [("00.a/c", 1.5, 2), ("00.a/hints", -0.5, 0),
                                            ("00.b/c", 2, 2)]),
               SubmissionLike("y/s.ipynb", [("submission", 0, 0)])]
    text = gradebook_text(results)
    assert text.splitlines() == ["submission,00.a,00.b,total", "x/s,1,2,3", "y/s,,,0"]
    assert submission_keys(results) == ["x/s", "y/s"]
    md = feedback_markdown(results[0])
    assert "- HINTS -0.5 points" in md and "**Total: 3/4 points**" in md


def SubmissionLike(path, rows):  # noqa: N802 - reads as the class it builds
    from dem_edu.grading.report import SubmissionResult

    return SubmissionResult(path, "00", tuple(CheckResult(i, p, m, p == m, "" if p == m else
                                                          "<b>x</b>") for i, p, m in rows))


def test_bad_output_paths_stop_before_grading(tmp_path, capsys):
    file = tmp_path / "a_file"
    file.write_text("x")
    empty = tmp_path / "no_checks"
    empty.mkdir()
    twice = tmp_path / "twice"
    twice.mkdir()
    for name in ("one.py", "two.py"):
        (twice / name).write_text(CHECKS.read_text())
    cases = [(["--report", str(tmp_path / "missing" / "r.csv")], "--report"),
             (["--gradebook", str(tmp_path)], "--gradebook"),
             (["--feedback", str(file)], "--feedback"),
             (["--feedback", str(tmp_path / "missing" / "fb")], "--feedback"),
             (["--report", str(tmp_path / "r.csv"), "--gradebook", str(tmp_path / "r.csv")],
              "--gradebook"),
             (["--checks", str(empty)], "--checks"),
             (["--checks", str(twice)], "--checks"),
             (["--hint-cost", "-1"], "--hint-cost")]
    if os.geteuid() != 0:
        locked = tmp_path / "locked"
        locked.mkdir(mode=0o500)
        cases.append((["--report", str(locked / "r.csv")], "--report"))
        cases.append((["--feedback", str(locked)], "--feedback"))
    for flags, flag in cases:
        assert cli.main(["grade", str(NOTEBOOK), "--quiet", *flags]) == 2, flags
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and flag in err and "Traceback" not in err, err
    assert not (tmp_path / "r.csv").exists() and not (tmp_path / "missing").exists()
    register_lesson(CHECKS)


def test_a_checks_folder_registers_one_module_per_lesson(tmp_path):
    folder = tmp_path / "checks"
    folder.mkdir()
    (folder / "lesson00.py").write_text(CHECKS.read_text())
    (folder / "_helpers.py").write_text("raise RuntimeError('not a check module')\n")
    [checks] = load_checks(folder)
    assert checks.lesson == "00" and set(checks.exercises) == {FD, EULER, PLOT}
    assert load_checks(CHECKS)[0].lesson == "00"
    with pytest.raises(ValueError, match="no such file or folder"):
        load_checks(tmp_path / "nope")
