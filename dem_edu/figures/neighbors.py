r"""Figures of lesson 10, contact detection: what brute force and the cell list cost as N grows,
and what the Verlet skin trades (rebuilds against candidates).

The searches are :mod:`dem_edu.dem.neighbors`'s own (``brute_force_pairs``, ``cell_list_pairs``,
``verlet_list``, ``touching``); the small experiments here only time them and step free
particles past each other, so that the lesson and ``dem-edu figures`` draw the same data:

* :func:`random_packing` -- N spheres (disks) placed uniformly at random, overlaps allowed, in a
  cube sized for a solid fraction;
* :func:`search_scaling` -- wall time of both searches (median of repeats) and the cell list's
  peak memory against N; :func:`scaling_figure` draws time per particle on log axes;
* :func:`skin_study` -- a "gas" of particles at random constant velocities in a periodic cube,
  its Verlet list rebuilt with :meth:`~dem_edu.dem.neighbors.VerletList.needs_rebuild` (the s/2
  rule), for several skins: rebuilds, candidates per particle and time per step;
  :func:`skin_figure` draws the trade-off;
* :func:`missed_contacts` -- the same gas with a rebuild threshold of one's choosing (the s/2
  rule, or a wrong one), every step checked against a fresh search: the contacts the list
  missed.

Wall times depend on the machine (and on what else it runs); the slopes and the counts do not.
Nothing here asserts on a time.

>>> p = random_packing(50, dim=2, phi=0.3, seed=1)
>>> p.x.shape, p.a.shape, bool(np.all(p.x < p.side))
((50, 2), (50,), True)
>>> r = missed_contacts(n=40, n_steps=5, skin=1e-4, seed=2)
>>> r.total, r.threshold == 0.5 * r.skin
(0, True)
"""

from __future__ import annotations

import math
import time
import tracemalloc
from dataclasses import dataclass

import numpy as np
from matplotlib.figure import Figure

from dem_edu.dem.neighbors import (
    Box,
    brute_force_pairs,
    cell_list_pairs,
    touching,
    verlet_list,
)
from dem_edu.errors import require_int, require_nonnegative, require_positive
from dem_edu.figures import Product
from dem_edu.plotting import new_figure
from dem_edu.timing import median_time

__all__ = ["PRODUCTS", "MissedContacts", "Packing", "SearchScaling", "SkinStudy",
           "missed_contacts", "random_packing", "scaling_figure", "scaling_product",
           "search_scaling", "skin_figure", "skin_product", "skin_study"]


# --------------------------------------------------------------------------------------------
# A packing


@dataclass(frozen=True)
class Packing:
    """``x`` (N, dim) [m] uniform in the cube [0, side)^dim, radii ``a`` (N,) [m], ``side`` [m],
    the solid fraction ``phi`` it was sized for (overlaps allowed: the particles are placed
    independently)."""

    x: np.ndarray
    a: np.ndarray
    side: float
    phi: float

    @property
    def box(self) -> Box:
        """The periodic cube [0, side)^dim."""
        dim = self.x.shape[1]
        return Box(np.zeros(dim), np.full(dim, self.side), np.ones(dim, dtype=bool))


def random_packing(n: int, dim: int = 3, phi: float = 0.5, radius: float = 1e-3,
                   spread: float = 0.2, seed=0) -> Packing:
    r"""N particles of radius ``radius`` ×(1 ± ``spread``) (uniform) [m], centres uniform at
    random in a cube of side L with :math:`\sum_k v(a_k) = \phi L^{dim}` (v the disk area or
    sphere volume); ``seed`` an int or a ``numpy.random.Generator``."""
    n = require_int("n", n, minimum=1)
    if dim not in (2, 3):
        raise ValueError(f"dim = {dim!r} is not allowed: it must be 2 or 3")
    phi = require_positive("phi", phi)
    radius = require_positive("radius", radius)
    spread = require_nonnegative("spread", spread)
    if spread >= 1:
        raise ValueError(f"spread = {spread!r} is not allowed: it must be < 1 (radii > 0)")
    rng = np.random.default_rng(seed)
    a = radius * (1.0 + spread * rng.uniform(-1.0, 1.0, n))
    unit = math.pi if dim == 2 else 4.0 / 3.0 * math.pi
    side = (unit * float(np.sum(a**dim)) / phi) ** (1.0 / dim)
    return Packing(x=rng.uniform(0.0, side, (n, dim)), a=a, side=side, phi=phi)


