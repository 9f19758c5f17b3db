"""``stabilizer seaway`` and ``tune --objective rms``: contracts and bad input."""

import json
from pathlib import Path

import pytest

from stabilizer.cli import main

ROOT = Path(__file__).resolve().parents[2]
SHIP = str(ROOT / "vessels" / "paper_ship.csv")


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_seaway_json_contract(capsys):
    code, out, _ = run(capsys, "seaway", SHIP, "--spectrum", "jonswap", "--hs", "2", "--tp", "8.63", "--json")
    assert code == 0
    doc = json.loads(out)
    assert doc["spectrum"] == "jonswap" and doc["hs"] == 2.0 and doc["tp"] == 8.63
    (v,) = doc["vessels"]
    for case in ("bare", "tuned", "minimax"):
        assert {"sigma_roll_deg", "significant_roll_deg", "mpm_roll_deg", "criterion_deg", "pass"} <= set(v[case])
    assert v["bare"]["pass"] is False and v["tuned"]["pass"] is True
    assert v["tuned"]["sigma_roll_deg"] < v["minimax"]["sigma_roll_deg"] < v["bare"]["sigma_roll_deg"]
    assert v["designs"]["bare"]["Q"] is None  # the bare vessel has no absorber


def test_seaway_text_shows_statistics_with_and_without_the_tank(capsys):
    code, out, _ = run(capsys, "seaway", SHIP, "--spectrum", "pm", "--hs", "2", "--tz", "7", "--angle", "15",
                       "--criterion", "naval vessel")
    assert code == 0
    assert "bare" in out and "tuned" in out and "FAIL" in out and "P(a roll amplitude > 15°)" in out
    assert "criterion naval vessel" in out


def test_tune_rms_with_a_vessel(capsys):
    code, out, _ = run(capsys, "tune", SHIP, "--objective", "rms", "--spectrum", "jonswap", "--hs", "2", "--tp",
                       "8.63", "--json")
    assert code == 0
    (row,) = json.loads(out)["vessels"]
    assert row["objective"] == "rms" and row["status"] == "optimal"


@pytest.mark.parametrize("argv, words", [
    (["seaway", SHIP, "--spectrum", "jonswap", "--tp", "8"], "option --hs is required"),
    (["seaway", SHIP, "--spectrum", "jonswap", "--hs", "2"], "one of the options --tp, --t1, --tz is required"),
    (["seaway", SHIP, "--spectrum", "jonswap", "--hs", "-2", "--tp", "8"], "option --hs: invalid value -2"),
    (["seaway", SHIP, "--spectrum", "jonswap", "--hs", "2", "--tp", "8", "--gamma", "30"], "option --gamma"),
    (["seaway", SHIP, "--spectrum", "sine", "--hs", "2", "--tp", "8"], "argument --spectrum: invalid choice"),
    (["seaway", SHIP, "--spectrum", "pm", "--hs", "2", "--tp", "8", "--criterion", "pirate"], "unknown criterion"),
    (["seaway", SHIP, "--spectrum", "pm", "--hs", "2", "--tp", "8", "--tz", "7"], "not allowed with argument"),
    (["tune", "--system", "I", "--eps", "0.02", "--mu", "0.01", "--alpha", "1", "--kappa0", "0.05", "--objective",
      "rms"], "option --spectrum is required"),
    (["tune", "--system", "I", "--eps", "0.02", "--mu", "0.01", "--alpha", "1", "--kappa0", "0.05", "--objective",
      "rms", "--spectrum", "pm", "--hs", "2", "--tp", "8"], "needs a VESSEL_FILE"),
])
def test_bad_input_exit_2(capsys, argv, words):
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == "" and "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and words in lines[0], err
