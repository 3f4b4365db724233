"""Cost of one contact-force evaluation per contact, today's code against the current tree.

Run:  python benchmarks/contact_kernel.py [--contacts M] [--repeats R] [--format json|text]
                                          [--baseline REV|none] [--rounds N] [--seed S]
      (default: 30000 contacts, 21 calls, JSON, baseline 11c958e, 2 rounds; about 20-40 s).
      A hidden ``--current-rev REV`` measures REV instead of the working tree, to compare any
      two revisions (e.g. ``--current-rev 11c958e --baseline 11c958e`` shows the noise floor).

What is measured: for each contact model, one evaluation of M contacts, the way an engine step
pays for it: ``kinematics(...)`` from (M, 3) Fortran-ordered inputs, ``model.forces(kin, state,
dt)`` and taking the returned state (the history update). The median of R timed calls, divided
by M, is ``ns_per_contact``. Every timed call starts from the same input state (a fresh copy,
made outside the timed region), so the state never drifts. R* and m* are constants of a pair:
a code with ``geometry.pair_constants`` gets them computed once, outside the timed region, as
an engine keeps them per neighbour list (``pair_constants_per_list``); a code without it
computes them in every call. The models' calls are timed
round-robin (1, 2, ..., 1, 2, ...), so a burst of load spreads over all models.

Models: ``linear+tangential``; ``hertz+mindlin`` (a revision without ``MindlinFriction`` times
Hertz + ``TangentialFriction`` instead and says so in ``baseline_model``);
``luding+tangential+rolling+torsion``; ``linear+liquid_bridge`` (half the pairs at a gap inside
the rupture distance with a formed bridge, half overlapping); and ``dim2_padded``: disks in the
x-y plane padded into 3-D (z = 0, spin about z only) with linear+tangential, to show what the
padding costs against the 3-D scene.

The scene (one seeded NumPy Generator, the same bits for both codes): spheres of radius 1 mm
(polydisperse +-20 %), density 2500 kg/m^3, random unit normals, overlaps of 0.1-1 % of the
radius, velocities ~0.1 m/s, spins ~10 rad/s, dt = 1e-6 s, k ~ 1e4 N/m, E* = 1e9 Pa. The
springs are preset so that about a fifth of the contacts slide; the measured fraction
(|f_t| >= mu_d load (1 - 1e-9), over touching pairs with load > 0) is printed.

The baseline ("today's code", default commit 11c958e, the last before the contact layer was
made fast) is extracted with ``git archive`` into a temporary directory; each code runs this
file in a ``--worker`` subprocess (one thread: OMP/OPENBLAS/MKL_NUM_THREADS=1), alternating
current, baseline, current, baseline (``--rounds``), and each model's figure is the median of
the runs' medians, so load drifting on a shared machine affects both.
``speedup`` = baseline / current. ``checksum_rel_diff`` compares a sum of |forces| and
|torques| between the two codes (0 when they compute the same numbers; the Mindlin substitute
differs by construction).

The current code keeps freed temporaries in the heap (:mod:`dem_edu.heap`, glibc mallopt);
``--baseline-heap`` times the baseline with the same setting, which separates the kernel's own
gain from the allocator's.

Printed, never asserted: speed depends on the machine. Bad input prints one line and exits 2.
"""

from __future__ import annotations

import argparse
import copy
import dataclasses
import gc
import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parents[1]
DEFAULT_BASELINE = "11c958e"
DT = 1.0e-6              # time step [s]
RADIUS = 1.0e-3          # mean radius [m]
DENSITY = 2500.0         # [kg/m^3]
K_NORMAL = 1.0e4         # linear / Luding loading stiffness [N/m]
GAMMA_N = 0.014          # normal dashpot [N s/m] (e ~ 0.9 for m* ~ 5e-6 kg)
E_STAR = 1.0e9           # Hertz effective modulus [Pa]
G_STAR = 0.206 * E_STAR  # Mindlin effective shear modulus [Pa] (nu = 0.3)
BRIDGE_VOLUME = 1.0e-11  # liquid-bridge volume [m^3] (rupture distance V^(1/3) ~ 0.2 a)
SLIDING_TARGET = 0.2     # fraction of contacts preset beyond the static limit
WORKER_TIMEOUT = 600.0   # [s]
MODEL_NAMES = ("linear+tangential", "hertz+mindlin", "luding+tangential+rolling+torsion",
               "linear+liquid_bridge")


