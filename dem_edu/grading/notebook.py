r"""Read a lesson notebook as JSON (no nbformat needed) and find its exercises.

The conventions (DESIGN.md "Grading"): the notebook metadata holds ``"dem_edu": {"lesson":
"NN"}``; an exercise is a code cell whose metadata holds ``"dem_edu": {"exercise":
"NN.short_name"}``; the cell is self-contained and defines one top-level function whose body
holds the solution between a line ``### BEGIN SOLUTION`` and a line ``### END SOLUTION``.
Which checks apply is read from these ids, never from the file name.

>>> nb = parse_notebook('{"nbformat": 4, "metadata": {"dem_edu": {"lesson": "01"}}, '
...                     '"cells": [{"cell_type": "code", "metadata": {"dem_edu": '
...                     '{"exercise": "01.f"}}, "source": ["def f(x):\\n", "    return x"]}]}')
>>> nb.lesson, list(nb.exercises()), nb.exercises()["01.f"].function
('01', ['01.f'], 'f')
"""

from __future__ import annotations

import ast
import json
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from dem_edu.grading.parsing import parse

__all__ = ["BEGIN", "END", "SETUP_TAG", "ExerciseCell", "Notebook", "NotebookError",
           "bound_names", "cell_source", "cell_tags", "function_name", "parse_notebook",
           "read_notebook", "replace_exercise_source", "runnable_source", "write_notebook"]

BEGIN = "### BEGIN SOLUTION"
END = "### END SOLUTION"
MAX_BYTES = 50_000_000          # a notebook larger than this is refused, not read
SETUP_TAG = "setup"             # a code cell tagged so runs before the exercise cells when graded
LESSON_ID = re.compile(r"^[0-9]{2}$")
EXERCISE_ID = re.compile(r"^([0-9]{2})\.([A-Za-z_][A-Za-z0-9_]*)$")


class NotebookError(ValueError):
    """The file is not a readable lesson notebook (the message says why)."""


def cell_source(cell: dict) -> str:
    """A cell's source as one string (nbformat stores a string or a list of lines)."""
    source = cell.get("source", "")
    if isinstance(source, list):
        return "".join(s for s in source if isinstance(s, str))
    return source if isinstance(source, str) else ""


def _set_source(cell: dict, text: str) -> None:
    """Store ``text`` keeping the cell's representation (list of lines or one string)."""
    if isinstance(cell.get("source"), list):
        cell["source"] = text.splitlines(keepends=True)
    else:
        cell["source"] = text


def cell_tags(cell: dict) -> list[str]:
    """The cell's tags (metadata ``tags``), strings only."""
    meta = cell.get("metadata") if isinstance(cell, dict) else None
    tags = meta.get("tags") if isinstance(meta, dict) else None
    return [t for t in tags if isinstance(t, str)] if isinstance(tags, list) else []


def _exercise_id(cell: dict) -> str | None:
    meta = cell.get("metadata") if isinstance(cell, dict) else None
    dem = meta.get("dem_edu") if isinstance(meta, dict) else None
    ex_id = dem.get("exercise") if isinstance(dem, dict) else None
    return ex_id if isinstance(ex_id, str) else None


def bound_names(source: str) -> dict[str, str]:
    """The names a cell binds (assignments, definitions, imports, loop targets) -> for a name
    bound by an import, the import that binds it (``"import numpy as np"``), else ``""``.
    A cell with a syntax error binds nothing."""
    try:
        tree = parse(runnable_source(source))
    except (SyntaxError, ValueError):
        return {}
    found: dict[str, str] = {}
    for node in ast.walk(tree):
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            for alias in node.names:
                if alias.name == "*":
                    continue
                name = alias.asname or alias.name.split(".", 1)[0]
                one = ast.ImportFrom(node.module, [alias], node.level) \
                    if isinstance(node, ast.ImportFrom) else ast.Import([alias])
                found.setdefault(name, ast.unparse(one))
        elif isinstance(node, ast.Name) and isinstance(node.ctx, ast.Store):
            found.setdefault(node.id, "")
        elif isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            found.setdefault(node.name, "")
    return found


def runnable_source(source: str) -> str:
    """The cell source as plain Python: IPython magics and shell lines become comments."""
    lines = []
    for line in source.splitlines():
        stripped = line.lstrip()
        if stripped.startswith(("%", "!")):
            line = line[: len(line) - len(stripped)] + "pass  # " + stripped
        lines.append(line)
    return "\n".join(lines) + "\n"


