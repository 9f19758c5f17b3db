"""Read a wave scatter diagram: an Hs × Tp table of probabilities (or counts), CSV.

Layout: the first header cell names the axes (free text, e.g. ``Hs [m] \\ Tp [s]``); the
other header cells are the peak periods Tp [s]; each row starts with a significant wave
height Hs [m] followed by that row's probabilities or occurrence counts. Empty cells are
zero. The table is normalised to a total probability of one.
"""

from __future__ import annotations

import csv
import io
from pathlib import Path

import numpy as np

from ..errors import InputError, Problem
from .vessels import _parse_number, _read_text

__all__ = ["read_scatter"]


def read_scatter(path):
    """(hs (n,), tp (m,), probabilities (n, m)) from a scatter-diagram CSV.

    Raises
    ------
    InputError
        With every problem, each naming the file, row, column and value.
    """
    path = Path(path)
    file = str(path)
    rows = [(i + 1, r) for i, r in enumerate(csv.reader(io.StringIO(_read_text(path)))) if any(c.strip() for c in r)]
    if len(rows) < 2:
        raise InputError([Problem("a scatter diagram needs a header of Tp values and at least one row of Hs",
                                  file=file)])
    problems = []
    header_row, header = rows[0]
    tp = []
    for j, cell in enumerate(header[1:], start=2):
        value = _parse_number(cell.strip())
        if isinstance(value, str) or not value > 0:
            problems.append(Problem(value if isinstance(value, str) else "a peak period Tp must be > 0 s",
                                    file=file, row=header_row, column=f"column {j}", value=cell.strip()))
        tp.append(value if not isinstance(value, str) else np.nan)
    hs, table = [], []
    for number, row in rows[1:]:
        value = _parse_number(row[0].strip())
        if isinstance(value, str) or not value > 0:
            problems.append(Problem(value if isinstance(value, str) else "a wave height Hs must be > 0 m",
                                    file=file, row=number, column="column 1", value=row[0].strip()))
        hs.append(value if not isinstance(value, str) else np.nan)
        cells = list(row[1:]) + [""] * (len(tp) - len(row) + 1)
        if len(row) - 1 > len(tp):
            problems.append(Problem(f"the row has {len(row) - 1} probabilities but the header has {len(tp)} periods",
                                    file=file, row=number))
        probs = []
        for j, cell in enumerate(cells[: len(tp)], start=2):
            text = cell.strip()
            p = 0.0 if not text else _parse_number(text)
            if isinstance(p, str) or p < 0:
                problems.append(Problem(p if isinstance(p, str) else "a probability or count must be ≥ 0",
                                        file=file, row=number, column=f"column {j}", value=text))
                p = np.nan
            probs.append(p)
        table.append(probs)
    P = np.array(table, dtype=float)
    if not problems and not P.sum() > 0:
        problems.append(Problem("the scatter diagram's probabilities are all zero", file=file))
    if problems:
        raise InputError(problems)
    return np.array(hs), np.array(tp), P / P.sum()
