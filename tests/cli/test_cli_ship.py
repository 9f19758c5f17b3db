"""The ship-consistent model on the command line (issue: ship-consistent dynamics): model choice,
the GM loss and its limit, the least-mass search, warnings that name their model, and the paper
model reproducing the numbers the tool gave before the ship model existed."""

import json
import math
from pathlib import Path

import pytest

from stabilizer.cli import main
from stabilizer.io import read_vessels
from stabilizer.models import SHIP_I
from stabilizer.pipelines.design import tune_vessel
from stabilizer.vessel import map_vessel
from stabilizer.pipelines.spec import DesignSpec

ROOT = Path(__file__).resolve().parents[2]
SHIP = str(ROOT / "vessels" / "paper_ship.csv")
BOTH = str(ROOT / "vessels" / "paper_vessels.csv")
SHIPS = str(ROOT / "vessels" / "ships.csv")
GOLDEN = ROOT / "tests" / "data" / "paper_model"
PARAMS = ["--system", "I", "--eps", "0.012", "--mu", "0.00375", "--alpha", "-0.1667", "--kappa0", "0.08",
          "--kappa", "0.3", "--Q", "1"]


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def numbers_equal(old, new, path=""):
    """Every number and string of ``old`` is in ``new`` (new keys may be added; warnings may grow; a
    certificate may only get stronger: the same lower bounds, and an upper bound proven where there
    was none — System II's exact-arithmetic proof came after the golden files)."""
    if path.endswith("/certificate"):
        for key in ("R", "r"):
            assert new[key][0] == pytest.approx(old[key][0], rel=1e-9), f"{path}/{key}"
            if old[key][1] is not None:
                assert new[key][1] == pytest.approx(old[key][1], rel=1e-9), f"{path}/{key}"
            elif new[key][1] is not None:
                assert new[key][0] <= new[key][1] <= new[key][0] * (1 + 1e-9), f"{path}/{key}"
        assert new["certified"] or not old["certified"], path
        return
    if isinstance(old, dict):
        for key, value in old.items():
            assert key in new, f"{path}/{key} is gone"
            numbers_equal(value, new[key], f"{path}/{key}")
    elif isinstance(old, list) and path.endswith("warnings"):
        assert set(old) <= set(new), path
    elif isinstance(old, list):
        assert len(old) == len(new), path
        for i, (a, b) in enumerate(zip(old, new)):
            numbers_equal(a, b, f"{path}[{i}]")
    elif isinstance(old, float) and isinstance(new, float):
        assert new == pytest.approx(old, rel=1e-9, abs=1e-300), path
    else:
        assert old == new, path


@pytest.mark.parametrize("name, argv", [
    ("map", ["map", BOTH]),
    ("tune", ["tune", BOTH]),
    ("tune_alpha", ["tune", SHIP, "--vary", "Q,kappa,alpha"]),
    ("seaway", ["seaway", SHIP, "--spectrum", "jonswap", "--hs", "2", "--tp", "8.63"]),
    ("curve", ["curve", "--vessel", SHIP, "--kappa", "0.1", "--Q", "1", "--eta", "0.8:1.2:9"]),
])
def test_model_paper_reproduces_the_numbers_before_the_ship_model(capsys, name, argv):
    """``--model paper`` gives every number the tool gave at commit 9ebbeef (tests/data/paper_model)."""
    code, out, _ = run(capsys, *argv, "--model", "paper", "--json")
    assert code == 0
    numbers_equal(json.loads((GOLDEN / f"{name}.json").read_text()), json.loads(out))


def test_vessel_rows_default_to_the_ship_model_and_map_says_so(capsys):
    code, out, _ = run(capsys, "map", BOTH, "--json")
    ship, tlp = json.loads(out)["vessels"]
    assert code == 0 and ship["model"] == "ship" and tlp["model"] == "ship"
    # gm_source = period: I, GM and T0 agree, so j = I/(M GM²) of the data
    v = read_vessels(SHIP)[0].vessel
    assert ship["inertia_ratio"] == pytest.approx(v.roll_inertia / (v.displacement * v.GM**2), rel=1e-12)
    assert ship["inertia_ratio"] == pytest.approx(25.3, abs=0.05)  # the paper's ship: j ≈ 25 (issue)