class UsageError(Exception):
    """Bad input: printed as one line, exit 2."""


class _Parser(argparse.ArgumentParser):
    """argparse that raises :class:`UsageError` (one line) instead of printing its usage."""

    def error(self, message):
        raise UsageError(message)


# ------------------------------------------------------------------------------------------
# Worker side: scene, models, timing (runs with PYTHONPATH pointing at one code)
# ------------------------------------------------------------------------------------------

def build_scene(m: int, seed: int, dim: int = 3) -> dict:
    """M contacts (arrays (M, 3) Fortran-ordered, radii and masses (M,)), from one Generator.

    ``dim = 2``: disks in the x-y plane padded into 3-D (z = 0, spin about z only). Returns the
    overlapping scene (``args``), the liquid-bridge scene (``bridge_args``, half the pairs at a
    gap S in (0.05, 0.9) S_c) and the draws that preset the springs and the Luding memory.
    """
    import numpy as np

    rng = np.random.default_rng(seed)
    f = np.asfortranarray

    def unit(x):
        return x / np.linalg.norm(x, axis=1, keepdims=True)

    if dim == 3:
        n = unit(rng.standard_normal((m, 3)))
    else:
        phi = rng.uniform(0.0, 2.0 * np.pi, m)
        n = np.stack([np.cos(phi), np.sin(phi), np.zeros(m)], axis=1)
    a_i = RADIUS * rng.uniform(0.8, 1.2, m)
    a_j = RADIUS * rng.uniform(0.8, 1.2, m)
    mass_i = DENSITY * 4.0 / 3.0 * np.pi * a_i**3
    mass_j = DENSITY * 4.0 / 3.0 * np.pi * a_j**3
    delta = np.minimum(a_i, a_j) * 10.0 ** rng.uniform(-3.0, -2.0, m)   # 0.1-1 % of a

    def vectors(scale):
        x = scale * rng.standard_normal((m, 3)) / np.sqrt(dim)
        if dim == 2:
            x[:, 2] = 0.0
        return x

    def spins(scale):
        w = scale * rng.standard_normal((m, 3)) / np.sqrt(3.0)
        if dim == 2:
            w[:, :2] = 0.0
        return w

    r_j = vectors(0.05)
    v_i, v_j = vectors(0.1), vectors(0.1)
    w_i, w_j = spins(10.0), spins(10.0)
    r_i = r_j + n * (a_i + a_j - delta)[:, None]

    def tangent_dirs():
        t = rng.standard_normal((m, 3))
        if dim == 2:
            t[:, 2] = 0.0
        return unit(t - n * np.einsum("md,md->m", t, n)[:, None])

    def ratios():   # |k xi| / (mu_s F): ~20 % beyond 1, the rest below mu_d/mu_s = 0.8
        slide = rng.uniform(size=m) < SLIDING_TARGET
        return np.where(slide, rng.uniform(1.1, 1.5, m), rng.uniform(0.0, 0.75, m))

    springs = {"tangential": (tangent_dirs(), ratios()),
               "rolling": (tangent_dirs(), ratios()),
               "torsion": (n * rng.choice([-1.0, 1.0], m)[:, None], ratios())}
    memory = delta * np.where(rng.uniform(size=m) < 0.5, rng.uniform(1.0, 1.3, m), 1.0)
    gap_mask = rng.uniform(size=m) < 0.5
    s_c = BRIDGE_VOLUME ** (1.0 / 3.0)                      # Lian's rule, contact angle 0
    gap = s_c * rng.uniform(0.05, 0.9, m)
    r_i_bridge = r_j + n * np.where(gap_mask, a_i + a_j + gap, a_i + a_j - delta)[:, None]

    def pack(ri):
        return (f(ri), f(v_i), f(w_i), a_i, mass_i, f(r_j), f(v_j), f(w_j), a_j, mass_j)

    return {"m": m, "dim": dim, "args": pack(r_i), "bridge_args": pack(r_i_bridge),
            "delta": delta, "R_star": a_i * a_j / (a_i + a_j), "springs": springs,
            "luding_memory": memory, "bridge_flags": np.ones(m)}


