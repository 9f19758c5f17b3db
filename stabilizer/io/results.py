"""Write result tables (CSV always, XLSX), atomically; make results JSON-ready."""

from __future__ import annotations

import math

from ..records import json_ready
from .atomic import atomic_write

__all__ = ["write_table", "json_ready", "spreadsheet_text", "FORMULA_LEADS"]

#: the first characters that make a spreadsheet program read a cell as a formula (OWASP, CSV injection)
FORMULA_LEADS = ("=", "+", "-", "@", "\t", "\r")


def spreadsheet_text(value):
    """A text cell for a CSV file: one that starts like a formula (:data:`FORMULA_LEADS`) gets a
    leading apostrophe, so no spreadsheet program runs it (OWASP's rule); other values unchanged."""
    if isinstance(value, str) and value.startswith(FORMULA_LEADS):
        return "'" + value
    return value


def write_table(frame, path, sheet: str = "results") -> str:
    """Write a pandas DataFrame to ``path`` (.csv or .xlsx) atomically; returns the path.

    Floats are written with full precision (round-trip exact) in CSV. No text becomes a formula:
    in XLSX every text cell is stored as a string, in CSV a text that starts like a formula is
    neutralised (:func:`spreadsheet_text`).
    """
    path = str(path)
    if path.lower().endswith(".xlsx"):
        atomic_write(path, lambda tmp: _write_xlsx(frame, tmp, sheet))
    else:
        safe = frame.copy()
        for column in safe.columns:
            if safe[column].map(lambda v: isinstance(v, str)).any():  # object or string dtype alike
                safe[column] = safe[column].map(spreadsheet_text)
        atomic_write(path, lambda tmp: safe.to_csv(tmp, index=False, lineterminator="\n"))
    return path


def _write_xlsx(frame, path, sheet: str) -> None:
    """The frame as one sheet, every text cell a string (``data_type = "s"``), never a formula."""
    import openpyxl

    book = openpyxl.Workbook()
    ws = book.active
    ws.title = sheet[:31]
    ws.append([str(c) for c in frame.columns])
    for row in frame.itertuples(index=False):
        ws.append([_cell(v) for v in row])
    for row in ws.iter_rows():
        for cell in row:
            if isinstance(cell.value, str):
                cell.data_type = "s"
    book.save(path)


def _cell(value):
    import pandas as pd

    if value is None or (not isinstance(value, (str, bytes)) and pd.isna(value)):
        return None  # NaN, None, pandas' NA and NaT: an empty cell
    value = json_ready(value)
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, str):  # characters XML 1.0 cannot hold (control codes) shown as escapes
        from openpyxl.cell.cell import ILLEGAL_CHARACTERS_RE

        value = ILLEGAL_CHARACTERS_RE.sub(lambda m: m.group(0).encode("unicode_escape").decode("ascii"), value)
    return value
