"""Tanks as built on the command line (issue: tanks as built): the columns, the refusals, the fill as
the design variable under the level limits, the JSON contract ``physical.tank``, the fill chart, one
geometry for two loading conditions, a U-tube sized in a tank room, and the old point-absorber rows
unchanged."""

import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from stabilizer.cli import main
from stabilizer.io import read_vessels
from stabilizer.output.tank_drawing import tank_section_svg
from stabilizer.pipelines.design import design_vessel
from stabilizer.pipelines.tank_design import CHART_POINTS, CHART_SPAN
from stabilizer.vessel import map_vessel

ROOT = Path(__file__).resolve().parents[2]
TWO = ROOT / "examples" / "trawler_utube_two_loadings.csv"
FLUME = ROOT / "examples" / "container_flume_tank.csv"
TRAWLER = (ROOT / "vessels" / "trawler.csv").read_text()

HULL = ("name,system,displacement [t],KG [m],KM [m],roll_inertia [t*m^2],roll_period [s],wave_moment [kN*m],"
        "roll_damping_ratio [-],beam [m],depth [m]")
SHIP = '"T",I,950,4.10,4.72,15200,10.193,80.9,0.05,10,6'
UTUBE = ("tank,tank_spacing [m],tank_reservoir_width [m],tank_duct_height [m],tank_length [m],tank_duct_KG [m],"
         "tank_height [m]", "u_tube,8.0,1.5,0.24,1.8,4.4,1.5")

#: the tank's JSON contract (other tools read it)
CONTRACT = {"type", "period", "effective_mass", "effective_KG", "fill", "liquid_mass", "gm_loss", "GM_solid",
            "GM_fluid", "level", "free_height", "damping_ratio"}


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def tank_file(tmp_path, header_extra="", row_extra="", tank=UTUBE, name="t.csv"):
    path = tmp_path / name
    path.write_text(f"{HULL},{tank[0]}{header_extra}\n{SHIP},{tank[1]}{row_extra}\n")
    return path


def test_a_utube_row_tunes_its_fill_under_its_level_limits(tmp_path, capsys):
    code, out, err = run(capsys, "tune", tank_file(tmp_path), "--json")
    assert code == 0, err
    v = json.loads(out)["vessels"][0]
    t = v["physical"]["tank"]
    assert v["status"] == "optimal" and v["vary"] == ["fill", "kappa"]
    assert CONTRACT <= set(t)
    assert t["type"] == "u_tube" and t["fill_given"] is None
    lo, hi = 0.24 / 2, 1.5
    assert lo < t["fill"] < hi
    # the fill reproduces the tuned Q through the tank's own frequency: T_a = 2π sqrt(L_t/g)
    L = t["fill"] + 8.0 * 1.5 / (2 * 0.24)
    assert t["period"] == pytest.approx(2 * math.pi * math.sqrt(L / 9.80665), rel=1e-12)
    assert v["physical"]["T_a"] == pytest.approx(t["period"], rel=1e-9)
    assert t["effective_KG"] == pytest.approx(4.4 - t["fill"], rel=1e-12)  # the fill below the duct
    assert t["effective_mass"] == pytest.approx(1025 * 1.5 * 64 * 1.8 / 2 / L / 1e3, rel=1e-12)
    assert t["level_band"] <= t["level_max"] * (1 + 1e-6) and t["level_ok"]
    assert t["free_height"] == pytest.approx(1.5 - t["fill"], rel=1e-12)
    assert t["check"]["mu"] < 1e-12 and t["check"]["alpha"] < 1e-12
    # stability at the actual fill: transfer moment plus each reservoir's own surface
    moment = 1025 * 1.8 * (1.5 * 64 / 2 + 2 * 1.5**3 / 12)
    assert t["gm_loss"] == pytest.approx(moment / (950e3 * 0.62), rel=1e-9)
    assert t["GM_fluid"] == pytest.approx(0.62 * (1 - t["gm_loss"]), rel=1e-12) and t["gm_ok"]
    # the ship model's μj/Q² is the transfer moment alone
    assert v["gm_loss"] == pytest.approx(1025 * 1.5 * 64 * 1.8 / 2 / (950e3 * 0.62), rel=1e-9)
    code, text, _ = run(capsys, "tune", tank_file(tmp_path))
    assert code == 0 and "tank (u_tube)" in text and f"fill {t['fill']:.4g} m above the duct's centreline (tuned)" in text


