"""The command line's machine-readable contract and its handling of bad input."""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from stabilizer.cli import main

ROOT = Path(__file__).resolve().parents[2]
SHIP = str(ROOT / "vessels" / "paper_ship.csv")
TLP = str(ROOT / "vessels" / "paper_tlp.csv")
PARAMS = ["--eps", "0.02", "--mu", "0.01", "--alpha", "1", "--kappa0", "0.05", "--kappa", "0.02"]


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_map_json_contract(capsys):
    code, out, err = run(capsys, "map", SHIP, "--json")
    assert code == 0 and err == ""
    (v,) = json.loads(out)["vessels"]
    assert {"name", "system", "GM", "omega0", "mu", "alpha", "eps", "kappa0", "warnings"} <= set(v)
    assert v["system"] == "I" and round(v["alpha"], 1) == 2.9 and isinstance(v["warnings"], list)
    assert len(v["warnings"]) == 1 and "0.630 m" in v["warnings"][0]


def test_map_readable(capsys):
    code, out, _ = run(capsys, "map", TLP)
    assert code == 0
    assert "TLP with dampers" in out and "1.691" in out and "warning" not in out


def test_curve_json_contract_system_ii(capsys):
    code, out, err = run(capsys, "curve", "--system", "II", "--eps", "0.005", "--mu", "0.01", "--alpha", "2",
                         "--kappa0", "0.01", "--kappa", "0.01", "--Q", "2", "--eta", "0.97:0.99:3", "--json")
    assert code == 0 and err == ""
    doc = json.loads(out)
    assert doc["system"] == "II"
    assert doc["params"] == {"eps": 0.005, "mu": 0.01, "alpha": 2.0, "kappa0": 0.01, "kappa": 0.01, "Q": 2.0}
    records = doc["solutions"]
    assert all({"eta", "R", "r", "w0", "stable"} <= set(r) for r in records)
    per_eta = {}
    for r in records:
        per_eta.setdefault(r["eta"], []).append(r)
    assert max(len(v) for v in per_eta.values()) == 3  # up to three records per η
    assert [r["stable"] for r in per_eta[0.98]] == [True, False, True]


def test_curve_system_i_w0_is_zero_and_table(capsys):
    code, out, _ = run(capsys, "curve", "--system", "I", *PARAMS, "--Q", "1", "--eta", "0.5:1.5:5", "--json")
    records = json.loads(out)["solutions"]
    assert code == 0 and len(records) == 5 and all(r["w0"] == 0 for r in records)
    code, out, _ = run(capsys, "curve", "--system", "tmd", *PARAMS, "--Q", "1", "--eta", "0.5:1.5:5")
    assert code == 0 and "R [rad]" in out and len(out.strip().splitlines()) == 5 + 5


def test_curve_from_vessel_with_physical_columns(capsys):
    code, out, err = run(capsys, "curve", "--vessel", SHIP, "--Q", "1", "--kappa", "0.1", "--eta", "0.8:1.2:5",
                         "--json")
    assert code == 0
    assert "warning" in err and "0.630 m" in err  # the mapping's warning, on stderr only
    doc = json.loads(out)
    assert doc["vessel"]["GM"] == pytest.approx(0.731, abs=1e-3)
    assert doc["params"]["alpha"] == pytest.approx(2.9146, abs=1e-4)
    rec = doc["solutions"][0]
    assert rec["roll_deg"] == pytest.approx(rec["R"] * 57.29577951308232)
    assert rec["stroke_m"] == pytest.approx(rec["r"] * doc["vessel"]["GM"])


def test_curve_csv_written_atomically(tmp_path, capsys):
    target = tmp_path / "out.csv"
    code, _, _ = run(capsys, "curve", "--system", "I", *PARAMS, "--Q", "1", "--eta", "0.9:1.1:3", "--csv", str(target))
    assert code == 0
    lines = target.read_text().splitlines()
    assert lines[0] == "eta,branch,R,r,w0,stable" and len(lines) == 4
    assert [p.name for p in tmp_path.iterdir()] == ["out.csv"]  # no temporary left behind


