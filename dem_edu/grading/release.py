"""The student version of a lesson: each solution replaced by a stub, outputs stripped.

Between a line ``### BEGIN SOLUTION`` and a line ``### END SOLUTION`` of every exercise cell, the
instructor's lines are replaced by two lines at the indent of the BEGIN line that raise
:class:`~dem_edu.grading.student.Unsolved` (a ``NotImplementedError`` naming the exercise); the
marker lines stay, so the student sees where the answer goes. Every code cell loses its outputs
and execution count. So that the released notebook runs top to bottom (Jupyter's Run All,
nbclient), every other code cell that uses a function of an exercise (by name, found with
``ast``; also through a name such a cell binds) is tagged ``raises-exception``; the stub's
error shows as one line there (``Unsolved._render_traceback_``). Nothing else
changes (the notebook is written as nbformat writes it: indent 1, sorted keys).

>>> print(strip_solution('def f(x):\\n    \"\"\"Double x.\"\"\"\\n    ### BEGIN SOLUTION\\n'
...                      '    return 2 * x\\n    ### END SOLUTION\\n', "00.f"), end="")
def f(x):
    \"\"\"Double x.\"\"\"
    ### BEGIN SOLUTION
    from dem_edu.grading import Unsolved
    raise Unsolved("00.f")
    ### END SOLUTION
"""

from __future__ import annotations

import ast
import copy
import os
from pathlib import Path

from dem_edu.errors import require_output_folder
from dem_edu.grading.notebook import (
    BEGIN,
    END,
    NotebookError,
    _set_source,
    bound_names,
    cell_source,
    function_name,
    read_notebook,
    runnable_source,
    write_notebook,
)
from dem_edu.grading.parsing import parse

__all__ = ["RAISES_TAG", "release", "release_data", "strip_solution", "tag_unsolved_uses"]

RAISES_TAG = "raises-exception"      # Jupyter and nbclient go on past such a cell's error
_GRADING_CALLS = {"check", "hint"}   # passing the function to these does not call it


def strip_solution(source: str, exercise_id: str) -> str:
    """Replace each solution region of a cell's ``source`` by a ``NotImplementedError`` stub.

    Raises ``NotebookError`` if the cell has no region, or an unbalanced or nested marker.
    """
    out: list[str] = []
    inside = False
    regions = 0
    for number, line in enumerate(source.splitlines(keepends=True), start=1):
        marker = line.strip()
        if marker == BEGIN:
            if inside:
                raise NotebookError(f"exercise {exercise_id}: line {number} opens a solution "
                                    f"inside another one")
            inside, regions = True, regions + 1
            indent = line[: len(line) - len(line.lstrip())]
            out.append(line if line.endswith("\n") else line + "\n")
            out.append(f"{indent}from dem_edu.grading import Unsolved\n")
            out.append(f'{indent}raise Unsolved("{exercise_id}")\n')
        elif marker == END:
            if not inside:
                raise NotebookError(f"exercise {exercise_id}: line {number} closes a solution "
                                    f"that was never opened")
            inside = False
            out.append(line)
        elif not inside:
            out.append(line)
    if inside:
        raise NotebookError(f"exercise {exercise_id}: a solution is opened but never closed "
                            f"(missing {END!r})")
    if regions == 0:
        raise NotebookError(f"exercise {exercise_id}: the cell has no solution between "
                            f"{BEGIN!r} and {END!r}")
    return "".join(out)


def _used_names(source: str) -> set[str] | None:
    """Names a cell reads, except a bare name passed to ``check``/``hint``; None if the cell
    does not parse."""
    try:
        tree = parse(runnable_source(source))
    except (SyntaxError, ValueError):
        return None
    passed = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and \
                node.func.id in _GRADING_CALLS:
            passed.update(id(a) for a in node.args if isinstance(a, ast.Name))
    return {node.id for node in ast.walk(tree) if isinstance(node, ast.Name)
            and isinstance(node.ctx, ast.Load) and id(node) not in passed}


def tag_unsolved_uses(cells: list[dict], functions: set[str]) -> list[int]:
    """Tag ``raises-exception`` every code cell (not an exercise cell) that uses one of the
    ``functions`` of unsolved exercises, or a name bound by a cell so tagged (its value comes
    from an unsolved exercise), in notebook order. Returns the indices tagged."""
    tainted, tagged = set(functions), []
    for index, cell in enumerate(cells):
        if cell.get("cell_type") != "code":
            continue
        dem = cell.get("metadata", {}).get("dem_edu") if isinstance(cell.get("metadata"),
                                                                    dict) else None
        if isinstance(dem, dict) and isinstance(dem.get("exercise"), str):
            continue
        source = cell_source(cell)
        used = _used_names(source)
        if used is None or not used & tainted:
            continue
        tainted |= set(bound_names(source))
        meta = cell.setdefault("metadata", {})
        tags = meta.get("tags") if isinstance(meta.get("tags"), list) else []
        if RAISES_TAG not in tags:
            meta["tags"] = [*tags, RAISES_TAG]
        tagged.append(index)
    return tagged


def release_data(data: dict) -> dict:
    """The student version of notebook ``data`` (a new dict; ``data`` is not changed)."""
    data = copy.deepcopy(data)
    functions: set[str] = set()
    for cell in data["cells"]:
        if cell.get("cell_type") != "code":
            continue
        cell["outputs"] = []
        cell["execution_count"] = None
        dem = cell.get("metadata", {}).get("dem_edu")
        if isinstance(dem, dict) and isinstance(dem.get("exercise"), str):
            source = cell_source(cell)
            try:
                functions.add(function_name(source, prefer=dem["exercise"].split(".", 1)[-1]))
            except NotebookError:
                pass
            _set_source(cell, strip_solution(source, dem["exercise"]))
    tag_unsolved_uses(data["cells"], functions)
    return data


def release(source: str | os.PathLike, out: str | os.PathLike) -> list[Path]:
    """Write the student version of every notebook in ``source`` (a folder or one ``.ipynb``)
    into the folder ``out``, under the same file names; return the paths written.

    Raises ``ValueError`` if ``source`` holds no notebook, if ``out`` is the folder of the
    instructor notebooks (they would be overwritten), or if a notebook is malformed.
    """
    require_output_folder("--out", out)    # "", an existing file, a missing or read-only parent
    source, out = Path(source), Path(out)
    if source.is_dir():
        notebooks = sorted(p for p in source.glob("*.ipynb") if p.is_file())
        folder = source
    elif source.is_file():
        notebooks, folder = [source], source.parent
    else:
        raise ValueError(f"LESSONS_DIR = {str(source)!r} does not exist")
    if not notebooks:
        raise ValueError(f"LESSONS_DIR = {str(source)!r} holds no .ipynb notebook")
    if out.exists() and out.resolve() == folder.resolve():
        raise ValueError(f"--out = {str(out)!r} is the instructor folder: the solutions would "
                         f"be overwritten; choose another folder")
    released = [(path, release_data(read_notebook(path).data)) for path in notebooks]
    out.mkdir(parents=True, exist_ok=True)
    return [write_notebook(data, out / path.name, option="--out") for path, data in released]