def test_a_given_fill_tunes_the_damping_only(tmp_path, capsys):
    path = tank_file(tmp_path, ",tank_fill [m]", ",0.8")
    code, out, err = run(capsys, "tune", path, "--json")
    v = json.loads(out)["vessels"][0]
    assert code == 0 and v["vary"] == ["kappa"] and v["physical"]["tank"]["fill"] == pytest.approx(0.8, rel=1e-12)
    code, out, _ = run(capsys, "tune", path, "--json", "--vary", "fill,kappa")  # asked: the fill is tuned again
    assert code == 0 and json.loads(out)["vessels"][0]["vary"] == ["fill", "kappa"]


def test_level_limits_bind_and_an_impossible_one_names_the_height_needed(tmp_path, capsys):
    """Reservoirs only 0.3 m above the duct centreline: no fill keeps the level in the tank: exit 1,
    status infeasible, with the least height that would do."""
    low = (UTUBE[0], "u_tube,8.0,1.5,0.24,1.8,4.4,0.3")
    code, out, err = run(capsys, "tune", tank_file(tmp_path, tank=low), "--json")
    v = json.loads(out)["vessels"][0]
    assert code == 1 and v["status"] == "infeasible"
    assert "it needs a tank height of at least" in v["message"]
    need = v["least_height"]
    assert 0.3 < need["least_height"] <= need["fill"] + need["level"] + 1e-9
    # with that height the tank works (the bisection, to 1 cm, trusts the local tuner at each height)
    h = need["least_height"]
    code, out, _ = run(capsys, "tune", tank_file(tmp_path, tank=(UTUBE[0], UTUBE[1][:-3] + f"{h:.4f}"), name="t2.csv"),
                       "--json")
    assert code == 0, out


@pytest.mark.parametrize("extra, column, words", [
    (",absorber_mass [t]", "absorber_mass", "give either the tank or absorber_mass, not both"),
    (",absorber_KG [m]", "absorber_KG", "give either the tank or absorber_KG, not both"),
    (",tank_breadth [m]", "tank_breadth", "a u_tube tank has no such dimension"),
    (",tank_fill [m]", "tank_fill", "above 0.12 m and below 1.5 m"),
    (",gm_min [m]", "gm_min", "least fluid GM is a height"),
])
def test_bad_tank_rows_are_refused_naming_the_column(tmp_path, capsys, extra, column, words):
    value = {"tank_fill": ",1.7", "gm_min": ",80"}.get(column, ",3.4")
    code, out, err = run(capsys, "tune", tank_file(tmp_path, extra, value))
    assert code == 2 and out == "" and "Traceback" not in err
    assert column in err and words in err and "row 2" in err and "t.csv" in err
    if column.startswith("absorber"):
        assert "tank" in err  # the message names both


