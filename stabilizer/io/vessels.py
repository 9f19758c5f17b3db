"""Read vessel spreadsheets (CSV) into validated :class:`~stabilizer.vessel.Vessel` objects.

Headers are ``name [unit]``; units go through pint and each column's dimension is
checked. Every problem in the file is collected and reported at once, each naming
the file, the row as a spreadsheet numbers it (header = row 1), the column as
written, the value, and what would be valid.
"""

from __future__ import annotations

import csv
import io
import os
import re
from pathlib import Path

from ..errors import InputError, Problem
from ..units import UnitProblem, to_si
from ..vessel import FIELDS, Vessel

__all__ = ["read_vessels", "parse_header", "template_header"]

_HEADER = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*(?:\[(.*)\])?\s*$")
_NUMBER = re.compile(r"^[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?$")
_EXCEL_ERRORS = {"#DIV/0!", "#N/A", "#NAME?", "#NULL!", "#NUM!", "#REF!", "#VALUE!", "#GETTING_DATA"}

#: default unit written in the template, per kind
_TEMPLATE_UNITS = {"mass": "t", "length": "m", "inertia": "t*m^2", "time": "s", "moment": "kN*m",
                   "dimensionless": "-"}


def template_header() -> list[str]:
    """The documented template's column headers, with their default units."""
    out = []
    for name, (kind, _, _) in FIELDS.items():
        out.append(name if kind == "text" else f"{name} [{_TEMPLATE_UNITS[kind]}]")
    return out


def parse_header(text: str):
    """Split ``'KG [m]'`` into ``('KG', 'm')``; ``('name', None)`` without brackets.

    Returns ``None`` if the header is not of that form.
    """
    match = _HEADER.match(text)
    if not match:
        return None
    return match.group(1), match.group(2)


def _read_text(path: Path) -> str:
    if not path.exists():
        raise InputError([Problem("file not found", file=str(path))])
    if path.is_dir():
        raise InputError([Problem("is a directory, not a vessel file", file=str(path))])
    if path.suffix.lower() not in (".csv", ".txt"):
        raise InputError([Problem(f"unsupported file type {path.suffix!r}: vessel files are CSV (.csv)",
                                  file=str(path))])
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise InputError([Problem(f"cannot be read: {exc.strerror or exc}", file=str(path))]) from None
    if b"\x00" in raw:
        raise InputError([Problem("is a binary file, not a text CSV file", file=str(path))])
    try:
        return raw.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise InputError([Problem(f"is not UTF-8 text (byte {exc.start}): save the spreadsheet as "
                                  "CSV UTF-8", file=str(path))]) from None


def read_vessels(path: str | os.PathLike) -> list[Vessel]:
    """Read and validate every vessel in a CSV file.

    Parameters
    ----------
    path : str or PathLike

    Returns
    -------
    list of Vessel

    Raises
    ------
    InputError
        With every problem found in the file.
    """
    path = Path(path)
    file = str(path)
    text = _read_text(path)
    rows = list(csv.reader(io.StringIO(text)))
    # spreadsheet row numbers are 1-based; skip blank rows but keep their numbers
    numbered = [(i + 1, row) for i, row in enumerate(rows) if any(cell.strip() for cell in row)]
    if not numbered:
        raise InputError([Problem("the file is empty: expected a header row and one row per vessel",
                                  file=file)])
    header_row, header = numbered[0]
    columns, problems = _columns(header, file, header_row)
    data = numbered[1:]
    if not data and not problems:
        problems.append(Problem("the file has a header but no vessel rows", file=file))
    if problems:
        raise InputError(problems)

    vessels: list[Vessel] = []
    seen: dict[str, int] = {}
    for row_number, row in data:
        if len(row) > len(header) and any(cell.strip() for cell in row[len(header):]):
            problems.append(Problem(f"the row has {len(row)} cells but the header has {len(header)} "
                                    "columns", file=file, row=row_number))
            continue
        values, row_problems = _row_values(row, columns, file, row_number)
        if row_problems:
            problems.extend(row_problems)
            continue
        try:
            vessel = Vessel(**values)
        except InputError as exc:
            problems.extend(p.at(file=file, row=row_number, column=columns[p.column][0],
                                 value=_raw_cell(row, columns[p.column][1]))
                            for p in exc.problems)
            continue
        if vessel.name in seen:
            problems.append(Problem(f"duplicated vessel name (first used in row {seen[vessel.name]}); "
                                    "names must be unique", file=file, row=row_number,
                                    column=columns["name"][0], value=vessel.name))
            continue
        seen[vessel.name] = row_number
        vessels.append(vessel)
    if problems:
        raise InputError(problems)
    return vessels


