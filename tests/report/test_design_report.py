"""The design report, tested as a person would look at it.

The PDF is rendered (pdftoppm) and its text extracted (pdftotext); its key numbers must
equal the JSON's. The HTML is opened in headless Chromium: it must load without console
messages (the page has no scripts, so any message is an error or a failed request),
show its figures, and reference nothing outside itself.
"""

import json
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from stabilizer.cli import main
from stabilizer.output.report.render import fmt

ROOT = Path(__file__).resolve().parents[2]
SHIP = ROOT / "vessels" / "paper_ship.csv"
BOTH = ROOT / "vessels" / "paper_vessels.csv"


@pytest.fixture(scope="module")
def ship_report(tmp_path_factory):
    out = tmp_path_factory.mktemp("report") / "ship"
    code = main(["design", str(SHIP), "--out", str(out), "--quiet"])
    assert code == 0
    return out


def words(text):
    return " ".join(text.split())


def test_three_files_and_json_holds_every_number(ship_report):
    files = sorted(p.name for p in ship_report.parent.iterdir())
    assert files == ["ship.html", "ship.json", "ship.pdf"]
    doc = json.loads(ship_report.with_suffix(".json").read_text())
    row = doc["rows"][0]
    assert doc["sha256"] and len(doc["sha256"]) == 64 and doc["version"] and doc["created"]
    assert row["tuning"]["status"] == "optimal" and row["failure"] is None
    assert {"T_a", "damping", "KG_B", "stroke", "roll_deg", "reduction_bare"} <= set(row["physical"])
    assert len(row["detuning"]) == 7 and row["qk_map"]["grid_points"] == 601
    assert row["mapping"]["warnings"]  # the ship's GM warning is carried
    assert row["mapping"]["model"] == "ship" and row["tuning"]["model"] == "ship"
    c = row["comparison"]
    assert c["paper"]["model"] == "paper" and c["paper_on_ship"]["model"] == "ship"
    assert c["paper_on_ship"]["T_a"] == c["paper"]["T_a"] and c["paper_on_ship"]["damping"] == c["paper"]["damping"]
    t = row["tradeoff"]
    assert t["gm_loss"][-1] == 0.30 and all(s == "optimal" for s in t["status"])
    assert all(a < b for a, b in zip(t["reduction_bare"], t["reduction_bare"][1:]))  # more GM buys more reduction
    # the vessel's values are SI and the units say so (936 t → 936000 kg)
    assert row["vessel"]["displacement"] == 936e3 and row["vessel_units"]["displacement"] == "kg"
    assert row["vessel"]["wave_moment"] == 163e3 and row["vessel_units"]["wave_moment"] == "N·m"
    assert row["moment_curve"] is None and "wave slope" in row["mapping"]["roll_moment"]


@pytest.mark.skipif(shutil.which("pdftotext") is None, reason="poppler-utils (pdftotext, pdftoppm) not installed")
def test_pdf_pages_render_and_numbers_match_the_json(ship_report, tmp_path):
    pdf = ship_report.with_suffix(".pdf")
    subprocess.run(["pdftoppm", "-r", "40", "-png", str(pdf), str(tmp_path / "page")], check=True)
    pages = sorted(tmp_path.glob("page*.png"))
    assert len(pages) >= 4
    import matplotlib.image as mpimg

    for page in pages:
        assert mpimg.imread(page).std() > 0.01  # not blank
    text = words(subprocess.run(["pdftotext", str(pdf), "-"], check=True, capture_output=True, text=True).stdout)
    doc = json.loads(ship_report.with_suffix(".json").read_text())
    phys = doc["rows"][0]["physical"]
    tuning = doc["rows"][0]["tuning"]
    for value in (phys["T_a"], phys["damping"], phys["KG_B"], phys["roll_deg"], phys["bare_roll_deg"],
                  phys["stroke"], phys["zeta_a"]):
        assert fmt(value) in text, value
    assert fmt(phys["reduction_bare"], 3) in text
    assert fmt(tuning["Q"], 6) in text and fmt(tuning["certified_peak_R"], 6) in text
    assert doc["sha256"][:40] in text.replace(" ", "")
    for heading in ("Vessel data", "Derived parameters", "Warnings", "Detuning sensitivity",
                    "Ship model and paper model side by side", "Corrections to the printed paper", "Assumptions"):
        assert heading in text


def test_html_is_self_contained(ship_report):
    html = ship_report.with_suffix(".html").read_text()
    assert "<script" not in html and "<link" not in html
    assert not re.search(r'(src|href)\s*=\s*["\']?(https?:|//)', html)
    assert html.count("<svg") == 3  # response curves, the (Q, κ) map and the GM-loss trade-off
    assert 'font-family' in html and "svg.fonttype" not in html


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    return None


@pytest.mark.skipif(chromium() is None, reason="headless Chromium is not installed (Debian package 'chromium'); "
                                                "the HTML was not opened in a browser")
