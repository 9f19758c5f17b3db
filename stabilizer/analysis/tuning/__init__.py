"""Tuning of the absorber's design variables by CasADi + IPOPT, certified over the continuous band.

Attributes load lazily, so that reading an objective's properties does not import scipy.
"""

from __future__ import annotations

import importlib

_LAZY = {"tune": "optimise", "TuningResult": "optimise", "Bounds": "optimise", "default_bounds": "optimise",
         "Condition": "nlp", "Objective": "objectives", "OBJECTIVES": "objectives", "get_objective": "objectives"}

__all__ = list(_LAZY)


def __getattr__(name: str):
    if name in _LAZY:
        value = getattr(importlib.import_module(f"{__name__}.{_LAZY[name]}"), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def __dir__():
    return sorted(__all__)