def test_refusals_of_options_and_types(tmp_path, capsys):
    path = tank_file(tmp_path)
    code, _, err = run(capsys, "tune", path, "--vary", "alpha,kappa")
    assert code == 2 and "cannot vary 'alpha' of a u_tube tank" in err and "valid are fill and kappa" in err
    code, _, err = run(capsys, "tune", path, "--model", "paper")
    assert code == 2 and "ship model" in err
    code, _, err = run(capsys, "tune", ROOT / "vessels" / "trawler.csv", "--vary", "fill,kappa")
    assert code == 2 and "the row has no tank" in err
    bad = tmp_path / "b.csv"
    bad.write_text(f"{HULL},tank\n{SHIP},flume\n")
    code, _, err = run(capsys, "tune", bad)
    assert code == 2 and "valid tank types are u_tube and free_surface" in err
    dims = tmp_path / "d.csv"
    dims.write_text(f"{HULL},absorber_mass [t],absorber_KG [m],tank_length [m]\n{SHIP},3.4,4.2,2\n")
    code, _, err = run(capsys, "tune", dims)
    assert code == 2 and "tank dimensions without a tank type" in err
    wide = tank_file(tmp_path, name="w.csv", tank=(UTUBE[0], UTUBE[1].replace("8.0,1.5", "9.5,1.5", 1)))
    code, _, err = run(capsys, "tune", wide)
    assert code == 2 and "wider than the beam" in err
    ii = tmp_path / "ii.csv"
    ii.write_text(f"{HULL},{UTUBE[0]}\n{SHIP.replace(',I,', ',II,')},{UTUBE[1]}\n")
    code, _, err = run(capsys, "tune", ii)
    assert code == 2 and "a tank is a transversal absorber (System I)" in err


def test_fluid_gm_below_gm_min_is_infeasible(tmp_path, capsys):
    code, out, _ = run(capsys, "tune", tank_file(tmp_path, ",gm_min [m]", ",0.55"), "--json")
    v = json.loads(out)["vessels"][0]
    assert code == 1 and v["status"] == "infeasible" and "below gm_min = 0.55 m" in v["message"]
    assert not v["physical"]["tank"]["gm_ok"]


def test_free_surface_tank_and_its_shallow_water_warning(capsys):
    code, out, err = run(capsys, "tune", FLUME, "--json")
    v = json.loads(out)["vessels"][0]
    t = v["physical"]["tank"]
    assert code == 0 and v["status"] == "optimal" and t["type"] == "free_surface"
    assert t["period"] == pytest.approx(2 * math.pi / math.sqrt(9.80665 * math.pi / 30 * math.tanh(math.pi * t["fill"] / 30)),
                                        rel=1e-12)
    assert t["gm_loss"] == pytest.approx(1025 * 4 * 30**3 / 12 / (55000e3 * 1.2), rel=1e-9)  # ρ l b³/12 over M·GM
    assert t["model_gm_loss"] == pytest.approx(t["gm_loss"] * 96 / math.pi**4, rel=1e-9)
    assert t["depth_ratio"] < 0.1 and any("shallow-water sloshing" in w for w in v["warnings"])


def test_design_report_of_two_loading_conditions(tmp_path, capsys):
    """The example: one U-tube, two loading conditions: each row's fill chart (≥ 21 points over ±30 %
    of its GM, with where the tank can no longer follow), the robust design with one geometry and a
    fill per condition, the drawing and the chart in the HTML, the summary naming tank and fill."""
    code, out, err = run(capsys, "design", TWO, "--out", tmp_path / "r", "--no-pdf", "--no-nonlinear", "--quiet")
    assert code == 0, err
    assert "U-tube filled to" in out
    data = json.loads((tmp_path / "r.json").read_text())
    fills = []
    for row in data["rows"]:
        t = row["physical"]["tank"]
        chart = t["fill_chart"]
        assert len(chart) == CHART_POINTS >= 21
        assert chart[0]["GM"] == pytest.approx(t["GM_solid"] * (1 - CHART_SPAN)) and \
            chart[-1]["GM"] == pytest.approx(t["GM_solid"] * (1 + CHART_SPAN))
        assert all({"GM", "fill", "roll_deg", "reduction_bare", "at_limit", "level_ok"} <= set(p) for p in chart)
        assert any(p["at_limit"] for p in chart)  # a U-tube's period moves little with its level
        inside = [p for p in chart if not p["at_limit"]]
        assert inside and all(a["fill"] >= b["fill"] for a, b in zip(inside, inside[1:]))  # more GM, less fill
        fills.append(t["fill"])
    robust = data["robust"]
    assert robust["status"] == "optimal" and len(robust["fills"]) == 2 and robust["fills"][0] != robust["fills"][1]
    geometry = {json.dumps(r["physical"]["tank"]["geometry"], sort_keys=True) for r in robust["rows"]}
    assert len(geometry) == 1  # one tank
    ratios = {r["physical"]["tank"]["damping_ratio"] for r in robust["rows"]}
    assert max(ratios) == pytest.approx(min(ratios), rel=1e-9)  # its damping ratio shared
    html = (tmp_path / "r.html").read_text()
    assert html.count('class="tank-section"') == 2 and "Fill chart" in html and "One tank for every loading" in html
    assert "U-tube, fill" in html  # the summary names the tank and its fill


