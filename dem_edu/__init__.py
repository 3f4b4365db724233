"""dem_edu: the Discrete Element Method, taught the way it is built.

The package reads in the order of the physics (DESIGN.md, principle 2):
``fd`` (stencils, truncation error, stability) -> ``integrate`` (time integrators) ->
``pendulum`` and ``heat`` (the seed's hand calculations) -> contact laws -> the particle engine.

``import dem_edu`` imports nothing else: the names below load on first use (PEP 562), so the
pytest plugin (:mod:`dem_edu.pytest_plugin`), which every pytest run of an environment with
dem_edu installed loads, costs no NumPy import where it is not used.
"""

from __future__ import annotations

import importlib

__all__ = ["Budget", "BudgetExceeded", "SimulationDiverged", "UnstableTimeStepError",
           "__version__"]
__version__ = "0.1.0"

_LAZY = {"Budget": "dem_edu.budget", "BudgetExceeded": "dem_edu.errors",
         "SimulationDiverged": "dem_edu.errors", "UnstableTimeStepError": "dem_edu.errors"}


def __getattr__(name: str):
    if name in _LAZY:
        value = getattr(importlib.import_module(_LAZY[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'dem_edu' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_LAZY))
