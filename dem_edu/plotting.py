"""Shared figure helpers: one style, atomic saving, work-precision axes.

Figure *content* lives in ``dem_edu.figures.<topic>`` (one module per lesson topic), drawn from
data computed by the physics modules; this module only holds what every figure shares.
Nothing here needs a display: figures are made with ``matplotlib.figure.Figure`` directly, so
no pyplot state leaks between figures (lessons may still use pyplot to show them).
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

from matplotlib.figure import Figure

__all__ = ["new_figure", "save_figure", "work_precision_axes"]


def new_figure(nrows: int = 1, ncols: int = 1, *, width: float = 6.4, height: float = 4.2,
               **subplot_kw):
    """A fresh ``Figure`` and its axes (``squeeze`` as in pyplot.subplots), constrained layout."""
    fig = Figure(figsize=(width, height), layout="constrained")
    axes = fig.subplots(nrows, ncols, **subplot_kw)
    return fig, axes


def work_precision_axes(ax, *, cost_label: str = "cost", error_label: str = "error"):
    """Log-log axes for an error-vs-cost (work-precision) diagram: cost on x, error on y."""
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(cost_label)
    ax.set_ylabel(error_label)
    ax.grid(True, which="both", alpha=0.3)
    return ax


def save_figure(fig: Figure, path: str | os.PathLike, *, dpi: int = 110) -> Path:
    """Save ``fig`` to ``path`` atomically (temporary file in the same folder, then rename).

    A run interrupted half-way never leaves a truncated image behind.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}-", suffix=path.suffix, dir=path.parent)
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=dpi, format=path.suffix.lstrip(".") or "png")
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return path


def save_text(text: str, path: str | os.PathLike) -> Path:
    """Write ``text`` to ``path`` atomically (for tables the main job produces)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.stem}-", suffix=path.suffix, dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as fh:
            fh.write(text)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return path