def model_specs(scene: dict) -> dict:
    """name -> (model, label, friction mu_d or None, {part: stiffness (M,) or float}, scene
    key): the models of the issue, built with this code's classes."""
    import numpy as np

    from dem_edu.contact.cohesion import LiquidBridge
    from dem_edu.contact.model import ContactModel
    from dem_edu.contact.normal import HertzNormal, LinearNormal, LudingNormal
    from dem_edu.contact.tangential import RollingResistance, TangentialFriction, TorsionResistance

    kt = 2.0 / 7.0 * K_NORMAL
    linear = LinearNormal(k=K_NORMAL, gamma=GAMMA_N)
    friction = TangentialFriction(k=kt, mu_s=0.5, mu_d=0.4)
    k_mindlin = 8.0 * G_STAR * np.sqrt(scene["R_star"] * scene["delta"])
    hertz = HertzNormal(E_star=E_STAR, alpha=0.2)
    try:
        from dem_edu.contact.tangential import MindlinFriction
    except ImportError:
        k_sub = float(np.median(k_mindlin))   # the same stiffness at the median overlap
        hertz_model = (ContactModel(hertz, tangential=TangentialFriction(k=k_sub, mu_s=0.5)),
                       f"hertz+tangential (substitute: no MindlinFriction; k_t = {k_sub:.3g} "
                       "N/m, Mindlin's at the median overlap)", 0.5, {"tangential": k_sub})
    else:
        hertz_model = (ContactModel(hertz, tangential=MindlinFriction(G_star=G_STAR, mu_s=0.5)),
                       "hertz+mindlin", 0.5, {"tangential": k_mindlin})
    luding = ContactModel(
        LudingNormal(k1=K_NORMAL, kp=5.0 * K_NORMAL, kc=1.0e3, phi_f=0.05, gamma=GAMMA_N),
        tangential=friction, rolling=RollingResistance(k=kt, mu_s=0.1),
        torsion=TorsionResistance(k=kt, mu_s=0.1))
    bridge = LiquidBridge(surface_tension=0.5, contact_angle=0.0, volume=BRIDGE_VOLUME)
    return {
        "linear+tangential": (ContactModel(linear, tangential=friction), "linear+tangential",
                              0.4, {"tangential": kt}, "args"),
        "hertz+mindlin": (*hertz_model, "args"),
        "luding+tangential+rolling+torsion": (
            luding, "luding+tangential+rolling+torsion", 0.4,
            {"tangential": kt, "rolling": kt, "torsion": kt}, "args"),
        "linear+liquid_bridge": (ContactModel(linear, cohesion=bridge), "linear+liquid_bridge",
                                 None, {}, "bridge_args"),
    }


