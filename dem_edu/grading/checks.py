"""The check API: what a per-lesson module ``dem_edu/grading/lessonNN.py`` declares.

An :class:`Exercise` names the inputs to call the student function with (:class:`Call`, plain
data), the :class:`Check` s that judge the returned values in the grading process, and the
package functions to hide while the student code runs. See :mod:`dem_edu.grading` for the
full guide and an example.

>>> ex = Exercise("00.double", calls={"two": Call(2.0)},
...               checks=[Check("doubles", 1, lambda r: r["two"] == 4.0,
...                             "f(2) must be 4: multiply by two")])
>>> [c.passed for c in ex.judge({"two": 4.0})], [c.message for c in ex.judge({"two": 5.0})]
([True], ['f(2) must be 4: multiply by two'])
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from dem_edu.fd import convergence
from dem_edu.grading.codec import CodecError, encode

__all__ = ["Call", "CallFailed", "Check", "CheckResult", "Exercise", "Results", "as_array",
           "as_float", "as_tuple", "observed_order"]

_EXERCISE_ID = re.compile(r"^[0-9]{2}\.[A-Za-z_][A-Za-z0-9_]*$")
_NAME = re.compile(r"^[A-Za-z0-9_.\-]+$")


class CallFailed(Exception):
    """The student function did not return a value for a call (it raised, hung, exited...)."""


@dataclass(frozen=True, init=False)
class Call:
    """Inputs for one call of the student function: ``Call(*args, **kwargs)``, plain data only
    (floats, ints, strings, booleans, None, NumPy arrays of numbers, tuples/lists of those)."""

    args: tuple
    kwargs: dict

    def __init__(self, *args: Any, **kwargs: Any):
        object.__setattr__(self, "args", tuple(args))
        object.__setattr__(self, "kwargs", dict(kwargs))
        try:
            encode(self.args)
            encode(self.kwargs)
        except CodecError as exc:
            raise ValueError(f"Call inputs must be plain data: {exc}") from None

    def __repr__(self) -> str:
        parts = [repr(a) for a in self.args] + [f"{k}={v!r}" for k, v in self.kwargs.items()]
        return f"Call({', '.join(parts)})"


class Results(Mapping):
    """What a check sees: ``r[name]`` is the value the call ``name`` returned (decoded: float,
    int, NumPy array, tuple, :class:`~dem_edu.grading.codec.FigureData`, ...), and
    ``r.calls[name]`` the :class:`Call` it was given. Reading a call that failed raises
    :class:`CallFailed`, which scores the check zero with the reason."""

    def __init__(self, values: Mapping[str, Any], errors: Mapping[str, str],
                 calls: Mapping[str, Call]):
        self._values, self._errors, self.calls = dict(values), dict(errors), dict(calls)

    def __getitem__(self, name: str):
        if name in self._errors:
            raise CallFailed(self._errors[name])
        if name not in self._values:
            if name in self.calls:
                raise CallFailed(f"call {name!r} returned nothing")
            raise KeyError(f"no call named {name!r} in this exercise (calls: {list(self.calls)})")
        return self._values[name]

    def __iter__(self):
        return iter(self.calls)

    def __len__(self) -> int:
        return len(self.calls)

    def error(self, name: str) -> str | None:
        """Why the call ``name`` failed, or None if it returned a value."""
        return self._errors.get(name)


@dataclass(frozen=True)
class CheckResult:
    """The outcome of one check: its ``id`` ("NN.exercise/check"), the ``points`` scored out of
    ``max_points``, whether it ``passed`` and the ``message`` (empty when passed)."""

    id: str
    points: float
    max_points: float
    passed: bool
    message: str


@dataclass(frozen=True)
class Check:
    """One judged property of an exercise, worth ``points``.

    ``test(r)`` receives the :class:`Results` and passes by returning ``True`` or ``None``; it
    fails by returning ``False`` (the ``message`` is shown), by returning a string (shown,
    followed by ``message``), or by raising ``AssertionError`` (pytest style: its text is shown,
    followed by ``message``). A call that failed, or any other exception while judging (the
    student returned the wrong type, say), also scores zero, with the reason.
    """

    name: str
    points: float
    test: Callable[[Results], Any]
    message: str = ""

    def __post_init__(self):
        if not isinstance(self.name, str) or not _NAME.match(self.name):
            raise ValueError(f"Check name = {self.name!r} is not allowed: use letters, digits, "
                             f"'_', '-' and '.'")
        if isinstance(self.points, bool) or not isinstance(self.points, (int, float)) or \
                not math.isfinite(self.points) or self.points <= 0:
            raise ValueError(f"Check {self.name!r}: points = {self.points!r} is not allowed: "
                             f"it must be a finite number > 0")
        if not callable(self.test):
            raise ValueError(f"Check {self.name!r}: test must be a callable taking the Results")

    def _fail_text(self, detail: str) -> str:
        detail = detail.strip()
        if detail and self.message:
            return f"{detail}: {self.message}"
        return detail or self.message or f"check {self.name!r} failed"

    def judge(self, results: Results, exercise_id: str) -> CheckResult:
        """Run the test on ``results`` (in the grading process) and score it."""
        cid = f"{exercise_id}/{self.name}"
        try:
            with np.errstate(all="ignore"):
                verdict = self.test(results)
        except CallFailed as exc:
            return CheckResult(cid, 0, self.points, False, str(exc))
        except AssertionError as exc:
            # (pytest's assertion rewriting appends "\nassert ..." in test modules: drop it)
            text = str(exc).split("\nassert ", 1)[0]
            return CheckResult(cid, 0, self.points, False, self._fail_text(text))
        except Exception as exc:  # noqa: BLE001 - a wrong type from the student, judged zero
            return CheckResult(cid, 0, self.points, False, self._fail_text(
                f"the returned value could not be judged ({type(exc).__name__}: {exc})"))
        if verdict is None or verdict is True or (isinstance(verdict, np.bool_) and verdict):
            return CheckResult(cid, self.points, self.points, True, "")
        if isinstance(verdict, str):
            return CheckResult(cid, 0, self.points, False, self._fail_text(verdict))
        return CheckResult(cid, 0, self.points, False, self._fail_text(""))


@dataclass(frozen=True)
class Exercise:
    """The grading of one exercise ``id`` ("NN.short_name", as in the cell metadata).

    ``calls``: name -> :class:`Call`, the inputs the student function is called with (in the
    isolated child, in this order); ``checks``: the :class:`Check` s, judged in the grading
    process; ``hidden``: dotted names of package functions unavailable while the student code
    runs (e.g. ``"dem_edu.heat.ftcs_step"``), so calling them scores zero; ``timeout``: the time
    limit [s] for running the cell and for each call.
    """

    id: str
    calls: Mapping[str, Call]
    checks: Sequence[Check]
    hidden: Sequence[str] = ()
    timeout: float = 10.0

    def __post_init__(self):
        if not isinstance(self.id, str) or not _EXERCISE_ID.match(self.id):
            raise ValueError(f"Exercise id = {self.id!r} is not allowed: it must read "
                             f"'NN.short_name' as in the cell metadata")
        if not isinstance(self.calls, Mapping) or not self.calls or not all(
                isinstance(k, str) and isinstance(v, Call) for k, v in self.calls.items()):
            raise ValueError(f"Exercise {self.id}: calls must be a non-empty dict "
                             f"name -> Call(...)")
        checks = tuple(self.checks)
        if not checks or not all(isinstance(c, Check) for c in checks):
            raise ValueError(f"Exercise {self.id}: checks must be a non-empty list of Check")
        names = [c.name for c in checks]
        if len(set(names)) != len(names):
            raise ValueError(f"Exercise {self.id}: two checks share a name: {names}")
        if isinstance(self.hidden, str) or not all(
                isinstance(h, str) and "." in h for h in self.hidden):
            raise ValueError(f"Exercise {self.id}: hidden must be a list of dotted names such "
                             f"as 'dem_edu.heat.ftcs_step'")
        if not isinstance(self.timeout, (int, float)) or not self.timeout > 0:
            raise ValueError(f"Exercise {self.id}: timeout = {self.timeout!r} must be > 0 [s]")
        object.__setattr__(self, "calls", dict(self.calls))
        object.__setattr__(self, "checks", checks)
        object.__setattr__(self, "hidden", tuple(self.hidden))

    @property
    def lesson(self) -> str:
        return self.id.split(".", 1)[0]

    @property
    def max_points(self) -> float:
        return sum(c.points for c in self.checks)

    def check_ids(self) -> list[str]:
        return [f"{self.id}/{c.name}" for c in self.checks]

    def judge(self, values: Mapping[str, Any], errors: Mapping[str, str] | None = None
              ) -> list[CheckResult]:
        """Score every check on the returned ``values`` (and the ``errors`` of failed calls)."""
        results = Results(values, errors or {}, self.calls)
        return [check.judge(results, self.id) for check in self.checks]

    def fail_all(self, reason: str) -> list[CheckResult]:
        """Every check scored zero for one ``reason`` (no cell, a syntax error, ...)."""
        return [CheckResult(cid, 0, c.points, False, reason)
                for cid, c in zip(self.check_ids(), self.checks, strict=True)]


# -- helpers for check writers: turn a returned value into what the check needs ---------------

def _kind(value) -> str:
    if isinstance(value, np.ndarray):
        return f"an array of shape {value.shape}"
    return "None" if value is None else f"a {type(value).__name__}"


def as_float(value, what: str = "the returned value") -> float:
    """``value`` as a finite float, else ``AssertionError`` saying what came back."""
    if isinstance(value, np.ndarray) and value.size == 1 and value.dtype.kind in "iuf":
        value = value.item()
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise AssertionError(f"{what} is {_kind(value)}, expected a float")
    if not math.isfinite(value):
        raise AssertionError(f"{what} is {value}: expected a finite number")
    return float(value)


def as_array(value, shape: tuple | None = None, what: str = "the returned value"
             ) -> np.ndarray:
    """``value`` as a finite float array (of ``shape`` if given; ``None`` in ``shape`` matches
    any length), else ``AssertionError`` saying what came back."""
    if isinstance(value, (list, tuple)) and not isinstance(value, str):
        try:
            value = np.asarray(value, dtype=float)
        except (TypeError, ValueError):
            raise AssertionError(f"{what} is a {type(value).__name__} that is not an array of "
                                 f"numbers") from None
    if not isinstance(value, np.ndarray) or value.dtype.kind not in "biuf":
        raise AssertionError(f"{what} is {_kind(value)}, expected a NumPy array of numbers")
    value = value.astype(float)
    if shape is not None:
        ok = value.ndim == len(shape) and all(s is None or s == n
                                              for s, n in zip(shape, value.shape, strict=False))
        if not ok:
            want = "(" + ", ".join("n" if s is None else str(s) for s in shape) + \
                ("," if len(shape) == 1 else "") + ")"
            raise AssertionError(f"{what} has shape {value.shape}, expected {want}")
    if not np.all(np.isfinite(value)):
        raise AssertionError(f"{what} holds NaN or inf ({int(np.sum(~np.isfinite(value)))} "
                             f"of {value.size} values)")
    return value


def as_tuple(value, n: int, what: str = "the returned value") -> tuple:
    """``value`` as a tuple (or list) of length ``n``, else ``AssertionError``."""
    if not isinstance(value, (tuple, list)):
        raise AssertionError(f"{what} is {_kind(value)}, expected a tuple of {n} values")
    if len(value) != n:
        raise AssertionError(f"{what} is a tuple of {len(value)} values, expected {n}")
    return tuple(value)


def observed_order(h: Sequence[float], error: Sequence[float]) -> float:
    """Observed order p of ``error ≈ C h^p``: the least-squares slope of log|error| on log h
    (:func:`dem_edu.fd.convergence.observed_order`); a zero, NaN or infinite error, which has
    no order, fails the check with that message.

    >>> round(observed_order([0.1, 0.05, 0.025], [0.01, 0.0025, 0.000625]), 6)
    2.0
    """
    e = np.asarray(error, dtype=float)
    if np.any(e == 0) or not np.all(np.isfinite(e)):
        raise AssertionError("an error is zero, NaN or inf: no order can be measured")
    return convergence.observed_order(h, e).order
