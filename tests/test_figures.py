"""Every product of the main job is made (fast setting) into a valid, non-blank file."""

from __future__ import annotations

import numpy as np
import pytest
from matplotlib.image import imread

from dem_edu.figures import all_products, generate

PRODUCTS = all_products()


def test_products_exist():
    assert PRODUCTS, "no figure products registered"


@pytest.mark.parametrize("name", [p.name for p in PRODUCTS])
def test_product_is_valid_and_not_blank(name, tmp_path):
    [(product, path)] = list(generate(tmp_path, fast=True, only=[name]))
    assert path.exists() and path.stat().st_size > 0
    if path.suffix == ".png":
        img = imread(path)
        assert img.ndim == 3 and img.shape[0] > 100 and img.shape[1] > 100
        # not blank: a real figure has many distinct pixel values
        assert np.unique(img.reshape(-1, img.shape[-1]), axis=0).shape[0] > 20
    else:
        text = path.read_text()
        assert len(text.splitlines()) >= 2
    assert not list(tmp_path.glob(".*")), "a temporary file was left behind"


def test_unknown_product_is_refused(tmp_path):
    with pytest.raises(ValueError, match="only"):
        list(generate(tmp_path, only=["no_such_figure.png"]))