def preset_state(model, kin, scene: dict, stiffness: dict, key: str, dt: float):
    """The input state: Luding memory, formed bridges, and springs at |k xi| = ratio mu_s F
    (F from one evaluation with empty springs). Returns (state, springs preset?)."""
    import numpy as np

    m = scene["m"]
    state = model.initial_state(m)
    names = tuple(getattr(model, "part_names", ()))
    if not (dataclasses.is_dataclass(state) and hasattr(state, "parts")):
        return state, False
    parts = list(state.parts)
    if "cohesion" in names and key == "bridge_args":
        parts[names.index("cohesion")] = scene["bridge_flags"].copy()
    normal = state.normal
    if normal is not None and np.shape(normal) == (m,):
        normal = scene["luding_memory"].copy()
    state = dataclasses.replace(state, normal=normal, parts=tuple(parts))
    if not stiffness:
        return state, True
    load = np.asarray(model.forces(kin, copy.deepcopy(state), dt).load)
    preset = True
    for name, k in stiffness.items():
        index = names.index(name)
        part = getattr(model, name)
        if np.shape(parts[index]) != (m, 3):
            preset = False
            continue
        direction, ratio = scene["springs"][name]
        size = ratio * part.mu_s * load / np.asarray(k, dtype=float)
        parts[index] = np.asfortranarray(-direction * size[:, None])   # f = -k xi along dir
    return dataclasses.replace(state, parts=tuple(parts)), preset


def pair_constant_kwargs(args: tuple) -> dict:
    """``R_star``/``m_star`` computed once, as an engine keeps them per neighbour list, when
    this code's ``kinematics`` takes them (a code without ``pair_constants`` recomputes them in
    every call: ``{}``)."""
    try:
        from dem_edu.contact.geometry import pair_constants
    except ImportError:
        return {}
    R_star, m_star = pair_constants(args[3], args[4], args[8], args[9])
    return {"R_star": R_star, "m_star": m_star}


def time_call(model, args: tuple, state0, dt: float, constants: dict):
    """One timed evaluation: kinematics + forces + taking the returned state, from a fresh
    copy of ``state0`` (made before the clock starts). Returns (seconds, output)."""
    from dem_edu.contact.model import kinematics

    state = copy.deepcopy(state0)
    gc.disable()
    try:
        start = time.perf_counter()
        kin = kinematics(*args, **constants)
        out = model.forces(kin, state, dt)
        state = out.state
        return time.perf_counter() - start, out
    finally:
        gc.enable()


def prepare(spec, scene: dict) -> dict:
    """A model ready to time: its input state (springs preset) and what it reports."""
    from dem_edu.contact.model import kinematics

    model, label, mu_d, stiffness, key = spec
    kin = kinematics(*scene[key])
    state0, preset = preset_state(model, kin, scene, stiffness, key, DT)
    return {"model": model, "label": label, "mu_d": mu_d, "args": scene[key], "kin": kin,
            "constants": pair_constant_kwargs(scene[key]),
            "state0": state0, "preset": preset, "m": scene["m"], "times": []}


def time_models(cases: dict, repeats: int) -> None:
    """``repeats`` timed calls of every case, **round-robin** (model 1, 2, ..., 1, 2, ...), so
    a burst of load on a shared machine spreads over the models instead of shifting one
    model's median; one untimed warm-up call each first. A case that raises gets ``error``."""
    import numpy as np

    gc.collect()
    for i in range(repeats + 1):
        for case in cases.values():
            if "error" in case:
                continue
            try:
                seconds, case["out"] = time_call(case["model"], case["args"], case["state0"], DT,
                                                   case["constants"])
            except Exception as exc:  # noqa: BLE001 - a half-rewritten tree is reported
                case["error"] = _error_text(exc)
                continue
            if i == 0:
                case["first"] = np.array(case["out"].force_i, copy=True)
            else:
                case["times"].append(seconds)


def summarize(case: dict) -> dict:
    """One timed case: ns per contact (median), measured sliding fraction, checksum."""
    import numpy as np

    if "error" in case:
        return {"error": case["error"]}
    out, kin, mu_d = case["out"], case["kin"], case["mu_d"]
    result = {"ns_per_contact": statistics.median(case["times"]) / case["m"] * 1e9,
              "model": case["label"], "springs_preset": case["preset"],
              "pair_constants_per_list": bool(case["constants"]),
              "repeatable": bool(np.array_equal(case["first"], np.asarray(out.force_i))),
              "checksum": float(np.abs(out.force_i).sum() + np.abs(out.torque_i).sum()
                                / RADIUS)}
    result["sliding_fraction"] = None
    if mu_d is not None:
        load = np.asarray(out.load)
        f_t = np.linalg.norm(np.asarray(out.f_t), axis=1)
        touching = (np.asarray(kin.delta) > 0.0) & (load > 0.0)
        sliding = touching & (f_t >= mu_d * load * (1.0 - 1e-9))
        result["sliding_fraction"] = float(sliding.sum() / max(touching.sum(), 1))
    return result


