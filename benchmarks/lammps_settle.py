"""LAMMPS's speed on the settle benchmark scene: the trusted half of the engine comparison.

Builds the benchmark scene as a LAMMPS input, lets the bed settle, then times a dense phase on
one thread and reports LAMMPS's own loop time for it. ``benchmarks/settle.py`` imports
:func:`run_lammps` and :func:`lattice` from here to run dem_edu's engine on the same scene in the
same process and compare.

Run:  python benchmarks/lammps_settle.py [--dim 3] [--n 8000] [--steps 2000] [--settle 10000]
                                         [--seed S] [--floor hooke/history|granular]
                                         [--format text|json] [--keep DIR]
      python benchmarks/lammps_settle.py --check-restitution [--floor ...]
      (3-D N = 8000 with the defaults: about 30 s here; 2-D N = 8000: about 20 s.)

Needs LAMMPS: ``pip install "dem_edu[lammps]"`` (the pinned PyPI wheel ``lammps[mpi]``). Its
``lmp`` is looked up in the bin folder of ``sys.executable``, then on PATH. The wheel's
``liblammps`` needs ``libmpi.so.12``, which the ``mpich`` wheel puts in the environment's
``lib/`` folder where the loader does not look: the child process gets that folder prepended to
``LD_LIBRARY_PATH``. LAMMPS runs as one process (no mpirun, no ``-sf`` suffix) with
``OMP_NUM_THREADS=1``, in a temporary folder that is deleted afterwards unless ``--keep DIR``.

The scene (the spec of the engine issue)
----------------------------------------
Spheres of diameter d = 1 mm and density 2500 kg/m^3 (mass m = 1.309e-6 kg, also in 2-D), SI
units. Contacts: ``pair_style gran/hooke/history`` with k_n = 100 N/m, k_t = 2/7 k_n,
gamma_t = gamma_n / 2, xmu = 0.5, dampflag 1; the floor is ``fix wall/gran hooke/history`` with
the same six parameters. Gravity 9.81 m/s^2 towards the floor. Start: a simple-cubic lattice of
spacing a = 1.2 d, 10 layers, each coordinate jittered by U(-0.05 d, 0.05 d) from
``numpy.random.default_rng(seed)``; see :func:`lattice`.

* 3-D: floor z = 0, periodic in x and y, ``boundary p p fm``; nx x ny columns = 10 x 10,
  20 x 40, 40 x 80 for N = 1000, 8000, 32000.
* 2-D: ``dimension 2``, spheres in the x-y plane, gravity in -y, floor y = 0, periodic in x only
  (``boundary p fm p``), ``fix enforce2d``; 100, 800, 3200 columns for N = 1000, 8000, 32000.

The top of the box is shrink-wrapped with a minimum (``fm``): it starts 2 d above the lattice
and grows if an atom ever goes higher, so no atom can be lost (LAMMPS stops on a lost atom).
Neighbour skin 0.2 d (``neighbor 0.2e-3 bin``, ``neigh_modify delay 0 every 1 check yes``),
``atom_style sphere``, ``comm_modify vel yes``, ``newton off``, ``fix nve/sphere``.

Damping and time step (LAMMPS pair gran docs, https://docs.lammps.org/pair_gran.html)
-------------------------------------------------------------------------------------
LAMMPS's Hookean normal force is F_n = k_n delta - m_eff gamma_n v_n, with gamma_n per unit
effective mass [1/s] and m_eff = m_i m_j / (m_i + m_j) (= m/2 for two equal spheres; = m at a
wall, https://docs.lammps.org/fix_wall_gran.html). The overlap then obeys
delta'' + gamma_n delta' + w0^2 delta = 0 with w0^2 = k_n / m_eff, so during contact
delta = A exp(-gamma_n t / 2) sin(w_d t), w_d = sqrt(w0^2 - gamma_n^2 / 4). The contact lasts
until delta = 0 again (no ``limit_damping``, the force may turn slightly attractive at the end):

    t_c = pi / w_d = pi / sqrt(k_n / m_eff - gamma_n^2 / 4)
    e   = |v_out / v_in| = exp(-gamma_n t_c / 2) = exp(-pi gamma_n / (2 w_d))

and solving the second for gamma_n at a chosen e:

    gamma_n = 2 w0 |ln e| / sqrt(pi^2 + ln^2 e),   w0 = sqrt(k_n / m_eff).

Sphere-sphere (m_eff = m/2), e = 0.5: gamma_n = 5326 1/s, t_c = 2.603e-4 s, dt = t_c / 50 =
5.21e-6 s. The same gamma_n at the floor (m_eff = m, w0^2 halved) gives e_wall = 0.366.
``--check-restitution`` measures both with head-on impacts at 8 contact phases: at dt = t_c/50
LAMMPS gives e = 0.496 +- 0.007 (pair) and 0.364 (floor), converging on 0.5 and 0.366 as dt
shrinks (0.4998 +- 0.0007 and 0.3656 at t_c/500).

The floor: a bug of this LAMMPS version
---------------------------------------
In LAMMPS 28Mar23 to mid-2026 (so in the pinned 22 Jul 2025 wheel) the classic
``fix wall/gran hooke/history`` multiplies its tangential spring by the contact radius
(a = sqrt(R delta) ~ 8e-6 m for a resting sphere, in SI units): ``--check-restitution`` measures
its tangential stiffness at 8e-6 k_t, while pair contacts give k_t. The classic floor thus only
resists sliding through tangential damping (capped by Coulomb), with no elastic sticking; see
the note in https://docs.lammps.org/fix_wall_gran.html. ``--floor granular`` writes the same law
in the newer syntax (``granular hooke ... damping mass_velocity tangential linear_history``),
which is not affected (measured stiffness 1.000 k_t) and costs the same. The default stays the
spec's ``hooke/history``.

What is timed
-------------
``run settle`` (default 10000 steps, 0.052 s: the bed falls and packs), then ``run steps``
(default 2000). The figure is LAMMPS's own "Loop time of X on 1 procs for N steps" of the second
run; atom_steps_per_s = N * steps / X. After it an untimed ``run 0`` counts contacts:
``compute contact/atom`` counts only particle neighbours that overlap (distance <= sum of radii),
never the wall, so its mean over atoms is 2 x (touching pairs) / N; floor contacts (atoms with
height < radius) are counted separately. Printed, never asserted: the figures depend on the
machine and its load, so compare engines by their ratio in one run (``benchmarks/settle.py``).
Bad input prints one line and exits 2.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import numbers
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

# --- the scene -----------------------------------------------------------------------------

DIAMETER = 1e-3            # [m]
DENSITY = 2500.0           # [kg/m^3]
K_N = 100.0                # [N/m]
RESTITUTION = 0.5          # sphere-sphere
MU = 0.5                   # xmu
GRAVITY = 9.81             # [m/s^2]
SPACING = 1.2              # lattice spacing [d]
JITTER = 0.05              # half-width of the uniform jitter per coordinate [d]
LAYERS = 10
TOP_MARGIN = 2.0           # box top above the lattice [d]
SKIN = 0.2                 # neighbour skin [d]
STEPS_PER_CONTACT = 50     # dt = t_c / 50
DEFAULT_SEED = 12345
DEFAULT_STEPS = 2000
DEFAULT_SETTLE = 10000

# columns of the lattice for each allowed N: 3-D (nx, ny), 2-D (nx,)
COLUMNS = {
    3: {1000: (10, 10), 8000: (20, 40), 32000: (40, 80), 100000: (100, 100)},
    2: {1000: (100,), 8000: (800,), 32000: (3200,), 100000: (10000,)},
}

# LAMMPS is found and run by the package (one implementation, used by the export too)
from dem_edu.lammps.runner import (  # noqa: E402
    INSTALL_HINT,  # noqa: F401
    LammpsFailed,
    LammpsNotFound,
    demedu_line,
    find_lmp,
)
from dem_edu.lammps.runner import run_lmp as _run_lmp  # noqa: E402

# --- contact parameters ----------------------------------------------------------------------

def sphere_mass(d: float = DIAMETER, rho: float = DENSITY) -> float:
    """Mass [kg] of a sphere of diameter ``d`` [m] and density ``rho`` [kg/m^3]."""
    return rho * math.pi * d**3 / 6


def gamma_n_for(e: float, k_n: float, m_eff: float) -> float:
    """LAMMPS's gamma_n [1/s] that gives restitution ``e`` for k_n [N/m] and m_eff [kg].

    gamma_n = 2 w0 |ln e| / sqrt(pi^2 + ln^2 e) with w0 = sqrt(k_n / m_eff), from
    e = exp(-pi gamma_n / (2 w_d)) for F = k_n delta - m_eff gamma_n v_n.
    """
    if not 0 < e <= 1:
        raise ValueError(f"restitution e = {e!r} must be in (0, 1]")
    ln_e = math.log(e)
    return 2 * math.sqrt(k_n / m_eff) * abs(ln_e) / math.sqrt(math.pi**2 + ln_e**2)


def contact_time(k_n: float, m_eff: float, gamma_n: float) -> float:
    """Duration [s] of a damped linear contact: t_c = pi / sqrt(k_n / m_eff - gamma_n^2 / 4)."""
    w_d2 = k_n / m_eff - gamma_n**2 / 4
    if w_d2 <= 0:
        raise ValueError("overdamped contact: gamma_n >= 2 sqrt(k_n / m_eff)")
    return math.pi / math.sqrt(w_d2)


def restitution_for(gamma_n: float, k_n: float, m_eff: float) -> float:
    """Restitution of the damped linear contact: e = exp(-gamma_n t_c / 2)."""
    return math.exp(-gamma_n * contact_time(k_n, m_eff, gamma_n) / 2)


@dataclasses.dataclass(frozen=True)
class Contact:
    """The benchmark's contact law in LAMMPS's terms (SI units)."""

    k_n: float        # [N/m]
    k_t: float        # [N/m]
    gamma_n: float    # [1/s]
    gamma_t: float    # [1/s]
    mu: float
    t_c: float        # sphere-sphere contact duration [s]
    dt: float         # time step [s]
    e_wall: float     # restitution at the floor with the same gamma_n
    dampflag: int = 1  # 1: tangential damping on

    def lammps_args(self) -> str:
        """The six parameters of gran/hooke/history and wall/gran hooke/history."""
        return (f"{self.k_n:.17g} {self.k_t:.17g} {self.gamma_n:.17g} {self.gamma_t:.17g} "
                f"{self.mu:.17g} {self.dampflag}")


def contact() -> Contact:
    """The benchmark's contact parameters, derived from k_n, e = 0.5 and the sphere mass."""
    m = sphere_mass()
    m_eff = m / 2
    g_n = gamma_n_for(RESTITUTION, K_N, m_eff)
    t_c = contact_time(K_N, m_eff, g_n)
    return Contact(k_n=K_N, k_t=2 / 7 * K_N, gamma_n=g_n, gamma_t=g_n / 2, mu=MU, t_c=t_c,
                   dt=t_c / STEPS_PER_CONTACT, e_wall=restitution_for(g_n, K_N, m))