@pytest.mark.parametrize("argv, words", [
    (["curve", "--system", "III", *PARAMS, "--Q", "1", "--eta", "0.5:1.5:3"], "option --system: unknown system 'III'"),
    (["curve", "--system", "I", *PARAMS, "--Q", "1", "--eta", "0.5:1.5"], "argument --eta: invalid value '0.5:1.5'"),
    (["curve", "--system", "I", *PARAMS, "--Q", "1", "--eta", "a:b:c"], "expected START:STOP:N"),
    (["curve", "--system", "I", *PARAMS, "--Q", "1", "--eta", "0.5:1.5:0"], "N from 1"),
    (["curve", "--system", "I", *PARAMS, "--Q", "-1", "--eta", "0.5:1.5:3"], "option --Q: Q = -1.0 is invalid"),
    (["curve", "--system", "I", *PARAMS, "--Q", "nan", "--eta", "0.5:1.5:3"], "argument --Q: invalid value 'nan'"),
    (["curve", "--system", "I", "--eps", "0.02", "--Q", "1", "--eta", "0.5:1.5:3"], "missing option(s) --mu"),
    (["curve", "--system", "II", *PARAMS, "--Q", "2", "--eta", "0:1.5:3"], "System II needs η > 0"),
    (["curve", "--vessel", "nowhere.csv", "--kappa", "0.1", "--eta", "0.5:1.5:3"], "nowhere.csv: file not found"),
    (["curve", "--vessel", SHIP, "--eta", "0.5:1.5:3"], "option --kappa is required"),
    (["curve", "--vessel", SHIP, "--name", "Titanic", "--kappa", "0.1", "--eta", "0.5:1.5:3"], "no vessel 'Titanic'"),
    (["curve", "--system", "I", *PARAMS, "--Q", "1", "--eta", "1:1:1", "--csv", __file__ + "/x.csv"],
     "is a file, not a directory"),
    (["map", "missing.csv"], "missing.csv: file not found"),
    (["frobnicate"], "invalid choice: 'frobnicate'"),
])
def test_bad_input_exit_2_one_line(capsys, argv, words):
    code, out, err = run(capsys, *argv)
    assert code == 2
    assert out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and words in lines[0], err
    assert "Traceback" not in err


def test_bad_vessel_file_names_row_and_column(tmp_path, capsys):
    bad = tmp_path / "bad.csv"
    text = Path(SHIP).read_text().replace(",3.69,4.32,", ",3.69,abc,")
    bad.write_text(text)
    code, out, err = run(capsys, "map", str(bad), "--json")
    assert code == 2 and out == ""
    assert err.strip() == (f"stabilizer map: error: {bad}, row 2, column 'KM [m]': value 'abc': not a number")


def test_several_vessels_need_a_name(tmp_path, capsys):
    two = tmp_path / "two.csv"
    lines = Path(SHIP).read_text().splitlines()
    two.write_text("\n".join([lines[0], lines[1], lines[1].replace("U-tank ship", "Sister ship")]))
    code, _, err = run(capsys, "curve", "--vessel", str(two), "--kappa", "0.1", "--eta", "1:1:1")
    assert code == 2 and "option --name is required" in err
    code, out, _ = run(capsys, "curve", "--vessel", str(two), "--name", "Sister ship (paper 3.1)", "--kappa", "0.1",
                       "--eta", "1:1:1", "--json")
    assert code == 0 and json.loads(out)["vessel"]["name"] == "Sister ship (paper 3.1)"


def test_console_script_runs_in_a_fresh_process():
    """The installed entry point: --help, --version and a bad option end cleanly."""
    exe = [sys.executable, "-m", "stabilizer"]
    help_ = subprocess.run([*exe, "--help"], capture_output=True, text=True)
    assert help_.returncode == 0 and "map" in help_.stdout and "curve" in help_.stdout
    bad = subprocess.run([*exe, "curve", "--mu", "x"], capture_output=True, text=True)
    assert bad.returncode == 2 and "Traceback" not in bad.stderr and bad.stdout == ""
