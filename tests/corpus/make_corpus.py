"""Write the input corpus: malformed vessel files (bad/) and readable variants (good/).

Run from the repository root: ``python tests/corpus/make_corpus.py``. The files are
committed; this script documents how each was made and writes ``bad/manifest.json``: per
file, the sheet to read (if any) and the fragments the error lines must contain.
The good/ files all hold the paper's ship (vessels/paper_ship.csv) in other formats.
"""

from __future__ import annotations

import io
import json
import zipfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
BAD, GOOD = HERE / "bad", HERE / "good"

COLUMNS = ["name", "system", "displacement [t]", "KG [m]", "KM [m]", "roll_inertia [t*m^2]", "roll_period [s]",
           "wave_moment [kN*m]", "absorber_mass [t]", "absorber_KG [m]", "roll_damping_ratio [-]"]
SHIP = ["U-tank ship (paper 3.1)", "I", "936", "3.69", "4.42", "12655", "8.63", "163", "28.8", "1.56", "0.05"]
SHIP_NUMBERS = ["U-tank ship (paper 3.1)", "I", 936, 3.69, 4.42, 12655, 8.63, 163, 28.8, 1.56, 0.05]


def csv_text(header=COLUMNS, rows=(SHIP,), sep=","):
    return "\r\n".join(sep.join(r) for r in [list(header), *map(list, rows)]) + "\r\n"


def edit(i, value, row=SHIP):
    out = list(row)
    out[i] = value
    return out


def col(name):
    return next(i for i, c in enumerate(COLUMNS) if c.split(" [")[0] == name)


def xlsx(rows, title="vessels", errors=(), formulas=(), sheets=()):
    """A workbook via openpyxl; ``errors``/``formulas``: (cell, text) written as error values or
    as formulas without a saved result (as programs that do not compute formulas write them);
    ``sheets``: further (title, rows) sheets."""
    from openpyxl import Workbook

    book = Workbook()
    sheet = book.active
    sheet.title = title
    for r in rows:
        sheet.append(list(r))
    for more_title, more_rows in sheets:
        more = book.create_sheet(more_title)
        for r in more_rows:
            more.append(list(r))
    for ref, text in errors:
        sheet[ref] = text  # openpyxl stores '#DIV/0!' and the like as error cells (t="e")
    for ref, text in formulas:
        sheet[ref] = text
    buf = io.BytesIO()
    book.save(buf)
    return buf.getvalue()


def ods(rows, title="vessels", error_cells=()):
    """An ODS via pandas/odfpy; ``error_cells``: (row index, column index, text) rewritten as
    LibreOffice writes an error result: numeric type, value 0, calcext:value-type="error"."""
    import pandas as pd

    buf = io.BytesIO()
    with pd.ExcelWriter(buf, engine="odf") as writer:
        pd.DataFrame([list(r) for r in rows]).to_excel(writer, sheet_name=title, header=False, index=False)
    if not error_cells:
        return buf.getvalue()
    src = zipfile.ZipFile(io.BytesIO(buf.getvalue()))
    content = src.read("content.xml").decode()
    ns = 'xmlns:calcext="urn:org:documentfoundation:names:experimental:calc:xmlns:calcext:1.0"'
    if "xmlns:calcext" not in content:
        content = content.replace("<office:document-content ", f"<office:document-content {ns} ", 1)
    for r, c, text in error_cells:
        value = rows[r][c]
        old = (f'<table:table-cell office:value-type="float" office:value="{value}"><text:p>{value}</text:p>'
               "</table:table-cell>")
        new = (f'<table:table-cell table:formula="of:=1/0" office:value-type="float" office:value="0" '
               f'calcext:value-type="error"><text:p>{text}</text:p></table:table-cell>')
        assert old in content, old
        content = content.replace(old, new, 1)
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as z:
        for item in src.infolist():
            z.writestr(item, content.encode() if item.filename == "content.xml" else src.read(item.filename))
    return out.getvalue()


