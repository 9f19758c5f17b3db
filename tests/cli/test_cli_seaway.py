"""``stabilizer seaway`` and ``tune --objective rms``: contracts and bad input."""

import json
import math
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
    (["seaway", SHIP], "no sea state for row 2 ('U-tank ship (paper 3.1)'): give --spectrum, --hs and --tp"),
    (["seaway", SHIP, "--spectrum", "pm"], "option --spectrum pm: give --hs and --tp (or --scatter) with it"),
    (["seaway", SHIP, "--hs", "2", "--tp", "8"], "option --spectrum is required with --hs"),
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


def test_seaway_uses_each_rows_own_sea_state(capsys, tmp_path):
    """Without sea-state options every row is assessed in its own sea state (its spectrum, Hs,
    Tp columns): the same numbers as giving that sea state on the command line."""
    header, row = Path(SHIP).read_text().splitlines()[:2]
    sister = "Sister" + row[row.index(","):]
    path = tmp_path / "own.csv"
    path.write_text(f"{header},spectrum,Hs [m],Tp [s]\n{row},jonswap,2,8.63\n{sister},pm,3,10\n")
    code, out, _ = run(capsys, "seaway", str(path), "--json")
    assert code == 0
    doc = json.loads(out)
    assert doc["spectrum"] is None and doc["sea_states"] == "each row's own"
    own = (["jonswap", "--hs", "2", "--tp", "8.63"], ["pm", "--hs", "3", "--tp", "10"])
    for v, options in zip(doc["vessels"], own):
        assert v["sea_state"]["spectrum"] == options[0]
        code, one, _ = run(capsys, "seaway", str(path), "--name", v["name"], "--spectrum", *options, "--json")
        (expected,) = json.loads(one)["vessels"]
        for case in ("bare", "tuned", "minimax"):
            assert v[case]["sigma_roll_deg"] == pytest.approx(expected[case]["sigma_roll_deg"], rel=1e-12)
    code, text, _ = run(capsys, "seaway", str(path))
    assert "PM sea state: Hs = 3 m, Tp = 10 s (the row's own)" in text


SCATTER = str(ROOT / "examples" / "scatter_north_atlantic_sample.csv")
BOTH = str(ROOT / "vessels" / "paper_vessels.csv")


def test_seaway_scatter_json_contract(capsys):
    code, out, err = run(capsys, "seaway", BOTH, "--spectrum", "jonswap", "--scatter", SCATTER, "--json")
    assert code == 0
    doc = json.loads(out)
    assert doc["scatter"] == SCATTER and doc["spectrum"] == "jonswap"
    assert [s["name"] for s in doc["skipped"]] == ["TLP with dampers (paper 3.2)"]  # System II: no linear statistics
    assert "skipped" in err
    (v,) = doc["vessels"]
    assert len(v["sea_states"]) == 17
    assert sum(s["probability"] for s in v["sea_states"]) == pytest.approx(1.0, abs=1e-12)
    s = v["summary"]
    assert s["bare"]["p_pass"] < s["minimax"]["p_pass"] <= s["tuned"]["p_pass"] <= 1.0
    assert v["designs"]["tuned"]["status"] == "optimal"


def test_seaway_scatter_text(capsys):
    code, out, _ = run(capsys, "seaway", SHIP, "--spectrum", "jonswap", "--scatter", SCATTER)
    assert code == 0
    assert "over 17 sea states" in out and "passes with probability" in out and "tuned over the diagram" in out


def test_tune_rms_over_a_scatter_diagram(capsys):
    code, out, _ = run(capsys, "tune", SHIP, "--objective", "rms", "--spectrum", "jonswap", "--scatter", SCATTER,
                       "--json")
    assert code == 0
    (row,) = json.loads(out)["vessels"]
    assert row["objective"] == "rms" and row["status"] == "optimal"
    code, seaway_out, _ = run(capsys, "seaway", SHIP, "--spectrum", "jonswap", "--scatter", SCATTER, "--json")
    tuned = json.loads(seaway_out)["vessels"][0]["designs"]["tuned"]
    assert row["Q"] == pytest.approx(tuned["Q"], rel=1e-6) and row["kappa"] == pytest.approx(tuned["kappa"], rel=1e-6)


@pytest.mark.parametrize("argv, words", [
    (["seaway", SHIP, "--spectrum", "jonswap", "--scatter", SCATTER, "--hs", "2"],
     "option --scatter: the scatter diagram replaces --hs"),
    (["seaway", SHIP, "--spectrum", "jonswap", "--scatter", SCATTER, "--linearity", "2,4"],
     "option --linearity: the linearity table is for one sea state"),
    (["seaway", str(ROOT / "vessels" / "paper_tlp.csv"), "--spectrum", "jonswap", "--scatter", SCATTER],
     "has only System II"),
    (["seaway", SHIP, "--spectrum", "jonswap", "--scatter", "missing.csv"], "missing.csv: file not found"),
    (["tune", SHIP, "--scatter", SCATTER], "option --scatter: a scatter diagram is used by --objective rms only"),
    (["tune", SHIP, "--objective", "rms", "--spectrum", "white", "--scatter", SCATTER],
     "option --scatter: a scatter diagram needs a wave spectrum"),
])
def test_scatter_bad_input_exit_2(capsys, argv, words):
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == "" and "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and words in lines[0], err