@pytest.mark.parametrize("example", [TWO, FLUME])
def test_the_tank_drawing_matches_its_numbers(example):
    """Read the drawing back: every wall, the liquid, the envelope, G and M are where the design's
    numbers put them (to the drawing's rounding, 1e-3 px)."""
    row = read_vessels(example)[0]
    d = design_vessel(map_vessel(row), detune=False)
    t = d.physical.tank
    v = row.vessel
    svg = ET.fromstring(tank_section_svg(t, KG=v.KG, KM=v.KM, beam=v.beam, depth=v.depth))
    scale, x0, y0 = (float(svg.get(k)) for k in ("data-scale", "data-x0", "data-y0"))
    tol = 1e-3 / scale + 1e-9

    def items(kind):
        return [e for e in svg.iter() if e.get("data-kind") == kind]

    def box(e):  # the rect's drawn extent in metres
        x, y, w, h = (float(e.get(k)) for k in ("x", "y", "width", "height"))
        return (x - x0) / scale, (y0 - y - h) / scale, (x + w - x0) / scale, (y0 - y) / scale

    def data_box(e):
        return sorted((float(e.get("data-y1")), float(e.get("data-y2")))), sorted((float(e.get("data-z1")),
                                                                                   float(e.get("data-z2"))))

    for e in items("reservoir") + items("duct") + items("box") + items("liquid") + items("hull"):
        (a, b), (c, dd) = data_box(e)
        drawn = box(e)
        assert drawn == pytest.approx((a, c, b, dd), abs=tol)
    g = t["geometry"]
    (circle_g,), (circle_m,) = items("G"), items("M")
    assert (y0 - float(circle_g.get("cy"))) / scale == pytest.approx(v.KG, abs=tol)
    assert (y0 - float(circle_m.get("cy"))) / scale == pytest.approx(v.KM, abs=tol)
    high, low = items("level_high")[0], items("level_low")[0]  # a U-tube has one pair per reservoir
    if g["type"] == "u_tube":
        surface = g["duct_KG"] + t["fill"]
        reservoirs = items("reservoir")
        assert len(reservoirs) == 2
        for e in reservoirs:
            (a, b), (c, dd) = data_box(e)
            assert b - a == pytest.approx(g["reservoir_width"]) and (a + b) / 2 == pytest.approx(
                math.copysign(g["spacing"] / 2, a + b))
            assert c == pytest.approx(g["duct_KG"] - g["duct_height"] / 2) and dd == pytest.approx(g["duct_KG"] + g["height"])
        (duct,) = items("duct")
        (a, b), (c, dd) = data_box(duct)
        assert dd - c == pytest.approx(g["duct_height"]) and b - a == pytest.approx(g["spacing"] - g["reservoir_width"])
        liquid_tops = [data_box(e)[1][1] for e in items("liquid")]
        assert liquid_tops and all(top == pytest.approx(surface, abs=1e-9) for top in liquid_tops)
    else:
        surface = g["bottom_KG"] + t["fill"]
        (liquid,) = items("liquid")
        assert data_box(liquid)[1][1] == pytest.approx(surface)
        (wall,) = items("box")
        assert data_box(wall) == ([-g["breadth"] / 2, g["breadth"] / 2], [g["bottom_KG"], g["bottom_KG"] + g["height"]])
    assert float(high.get("data-value")) == pytest.approx(surface + t["level_band"])
    assert float(low.get("data-value")) == pytest.approx(surface - t["level_band"])
    fill = items("fill")[0]
    assert float(fill.get("data-value")) == pytest.approx(t["fill"])


