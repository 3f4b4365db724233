"""Scaling out: a dem_edu scene written for LAMMPS, run there, and read back.

* :mod:`dem_edu.lammps.export` -- a :class:`~dem_edu.dem.engine.Simulation` (or a scene) as a
  LAMMPS data file and input script, with every contact law mapped exactly, or refused by name;
* :mod:`dem_edu.lammps.runner` -- finding and running the ``lmp`` executable of the pinned
  PyPI package (``pip install "dem_edu[lammps]"``) and reading its log;
* :mod:`dem_edu.lammps.dump` -- LAMMPS dump files back into dem_edu's frame format
  (:mod:`dem_edu.dem.output`) and contact lists, so the measurements of
  :mod:`dem_edu.dem.measure` work on a LAMMPS run.

Nothing here imports LAMMPS: the exported files are plain text, and LAMMPS runs as a child
process.
"""

from dem_edu.lammps.dump import Snapshot, read_dump, read_run, snapshot
from dem_edu.lammps.export import Export, Inexpressible, export, export_scene
from dem_edu.lammps.runner import LammpsFailed, LammpsNotFound, find_lmp, run_lmp

__all__ = ["Export", "Inexpressible", "LammpsFailed", "LammpsNotFound", "Snapshot", "export",
           "export_scene", "find_lmp", "read_dump", "read_run", "run_lmp", "snapshot"]
