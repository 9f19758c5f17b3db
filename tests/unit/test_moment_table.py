"""A tabulated roll moment M(ω) (vessel column ``moment_table``): reading, validation, and the
excitation spectrum it gives (issue 5, "Source 1: a table of M(ω) in the vessel data")."""

import json
import math
from pathlib import Path

import numpy as np
import pytest

from stabilizer.cli import main
from stabilizer.errors import InputError
from stabilizer.io import read_vessels
from stabilizer.io.moments import read_moment_table
from stabilizer.analysis.irregular import linear_variance
from stabilizer.vessel import vessel_excitation
from stabilizer.waves.spectra import Seaway, tabulated_moment
from stabilizer.pipelines.study.cases import StudySettings, plan_cases
from stabilizer.vessel import map_vessel
ROOT = Path(__file__).resolve().parents[2]

SHIP_FILE = ROOT / "vessels" / "paper_ship.csv"
EXAMPLE = ROOT / "examples" / "ship_with_moment_table.csv"


def ship(**changes):
    (v,) = read_vessels(SHIP_FILE)
    return v.replace(**changes)


def wave_slope_table(v, lo=0.05, hi=8.0, n=200):
    """M(ω) = 2·wave_moment·(ω/ω0)², the default law, sampled densely (per metre of amplitude)."""
    omega = np.linspace(lo, hi, n) * v.omega0
    return tuple(omega), tuple(2.0 * v.wave_moment * (omega / v.omega0) ** 2)


def sigma(v, seaway, params=None):
    m = map_vessel(v, "paper")
    p = params or m.params(Q=1.0, kappa=0.3)
    return math.sqrt(linear_variance(v.system, p, vessel_excitation(m, seaway)))


SEA = Seaway("jonswap", 2.0, 8.63, 3.3)


# -- reading --------------------------------------------------------------------------------
def test_omega_frequency_and_period_columns_give_the_same_curve(tmp_path):
    """Three ways to write the frequency, and two moment units, read to one SI curve."""
    w = [0.4, 0.7, 1.0, 1.5]
    m = [113.1, 305.9, 515.6, 725.7]  # kN·m/m
    files = {
        "omega.csv": "omega [rad/s],moment [kN*m/m]\n" + "".join(f"{a},{b}\n" for a, b in zip(w, m)),
        "hz.csv": "frequency [Hz],moment [kNm/m]\n" + "".join(f"{a / (2 * math.pi)!r},{b}\n" for a, b in zip(w, m)),
        "period.csv": "period [s],moment [MN*m/m]\n" + "".join(f"{2 * math.pi / a!r},{b / 1e3!r}\n"
                                                               for a, b in zip(reversed(w), reversed(m))),
    }
    curves = []
    for name, text in files.items():
        (tmp_path / name).write_text(text)
        curves.append(read_moment_table(tmp_path / name))
    for omega, moment in curves:
        assert omega == pytest.approx(w, rel=1e-12)
        assert moment == pytest.approx([x * 1e3 for x in m], rel=1e-12)


def test_name_column_selects_the_vessels_rows(tmp_path):
    path = tmp_path / "fleet_rao.csv"
    path.write_text("name,omega [rad/s],moment [kN*m/m]\nA,0.5,100\nB,0.5,200\nA,1.0,300\nB,1.0,400\n")
    assert read_moment_table(path, vessel="B") == ((0.5, 1.0), (200e3, 400e3))
    with pytest.raises(InputError, match=r"no rows for vessel 'C' in the table's 'name' column \(names there: A, B\)"):
        read_moment_table(path, vessel="C")


@pytest.mark.parametrize("text, fragment", [
    ("omega [rad/s],moment [kN*m/m]\n0.5,100\n", "needs at least two frequencies; it has 1"),
    ("omega [rad/s],moment [kN*m/m]\n0.5,100\n0.5,120\n", "ω = 0.5 rad/s appears twice (rows 2 and 3)"),
    ("omega [rad/s],period [s],moment [kN*m/m]\n0.5,12,100\n1,6,120\n", "2 frequency columns (omega, period)"),
    ("omega [rad/s]\n0.5\n1.0\n", "missing column 'moment [kN*m/m]'"),
    ("frequency [rad/s],moment [kN*m/m]\n0.5,1\n1,2\n", "an angular frequency in a 'frequency' column"),
    ("omega [rad/s],moment [kN*m/m],phase [deg]\n0.5,1,0\n1,2,0\n", "unknown column in a moment table"),
    ("omega [rad/s],moment [kN*m/m]\n0.5,\n1,2\n", "row 2, column 'moment [kN*m/m]': empty cell"),
])
def test_bad_tables_are_located(tmp_path, text, fragment):
    path = tmp_path / "rao.csv"
    path.write_text(text)
    with pytest.raises(InputError) as info:
        read_moment_table(path)
    assert fragment in str(info.value) and str(path) in str(info.value)