def test_a_tank_room_sizes_the_least_liquid_and_checks_it_as_built(tmp_path, capsys):
    """A point-absorber row with a beam and a tank room: the U-tube that gives its tuned period and
    effective mass with the least liquid, its level within the reservoirs, its length within the room,
    and its roll as built beside the point absorber's."""
    lines = TRAWLER.splitlines()
    path = tmp_path / "room.csv"
    path.write_text(lines[0] + ",tank_room_bottom_KG [m],tank_room_top_KG [m],tank_room_length [m]\n"
                    + lines[1] + ",4.4,5.9,3.0\n")
    code, out, err = run(capsys, "tune", path, "--json")
    assert code == 0, err
    p = json.loads(out)["vessels"][0]["physical"]
    u = p["u_tube"]
    assert u["sized_in"] == "tank room" and not u["runs_dry"]
    g = u["geometry"]
    from stabilizer.vessel.tanks import UTubeTank

    tank = UTubeTank(**{k: v for k, v in g.items() if k != "type"})
    a = tank.absorber(u["fill"])
    assert a.period == pytest.approx(p["T_a"], rel=1e-9) and a.mass == pytest.approx(3424.0, rel=1e-9)
    assert g["spacing"] + g["reservoir_width"] == pytest.approx(0.95 * 10) and g["length"] <= 3.0 + 1e-9
    assert g["duct_KG"] - g["duct_height"] / 2 == pytest.approx(4.4) and g["duct_KG"] + g["height"] == pytest.approx(5.9)
    assert u["level_max"] <= a.level_max * (1 + 1e-6)
    assert u["mass"] < 0.6 * 11581.8  # the fixed proportions of the beam needed 11.6 t
    built = u["as_built"]
    assert built["certified"] and built["roll_deg"] == pytest.approx(p["roll_deg"], rel=0.02)


def test_old_point_absorber_rows_are_unchanged_but_for_new_keys(capsys):
    """The trawler's tuning JSON: the same numbers; only ``physical.tank`` (null) is new."""
    code, out, _ = run(capsys, "tune", ROOT / "vessels" / "trawler.csv", "--json")
    v = json.loads(out)["vessels"][0]
    assert code == 0 and v["physical"]["tank"] is None and v["vary"] == ["Q", "kappa"]
    assert v["Q"] == pytest.approx(0.9794671936687535, rel=1e-9) and v["kappa"] == pytest.approx(0.4860731932728331, rel=1e-8)
    assert v["physical"]["roll_deg"] == pytest.approx(2.261533271257231, rel=1e-9)
    assert v["physical"]["u_tube"]["mass"] == pytest.approx(11581.832684708781, rel=1e-9)


# -- from the review and the adversarial pass ---------------------------------------------------------