def bad_cases():
    """(file name, bytes, sheet, [fragments every one of which must appear in the error output])."""
    yield "missing_column.csv", csv_text([c for c in COLUMNS if c != "KM [m]"],
                                         [[v for c, v in zip(COLUMNS, SHIP) if c != "KM [m]"]]), None, \
        ["row 1", "missing column 'KM [m]'"]
    yield "duplicated_column.csv", csv_text(COLUMNS + ["KG [ft]"], [SHIP + ["12.1"]]), None, \
        ["column 'KG [ft]'", "duplicated column 'KG'"]
    yield "unknown_column.csv", csv_text(COLUMNS + ["colour"], [SHIP + ["red"]]), None, \
        ["column 'colour'", "unknown column 'colour'"]
    yield "unknown_unit.csv", csv_text(edit(col("KG"), "KG [blorps]", COLUMNS)), None, \
        ["column 'KG [blorps]'", "unknown unit 'blorps'"]
    yield "wrong_dimension.csv", csv_text(edit(col("KG"), "KG [kg]", COLUMNS)), None, \
        ["column 'KG [kg]'", "has dimension [mass], but a length is needed"]
    yield "wrong_dimension_moment.csv", csv_text(edit(col("wave_moment"), "wave_moment [kN]", COLUMNS)), None, \
        ["column 'wave_moment [kN]'", "but a moment is needed"]
    yield "no_unit.csv", csv_text(edit(col("displacement"), "displacement", COLUMNS)), None, \
        ["column 'displacement'", "a unit is required for a mass"]
    yield "malformed_header.csv", csv_text(edit(col("KG"), "KG (m)", COLUMNS)), None, \
        ["column 'KG (m)'", "malformed header"]
    yield "empty_cell.csv", csv_text(rows=[edit(col("KM"), "")]), None, \
        ["row 2, column 'KM [m]'", "empty cell: a number is required"]
    yield "text_in_number.csv", csv_text(rows=[edit(col("roll_period"), "about nine")]), None, \
        ["row 2, column 'roll_period [s]'", "value 'about nine'", "not a number"]
    yield "excel_div0.csv", csv_text(rows=[edit(col("KG"), "#DIV/0!")]), None, \
        ["row 2, column 'KG [m]'", "value '#DIV/0!'", "spreadsheet error value"]
    yield "excel_na.csv", csv_text(rows=[edit(col("wave_moment"), "#N/A")]), None, \
        ["column 'wave_moment [kN*m]'", "value '#N/A'", "spreadsheet error value"]
    yield "zero_displacement.csv", csv_text(rows=[edit(col("displacement"), "0")]), None, \
        ["column 'displacement [t]'", "value '0'", "the displacement must be > 0"]
    yield "negative_inertia.csv", csv_text(rows=[edit(col("roll_inertia"), "-12655")]), None, \
        ["column 'roll_inertia [t*m^2]'", "value '-12655'", "the roll inertia must be > 0"]
    yield "nan_value.csv", csv_text(rows=[edit(col("absorber_mass"), "NaN")]), None, \
        ["column 'absorber_mass [t]'", "value 'NaN'", "not a finite number"]
    yield "absurd_length.csv", csv_text(rows=[edit(col("KM"), "4420", edit(col("KG"), "3690"))]), None, \
        ["column 'KG [m]'", "not plausible", "mm written as m"]
    yield "absurd_damping.csv", csv_text(rows=[edit(col("roll_damping_ratio"), "5")]), None, \
        ["column 'roll_damping_ratio [-]'", "value '5'", "a percentage needs the unit [%]"]
    yield "absorber_heavier_than_vessel.csv", csv_text(rows=[edit(col("absorber_mass"), "1000")]), None, \
        ["column 'absorber_mass [t]'", "must be below the displacement"]
    yield "km_below_kg.csv", csv_text(rows=[edit(col("KM"), "3.5")]), None, \
        ["column 'KM [m]'", "value '3.5'", "KM must exceed KG = 3.69 m"]
    yield "absorber_outside_hull.csv", csv_text(COLUMNS + ["depth [m]"], [SHIP[:col("absorber_KG")] + ["6.0"]
                                                                         + SHIP[col("absorber_KG") + 1:] + ["5.2"]]), \
        None, ["column 'absorber_KG [m]'", "value '6.0'", "the absorber is outside the hull"]
    yield "absorber_below_keel.csv", csv_text(rows=[edit(col("absorber_KG"), "-0.5")]), None, \
        ["column 'absorber_KG [m]'", "the absorber cannot sit below the keel"]
    yield "unknown_system.csv", csv_text(rows=[edit(col("system"), "III")]), None, \
        ["column 'system'", "value 'III'", "valid systems are I, II and tmd"]
    yield "duplicated_names.csv", csv_text(rows=[SHIP, SHIP]), None, \
        ["row 3, column 'name'", "duplicated vessel name (first used in row 2)"]
    yield "empty.csv", b"", None, ["the file is empty"]
    yield "blank_lines_only.csv", b"\r\n , ,\r\n\r\n", None, ["the file is empty"]
    yield "headers_only.csv", csv_text(rows=[]), None, ["the file has a header but no vessel rows"]
    yield "binary.csv", b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR\x00\x00\x00\x01", None, ["is a binary file"]
    yield "workbook_named_csv.csv", xlsx([COLUMNS, SHIP_NUMBERS]), None, \
        ["is a spreadsheet workbook (binary), not a text .csv file"]
    yield "latin1.csv", csv_text(rows=[edit(0, "Ålesund ferry")]).encode("latin-1"), None, \
        ["is not UTF-8 text", "CSV UTF-8"]
    yield "too_many_cells.csv", csv_text(rows=[SHIP + ["surplus"]]), None, \
        ["row 2", "the row has 12 cells but the header has 11 columns"]
    yield "value_without_header.csv", csv_text(COLUMNS + [""], [SHIP + ["7"]]), None, \
        ["row 2, column 'column 12'", "a value in a column without a header"]
    yield "inverted_bounds.csv", csv_text(COLUMNS + ["Q_min [-]", "Q_max [-]"], [SHIP + ["1.2", "0.8"]]), None, \
        ["column 'Q_max [-]'", "Q_max must exceed Q_min = 1.2"]
    yield "sea_state_without_tp.csv", csv_text(COLUMNS + ["Hs [m]"], [SHIP + ["2"]]), None, \
        ["column 'Hs [m]'", "a sea state needs both Hs and Tp: Tp is missing"]
    yield "many_problems.csv", csv_text(rows=[edit(col("KG"), "x"), edit(0, "b", edit(col("KM"), "")),
                                              edit(0, "c", edit(col("roll_period"), "-1"))]), None, \
        ["row 2, column 'KG [m]'", "row 3, column 'KM [m]'", "row 4, column 'roll_period [s]'"]
    yield "wrong_sheet.xlsx", xlsx([COLUMNS, SHIP_NUMBERS], title="Fleet"), "Vessels", \
        ["option --sheet: no sheet 'Vessels' in the workbook; its sheets are 'Fleet'"]
    yield "error_values.xlsx", xlsx([COLUMNS, SHIP_NUMBERS], errors=[("D2", "#DIV/0!"), ("G2", "#N/A")]), None, \
        ["sheet 'vessels', row 2, column 'KG [m]', cell D2: value '#DIV/0!'", "cell G2: value '#N/A'",
         "spreadsheet error value"]
    yield "formula_without_value.xlsx", xlsx([COLUMNS, SHIP_NUMBERS], formulas=[("E2", "=D2+0.73")]), None, \
        ["cell E2: value '=D2+0.73'", "a formula without a saved result"]
    yield "error_values.ods", ods([COLUMNS, SHIP_NUMBERS], error_cells=[(1, col("roll_period"), "#DIV/0!")]), \
        None, ["sheet 'vessels', row 2, column 'roll_period [s]', cell G2: value '#DIV/0!'",
               "spreadsheet error value"]
    yield "text_in_number.xlsx", xlsx([COLUMNS, edit(col("KG"), "3.69m", SHIP_NUMBERS)]), None, \
        ["cell D2: value '3.69m'", "not a number"]
    yield "date_in_number.xlsx", xlsx([COLUMNS, edit(col("roll_period"), __import__("datetime").date(2026, 8, 6),
                                                     SHIP_NUMBERS)]), None, \
        ["cell G2", "a date or time, not a number"]
    yield "csv_named_xlsx.xlsx", csv_text().encode(), None, ["is a text file, not a .xlsx workbook"]
    yield "corrupt.xlsx", b"PK\x03\x04" + bytes(range(256)) * 4, None, ["cannot be read as a .xlsx workbook"]
    yield "invalid.json", b'{"vessels": [{"name": "a",]}', None, ["is not valid JSON"]
    yield "invalid.yaml", b"vessels:\n  - name: a\n   system: I\n", None, ["is not valid YAML", "line 3"]
    yield "no_vessels_key.json", json.dumps({"ships": []}).encode(), None, ["no 'vessels' list at the top level"]
    yield "record_not_mapping.yaml", b"vessels:\n  - just a string\n", None, ["entry 1", "not a record"]
    yield "value_without_unit.yaml", ("vessels:\n  - " + "\n    ".join(
        f"{c.split(' [')[0]}: {v}" if c.split(" [")[0] != "KG" else "KG: 3.69"
        for c, v in zip(COLUMNS, SHIP)) + "\n").replace("displacement: 936", "displacement: 936 t").encode(), \
        None, ["entry 1, column 'KG'", "no unit"]
    yield "directory.csv", None, None, ["is a directory"]
    # a tabulated roll moment M(ω) (column moment_table): in a sheet of the same workbook, or a file
    rao = [(0.4, 113.1), (0.7, 305.9), (1.0, 515.6), (1.5, 725.7)]
    with_rao = (COLUMNS + ["moment_table"], SHIP_NUMBERS + ["#RAO"])
    yield "moment_table_missing_sheet.xlsx", xlsx(with_rao, sheets=[("Moments", [["omega [rad/s]",
                                                                                   "moment [kN*m/m]"], *rao])]), \
        None, ["row 2, column 'moment_table', cell L2: value '#RAO'", "no sheet 'RAO' in the workbook; its sheets "
               "are 'vessels', 'Moments'"]
    yield "moment_table_hz_as_omega.xlsx", xlsx(with_rao, sheets=[("RAO", [["omega [Hz]", "moment [kN*m/m]"],
                                                                            *rao])]), None, \
        ["cell L2: value '#RAO'", "sheet 'RAO'", "Hz is a cyclic frequency: name the column 'frequency [Hz]'"]
    yield "moment_table_per_wave_height.xlsx", xlsx(with_rao, sheets=[("RAO", [["omega [rad/s]", "moment [kN*m]"],
                                                                                *rao])]), None, \
        ["sheet 'RAO'", "value 'moment [kN*m]'", "per metre of wave amplitude, e.g. 'moment [kN*m/m]'"]
    yield "moment_table_bad_values.xlsx", xlsx(with_rao, sheets=[("RAO", [["omega [rad/s]", "moment [kN*m/m]"],
                                                                           (0.4, 113.1), (0.7, -3.0), (0.7, "big"),
                                                                           (-1.0, 515.6)])]), None, \
        ["sheet 'RAO', row 3, column 'moment [kN*m/m]', cell B3: value '-3': the moment is an amplitude",
         "sheet 'RAO', row 4, column 'moment [kN*m/m]', cell B4: value 'big': not a number",
         "sheet 'RAO', row 5, column 'omega [rad/s]', cell A5: value '-1': the angular frequency ω must be > 0"]
    yield "moment_table_sheet_in_csv.csv", csv_text(COLUMNS + ["moment_table"], [SHIP + ["#RAO"]]), None, \
        ["row 2, column 'moment_table': value '#RAO'", "the vessel file is not a workbook"]
    yield "moment_table_missing_file.csv", csv_text(COLUMNS + ["moment_table"], [SHIP + ["no_such_rao.csv"]]), \
        None, ["row 2, column 'moment_table': value 'no_such_rao.csv'", "no_such_rao.csv: file not found"]


