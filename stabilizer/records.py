"""Results as plain data: the one converter every writer uses (JSON, the CSV/XLSX tables, the report).

A result says what it holds with ``to_dict()`` (its contract: key names and the fields it leaves out),
or, as a frozen dataclass, by its fields. :func:`plain` turns any result, or a structure of them, into
dicts, lists and Python scalars: numpy arrays become lists, numpy scalars Python numbers, tuples
lists. :func:`json_ready` is that with every non-finite number as null, for strict JSON (an unbounded
or undefined value is never written as a number that looks like one).

Standard library only (numpy is recognised by duck typing); no module of the package is imported.
"""

from __future__ import annotations

import dataclasses
import math
import os

__all__ = ["plain", "json_ready", "finite_or_none", "fields_dict"]


def fields_dict(obj) -> dict:
    """A dataclass's fields as a dict, in declaration order, values unconverted (the default ``to_dict``
    of a result whose fields are its contract)."""
    return {f.name: getattr(obj, f.name) for f in dataclasses.fields(obj)}


def plain(obj, *, finite: bool = False):
    """``obj`` as plain data (see the module docstring); with ``finite``, non-finite floats become None."""
    if isinstance(obj, dict):
        return {k: plain(v, finite=finite) for k, v in obj.items()}
    if isinstance(obj, (list, tuple, set, frozenset)):
        return [plain(v, finite=finite) for v in obj]
    if isinstance(obj, float):  # numpy's float64 too, as a Python float
        return None if finite and not math.isfinite(obj) else float(obj)
    if obj is None or isinstance(obj, (str, bool, int)):
        return obj
    if isinstance(obj, os.PathLike):
        return os.fspath(obj)
    to_dict = getattr(obj, "to_dict", None)
    if callable(to_dict) and not isinstance(obj, type):
        return plain(to_dict(), finite=finite)
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return plain(fields_dict(obj), finite=finite)
    if hasattr(obj, "tolist") and hasattr(obj, "dtype"):  # a numpy array or scalar
        return plain(obj.tolist(), finite=finite)
    if hasattr(obj, "item") and not isinstance(obj, (str, bytes)):  # other array-likes' scalars
        return plain(obj.item(), finite=finite)
    return obj


def json_ready(obj):
    """``obj`` for strict JSON: plain data with non-finite numbers as null."""
    return plain(obj, finite=True)


def finite_or_none(value):
    """A number as a float, or None where it is not finite (one value of a JSON table)."""
    value = float(value)
    return value if math.isfinite(value) else None
