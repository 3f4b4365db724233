"""Engine speed on a settling bed: dem_edu's engine and LAMMPS on the same scene, in one run.

Run:  python benchmarks/settle.py [--dim 3] [--n 8000] [--steps 2000] [--settle 10000]
                                  [--lammps auto|none] [--brute-n 1000] [--format json|text]
                                  [--scaling FIGURE.png] [--seed S]
      (3-D N = 8000 with the defaults: a few minutes here, most of it dem_edu's settle-in.)

The scene is that of ``benchmarks/lammps_settle.py`` (the engine issue's benchmark): spheres of
d = 1 mm, rho = 2500 kg/m^3, a jittered simple-cubic lattice of 10 layers, periodic sideways,
a floor, gravity; linear spring-dashpot k_n = 100 N/m with gamma_n [1/s] per unit effective
mass for e = 0.5 sphere-sphere (LAMMPS's convention: the dashpot is m* gamma_n, so the model
here is built per pair at each list rebuild with gamma = m* gamma_n), k_t = 2/7 k_n,
gamma_t = gamma_n/2, mu = 0.5, the same law at the floor; dt = t_c/50; skin 0.2 d. The engine
takes these numbers from ``lammps_settle.contact()``, and the script checks them against the
package's own ``linear_from_stiffness`` (the same gamma from e) before it starts.

Timed: ``--steps`` steps after ``--settle`` untimed steps (the dense phase), for both codes;
``atom_steps_per_s`` = N steps / time. LAMMPS (one thread, one process) is timed by its own loop
time; it runs with ``--floor granular`` (the same law at the floor: the classic
``wall/gran hooke/history`` of the pinned LAMMPS has a tangential spring scaled by the contact
radius, see lammps_settle.py). ``speed_ratio`` = dem_edu / LAMMPS in this run: only ratios
within one run count on a shared machine. ``contacts_per_atom`` is 2 x touching particle pairs
/ N (LAMMPS's ``compute contact/atom``), the floor's contacts reported separately.
``peak_memory_mb`` is this process's maximum resident set size (LAMMPS runs in a child).

``--brute-n`` also times the engine with the brute-force neighbour search at that N (the
reference search of the lesson) against the cell list: both settle ``--settle`` steps, then
``--brute-steps`` steps are timed with a rebuild forced every 10 steps, and the two
trajectories are compared (the same pairs give the same numbers: ``same_trajectory``).
``--scaling FIGURE`` runs N = 1e3, 8e3, 3.2e4, 1e5 (each in a child process,
for its own peak memory; ``--scaling-settle`` and ``--scaling-steps``) and writes the figure:
speed and memory against N.

Printed, never asserted. Bad input prints one line and exits 2.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

import lammps_settle as ls  # noqa: E402  (the LAMMPS half and the shared scene)
import numpy as np  # noqa: E402

SCALING_N = (1000, 8000, 32000, 100000)


class UsageError(Exception):
    """Bad input: one line, exit 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise UsageError(message)


class _PerUnitMass:
    """The model of K listed pairs with LAMMPS's damping per unit effective mass,
    gamma = m* gamma_n (normal) and m* gamma_t (tangential) [N s/m]."""

    def __init__(self, c):
        self.c = c

    def __call__(self, info):
        from dem_edu.contact.model import ContactModel
        from dem_edu.contact.normal import LinearNormal
        from dem_edu.contact.tangential import TangentialFriction

        c = self.c
        return ContactModel(LinearNormal(k=c.k_n, gamma=c.gamma_n * info.m_star),
                            tangential=TangentialFriction(k=c.k_t, gamma=c.gamma_t * info.m_star,
                                                          mu_s=c.mu))


