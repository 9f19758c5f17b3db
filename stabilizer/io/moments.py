"""Read a tabulated roll-moment curve M(ω) referenced from a vessel row (column ``moment_table``).

The reference is a file name, relative to the vessel file's folder (``rao.csv``), a sheet of
another workbook (``rao.xlsx#Sheet``), or a sheet of the vessel file's own workbook
(``#RAO``). The table has a frequency column and a moment column:

``omega [rad/s]``, ``frequency [Hz]`` or ``period [s]``
    The wave frequency: angular (rad/s, deg/s, rpm), cyclic (Hz) or as a period.
``moment [kN*m/m]``
    The roll exciting moment per metre of wave *amplitude* (a moment per length: kN*m/m,
    kNm/m, MN*m/m). Its dimension is checked, so a moment per metre of wave height must be
    halved before it goes here.
``name``, optional
    With several vessels in one table: the rows whose name equals the vessel's name belong
    to it.

Every problem is reported at once, naming the table's file, sheet, row, column and value.
"""

from __future__ import annotations

import math
from pathlib import Path

from ..errors import InputError, Problem
from .units import UnitProblem, to_si
from .tables import SPREADSHEETS, Table, _present, parse_header, parse_number, read_table
from .tables import cell_text as _text

__all__ = ["read_moment_table", "resolve_reference", "FREQUENCY_COLUMNS", "VOCABULARY"]

#: frequency columns: name -> (kind for the unit check, how the value becomes ω [rad/s])
#: the table columns' own names, which messages about another file may quote (nothing else of it)
VOCABULARY = frozenset({"omega [rad/s]", "frequency [Hz]", "period [s]", "moment [kN*m/m]", "name", "omega",
                        "frequency", "period", "moment"})

FREQUENCY_COLUMNS = {
    "omega": ("rate", lambda x: x),
    "frequency": ("rate", lambda x: 2.0 * math.pi * x),
    "period": ("time", lambda x: 2.0 * math.pi / x),
}


def resolve_reference(reference: str, vessel_file: str, vessel_sheet: str | None, *, anywhere: bool = False):
    """(path, sheet) of a ``moment_table`` reference, or a message saying why it is not valid.

    A relative name is resolved in the vessel file's folder. The table must lie in that folder or
    below it (after following symbolic links): an absolute path or one that leaves the folder
    (``..``) is refused unless ``anywhere`` (the command line's ``--allow-external-tables``), so
    a vessel file from elsewhere cannot make the tool read, or echo, files it should not."""
    text = reference.strip()
    base = Path(vessel_file).parent
    if text.startswith("#"):
        sheet = text[1:].strip()
        if Path(vessel_file).suffix.lower() not in SPREADSHEETS:
            return ("'#SHEET' names a sheet of this workbook, but the vessel file is not a workbook: "
                    "give a file name, e.g. rao.csv")
        if not sheet:
            return "'#' needs a sheet name after it, e.g. #RAO"
        return Path(vessel_file), sheet
    path_text, _, sheet = text.partition("#")
    path = Path(path_text.strip())
    if not path_text.strip():
        return "an empty file name: give the table's file, e.g. rao.csv, or #SHEET of this workbook"
    if not anywhere:
        try:
            folder = base.resolve()
            target = (path if path.is_absolute() else base / path).resolve()
        except (RuntimeError, OSError):  # a symbolic-link loop (RuntimeError before Python 3.13)
            return "a symbolic-link loop (too many levels of symbolic links): the reference leads to no file"
        if path.is_absolute() or not target.is_relative_to(folder):
            return (f"the table must be in the vessel file's folder ({folder}) or below it; a path outside it "
                    "(absolute, or through ..) is read only with --allow-external-tables")
    if not path.is_absolute():
        path = base / path
    sheet = sheet.strip() or None
    if sheet is not None and path.suffix.lower() not in SPREADSHEETS:
        return f"'#{sheet}' names a sheet, but {path.name} is not a workbook (.xlsx, .ods)"
    return path, sheet


