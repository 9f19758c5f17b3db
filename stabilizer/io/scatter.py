"""Read a wave scatter diagram: an Hs × Tp table of probabilities (or counts).

CSV or a workbook sheet (see :mod:`stabilizer.io.tables`). Layout: the first header cell
names the axes (free text, e.g. ``Hs [m] \\ Tp [s]``); the other header cells are the peak
periods Tp [s]; each row starts with a significant wave height Hs [m] followed by that row's
probabilities or occurrence counts. Empty cells are zero. The table is normalised to a total
probability of one.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..errors import InputError, Problem
from .tables import _present, parse_number, read_table

#: the most sea states (cells with a probability) of a scatter diagram
MAX_SEA_STATES = 400

__all__ = ["read_scatter"]


def read_scatter(path, sheet: str | None = None):
    """(hs (n,), tp (m,), probabilities (n, m)) from a scatter-diagram file.

    Raises
    ------
    InputError
        With every problem, each naming the file, row, column and value.
    """
    table = read_table(Path(path), sheet)
    if table.kind == "records":
        raise InputError([Problem("a scatter diagram is a table (CSV or a workbook sheet), not JSON/YAML records",
                                  file=table.file)])
    if not table.rows:
        raise InputError([Problem("a scatter diagram needs a header of Tp values and at least one row of Hs",
                                  **table.where())])
    problems = []
    dc = table.decimal_comma

    def number(cell, row, col, test, message):
        value = parse_number(cell, dc)
        if isinstance(value, str) or not test(value):
            shown = cell if isinstance(cell, str) else repr(cell)
            problems.append(Problem(value if isinstance(value, str) else message, value=shown,
                                    **table.where(row, col, f"column {col + 1}")))
            return np.nan
        return value

    header = list(table.header)
    while header and not _present(header[-1]):
        header.pop()
    from ..waves.spectra import HS_RANGE, TP_RANGE

    tp = [number(c, table.header_row, j, lambda v: TP_RANGE[0] <= v <= TP_RANGE[1],
                 f"a peak period Tp from {TP_RANGE[0]:g} to {TP_RANGE[1]:g} s") for j, c in enumerate(header[1:], start=1)]
    hs, rows = [], []
    for row_number, row in table.rows:
        hs.append(number(row[0] if row else "", row_number, 0, lambda v: HS_RANGE[0] < v <= HS_RANGE[1],
                         f"a wave height Hs above 0 and at most {HS_RANGE[1]:g} m"))
        cells = list(row[1:])
        extra = [c for c in cells[len(tp):] if _present(c)]
        if extra:
            problems.append(Problem(f"the row has {len(tp) + len(extra)} probabilities but the header has "
                                    f"{len(tp)} periods", **table.where(row_number)))
        cells = (cells + [None] * len(tp))[: len(tp)]
        rows.append([0.0 if not _present(c) else number(c, row_number, j, lambda v: 0 <= v <= 1e12,
                                                       "a probability or count from 0 to 10¹²")
                     for j, c in enumerate(cells, start=1)])
    P = np.array(rows, dtype=float).reshape(len(hs), len(tp))
    if not problems and not P.sum() > 0:
        problems.append(Problem("the scatter diagram's probabilities are all zero", **table.where()))
    if not problems and np.count_nonzero(P) > MAX_SEA_STATES:
        problems.append(Problem(f"the scatter diagram has {np.count_nonzero(P)} sea states with a probability; at most "
                                f"{MAX_SEA_STATES} are assessed (each is a tuning and a statistics run): merge classes",
                                **table.where()))
    if problems:
        raise InputError(problems)
    return np.array(hs), np.array(tp), P / P.sum()