def function_name(source: str, prefer: str | None = None) -> str:
    """The name of the function an exercise cell defines.

    The cell should define exactly one top-level function; if it defines several (a student's
    helper), the one named ``prefer`` (the exercise's short name) is chosen. Raises
    ``NotebookError`` for a syntax error or a cell without a function.
    """
    try:
        tree = parse(runnable_source(source))
    except SyntaxError as exc:
        raise NotebookError(f"the exercise cell has a syntax error at line {exc.lineno}: "
                            f"{exc.msg}") from None
    names = [node.name for node in tree.body
             if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))]
    if prefer in names:
        return prefer
    if len(names) == 1:
        return names[0]
    if not names:
        raise NotebookError("the exercise cell defines no function")
    raise NotebookError(f"the exercise cell defines several functions {names} and none is "
                        f"named {prefer!r}")


@dataclass(frozen=True)
class ExerciseCell:
    """One exercise: its ``id`` ("NN.name"), cell ``index`` and ``source`` [text]."""

    id: str
    index: int
    source: str

    @property
    def short_name(self) -> str:
        return self.id.split(".", 1)[1]

    @property
    def function(self) -> str:
        """The function the cell defines (raises ``NotebookError`` if there is none)."""
        return function_name(self.source, prefer=self.short_name)


@dataclass(frozen=True)
class Notebook:
    """A notebook read as JSON: its ``lesson`` id (or None) and the raw ``data``."""

    data: dict[str, Any] = field(repr=False)
    lesson: str | None
    path: str = ""

    @property
    def cells(self) -> list[dict]:
        return self.data["cells"]

    def exercises(self) -> dict[str, ExerciseCell]:
        """Exercise cells by id, in notebook order; a repeated id keeps its last cell."""
        found: dict[str, ExerciseCell] = {}
        for index, cell in enumerate(self.cells):
            meta = cell.get("metadata") if isinstance(cell, dict) else None
            dem = meta.get("dem_edu") if isinstance(meta, dict) else None
            ex_id = dem.get("exercise") if isinstance(dem, dict) else None
            if cell.get("cell_type") == "code" and isinstance(ex_id, str):
                found.pop(ex_id, None)
                found[ex_id] = ExerciseCell(ex_id, index, cell_source(cell))
        return found

    def setup_cells(self) -> list[tuple[int, str]]:
        """The code cells tagged ``setup`` (not exercise cells), in notebook order: (cell
        number counted from 1, source as plain Python)."""
        return [(index + 1, runnable_source(cell_source(cell)))
                for index, cell in enumerate(self.cells)
                if cell.get("cell_type") == "code" and SETUP_TAG in cell_tags(cell)
                and _exercise_id(cell) is None]

    def other_names(self) -> dict[str, str]:
        """Names bound in the code cells the grader does not run (neither setup nor exercise
        cells) -> the import binding it, or ``""`` (see :func:`bound_names`)."""
        found: dict[str, str] = {}
        for cell in self.cells:
            if cell.get("cell_type") != "code" or SETUP_TAG in cell_tags(cell) or \
                    _exercise_id(cell) is not None:
                continue
            for name, how in bound_names(cell_source(cell)).items():
                if how or name not in found:
                    found[name] = how
        return found

    @property
    def settings(self) -> dict:
        """The notebook's ``dem_edu`` metadata (lesson id, ``hint_cost``...)."""
        meta = self.data.get("metadata")
        dem = meta.get("dem_edu") if isinstance(meta, dict) else None
        return dem if isinstance(dem, dict) else {}

    def hint_cost(self) -> float:
        """Points deducted per hint shown (metadata ``dem_edu.hint_cost``; 0 if absent or not
        a finite number >= 0)."""
        cost = self.settings.get("hint_cost", 0)
        if isinstance(cost, bool) or not isinstance(cost, (int, float)) or \
                not (0 <= cost < float("inf")):
            return 0.0
        return float(cost)

    def hints_shown(self) -> dict[str, set[int]]:
        """Exercise id -> the numbers of the hints whose output (``Hint k of n for NN.name:``,
        printed by :func:`dem_edu.grading.hint`) is left in the cell outputs."""
        from dem_edu.grading.student import HINT_LINE

        shown: dict[str, set[int]] = {}
        for cell in self.cells:
            outputs = cell.get("outputs") if cell.get("cell_type") == "code" else None
            if not isinstance(outputs, list):
                continue
            for out in outputs:
                if not isinstance(out, dict):
                    continue
                texts = [out.get("text")]
                data = out.get("data")
                if isinstance(data, dict):
                    texts.append(data.get("text/plain"))
                for text in texts:
                    if isinstance(text, list):
                        text = "".join(t for t in text if isinstance(t, str))
                    if not isinstance(text, str):
                        continue
                    for m in HINT_LINE.finditer(text):
                        shown.setdefault(m.group(3), set()).add(int(m.group(1)))
        return shown

    def find_exercise(self, exercise_id: str) -> ExerciseCell | None:
        """The cell of ``exercise_id``: by its metadata id, else (a student lost the metadata,
        e.g. by retyping the cell) the last code cell defining the function of that short
        name."""
        cell = self.exercises().get(exercise_id)
        if cell is not None:
            return cell
        short = exercise_id.split(".", 1)[-1]
        pattern = re.compile(rf"^(async\s+)?def\s+{re.escape(short)}\s*\(", re.MULTILINE)
        for index in range(len(self.cells) - 1, -1, -1):
            c = self.cells[index]
            if isinstance(c, dict) and c.get("cell_type") == "code" and \
                    pattern.search(cell_source(c)):
                return ExerciseCell(exercise_id, index, cell_source(c))
        return None