def test_html_opens_in_headless_chromium(ship_report, tmp_path):
    html = ship_report.with_suffix(".html")
    shot = tmp_path / "shot.png"
    flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
             "--disable-component-update", "--disable-sync", "--no-first-run", f"--user-data-dir={tmp_path / 'profile'}",
             "--enable-logging=stderr", "--v=0"]
    run = subprocess.run([chromium(), *flags, f"--screenshot={shot}", "--window-size=1100,4000", html.as_uri()],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr[-2000:]
    console = [line for line in run.stderr.splitlines() if "CONSOLE" in line]
    assert console == [], console
    import matplotlib.image as mpimg

    image = mpimg.imread(shot)
    assert image.shape[0] >= 3000 and image.std() > 0.05
    dom = subprocess.run([chromium(), *flags, "--dump-dom", html.as_uri()], capture_output=True, text=True,
                         timeout=120).stdout
    assert dom.count("<svg") == 3 and dom.count("<path") > 50  # the figures are there, with their curves


def test_report_for_several_vessels_with_a_failure_shown(tmp_path, capsys):
    """A row whose tuning fails appears in the report as a visible failure with its
    message (never an empty table), and the exit status says so."""
    lines = BOTH.read_text().splitlines()
    header = lines[0] + ",stroke_max [m]"
    rows = [lines[1] + ",", lines[2] + ",0.0005"]  # the TLP cannot meet a 0.5 mm stroke
    bad = tmp_path / "two.csv"
    bad.write_text("\n".join([header] + rows))
    out = tmp_path / "out" / "two"
    out.parent.mkdir()
    code = main(["design", str(bad), "--out", str(out), "--quiet", "--no-pdf", "--no-nonlinear"])
    err = capsys.readouterr().err
    assert code == 1 and "TLP with dampers (paper 3.2)" in err
    html = out.with_suffix(".html").read_text()
    assert "Not every step succeeded" in html and "stroke limit" in html
    doc = json.loads(out.with_suffix(".json").read_text())
    assert doc["failures"] and doc["rows"][0]["failure"] is None and doc["rows"][1]["failure"]
    assert doc["robust"] is None  # two systems: no shared absorber


def test_no_partial_files_when_writing_fails(tmp_path, monkeypatch):
    import stabilizer.output.report.render as render

    def broken(html, target):
        raise RuntimeError("disk full (simulated)")

    monkeypatch.setattr(render, "render_pdf", broken)
    out = tmp_path / "ship"
    with pytest.raises(RuntimeError, match="disk full"):
        main(["design", str(SHIP), "--out", str(out), "--quiet", "--no-nonlinear"])
    assert list(tmp_path.iterdir()) == []


def test_default_output_name_and_bad_input(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    code = main(["design", str(SHIP), "--quiet", "--no-pdf", "--no-nonlinear", "--json"])
    summary = json.loads(capsys.readouterr().out)
    assert code == 0 and summary["files"] == ["reports/paper_ship.html", "reports/paper_ship.json"]
    for argv, words_ in ((["design", "nope.csv"], "nope.csv: file not found"),
                         (["design", str(SHIP), "--out", str(SHIP) + "/x"], "is a file, not a directory"),
                         (["design", str(SHIP), "--band", "1.0"], "needs a band A:B"),
                         (["design", str(SHIP), "--objective", "rms"], "argument --objective: invalid choice")):
        code = main(argv)
        err = capsys.readouterr().err
        assert code == 2 and words_ in err and "Traceback" not in err and len(err.strip().splitlines()) == 1


@pytest.mark.slow
def test_paper_figures(tmp_path, capsys):
    out = tmp_path / "paper"
    assert main(["paper", "--out", str(out), "--quiet", "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    assert [f["number"] for f in summary["figures"]] == list(range(3, 13))
    html = out.with_suffix(".html").read_text()
    assert html.count("<svg") == 10 and html.count("What matches the paper") == 10
    notes = {f["number"]: f["note"] for f in summary["figures"]}
    assert "practically does not influence" in notes[3] and "underpredicted" in notes[11]


def test_report_states_a_tabulated_roll_moment(tmp_path):
    """With a moment_table and a sea state, the irregular-sea section names the table and the
    JSON holds its values (SI)."""
    out = tmp_path / "rao"
    assert main(["design", str(ROOT / "examples" / "ship_with_moment_table.csv"), "--out", str(out), "--quiet",
                 "--no-nonlinear", "--spectrum", "jonswap", "--hs", "2", "--tp", "8.63"]) == 0
    doc = json.loads(out.with_suffix(".json").read_text())
    row = doc["rows"][0]
    assert row["moment_curve"]["omega_rad_s"][0] == 0.2 and row["moment_curve"]["moment_N_m_per_m"][0] == 29.6e3
    assert "ship_roll_moment.csv" in row["seastate"]["roll_moment"]
    html = words(out.with_suffix(".html").read_text())
    assert "roll moment tabulated M(ω) from ship_roll_moment.csv (24 points, ω = 0.2–2.5 rad/s)" in html
    # System I's irregular-sea table carries the equivalent linearisation beside the linear σ
    el = row["seastate"]["bare"]["equivalent_linearisation"]
    assert el["converged"] and 0.9 < el["sigma_roll_deg"] / row["seastate"]["bare"]["sigma_roll_deg"] < 1.0
    assert "σ equiv. lin. [deg]" in html and fmt(el["sigma_roll_deg"]) in html


def test_rows_own_sea_states_without_options(tmp_path):
    """Without --spectrum the rows' own sea states (spectrum, Hs, Tp columns) give the
    irregular-sea table; a row without one is left out of it, and the report says so."""
    header, row = SHIP.read_text().splitlines()[:2]
    sister = "Sister" + row[row.index(","):]
    vessels = tmp_path / "own.csv"
    vessels.write_text(f"{header},spectrum,Hs [m],Tp [s]\n{row},pm,3,10\n{sister},,,\n")
    out = tmp_path / "own"
    assert main(["design", str(vessels), "--out", str(out), "--quiet", "--no-nonlinear", "--no-pdf"]) == 0
    doc = json.loads(out.with_suffix(".json").read_text())
    assert doc["seaway"] is None
    first, second = doc["rows"]
    assert first["seastate"]["sea_state"] == {"spectrum": "pm", "hs": 3.0, "tp": 10.0, "gamma": None}
    assert second["seastate"] is None
    html = words(out.with_suffix(".html").read_text())
    assert "each row in its own sea state" in html and "rows without one are not listed" in html
    assert "PM H<sub>s</sub> 3 m, T<sub>p</sub> 10 s" in html


FERRY = ("name,system,displacement [t],KG [m],KM [m],roll_inertia [t*m^2],roll_period [s],wave_moment [kN*m],"
         "absorber_mass [t],absorber_KG [m],roll_damping_ratio [-],gm_source\n"
         "ferry full,I,12000,8.5,9.3,768000,17.9,1900,240,11.5,0.04,period\n"
         "ferry light,I,10500,8.7,9.3,660000,19.0,1700,240,11.5,0.04,period\n")


def test_two_condition_ferry_with_its_tank_above_KM_designs(tmp_path):
    """One hull rule for the single-row and the robust design: without a depth the hull reaches
    at least the absorber's own height, so a tank 11.5 m above the keel (above KM = 9.3 m) fits
    both loading conditions, and the robust design over them succeeds (exit 0)."""
    path = tmp_path / "ferry.csv"
    path.write_text(FERRY)
    code = main(["design", str(path), "--out", str(tmp_path / "ferry"), "--no-pdf", "--no-nonlinear", "--quiet",
                 "--model", "paper"])
    report = json.loads((tmp_path / "ferry.json").read_text())
    assert code == 0, report["failures"]
    assert report["robust"]["status"] == "optimal"
    for row in report["robust"]["rows"]:
        assert row["physical"]["KG_B"] == pytest.approx(11.5, abs=1e-9)


def test_ferry_whole_tank_water_as_effective_mass_is_statically_unstable_on_the_ship(tmp_path, capsys):
    """The same ferry on the ship model, its absorber_mass the tank's whole water: μj ≈ 3, so no Q in the
    bounds gives Q² > μj. The row is infeasible and the message says why and what would do."""
    path = tmp_path / "ferry.csv"
    path.write_text(FERRY)
    code = main(["tune", str(path), "--name", "ferry light", "--json"])
    out, err = capsys.readouterr()
    (row,) = json.loads(out)["vessels"]
    assert code == 1 and row["status"] == "infeasible" and row["model"] == "ship"
    assert "statically unstable for every Q up to 1.5" in row["message"] and "30–50 % of its water" in row["message"]


def test_the_trawler_design_does_each_piece_of_work_once(monkeypatch):
    """Issue 20, computed once: the trawler's design with a sea state makes each tuning and each
    certificate once (the physical design, the detuning table and the tuner share the tuned design's
    certificate; the sea-state assessment reuses the design's regular-wave tuning). The computations
    themselves are counted, under the memo, by what they were asked."""
    from collections import Counter

    from stabilizer.models import certificate
    from stabilizer.pipelines import design
    from stabilizer.pipelines.report import build_design
    from stabilizer.waves.spectra import Seaway

    calls = Counter()

    def counting(fn, key):
        inner = fn.uncached

        def wrapped(*args, **kwargs):
            calls[(fn.__name__, key(*args, **kwargs))] += 1
            return inner(*args, **kwargs)

        monkeypatch.setattr(fn, "uncached", wrapped)

    counting(certificate.certify_linear, lambda model, params, band, check=True: (model.name, params, tuple(band), check))
    counting(design.tune_vessel, lambda mapping, spec=None, **kw: (id(mapping), spec, repr(sorted(kw.items()))))
    trawler = Path(__file__).parents[2] / "vessels" / "trawler.csv"
    report = build_design(trawler, seaway=Seaway("jonswap", 3.0, 9.0), nonlinear=False)
    assert report.rows[0].ok and report.rows[0].seastate is not None
    repeats = {k: n for k, n in calls.items() if n > 1}
    assert not repeats, repeats
    tunings = [k for k in calls if k[0] == "tune_vessel"]
    # the design, the paper model's design beside it, and the GM-loss trade-off's nine tunings; the
    # assessment's regular-wave tuning is the design's own
    assert len(tunings) == 11