def test_a_vessel_row_names_a_table_relative_to_its_own_file(tmp_path, capsys):
    """The reference resolves next to the vessel file, not the working directory; a bad table
    is reported at the vessel's cell and nothing is written."""
    sub = tmp_path / "data"
    sub.mkdir()
    header, row = SHIP_FILE.read_text().splitlines()[:2]
    (sub / "ships.csv").write_text(header + ",moment_table\n" + row + ",tables/rao.csv\n")
    (sub / "tables").mkdir()
    (sub / "tables" / "rao.csv").write_text("omega [rad/s],moment [kN*m/m]\n0.3,60\n0.7,300\n1.6,700\n")
    (v,) = read_vessels(sub / "ships.csv")
    assert v.moment_table.reference == "tables/rao.csv" and v.moment_table.curve == ((0.3, 0.7, 1.6), (60e3, 300e3, 700e3))
    (sub / "tables" / "rao.csv").write_text("omega [rad/s],moment [kN*m/m]\n0.3,-60\n0.7,300\n")
    out = tmp_path / "out.json"
    code = main(["design", str(sub / "ships.csv"), "--out", str(tmp_path / "r"), "--quiet"])
    err = capsys.readouterr().err
    assert code == 2 and "Traceback" not in err and not out.exists() and not list(tmp_path.glob("r.*"))
    assert "row 2, column 'moment_table': value 'tables/rao.csv': the moment table it names: " in err
    assert "rao.csv, row 2, column 'moment [kN*m/m]': the moment is an amplitude" in err


def test_vessel_validates_a_curve_given_directly():
    with pytest.raises(InputError, match="strictly increasing"):
        ship(moment_curve=((1.0, 0.5), (1.0, 2.0)))
    with pytest.raises(InputError, match="≥ 2"):
        ship(moment_curve=((1.0,), (1.0,)))
    with pytest.raises(InputError, match="must be ≥ 0"):
        ship(moment_curve=((0.5, 1.0), (1.0, -2.0)))
    with pytest.raises(InputError, match="was not read"):
        ship(moment_table="rao.csv")


# -- the excitation it gives ---------------------------------------------------------------
def test_tabulated_moment_interpolates_and_extends_by_wave_slope():
    w, m = (0.5, 1.0, 2.0), (10.0, 30.0, 20.0)
    got = tabulated_moment([0.25, 0.5, 0.75, 1.5, 2.0, 2.5], w, m)
    assert got == pytest.approx([10.0 * 0.25, 10.0, 20.0, 25.0, 20.0, 0.0], rel=1e-14)


def test_a_table_of_the_wave_slope_law_reproduces_the_default_sigma():
    """Two routes to σ_φ: the wave-slope scaling in closed form, and the same law tabulated
    (200 points, Δη = 0.04: linear interpolation raises M² by about (Δη/η)²/3 ≈ 5e-4 near resonance)."""
    v = ship()
    assert v.moment_table is None
    tabled = ship(moment_curve=wave_slope_table(v))
    for seaway in (SEA, Seaway("pm", 4.0, 12.0)):
        assert sigma(tabled, seaway) == pytest.approx(sigma(v, seaway), rel=1e-3)


def test_sigma_scales_with_the_table():
    """Linearity: a table c·M(ω) gives c·σ, whatever the shape."""
    (v,) = read_vessels(EXAMPLE)
    w, m = v.moment_table.curve
    doubled = v.replace(moment_curve=(w, tuple(2.5 * x for x in m)))
    assert sigma(doubled, SEA) == pytest.approx(2.5 * sigma(v, SEA), rel=1e-9)


def test_warnings_for_a_short_or_inconsistent_table():
    v = ship()
    short = map_vessel(ship(moment_curve=((0.9 * v.omega0, 1.2 * v.omega0), (2 * v.wave_moment,) * 2)), "paper")
    assert any("irregular-sea statistics need at least η = 0.5–2" in w for w in short.warnings)
    off = map_vessel(ship(moment_curve=((0.1, 5.0), (3 * v.wave_moment,) * 2)), "paper")
    assert any("M(ω0) = 489 kN·m" in w and "2·wave_moment = 326 kN·m/m" in w for w in off.warnings)
    assert not any("moment table" in w for w in map_vessel(ship(moment_curve=wave_slope_table(v)), "paper").warnings)


def test_seaway_cli_uses_the_table(capsys):
    """`stabilizer seaway` on the example ship with a table: the statistics are the library's
    with the table, differ from the wave-slope ones, and say where the moment came from."""
    args = ["seaway", "--spectrum", "jonswap", "--hs", "2", "--tp", "8.63", "--json"]
    assert main(args + [str(EXAMPLE)]) == 0
    with_table = json.loads(capsys.readouterr().out)["vessels"][0]
    assert main(args + [str(SHIP_FILE)]) == 0
    without = json.loads(capsys.readouterr().out)["vessels"][0]
    assert "tabulated M(ω) from ship_roll_moment.csv (24 points" in with_table["roll_moment"]
    assert "wave slope" in without["roll_moment"]
    (v,) = read_vessels(EXAMPLE)
    bare = map_vessel(v, "paper").params(Q=1.0, kappa=0.1).replace(mu=0.0)
    assert with_table["bare"]["sigma_roll_deg"] == pytest.approx(math.degrees(sigma(v, SEA, bare)), rel=1e-9)
    assert abs(with_table["bare"]["sigma_roll_deg"] / without["bare"]["sigma_roll_deg"] - 1) > 5e-3


def test_study_cases_depend_on_the_table():
    """A study's checkpoint key covers the table's values: changing M(ω) re-runs the case."""
    (v,) = read_vessels(EXAMPLE)
    w, m = v.moment_table.curve
    other = v.replace(moment_curve=(w, tuple(1.01 * x for x in m)))
    settings = StudySettings(objectives=("rms",), sea_states=(("jonswap", 2.0, 8.63, 3.3),))
    (a,), (b,) = (plan_cases([x], [2], settings, "test") for x in (v, other))
    assert a.key != b.key