def test_disagreeing_inertia_names_what_defines_omega0_and_j(capsys, tmp_path):
    """With gm_source = hydrostatic and a roll_inertia that disagrees with GM and T0, the ship model
    takes ω0 from the period and GM from KM − KG (j = g/(GM ω0²)) and says so; the paper model keeps
    its GM warning only."""
    text = Path(SHIP).read_text().replace(",period,", ",hydrostatic,")
    path = tmp_path / "hydro.csv"
    path.write_text(text)
    code, out, _ = run(capsys, "map", str(path), "--json")
    (row,) = json.loads(out)["vessels"]
    v = read_vessels(path)[0].vessel
    assert row["inertia_ratio"] == pytest.approx(9.80665 / (v.GM * v.omega0**2), rel=1e-12)
    assert any(w.startswith("ship model: ω0 from roll_period") and "is not used" in w for w in row["warnings"])
    code, out, _ = run(capsys, "map", str(path), "--model", "paper", "--json")
    (row,) = json.loads(out)["vessels"]
    assert not any("ship model" in w for w in row["warnings"]) and any("GM = KM − KG" in w for w in row["warnings"])


def test_parameter_mode_defaults_to_the_paper_and_takes_the_ship_with_an_inertia_ratio(capsys):
    code, out, _ = run(capsys, "tune", *PARAMS, "--json")
    assert code == 0 and json.loads(out)["model"] == "paper"
    code, out, _ = run(capsys, "tune", *PARAMS, "--model", "ship", "--inertia-ratio", "40", "--json")
    doc = json.loads(out)
    assert code == 0 and doc["model"] == "ship" and doc["status"] == "optimal"
    assert doc["gm_loss"] == pytest.approx(0.00375 * 40 / doc["Q"] ** 2, rel=1e-12)
    # the issue's realistic vessels (j = 39–50, μj = 0.15): Q 0.982–0.985, κ 0.48–0.50
    assert 0.98 < doc["Q"] < 0.99 and 0.47 < doc["kappa"] < 0.51
    code, _, err = run(capsys, "tune", *PARAMS, "--model", "ship")
    assert code == 2 and "--inertia-ratio" in err and "Traceback" not in err


def test_bad_model_option_is_one_line_exit_2(capsys):
    code, _, err = run(capsys, "map", SHIP, "--model", "lagrange")
    assert code == 2 and "option --model" in err and "valid are paper, ship" in err
    assert len(err.strip().splitlines()) == 1


def test_gm_loss_limit_is_a_constraint_and_is_reported(capsys):
    """--gm-loss-max bounds μj/Q² in the NLP: the design meets it (active here), reports it, and its
    fluid GM is GM·(1 − loss)."""
    code, out, _ = run(capsys, "tune", *PARAMS, "--model", "ship", "--inertia-ratio", "40", "--gm-loss-max", "0.12",
                       "--json")
    doc = json.loads(out)
    assert code == 0 and doc["status"] == "optimal"
    assert doc["gm_loss"] == pytest.approx(0.12, rel=1e-6) and doc["gm_loss"] <= 0.12 * (1 + 1e-6)
    free = tune_vessel(map_vessel(read_vessels(SHIP)[0]), DesignSpec(vary=("Q", "kappa")))
    assert free.gm_loss > 0.5  # the paper's ship: its whole tank water as the moving mass


def test_gm_loss_column_and_impossible_limit(capsys, tmp_path):
    lines = Path(SHIP).read_text().splitlines()
    path = tmp_path / "limited.csv"
    path.write_text(lines[0] + ",gm_loss_max [-]\n" + lines[1] + ",0.9\n")
    code, out, _ = run(capsys, "tune", str(path), "--json")
    (row,) = json.loads(out)["vessels"]
    assert code == 0 and row["physical"]["gm_loss"] <= 0.9 * (1 + 1e-6)
    path.write_text(lines[0] + ",gm_loss_max [-]\n" + lines[1] + ",1.5\n")
    code, _, err = run(capsys, "tune", str(path))
    assert code == 2 and "gm_loss_max" in err and "1.5" in err and "between 0 and 1" in err
    # Q and the mass fixed: a loss limit below μj/Q² cannot be met -> infeasible, exit 1
    code, out, err = run(capsys, "tune", *PARAMS, "--model", "ship", "--inertia-ratio", "40", "--vary", "kappa",
                         "--gm-loss-max", "0.05", "--json")
    assert code == 1 and json.loads(out)["status"] == "infeasible" and "GM loss ≤ 0.05" in json.loads(out)["message"]