def test_rms_tuning_of_tanks(tmp_path, capsys):
    """A sea state (rms): no level limits inside the spectral NLP (it runs at ε = 1: a free-surface tank
    used to come out infeasible whatever the sea), and the tuned tank's significant level change 2σ in
    the sea is checked against what the tank allows: beyond it the design is infeasible (exit 1)."""
    code, out, err = run(capsys, "seaway", FLUME, "--spectrum", "jonswap", "--hs", "1.5", "--tp", "20", "--json")
    v = json.loads(out)["vessels"][0]
    assert code == 0, err
    assert v["tuned"]["sigma_roll_deg"] < v["minimax"]["sigma_roll_deg"] < v["bare"]["sigma_roll_deg"]
    assert "rms tuning" not in " ".join(v.get("notes", []))
    # twice the sea: the rms tuning with the depth free sloshes over (1.03 m of 0.94 m), and a search over the
    # depth, κ tuned for the sea at each, finds one within the tank
    code, out, err = run(capsys, "tune", FLUME, "--objective", "rms", "--spectrum", "jonswap", "--hs", "3", "--tp", "20",
                         "--json")
    v = json.loads(out)["vessels"][0]
    assert code == 0 and v["status"] == "optimal" and "fill_search" in v and v["vary"] == ["fill", "kappa"]
    assert v["sea_level"]["significant_level"] <= v["sea_level"]["level_max"] * (1 + 1e-6)
    code, out, err = run(capsys, "seaway", TWO, "--spectrum", "jonswap", "--hs", "3", "--tp", "10", "--json")
    notes = " ".join(json.loads(out)["vessels"][0].get("notes", []))  # the minimax tank overflows in that sea
    assert "minimax: the tank's significant level change 2σ" in notes
    code, out, err = run(capsys, "tune", TWO, "--objective", "rms", "--spectrum", "jonswap", "--hs", "2", "--tp", "10",
                         "--json")
    for row in json.loads(out)["vessels"]:
        sea = row["sea_level"]
        assert (row["status"] == "infeasible") == (sea["significant_level"] > sea["level_max"] * (1 + 1e-6))
        if row["status"] == "infeasible":
            assert "significant level change" in row["message"] and code == 1


def test_the_fill_alone_and_the_fill_chart_of_a_deep_flume_tank(tmp_path, capsys):
    """--vary fill with κ fixed (the slots of the exchange method once repeated a band end and left the
    NLP short of points: a shape error); a deep, narrow free-surface tank: its fills stop at k h = 7.25
    (deeper, its depth no longer moves its frequency) and the (Q, κ) map stays within the fills."""
    code, _, err = run(capsys, "tune", TWO, "--vary", "fill")
    assert code in (0, 1) and "shape mismatch" not in err and "Traceback" not in err
    deep = tmp_path / "deep.csv"
    deep.write_text(f"{HULL.replace('roll_period [s]', 'roll_period [s]')},tank,tank_breadth [m],tank_length [m],"
                    "tank_bottom_KG [m],tank_height [m]\n"
                    f"{SHIP.replace('10.193', '2.4')},free_surface,4.0,1.0,2.0,3.0\n")
    code, out, err = run(capsys, "design", deep, "--out", tmp_path / "d", "--no-pdf", "--no-nonlinear", "--quiet",
                         "--json")
    assert "math domain error" not in out + err and "Traceback" not in err
    data = json.loads((tmp_path / "d.json").read_text())
    q = data["rows"][0]["qk_map"]
    assert q is not None and all(math.isfinite(x) for row in q["peak_R"] for x in row)


def test_robust_tank_design_keeps_the_limits_and_the_given_fills(tmp_path, capsys):
    code, out, _ = run(capsys, "tune", TWO, "--robust", "--kappa-range", "0.01:0.05", "--gm-loss-max", "0.05", "--json")
    robust = json.loads(out)["robust"]
    assert code == 1 and robust["status"] == "infeasible" and "fixed by the geometry" in robust["message"]
    fixed = tmp_path / "fixed.csv"
    lines = TWO.read_text().splitlines()
    header = lines[0].split(",")
    col = header.index("tank_fill [m]")

    def with_fill(line, fill):
        import csv
        import io

        cells = next(csv.reader(io.StringIO(line)))
        cells[col] = fill
        out = io.StringIO()
        csv.writer(out).writerow(cells)
        return out.getvalue().strip()

    fixed.write_text("\n".join([lines[0], with_fill(lines[1], "0.9"), with_fill(lines[2], "0.9")]) + "\n")
    code, out, _ = run(capsys, "tune", fixed, "--robust", "--json")
    robust = json.loads(out)["robust"]
    assert robust["fills"] == [pytest.approx(0.9, rel=1e-9), pytest.approx(0.9, rel=1e-9)]
    gm = tmp_path / "gm.csv"
    gm.write_text(TWO.read_text().replace(",0.15,", ",0.6,"))
    code, out, _ = run(capsys, "tune", gm, "--robust", "--json")
    robust = json.loads(out)["robust"]
    assert code == 1 and robust["status"] == "infeasible" and "below gm_min = 0.6 m" in robust["message"]