def good_files():
    """The paper's ship in other formats and layouts; every one must read to the same Vessel."""
    sep = lambda values: [v.replace(".", ",") if v.replace(".", "").isdigit() else v for v in values]  # noqa: E731
    yield "bom.csv", ("\ufeff" + csv_text()).encode("utf-8")
    yield "semicolon_decimal_comma.csv", csv_text(rows=[sep(SHIP)], sep=";").encode()
    yield "tab_utf16.csv", csv_text(rows=[sep(SHIP)], sep="\t").encode("utf-16")
    yield "lf_only.csv", csv_text().replace("\r\n", "\n").encode()
    yield "blank_rows_and_columns.xlsx", xlsx([[], [None] + COLUMNS, [None] * 3, [None] + SHIP_NUMBERS])
    yield "ship.xlsx", xlsx([COLUMNS, SHIP_NUMBERS])
    yield "ship.ods", ods([COLUMNS, SHIP_NUMBERS])
    yield "ship.json", json.dumps({"units": {"displacement": "t", "roll_inertia": "t*m^2"}, "vessels": [
        {"name": SHIP[0], "system": "I", "displacement": 936, "KG [m]": 3.69, "KM": "4.42 m",
         "roll_inertia": 12655, "roll_period [s]": 8.63, "wave_moment": "163 kNm", "absorber_mass": "28.8 t",
         "absorber_KG [m]": 1.56, "roll_damping_ratio": "5 %"}]}, indent=1).encode()
    yield "ship.yaml", ("vessels:\n  - " + "\n    ".join(
        f"{c}: {json.dumps(v) if c == 'name' else v}" for c, v in zip(COLUMNS, SHIP)) + "\n").encode()


def main() -> None:
    BAD.mkdir(exist_ok=True)
    GOOD.mkdir(exist_ok=True)
    manifest = {}
    for name, data, sheet, fragments in bad_cases():
        path = BAD / name
        if data is None:
            path.mkdir(exist_ok=True)
            (path / ".keep").write_text("a directory with a .csv name\n")
        else:
            path.write_bytes(data if isinstance(data, bytes) else data.encode())
        manifest[name] = {"sheet": sheet, "fragments": fragments}
    (BAD / "manifest.json").write_text(json.dumps(manifest, indent=1, ensure_ascii=False) + "\n", encoding="utf-8")
    for name, data in good_files():
        (GOOD / name).write_bytes(data)
    print(f"wrote {len(manifest)} malformed files to {BAD} and {len(list(good_files()))} readable ones to {GOOD}")


if __name__ == "__main__":
    main()