def test_scatter_file_errors_are_located(capsys, tmp_path):
    bad = tmp_path / "scatter.csv"
    bad.write_text("Hs \\ Tp,8,10\n1,0.5,lots\n", encoding="utf-8")
    code, out, err = run(capsys, "seaway", SHIP, "--spectrum", "jonswap", "--scatter", str(bad))
    assert code == 2 and out == "" and "Traceback" not in err
    assert f"{bad}, row 2, column 'column 3': value 'lots'" in err


def test_seaway_equivalent_linearisation(capsys):
    """--equivalent adds the equivalent linearisation's statistics per case: the library's σ,
    below the linear σ for the bare vessel in a steep sea (the pendulum softens)."""
    from stabilizer.io import read_vessels
    from stabilizer.vessel import vessel_excitation
    from stabilizer.analysis.nonlinear.equivalent import equivalent_linearisation
    from stabilizer.waves.spectra import Seaway
    from stabilizer.vessel import map_vessel
    code, out, _ = run(capsys, "seaway", SHIP, "--spectrum", "jonswap", "--hs", "6", "--tp", "8.63", "--equivalent",
                       "--json")
    assert code == 0
    (v,) = json.loads(out)["vessels"]
    assert v["method"] == "linear and equivalent linearisation"
    el = v["bare"]["equivalent_linearisation"]
    assert el["converged"] and el["stable"] and el["sigma_roll_deg"] < 0.95 * v["bare"]["sigma_roll_deg"]
    m = map_vessel(read_vessels(SHIP)[0], "paper")
    bare = m.params(Q=1.0, kappa=0.1).replace(mu=0.0)
    direct = equivalent_linearisation("I", bare, vessel_excitation(m, Seaway("jonswap", 6.0, 8.63)))
    assert el["sigma_roll_deg"] == pytest.approx(math.degrees(direct.sigma_phi), rel=1e-12)
    code, text, _ = run(capsys, "seaway", SHIP, "--spectrum", "jonswap", "--hs", "6", "--tp", "8.63", "--equivalent")
    assert "equivalent linearisation: σ = 22.52°" in text


def test_rms_tuning_uses_each_rows_own_sea_state(capsys, tmp_path):
    """`tune FILE --objective rms` without sea-state options tunes every row for its own sea
    state: the same absorber as `seaway` tunes for that row."""
    header, row = Path(SHIP).read_text().splitlines()[:2]
    path = tmp_path / "own.csv"
    path.write_text(f"{header},spectrum,Hs [m],Tp [s]\n{row},pm,3,10\n")
    code, out, _ = run(capsys, "tune", str(path), "--objective", "rms", "--json")
    assert code == 0
    (tuned,) = json.loads(out)["vessels"]
    assert tuned["sea_state"] == {"spectrum": "pm", "hs": 3.0, "tp": 10.0, "gamma": None}
    code, out, _ = run(capsys, "seaway", str(path), "--json")
    design = json.loads(out)["vessels"][0]["designs"]["tuned"]
    assert tuned["Q"] == pytest.approx(design["Q"], rel=1e-6) and tuned["kappa"] == pytest.approx(design["kappa"], rel=1e-6)
    code, out, err = run(capsys, "tune", SHIP, "--objective", "rms")
    assert code == 2 and "stabilizer tune: error:" in err and "no sea state for row 2" in err
    code, out, err = run(capsys, "tune", SHIP, "--objective", "rms", "--hs", "2", "--tp", "8")
    assert code == 2 and "option --spectrum is required with --hs" in err


def test_design_refuses_a_scatter_diagram_with_the_alternative(tmp_path, capsys):
    """The design report assesses one sea state: a scatter diagram is refused up front (exit 2, nothing
    written), naming the command that assesses it (it crashed before)."""
    from stabilizer.cli import main

    root = Path(__file__).parents[2]
    code = main(["design", str(root / "vessels" / "trawler.csv"), "--spectrum", "jonswap", "--scatter",
                 str(root / "examples" / "scatter_north_atlantic_sample.csv"), "--out", str(tmp_path / "r"), "--no-pdf"])
    err = capsys.readouterr().err
    assert code == 2 and "option --scatter" in err and "stabilizer seaway" in err and "Traceback" not in err
    assert not list(tmp_path.iterdir())
