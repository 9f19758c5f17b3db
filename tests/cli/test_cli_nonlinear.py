"""``stabilizer simulate``, ``periodic`` and ``validate``: contracts, files and bad input."""

import json

import pytest

from stabilizer.cli import main

FIG11 = ["--system", "I", "--eps", "0.02", "--mu", "0.01", "--alpha", "1", "--kappa0", "0.05", "--kappa", "0.02",
         "--Q", "1.1"]


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_simulate_json_contract(capsys):
    code, out, err = run(capsys, "simulate", *FIG11, "--eta", "0.9:1.0:3", "--sweep", "up", "--json")
    assert code == 0 and err == ""
    doc = json.loads(out)
    assert doc["system"] == "I" and doc["params"]["Q"] == 1.1 and doc["sweep"] == "up"
    for rec in doc["solutions"]:
        assert {"eta", "phi_max", "phi_min", "w_max", "w_min", "periodic"} <= set(rec)
        assert rec["periodic"] is True and rec["phi_max"] == pytest.approx(-rec["phi_min"], abs=1e-10)


def test_periodic_json_contract(capsys):
    code, out, _ = run(capsys, "periodic", *FIG11, "--eta", "0.9:1.1:5", "--json")
    assert code == 0
    sols = json.loads(out)["solutions"]
    assert len(sols) == 5
    for rec in sols:
        assert {"eta", "R", "w_max", "w_min", "w_mean", "stable", "floquet_max"} <= set(rec)
        assert rec["stable"] and rec["floquet_max"] < 1


def test_validate_writes_plot_and_table(capsys, tmp_path):
    out_dir = tmp_path / "fig11"
    code, out, _ = run(capsys, "validate", *FIG11, "--eta", "0.85:1.15:31", "--out", str(out_dir), "--json")
    assert code == 0
    doc = json.loads(out)
    models = [r["model"] for r in doc["summary"]]
    assert models == ["exact", "paper", "improved", "multiharmonic", "simulation"]
    names = sorted(p.name for p in out_dir.iterdir())
    assert names == ["comparison.csv", "comparison.png", "comparison.svg", "summary.csv"]
    header = (out_dir / "comparison.csv").read_text().splitlines()[0]
    assert header.startswith("eta,exact_R,") and "paper_R_error" in header


@pytest.mark.parametrize("argv, words", [
    (["simulate", *FIG11, "--eta", "0:1:3"], "simulated at η > 0"),
    (["simulate", *FIG11, "--eta", "0.9:1:3", "--sweep", "sideways"], "argument --sweep: invalid choice"),
    (["simulate", *FIG11, "--eta", "0.9:1:3", "--max-periods", "0"], "argument --max-periods: invalid value '0'"),
    (["periodic", "--system", "I", "--eps", "0.02", "--eta", "0.9:1:3"], "missing option(s) --mu"),
    (["validate", *FIG11, "--eta", "0.9:1:3", "--out", __file__ + "/x"], "option --out: "),
    (["simulate", *FIG11, "--eta", "0.9:1:3", "--csv", __file__ + "/x.csv"], "option --csv: "),
])
def test_bad_input_exit_2(capsys, argv, words):
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == "" and "Traceback" not in err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and words in lines[0], err