def _raw_cell(row, index):
    return row[index].strip() if index is not None and index < len(row) else ""


def _columns(header, file, row_number):
    """Map field name -> (header text, column index, SI factor) and collect header problems."""
    problems = []
    columns: dict[str, tuple[str, int | None, float]] = {}
    valid_names = ", ".join(FIELDS)
    lower = {name.lower(): name for name in FIELDS}
    for index, text in enumerate(header):
        if not text.strip():
            problems.append(Problem(f"empty column header in column {index + 1}; valid columns are "
                                    f"{valid_names}", file=file, row=row_number))
            continue
        parsed = parse_header(text)
        if parsed is None:
            problems.append(Problem("malformed header: write 'name [unit]', e.g. 'KG [m]'",
                                    file=file, row=row_number, column=text.strip()))
            continue
        key, unit = parsed
        field = lower.get(key.lower())
        if field is None:
            problems.append(Problem(f"unknown column {key!r}; valid columns are {valid_names}",
                                    file=file, row=row_number, column=text.strip()))
            continue
        if field in columns:
            problems.append(Problem(f"duplicated column {field!r} (also column "
                                    f"{columns[field][1] + 1})", file=file, row=row_number,
                                    column=text.strip()))
            continue
        kind = FIELDS[field][0]
        factor = 1.0
        if kind == "text":
            if unit is not None and unit.strip():
                problems.append(Problem(f"column {field!r} is text and takes no unit",
                                        file=file, row=row_number, column=text.strip()))
                continue
        else:
            try:
                factor = to_si(unit or "", kind)
            except UnitProblem as exc:
                problems.append(Problem(str(exc), file=file, row=row_number, column=text.strip()))
                continue
        columns[field] = (text.strip(), index, factor)
    for field, (kind, required, _) in FIELDS.items():
        if field not in columns:
            if required:
                unit = "" if kind == "text" else f" [{_TEMPLATE_UNITS[kind]}]"
                problems.append(Problem(f"missing column {field + unit!r} ({FIELDS[field][2]})",
                                        file=file, row=row_number))
            columns[field] = (field, None, 1.0)
    return columns, problems


def _row_values(row, columns, file, row_number):
    values: dict[str, object] = {}
    problems = []
    for field, (header, index, factor) in columns.items():
        kind, required, _ = FIELDS[field]
        cell = _raw_cell(row, index)
        if kind == "text":
            if cell or index is not None:
                values[field] = cell
            continue
        if not cell:
            if required:
                problems.append(Problem("empty cell: a number is required", file=file, row=row_number,
                                        column=header))
            continue
        number = _parse_number(cell)
        if isinstance(number, str):
            problems.append(Problem(number, file=file, row=row_number, column=header, value=cell))
            continue
        values[field] = number * factor
    if not values.get("gm_source", "x"):
        del values["gm_source"]  # an empty cell means the default
    return values, problems


def _parse_number(cell: str):
    """A finite float, or a message saying why the cell is not one."""
    if cell.upper() in _EXCEL_ERRORS:
        return "a spreadsheet error value, not a number: fix the formula in the spreadsheet"
    if not _NUMBER.match(cell):
        if re.match(r"^[+-]?\d+,\d+$", cell):
            return "a decimal comma: write the number with a decimal point, e.g. 3.69"
        if cell.lower().lstrip("+-") in ("nan", "inf", "infinity"):
            return "not a finite number"
        return "not a number"
    value = float(cell)
    if value != value or value in (float("inf"), float("-inf")):
        return "not a finite number (overflows)"
    return value