def read_moment_table(path, sheet: str | None = None, vessel: str | None = None):
    """``(omega, moment)``: tuples of ω [rad/s] (increasing) and M [N·m per metre of wave amplitude].

    Parameters
    ----------
    path : path of the table file
    sheet : workbook sheet, optional
    vessel : str, optional
        The vessel's name: selects its rows when the table has a ``name`` column.

    Raises
    ------
    InputError
        With every problem, located in the table's file.
    """
    table = read_table(path, sheet, sheet_from="the moment_table reference")
    problems: list[Problem] = []
    columns = _columns(table, problems)
    if problems:
        raise InputError(problems)
    name_col = columns.get("name")
    (f_key, (f_index, f_factor, f_header)), = [(k, v) for k, v in columns.items() if k in FREQUENCY_COLUMNS]
    m_index, m_factor, m_header = columns["moment"]
    to_omega = FREQUENCY_COLUMNS[f_key][1]
    points: list[tuple[float, float, int]] = []
    names_seen = set()
    for row_number, row in table.rows:
        if name_col is not None:
            cell = row[name_col[0]] if name_col[0] < len(row) else ""
            row_name = _text(cell)
            names_seen.add(row_name)
            if vessel is not None and row_name != vessel:
                continue
        values = []
        for index, factor, header, test, valid in (
                (f_index, f_factor, f_header, lambda x: x > 0, _POSITIVE[f_key]),
                (m_index, m_factor, m_header, lambda x: x >= 0, "the moment is an amplitude and must be ≥ 0")):
            cell = row[index] if index < len(row) else ""
            where = table.where(row_number, index, header)
            error = table.cell_error(row_number, index, cell)
            if error is not None:
                problems.append(Problem("a spreadsheet error value, not a number", value=error, **where))
                continue
            if not _present(cell):
                problems.append(Problem("empty cell: a number is required", **where))
                continue
            number = parse_number(cell, table.decimal_comma)
            if isinstance(number, str):
                problems.append(Problem(number, value=_text(cell), **where))
                continue
            if not test(number):
                problems.append(Problem(valid, value=_text(cell), **where))
                continue
            values.append(number * factor)
        if len(values) == 2:
            points.append((to_omega(values[0]), values[1], row_number))
    if not problems:
        if name_col is not None and vessel is not None and not points:
            shown = ", ".join(sorted(n for n in names_seen if n)) or "none"
            problems.append(Problem(f"no rows for vessel {vessel!r} in the table's 'name' column (names there: "
                                    f"{shown})", **table.where()))
        elif len(points) < 2:
            problems.append(Problem(f"a moment table needs at least two frequencies; it has {len(points)}",
                                    **table.where()))
    points.sort()
    for (w1, _, r1), (w2, _, r2) in zip(points[:-1], points[1:]):
        if w2 <= w1 * (1 + 1e-12):
            problems.append(Problem(f"the frequency ω = {w2:.6g} rad/s appears twice (rows {min(r1, r2)} and "
                                    f"{max(r1, r2)}): each frequency once", **table.where(max(r1, r2), f_index,
                                                                                         f_header)))
    if problems:
        raise InputError(problems)
    return tuple(p[0] for p in points), tuple(p[1] for p in points)


_POSITIVE = {"omega": "the angular frequency ω must be > 0", "frequency": "the frequency must be > 0",
             "period": "the period must be > 0"}


def _columns(table: Table, problems: list) -> dict:
    """column key -> (index, SI factor, header as written); problems for a bad header."""
    records = table.kind == "records"
    where = table.where(None if records else table.header_row)
    valid = "one of 'omega [rad/s]', 'frequency [Hz]', 'period [s]'; 'moment [kN*m/m]'; optionally 'name'"
    found: dict = {}
    rejected = set()  # columns named but with a bad unit: reported once, not again as missing
    for index, cell in enumerate(table.header):
        text = _text(cell)
        if not text:
            continue
        parsed = parse_header(text)
        key, unit = parsed if parsed else (None, None)
        key = key.lower() if key else None
        if key not in (*FREQUENCY_COLUMNS, "moment", "name"):
            problems.append(Problem(f"unknown column in a moment table; valid columns are {valid}", value=text,
                                    **where))
            continue
        if key in found:
            problems.append(Problem(f"duplicated column {key!r}", value=text, **where))
            continue
        if unit is None and records:
            unit = table.units.get(key)
        if key == "name":
            found[key] = (index, None, text)
            continue
        kind = "force" if key == "moment" else FREQUENCY_COLUMNS[key][0]
        message = _unit_message(key, unit)
        if message is None:
            try:
                factor = to_si(unit or "", kind)
            except UnitProblem as exc:
                message = str(exc)
                if key == "moment":
                    message += ("; the table's moment is per metre of wave amplitude, e.g. 'moment [kN*m/m]'")
        if message is not None:
            problems.append(Problem(message, value=text, **where))
            rejected.add(key)
            continue
        found[key] = (index, factor, text)
    frequency = [k for k in found if k in FREQUENCY_COLUMNS]
    if len(frequency) > 1:
        problems.append(Problem(f"the table has {len(frequency)} frequency columns ({', '.join(frequency)}): "
                                "give one of omega, frequency and period", **where))
    if not frequency and not rejected & set(FREQUENCY_COLUMNS):
        problems.append(Problem("missing frequency column: 'omega [rad/s]', 'frequency [Hz]' or 'period [s]'",
                                **where))
    if "moment" not in found and "moment" not in rejected:
        problems.append(Problem("missing column 'moment [kN*m/m]' (roll moment per metre of wave amplitude)",
                                **where))
    return found


def _unit_message(key: str, unit: str | None) -> str | None:
    """Units pint would accept with the wrong factor: Hz and rad/s share the dimension 1/s."""
    text = (unit or "").replace(" ", "").lower()
    if key == "omega" and ("hz" in text or "cps" in text):
        return "Hz is a cyclic frequency: name the column 'frequency [Hz]', or give ω in rad/s"
    if key == "frequency" and ("rad" in text or "rpm" in text or "deg" in text):
        return "an angular frequency in a 'frequency' column: name it 'omega [rad/s]', or give the frequency in Hz"
    return None
