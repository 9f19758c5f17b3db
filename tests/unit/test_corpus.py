"""The input corpus (tests/corpus): every malformed file gets a clear, located answer, and
every legitimately readable variant reads to the same vessel.

The files are made by tests/corpus/make_corpus.py, which documents each one; the
manifest lists, per file, the fragments its error lines must contain.
"""

import json
import math
import os
import tempfile
from pathlib import Path

import pytest

from stabilizer.cli import main
from stabilizer.errors import InputError
from stabilizer.io import load_vessels, read_vessels
from stabilizer.io.columns import FIELDS
from stabilizer.vessel import Vessel, VesselRow
ROOT = Path(__file__).resolve().parents[2]
BAD = ROOT / "tests" / "corpus" / "bad"
GOOD = ROOT / "tests" / "corpus" / "good"
MANIFEST = json.loads((BAD / "manifest.json").read_text(encoding="utf-8"))
#: the corpus ship: the paper's Section 3.1 data, with KM = 4.42 m (hydrostatic GM 0.73 m)
REFERENCE = VesselRow(Vessel(name="U-tank ship (paper 3.1)", system="I", displacement=936e3, KG=3.69, KM=4.42,
                             roll_inertia=12655e3, roll_period=8.63, wave_moment=163e3, absorber_mass=28.8e3,
                             absorber_KG=1.56, roll_damping_ratio=0.05))


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def test_the_corpus_is_complete():
    on_disk = {p.name for p in BAD.iterdir()} - {"manifest.json"}
    assert on_disk == set(MANIFEST), on_disk ^ set(MANIFEST)
    assert len(MANIFEST) >= 30


@pytest.mark.parametrize("name", sorted(MANIFEST))
def test_malformed_file_gets_a_located_error(capsys, name):
    case = MANIFEST[name]
    path = BAD / name
    argv = ["map", path] + (["--sheet", case["sheet"]] if case["sheet"] else [])
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == "" and "Traceback" not in err, err
    lines = err.strip().splitlines()
    assert lines and all(line.startswith(f"stabilizer map: error: {path}") for line in lines), err
    for fragment in case["fragments"]:
        assert fragment in err, f"{fragment!r} not in:\n{err}"
    # the library says the same, one problem per line
    with pytest.raises(InputError) as info:
        load_vessels(path, sheet=case["sheet"])
    assert [f"stabilizer map: error: {p}" for p in info.value.problems] == lines


def test_every_problem_is_reported_at_once(capsys):
    code, _, err = run(capsys, "map", BAD / "many_problems.csv")
    assert code == 2 and len(err.strip().splitlines()) == 3


@pytest.mark.parametrize("name", ["km_below_kg.csv", "error_values.xlsx", "many_problems.csv", "empty.csv"])
def test_no_output_file_is_written(capsys, tmp_path, name):
    code, out, err = run(capsys, "design", BAD / name, "--out", tmp_path / "report", "--quiet", "--no-pdf")
    assert code == 2 and out == "" and "Traceback" not in err
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("name", sorted(p.name for p in GOOD.iterdir()))
def test_readable_variants_read_to_the_reference_ship(name):
    """BOM, semicolons with decimal commas, UTF-16 tabs, blank rows and columns, XLSX, ODS,
    JSON with units, YAML: the same numbers as the reference (to rounding)."""
    (v,) = read_vessels(GOOD / name)
    assert v.name == REFERENCE.name and v.system == REFERENCE.system
    for field, (kind, _, _) in FIELDS.items():
        if kind == "text":
            continue
        got, want = v.fields()[field], REFERENCE.fields()[field]
        if field in ("wave_height",) or want is None:
            assert got == want or (field == "wave_height" and got == 1.0)
            continue
        assert type(got) is float, field  # whole-number cells are floats at the boundary
        assert math.isclose(got, want, rel_tol=4e-16), (field, got, want)


def test_whole_numbers_do_not_change_the_arithmetic(tmp_path):
    """936 and 936.0, as text and as workbook integers, give bit-identical dimensionless parameters."""
    from stabilizer.vessel import map_vessel
    text = (GOOD / "lf_only.csv").read_text()
    floats = tmp_path / "floats.csv"
    floats.write_text(text.replace(",936,", ",936.0,").replace(",12655,", ",12655.0,").replace(",163,", ",163.0,"))
    maps = [map_vessel(read_vessels(p)[0], "paper") for p in (GOOD / "lf_only.csv", floats, GOOD / "ship.xlsx")]
    for m in maps[1:]:
        assert (m.mu, m.alpha, m.eps, m.kappa0, m.GM) == (maps[0].mu, maps[0].alpha, maps[0].eps, maps[0].kappa0,
                                                          maps[0].GM)


def _fleet(tmp_path):
    header = (GOOD / "lf_only.csv").read_text().splitlines()[0]
    row = (GOOD / "lf_only.csv").read_text().splitlines()[1]
    rows = [row.replace("U-tank ship (paper 3.1)", "a"), row.replace("U-tank ship (paper 3.1)", "b").replace(
        ",4.42,", ",3.00,"), row.replace("U-tank ship (paper 3.1)", "c"),
        row.replace("U-tank ship (paper 3.1)", "d").replace(",8.63,", ",eight,")]
    path = tmp_path / "fleet.csv"
    path.write_text("\n".join([header] + rows) + "\n")
    return path


def test_skip_invalid_keeps_the_valid_rows_and_lists_the_others(capsys, tmp_path):
    path = _fleet(tmp_path)
    code, out, err = run(capsys, "map", path)
    assert code == 2 and len(err.strip().splitlines()) == 2
    code, out, err = run(capsys, "map", path, "--skip-invalid", "--json")
    assert code == 0
    doc = json.loads(out)
    assert [v["name"] for v in doc["vessels"]] == ["a", "c"]
    assert [(b["row"], b["name"]) for b in doc["invalid"]] == [(3, "b"), (5, "d")]
    assert "KM must exceed KG" in doc["invalid"][0]["problems"][0]
    assert err.count("warning: row left out") == 2 and "Traceback" not in err


def test_skip_invalid_with_no_valid_row_is_still_an_error(capsys):
    code, out, err = run(capsys, "map", BAD / "many_problems.csv", "--skip-invalid")
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 3


def test_unreadable_file_for_real():
    """A file without read permission, read by an unprivileged user. Root reads anything, so
    as root a forked child drops to uid 65534 first (the modules are already imported) and
    reports the error lines through a pipe."""
    directory = tempfile.mkdtemp(prefix="stabilizer-locked-")
    path = Path(directory) / "locked.csv"
    try:
        os.chmod(directory, 0o755)
        path.write_bytes((GOOD / "lf_only.csv").read_bytes())
        os.chmod(path, 0)
        read_end, write_end = os.pipe()
        pid = os.fork()
        if pid == 0:  # the child: never return into pytest
            try:
                os.close(read_end)
                if os.geteuid() == 0:
                    os.setgroups([])
                    os.setgid(65534)
                    os.setuid(65534)
                try:
                    load_vessels(path)
                    message = "read without error"
                except InputError as exc:
                    message = str(exc)
                os.write(write_end, message.encode())
            finally:
                os._exit(0)
        os.close(write_end)
        with os.fdopen(read_end, "rb") as pipe:
            message = pipe.read().decode()
        os.waitpid(pid, 0)
        assert message == f"{path}: cannot be read: Permission denied (is it open in another program, or are its " \
                          "permissions too strict?)"
    finally:
        if path.exists():
            os.chmod(path, 0o644)
            path.unlink()
        os.rmdir(directory)
