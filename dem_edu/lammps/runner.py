r"""Running LAMMPS: the ``lmp`` executable of the pinned PyPI package, as a child process.

``pip install "dem_edu[lammps]"`` installs ``lammps[mpi]==2025.7.22.4.0``: its ``lmp`` and its
``liblammps``, which needs ``libmpi.so.12``. That library comes with the ``mpich`` package
into the environment's ``lib/`` folder, where the dynamic loader does not look, so the child
gets that folder prepended to ``LD_LIBRARY_PATH`` (:func:`lammps_env`; a Python process that
imports the ``lammps`` module itself needs the variable set before it starts). ``lmp`` is
looked up beside ``sys.executable``, then on ``PATH``. One process, ``OMP_NUM_THREADS=1``
unless the caller says otherwise; several cores go through ``mpirun`` (README, "Scaling out").

Errors: :class:`LammpsNotFound` (a ``ValueError``: the command line prints its one line with
the install hint and exits 2) when there is no ``lmp``; :class:`LammpsFailed` when LAMMPS exits
with an error (its last ``ERROR`` line is quoted) or its log lacks what was asked for.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

from dem_edu.errors import SimulationDiverged

__all__ = ["INSTALL_HINT", "LammpsFailed", "LammpsNotFound", "demedu_line", "find_lmp",
           "lammps_env", "loop_times", "run_lmp"]

INSTALL_HINT = 'LAMMPS is not installed: pip install "dem_edu[lammps]"'


class LammpsNotFound(ValueError):
    """No ``lmp`` executable beside the interpreter or on PATH."""


class LammpsFailed(SimulationDiverged):
    """LAMMPS ran but exited with an error (lost atoms, a bad setting), or its log lacks an
    expected line: a failed run (the command line's exit status 3)."""


def find_lmp() -> str:
    """Path of the ``lmp`` executable: beside ``sys.executable``, else on PATH."""
    beside = Path(sys.executable).parent / "lmp"
    if beside.is_file() and os.access(beside, os.X_OK):
        return str(beside)
    found = shutil.which("lmp")
    if found is None:
        raise LammpsNotFound(INSTALL_HINT)
    return found


def lammps_env(lmp: str, threads: int = 1) -> dict[str, str]:
    """Environment for a LAMMPS child: ``OMP_NUM_THREADS=threads`` and the environment's
    ``lib/`` folders (of ``sys.prefix`` and of the folder above ``lmp``'s ``bin/``) first on
    ``LD_LIBRARY_PATH``."""
    env = dict(os.environ)
    env["OMP_NUM_THREADS"] = str(int(threads))
    libs = []
    for prefix in (Path(sys.prefix), Path(lmp).resolve().parent.parent):
        lib = prefix / "lib"
        if lib.is_dir() and str(lib) not in libs:
            libs.append(str(lib))
    old = env.get("LD_LIBRARY_PATH")
    env["LD_LIBRARY_PATH"] = os.pathsep.join(libs + ([old] if old else []))
    return env


def run_lmp(script: str | None, workdir: str | os.PathLike, *, input_name: str = "in.lammps",
            timeout_s: float | None = None, threads: int = 1) -> str:
    """Run LAMMPS in ``workdir`` on ``input_name`` (written from ``script`` first, unless
    ``script`` is None) and return the text of its log (``log.lammps``).

    Raises :class:`LammpsNotFound`, :class:`LammpsFailed` (non-zero exit, quoting LAMMPS's last
    ERROR line) or ``subprocess.TimeoutExpired`` after ``timeout_s`` [s]."""
    work = Path(workdir)
    lmp = find_lmp()
    if script is not None:
        (work / input_name).write_text(script)
    cmd = [lmp, "-in", input_name, "-log", "log.lammps", "-screen", "none", "-nocite"]
    try:
        proc = subprocess.run(cmd, cwd=work, env=lammps_env(lmp, threads), capture_output=True,
                              text=True, timeout=timeout_s, check=False)
    except FileNotFoundError as exc:
        raise LammpsNotFound(INSTALL_HINT) from exc
    log_path = work / "log.lammps"
    log = log_path.read_text() if log_path.exists() else ""
    if proc.returncode != 0:
        errors = [ln for ln in (log + proc.stdout + proc.stderr).splitlines()
                  if "ERROR" in ln or "error while loading" in ln]
        detail = errors[-1].strip() if errors else (proc.stderr.strip()[-300:] or "no output")
        raise LammpsFailed(f"LAMMPS exited with status {proc.returncode}: {detail}")
    return log


_LOOP = re.compile(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", re.M)


def loop_times(log: str) -> list[tuple[float, int, int, int]]:
    """(loop time [s], processes, steps, atoms) of every ``run`` in a LAMMPS log, in order."""
    return [(float(t), int(p), int(s), int(a)) for t, p, s, a in _LOOP.findall(log)]


def demedu_line(log: str, tag: str) -> dict[str, float]:
    """The ``key value`` pairs of the last ``DEMEDU <tag> k1 v1 k2 v2 ...`` line of a log (the
    lines an exported script prints with ``print``)."""
    found = re.findall(rf"^DEMEDU {re.escape(tag)} (.+)$", log, re.M)
    if not found:
        raise LammpsFailed(f"the LAMMPS log has no 'DEMEDU {tag}' line")
    words = found[-1].split()
    return {k: float(v) for k, v in zip(words[::2], words[1::2], strict=True)}
