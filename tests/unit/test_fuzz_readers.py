"""Fuzz the readers (hypothesis): for any input the answer is valid vessels or a clean
InputError (located problems), never another exception."""

import json
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from stabilizer.errors import InputError
from stabilizer.io import read_vessels
from stabilizer.io.scatter import read_scatter
from stabilizer.vessel import VesselRow
ROOT = Path(__file__).resolve().parents[2]
GOOD = ROOT / "tests" / "corpus" / "good"
WORK = Path(tempfile.mkdtemp(prefix="stabilizer-fuzz-"))
FUZZ = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])


def outcome(data: bytes, suffix: str, reader=read_vessels):
    path = WORK / f"input{suffix}"
    path.write_bytes(data)
    try:
        result = reader(path)
    except InputError as exc:
        assert exc.problems and all(str(p) for p in exc.problems)
        assert all(p.file == str(path) for p in exc.problems), [str(p) for p in exc.problems]
        return None
    if reader is read_vessels:
        assert all(isinstance(v, VesselRow) for v in result)
    return result


@pytest.mark.parametrize("suffix", [".csv", ".xlsx", ".ods", ".json", ".yaml"])
@FUZZ
@given(data=st.binary(max_size=3000))
def test_any_bytes(suffix, data):
    outcome(data, suffix)


@FUZZ
@given(data=st.binary(max_size=3000))
def test_any_bytes_as_scatter_diagram(data):
    outcome(data, ".csv", read_scatter)


CSV_TEXT = (GOOD / "lf_only.csv").read_text()


@FUZZ
@given(position=st.integers(0, len(CSV_TEXT)), insert=st.text(max_size=12), drop=st.integers(0, 6))
def test_edited_csv(position, insert, drop):
    """Edits of a valid file reach the cell and column checks, not only the decoder."""
    text = CSV_TEXT[:position] + insert + CSV_TEXT[position + drop:]
    outcome(text.encode(), ".csv")


@FUZZ
@given(cells=st.lists(st.one_of(st.none(), st.booleans(), st.integers(-10**6, 10**6), st.floats(),
                                st.text(max_size=8)), min_size=11, max_size=13))
def test_workbook_cells(cells):
    """A workbook with arbitrary typed cells under the template header."""
    import io

    from openpyxl import Workbook

    header = (GOOD / "lf_only.csv").read_text().splitlines()[0].split(",")
    book = Workbook()
    book.active.append(header)
    try:
        book.active.append(cells)
    except Exception:  # openpyxl refuses some strings (control characters): not our reader's concern
        return
    buf = io.BytesIO()
    book.save(buf)
    outcome(buf.getvalue(), ".xlsx")


JSONISH = st.recursive(st.none() | st.booleans() | st.floats() | st.integers() | st.text(max_size=10),
                       lambda children: st.lists(children, max_size=4) | st.dictionaries(st.text(max_size=8),
                                                                                         children, max_size=4),
                       max_leaves=20)


@FUZZ
@given(doc=JSONISH, wrap=st.booleans())
def test_records(doc, wrap):
    text = json.dumps({"vessels": doc} if wrap else doc)
    outcome(text.encode(), ".json")
    outcome(text.encode(), ".yaml")  # JSON is YAML


@FUZZ
@given(key=st.sampled_from(["KG", "KM [m]", "displacement", "units", "roll_damping_ratio", "name"]),
       value=st.one_of(st.text(max_size=12), st.floats(), st.integers(), st.none(), st.booleans()))
def test_records_with_one_field_changed(key, value):
    doc = json.loads((GOOD / "ship.json").read_text())
    doc["vessels"][0][key] = value
    outcome(json.dumps(doc).encode(), ".json")