FLOORS = ("hooke/history", "granular")


def floor_fix(c: Contact, floor: str, plane: str) -> str:
    """The ``fix wall/gran`` line of the floor at 0 on ``plane`` (``zplane`` or ``yplane``).

    ``hooke/history`` is the spec's classic wall with the pair style's six parameters.
    ``granular`` is the same law written in the newer model syntax (hooke normal with
    mass_velocity damping = gamma_n, linear_history tangential with k_t, gamma_t / gamma_n, mu),
    which LAMMPS 22 Jul 2025 computes without the tangential-spring bug of the classic wall.
    """
    if floor == "hooke/history":
        return f"fix floor all wall/gran hooke/history {c.lammps_args()} {plane} 0.0 NULL"
    if floor == "granular":
        return (f"fix floor all wall/gran granular hooke {c.k_n:.17g} {c.gamma_n:.17g} "
                f"damping mass_velocity tangential linear_history {c.k_t:.17g} "
                f"{c.dampflag * c.gamma_t / c.gamma_n:.17g} {c.mu:.17g} {plane} 0.0 NULL")
    raise ValueError(f"floor = {floor!r} is not allowed: use one of {list(FLOORS)}")


# --- the lattice -----------------------------------------------------------------------------

def lattice(dim: int, n: int, seed: int = DEFAULT_SEED):
    """Start positions of the benchmark: ``(positions (N, 3) [m], box lo (3,) [m], box hi (3,))``.

    A simple-cubic lattice of spacing 1.2 d, ``LAYERS`` = 10 layers above the floor, atoms at
    ((i + 1/2) a, (j + 1/2) a, (k + 1/2) a) with x fastest, then y, then the layer (2-D: x, then
    the layer along y; z = 0). Each coordinate gets ``d * rng.uniform(-0.05, 0.05, (N, 3))``
    from ``numpy.random.default_rng(seed)`` (the z column is then zeroed in 2-D). The box is
    [0, nx a] x [0, ny a] x [0, 10 a + 2 d] in 3-D and [0, nx a] x [0, 10 a + 2 d] x [-d/2, d/2]
    in 2-D; the vertical top is only the starting height (LAMMPS lets it grow).
    """
    if dim not in COLUMNS:
        raise ValueError(f"dim = {dim!r} is not allowed: use 2 or 3")
    if n not in COLUMNS[dim]:
        raise ValueError(f"n = {n!r} is not allowed for dim {dim}: use one of "
                         f"{sorted(COLUMNS[dim])}")
    n = int(n)
    a = SPACING * DIAMETER
    height = LAYERS * a + TOP_MARGIN * DIAMETER
    if dim == 3:
        nx, ny = COLUMNS[3][n]
        k, j, i = (g.ravel() for g in np.indices((LAYERS, ny, nx)))
        base = np.stack([i + 0.5, j + 0.5, k + 0.5], axis=1) * a
        lo = np.array([0.0, 0.0, 0.0])
        hi = np.array([nx * a, ny * a, height])
    else:
        (nx,) = COLUMNS[2][n]
        k, i = (g.ravel() for g in np.indices((LAYERS, nx)))
        base = np.stack([i + 0.5, k + 0.5, np.zeros(n)], axis=1) * a
        lo = np.array([0.0, 0.0, -DIAMETER / 2])
        hi = np.array([nx * a, height, DIAMETER / 2])
    rng = np.random.default_rng(seed)
    positions = base + DIAMETER * rng.uniform(-JITTER, JITTER, (n, 3))
    if dim == 2:
        positions[:, 2] = 0.0
    return positions, lo, hi


