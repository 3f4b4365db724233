"""The student version of a lesson: each solution replaced by a stub, outputs stripped.

Between a line ``### BEGIN SOLUTION`` and a line ``### END SOLUTION`` of every exercise cell, the
instructor's lines are replaced by one line ``raise NotImplementedError("...")`` at the indent
of the BEGIN line; the marker lines stay, so the student sees where the answer goes. Every code
cell loses its outputs and execution count. Nothing else changes (the notebook is written as
nbformat writes it: indent 1, sorted keys).

>>> print(strip_solution('def f(x):\\n    \"\"\"Double x.\"\"\"\\n    ### BEGIN SOLUTION\\n'
...                      '    return 2 * x\\n    ### END SOLUTION\\n', "00.f"), end="")
def f(x):
    \"\"\"Double x.\"\"\"
    ### BEGIN SOLUTION
    raise NotImplementedError("exercise 00.f: write your solution here")
    ### END SOLUTION
"""

from __future__ import annotations

import copy
import os
from pathlib import Path

from dem_edu.grading.notebook import (
    BEGIN,
    END,
    NotebookError,
    _set_source,
    cell_source,
    read_notebook,
    write_notebook,
)

__all__ = ["release", "release_data", "strip_solution"]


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
            out.append(f'{indent}raise NotImplementedError("exercise {exercise_id}: '
                       f'write your solution here")\n')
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


def release_data(data: dict) -> dict:
    """The student version of notebook ``data`` (a new dict; ``data`` is not changed)."""
    data = copy.deepcopy(data)
    for cell in data["cells"]:
        if cell.get("cell_type") != "code":
            continue
        cell["outputs"] = []
        cell["execution_count"] = None
        dem = cell.get("metadata", {}).get("dem_edu")
        if isinstance(dem, dict) and isinstance(dem.get("exercise"), str):
            _set_source(cell, strip_solution(cell_source(cell), dem["exercise"]))
    return data


def release(source: str | os.PathLike, out: str | os.PathLike) -> list[Path]:
    """Write the student version of every notebook in ``source`` (a folder or one ``.ipynb``)
    into the folder ``out``, under the same file names; return the paths written.

    Raises ``ValueError`` if ``source`` holds no notebook, if ``out`` is the folder of the
    instructor notebooks (they would be overwritten), or if a notebook is malformed.
    """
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
    return [write_notebook(data, out / path.name) for path, data in released]
