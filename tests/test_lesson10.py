"""Lesson 10's experiments and figures (dem_edu.figures.neighbors) against theory and an
independent search, and the lesson's hand-built tie cases against the package's searches.

The lesson itself, its checks and its wrong answers are tested by the data-driven
tests/test_lessons.py and tests/test_grading_lessons.py; nothing here asserts on a time.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.spatial import cKDTree

from dem_edu.dem.neighbors import brute_force_pairs, cell_list_pairs
from dem_edu.figures.neighbors import (
    missed_contacts,
    random_packing,
    scaling_figure,
    search_scaling,
    skin_figure,
    skin_study,
)
from dem_edu.grading import lesson10


@pytest.mark.parametrize("dim", [2, 3])
def test_random_packing_has_its_solid_fraction(dim):
    p = random_packing(300, dim=dim, phi=0.35, spread=0.3, seed=7)
    unit = math.pi if dim == 2 else 4 / 3 * math.pi
    assert unit * np.sum(p.a**dim) / p.side**dim == pytest.approx(0.35, rel=1e-12)
    assert np.all((p.x >= 0) & (p.x < p.side))
    assert np.all(np.abs(p.a / 1e-3 - 1) <= 0.3)
    again = random_packing(300, dim=dim, phi=0.35, spread=0.3, seed=7)
    assert np.array_equal(again.x, p.x) and np.array_equal(again.a, p.a)
    assert np.array_equal(p.box.length, np.full(dim, p.side)) and p.box.periodic.all()


def test_random_packing_refuses_bad_input():
    with pytest.raises(ValueError, match="dim"):
        random_packing(10, dim=4)
    with pytest.raises(ValueError, match="spread"):
        random_packing(10, spread=1.0)


def test_search_scaling_counts_and_figure():
    s = search_scaling((100, 300, 600), brute_max=300, repeats=1, seed=3)
    assert s.agree
    assert np.isfinite(s.brute[:2]).all() and math.isnan(s.brute[2])
    assert np.array_equal(s.brute_tests, s.n * (s.n - 1) / 2)
    rng = np.random.default_rng(3)              # the same packings, searched by cKDTree
    for n, k in zip(s.n.astype(int), s.pairs, strict=True):
        p = random_packing(n, dim=3, phi=0.5, seed=rng)
        tree = cKDTree(p.x)
        m = tree.sparse_distance_matrix(tree, 2 * p.a.max() + 1e-4, output_type="ndarray")
        i, j, d = m["i"], m["j"], m["v"]
        assert k == np.sum((i < j) & (d < p.a[i] + p.a[j] + 1e-4))
    assert np.all(s.cell_peak_bytes > 0)
    ax = scaling_figure(s).axes[0]
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    np.testing.assert_allclose(lines["brute force"].get_ydata(), s.brute[:2] / s.n[:2] * 1e6)
    np.testing.assert_allclose(lines["cell list"].get_ydata(), s.cell / s.n * 1e6)
    assert ax.get_xscale() == ax.get_yscale() == "log"


def test_skin_study_follows_the_half_skin_rule():
    skins = 1e-3 * np.array([0.021, 0.05, 0.13])
    st = skin_study(skins, n=300, n_steps=60, seed=2)
    assert st.v_max == pytest.approx(1.0, rel=1e-12)       # every particle at 1 m/s
    # equal speeds: the fastest particle decides, every interval of floor(s/2vdt) + 1 steps
    np.testing.assert_array_equal(st.rebuilds, st.predicted)
    assert np.all(np.diff(st.rebuilds) < 0)
    assert np.all(np.diff(st.candidates) > 0)
    # the touching pairs do not depend on the skin (a valid list holds every contact)
    np.testing.assert_allclose(st.contacts, st.contacts[0], rtol=0, atol=0)
    assert np.all(st.rebuild_time >= 0) and np.all(st.step_time > 0)
    left = skin_figure(st).axes[0]
    lines = {ln.get_label(): ln for ln in left.get_lines()}
    np.testing.assert_allclose(lines["rebuilds per step (measured)"].get_ydata(),
                               st.rebuilds / st.n_steps)
    np.testing.assert_allclose(lines["candidates per particle"].get_xdata(), skins / 1e-3)


def test_missed_contacts_only_with_the_wrong_rule():
    right = missed_contacts(None, skin=1e-4, n=400, n_steps=40, seed=1)
    wrong = missed_contacts(1e-4, skin=1e-4, n=400, n_steps=40, seed=1)
    assert right.total == 0 and right.first is None
    assert wrong.total > 0 and wrong.rebuilds < right.rebuilds
    step, i, j = wrong.first
    assert 1 <= step <= 40 and 0 <= i < j < 400


@pytest.mark.parametrize("skin", [lesson10.CP_SKIN, 0.0])
def test_hand_built_ties_agree_with_the_package(skin):
    """The grader's exact (rational) decision on the dyadic packing is the package's."""
    exact = {p for p, m in lesson10._exact_pairs(lesson10.CP_HAND_X, lesson10.CP_HAND_A,
                                                 skin).items() if m < 0}
    at_skin = {p for p, m in lesson10._exact_pairs(lesson10.CP_HAND_X, lesson10.CP_HAND_A,
                                                   skin).items() if m == 0}
    assert len(at_skin) == (3 if skin else 1)      # the ties the lesson's checks rely on
    for search in (brute_force_pairs, cell_list_pairs):
        p = search(lesson10.CP_HAND_X, lesson10.CP_HAND_A, skin)
        assert set(zip(p.i.tolist(), p.j.tolist(), strict=True)) == exact


def test_grader_cell_count_against_a_direct_count():
    """The grader's dictionary count of the cell list's tests against a brute count of the pairs
    of particles whose cells are at most one apart on every axis."""
    xs, radii, skin = lesson10.PT_CASES["disks"]
    x, a = xs[0], radii[0]
    h = 2 * a.max() + skin
    c = np.floor((x - x.min(axis=0)) / h).astype(int)
    i, j = np.triu_indices(len(x), k=1)
    near = np.all(np.abs(c[i] - c[j]) <= 1, axis=1)
    assert lesson10._cell_tests("disks", 0) == int(near.sum())
