r"""LAMMPS dump files back into dem_edu's frame format, and a snapshot the measurements read.

An exported run (:func:`dem_edu.lammps.export.export`) writes, every ``every`` steps:

* ``atoms.dump`` -- ``id type radius mass x y z vx vy vz omegax omegay omegaz``, sorted by id;
* ``pairs.dump`` -- ``compute pair/local``'s pairs within the pair cutoff: the two ids, the
  central force ``fx fy fz`` = F_n (x_i - x_j)/r and the tangential force ``p1 p2 p3``
  (``single()``'s first three extra values in both granular pair styles): their sum is the
  force on the first atom by the second;
* ``wall<K>.dump`` -- per particle touching wall K: its id, the contact flag, the force on the
  particle and the contact point q (the wall fix's ``contacts`` array, columns 1-7);
* ``dem_edu.json`` -- what the frames need and a dump does not hold: Δt, the dimension, disks
  or spheres, gravity, the periodic box and the number of walls.

:func:`read_dump` parses one dump (text, any columns) into per-step arrays; :func:`read_run`
turns a run's folder into :class:`LammpsRun`: ``frames`` with the keys and shapes of
:mod:`dem_edu.dem.output` (rows in id order, so row k is dem_edu's particle k; energies,
coordination and wall forces computed here the way the engine computes them: touching is
δ = a_i + a_j - |x_i - x_j| > 0, the force on a wall is minus the sum of its contacts' forces)
and the contacts of every frame. :func:`snapshot` gives one frame as a :class:`Snapshot`, which
has the attributes :mod:`dem_edu.dem.measure` reads from a simulation (``x``, ``v``,
``radius``, ``mass``, ``gravity``, ``box``, ``particles``, ``contacts()``), so the Love-Weber
stress, the weight above a plane and the profiles are computed for a LAMMPS run by the same
functions as for dem_edu's own.

A pair straddling two MPI processes is listed by both with ``newton off``: rows with the same
two ids are kept once.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from dem_edu.dem.engine import Contacts
from dem_edu.dem.neighbors import Box, _minimum_image
from dem_edu.dem.particles import Particles, particles

__all__ = ["LammpsRun", "META", "Snapshot", "read_dump", "read_run", "snapshot"]

#: The metadata file an export writes beside its input.
META = "dem_edu.json"


@dataclass(frozen=True)
class DumpFrame:
    """One step of a dump: ``step``, ``columns`` (names as in the ITEM line) and ``values``
    (rows, columns) float."""

    step: int
    columns: tuple[str, ...]
    values: np.ndarray

    def column(self, name: str) -> np.ndarray:
        """The column called ``name`` (rows,)."""
        return self.values[:, self.columns.index(name)]


def read_dump(path) -> list[DumpFrame]:
    """Every step of a LAMMPS text dump (``dump custom`` or ``dump local``), in file order.
    A truncated last step (a run still writing) is dropped."""
    text = Path(path).read_text()
    frames = []
    for block in text.split("ITEM: TIMESTEP")[1:]:
        lines = block.strip("\n").split("\n")
        step = int(lines[0].split()[0])
        try:
            k = next(i for i, ln in enumerate(lines) if ln.startswith("ITEM: NUMBER OF"))
            count = int(lines[k + 1])
            head = next(i for i, ln in enumerate(lines) if ln.startswith(("ITEM: ATOMS",
                                                                          "ITEM: ENTRIES")))
        except (StopIteration, ValueError, IndexError):
            break
        columns = tuple(lines[head].split()[2:])
        rows = lines[head + 1:head + 1 + count]
        if len(rows) < count:
            break
        values = np.array(" ".join(rows).split(), dtype=float).reshape(count, len(columns))
        frames.append(DumpFrame(step=step, columns=columns, values=values))
    return frames


@dataclass(frozen=True)
class LammpsRun:
    """A LAMMPS run read back: ``frames`` in dem_edu's format (:mod:`dem_edu.dem.output`),
    ``contacts`` one :class:`~dem_edu.dem.engine.Contacts` per frame (empty when the run
    dumped no contacts), ``meta`` the export's ``dem_edu.json``."""

    frames: dict
    contacts: list
    meta: dict = field(default_factory=dict)