def test_least_mass_that_meets_a_roll_target(capsys):
    """--vary Q,kappa,mass --roll-max 3: the least effective mass whose tuned peak roll is 3°; 1 % less
    mass, tuned, rolls more than 3° (an independent tuning at fixed mass)."""
    code, out, _ = run(capsys, "tune", SHIP, "--vary", "Q,kappa,mass", "--roll-max", "3", "--json")
    (row,) = json.loads(out)["vessels"]
    assert code == 0 and row["status"] == "optimal" and row["vary"] == ["Q", "kappa", "mu"]
    assert row["physical"]["roll_deg"] <= 3.0 * (1 + 1e-9)
    assert row["physical"]["absorber_mass"] == pytest.approx(row["mu"] * 936.0, rel=1e-12)
    m = map_vessel(read_vessels(SHIP)[0])
    lighter = m.params(Q=1.0, kappa=0.3).replace(mu=0.99 * row["mu"])
    from stabilizer.analysis.tuning import tune

    r = tune(SHIP_I, lighter, vary=("Q", "kappa"))
    assert r.status == "optimal" and math.degrees(r.certified_peak_R) > 3.0
    code, out, _ = run(capsys, "tune", SHIP, "--vary", "Q,kappa,mass", "--roll-max", "0.3", "--json")
    (row,) = json.loads(out)["vessels"]
    assert code == 1 and row["status"] == "infeasible" and "the best is" in row["message"]


def test_varying_the_mass_needs_a_target_or_a_limit_and_a_ship_model(capsys):
    code, _, err = run(capsys, "tune", SHIP, "--vary", "Q,kappa,mass")
    assert code == 2 and "--roll-max" in err and "--gm-loss-max" in err
    code, _, err = run(capsys, "tune", SHIP, "--vary", "Q,kappa,mass", "--roll-max", "3", "--model", "paper")
    assert code == 2 and "cannot vary 'mu' with System I" in err and "--model ship" in err


def test_an_infeasible_stroke_limit_gives_the_moment_balance_estimate(capsys):
    code, out, _ = run(capsys, "tune", SHIP, "--stroke-max", "0.01", "--json")
    (row,) = json.loads(out)["vessels"]
    assert code == 1 and row["status"] == "infeasible"
    assert "u ≈ M_w·H/(m·g)" in row["message"] and "needs about m ≈" in row["message"]


def test_warnings_say_which_model_they_hold_for(capsys):
    """The paper's 'an absorber near G has almost no effect' holds for the paper model only; the ship
    design of the paper's ship warns of its GM loss and of the coupled mode outside the band."""
    code, out, _ = run(capsys, "tune", SHIP, "--vary", "Q,kappa,alpha", "--json")
    (row,) = json.loads(out)["vessels"]
    model_warnings = [w for w in row["warnings"] if not w.startswith("GM = KM − KG")]
    assert model_warnings and all(w.startswith("ship model:") for w in model_warnings)
    assert any("costs" in w and "of GM" in w for w in model_warnings)
    assert any("outside the tuning band" in w and "--objective rms" in w for w in model_warnings)
    near_g = map_vessel(read_vessels(SHIP)[0].replace(absorber_KG=3.7), "paper").warnings
    assert any(w.startswith("paper model:") and "Figure 3" in w for w in near_g)
    assert not any("Figure 3" in w for w in map_vessel(read_vessels(SHIP)[0].replace(absorber_KG=3.7)).warnings)


