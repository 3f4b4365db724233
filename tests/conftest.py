"""Fixtures shared by the test modules."""

from __future__ import annotations

import os
from pathlib import Path

import pytest


@pytest.fixture
def run_notebook():
    """``run_notebook(path, cwd)``: execute the notebook at ``path`` headless (nbclient, the
    Agg backend, working folder ``cwd``) and return it with its outputs; a cell that raises
    without the ``raises-exception`` tag fails the test."""
    nbformat = pytest.importorskip("nbformat")
    nbclient = pytest.importorskip("nbclient")

    def execute(path: Path, cwd: Path):
        nb = nbformat.read(path, as_version=4)
        env_backend = os.environ.get("MPLBACKEND")
        os.environ["MPLBACKEND"] = "Agg"
        try:
            client = nbclient.NotebookClient(nb, timeout=120, kernel_name="python3",
                                             resources={"metadata": {"path": str(cwd)}})
            client.execute()
        finally:
            if env_backend is None:
                os.environ.pop("MPLBACKEND", None)
            else:
                os.environ["MPLBACKEND"] = env_backend
        return nb

    return execute