def build(dim: int, n: int, seed: int, neighbor_method: str = "cell"):
    """The engine on the benchmark scene (a ``Simulation`` at the lattice)."""
    from dem_edu.contact.parameters import linear_from_stiffness
    from dem_edu.dem.engine import Simulation
    from dem_edu.dem.neighbors import Box
    from dem_edu.dem.particles import particles
    from dem_edu.dem.walls import Plane

    c = ls.contact()
    m = ls.sphere_mass()
    own = linear_from_stiffness(c.k_n, ls.RESTITUTION, m / 2).law.gamma / (m / 2)
    if not abs(own / c.gamma_n - 1.0) <= 1e-9:
        raise RuntimeError(f"gamma_n: the package gives {own:.9g} 1/s, the LAMMPS scene "
                           f"{c.gamma_n:.9g} 1/s")

    model = _PerUnitMass(c)
    x, lo, hi = ls.lattice(dim, n, seed)
    up = 2 if dim == 3 else 1
    gravity = [0.0, 0.0, 0.0]
    gravity[up] = -ls.GRAVITY
    normal = [0.0, 0.0, 0.0]
    normal[up] = 1.0
    if dim == 3:
        box = Box(lo=lo, hi=[hi[0], hi[1], 1.0], periodic=[True, True, False])
        pos = x
    else:
        box = Box(lo=lo[:2], hi=[hi[0], 1.0], periodic=[True, False])
        pos = x[:, :2]
        gravity = gravity[:2]
    p = particles(pos, ls.DIAMETER / 2, density=ls.DENSITY)
    return Simulation(p, model, walls=[Plane((0.0, 0.0, 0.0), normal)], box=box,
                      gravity=gravity, dt=c.dt, skin=ls.SKIN * ls.DIAMETER,
                      neighbor_method=neighbor_method)


def _peak_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def run_engine(dim: int, n: int, steps: int, settle: int, seed: int) -> dict:
    """Settle, then time ``steps`` steps; the dense phase's figures."""
    sim = build(dim, n, seed)
    start = time.perf_counter()
    sim.step(settle)
    settle_s = time.perf_counter() - start
    rebuilds0 = sim.rebuilds
    start = time.perf_counter()
    sim.step(steps)
    seconds = time.perf_counter() - start
    return {"atom_steps_per_s": n * steps / seconds, "seconds": seconds,
            "settle_seconds": settle_s, "n": n, "dim": dim, "steps": steps, "settle": settle,
            "contacts_per_atom": 2.0 * sim.n_touching / n,
            "wall_contacts_per_atom": sim.n_wall_touching / n,
            "rebuilds_timed": sim.rebuilds - rebuilds0, "dt": sim.dt,
            "dt_over_dt_crit": sim.dt_over_dt_crit, "peak_memory_mb": _peak_mb()}


def run_brute(n: int, steps: int, settle: int, seed: int) -> dict:
    """The engine with the brute-force search against the cell list: each settles
    ``settle`` steps from the lattice, then ``steps`` are timed, and the list rebuilds are
    forced every 10 steps in both (so the searches, not the rarity of rebuilds, are compared)."""
    out, positions = {}, {}
    for method in ("brute", "cell"):
        sim = build(3, n, seed, neighbor_method=method)
        sim.step(settle)
        sim.rebuild_every = 10
        start = time.perf_counter()
        sim.step(steps)
        out[method] = n * steps / (time.perf_counter() - start)
        positions[method] = sim.x.copy()
    same = bool(np.array_equal(positions["brute"], positions["cell"]))
    return {"n": n, "steps": steps, "settle": settle, "rebuild_every": 10,
            "atom_steps_per_s_brute": out["brute"], "atom_steps_per_s_cell": out["cell"],
            "cell_over_brute": out["cell"] / out["brute"], "same_trajectory": same}


def scaling(dim: int, settle: int, steps: int, seed: int, figure: Path) -> list[dict]:
    """Each N in a child process (its own peak memory), then the figure."""
    rows = []
    for n in SCALING_N:
        cmd = [sys.executable, __file__, "--worker", "--dim", str(dim), "--n", str(n),
               "--settle", str(settle), "--steps", str(steps), "--seed", str(seed)]
        env = dict(os.environ, OMP_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1")
        res = subprocess.run(cmd, capture_output=True, text=True, env=env, check=False)
        if res.returncode != 0:
            raise RuntimeError(f"N = {n}: {res.stderr.strip().splitlines()[-1:]}")
        rows.append(json.loads(res.stdout))
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(9, 3.6), constrained_layout=True)
    ns = [r["n"] for r in rows]
    ax1.loglog(ns, [r["atom_steps_per_s"] for r in rows], "o-")
    ax1.set(xlabel="N", ylabel="atom-steps per second",
            title=f"dem_edu engine, {dim}-D settle scene")
    ax2.loglog(ns, [r["peak_memory_mb"] for r in rows], "s-")
    ax2.set(xlabel="N", ylabel="peak memory [MB]", title="maximum resident set size")
    for ax in (ax1, ax2):
        ax.grid(True, which="both", alpha=0.3)
    figure.parent.mkdir(parents=True, exist_ok=True)
    tmp = figure.with_name(figure.name + ".part")
    fig.savefig(tmp, dpi=120, format=figure.suffix.lstrip(".") or "png")
    os.replace(tmp, figure)                  # a complete file or none
    plt.close(fig)
    return rows


