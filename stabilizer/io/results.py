"""Write result tables: CSV (always) and XLSX, atomically."""

from __future__ import annotations

from .atomic import atomic_write

__all__ = ["write_table"]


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