# --------------------------------------------------------------------------------------------
# Scaling: brute force against the cell list


@dataclass(frozen=True)
class SearchScaling:
    """Both searches timed on random packings: ``n`` (k,) sizes; ``cell``, ``brute`` (k,) median
    wall times [s] (``brute`` NaN above ``brute_max``); ``pairs`` (k,) candidate pairs found;
    ``cell_peak_bytes`` (k,) the peak memory one cell-list build allocates [bytes] (measured in
    a separate, untimed build); ``agree``: both searches returned the same pairs wherever both
    ran; the scene: ``dim``, ``phi``, ``skin`` [m], ``radius`` [m]."""

    n: np.ndarray
    cell: np.ndarray
    brute: np.ndarray
    pairs: np.ndarray
    cell_peak_bytes: np.ndarray
    agree: bool
    dim: int
    phi: float
    skin: float
    radius: float

    @property
    def brute_tests(self) -> np.ndarray:
        """Distance tests of the brute force, N(N-1)/2 (k,)."""
        return self.n * (self.n - 1) / 2.0


def _peak_bytes(run) -> int:
    tracemalloc.start()
    try:
        run()
        return int(tracemalloc.get_traced_memory()[1])
    finally:
        tracemalloc.stop()


def search_scaling(sizes=(500, 1000, 2000, 4000, 8000, 16000, 32000), brute_max: int = 8000,
                   dim: int = 3, phi: float = 0.5, skin: float = 1e-4, radius: float = 1e-3,
                   repeats: int = 3, seed=0) -> SearchScaling:
    """Time :func:`~dem_edu.dem.neighbors.cell_list_pairs` (every size) and
    :func:`~dem_edu.dem.neighbors.brute_force_pairs` (sizes <= ``brute_max``) on
    :func:`random_packing` (spread 0.2) at solid fraction ``phi``, skin ``skin`` [m]: the median
    of ``repeats`` builds (one build for a brute force of more than 4e6 tests)."""
    sizes = [require_int("sizes item", s, minimum=2) for s in sizes]
    repeats = require_int("repeats", repeats, minimum=1)
    rng = np.random.default_rng(seed)
    cell, brute, pairs, peak = [], [], [], []
    agree = True
    for n in sizes:
        p = random_packing(n, dim=dim, phi=phi, radius=radius, seed=rng)
        found, t_cell = median_time(lambda p=p: cell_list_pairs(p.x, p.a, skin), repeats)
        cell.append(t_cell)
        pairs.append(len(found))
        peak.append(_peak_bytes(lambda p=p: cell_list_pairs(p.x, p.a, skin)))
        if n <= brute_max:
            reps = repeats if n * (n - 1) / 2 <= 4e6 else 1
            ref, t_brute = median_time(lambda p=p: brute_force_pairs(p.x, p.a, skin), reps)
            brute.append(t_brute)
            agree = agree and np.array_equal(ref.i, found.i) and np.array_equal(ref.j, found.j)
        else:
            brute.append(math.nan)
    return SearchScaling(n=np.asarray(sizes, dtype=float), cell=np.asarray(cell),
                         brute=np.asarray(brute), pairs=np.asarray(pairs),
                         cell_peak_bytes=np.asarray(peak), agree=bool(agree), dim=dim,
                         phi=float(phi), skin=float(skin), radius=float(radius))