def parse_notebook(text: str | bytes, path: str = "") -> Notebook:
    """Parse notebook JSON text; raise ``NotebookError`` naming what is wrong."""
    where = f"{path}: " if path else ""
    try:
        data = json.loads(text)
    except (UnicodeDecodeError, ValueError, RecursionError) as exc:
        raise NotebookError(f"{where}not a notebook: the file is not valid JSON ({exc})") \
            from None
    if not isinstance(data, dict) or not isinstance(data.get("cells"), list):
        raise NotebookError(f"{where}not a notebook: no list of cells in the JSON")
    nbformat = data.get("nbformat")
    if nbformat != 4:
        raise NotebookError(f"{where}not a notebook of format 4 (nbformat = {nbformat!r})")
    if not all(isinstance(c, dict) for c in data["cells"]):
        raise NotebookError(f"{where}not a notebook: a cell is not a JSON object")
    meta = data.get("metadata")
    dem = meta.get("dem_edu") if isinstance(meta, dict) else None
    lesson = dem.get("lesson") if isinstance(dem, dict) else None
    if lesson is not None and (not isinstance(lesson, str) or not LESSON_ID.match(lesson)):
        raise NotebookError(f"{where}notebook metadata dem_edu.lesson = {lesson!r} is not a "
                            f"lesson id (two digits, e.g. \"01\")")
    return Notebook(data, lesson, path)


def read_notebook(path: str | os.PathLike) -> Notebook:
    """Read ``path`` as a lesson notebook; raise ``NotebookError`` for anything unreadable."""
    path = Path(path)
    try:
        size = path.stat().st_size
        if size > MAX_BYTES:
            raise NotebookError(f"{path}: not graded: the file is {size} bytes, larger than "
                                f"{MAX_BYTES}")
        text = path.read_bytes()
    except OSError as exc:
        raise NotebookError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    return parse_notebook(text, str(path))


def write_notebook(data: dict, path: str | os.PathLike, *, option: str = "path") -> Path:
    """Write notebook JSON as nbformat does (indent 1, sorted keys), atomically
    (:func:`dem_edu.files.write_atomic`; ``option`` names the path in its errors)."""
    from dem_edu.files import write_atomic

    text = json.dumps(data, indent=1, sort_keys=True, ensure_ascii=False) + "\n"
    return write_atomic(path, text, option=option)


def replace_exercise_source(data: dict, exercise_id: str, source: str) -> dict:
    """A copy of notebook ``data`` whose cell for ``exercise_id`` holds ``source`` instead.

    Used by the tests (wrong answers, hostile submissions); raises ``KeyError`` if the notebook
    has no such exercise cell.
    """
    copy = json.loads(json.dumps(data))
    cell = parse_notebook(json.dumps(copy)).exercises().get(exercise_id)
    if cell is None:
        raise KeyError(f"no exercise cell {exercise_id!r} in the notebook")
    _set_source(copy["cells"][cell.index], source)
    return copy