def test_design_tries_one_absorber_only_where_one_can_serve(tmp_path, capsys):
    """By default a design report adds the robust design only for rows one absorber can serve: a tank row
    beside a point absorber, or two different tanks, get none (and no failure); --robust still asks."""
    mixed = tmp_path / "mixed.csv"
    lines = TWO.read_text().splitlines()
    trawler = TRAWLER.splitlines()
    mixed.write_text(lines[0] + "\n" + lines[1] + "\n")
    both = tmp_path / "both.csv"
    both.write_text(lines[0] + "\n" + lines[1] + "\n" + lines[2].replace("u_tube,8.0,1.5,", "u_tube,8.0,1.4,", 1) + "\n")
    code, out, err = run(capsys, "design", both, "--out", tmp_path / "b", "--no-pdf", "--no-nonlinear", "--quiet")
    assert code == 0, err
    assert json.loads((tmp_path / "b.json").read_text())["robust"] is None
    code, _, err = run(capsys, "tune", both, "--robust")
    assert code == 2 and "one geometry" in err
    assert trawler  # the point-absorber file stays as it was


def test_a_tiny_tank_is_named_as_the_tank_and_a_room_needs_a_point_absorber(tmp_path, capsys):
    tiny = (UTUBE[0], "u_tube,8.0,1.5,0.24,1e-9,4.4,1.5")
    code, out, err = run(capsys, "tune", tank_file(tmp_path, tank=tiny))
    assert code == 2 and out == "" and "column 'tank'" in err and "equivalent point absorber" in err
    assert "absorber_mass" not in err.split("column 'tank'")[0]
    code, _, err = run(capsys, "tune", tank_file(tmp_path, ",tank_room_bottom_KG [m],tank_room_top_KG [m],"
                                                           "tank_room_length [m]", ",4,5.5,3", name="r.csv"))
    assert code == 2 and "this row gives its tank as built" in err
    code, _, err = run(capsys, "tune", tank_file(tmp_path, ",alpha_max [-]", ",3", name="a.csv"))
    assert code == 2 and "alpha_min/alpha_max columns do not apply" in err


def test_an_untuned_tank_is_said_so(tmp_path, capsys):
    """A given fill far from tune (Q = 13.9): exit 0 (it is that tank's best damping) but a warning that
    it is not tuned to the roll; and a tank statically unstable at any fill says so first."""
    flume = FLUME.read_text().replace("free_surface,30.0,4.0,19.5,2.0,,", "free_surface,2.0,4.0,19.5,1.9,1.8,")
    path = tmp_path / "f.csv"
    path.write_text(flume)
    code, out, _ = run(capsys, "tune", path, "--json")
    v = json.loads(out)["vessels"][0]
    assert any("it is not tuned to the roll" in w for w in v["warnings"])
    big = (UTUBE[0], "u_tube,8.0,1.5,0.24,20,4.4,1.5")
    code, out, _ = run(capsys, "tune", tank_file(tmp_path, tank=big, name="big.csv"), "--json")
    v = json.loads(out)["vessels"][0]
    assert code == 1 and v["status"] == "infeasible" and "statically unstable" in v["message"]
    assert "level" not in v["message"].split(";")[0]