def scaling_figure(s: SearchScaling) -> Figure:
    """Wall time per particle [µs] against N on log axes: lines "brute force" and "cell list"
    (measured), with guides "∝ N" through the largest brute-force point and "flat" through the
    cell list's median; a second panel gives the cell list's peak memory per particle."""
    fig, (ax, ax_m) = new_figure(1, 2, width=11.0, height=4.3,
                                 gridspec_kw={"width_ratios": [3, 2]})
    per_b = s.brute / s.n * 1e6
    per_c = s.cell / s.n * 1e6
    ran = np.isfinite(per_b)
    ax.plot(s.n[ran], per_b[ran], "s-", color="tab:red", label="brute force")
    ax.plot(s.n, per_c, "o-", color="tab:blue", label="cell list")
    if ran.any():
        k = int(np.flatnonzero(ran)[-1])
        ax.plot(s.n, per_b[k] * s.n / s.n[k], ":", color="tab:red", lw=1.0,
                label=r"$\propto N$ (all pairs: O(N²) in all)")
    ax.plot(s.n, np.full(s.n.shape, float(np.median(per_c))), ":", color="tab:blue", lw=1.0,
            label="flat (O(N) in all)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("N particles")
    ax.set_ylabel("wall time per particle [µs]")
    ax.set_title(f"{s.dim}-D random packing, φ = {s.phi:g}, skin = {s.skin / s.radius:g} a "
                 "(times: this machine)", fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    ax_m.plot(s.n, s.cell_peak_bytes / s.n, "o-", color="tab:blue", label="cell list")
    ax_m.set_xscale("log")
    ax_m.set_ylim(bottom=0.0)
    ax_m.set_xlabel("N particles")
    ax_m.set_ylabel("peak memory of one build per particle [bytes]")
    ax_m.set_title("one neighbour-cell offset at a time", fontsize=10)
    ax_m.grid(True, which="both", alpha=0.3)
    return fig


# --------------------------------------------------------------------------------------------
# The skin: free particles at random velocities in a periodic cube


def _gas(n, dim, phi, radius, speed, seed):
    rng = np.random.default_rng(seed)
    p = random_packing(n, dim=dim, phi=phi, radius=radius, spread=0.0, seed=rng)
    v = rng.normal(0.0, 1.0, (n, dim))
    v *= speed / np.linalg.norm(v, axis=1, keepdims=True)
    return p, v


def _wrap(x: np.ndarray, side: float) -> np.ndarray:
    return x - side * np.floor(x / side)


@dataclass(frozen=True)
class SkinStudy:
    """A gas of ``n`` particles (radius ``radius`` [m], solid fraction ``phi``) at constant
    random velocities (fastest ``v_max`` [m/s]) in a periodic cube, stepped ``n_steps`` times
    by ``dt`` [s], once per ``skin`` (m,) [m]: ``rebuilds`` (m,) counted with the s/2 rule,
    ``predicted`` (m,) the count the s/2 rule implies for the fastest particle,
    n_steps // (floor(s / (2 v_max dt)) + 1); ``candidates`` (m,) mean list length per particle;
    ``contacts`` mean touching pairs per particle; ``rebuild_time``, ``step_time`` (m,) wall
    time per step [s] spent rebuilding and spent on the rest (moving, the displacement test,
    filtering the touching pairs from the list)."""

    skin: np.ndarray
    rebuilds: np.ndarray
    predicted: np.ndarray
    candidates: np.ndarray
    contacts: np.ndarray
    rebuild_time: np.ndarray
    step_time: np.ndarray
    n: int
    n_steps: int
    dt: float
    v_max: float
    radius: float
    dim: int

    @property
    def cost(self) -> np.ndarray:
        """Wall time per step [s] (m,): rebuilding plus the rest."""
        return self.rebuild_time + self.step_time


def skin_study(skins, n: int = 2000, n_steps: int = 200, dim: int = 3, phi: float = 0.3,
               radius: float = 1e-3, speed: float = 1.0, dt: float = 7e-6,
               seed=0) -> SkinStudy:
    """Step the gas (velocity components normal with deviation ``speed`` [m/s], positions
    wrapped into the cube each step) for each skin in ``skins`` [m], the list kept by
    :func:`~dem_edu.dem.neighbors.verlet_list` and rebuilt when ``needs_rebuild``; each step the
    touching pairs are picked from the list (:func:`~dem_edu.dem.neighbors.touching`), as an
    engine would before computing forces."""
    skins = np.asarray([require_positive("skins item", s) for s in skins], dtype=float)
    n = require_int("n", n, minimum=2)
    n_steps = require_int("n_steps", n_steps, minimum=1)
    dt = require_positive("dt", dt)
    p, v = _gas(n, dim, phi, radius, speed, seed)
    box = p.box
    v_max = float(np.max(np.linalg.norm(v, axis=1)))
    rebuilds, cand, cont, t_build, t_step = [], [], [], [], []
    for s in skins:
        x = p.x.copy()
        vl = verlet_list(x, p.a, s, box)
        count, k_sum, c_sum, build, total = 0, 0, 0, 0.0, 0.0
        for _ in range(n_steps):               # the loop over time steps
            t0 = time.perf_counter()
            x = _wrap(x + v * dt, p.side)
            if vl.needs_rebuild(x):
                t1 = time.perf_counter()
                vl = verlet_list(x, p.a, s, box)
                build += time.perf_counter() - t1
                count += 1
            idx = touching(vl.pairs, x, p.a, box)
            total += time.perf_counter() - t0
            k_sum += len(vl.pairs)
            c_sum += idx.size
        rebuilds.append(count)
        cand.append(k_sum / n_steps / n)
        cont.append(c_sum / n_steps / n)
        t_build.append(build / n_steps)
        t_step.append((total - build) / n_steps)
    interval = np.floor(skins / (2.0 * v_max * dt)) + 1
    return SkinStudy(skin=skins, rebuilds=np.asarray(rebuilds),
                     predicted=(n_steps // interval).astype(int), candidates=np.asarray(cand),
                     contacts=np.asarray(cont), rebuild_time=np.asarray(t_build),
                     step_time=np.asarray(t_step), n=n, n_steps=n_steps, dt=float(dt),
                     v_max=v_max, radius=float(radius), dim=dim)


def skin_figure(study: SkinStudy) -> Figure:
    """Left: rebuilds per step (measured, and the s/2 rule's prediction for the fastest
    particle) and candidates per particle against the skin s/a, log axes. Right: wall time per
    step per particle [µs] against s/a: rebuilding, the rest, and their sum (this machine)."""
    fig, (ax, ax_t) = new_figure(1, 2, width=11.0, height=4.3)
    s = study.skin / study.radius
    ax.plot(s, study.rebuilds / study.n_steps, "o-", color="tab:purple",
            label="rebuilds per step (measured)")
    ax.plot(s, study.predicted / study.n_steps, "x--", color="k", ms=7,
            label=r"s/2 rule, fastest particle: $1/(\lfloor s/2v_{max}\Delta t\rfloor + 1)$")
    ax.plot(s, study.candidates, "s-", color="tab:orange", label="candidates per particle")
    ax.plot(s, study.contacts, ":", color="tab:orange", label="touching pairs per particle")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("skin s / a")
    ax.set_ylabel("per step / per particle")
    ax.set_title(f"{study.n} free particles, {study.n_steps} steps, "
                 rf"$v_{{max}}\Delta t$ = {study.v_max * study.dt / study.radius:.2g} a",
                 fontsize=10)
    ax.legend(fontsize=8)
    ax.grid(True, which="both", alpha=0.3)
    per = 1e6 / study.n
    ax_t.plot(s, study.rebuild_time * per, "o-", color="tab:purple", label="rebuilding")
    ax_t.plot(s, study.step_time * per, "s-", color="tab:orange",
              label="every step: move, test displacement, pick touching")
    ax_t.plot(s, study.cost * per, "k^-", label="total")
    k = int(np.argmin(study.cost))
    ax_t.plot([s[k]], [study.cost[k] * per], "k*", ms=14, label=f"cheapest: s = {s[k]:.2g} a")
    ax_t.set_xscale("log")
    ax_t.set_yscale("log")
    ax_t.set_xlabel("skin s / a")
    ax_t.set_ylabel("wall time per step per particle [µs]")
    ax_t.set_title("the trade-off (times: this machine)", fontsize=10)
    ax_t.legend(fontsize=8)
    ax_t.grid(True, which="both", alpha=0.3)
    return fig


@dataclass(frozen=True)
class MissedContacts:
    """The gas stepped ``n_steps`` times with skin ``skin`` [m], the list rebuilt when some
    particle moved more than ``threshold`` [m] since the last build; ``missed`` (n_steps,) the
    touching pairs absent from the list after each step (every step compared with a fresh
    search at skin 0), ``total`` their sum, ``rebuilds``; ``first`` the first miss as
    (step, i, j) or None."""

    skin: float
    threshold: float
    rebuilds: int
    missed: np.ndarray
    first: tuple[int, int, int] | None

    @property
    def total(self) -> int:
        return int(self.missed.sum())


def missed_contacts(threshold: float | None = None, skin: float = 1e-4, n: int = 1000,
                    n_steps: int = 150, dim: int = 3, phi: float = 0.3, radius: float = 1e-3,
                    speed: float = 1.0, dt: float = 7e-6, seed=0) -> MissedContacts:
    """Step the gas of :func:`skin_study` and count the contacts a Verlet list misses when it is
    rebuilt only once a particle moved more than ``threshold`` [m] (None: the package's own
    ``needs_rebuild``, s/2). Each step the touching pairs of the list
    (:func:`~dem_edu.dem.neighbors.touching`) are compared with those of a fresh
    :func:`~dem_edu.dem.neighbors.cell_list_pairs` at skin 0 (the pairs that overlap now)."""
    skin = require_positive("skin", skin)
    if threshold is not None:
        threshold = require_nonnegative("threshold", threshold)
    n = require_int("n", n, minimum=2)
    n_steps = require_int("n_steps", n_steps, minimum=1)
    p, v = _gas(n, dim, phi, radius, speed, seed)
    box = p.box
    x = p.x.copy()
    vl = verlet_list(x, p.a, skin, box)
    rebuilds, missed, first = 0, np.zeros(n_steps, dtype=int), None
    for step in range(n_steps):                # the loop over time steps
        x = _wrap(x + v * dt, p.side)
        rebuild = vl.needs_rebuild(x) if threshold is None else vl.displacement(x) > threshold
        if rebuild:
            vl = verlet_list(x, p.a, skin, box)
            rebuilds += 1
        listed = vl.pairs.keys()[touching(vl.pairs, x, p.a, box)]
        now = cell_list_pairs(x, p.a, 0.0, box)
        lost = np.setdiff1d(now.keys(), listed)
        missed[step] = lost.size
        if lost.size and first is None:
            i, j = divmod(int(lost[0]), n)
            first = (step + 1, i, j)
    return MissedContacts(skin=float(skin),
                          threshold=float(0.5 * skin if threshold is None else threshold),
                          rebuilds=rebuilds, missed=missed, first=first)


# --------------------------------------------------------------------------------------------
# Products of the main job


def scaling_product(fast: bool = False) -> Figure:
    """Brute force and cell list against N (3-D, φ = 0.5); ``fast``: small sizes, one build."""
    if fast:
        return scaling_figure(search_scaling((200, 400, 800, 1600), brute_max=800, repeats=1))
    return scaling_figure(search_scaling((500, 1000, 2000, 4000, 8000, 16000, 32000, 64000,
                                          128000), brute_max=16000, repeats=5))


def skin_product(fast: bool = False) -> Figure:
    """The skin trade-off (3-D gas); ``fast``: fewer particles, skins and steps."""
    if fast:
        return skin_figure(skin_study([2e-5, 1e-4, 5e-4], n=300, n_steps=40))
    return skin_figure(skin_study(1e-3 * np.geomspace(0.02, 2.0, 9), n=4000, n_steps=250))


PRODUCTS = [
    Product(name="neighbors_scaling.png", make=scaling_product,
            description="Neighbour search: wall time per particle against N for the brute "
                        "force (O(N²)) and the cell list (O(N)), and the cell list's peak "
                        "memory per particle (times depend on the machine)."),
    Product(name="neighbors_skin.png", make=skin_product,
            description="The Verlet skin's trade-off for free particles at random velocities: "
                        "rebuilds per step (with the s/2 rule's prediction), candidates per "
                        "particle, and wall time per step against the skin."),
]
