"""Wall time of a computation, as the work-precision data and benchmarks measure it.

Machines are shared and noisy, so a time is the **median** of ``repeats`` runs (DESIGN.md
principle 6); nothing in the tests asserts on it.

>>> result, seconds = median_time(lambda: sum(range(10)), repeats=3)
>>> result, seconds >= 0
(45, True)
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import TypeVar

import numpy as np

from dem_edu.errors import require_int

__all__ = ["median_time"]

T = TypeVar("T")


def median_time(run: Callable[[], T], repeats: int = 3) -> tuple[T, float]:
    """Call ``run()`` ``repeats`` times; return its last result and the median wall time [s]."""
    repeats = require_int("repeats", repeats, minimum=1)
    seconds = []
    for _ in range(repeats):
        start = time.perf_counter()
        result = run()
        seconds.append(time.perf_counter() - start)
    return result, float(np.median(seconds))