def _error_text(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return f"{type(exc).__name__}: {text[0] if text else ''}"


def _keep_heap() -> None:
    """glibc mallopt(M_MMAP_THRESHOLD = 32 MiB, M_TRIM_THRESHOLD = 128 MiB), as dem_edu.heap
    sets on import; written out here because a baseline revision may not have that module."""
    import ctypes
    import ctypes.util

    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        libc.mallopt(-3, 32 * 2**20)
        libc.mallopt(-1, 128 * 2**20)
    except (OSError, AttributeError):
        pass


def worker(m: int, repeats: int, seed: int) -> dict:
    """Everything one code measures; a model that raises is reported, not fatal."""
    import numpy as np

    import dem_edu

    scene3, scene2 = build_scene(m, seed, dim=3), build_scene(m, seed, dim=2)
    cases, failed = {}, {}
    for name, scene, model_name in [(nm, scene3, nm) for nm in MODEL_NAMES] + [
            ("dim2_padded", scene2, "linear+tangential")]:
        try:
            cases[name] = prepare(model_specs(scene)[model_name], scene)
        except Exception as exc:  # noqa: BLE001 - a half-rewritten tree is reported
            failed[name] = {"error": _error_text(exc)}
    time_models(cases, repeats)
    results = {**failed, **{name: summarize(case) for name, case in cases.items()}}
    return {"dem_edu": str(Path(dem_edu.__file__).resolve().parent), "numpy": np.__version__,
            "models": {name: results[name] for name in MODEL_NAMES},
            "dim2_padded": results["dim2_padded"]}


# ------------------------------------------------------------------------------------------
# Parent side: extract revisions, alternate workers, combine, print
# ------------------------------------------------------------------------------------------

def _git(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run(["git", "-C", str(REPO_ROOT), *args], capture_output=True,
                          text=True, timeout=120)


def git_available() -> bool:
    if shutil.which("git") is None:
        return False
    try:
        return _git("rev-parse", "--git-dir").returncode == 0
    except (OSError, subprocess.SubprocessError):
        return False


def resolve_rev(rev: str) -> str | None:
    """The full commit id of ``rev``, or None if it does not name a commit."""
    proc = _git("rev-parse", "--verify", "--quiet", f"{rev}^{{commit}}")
    return proc.stdout.strip() if proc.returncode == 0 else None


def extract(commit: str, into: Path) -> Path:
    """``git archive COMMIT dem_edu | tar -x -C into``; returns ``into``."""
    into.mkdir(parents=True, exist_ok=True)
    archive = subprocess.Popen(["git", "-C", str(REPO_ROOT), "archive", commit, "dem_edu"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    tar = subprocess.run(["tar", "-x", "-C", str(into)], stdin=archive.stdout,
                         capture_output=True, timeout=120)
    archive.stdout.close()
    err = archive.stderr.read().decode(errors="replace").strip()
    archive.wait()
    if archive.returncode != 0 or tar.returncode != 0 or not (into / "dem_edu").is_dir():
        msg = err or tar.stderr.decode(errors="replace").strip() or "no dem_edu/ extracted"
        raise RuntimeError(f"could not extract dem_edu at {commit[:12]}: {msg.splitlines()[0]}")
    return into


def run_worker(root: Path, args: argparse.Namespace, keep_heap: bool = False) -> dict:
    """This file with ``--worker`` and PYTHONPATH=root; its JSON (the last stdout line).
    ``keep_heap``: the worker sets glibc's heap thresholds first (what dem_edu.heap does on
    import in the current code), so a baseline can be timed with the same allocator."""
    env = dict(os.environ, PYTHONPATH=str(root), OMP_NUM_THREADS="1",
               OPENBLAS_NUM_THREADS="1", MKL_NUM_THREADS="1", PYTHONDONTWRITEBYTECODE="1")
    cmd = [sys.executable, str(Path(__file__).resolve()), "--worker", "--contacts",
           str(args.contacts), "--repeats", str(args.repeats), "--seed", str(args.seed)]
    if keep_heap:
        cmd.append("--keep-heap")
    try:
        proc = subprocess.run(cmd, env=env, capture_output=True, text=True,
                              timeout=WORKER_TIMEOUT, cwd=str(root))
    except subprocess.TimeoutExpired:
        return {"error": f"worker timed out after {WORKER_TIMEOUT:g} s"}
    lines = [ln for ln in proc.stdout.splitlines() if ln.strip()]
    try:
        report = json.loads(lines[-1])
    except (IndexError, json.JSONDecodeError):
        err = [ln for ln in proc.stderr.splitlines() if ln.strip()]
        return {"error": f"worker failed (exit {proc.returncode}): "
                         f"{err[-1] if err else 'no output'}"}
    if "error" not in report and Path(report["dem_edu"]) != (root / "dem_edu").resolve():
        return {"error": f"worker imported dem_edu from {report['dem_edu']}, not {root}"}
    return report


def _median_of(runs: list[dict], name: str | None, field: str):
    """The median over worker runs of one model's field (None if any run lacks it)."""
    values = []
    for run in runs:
        entry = run["dim2_padded"] if name is None else run["models"].get(name, {})
        if entry.get(field) is None:
            return None
        values.append(entry[field])
    return statistics.median(values)


def _first_error(runs: list[dict], name: str | None) -> str | None:
    for run in runs:
        entry = run["dim2_padded"] if name is None else run["models"].get(name, {})
        if "error" in entry:
            return entry["error"]
    return None


def combine(current: list[dict], baseline: list[dict], name: str | None) -> dict:
    """One model's entry of the output from the current and baseline worker runs."""
    err = _first_error(current, name)
    if err:
        return {"error": err}
    entry = (current[0]["dim2_padded"] if name is None else current[0]["models"][name])
    out = {"ns_per_contact": _median_of(current, name, "ns_per_contact"),
           "ns_per_contact_runs": [(r["dim2_padded"] if name is None else r["models"][name])
                                   ["ns_per_contact"] for r in current],
           "sliding_fraction": entry["sliding_fraction"], "model": entry["model"],
           "springs_preset": entry["springs_preset"],
           "pair_constants_per_list": entry.get("pair_constants_per_list", False),
           "repeatable": all((r["dim2_padded"] if name is None else r["models"][name])
                             ["repeatable"] for r in current)}
    if baseline:
        b_err = _first_error(baseline, name)
        if b_err:
            out.update(baseline_ns_per_contact=None, speedup=None, baseline_error=b_err)
        else:
            b_entry = baseline[0]["dim2_padded"] if name is None else baseline[0]["models"][name]
            b_ns = _median_of(baseline, name, "ns_per_contact")
            c_sum, b_sum = entry["checksum"], b_entry["checksum"]
            out.update(baseline_ns_per_contact=b_ns, speedup=b_ns / out["ns_per_contact"],
                       baseline_sliding_fraction=b_entry["sliding_fraction"],
                       baseline_model=b_entry["model"],
                       checksum_rel_diff=abs(c_sum - b_sum) / max(abs(b_sum), 1e-300))
    return out


def benchmark(args: argparse.Namespace) -> dict:
    """Extract the revisions, run the workers alternately, combine the medians."""
    notes = []
    have_git = git_available()
    baseline_commit = current_commit = None
    if args.baseline.lower() != "none":
        if not have_git:
            notes.append(f"baseline unavailable: git or the repository at {REPO_ROOT} is "
                         "missing; current code only")
        else:
            baseline_commit = resolve_rev(args.baseline)
            if baseline_commit is None:
                if args.baseline_given:
                    raise UsageError(f"--baseline {args.baseline!r} is not allowed: it names no "
                                     "commit of this repository")
                notes.append(f"baseline unavailable: revision {args.baseline} not in this "
                             "clone; current code only")
    if args.current_rev is not None:
        current_commit = resolve_rev(args.current_rev) if have_git else None
        if current_commit is None:
            raise UsageError(f"--current-rev {args.current_rev!r} is not allowed: it names no "
                             "commit (or git is unavailable)")
    with tempfile.TemporaryDirectory(prefix="contact_kernel_") as tmp:
        current_root = REPO_ROOT
        if current_commit is not None:
            current_root = extract(current_commit, Path(tmp) / "current")
        baseline_root = None
        if baseline_commit is not None:
            try:
                baseline_root = extract(baseline_commit, Path(tmp) / "baseline")
            except RuntimeError as exc:
                notes.append(f"baseline unavailable: {exc}")
        current_runs, baseline_runs = [], []
        for _ in range(args.rounds):
            current_runs.append(run_worker(current_root, args))
            if baseline_root is not None:
                baseline_runs.append(run_worker(baseline_root, args,
                                                keep_heap=args.baseline_heap))
    failed = [r["error"] for r in current_runs if "error" in r]
    if failed:
        raise RuntimeError(f"the current code could not be measured: {failed[0]}")
    if any("error" in r for r in baseline_runs):
        err = next(r["error"] for r in baseline_runs if "error" in r)
        notes.append(f"baseline unavailable: {err}")
        baseline_runs = []
    result = {"contacts": args.contacts, "repeats": args.repeats, "rounds": args.rounds,
              "baseline": args.baseline if baseline_runs else None,
              "baseline_requested": args.baseline, "baseline_heap": args.baseline_heap,
              "baseline_commit": baseline_commit if baseline_runs else None,
              "current": args.current_rev or "working tree", "seed": args.seed, "dt": DT,
              "models": {name: combine(current_runs, baseline_runs, name)
                         for name in MODEL_NAMES},
              "dim2_padded": combine(current_runs, baseline_runs, None)}
    d2, d3 = result["dim2_padded"], result["models"]["linear+tangential"]
    if d2.get("ns_per_contact") and d3.get("ns_per_contact"):
        d2["ratio_to_3d"] = d2["ns_per_contact"] / d3["ns_per_contact"]
    result["machine"] = {"numpy": current_runs[0]["numpy"], "python": platform.python_version(),
                         "cpu_count": os.cpu_count(), "platform": platform.platform(),
                         "threads": 1}
    result["notes"] = notes
    return result


def _fmt(value, spec: str) -> str:
    return "-" if value is None else format(value, spec)


def print_text(result: dict) -> None:
    base = result["baseline"]
    print(f"contact kernel: {result['contacts']} contacts, median of {result['repeats']} calls "
          f"x {result['rounds']} runs per code, dt = {result['dt']:g} s")
    skipped = result["baseline_requested"].lower() == "none"
    print(f"current = {result['current']}, baseline = "
          f"{base or ('none (skipped)' if skipped else 'unavailable')}")
    print(f"{'model':<36}{'ns/contact':>11}{'baseline':>10}{'speedup':>9}{'sliding':>9}"
          "  baseline model")
    rows = [(name, result["models"][name]) for name in MODEL_NAMES]
    rows.append(("dim2_padded (linear+tangential)", result["dim2_padded"]))
    for name, e in rows:
        if "error" in e:
            print(f"{name:<36}  error: {e['error']}")
            continue
        b_model = e.get("baseline_model")
        same = b_model is None or b_model == e["model"]
        print(f"{name:<36}{_fmt(e['ns_per_contact'], '.1f'):>11}"
              f"{_fmt(e.get('baseline_ns_per_contact'), '.1f'):>10}"
              f"{_fmt(e.get('speedup'), '.2f'):>9}{_fmt(e['sliding_fraction'], '.3f'):>9}"
              f"  {'same' if same else b_model}")
        if e.get("baseline_error"):
            print(f"{'':<36}  baseline error: {e['baseline_error']}")
    d2 = result["dim2_padded"]
    if d2.get("ratio_to_3d"):
        print(f"2-D padded / 3-D (linear+tangential): {d2['ratio_to_3d']:.2f}")
    m = result["machine"]
    print(f"numpy {m['numpy']}, python {m['python']}, {m['cpu_count']} CPUs, one thread")
    for note in result["notes"]:
        print(f"note: {note}")


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = _Parser(description=__doc__.splitlines()[0])
    parser.add_argument("--contacts", default="30000", help="contacts M per call (>= 1)")
    parser.add_argument("--repeats", default="21", help="timed calls per model (>= 1)")
    parser.add_argument("--rounds", default="2",
                        help="worker runs per code, alternating (default 2; >= 1)")
    parser.add_argument("--format", default="json", help="json or text")
    parser.add_argument("--baseline", default=None,
                        help=f"revision of today's code (default {DEFAULT_BASELINE}; 'none' "
                             "to skip)")
    parser.add_argument("--seed", default="0", help="scene seed (integer >= 0)")
    parser.add_argument("--current-rev", default=None, help=argparse.SUPPRESS)
    parser.add_argument("--worker", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--keep-heap", action="store_true", help=argparse.SUPPRESS)
    parser.add_argument("--baseline-heap", action="store_true",
                        help="time the baseline with the current code's heap setting "
                             "(dem_edu.heap), to separate the kernel's gain from the "
                             "allocator's")
    args = parser.parse_args(argv)
    for name, minimum in (("contacts", 1), ("repeats", 1), ("rounds", 1), ("seed", 0)):
        raw = getattr(args, name)
        try:
            value = int(raw)
        except ValueError:
            value = None
        if value is None or value < minimum:
            raise UsageError(f"--{name} {raw!r} is not allowed: it must be an integer "
                             f">= {minimum}")
        setattr(args, name, value)
    if args.format not in ("json", "text"):
        raise UsageError(f"--format {args.format!r} is not allowed: use json or text")
    args.baseline_given = args.baseline is not None
    args.baseline = DEFAULT_BASELINE if args.baseline is None else args.baseline
    for name in ("baseline", "current_rev"):
        rev = getattr(args, name)
        if rev is not None and not re.fullmatch(r"[A-Za-z0-9][A-Za-z0-9._/~^@{}-]*", rev):
            raise UsageError(f"--{name.replace('_', '-')} {rev!r} is not allowed: give a "
                             "revision (commit, tag or branch) or 'none'")
    return args


def main(argv: list[str] | None = None) -> int:
    try:
        args = parse_args(argv)
        if args.worker:
            if args.keep_heap:
                _keep_heap()
            try:
                print(json.dumps(worker(args.contacts, args.repeats, args.seed)))
            except Exception as exc:  # noqa: BLE001 - reported to the parent as one line
                print(json.dumps({"error": _error_text(exc)}))
                return 1
            return 0
        result = benchmark(args)
        if args.format == "json":
            print(json.dumps(result, indent=2))
        else:
            print_text(result)
        entries = [*result["models"].values(), result["dim2_padded"]]
        if all("error" in e for e in entries):
            print("contact_kernel: every model failed on the current code: "
                  f"{entries[0]['error']}", file=sys.stderr)
            return 1
        return 0
    except UsageError as exc:
        print(f"contact_kernel: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("contact_kernel: interrupted", file=sys.stderr)
        return 130
    except (RuntimeError, OSError, subprocess.SubprocessError) as exc:
        print(f"contact_kernel: {exc}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
