"""The ``export`` subcommand of ``dem-edu``: a scene written for another engine.

``dem-edu export lammps decline --preset dry --spread 0 --out decline-lammps`` builds the scene
exactly as ``dem-edu run`` does (the same scene options, refused the same way when the scene
does not use them) and writes, into ``--out DIR``, the LAMMPS input of
:func:`dem_edu.lammps.export.export_scene`: ``in.lammps``, ``data.lammps``, ``notes.txt`` (how
each part was mapped) and ``dem_edu.json`` (what reading the dumps back needs). ``--run`` then
runs it with the ``lmp`` of ``pip install "dem_edu[lammps]"`` (one process, one thread) and
reads the dumps back into ``frames.npz`` (the format of :mod:`dem_edu.dem.output`). A part of
the scene that LAMMPS cannot express (a liquid bridge, a belt's moving surface, a stiffness
that differs between pairs) is refused in one line naming it, before anything is written;
exit status 2. A failed LAMMPS run exits with status 3.
"""

from __future__ import annotations

import argparse

from dem_edu.cli import add_budget_options, budget_from, flags_for, number
from dem_edu.commands import run as _run_cmd
from dem_edu.errors import require_output_folder
from dem_edu.scenes.presets import PRESETS

__all__ = ["FLAGS", "register"]

#: Library names and their flags.
FLAGS = flags_for("incline", "belt_speed", "outlet", "n", "t_end", "dim", "seed", "preset",
                  "out", "spread", "every")

_HELP = """\
Write a scene (the scenes of dem-edu run, with the same options) as a LAMMPS data file and
input script, so that it can run on many cores of a larger machine:

    dem-edu export lammps decline --preset dry --spread 0 --out decline-lammps
    cd decline-lammps && mpirun -np 8 lmp -in in.lammps

Each contact law is mapped exactly (notes.txt says how) or refused by name: LAMMPS has no
liquid bridge or ratchet (the wet preset), no moving finite plane (the belt), and one
stiffness per pair of atom types (a polydisperse scene at a fixed contact time has one per
pair: --spread 0 makes the scene monodisperse). --run also runs it here with the lmp of
pip install "dem_edu[lammps]" and reads the dumps back into frames.npz.
Exit status: 0 written, 2 bad input or a part LAMMPS cannot express, 3 the LAMMPS run failed."""


def register(sub) -> None:
    """Add ``dem-edu export`` to the subparsers ``sub``."""
    scenes = _run_cmd.available_scenes()
    p = sub.add_parser("export", help="write a scene for LAMMPS (data file and input script)",
                       description=_HELP, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("engine", choices=("lammps",), metavar="ENGINE", help="the engine: lammps")
    p.add_argument("scene", choices=scenes, metavar="SCENE", help=f"the scene: {', '.join(scenes)}")
    g = p.add_argument_group("scene (as dem-edu run)")
    g.add_argument("--preset", choices=tuple(PRESETS), default="dry",
                   help="the seed's material: dry or wet (default dry)")
    g.add_argument("--n", type=number("--n", integer=True), default=None, metavar="N",
                   help="number of particles (default: the scene's)")
    g.add_argument("--t-end", type=number("--t-end", positive=True), default=None,
                   metavar="T", help="simulated time [s] (default: the scene's)")
    g.add_argument("--dim", type=int, choices=(2, 3), default=2, help="2 or 3 (default 2)")
    g.add_argument("--seed", type=int, default=0, metavar="S",
                   help="random seed, an integer >= 0 (default 0)")
    g.add_argument("--spread", type=number("--spread"), default=None, metavar="S",
                   help="radius spread s in [0, 1): radii uniform in [a(1-s), a(1+s)] "
                        "(default: the scene's; 0 makes every pair's stiffness one value)")
    if "decline" in scenes:
        g.add_argument("--incline", type=number("--incline"), default=None, metavar="DEG",
                       help="decline only: the chute's incline [deg] in (0, 60)")
    if "belt" in scenes:
        g.add_argument("--belt-speed", type=number("--belt-speed"), default=None, metavar="V",
                       help="belt only: the belt's speed [m/s] in (0, 20]")
    if "hopper" in scenes:
        g.add_argument("--outlet", type=number("--outlet"), default=None, metavar="W",
                       help="hopper only: the outlet's width [m]")
    r = p.add_argument_group("output")
    r.add_argument("--out", metavar="DIR", required=True,
                   help="output folder, created if it does not exist; its own folder must exist")
    r.add_argument("--every", type=number("--every", integer=True), default=None, metavar="K",
                   help="steps between dumps (default: the scene's frame interval)")
    r.add_argument("--run", action="store_true",
                   help="also run it here (lmp, one process) and write frames.npz")
    add_budget_options(r)
    p.set_defaults(func=_cmd_export, flags=FLAGS)


def _cmd_export(args) -> int:
    from dem_edu.dem.output import write_npz
    from dem_edu.lammps import export_scene, read_run, run_lmp

    _run_cmd._check_options(args)
    out = require_output_folder("--out", args.out)
    budget = budget_from(args)
    _run_cmd._check_size(args, budget)
    options = _run_cmd._build_options(args, budget)
    if args.spread is not None:
        options["spread"] = args.spread
    if args.every is not None and args.every < 1:
        raise ValueError(f"every = {args.every!r} is not allowed: it must be an integer >= 1")
    scene = _run_cmd._build(args.scene)(args.preset, **options)
    ex = export_scene(scene, out, every=args.every)
    t = ex.translation
    print(f"export: the {scene.name} scene, {scene.preset.name} preset, {scene.dim}-D, "
          f"{scene.sim.n} particles, {t.n_steps} steps of dt = {t.dt:.3g} s, a dump every "
          f"{t.every} steps")
    for name in ("in.lammps", "data.lammps", "notes.txt"):
        print(f"  {out / name}")
    if args.run:
        run_lmp(None, out)
        frames = read_run(out).frames
        path = write_npz(out / "frames.npz", frames, option="--out")
        print(f"  {path} ({frames['t'].size} frames, read back from the LAMMPS dumps)")
    else:
        print(f"run it: cd {out} && lmp -in in.lammps   (or mpirun -np 4 lmp -in in.lammps)")
    return 0