def test_the_three_ships_recompute_the_issues_table(capsys):
    """vessels/ships.csv (j = 39–50, μj = 0.15): the ship model's Q 0.98–0.99 and κ 0.46–0.52 and its
    reduction against the bare vessel 65–85 %; the paper model's damping is several times lower."""
    code, out, _ = run(capsys, "tune", SHIPS, "--json")
    ship = json.loads(out)["vessels"]
    code_p, out, _ = run(capsys, "tune", SHIPS, "--model", "paper", "--json")
    paper = json.loads(out)["vessels"]
    assert code == 0 and code_p == 0 and len(ship) == 3
    for s, p in zip(ship, paper):
        assert 0.975 < s["Q"] < 0.99 and 0.44 < s["kappa"] < 0.53, s["name"]
        assert 65 < s["physical"]["reduction_bare"] < 85
        assert s["kappa"] / p["kappa"] > 2.5
        assert s["physical"]["gm_loss"] == pytest.approx(0.15 / s["Q"] ** 2, rel=1e-3)


def test_study_has_a_model_column(capsys, tmp_path):
    code, out, _ = run(capsys, "study", BOTH, "--out", str(tmp_path / "s"), "--workers", "1", "--quiet",
                       "--model", "paper", "--json")
    assert code == 0
    import csv

    rows = list(csv.DictReader(open(tmp_path / "s" / "results.csv", encoding="utf-8")))
    assert [r["model"] for r in rows] == ["paper", "paper"] and rows[0]["gm_loss"] != ""


def test_parameter_mode_warns_of_gm_loss_and_roll_outside_the_band(capsys):
    """A heavy tank from parameter values (μj = 0.8): the tuning says, in text and JSON, that it
    costs most of GM and that a coupled mode outside the band rolls more than the in-band peak."""
    argv = ["tune", "--system", "I", "--model", "ship", "--inertia-ratio", "40", "--eps", "0.01", "--mu", "0.02",
            "--alpha", "0", "--kappa0", "0.1", "--kappa", "0.3", "--Q", "1"]
    code, out, _ = run(capsys, *argv, "--json")
    doc = json.loads(out)
    assert code == 0 and doc["gm_loss"] > 0.5
    assert any(w.startswith("ship model:") and "of GM" in w for w in doc["warnings"])
    assert any("outside the tuning band" in w and "η = 0.3" in w for w in doc["warnings"])
    code, out, _ = run(capsys, *argv)
    assert code == 0 and "GM loss" in out and out.count("warning: ship model:") >= 2


def test_robust_design_warns_for_the_installed_tank(capsys, tmp_path):
    """The robust (shared) absorber gets the same design warnings as a single row, per condition."""
    import csv

    head, row = list(csv.reader(open(SHIP, encoding="utf-8")))[:2]
    light = list(row)
    light[0], light[2] = "paper ship light", str(float(row[2]) * 0.9)
    path = tmp_path / "two.csv"
    with open(path, "w", newline="", encoding="utf-8") as f:
        csv.writer(f).writerows([head, row, light])
    code, out, _ = run(capsys, "tune", str(path), "--robust", "--json")
    doc = json.loads(out)
    assert code in (0, 1) and doc["robust"] is not None
    conditions = doc["robust"]["conditions"]
    assert len(conditions) == 2 and all("warnings" in c for c in conditions)
    assert any(any("of GM" in w for w in c["warnings"]) for c in conditions)  # the paper ship's big tank


def test_a_parameter_the_model_does_not_have_is_refused(capsys):
    """--inertia-ratio belongs to the ship model: with the paper model it would be silently ignored."""
    code, _, err = run(capsys, "curve", *PARAMS, "--inertia-ratio", "40", "--eta", "1:1:1")
    assert code == 2 and "option --inertia-ratio" in err and "--model ship" in err and "Traceback" not in err
    code, _, err = run(capsys, "curve", "--vessel", SHIP, "--model", "paper", "--inertia-ratio", "40", "--kappa", "0.1",
                       "--eta", "1:1:1")
    assert code == 2 and "option --inertia-ratio" in err


def test_detuning_rows_say_when_the_detuned_tank_is_statically_unstable(capsys):
    """A design at the static limit (GM loss near 100 %): the Q − 5 % row is unstable (Q² < μj) and
    says so, in JSON and text."""
    argv = ["tune", "--system", "I", "--model", "ship", "--inertia-ratio", "40", "--eps", "0.01", "--mu", "0.024",
            "--alpha", "0", "--kappa0", "0.1", "--kappa", "0.3", "--Q", "0.985", "--vary", "kappa"]
    code, out, _ = run(capsys, *argv, "--json")
    rows = {r["case"]: r for r in json.loads(out)["detuning"]}
    assert rows["Q −5 %"]["stable"] is False and rows["tuned"]["stable"] is True
    assert all(r["certified"] for r in rows.values())
    _, out, _ = run(capsys, *argv)
    assert "statically unstable" in out