def _box(meta: dict) -> Box | None:
    b = meta.get("box")
    if b is None:
        return None
    return Box(lo=np.array(b["lo"]), hi=np.array(b["hi"]), periodic=np.array(b["periodic"]))


def _pairs(frame: DumpFrame | None, x: np.ndarray, a: np.ndarray, box: Box | None):
    """(i, j, force on i, branch, delta) of the touching pairs of one pairs.dump step."""
    if frame is None or frame.values.shape[0] == 0:
        z = np.zeros((0, 3))
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64), z, z.copy(), np.zeros(0)
    v = frame.values
    ids = v[:, 1:3].astype(np.int64) - 1
    f = v[:, 3:6] + v[:, 6:9]
    swap = ids[:, 0] > ids[:, 1]                      # i < j, force on the smaller id
    ids[swap] = ids[swap][:, ::-1]
    f[swap] = -f[swap]
    _, keep = np.unique(ids[:, 0] * (x.shape[0] + 1) + ids[:, 1], return_index=True)
    ids, f = ids[keep], f[keep]
    i, j = ids[:, 0], ids[:, 1]
    branch = x[i] - x[j]
    _minimum_image(branch[:, :box.dim] if box is not None else branch, box)
    delta = a[i] + a[j] - np.linalg.norm(branch, axis=1)
    touching = delta > 0.0
    return i[touching], j[touching], f[touching], branch[touching], delta[touching]


def _walls(frames_k: list[DumpFrame | None], x, a):
    """(wall numbers, particles, forces on them, branches x - q, deltas) of one step."""
    w, idx, force, branch, delta = [], [], [], [], []
    for k, fr in enumerate(frames_k):
        if fr is None or fr.values.shape[0] == 0:
            continue
        v = fr.values
        on = v[:, 1] > 0.0
        i = v[on, 0].astype(np.int64) - 1
        q = v[on, 5:8]
        b = x[i] - q
        w.append(np.full(i.size, k))
        idx.append(i)
        force.append(v[on, 2:5])
        branch.append(b)
        delta.append(a[i] - np.linalg.norm(b, axis=1))
    if not w:
        z = np.zeros((0, 3))
        return (np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64), z, z.copy(),
                np.zeros(0))
    return (np.concatenate(w), np.concatenate(idx), np.concatenate(force),
            np.concatenate(branch), np.concatenate(delta))


def read_run(folder) -> LammpsRun:
    """The frames and contacts of an exported run's folder (module docstring). Raises
    ``ValueError`` naming the folder when its ``atoms.dump`` or ``dem_edu.json`` is missing."""
    folder = Path(folder)
    for name in ("atoms.dump", META):
        if not (folder / name).is_file():
            raise ValueError(f"folder = {str(folder)!r} is not allowed: it has no {name} (run "
                             "the exported input there first)")
    meta = json.loads((folder / META).read_text())
    atoms = read_dump(folder / "atoms.dump")
    if not atoms:
        raise ValueError(f"{folder / 'atoms.dump'} holds no complete step")
    pairs = {f.step: f for f in read_dump(folder / "pairs.dump")} if (
        folder / "pairs.dump").is_file() else {}
    walls = [{f.step: f for f in read_dump(folder / f"wall{k}.dump")}
             if (folder / f"wall{k}.dump").is_file() else {} for k in range(meta["walls"])]
    box = _box(meta)
    first = atoms[0]
    order = np.argsort(first.column("id"))
    radius = first.column("radius")[order]
    mass = first.column("mass")[order]
    species = first.column("type")[order].astype(np.int64) - 1
    inertia = (0.5 if meta["disc"] else 0.4) * mass * radius**2
    n = radius.size
    keys = {k: [] for k in ("t", "step", "x", "v", "omega", "kinetic", "rotational",
                            "contacts_per_atom", "wall_contacts", "wall_force")}
    contacts = []
    for fr in atoms:
        if fr.values.shape[0] != n:
            raise ValueError(f"step {fr.step} of atoms.dump has {fr.values.shape[0]} atoms, "
                             f"not {n}: LAMMPS lost atoms")
        o = np.argsort(fr.column("id"))
        x = np.stack([fr.column(c)[o] for c in ("x", "y", "z")], axis=1)
        v = np.stack([fr.column(c)[o] for c in ("vx", "vy", "vz")], axis=1)
        w = np.stack([fr.column(c)[o] for c in ("omegax", "omegay", "omegaz")], axis=1)
        pi, pj, pf, pb, pd = _pairs(pairs.get(fr.step), x, radius, box)
        ww, wi, wf, wb, wd = _walls([wk.get(fr.step) for wk in walls], x, radius)
        contacts.append(Contacts(i=pi, j=pj, force=pf, branch=pb, delta=pd, wall=ww, wall_i=wi,
                                 wall_force=wf, wall_branch=wb, wall_delta=wd))
        wall_force = np.zeros((meta["walls"], 3))
        np.add.at(wall_force, ww, -wf)
        keys["t"].append(fr.step * meta["dt"])
        keys["step"].append(fr.step)
        keys["x"].append(x)
        keys["v"].append(v)
        keys["omega"].append(w)
        keys["kinetic"].append(0.5 * float(np.sum(mass * np.einsum("ij,ij->i", v, v))))
        keys["rotational"].append(0.5 * float(np.sum(inertia * np.einsum("ij,ij->i", w, w))))
        keys["contacts_per_atom"].append(2.0 * pi.size / n)
        keys["wall_contacts"].append(int(np.count_nonzero(wd > 0.0)))
        keys["wall_force"].append(wall_force)
    frames = {k: np.array(v) for k, v in keys.items()}
    frames.update(radius=radius, mass=mass, species=species, dim=np.array(meta["dim"]),
                  dt=np.array(meta["dt"]))
    return LammpsRun(frames=frames, contacts=contacts, meta=meta)