def main(argv: list[str] | None = None) -> int:
    parser = _Parser(description=__doc__.splitlines()[0])
    parser.add_argument("--dim", type=int, default=3)
    parser.add_argument("--n", type=int, default=8000)
    parser.add_argument("--steps", type=int, default=ls.DEFAULT_STEPS)
    parser.add_argument("--settle", type=int, default=ls.DEFAULT_SETTLE)
    parser.add_argument("--seed", type=int, default=ls.DEFAULT_SEED)
    parser.add_argument("--lammps", choices=("auto", "none"), default="auto")
    parser.add_argument("--brute-n", type=int, default=1000)
    parser.add_argument("--brute-steps", type=int, default=200)
    parser.add_argument("--scaling", type=Path, default=None)
    parser.add_argument("--scaling-settle", type=int, default=4000)
    parser.add_argument("--scaling-steps", type=int, default=200)
    parser.add_argument("--format", choices=("json", "text"), default="json")
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    try:
        args = parser.parse_args(argv)
        ls.lattice(args.dim, args.n)                     # dim and n checked
        for name in ("steps", "brute_steps", "scaling_steps"):
            if getattr(args, name) < 1:
                raise UsageError(f"--{name.replace('_', '-')} = {getattr(args, name)} is not "
                                 "allowed: it must be >= 1")
        for name in ("settle", "scaling_settle", "brute_n"):
            if getattr(args, name) < 0:
                raise UsageError(f"--{name.replace('_', '-')} = {getattr(args, name)} is not "
                                 "allowed: it must be >= 0")
        if args.brute_n:
            ls.lattice(3, args.brute_n)
    except (UsageError, ValueError) as exc:
        print(f"settle.py: {exc}", file=sys.stderr)
        return 2
    if args.worker:
        print(json.dumps(run_engine(args.dim, args.n, args.steps, args.settle, args.seed)))
        return 0

    out = {}
    lammps = None
    if args.lammps == "auto":
        try:
            lammps = ls.run_lammps(args.dim, args.n, args.steps, args.settle, args.seed,
                                   floor="granular").to_dict()
        except ls.LammpsNotFound as exc:
            out["lammps_error"] = str(exc)
    out.update(run_engine(args.dim, args.n, args.steps, args.settle, args.seed))
    if lammps is not None:
        out["lammps"] = lammps
        out["speed_ratio"] = out["atom_steps_per_s"] / lammps["atom_steps_per_s"]
    if args.brute_n:
        out["brute_force"] = run_brute(args.brute_n, args.brute_steps, args.settle, args.seed)
    if args.scaling is not None:
        out["scaling"] = scaling(args.dim, args.scaling_settle, args.scaling_steps, args.seed,
                                 args.scaling)
    out.update(numpy=__import__("numpy").__version__, python=sys.version.split()[0],
               cpus=os.cpu_count())
    if args.format == "json":
        print(json.dumps(out))
    else:
        print(f"dem_edu: {out['atom_steps_per_s']:.3g} atom-steps/s, N = {args.n}, {args.dim}-D, "
              f"contacts/atom {out['contacts_per_atom']:.3f}, peak {out['peak_memory_mb']:.0f} MB")
        if lammps is not None:
            print(f"LAMMPS:  {lammps['atom_steps_per_s']:.3g} atom-steps/s, contacts/atom "
                  f"{lammps['contacts_per_atom']:.3f}; ratio dem_edu/LAMMPS "
                  f"{out['speed_ratio']:.3f}")
        if "brute_force" in out:
            b = out["brute_force"]
            print(f"N = {b['n']}: cell list / brute force = {b['cell_over_brute']:.2f}")
        if math.isfinite(out["dt_over_dt_crit"]):
            print(f"dt/dt_crit = {out['dt_over_dt_crit']:.3f}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
