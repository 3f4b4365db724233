"""Every released (student) lesson runs headless top to bottom, as Jupyter's Run All would.

The released version of each ``lessons/NN_*.ipynb`` (``dem-edu release``: solutions replaced by
stubs raising ``Unsolved``, the cells that use them tagged ``raises-exception``) is executed
with nbclient, one lesson per test so that pytest-xdist runs them in parallel. A cell that
fails without that tag fails the test. Each unsolved exercise must show as one line.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from dem_edu.grading.release import RAISES_TAG, release

LESSONS = sorted((Path(__file__).resolve().parent.parent / "lessons").glob("[0-9][0-9]_*.ipynb"))


@pytest.mark.parametrize("path", LESSONS, ids=[p.stem for p in LESSONS])
def test_released_lesson_runs_top_to_bottom(path, tmp_path, run_notebook):
    [student] = release(path, tmp_path / "student")
    nb = run_notebook(student, tmp_path)
    unsolved = []
    for cell in nb.cells:
        if cell.cell_type != "code":
            continue
        errors = [o for o in cell.get("outputs", []) if o.get("output_type") == "error"]
        if errors:
            assert RAISES_TAG in cell.metadata.get("tags", []), \
                f"{path.name}: an untagged cell raised: {errors[0].get('ename')}"
        unsolved += [o for o in errors if o.get("ename") == "Unsolved"]
    exercises = [c for c in json.loads(path.read_text(encoding="utf-8"))["cells"]
                 if c.get("metadata", {}).get("dem_edu", {}).get("exercise")]
    if exercises:
        assert unsolved, f"{path.name}: no cell showed an unsolved exercise"
    for out in unsolved:            # one line, naming the exercise
        assert len(out["traceback"]) == 1 and "not solved yet" in out["traceback"][0], \
            out["traceback"]
