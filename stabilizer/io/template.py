"""Write an empty vessel template: CSV, XLSX, ODS, JSON or YAML.

The workbook formats get a second sheet, ``columns``, that explains every column: its
header as written, whether it is required, its unit and the units accepted, what it means,
and an example (the paper's ship, Section 3.1); and a third, ``RAO``, with the headers of a
tabulated roll moment M(ω) that a row can use by writing ``#RAO`` in ``moment_table``
(:mod:`stabilizer.io.moments`). YAML gets the same as comments.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

from ..errors import InputError, Problem, shown_path
from .atomic import atomic_write, atomic_write_text
from .columns import EXAMPLES, FIELDS, TEMPLATE_UNITS, template_header
from .units import DIMENSIONS

__all__ = ["write_template", "column_guide", "TEMPLATE_FORMATS"]

TEMPLATE_FORMATS = (".csv", ".xlsx", ".ods", ".json", ".yaml", ".yml")

_TEXT_VALUES = {"system": "I, II or tmd", "tank": "u_tube or free_surface (empty: the point absorber)", "gm_source": "hydrostatic or period", "spectrum": "pm, ittc or jonswap",
                "moment_table": "a file name (rao.csv), file.xlsx#Sheet, or #Sheet of this workbook (the RAO sheet); "
                                "columns omega [rad/s] (or frequency [Hz], period [s]) and moment [kN*m/m], "
                                "optionally name"}

#: the tabulated roll moment sheet of the workbook templates
RAO_SHEET = "RAO"
RAO_HEADER = ["omega [rad/s]", "moment [kN*m/m]"]


def column_guide() -> list[dict]:
    """One record per template column: header, required, unit, accepted units, meaning, example."""
    out = []
    for header, (name, (kind, required, meaning)) in zip(template_header(), FIELDS.items()):
        if kind == "text":
            unit, accepted = "", _TEXT_VALUES.get(name, "text")
        else:
            unit = TEMPLATE_UNITS[kind]
            accepted = DIMENSIONS[kind][1]
        out.append({"column": header, "required": "yes" if required else "no", "unit": unit,
                    "accepted": accepted, "meaning": meaning, "example": EXAMPLES[name]})
    return out


def write_template(path, force: bool = False) -> str:
    """Write the empty template to ``path`` (format from its extension); returns the path.

    Raises
    ------
    InputError
        For an extension that is not a template format.
    OptionError
        When ``path`` exists and ``force`` is false, or is not a path a file can be written to
        (its missing folders are made).
    """
    from ..errors import OptionError

    if os.path.exists(path) and not force:
        raise OptionError(f"{shown_path(path)}: the file exists; choose another name or pass --force to overwrite it")
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in TEMPLATE_FORMATS:
        raise InputError([Problem(f"unsupported template type {path.suffix or '(none)'!r}: valid are "
                                  + ", ".join(TEMPLATE_FORMATS), file=str(path))])
    from .paths import output_file

    output_file(str(path), "FILE")  # not a directory or device; parents made; a name the file system takes
    header = template_header()
    guide = column_guide()
    if suffix == ".csv":
        atomic_write_text(path, ",".join(header) + "\r\n")
    elif suffix == ".xlsx":
        atomic_write(path, lambda tmp: _xlsx(tmp, header, guide))
    elif suffix == ".ods":
        atomic_write(path, lambda tmp: _ods(tmp, header, guide))
    elif suffix == ".json":
        atomic_write_text(path, json.dumps({"units": _units(), "vessels": []}, indent=2) + "\n")
    else:
        atomic_write_text(path, _yaml(guide))
    return str(path)


def _units() -> dict:
    return {name: TEMPLATE_UNITS[kind] for name, (kind, _, _) in FIELDS.items() if kind != "text"}


def _xlsx(tmp, header, guide) -> None:
    from openpyxl import Workbook
    from openpyxl.styles import Font

    book = Workbook()
    sheet = book.active
    sheet.title = "vessels"
    sheet.append(header)
    for cell in sheet[1]:
        cell.font = Font(bold=True)
    sheet.freeze_panes = "B2"
    for i, text in enumerate(header):
        sheet.column_dimensions[_letter(i)].width = max(10, len(text) + 2)
    info = book.create_sheet("columns")
    keys = list(guide[0])
    info.append(keys)
    for cell in info[1]:
        cell.font = Font(bold=True)
    for row in guide:
        info.append([row[k] for k in keys])
    for i, key in enumerate(keys):
        info.column_dimensions[_letter(i)].width = min(70, max(len(str(r[key])) for r in guide) + 2)
    rao = book.create_sheet(RAO_SHEET)
    rao.append(RAO_HEADER)
    for i, cell in enumerate(rao[1]):
        cell.font = Font(bold=True)
        rao.column_dimensions[_letter(i)].width = 18
    book.save(tmp)


def _letter(i: int) -> str:
    from .tables import column_letter

    return column_letter(i)


def _ods(tmp, header, guide) -> None:
    import pandas as pd

    with pd.ExcelWriter(tmp, engine="odf") as writer:
        pd.DataFrame([header]).to_excel(writer, sheet_name="vessels", header=False, index=False)
        pd.DataFrame(guide).to_excel(writer, sheet_name="columns", index=False)
        pd.DataFrame([RAO_HEADER]).to_excel(writer, sheet_name=RAO_SHEET, header=False, index=False)


def _yaml(guide) -> str:
    lines = ["# stabilizer vessel file (YAML). One entry per vessel or loading condition under 'vessels'.",
             "# Units: each column's unit is in 'units' below (change it to any accepted unit), or write",
             "# a value with its unit, e.g. 'KG: 3.69 m'. Columns:", "#"]
    for g in guide:
        unit = f" [{g['unit']}]" if g["unit"] else ""
        need = "required" if g["required"] == "yes" else "optional"
        lines.append(f"#   {g['column'].split(' [')[0]}{unit} ({need}): {g['meaning']}; accepted: {g['accepted']}; "
                     f"example {g['example']}")
    lines += ["", "units:"]
    lines += [f"  {name}: {json.dumps(unit)}" for name, unit in _units().items()]
    lines += ["", "vessels: []", "# vessels:", "#   - name: U-tank ship", "#     system: I",
              "#     displacement: 936", "#     ..."]
    return "\n".join(lines) + "\n"