def write_data(path: Path, positions: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> None:
    """A LAMMPS data file for ``atom_style sphere``: id type diameter density x y z (SI)."""
    n = len(positions)
    lines = ["LAMMPS data file: dem_edu settle benchmark (SI units)", "",
             f"{n} atoms", "1 atom types", ""]
    for axis, (a, b) in zip("xyz", zip(lo, hi, strict=True), strict=True):
        lines.append(f"{a:.17g} {b:.17g} {axis}lo {axis}hi")
    lines += ["", "Atoms # sphere", ""]
    lines += [f"{i + 1} 1 {DIAMETER:.17g} {DENSITY:.17g} {x:.17g} {y:.17g} {z:.17g}"
              for i, (x, y, z) in enumerate(positions)]
    path.write_text("\n".join(lines) + "\n")


# --- the LAMMPS input ----------------------------------------------------------------------

def settle_input(dim: int, n: int, steps: int, settle: int, c: Contact,
                 floor: str = "hooke/history", data_file: str = "data.settle") -> str:
    """The LAMMPS input script: setup, ``run settle``, timed ``run steps``, counting ``run 0``.

    Lines starting ``DEMEDU`` in the log carry the results that :func:`parse_log` reads.
    """
    up = "z" if dim == 3 else "y"
    boundary = "p p fm" if dim == 3 else "p fm p"
    gravity = "0 0 -1" if dim == 3 else "0 -1 0"
    plane = "zplane" if dim == 3 else "yplane"
    thermo_every = max(settle // 10, 1)
    lines = [
        "# dem_edu settle benchmark, written by benchmarks/lammps_settle.py",
        "units si",
        f"dimension {dim}",
        f"boundary {boundary}",
        "atom_style sphere",
        "newton off",
        "comm_modify vel yes",
        f"read_data {data_file}",
        f"neighbor {SKIN * DIAMETER:.17g} bin",
        "neigh_modify delay 0 every 1 check yes",
        f"pair_style gran/hooke/history {c.lammps_args()}",
        "pair_coeff * *",
        floor_fix(c, floor, plane),
        "fix move all nve/sphere",
        f"fix gravity all gravity {GRAVITY:.17g} vector {gravity}",
    ]
    if dim == 2:
        lines.append("fix plane all enforce2d")
    lines += [
        f"timestep {c.dt:.17g}",
        "variable mass_per_atom equal mass(all)/count(all)",
        f"variable mean_height equal xcm(all,{up})",
        f"variable top equal bound(all,{up}max)",
        "thermo_style custom step atoms ke",
        "thermo_modify norm no",
        f"thermo {thermo_every}",
        'print "DEMEDU mass value ${mass_per_atom}"',
        f"run {settle}",
        'print "DEMEDU settled mean_height ${mean_height} top ${top} ke $(ke)"',
        f"thermo {max(steps, 1)}",
        f"run {steps}",
        'print "DEMEDU timed mean_height ${mean_height} top ${top} ke $(ke) atoms $(atoms)"',
        # untimed: count contacts at the end of the timed window
        "compute touching all contact/atom",
        "compute pair_contacts all reduce sum c_touching",
        f"variable on_floor atom {up}<radius",
        "compute floor_contacts all reduce sum v_on_floor",
        "thermo_style custom step atoms c_pair_contacts c_floor_contacts",
        "run 0 post no",
        'print "DEMEDU contacts particle $(c_pair_contacts) floor $(c_floor_contacts)"',
    ]
    return "\n".join(lines) + "\n"


# --- running LAMMPS --------------------------------------------------------------------------

def run_lmp(script: str, workdir: Path, timeout_s: float | None = None) -> str:
    """Run ``script`` with LAMMPS in ``workdir`` (:func:`dem_edu.lammps.runner.run_lmp`, one
    process, one thread); return the text of its log file."""
    return _run_lmp(script, workdir, timeout_s=timeout_s)


_LOOP = re.compile(r"^Loop time of (\S+) on (\d+) procs for (\d+) steps with (\d+) atoms", re.M)
_VERSION = re.compile(r"^LAMMPS \((.+)\)\s*$", re.M)
_SECTION = re.compile(r"^(Pair|Neigh|Comm|Output|Modify|Other)\s*\|.*\|\s*(\S+)\s*$", re.M)


def _demedu_line(log: str, tag: str) -> dict[str, float]:
    """The ``key value`` pairs of the last ``DEMEDU <tag> ...`` line of the log."""
    return demedu_line(log, tag)


def _timing(section: str) -> tuple[dict[str, float], int]:
    """The %total column of LAMMPS's task timing table and the neighbour-list builds."""
    percent = {name: float(pct) for name, pct in _SECTION.findall(section)}
    builds = re.search(r"^Neighbor list builds = (\d+)", section, re.M)
    return percent, int(builds.group(1)) if builds else -1


def parse_log(log: str) -> dict:
    """Loop time of the timed run, version and the ``DEMEDU`` values from a LAMMPS log."""
    loops = list(_LOOP.finditer(log))
    if len(loops) < 2:
        raise LammpsFailed("the LAMMPS log lacks the loop time of the timed run")
    timed = loops[1]                                  # [0] settle, [1] timed, [2] run 0
    loop_time, procs, nsteps, atoms = timed.groups()
    end = loops[2].start() if len(loops) > 2 else len(log)
    percent, builds = _timing(log[timed.end():end])
    version = _VERSION.search(log)
    return {
        "loop_time_s": float(loop_time), "procs": int(procs), "loop_steps": int(nsteps),
        "loop_atoms": int(atoms), "timing_percent": percent, "neighbor_builds": builds,
        "lammps_version": version.group(1) if version else "unknown",
        "mass_per_atom": _demedu_line(log, "mass")["value"],
        "settled": _demedu_line(log, "settled"),
        "timed": _demedu_line(log, "timed"),
        "contacts": _demedu_line(log, "contacts"),
    }


# --- the benchmark ---------------------------------------------------------------------------

@dataclasses.dataclass(frozen=True)
class LammpsResult:
    """LAMMPS on the settle scene. Times [s], lengths [m], energies [J]."""

    dim: int
    n: int
    steps: int
    settle: int
    seed: int
    floor: str                  # "hooke/history" (the spec's classic wall) or "granular"
    dt: float
    loop_time_s: float          # LAMMPS's loop time of the timed run
    atom_steps_per_s: float     # n * steps / loop_time_s
    contacts_per_atom: float    # 2 x touching particle pairs / n (floor excluded)
    floor_contacts_per_atom: float
    settled_height_m: float     # mean height of the atoms when the timed run starts
    mean_height_m: float        # mean height of the atoms at the end of the timed run
    expected_height_m: float    # mean height of a bed at the random-packing fraction
    ke_per_atom_j: float        # translational kinetic energy per atom at the end
    neighbor_builds: int        # neighbour-list rebuilds during the timed run
    timing_percent: dict        # LAMMPS's split of the loop time: Pair, Neigh, Modify, ...
    lammps_version: str

    def to_dict(self) -> dict:
        """The fields as a plain dict (JSON-ready)."""
        return dataclasses.asdict(self)


def expected_mean_height(dim: int, n: int, fraction: float | None = None) -> float:
    """Mean height [m] of the atoms of a uniform bed at solid fraction ``fraction``.

    Bed height h = N V / (fraction * A) with V the sphere volume (disc area in 2-D) and A the
    floor area (floor length in 2-D); the mean atom height is about h / 2. Defaults: 0.60 in
    3-D (frictional random packing), 0.82 in 2-D (random disc packing).
    """
    fraction = fraction if fraction is not None else (0.60 if dim == 3 else 0.82)
    _, lo, hi = lattice(dim, n)
    if dim == 3:
        volume = math.pi * DIAMETER**3 / 6
        floor = (hi[0] - lo[0]) * (hi[1] - lo[1])
    else:
        volume = math.pi * DIAMETER**2 / 4
        floor = hi[0] - lo[0]
    return n * volume / (fraction * floor) / 2


def _check_args(dim: int, n: int, steps: int, settle: int, floor: str) -> None:
    lattice(dim, n)                                   # raises ValueError on dim, n
    floor_fix(contact(), floor, "zplane")             # and on floor
    for name, value, least in (("steps", steps, 1), ("settle", settle, 0)):
        if not isinstance(value, numbers.Integral) or value < least:
            raise ValueError(f"{name} = {value!r} is not allowed: it must be an integer "
                             f">= {least}")


def run_lammps(dim: int = 3, n: int = 8000, steps: int = DEFAULT_STEPS,
               settle: int = DEFAULT_SETTLE, seed: int = DEFAULT_SEED,
               floor: str = "hooke/history", keep: str | os.PathLike | None = None,
               timeout_s: float | None = None) -> LammpsResult:
    """Run the settle scene in LAMMPS on one thread and measure the dense phase.

    ``settle`` untimed steps, then ``steps`` timed ones; the speed is ``n * steps`` over
    LAMMPS's loop time of the timed run [atom-steps/s]. ``floor`` is ``"hooke/history"`` (the
    spec) or ``"granular"`` (see the module docstring). Files go to a temporary folder, copied
    to ``keep`` if given. Raises ValueError on bad arguments, LammpsNotFound (with the
    ``pip install "dem_edu[lammps]"`` hint) when LAMMPS is missing, LammpsFailed when it fails
    or loses atoms, subprocess.TimeoutExpired after ``timeout_s`` [s].
    """
    _check_args(dim, n, steps, settle, floor)
    find_lmp()                                        # fail early, before writing anything
    c = contact()
    positions, lo, hi = lattice(dim, n, seed)
    with tempfile.TemporaryDirectory(prefix="lammps_settle_") as tmp:
        work = Path(tmp)
        write_data(work / "data.settle", positions, lo, hi)
        try:
            log = run_lmp(settle_input(dim, n, steps, settle, c, floor), work, timeout_s)
        finally:
            if keep is not None:
                shutil.copytree(work, keep, dirs_exist_ok=True)
    values = parse_log(log)
    m = sphere_mass()
    if not math.isclose(values["mass_per_atom"], m, rel_tol=1e-9):
        raise LammpsFailed(f"LAMMPS gave atoms a mass of {values['mass_per_atom']:.6g} kg, "
                           f"expected {m:.6g} kg")
    if values["loop_atoms"] != n or int(values["timed"]["atoms"]) != n:
        raise LammpsFailed(f"LAMMPS lost atoms: {values['loop_atoms']} of {n} left")
    loop_time = values["loop_time_s"]
    return LammpsResult(
        dim=dim, n=n, steps=steps, settle=settle, seed=seed, floor=floor, dt=c.dt,
        loop_time_s=loop_time,
        atom_steps_per_s=n * steps / loop_time if loop_time > 0 else math.inf,
        contacts_per_atom=values["contacts"]["particle"] / n,
        floor_contacts_per_atom=values["contacts"]["floor"] / n,
        settled_height_m=values["settled"]["mean_height"],
        mean_height_m=values["timed"]["mean_height"],
        expected_height_m=expected_mean_height(dim, n),
        ke_per_atom_j=values["timed"]["ke"] / n,
        neighbor_builds=values["neighbor_builds"],
        timing_percent=values["timing_percent"],
        lammps_version=values["lammps_version"],
    )


# --- the contact checks ----------------------------------------------------------------------

def _check_header(ny: int) -> list[str]:
    """Start of the check inputs: a 3-D box for ``ny`` rows of test spheres, floor at z = 0."""
    return [
        "units si", "dimension 3", "boundary p p f", "atom_style sphere",
        "atom_modify map array", "newton off", "comm_modify vel yes",
        f"region box block -0.005 0.005 {-DIAMETER:.17g} {3 * ny * DIAMETER:.17g} "
        f"0 0.01 units box",
        "create_box 1 box",
    ]


def _check_contact_lines(c: Contact, floor: str) -> list[str]:
    """Sphere size, neighbour settings, the benchmark's contact law, floor and dt."""
    return [
        f"set type 1 diameter {DIAMETER:.17g}", f"set type 1 density {DENSITY:.17g}",
        f"neighbor {SKIN * DIAMETER:.17g} bin",
        "neigh_modify delay 0 every 1 check yes",
        f"pair_style gran/hooke/history {c.lammps_args()}",
        "pair_coeff * *",
        floor_fix(c, floor, "zplane"),
        f"timestep {c.dt:.17g}",
    ]


def restitution_input(c: Contact, floor: str = "hooke/history", v0: float = 0.01,
                      phases: int = 8) -> str:
    """Head-on impacts at ``phases`` contact phases, no gravity; impact speed v0 [m/s].

    Pair i: two spheres at +-v0 along x whose gap (1e-3 d + 2 v0 dt i / phases) starts the
    contact at a different fraction of a time step; sphere ``2 phases + i + 1`` likewise falls
    on the floor at v0. Prints ``DEMEDU restitution pI ... fI ...`` (velocity ratios).
    """
    r = DIAMETER / 2
    gap0 = 1e-3 * DIAMETER
    lines = _check_header(phases)
    report = []
    for i in range(phases):
        y = 3 * i * DIAMETER
        gap = gap0 + 2 * v0 * c.dt * i / phases
        lines += [f"create_atoms 1 single {-(r + gap / 2):.17g} {y:.17g} 0.005 units box",
                  f"create_atoms 1 single {r + gap / 2:.17g} {y:.17g} 0.005 units box"]
        report.append(f"p{i} $((vx[{2 * i + 2}]-vx[{2 * i + 1}])/{2 * v0:.17g})")
    for i in range(phases):
        y = 3 * i * DIAMETER
        gap = gap0 + v0 * c.dt * i / phases
        lines.append(f"create_atoms 1 single 0.003 {y:.17g} {r + gap:.17g} units box")
        report.append(f"f{i} $(vz[{2 * phases + i + 1}]/{v0:.17g})")
    lines += _check_contact_lines(c, floor)
    lines.append("velocity all set 0 0 0 units box")
    for i in range(phases):
        lines += [f"set atom {2 * i + 1} vx {v0:.17g}", f"set atom {2 * i + 2} vx {-v0:.17g}",
                  f"set atom {2 * phases + i + 1} vz {-v0:.17g}"]
    lines += [
        "fix move all nve/sphere",
        f"run {math.ceil(4 * c.t_c / c.dt)}",           # gap closes in < 1 step, contact t_c
        f'print "DEMEDU restitution {" ".join(report)}"',
    ]
    return "\n".join(lines) + "\n"


def stick_input(c: Contact, floor: str = "hooke/history", v0: float = 1e-5,
                nsteps: int = 4) -> str:
    """Tangential spring at rest: a sphere sitting on the floor and one sitting on a sphere.

    Gravity presses each top sphere (translation only: ``fix nve``, no rotation) on a floor
    or on a fixed sphere; after settling, both get vx = v0 [m/s] and ``nsteps`` steps later
    the tangential force over the slide gives the tangential stiffness, printed as
    ``DEMEDU stick floor K pair K`` [N/m]. Both should be k_t (far below the Coulomb limit).
    Tangential damping is switched off here (dampflag 0) so that only the spring pushes back.
    """
    r = DIAMETER / 2
    c = dataclasses.replace(c, dampflag=0)
    lines = _check_header(2)
    lines += [f"create_atoms 1 single 0 0 {r:.17g} units box",                   # on floor
              f"create_atoms 1 single 0 {3 * DIAMETER:.17g} {r:.17g} units box",  # fixed base
              f"create_atoms 1 single 0 {3 * DIAMETER:.17g} {3 * r:.17g} units box"]
    lines += _check_contact_lines(c, floor)
    lines += [
        "group tops id 1 3",
        "fix move tops nve",
        f"fix gravity tops gravity {GRAVITY:.17g} vector 0 0 -1",
        f"run {20 * STEPS_PER_CONTACT}",                # the normal bounce dies out
        "variable x1 equal x[1]", "variable x3 equal x[3]",
        "variable x1_0 equal ${x1}", "variable x3_0 equal ${x3}",
        f"set group tops vx {v0:.17g}",
        f"run {nsteps}",
        'print "DEMEDU stick floor $(-fx[1]/(v_x1-v_x1_0)) pair $(-fx[3]/(v_x3-v_x3_0))"',
    ]
    return "\n".join(lines) + "\n"


def check_contacts(floor: str = "hooke/history", timeout_s: float | None = 120) -> dict:
    """Restitution (sphere-sphere, sphere-floor) and tangential stiffness, measured vs expected.

    Restitution: means (and half-ranges) over the contact phases of :func:`restitution_input`
    at the benchmark dt. Stiffness: :func:`stick_input`, in units of k_t.
    """
    floor_fix(contact(), floor, "zplane")
    find_lmp()
    c = contact()
    with tempfile.TemporaryDirectory(prefix="lammps_check_") as tmp:
        log = run_lmp(restitution_input(c, floor), Path(tmp), timeout_s)
        stick = _demedu_line(run_lmp(stick_input(c, floor), Path(tmp), timeout_s), "stick")
    got = _demedu_line(log, "restitution")
    pair = np.array([v for k, v in got.items() if k.startswith("p")])
    wall = np.array([v for k, v in got.items() if k.startswith("f")])
    return {"floor": floor,
            "e_pair": float(pair.mean()), "e_pair_spread": float(np.ptp(pair) / 2),
            "e_pair_expected": RESTITUTION,
            "e_floor": float(wall.mean()), "e_floor_spread": float(np.ptp(wall) / 2),
            "e_floor_expected": c.e_wall,
            "k_t_pair_over_k_t": stick["pair"] / c.k_t,
            "k_t_floor_over_k_t": stick["floor"] / c.k_t,
            "gamma_n": c.gamma_n, "t_c": c.t_c, "dt": c.dt}


# --- the command line ------------------------------------------------------------------------

class _Parser(argparse.ArgumentParser):
    def error(self, message):                      # one line, exit status 2
        print(f"lammps_settle.py: {message}", file=sys.stderr)
        raise SystemExit(2)


def _text(result: LammpsResult) -> str:
    rows = [
        ("LAMMPS", result.lammps_version),
        ("scene", f"{result.dim}-D, N = {result.n}, seed {result.seed}, floor {result.floor}"),
        ("steps", f"{result.settle} settle + {result.steps} timed, dt = {result.dt:.4g} s"),
        ("loop time", f"{result.loop_time_s:.4g} s (timed run, 1 proc, 1 thread)"),
        ("speed", f"{result.atom_steps_per_s:.4g} atom-steps/s"),
        ("contacts/atom", f"{result.contacts_per_atom:.3f} (floor: "
                          f"{result.floor_contacts_per_atom:.3f})"),
        ("mean height", f"{result.settled_height_m * 1e3:.3f} -> {result.mean_height_m * 1e3:.3f}"
                        f" mm (bed at random packing: {result.expected_height_m * 1e3:.3f} mm)"),
        ("KE/atom", f"{result.ke_per_atom_j:.3g} J"),
        ("neigh builds", f"{result.neighbor_builds} in the timed run"),
        ("time split", ", ".join(f"{k} {v:.0f} %" for k, v in result.timing_percent.items())),
    ]
    width = max(len(k) for k, _ in rows)
    return "\n".join(f"{k:<{width}}  {v}" for k, v in rows)


def main(argv: list[str] | None = None) -> int:
    parser = _Parser(description="LAMMPS's speed on the dem_edu settle benchmark scene.")
    parser.add_argument("--dim", type=int, default=3, help="2 or 3 (default 3)")
    parser.add_argument("--n", type=int, default=8000, help="1000, 8000 or 32000 (default 8000)")
    parser.add_argument("--steps", type=int, default=DEFAULT_STEPS, help="timed steps")
    parser.add_argument("--settle", type=int, default=DEFAULT_SETTLE, help="untimed steps first")
    parser.add_argument("--seed", type=int, default=DEFAULT_SEED, help="lattice jitter seed")
    parser.add_argument("--floor", default="hooke/history",
                        help="floor model: hooke/history (default, the spec) or granular")
    parser.add_argument("--format", choices=("text", "json"), default="text")
    parser.add_argument("--keep", metavar="DIR", help="keep input, data and log in DIR")
    parser.add_argument("--check-restitution", action="store_true",
                        help="instead, measure restitution and tangential stiffness")
    args = parser.parse_args(argv)
    try:
        if args.check_restitution:
            out = check_contacts(args.floor)
            print(json.dumps(out) if args.format == "json" else
                  "\n".join(f"{k:<20} {v:.6g}" if isinstance(v, float) else f"{k:<20} {v}"
                            for k, v in out.items()))
            return 0
        _check_args(args.dim, args.n, args.steps, args.settle, args.floor)
        result = run_lammps(args.dim, args.n, args.steps, args.settle, args.seed, args.floor,
                            args.keep)
    except (ValueError, LammpsNotFound, LammpsFailed, subprocess.TimeoutExpired, OSError) as exc:
        print(f"lammps_settle.py: {exc}", file=sys.stderr)
        return 2
    print(json.dumps(result.to_dict()) if args.format == "json" else _text(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
