r"""Neighbour search: candidate contact pairs by brute force and by a cell list, and a Verlet list.

The rule (Verlet 1967, Phys. Rev. 159, 98; Allen & Tildesley, "Computer Simulation of Liquids",
2nd ed. 2017, sec. 5.3 Verlet list and 5.4 cell structures): **a pair (i, j), i < j, is a
candidate when its surface gap is below the skin s**,

.. math:: |x_i - x_j| < a_i + a_j + s,

and the list of candidates built at positions :math:`x_{ref}` stays valid (holds every pair that
can touch) until some particle has moved more than s/2 since: two particles that each moved less
than s/2 have closed their gap by less than s, so a pair outside the list cannot touch yet.

Shapes and units: positions ``x`` (N, dim) [m], dim 2 (disks) or 3 (spheres); radii ``a`` (N,)
[m] > 0; skin ``s`` [m] >= 0. The largest pair cutoff is :math:`r_c = 2\max a + s`.

Periodic boundaries: a :class:`Box` (``lo``, ``hi`` (dim,) [m], ``periodic`` (dim,) bool). On a
periodic axis of length L the minimum-image separation :math:`d - L\,\mathrm{rint}(d/L)` is
used and positions may lie anywhere (they are taken modulo L); L must exceed :math:`2 r_c`, so
that at most one image of a partner is within reach. Non-periodic axes ignore the box.

Two searches return the same :class:`Pairs` (bit for bit: the same distance formula):

* :func:`brute_force_pairs` -- every pair by NumPy broadcasting in row blocks, O(N²): the
  reference, and the lesson's starting point; refused above :data:`BRUTE_FORCE_MAX_N`.
* :func:`cell_list_pairs` -- cells of side >= r_c, particles sorted by cell, pairs built one
  neighbour-cell offset at a time (the own cell with i < j, and half of the other 3^dim - 1
  offsets, so each pair is found once): O(N) work and memory.

:func:`verlet_list` wraps either in a :class:`VerletList` that says when it must be rebuilt;
:func:`touching` picks the candidates that overlap now (δ = a_i + a_j - |x_i - x_j| > 0), so
that a contact kernel sees only touching pairs.

>>> import numpy as np
>>> x = np.array([[0.0, 0.0], [2.05e-3, 0.0], [5e-3, 0.0]])      # [m]
>>> a = np.full(3, 1e-3)                                          # [m]
>>> p = cell_list_pairs(x, a, skin=1e-4)
>>> p.i.tolist(), p.j.tolist()            # gap 0.05 mm < skin; the third sphere is 0.95 mm away
([0], [1])
>>> touching(p, x, a).tolist()            # listed, but not overlapping
[]
>>> box = Box(lo=[0.0, 0.0], hi=[6e-3, 1e-2], periodic=[True, False])
>>> brute_force_pairs(x, a, 1e-4, box).i.tolist()   # (0, 2): 1 mm apart through the x boundary
[0, 0]
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field

import numpy as np

from dem_edu.contact.history import pair_keys
from dem_edu.errors import require_nonnegative, require_vector

__all__ = [
    "BRUTE_FORCE_MAX_N",
    "Box",
    "Pairs",
    "VerletList",
    "brute_force_pairs",
    "cell_list_pairs",
    "touching",
    "verlet_list",
]

#: The largest N :func:`brute_force_pairs` accepts (N²/2 distance tests: ~2e8 at the limit).
BRUTE_FORCE_MAX_N = 20_000

#: Elements of one broadcast block of the brute force (16 MB per float64 temporary).
_BLOCK_ELEMENTS = 2**21

#: Candidate tests per chunk of one cell offset: bounds the cell list's temporaries (~100 B each).
_CHUNK = 2**18

#: Cells are this much wider than the cutoff, so that a rounding of x/size cannot put two
#: particles closer than the cutoff two cells apart.
_CELL_MARGIN = 1.0 + 1e-9

#: At most this many cells along a non-periodic axis (the linear cell index fits in int64).
_MAX_CELLS_PER_AXIS = 2**20

CRITERION = "|x_i - x_j| < a_i + a_j + skin (minimum image on periodic axes), i < j"


# --------------------------------------------------------------------------------------------
# Types


@dataclass(frozen=True)
class Box:
    """An axis-aligned box: corners ``lo``, ``hi`` (dim,) [m] with hi > lo, ``periodic`` (dim,)
    bool. Only its periodic axes matter to the neighbour search (lengths ``hi - lo``).

    >>> Box([0, 0], [1, 2], [True, False]).length.tolist()
    [1.0, 2.0]
    >>> Box([0, 0], [1, 0], [True, True])
    Traceback (most recent call last):
    ...
    ValueError: box hi[1] = 0.0 is not allowed: it must be > lo[1] = 0.0
    """

    lo: np.ndarray
    hi: np.ndarray
    periodic: np.ndarray

    def __post_init__(self):
        lo = require_vector("box lo", self.lo, (2, 3))
        hi = require_vector("box hi", self.hi, (2, 3))
        if hi.shape != lo.shape:
            raise ValueError(f"box hi has shape {hi.shape} and lo has shape {lo.shape}: "
                             "they must have equal shapes (dim,)")
        per = np.asarray(self.periodic)
        if per.shape != lo.shape or per.dtype != bool:
            raise ValueError(f"box periodic = {self.periodic!r} is not allowed: it must be "
                             f"{lo.size} booleans, one per axis")
        bad = np.flatnonzero(~(hi > lo))
        if bad.size:
            k = int(bad[0])
            raise ValueError(f"box hi[{k}] = {float(hi[k])!r} is not allowed: it must be "
                             f"> lo[{k}] = {float(lo[k])!r}")
        for name, arr in (("lo", lo), ("hi", hi), ("periodic", per.copy())):
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @property
    def dim(self) -> int:
        return int(self.lo.size)

    @property
    def length(self) -> np.ndarray:
        """Edge lengths hi - lo (dim,) [m]."""
        return self.hi - self.lo


@dataclass(frozen=True)
class Pairs:
    """Candidate pairs (the module docstring's rule), K of them.

    ``i``, ``j`` (K,) int64 particle indices with i < j, sorted by (i, j) lexicographically, no
    duplicates (read-only); ``n_particles`` N; ``skin`` s [m]; ``cutoff`` the largest pair
    cutoff 2 max(a) + s [m] (each pair's own is a_i + a_j + s, see ``criterion``); ``method``
    the search that built them.
    """

    i: np.ndarray
    j: np.ndarray
    n_particles: int
    skin: float
    cutoff: float
    method: str
    criterion: str = field(default=CRITERION)

    def __len__(self) -> int:
        return int(self.i.size)

    def keys(self, n_ids: int | None = None) -> np.ndarray:
        """Pair keys i·n_ids + j (K,) int64, the contact layer's convention
        (:func:`dem_edu.contact.history.pair_keys`); ``n_ids`` defaults to ``n_particles``
        (pass n_particles + n_walls when walls are partners too).
        """
        return pair_keys(self.i, self.j, self.n_particles if n_ids is None else n_ids)


@dataclass(frozen=True)
class VerletList:
    """Candidate ``pairs`` built at ``x_ref`` (N, dim) [m] with skin ``skin`` [m] (Verlet 1967).

    Valid while every particle has moved at most s/2 from ``x_ref`` (minimum image on the
    ``box``'s periodic axes): :meth:`needs_rebuild` tests max |x - x_ref|² > (s/2)².
    """

    pairs: Pairs
    x_ref: np.ndarray
    skin: float
    box: Box | None = None
    method: str = "cell"

    def displacement(self, x) -> float:
        """The largest displacement max_k |x_k - x_ref,k| [m] since the list was built."""
        return math.sqrt(self._max_displacement2(x))

    def needs_rebuild(self, x, unwrapped: bool = False) -> bool:
        """True when some particle has moved more than skin/2 since the list was built.
        ``unwrapped``: positions are never wrapped into the box, so x - x_ref is the
        displacement itself and the minimum image is skipped (an engine's own positions)."""
        return self._max_displacement2(x, unwrapped) > (0.5 * self.skin) ** 2

    def updated(self, x, a) -> VerletList:
        """This list if it is still valid at ``x``, else a new one built at ``x`` (radii ``a``)."""
        if not self.needs_rebuild(x):
            return self
        return verlet_list(x, a, self.skin, self.box, method=self.method)

    def _max_displacement2(self, x, unwrapped: bool = False) -> float:
        x = np.asarray(x, dtype=float)
        if x.shape != self.x_ref.shape:
            raise ValueError(f"x has shape {x.shape}: it must have the list's shape "
                             f"{self.x_ref.shape}")
        d = x - self.x_ref
        if not unwrapped:
            _minimum_image(d, self.box)
        r2 = np.einsum("ij,ij->i", d, d)
        worst = float(r2.max())
        if not math.isfinite(worst):
            _require_finite_rows("x", x)
        return worst


# --------------------------------------------------------------------------------------------
# Input checks


def _require_finite_rows(name: str, x: np.ndarray) -> None:
    bad = np.flatnonzero(~np.isfinite(x).all(axis=1))
    if bad.size:
        k = int(bad[0])
        raise ValueError(f"{name}[{k}] = {x[k].tolist()!r} is not allowed: every position must "
                         "be finite [m]")


def _check_positions(x) -> np.ndarray:
    try:
        x = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("x is not allowed: it must be an (N, dim) array of numbers") from None
    if x.ndim != 2 or x.shape[1] not in (2, 3) or x.shape[0] < 1:
        raise ValueError(f"x has shape {x.shape}: it must have shape (N, 2) or (N, 3) with "
                         "N >= 1")
    _require_finite_rows("x", x)
    return x


def _check_radii(a, n: int) -> np.ndarray:
    try:
        a = np.asarray(a, dtype=float)
    except (TypeError, ValueError):
        raise ValueError("a is not allowed: it must be an (N,) array of radii [m]") from None
    if a.shape != (n,):
        raise ValueError(f"a has shape {a.shape}: it must have shape ({n},), one radius per "
                         "particle")
    bad = np.flatnonzero(~(np.isfinite(a) & (a > 0)))
    if bad.size:
        k = int(bad[0])
        raise ValueError(f"a[{k}] = {float(a[k])!r} is not allowed: every radius must be a "
                         "finite number > 0 [m]")
    return a


def _check_skin(skin) -> float:
    return require_nonnegative("skin", skin)


def _check_box(box, dim: int, cutoff: float) -> Box | None:
    if box is None:
        return None
    if not isinstance(box, Box):
        try:
            box = Box(*box)
        except TypeError:
            raise ValueError(f"box = {box!r} is not allowed: it must be a Box, a "
                             "(lo, hi, periodic) tuple, or None") from None
    if box.dim != dim:
        raise ValueError(f"box has dim {box.dim}: it must match the positions' dim {dim}")
    too_small = np.flatnonzero(box.periodic & ~(box.length > 2 * cutoff))
    if too_small.size:
        k = int(too_small[0])
        raise ValueError(f"box length[{k}] = {float(box.length[k])!r} m is not allowed on a "
                         f"periodic axis: it must exceed 2 x the largest cutoff "
                         f"(2 max(a) + skin = {cutoff!r} m), i.e. > {2 * cutoff!r} m")
    return box


def _checked(x, a, skin, box):
    """Validated (x, a, skin, box, cutoff)."""
    x = _check_positions(x)
    a = _check_radii(a, x.shape[0])
    s = _check_skin(skin)
    cutoff = 2.0 * float(a.max()) + s
    return x, a, s, _check_box(box, x.shape[1], cutoff), cutoff


# --------------------------------------------------------------------------------------------
# Shared geometry (one formula, so that both searches decide every pair identically)


def _minimum_image(d: np.ndarray, box: Box | None) -> None:
    """In place on (M, dim) separations: d - L rint(d / L) on the periodic axes."""
    if box is None:
        return
    for k in np.flatnonzero(box.periodic):
        L = box.length[k]
        d[:, k] -= L * np.rint(d[:, k] / L)


def _periodic_lengths(box: Box | None, dim: int) -> list[float | None]:
    if box is None:
        return [None] * dim
    return [float(box.length[k]) if box.periodic[k] else None for k in range(dim)]


def _within(xc, ac, lengths, skin, p, q) -> np.ndarray:
    """Mask of the candidates among pairs (p, q) of rows: r² < (a_p + a_q + s)².

    ``xc`` the position components (dim arrays), ``ac`` the radii, ``lengths`` L per axis or
    None; ``p``, ``q`` (M,) row indices. The same arithmetic, in the same order, as
    :func:`_within_block`, so that both searches decide every pair alike.
    """
    r2 = None
    for comp, L in zip(xc, lengths, strict=True):
        d = np.take(comp, p) - np.take(comp, q)
        if L is not None:
            d -= L * np.rint(d / L)
        d *= d
        r2 = d if r2 is None else np.add(r2, d, out=r2)
    cut = np.take(ac, p) + np.take(ac, q)
    cut += skin
    cut *= cut
    return r2 < cut


def _pairs(i, j, n, skin, cutoff, method) -> Pairs:
    i = np.ascontiguousarray(i, dtype=np.int64)
    j = np.ascontiguousarray(j, dtype=np.int64)
    i.setflags(write=False)
    j.setflags(write=False)
    return Pairs(i=i, j=j, n_particles=int(n), skin=float(skin), cutoff=float(cutoff),
                 method=method)


# --------------------------------------------------------------------------------------------
# Brute force


def brute_force_pairs(x, a, skin, box=None) -> Pairs:
    r"""Every candidate pair (|x_i - x_j| < a_i + a_j + s, i < j) by testing all N(N-1)/2 pairs.

    The reference search (Allen & Tildesley sec. 5.3 start from it): NumPy broadcasting over
    blocks of rows against all later rows (a block holds at most 2²¹ pairs, so memory stays
    ~100 MB at the limit); O(N²) time. ``x`` (N, dim) [m], ``a`` (N,) [m], ``skin`` [m] >= 0,
    ``box`` a :class:`Box` or None. Refuses N > :data:`BRUTE_FORCE_MAX_N` (use
    :func:`cell_list_pairs`).
    """
    x, a, s, box, cutoff = _checked(x, a, skin, box)
    n, dim = x.shape
    if n > BRUTE_FORCE_MAX_N:
        raise ValueError(f"N = {n} particles is not allowed for brute_force_pairs: it tests all "
                         f"N²/2 pairs, so N must be <= {BRUTE_FORCE_MAX_N} (use "
                         "cell_list_pairs)")
    xc = [np.ascontiguousarray(x[:, k]) for k in range(dim)]
    lengths = _periodic_lengths(box, dim)
    rows = max(1, min(2048, _BLOCK_ELEMENTS // n))
    found_i, found_j = [], []
    for r0 in range(0, n, rows):                      # a loop over row blocks, not particles
        r1 = min(n, r0 + rows)
        p = np.arange(r0, r1)[:, None]                # rows i
        q = np.arange(r0, n)[None, :]                 # columns j >= r0
        mask = _within_block(xc, a, lengths, s, p, q)
        mask = np.triu(mask, k=1)                     # j > i (column r0 + c, row r0 + r)
        ii, jj = np.nonzero(mask)                     # row-major: sorted by (i, j)
        found_i.append(ii + r0)
        found_j.append(jj + r0)
    return _pairs(np.concatenate(found_i), np.concatenate(found_j), n, s, cutoff, "brute force")


def _within_block(xc, ac, lengths, skin, p, q) -> np.ndarray:
    """:func:`_within` for a block: ``p`` (B, 1) and ``q`` (1, C) index ranges."""
    r2 = None
    for comp, L in zip(xc, lengths, strict=True):
        d = comp[p] - comp[q]
        if L is not None:
            d -= L * np.rint(d / L)
        d *= d
        r2 = d if r2 is None else np.add(r2, d, out=r2)
    cut = ac[p] + ac[q]
    cut += skin
    cut *= cut
    return r2 < cut


# --------------------------------------------------------------------------------------------
# Cell list


def _half_offsets(dim: int) -> list[tuple[int, ...]]:
    """The 3^dim - 1 neighbour offsets' half whose first non-zero component is +1."""
    out = []
    for o in itertools.product((-1, 0, 1), repeat=dim):
        nz = [c for c in o if c != 0]
        if nz and nz[0] > 0:
            out.append(o)
    return out


def _cell_coordinates(x, cutoff, box):
    """Integer cell coordinates (N, dim) and cells per axis (dim,) for cells of side >= cutoff.

    Periodic axis of length L: floor(L / cutoff) cells of side L / n over the box, positions
    taken modulo L. Other axes: cells of side cutoff from the smallest coordinate (more, if the
    axis would have over 2²⁰ cells).
    """
    n, dim = x.shape
    coords = np.empty((n, dim), dtype=np.int64)
    n_cells = np.empty(dim, dtype=np.int64)
    size_min = cutoff * _CELL_MARGIN
    for k in range(dim):                              # a loop over axes (2 or 3)
        xk = x[:, k]
        if box is not None and box.periodic[k]:
            L = float(box.length[k])
            m = max(1, int(L // size_min))
            size = L / m
            u = xk - box.lo[k]
            u = u - L * np.floor(u / L)               # in [0, L] (L itself by rounding)
        else:
            lo = float(xk.min())
            span = float(xk.max()) - lo
            size = max(size_min, span / (_MAX_CELLS_PER_AXIS - 1))
            m = int(span // size) + 1
            u = xk - lo
        c = np.floor(u / size).astype(np.int64)
        np.clip(c, 0, m - 1, out=c)
        coords[:, k] = c
        n_cells[k] = m
    return coords, n_cells


def _ravel(c: np.ndarray, n_cells: np.ndarray) -> np.ndarray:
    """Linear (C-order) cell index of cell coordinates (M, dim)."""
    lin = c[:, 0].copy()
    for k in range(1, c.shape[1]):
        lin *= n_cells[k]
        lin += c[:, k]
    return lin


def _expand_blocks(sa, na, sb, nb):
    """All (p, q) with p in [sa, sa + na), q in [sb, sb + nb) for each block, concatenated.

    Block b contributes na·nb rows (p = sa + t // nb, q = sb + t mod nb, t = 0 .. na·nb - 1);
    np.repeat and one arange build them without a loop over blocks.
    """
    sizes = na * nb
    total = int(sizes.sum())
    first = np.cumsum(sizes) - sizes
    t = np.arange(total, dtype=np.int64)
    t -= np.repeat(first, sizes)
    nb_rep = np.repeat(nb, sizes)
    p, q = np.divmod(t, nb_rep)
    p += np.repeat(sa, sizes)
    q += np.repeat(sb, sizes)
    return p, q


def cell_list_pairs(x, a, skin, box=None) -> Pairs:
    r"""Every candidate pair (|x_i - x_j| < a_i + a_j + s, i < j) with a cell list.

    Allen & Tildesley sec. 5.4: space is cut into cells of side >= the largest cutoff
    r_c = 2 max(a) + s, so a candidate's partner lies in the same or an adjacent cell. The
    particles are sorted by linear cell index (``np.argsort``), each occupied cell is a range of
    the sorted order, and the pairs are built one neighbour-cell offset at a time: the own cell
    (i < j) and the half of the 3^dim - 1 offsets whose first non-zero component is +1, so each
    pair of cells, and so each pair, is met once. For each offset every occupied cell's
    particles meet the offset cell's, expanded with ``np.repeat`` (no loop over cells or
    particles), tested, and kept. On periodic axes cell coordinates wrap, and the distance is
    the minimum image. Only occupied cells are stored (memory O(N) however sparse the packing);
    the tests of one offset are processed in chunks of 2¹⁸, so peak memory stays flat in N.

    ``x`` (N, dim) [m], ``a`` (N,) [m], ``skin`` [m] >= 0, ``box`` a :class:`Box` or None.
    Returns the same :class:`Pairs` as :func:`brute_force_pairs`.
    """
    x, a, s, box, cutoff = _checked(x, a, skin, box)
    n, dim = x.shape
    coords, n_cells = _cell_coordinates(x, cutoff, box)
    lin = _ravel(coords, n_cells)
    order = np.argsort(lin, kind="stable")            # particles sorted by cell
    lin_sorted = lin[order]
    starts = np.flatnonzero(np.diff(lin_sorted)) + 1
    cell_start = np.concatenate(([0], starts)).astype(np.int64)      # (M,) occupied cells
    cell_count = np.diff(np.append(cell_start, n))
    cell_id = lin_sorted[cell_start]
    cell_coord = coords[order[cell_start]]

    # Sorted (cell-ordered) copies: contiguous components, radii, and the original ids.
    xc = [np.ascontiguousarray(x[order, k]) for k in range(dim)]
    ac = a[order]
    lengths = _periodic_lengths(box, dim)
    periodic = np.zeros(dim, bool) if box is None else box.periodic
    # With fewer than 3 cells on a periodic axis, two offsets can reach the same cell (and an
    # offset its own cell): such visits are skipped or deduplicated below.
    degenerate = bool(np.any(periodic & (n_cells < 3)))

    found = []

    def collect(sa, na, sb, nb, own: bool):
        sizes = na * nb
        cum = np.cumsum(sizes)
        total = int(cum[-1]) if cum.size else 0
        if total == 0:
            return
        cuts = np.searchsorted(cum, np.arange(_CHUNK, total, _CHUNK), side="left")
        bounds = [0, *np.unique(cuts + 1).tolist(), sizes.size]
        for b0, b1 in itertools.pairwise(bounds):     # chunks of about _CHUNK tests
            if b1 <= b0:
                continue
            p, q = _expand_blocks(sa[b0:b1], na[b0:b1], sb[b0:b1], nb[b0:b1])
            if own:
                keep = p < q
                p, q = p[keep], q[keep]
            keep = _within(xc, ac, lengths, s, p, q)
            gi = np.take(order, p[keep])
            gj = np.take(order, q[keep])
            lo = np.minimum(gi, gj)
            hi = np.maximum(gi, gj)
            lo *= n
            lo += hi
            found.append(lo)                          # key = min·N + max

    # The own cell: pairs within each occupied cell holding two or more particles.
    multi = np.flatnonzero(cell_count > 1)
    collect(cell_start[multi], cell_count[multi], cell_start[multi], cell_count[multi], True)

    for offset in _half_offsets(dim):                 # the only loop: 4 (2-D) or 13 (3-D)
        nb_coord = cell_coord + np.asarray(offset, dtype=np.int64)
        valid = np.ones(cell_id.size, dtype=bool)
        for k in range(dim):
            if periodic[k]:
                np.mod(nb_coord[:, k], n_cells[k], out=nb_coord[:, k])
            elif offset[k] != 0:
                valid &= (nb_coord[:, k] >= 0) & (nb_coord[:, k] < n_cells[k])
        nb_id = _ravel(nb_coord, n_cells)
        pos = np.searchsorted(cell_id, nb_id)
        np.minimum(pos, cell_id.size - 1, out=pos)
        valid &= cell_id[pos] == nb_id                # the offset cell is occupied
        if degenerate:
            valid &= nb_id != cell_id                 # wrapped onto itself: done as own cell
        src = np.flatnonzero(valid)
        dst = pos[src]
        collect(cell_start[src], cell_count[src], cell_start[dst], cell_count[dst], False)

    keys = np.concatenate(found) if found else np.zeros(0, dtype=np.int64)
    keys = np.unique(keys) if degenerate else np.sort(keys)
    i, j = np.divmod(keys, n)
    return _pairs(i, j, n, s, cutoff, "cell list")


# --------------------------------------------------------------------------------------------
# Verlet list and touching pairs


_METHODS = {"cell": cell_list_pairs, "brute": brute_force_pairs}


def verlet_list(x, a, skin, box=None, method: str = "cell") -> VerletList:
    """A :class:`VerletList`: candidates (gap < ``skin``) at ``x`` (N, dim) [m], radii ``a``
    (N,) [m], by ``method`` ``"cell"`` (:func:`cell_list_pairs`) or ``"brute"``
    (:func:`brute_force_pairs`); ``box`` a :class:`Box` or None.

    >>> import numpy as np
    >>> x = np.array([[0.0, 0.0, 0.0], [2.05e-3, 0.0, 0.0]])
    >>> vl = verlet_list(x, [1e-3, 1e-3], skin=2e-4)
    >>> len(vl.pairs), vl.needs_rebuild(x + [0.0, 9e-5, 0.0]), vl.needs_rebuild(x + 1.1e-4)
    (1, False, True)
    """
    if method not in _METHODS:
        raise ValueError(f"method = {method!r} is not allowed: choose one of "
                         f"{', '.join(map(repr, _METHODS))}")
    pairs = _METHODS[method](x, a, skin, box)
    x = np.array(x, dtype=float)
    x.setflags(write=False)
    box = _check_box(box, x.shape[1], pairs.cutoff)
    return VerletList(pairs=pairs, x_ref=x, skin=pairs.skin, box=box, method=method)


def touching(pairs: Pairs, x, a, box=None) -> np.ndarray:
    r"""Indices (T,) int64, ascending, of the candidate ``pairs`` that overlap now:
    δ = a_i + a_j - |x_i - x_j| > 0, i.e. |x_i - x_j|² < (a_i + a_j)² (minimum image on the
    ``box``'s periodic axes). ``x`` (N, dim) [m], ``a`` (N,) [m].

    Gathers with ``np.take`` on contiguous components (engine_speed.md items 2 and 4), so that
    the contact kernel runs on ``pairs.i[idx]``, ``pairs.j[idx]`` only. Checks shapes only (it
    runs every step).
    """
    x = np.asarray(x, dtype=float)
    a = np.asarray(a, dtype=float)
    n = pairs.n_particles
    if x.ndim != 2 or x.shape[0] != n or x.shape[1] not in (2, 3):
        raise ValueError(f"x has shape {x.shape}: it must have shape ({n}, 2) or ({n}, 3), "
                         "one row per particle of the pairs")
    if a.shape != (n,):
        raise ValueError(f"a has shape {a.shape}: it must have shape ({n},)")
    if box is not None and not isinstance(box, Box):
        box = Box(*box)
    if box is not None and box.dim != x.shape[1]:
        raise ValueError(f"box has dim {box.dim}: it must match the positions' dim {x.shape[1]}")
    lengths = _periodic_lengths(box, x.shape[1])
    r2 = None
    for k, L in enumerate(lengths):
        comp = np.ascontiguousarray(x[:, k])
        d = np.take(comp, pairs.i) - np.take(comp, pairs.j)
        if L is not None:
            d -= L * np.rint(d / L)
        d *= d
        r2 = d if r2 is None else np.add(r2, d, out=r2)
    reach = np.take(a, pairs.i) + np.take(a, pairs.j)
    reach *= reach
    return np.flatnonzero(r2 < reach)
