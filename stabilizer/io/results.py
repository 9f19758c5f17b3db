"""Write result tables (CSV always, XLSX), atomically; make results JSON-ready."""

from __future__ import annotations

import math

from .atomic import atomic_write

__all__ = ["write_table", "json_ready"]


def json_ready(obj):
    """``obj`` for strict JSON: non-finite floats become null, tuples lists, numpy scalars Python ones."""
    if isinstance(obj, dict):
        return {k: json_ready(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [json_ready(v) for v in obj]
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if hasattr(obj, "item") and not isinstance(obj, (str, bytes)):  # numpy scalars
        return json_ready(obj.item())
    return obj


def write_table(frame, path, sheet: str = "results") -> str:
    """Write a pandas DataFrame to ``path`` (.csv or .xlsx) atomically; returns the path.

    Floats are written with full precision (round-trip exact) in CSV.
    """
    path = str(path)
    if path.lower().endswith(".xlsx"):
        atomic_write(path, lambda tmp: frame.to_excel(tmp, index=False, sheet_name=sheet, engine="openpyxl"))
    else:
        atomic_write(path, lambda tmp: frame.to_csv(tmp, index=False, lineterminator="\n"))
    return path