@dataclass(frozen=True)
class Snapshot:
    """One frame as the measurements of :mod:`dem_edu.dem.measure` read a simulation:
    ``x``, ``v``, ``omega`` (N, 3), ``radius``, ``mass`` (N,), ``gravity`` (3,) [m/s²],
    ``box`` (or None), ``particles`` (:class:`~dem_edu.dem.particles.Particles`), ``t`` [s] and
    the frame's contacts (:meth:`contacts`)."""

    x: np.ndarray
    v: np.ndarray
    omega: np.ndarray
    radius: np.ndarray
    mass: np.ndarray
    gravity: np.ndarray
    box: Box | None
    particles: Particles
    t: float
    _contacts: Contacts | None = None

    @property
    def n(self) -> int:
        """Number of particles."""
        return int(self.radius.size)

    def contacts(self) -> Contacts:
        """The frame's interacting contacts (``ValueError`` when none were recorded)."""
        if self._contacts is None:
            raise ValueError("this snapshot has no contacts: the run dumped none")
        return self._contacts


def snapshot(run: LammpsRun | dict, k: int = -1, *, gravity=None, box=None,
             disc: bool | None = None, contacts: Contacts | None = None) -> Snapshot:
    """Frame ``k`` of a :class:`LammpsRun` (or of dem_edu frames, a dict in the format of
    :mod:`dem_edu.dem.output`, with ``gravity``, ``box`` and ``disc`` given) as a
    :class:`Snapshot`."""
    if isinstance(run, LammpsRun):
        frames, meta = run.frames, run.meta
        gravity = meta["gravity"] if gravity is None else gravity
        box = _box(meta) if box is None else box
        disc = meta["disc"] if disc is None else disc
        if contacts is None and run.contacts:
            contacts = run.contacts[k]
    else:
        frames = run
        gravity = (0.0, 0.0, 0.0) if gravity is None else gravity
    g = np.zeros(3)
    g[:len(gravity)] = np.asarray(gravity, dtype=float)
    dim = int(frames["dim"])
    x = np.asarray(frames["x"][k])
    parts = particles(x if dim == 3 else x[:, :2], frames["radius"], mass=frames["mass"],
                      species=frames["species"], dim=dim, disc=bool(disc))
    if not math.isfinite(float(frames["t"][k])):
        raise ValueError(f"frame {k} has no finite time")
    return Snapshot(x=x, v=np.asarray(frames["v"][k]), omega=np.asarray(frames["omega"][k]),
                    radius=np.asarray(frames["radius"]), mass=np.asarray(frames["mass"]),
                    gravity=g, box=box, particles=parts, t=float(frames["t"][k]),
                    _contacts=contacts)
