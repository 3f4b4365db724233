"""Plain data across the process boundary: JSON only, never pickle.

A value a student function returns is encoded in the child by :func:`encode` into JSON-able
data (``float``, ``int``, ``bool``, ``str``, ``None``, tuples, lists, dicts with string keys,
NumPy arrays of numbers, and a matplotlib ``Figure`` reduced to its line data) and decoded in the
parent by :func:`decode` into the same Python/NumPy values, a figure becoming a
:class:`FigureData`. Inputs travel the other way with the same codec. Anything else (a callable,
an object array, a module, ...) is refused with :class:`CodecError`, whose message says what was
returned and what is allowed. Decoding trusts nothing: every node is validated.

>>> import numpy as np
>>> decode(encode((1.5, np.array([[1, 2], [3, 4]]), "ok")))
(1.5, array([[1, 2],
       [3, 4]]), 'ok')
>>> decode(encode(float("nan")))
nan
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass
from typing import Any

import numpy as np

__all__ = ["AxesData", "CodecError", "FigureData", "LineData", "MAX_ELEMENTS", "decode",
           "encode", "figure_data"]

MAX_ELEMENTS = 2_000_000   # numbers in one value (arrays and lines together)
MAX_DEPTH = 20             # nesting of tuples/lists/dicts
_KINDS = "biufc"           # bool, int, unsigned, float, complex


class CodecError(ValueError):
    """A value that cannot cross the process boundary as plain data."""


@dataclass(frozen=True)
class LineData:
    """One plotted line: its legend ``label`` and its data ``x``, ``y`` (shape ``(n,)``)."""

    label: str
    x: np.ndarray
    y: np.ndarray


@dataclass(frozen=True)
class ScatterData:
    """One scatter collection: its ``label`` and ``offsets`` (shape ``(n, 2)``: x, y)."""

    label: str
    offsets: np.ndarray


@dataclass(frozen=True)
class AxesData:
    """One axes of a plotted exercise, as plain data read back from the matplotlib ``Axes``."""

    xlabel: str
    ylabel: str
    title: str
    xscale: str
    yscale: str
    lines: tuple[LineData, ...]
    scatters: tuple[ScatterData, ...] = ()
    legend: tuple[str, ...] = ()

    @property
    def labels(self) -> tuple[str, ...]:
        """Labels of the lines, in drawing order."""
        return tuple(line.label for line in self.lines)

    def line(self, label: str) -> LineData:
        """The line whose label is ``label`` (case-insensitive, surrounding blanks ignored).

        Raises ``AssertionError`` with a message listing the labels present, so a check that
        looks for a missing line fails with a useful message.
        """
        want = label.strip().lower()
        for line in self.lines:
            if line.label.strip().lower() == want:
                return line
        raise AssertionError(f"no line labelled {label!r} on the axes "
                             f"(line labels: {list(self.labels) or 'none'})")


@dataclass(frozen=True)
class FigureData:
    """A matplotlib ``Figure`` reduced to its data: ``axes`` in creation order, ``suptitle``."""

    axes: tuple[AxesData, ...]
    suptitle: str = ""

    @property
    def lines(self) -> tuple[LineData, ...]:
        """Every line of every axes."""
        return tuple(line for ax in self.axes for line in ax.lines)

    def line(self, label: str) -> LineData:
        """The line labelled ``label`` on any axes (see :meth:`AxesData.line`)."""
        for ax in self.axes:
            try:
                return ax.line(label)
            except AssertionError:
                pass
        labels = [line.label for line in self.lines]
        raise AssertionError(f"no line labelled {label!r} in the figure "
                             f"(line labels: {labels or 'none'})")


# -- figure reduction (runs in the child, where the figure lives) ------------------------------

def _is_figure(value) -> bool:
    module = sys.modules.get("matplotlib.figure")
    return module is not None and isinstance(value, module.Figure)


def _is_axes(value) -> bool:
    module = sys.modules.get("matplotlib.axes")
    return module is not None and isinstance(value, module.Axes)


def figure_data(fig) -> FigureData:
    """Reduce a matplotlib ``Figure`` to :class:`FigureData` (labels, scales and line data)."""
    axes = []
    for ax in fig.get_axes():
        lines = tuple(LineData(str(line.get_label()),
                               np.asarray(line.get_xdata(), dtype=float).ravel(),
                               np.asarray(line.get_ydata(), dtype=float).ravel())
                      for line in ax.get_lines())
        scatters = []
        for coll in ax.collections:
            offsets = np.asarray(coll.get_offsets(), dtype=float)
            if offsets.ndim == 2 and offsets.shape[1] == 2 and offsets.shape[0] > 0:
                scatters.append(ScatterData(str(coll.get_label()), offsets))
        legend = ax.get_legend()
        legend_texts = tuple(t.get_text() for t in legend.get_texts()) if legend else ()
        axes.append(AxesData(ax.get_xlabel(), ax.get_ylabel(), ax.get_title(), ax.get_xscale(),
                             ax.get_yscale(), lines, tuple(scatters), legend_texts))
    sup = getattr(fig, "_suptitle", None)
    return FigureData(tuple(axes), sup.get_text() if sup is not None else "")


# -- encode ------------------------------------------------------------------------------------

def _number(x: float):
    x = float(x)
    return x if math.isfinite(x) else {"__float__": repr(x)}


def _array(a: np.ndarray, budget: list[int]) -> dict:
    if a.dtype.kind not in _KINDS:
        raise CodecError(f"an array of dtype {a.dtype} (expected numbers: bool, int, float or "
                         f"complex)")
    budget[0] -= a.size
    if budget[0] < 0:
        raise CodecError(f"too much data (more than {MAX_ELEMENTS} numbers)")
    if a.dtype.kind == "c":
        data = {"real": [_number(v) for v in a.real.ravel().tolist()],
                "imag": [_number(v) for v in a.imag.ravel().tolist()]}
    elif a.dtype.kind == "f":
        data = [_number(v) for v in a.ravel().tolist()]
    else:
        data = a.ravel().tolist()
    return {"__ndarray__": a.dtype.str, "shape": list(a.shape), "data": data}


def _encode(value, depth: int, budget: list[int]):
    if depth > MAX_DEPTH:
        raise CodecError(f"nesting deeper than {MAX_DEPTH} levels")
    if value is None or isinstance(value, (bool, str)):
        return value
    if isinstance(value, np.bool_):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return {"__int__": str(int(value))}
    if isinstance(value, (float, np.floating)):
        return _number(value)
    if isinstance(value, (complex, np.complexfloating)):
        return {"__complex__": [_number(value.real), _number(value.imag)]}
    if isinstance(value, np.ndarray):
        return _array(value, budget)
    if isinstance(value, tuple):
        return {"__tuple__": [_encode(v, depth + 1, budget) for v in value]}
    if isinstance(value, list):
        return {"__list__": [_encode(v, depth + 1, budget) for v in value]}
    if isinstance(value, dict):
        if not all(isinstance(k, str) for k in value):
            raise CodecError("a dict with non-string keys")
        return {"__dict__": {k: _encode(v, depth + 1, budget) for k, v in value.items()}}
    if _is_figure(value):
        fig = figure_data(value)
        return {"__figure__": {
            "suptitle": fig.suptitle,
            "axes": [{"xlabel": ax.xlabel, "ylabel": ax.ylabel, "title": ax.title,
                      "xscale": ax.xscale, "yscale": ax.yscale, "legend": list(ax.legend),
                      "lines": [{"label": ln.label, "x": _array(ln.x, budget),
                                 "y": _array(ln.y, budget)} for ln in ax.lines],
                      "scatters": [{"label": sc.label, "offsets": _array(sc.offsets, budget)}
                                   for sc in ax.scatters]}
                     for ax in fig.axes]}}
    kind = type(value)
    name = f"{kind.__module__}.{kind.__qualname__}" if kind.__module__ != "builtins" \
        else kind.__qualname__
    hint = " (return the Figure, e.g. ax.figure)" if _is_axes(value) else ""
    raise CodecError(f"an object of type {name}{hint}; expected a float, an int, a NumPy array, "
                     f"a tuple of those, or a matplotlib Figure")


def encode(value: Any):
    """Encode ``value`` as JSON-able data; raise :class:`CodecError` for anything else."""
    return _encode(value, 0, [MAX_ELEMENTS])


# -- decode ------------------------------------------------------------------------------------

def _float(x) -> float:
    if isinstance(x, dict) and set(x) == {"__float__"}:
        text = x["__float__"]
        if text not in ("nan", "inf", "-inf"):
            raise CodecError(f"bad float {text!r}")
        return float(text)
    if isinstance(x, (int, float)) and not isinstance(x, bool):
        return float(x)
    raise CodecError(f"bad number {type(x).__name__}")


def _str(x) -> str:
    if not isinstance(x, str):
        raise CodecError("expected a string")
    return x


def _decode_array(node, budget: list[int]) -> np.ndarray:
    dtype = np.dtype(_str(node.get("__ndarray__")))
    shape = node.get("shape")
    if dtype.kind not in _KINDS or not isinstance(shape, list) or \
            not all(isinstance(n, int) and not isinstance(n, bool) and n >= 0 for n in shape):
        raise CodecError("bad array header")
    size = math.prod(shape)
    budget[0] -= size
    if budget[0] < 0:
        raise CodecError(f"too much data (more than {MAX_ELEMENTS} numbers)")
    data = node.get("data")
    if dtype.kind == "c":
        if not isinstance(data, dict) or not isinstance(data.get("real"), list) \
                or not isinstance(data.get("imag"), list):
            raise CodecError("bad complex array")
        flat = np.array([_float(v) for v in data["real"]]) \
            + 1j * np.array([_float(v) for v in data["imag"]])
    elif dtype.kind == "f":
        if not isinstance(data, list):
            raise CodecError("bad array data")
        flat = np.array([_float(v) for v in data], dtype=float)
    else:
        if not isinstance(data, list) or not all(
                isinstance(v, (int, bool)) for v in data):
            raise CodecError("bad array data")
        flat = np.array(data, dtype=np.int64 if dtype.kind != "b" else bool)
    if flat.size != size:
        raise CodecError("array data does not match its shape")
    return flat.astype(dtype, copy=False).reshape(shape)


def _decode(node, depth: int, budget: list[int]):
    if depth > MAX_DEPTH + 2:
        raise CodecError("nesting too deep")
    if node is None or isinstance(node, (bool, str, float)):
        return node
    if isinstance(node, int):
        return float(node)
    if isinstance(node, list):
        raise CodecError("untagged list")
    if not isinstance(node, dict) or len(node) == 0:
        raise CodecError(f"unexpected {type(node).__name__}")
    if "__ndarray__" in node:
        return _decode_array(node, budget)
    if len(node) != 1:
        raise CodecError("unexpected mapping")
    (tag, body), = node.items()
    if tag == "__float__":
        return _float(node)
    if tag == "__int__":
        text = _str(body)
        if len(text) > 400:
            raise CodecError("integer too long")
        return int(text)
    if tag == "__complex__":
        if not isinstance(body, list) or len(body) != 2:
            raise CodecError("bad complex")
        return complex(_float(body[0]), _float(body[1]))
    if tag in ("__tuple__", "__list__"):
        if not isinstance(body, list):
            raise CodecError("bad sequence")
        items = [_decode(v, depth + 1, budget) for v in body]
        return tuple(items) if tag == "__tuple__" else items
    if tag == "__dict__":
        if not isinstance(body, dict):
            raise CodecError("bad dict")
        return {_str(k): _decode(v, depth + 1, budget) for k, v in body.items()}
    if tag == "__figure__":
        return _decode_figure(body, budget)
    raise CodecError(f"unknown tag {tag!r}")


def _decode_figure(body, budget: list[int]) -> FigureData:
    if not isinstance(body, dict) or not isinstance(body.get("axes"), list):
        raise CodecError("bad figure")
    axes = []
    for ax in body["axes"]:
        if not isinstance(ax, dict):
            raise CodecError("bad axes")
        lines = tuple(LineData(_str(ln["label"]),
                               _decode_array(ln["x"], budget).astype(float).ravel(),
                               _decode_array(ln["y"], budget).astype(float).ravel())
                      for ln in ax.get("lines", []))
        scatters = tuple(ScatterData(_str(sc["label"]),
                                     _decode_array(sc["offsets"], budget).astype(float))
                         for sc in ax.get("scatters", []))
        axes.append(AxesData(_str(ax["xlabel"]), _str(ax["ylabel"]), _str(ax["title"]),
                             _str(ax["xscale"]), _str(ax["yscale"]), lines, scatters,
                             tuple(_str(t) for t in ax.get("legend", []))))
    return FigureData(tuple(axes), _str(body.get("suptitle", "")))


def decode(node) -> Any:
    """Decode data made by :func:`encode`; raise :class:`CodecError` on anything malformed."""
    try:
        return _decode(node, 0, [MAX_ELEMENTS])
    except CodecError:
        raise
    except (KeyError, TypeError, ValueError, AttributeError, RecursionError) as exc:
        raise CodecError(f"malformed data ({type(exc).__name__})") from None