def test_study_reports_the_tuned_mass_when_it_is_varied(capsys, tmp_path):
    """--vary mass: the table's mu and absorber_mass_t are the tuned ones (mass_ratio stays the row's)."""
    trawler = str(ROOT / "vessels" / "trawler.csv")
    code, _, _ = run(capsys, "study", trawler, "--vary", "Q,kappa,mass", "--gm-loss-max", "0.1", "--out",
                     str(tmp_path / "s"), "--workers", "1", "--quiet")
    import csv

    (row,) = list(csv.DictReader(open(tmp_path / "s" / "results.csv", encoding="utf-8")))
    code_t, out, _ = run(capsys, "tune", trawler, "--vary", "Q,kappa,mass", "--gm-loss-max", "0.1", "--json")
    (tuned,) = json.loads(out)["vessels"]
    assert code == code_t == 0
    assert float(row["mu"]) == pytest.approx(tuned["mu"], rel=1e-9)
    assert float(row["mu"]) != pytest.approx(float(row["mass_ratio"]), rel=1e-3)
    assert float(row["absorber_mass_t"]) == pytest.approx(tuned["physical"]["absorber_mass"], rel=1e-9)


def test_a_robust_tuning_keeps_the_stroke_limit(capsys):
    """--stroke-max holds in every condition of the shared absorber, as for one row: a limit given is never
    dropped. Where it cannot be met the tuning says infeasible, and the certified strokes obey its constraint
    no worse than the unlimited design's."""
    code, out, _ = run(capsys, "tune", SHIPS, "--robust", "--json")
    free = json.loads(out)["robust"]
    code, out, _ = run(capsys, "tune", SHIPS, "--robust", "--stroke-max", "3", "--json")
    limited = json.loads(out)["robust"]
    strokes = [c["physical"]["stroke_max"] for c in limited["conditions"]]
    assert max(c["physical"]["stroke_max"] for c in free["conditions"]) > 3.0  # the limit binds
    assert limited["status"] in ("optimal", "acceptable") and max(strokes) <= 3.0 * (1 + 1e-6), strokes
    assert limited["certified_peak_R"] >= free["certified_peak_R"] * (1 - 1e-9)  # a limit costs roll, never gains


def test_a_robust_tank_refuses_a_stroke_limit(capsys):
    """A shared tank's limit is each condition's level in the tank: a stroke limit is refused, not dropped."""
    tanks = str(ROOT / "examples" / "trawler_utube_two_loadings.csv")
    code, _, err = run(capsys, "tune", tanks, "--robust", "--stroke-max", "0.3")
    assert code == 2 and "option --stroke-max: a robust tank design limits each condition's level" in err


def test_a_robust_design_over_different_ships_is_flagged(capsys, tmp_path):
    """One absorber for rows that are different hulls (beams of 10, 20 and 32 m) is flagged in the text, the
    JSON and every condition's warnings, and the design report does not make one by default; loading
    conditions of one hull are not flagged."""
    code, out, _ = run(capsys, "tune", SHIPS, "--robust", "--json")
    robust = json.loads(out)["robust"]
    assert "different hulls" in robust["different_hulls"]
    assert all(any("design each ship alone" in w for w in c["warnings"]) for c in robust["conditions"])
    code, out, _ = run(capsys, "tune", SHIPS, "--robust")
    assert "design each ship alone" in out
    code, out, _ = run(capsys, "design", SHIPS, "--out", str(tmp_path / "r"), "--no-pdf", "--no-nonlinear", "--json")
    assert json.loads((tmp_path / "r.json").read_text())["robust"] is None
    two = str(ROOT / "examples" / "trawler_utube_two_loadings.csv")
    code, out, _ = run(capsys, "tune", two, "--robust", "--json")
    assert json.loads(out)["robust"]["different_hulls"] is None
