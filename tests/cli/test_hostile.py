"""Hostile input and faults (issue: nothing leaks, nothing hangs, nothing is lost). Each test is one
case of the issue; each failed on the code before the fix."""

import csv
import fcntl
import http.server
import json
import os
import shutil
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from stabilizer.cli import main
from stabilizer.errors import InputError
from stabilizer.io import load_vessels

ROOT = Path(__file__).resolve().parents[2]
TRAWLER = (ROOT / "vessels" / "trawler.csv").read_text()
HEADER, ROW = TRAWLER.splitlines()[:2]
PARAMS = ["--system", "I", "--eps", "0.02", "--mu", "0.01", "--alpha", "1", "--kappa0", "0.05", "--kappa", "0.1",
          "--Q", "1"]


def run(capsys, *argv):
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def vessel_file(tmp_path, name="ship", notes=None, extra_header="", extra="", rows=None, file="ship.csv"):
    """The trawler with another name (and notes, and extra columns)."""
    cells = next(csv.reader([ROW]))
    cells[0] = name
    if notes is not None:
        cells[-1] = notes
    line = ",".join('"' + c.replace('"', '""') + '"' for c in cells)
    path = tmp_path / file
    body = [line + extra] + list(rows or [])
    path.write_text(HEADER + extra_header + "\n" + "\n".join(body) + "\n")
    return path


class Counter(http.server.BaseHTTPRequestHandler):
    hits = []

    def do_GET(self):  # noqa: N802 - http.server API
        Counter.hits.append(self.path)
        self.send_response(200)
        self.end_headers()
        self.wfile.write(b"secret")

    def log_message(self, *args):
        pass


@pytest.fixture
def http_server():
    server = http.server.HTTPServer(("127.0.0.1", 0), Counter)
    Counter.hits = []
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield f"http://127.0.0.1:{server.server_address[1]}"
    server.shutdown()


# -- 1, 2: the report embeds nothing, fetches nothing, escapes everything ------------------------------
@pytest.mark.skipif(shutil.which("pdfdetach") is None, reason="poppler-utils (pdfdetach) not installed")
def test_report_escapes_names_fetches_no_url_and_embeds_no_file(tmp_path, capsys, http_server):
    attach = '<link rel="attachment" href="file:///etc/passwd">'
    image = f'<img src="{http_server}/leak">'
    script = "<script>alert(1)</script>"
    path = vessel_file(tmp_path, name=f"ship {attach}{script}", notes=f"{image} /proc/self/environ",
                       rows=[])
    code, _, _ = run(capsys, "design", path, "--out", tmp_path / "r", "--quiet", "--no-nonlinear")
    assert code == 0
    html = (tmp_path / "r.html").read_text()
    for payload in (attach, image, script):
        assert payload not in html
    assert "&lt;script&gt;alert(1)&lt;/script&gt;" in html and "&lt;link rel=" in html
    detach = subprocess.run(["pdfdetach", "-list", str(tmp_path / "r.pdf")], capture_output=True, text=True)
    assert detach.returncode == 0 and "0 embedded files" in detach.stdout
    assert Counter.hits == []  # no request reached the server
    pdf = (tmp_path / "r.pdf").read_bytes()
    assert b"root:x:0:0" not in pdf


def test_the_pdf_url_fetcher_serves_data_urls_only():
    from stabilizer.output.report.render import safe_url_fetcher

    fetcher = safe_url_fetcher()
    fetch = getattr(fetcher, "fetch", fetcher)
    for url in ("file:///etc/passwd", "http://127.0.0.1:1/x", "https://example.org/", "ftp://x/y"):
        with pytest.raises(ValueError, match="fetch no URLs"):
            fetch(url)
    fetch("data:text/plain;base64,aGk=")  # allowed


def test_skip_invalid_rows_and_failures_are_escaped_in_the_report(tmp_path, capsys):
    bad = ROW.replace(",0.05,", ",<b>x</b>,", 1)
    path = vessel_file(tmp_path, name="good", rows=[bad.replace("Stern trawler, tank 0.1 m above G", "bad <i>")])
    code, _, _ = run(capsys, "design", path, "--out", tmp_path / "r", "--quiet", "--no-pdf", "--no-nonlinear",
                     "--skip-invalid")
    html = (tmp_path / "r.html").read_text()
    assert code == 0 and "<b>x</b>" not in html and "&lt;b&gt;x&lt;/b&gt;" in html


def test_study_summary_is_escaped_and_its_tables_hold_no_formulas(tmp_path, capsys):
    import openpyxl

    name = '=HYPERLINK("http://evil/","<script>x</script>")'
    path = vessel_file(tmp_path, name=name)
    code, _, _ = run(capsys, "study", path, "--out", tmp_path / "s", "--workers", "1", "--quiet")
    assert code == 0
    summary = (tmp_path / "s" / "summary.html").read_text()
    assert "<script>x</script>" not in summary
    cell = openpyxl.load_workbook(tmp_path / "s" / "results.xlsx")["results"]["C2"]
    assert cell.value == name and cell.data_type == "s"  # text, not a formula
    row = next(csv.DictReader(open(tmp_path / "s" / "results.csv", encoding="utf-8")))
    assert row["vessel"] == "'" + name  # OWASP: a leading = + - @ is neutralised


def test_csv_records_neutralise_formula_leads():
    from stabilizer.io.results import spreadsheet_text

    for text in ("=1+1", "+1", "-1+A1", "@SUM(A1)", "\tx", "\rx"):
        assert spreadsheet_text(text) == "'" + text
    assert spreadsheet_text("ship") == "ship" and spreadsheet_text(-1.5) == -1.5


# -- 4: file references -----------------------------------------------------------------------------
def test_moment_table_paths_stay_in_the_vessel_folder(tmp_path, capsys):
    outside = tmp_path / "outside.csv"
    outside.write_text("root:x:0:0:root:/root:/bin/bash\n1,2\n")
    inner = tmp_path / "vessels"
    inner.mkdir()
    (inner / "link.csv").symlink_to(outside)
    for reference in (str(outside), "../outside.csv", "link.csv"):
        path = vessel_file(inner, extra_header=",moment_table", extra=f",{reference}")
        code, out, err = run(capsys, "map", path)
        assert code == 2 and "--allow-external-tables" in err and "root:x" not in err, err
    code, _, err = run(capsys, "map", path, "--allow-external-tables")
    assert code == 2 and "root:x" not in err  # followed, but its content is not echoed
    assert "unknown column" in err


def cli(*argv, timeout=30):
    """The command in a fresh process, killed after ``timeout`` s (a blocking read must not hang the suite)."""
    proc = subprocess.run([sys.executable, "-m", "stabilizer.cli", *map(str, argv)], capture_output=True, text=True,
                          timeout=timeout)
    return proc.returncode, proc.stdout, proc.stderr


def test_fifo_device_and_directory_are_refused_without_blocking(tmp_path, capsys):
    fifo = tmp_path / "t.csv"
    os.mkfifo(fifo)
    for target, words in ((fifo, "FIFO"), (Path("/dev/zero"), "unsupported file type")):
        code, _, err = cli("map", target)
        assert code == 2 and words in err
    link = tmp_path / "zero.csv"
    link.symlink_to("/dev/zero")
    code, _, err = run(capsys, "map", link)
    assert code == 2 and "a device, not a regular file" in err
    (tmp_path / "dir.csv").mkdir()
    code, _, err = run(capsys, "map", tmp_path / "dir.csv")
    assert code == 2 and "is a directory" in err
    path = vessel_file(tmp_path, extra_header=",moment_table", extra=",t.csv")
    code, _, err = cli("map", path)
    assert code == 2 and "FIFO" in err


def test_input_size_is_capped(tmp_path, monkeypatch):
    from stabilizer.io import tables

    path = vessel_file(tmp_path)
    monkeypatch.setattr(tables, "MAX_INPUT_BYTES", 100)
    with pytest.raises(InputError, match="input files are read up to"):
        tables.read_table(path)


# -- 5: terminal escapes ----------------------------------------------------------------------------
def test_terminal_escapes_in_names_and_paths_are_printed_escaped(tmp_path, capsys):
    name = "evil\u202eabc\u200b"  # a bidirectional override and a zero-width space: accepted, shown escaped
    path = vessel_file(tmp_path, name=name)
    code, out, _ = run(capsys, "map", path)
    assert code == 0 and "\u202e" not in out and "\\u202e" in out and "\\u200b" in out
    code, out, _ = run(capsys, "map", path, "--json")
    assert json.loads(out)["vessels"][0]["name"] == name  # JSON escapes decode to the same name
    # control characters in a name are bad input (they would forge lines or drive the terminal)
    for bad in ("evil\x1b[2J\x1b]0;pwned\x07", "two\nlines", "a\rb"):
        code, out, err = run(capsys, "map", vessel_file(tmp_path, name=bad))
        assert code == 2 and "control character" in err and "\x1b" not in err and out == ""
    # and a hostile file name in an error message is escaped
    code, _, err = run(capsys, "map", tmp_path / "x\x1b[31mred.csv")
    assert code == 2 and "\x1b" not in err and "\\u001b[31mred.csv" in err


# -- 6: one bad row ---------------------------------------------------------------------------------
def test_zero_wave_moment_is_bad_input_naming_the_column(tmp_path, capsys):
    cells = next(csv.reader([ROW]))
    cells[7] = "0"
    path = tmp_path / "z.csv"
    path.write_text(HEADER + "\n" + ",".join(f'"{c}"' for c in cells) + "\n")
    for command in ("map", "tune", "design"):
        code, out, err = run(capsys, command, path)
        assert code == 2 and "wave_moment" in err and "must be > 0" in err and "Traceback" not in err


def test_a_crash_in_one_row_fails_that_row_alone(tmp_path, capsys, monkeypatch):
    from stabilizer.pipelines import design as pipeline

    real = pipeline.design_vessel

    def flaky(mapping, *args, **kwargs):
        if mapping.vessel.name == "bad":
            raise ZeroDivisionError("float division by zero")
        return real(mapping, *args, **kwargs)

    path = vessel_file(tmp_path, name="good", rows=[ROW.replace("Stern trawler, tank 0.1 m above G", "bad")])
    monkeypatch.setattr(pipeline, "design_vessel", flaky)
    import stabilizer.pipelines.report as report

    monkeypatch.setattr(report, "design_vessel", flaky)
    code, out, err = run(capsys, "tune", path, "--json")
    doc = json.loads(out)
    assert code == 1 and [v["name"] for v in doc["vessels"]] == ["good"]
    assert doc["failed"] == [{"name": "bad", "status": "failed", "message": "ZeroDivisionError: float division by zero"}]
    code, out, err = run(capsys, "design", path, "--out", tmp_path / "r", "--quiet", "--no-pdf", "--no-nonlinear",
                         "--no-robust")
    report_json = json.loads((tmp_path / "r.json").read_text())
    assert code == 1 and "Traceback" not in err
    good, bad = report_json["rows"]
    assert good["failure"] is None and good["tuning"]["status"] == "optimal"
    assert "ZeroDivisionError" in bad["failure"]


# -- 7: the study folder -----------------------------------------------------------------------------
def test_a_locked_study_folder_is_refused(tmp_path, capsys):
    path = vessel_file(tmp_path)
    out = tmp_path / "s"
    out.mkdir()
    with open(out / ".lock", "a+") as handle:
        fcntl.flock(handle.fileno(), fcntl.LOCK_EX)
        code, _, err = run(capsys, "study", path, "--out", out, "--workers", "1", "--quiet")
    assert code == 2 and "another study is running" in err


def test_a_study_folder_with_other_options_is_refused_naming_them(tmp_path, capsys):
    path = vessel_file(tmp_path)
    out = tmp_path / "s"
    assert run(capsys, "study", path, "--out", out, "--workers", "1", "--quiet")[0] == 0
    code, _, err = run(capsys, "study", path, "--out", out, "--workers", "1", "--quiet", "--objective", "mean")
    assert code == 2 and "holds a study with other options" in err and "objectives ['minimax'] there" in err
    assert run(capsys, "study", path, "--out", out, "--workers", "1", "--quiet")[0] == 0  # same options: resumes


# -- 8, 9: temporaries, all or nothing ---------------------------------------------------------------
def test_stale_temporaries_are_cleaned_and_live_ones_kept(tmp_path, capsys):
    from stabilizer.io.atomic import STALE_SECONDS

    dead = tmp_path / ".r.html.part-999999-abcdefgh.html"
    legacy = tmp_path / ".r-abcd1234.json"
    live = tmp_path / f".r.html.part-{os.getppid()}-abcdefgh.html"
    for p in (dead, legacy, live):
        p.write_text("x" * 1000)
    old = time.time() - STALE_SECONDS - 60
    os.utime(legacy, (old, old))
    path = vessel_file(tmp_path)
    assert run(capsys, "design", path, "--out", tmp_path / "r", "--quiet", "--no-pdf", "--no-nonlinear")[0] == 0
    assert not dead.exists() and not legacy.exists() and live.exists()


def test_a_report_set_is_replaced_all_or_nothing(tmp_path):
    from stabilizer.io.atomic import atomic_write_set

    stem = tmp_path / "r"
    atomic_write_set(stem, {".html": lambda p: p.write_text("old html"), ".json": lambda p: p.write_text("old")})

    def boom(p):
        raise OSError("disk full")

    with pytest.raises(OSError, match="disk full"):
        atomic_write_set(stem, {".html": lambda p: p.write_text("new html"), ".json": boom})
    assert (tmp_path / "r.html").read_text() == "old html" and (tmp_path / "r.json").read_text() == "old"
    # a failure while the files are being moved in: the ones already moved are rolled back
    real = os.replace
    calls = []

    def flaky(src, dst):
        calls.append(dst)
        if str(dst).endswith("r.json"):
            raise OSError("device went away")
        return real(src, dst)

    os.replace = flaky
    try:
        with pytest.raises(OSError, match="went away"):
            atomic_write_set(stem, {".html": lambda p: p.write_text("new html"), ".json": lambda p: p.write_text("n")})
    finally:
        os.replace = real
    assert (tmp_path / "r.html").read_text() == "old html" and (tmp_path / "r.json").read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.html", "r.json"]  # no temporaries left


def test_a_target_that_is_a_directory_stops_before_any_work(tmp_path, capsys):
    path = vessel_file(tmp_path)
    (tmp_path / "r.html").write_text("keep me")
    (tmp_path / "r.pdf").mkdir()
    start = time.monotonic()
    code, _, err = run(capsys, "design", path, "--out", tmp_path / "r", "--quiet")
    assert code == 2 and "r.pdf' is a directory" in err and time.monotonic() - start < 3
    assert (tmp_path / "r.html").read_text() == "keep me"


# -- 10: --out ---------------------------------------------------------------------------------------
def test_out_parents_are_created_a_file_parent_and_a_long_name_are_clear_errors(tmp_path, capsys):
    path = vessel_file(tmp_path)
    code, _, _ = run(capsys, "design", path, "--out", tmp_path / "a" / "b" / "r", "--quiet", "--no-pdf",
                     "--no-nonlinear")
    assert code == 0 and (tmp_path / "a" / "b" / "r.html").exists()
    code, _, _ = run(capsys, "curve", *PARAMS, "--eta", "0.9:1.1:3", "--csv", tmp_path / "c" / "d" / "x.csv")
    assert code == 0 and (tmp_path / "c" / "d" / "x.csv").exists()
    for argv in (["design", path, "--out", path / "r"], ["curve", *PARAMS, "--eta", "1:1:1", "--csv", path / "x.csv"],
                 ["validate", *PARAMS, "--eta", "1:1:1", "--out", path / "v"]):
        code, _, err = run(capsys, *argv)
        assert code == 2 and "is a file, not a directory" in err and "Traceback" not in err, err
    start = time.monotonic()
    code, _, err = run(capsys, "design", path, "--out", tmp_path / ("x" * 240))
    assert code == 2 and "bytes long" in err and time.monotonic() - start < 3


# -- 11: the scheduler ------------------------------------------------------------------------------
def test_a_malformed_scheduler_address_is_exit_2(tmp_path, capsys):
    path = vessel_file(tmp_path)
    for address in ("tcp://", "not an address", "tcp://host:99999"):
        code, _, err = run(capsys, "study", path, "--out", tmp_path / "s", "--scheduler", address, "--quiet")
        assert code == 2 and "option --scheduler" in err and "Traceback" not in err


@pytest.mark.slow
def test_a_silent_scheduler_times_out_with_exit_2(tmp_path, capsys):
    pytest.importorskip("distributed")
    listener = socket.socket()
    listener.bind(("127.0.0.1", 0))
    listener.listen(8)  # accepts (the kernel does), never answers
    path = vessel_file(tmp_path)
    start = time.monotonic()
    code, _, err = run(capsys, "study", path, "--out", tmp_path / "s", "--quiet",
                       "--scheduler", f"tcp://127.0.0.1:{listener.getsockname()[1]}")
    listener.close()
    assert code == 2 and "option --scheduler" in err and time.monotonic() - start < 60


# -- 12: caps ---------------------------------------------------------------------------------------
def test_caps_a_user_would_not_hit_by_accident(tmp_path, capsys):
    code, _, err = run(capsys, "curve", *PARAMS, "--eta", "0.5:1.5:10000000")
    assert code == 2 and "a whole N from 1 to 100000" in err
    code, _, err = run(capsys, "periodic", *PARAMS, "--eta", "0.5:1.5:20000")
    assert code == 2 and "up to 10000 frequencies" in err
    code, _, err = run(capsys, "tune", *PARAMS, "--starts", "1000000")
    assert code == 2 and "from 1 to 1000" in err
    code, _, err = run(capsys, "tune", *PARAMS, "--starts", "40", "--json")
    assert code == 0 and "stabilizer tune: starts" in err  # progress on stderr
    path = vessel_file(tmp_path)
    code, _, err = run(capsys, "study", path, "--out", tmp_path / "s", "--workers", "100000", "--quiet")
    assert code == 0 and "--workers 100000 capped at 1" in err


# -- 13: absurd parameters --------------------------------------------------------------------------
@pytest.mark.parametrize("option, value, words", [
    ("--mu", "1e308", "from 0 to 1"), ("--kappa", "1e308", "from 0 to 100"), ("--eps", "1e308", "from 0 to 10"),
    ("--Q", "1e300", "at most 100"), ("--kappa0", "50", "from 0 to 10"), ("--alpha", "-1e300", "from −10⁶ to 10⁶")])
def test_absurd_parameters_are_refused(capsys, option, value, words):
    argv = [a for a in PARAMS]
    argv[argv.index(option) + 1] = value
    code, _, err = run(capsys, "curve", *argv, "--eta", "0.9:1.1:3")
    assert code == 2 and f"option {option}" in err and words in err


def test_tune_needs_an_excitation(capsys):
    argv = [a for a in PARAMS]
    argv[argv.index("--eps") + 1] = "0"
    code, _, err = run(capsys, "tune", *argv)
    assert code == 2 and "option --eps" in err and "ε > 0" in err and "Traceback" not in err


# -- 14: one frequency --------------------------------------------------------------------------------
def test_periodic_orbits_and_validation_at_one_frequency(tmp_path, capsys):
    code, out, _ = run(capsys, "periodic", *PARAMS, "--eta", "1:1:1", "--json")
    (orbit,) = json.loads(out)["solutions"]
    assert code == 0 and orbit["eta"] == 1.0 and orbit["stable"]
    code, out, _ = run(capsys, "validate", *PARAMS, "--eta", "1:1:1", "--out", tmp_path / "v", "--json")
    assert code == 0 and json.loads(out)["summary"]


# -- 15: messages -------------------------------------------------------------------------------------
def test_messages_name_the_place_and_what_is_valid(tmp_path, capsys):
    loop = tmp_path / "loop.csv"
    loop.symlink_to(tmp_path / "loop.csv")
    code, _, err = run(capsys, "map", loop)
    assert code == 2 and "symbolic-link loop" in err
    code, _, err = run(capsys, "curve", *[("-inf" if a == "0.02" else a) for a in PARAMS], "--eta", "1:1:1")
    assert code == 2 and "--eps" in err and "'-inf'" in err and "expected one argument" not in err
    cells = next(csv.reader([ROW]))
    cells[-1] = "x" * (1 << 20)
    big = tmp_path / "big.csv"
    big.write_text(HEADER + "\n" + ",".join(f'"{c}"' for c in cells) + "\n")
    code, _, err = run(capsys, "map", big)
    assert code == 2 and "row 2, column 'notes'" in err and "longer than" in err


def test_an_xlsx_formula_with_an_empty_result_says_so(tmp_path, capsys):
    import re
    import zipfile

    import openpyxl

    rows = list(csv.reader(TRAWLER.splitlines()))
    book = openpyxl.Workbook()
    for row in rows:
        book.active.append([float(c) if re.fullmatch(r"[0-9.]+", c) else c for c in row])
    plain = tmp_path / "plain.xlsx"
    book.save(plain)
    with zipfile.ZipFile(plain) as z:
        files = {n: z.read(n) for n in z.namelist()}
    sheet = files["xl/worksheets/sheet1.xml"].decode()
    files["xl/worksheets/sheet1.xml"] = re.sub(r'<c r="D2"[^>]*>.*?</c>', '<c r="D2" t="str"><f>IF(1,"","")</f><v></v></c>',
                                               sheet).encode()
    path = tmp_path / "formula.xlsx"
    with zipfile.ZipFile(path, "w") as z:
        for n, data in files.items():
            z.writestr(n, data)
    code, _, err = run(capsys, "map", path)
    assert code == 2 and "cell D2" in err and "saved result is an empty text" in err
    assert "without a saved result" not in err
    with pytest.raises(InputError, match="saved result is an empty text"):
        load_vessels(path)


# -- found by an adversarial pass over the command line --------------------------------------------
def test_files_built_to_exhaust_memory_are_refused_quickly(tmp_path, capsys):
    import openpyxl

    book = openpyxl.Workbook()
    book.active["A1"], book.active["XFD1048576"] = "name", "x"  # one stray far cell
    book.save(tmp_path / "far.xlsx")
    levels = ["[lol, lol, lol, lol, lol, lol, lol, lol, lol]"]
    anchors = "".join(f"  - &l{i} [{', '.join([f'*l{i - 1}'] * 9)}]\n" for i in range(1, 9))
    (tmp_path / "bomb.yaml").write_text(f"vessels:\n  - name: x\n    notes:\n      - &l0 {levels[0]}\n{anchors}")
    (tmp_path / "deep.json").write_text("[" * 100000 + "]" * 100000)
    record = {k: 1 for k in (f"k{i}" for i in range(1500))}
    (tmp_path / "keys.json").write_text(json.dumps([record]))
    for name, words in (("far.xlsx", "cells as far as XFD1048576"), ("bomb.yaml", "an alias"),
                        ("deep.json", "nests too deeply"), ("keys.json", "more than 1000 different keys")):
        start = time.monotonic()
        code, _, err = cli("map", tmp_path / name, timeout=60)
        assert code == 2 and words in err and "Traceback" not in err and time.monotonic() - start < 30, err


def test_outputs_never_replace_inputs_or_devices(tmp_path, capsys):
    path = vessel_file(tmp_path, file="victim.csv")
    before = path.read_text()
    code, _, err = run(capsys, "curve", "--vessel", path, "--kappa", "0.2", "--eta", "0.5:1.5:3", "--csv", path)
    assert code == 2 and "is the input file" in err
    records = tmp_path / "victim.json"
    records.write_text(json.dumps([{"name": "x"}]))
    code, _, err = run(capsys, "design", records, "--out", tmp_path / "victim", "--no-pdf")
    assert code == 2 and "is the input file" in err
    fifo = tmp_path / "out.csv"
    os.mkfifo(fifo)
    code, _, err = run(capsys, "curve", *PARAMS, "--eta", "1:1:1", "--csv", fifo)
    assert code == 2 and "not a regular file" in err
    assert path.read_text() == before and json.loads(records.read_text()) == [{"name": "x"}]
    code, _, _ = run(capsys, "design", path, "--out", tmp_path / "named.pdf", "--no-pdf", "--quiet", "--no-nonlinear")
    assert code == 0 and (tmp_path / "named.html").exists() and not (tmp_path / "named.pdf.html").exists()


@pytest.mark.parametrize("argv, words", [
    (["--band", "0.8:1e78"], "0 < A < B ≤ 100"),
    (["--gm-loss-max", "-1"], "between 0 and 1"),
    (["--roll-max", "-1"], "above 0 and at most 90"),
    (["--kappa-range", "1e-300:1e300"], "option --kappa-range: invalid value"),
    (["--starts", "٣"], "from 1 to 1000"),
    (["--Q", "١"], "expected a finite number"),
])
def test_option_values_out_of_range_are_exit_2_naming_the_option(capsys, argv, words):
    base = [a for a in PARAMS]
    if argv[0] in base:
        base[base.index(argv[0]) + 1] = argv[1]
        argv = []
    code, _, err = run(capsys, "tune", *base, *argv)
    assert code == 2 and words in err and "Traceback" not in err, err


def test_a_negative_range_is_a_value_and_superscript_digits_are_not_numbers(tmp_path, capsys):
    path = vessel_file(tmp_path)
    code, out, err = run(capsys, "tune", path, "--vary", "Q,kappa,alpha", "--alpha-range", "-3:1", "--json")
    assert code == 0 and -3 <= json.loads(out)["vessels"][0]["alpha"] <= 1
    code, _, err = run(capsys, "curve", *PARAMS, "--eta", "0.5:1.5:²")
    assert code == 2 and "a whole N from 1 to 100000" in err


@pytest.mark.parametrize("argv, words", [
    (["--spectrum", "pm", "--hs", "1e300", "--tp", "10"], "option --hs"),
    (["--spectrum", "pm", "--hs", "2", "--t1", "1e-300"], "option --t1"),
    (["--spectrum", "jonswap", "--hs", "2", "--tp", "10", "--angle", "1e300"], "argument --angle"),
    (["--spectrum", "jonswap", "--hs", "2", "--tp", "10", "--monte-carlo", "100000"], "at most 500 realisations"),
    (["--spectrum", "jonswap", "--tp", "10", "--linearity", ",".join(["1"] * 9)], "at most 8"),
])
def test_sea_state_options_are_bounded(tmp_path, capsys, argv, words):
    code, _, err = run(capsys, "seaway", vessel_file(tmp_path), *argv)
    assert code == 2 and words in err and "Traceback" not in err, err


@pytest.mark.parametrize("content, words", [
    ("Hs [m],7,9\n1e300,1,1\n", "a wave height Hs above 0 and at most 30 m"),
    ("Hs [m],1e-300,9\n1,1,1\n", "a peak period Tp from 1 to 60 s"),
    ("Hs [m],7,9\n1,1e308,1e308\n2,1e308,1e308\n", "a probability or count from 0 to 10¹²"),
    ("Hs [m]," + ",".join(str(5 + i * 0.1) for i in range(100)) + "\n"
     + "".join(f"{1 + i * 0.01}," + ",".join(["1"] * 100) + "\n" for i in range(5)), "at most 400 are assessed"),
])
def test_a_scatter_diagram_is_validated_and_bounded(tmp_path, capsys, content, words):
    scatter = tmp_path / "scatter.csv"
    scatter.write_text(content)
    code, _, err = run(capsys, "seaway", vessel_file(tmp_path), "--spectrum", "jonswap", "--scatter", scatter)
    assert code == 2 and words in err and "Traceback" not in err, err


def test_cells_with_foreign_digits_sexagesimal_yaml_commas_and_nesting_are_refused(tmp_path, capsys):
    for value, words in (("١٢", "digits other than 0–9"), ("１２", "digits other than 0–9")):
        cells = next(csv.reader([ROW]))
        cells[3] = value  # KG [m]
        path = tmp_path / "digits.csv"
        path.write_text(HEADER + "\n" + ",".join(f'"{c}"' for c in cells) + "\n")
        code, _, err = run(capsys, "map", path)
        assert code == 2 and words in err and "column 'KG [m]'" in err
    base = {"name": "x", "system": "I", "displacement [t]": 950, "KG [m]": 4.1, "KM [m]": 4.72,
            "roll_inertia [t*m^2]": 15200, "roll_period [s]": 10.19, "wave_moment [kN*m]": 80.9,
            "absorber_mass [t]": 3.4, "absorber_KG [m]": 4.2, "roll_damping_ratio [-]": 0.05}
    yaml_file = tmp_path / "v.yaml"
    lines = [f"{k}: {v}" for k, v in {**base, "displacement [t]": "15:50"}.items()]
    yaml_file.write_text("- " + "\n  ".join(lines) + "\n")
    code, _, err = run(capsys, "map", yaml_file)
    assert code == 2 and "displacement" in err and "950" not in err  # base-60 is text, not 950
    for changes, words in (({"KG": "4,1 m"}, "a comma in the number"), ({"name": {"a": 1}}, "a mapping, not")):
        record = {k: v for k, v in base.items() if not any(k.startswith(c) for c in changes)}
        record.update(changes)
        path = tmp_path / "v.json"
        path.write_text(json.dumps([record]))
        code, _, err = run(capsys, "map", path)
        assert code == 2 and words in err, err


def test_implausibly_small_and_overflowing_values_say_so(tmp_path, capsys):
    cells = next(csv.reader([ROW]))
    for index, value, words in ((2, "1e-320", "below the 1000 kg (1 t)"), (2, "1e308", "beyond any plausible value")):
        cells_ = list(cells)
        cells_[index] = value
        path = tmp_path / "v.csv"
        path.write_text(HEADER + "\n" + ",".join(f'"{c}"' for c in cells_) + "\n")
        code, _, err = run(capsys, "map", path)
        assert code == 2 and "displacement" in err and words in err, err


def test_damaged_study_checkpoints_are_recomputed(tmp_path, capsys):
    path = vessel_file(tmp_path)
    out = tmp_path / "s"
    assert run(capsys, "study", path, "--out", out, "--workers", "1", "--quiet")[0] == 0
    table = (out / "results.csv").read_text()
    (checkpoint,) = list((out / "cases").glob("*.json"))
    for damage in ("[]", json.dumps({"key": checkpoint.stem, "records": [{"status": "optimal"}, 7]}), None):
        checkpoint.unlink()
        if damage is None:
            os.mkfifo(checkpoint)
        else:
            checkpoint.write_text(damage)
        code, _, err = cli("study", path, "--out", out, "--workers", "1", "--quiet", timeout=120)
        assert code == 0 and "Traceback" not in err and (out / "results.csv").read_text() == table


def _xlsx_with_sheet_xml(path, transform):
    """A real vessel workbook whose first sheet's XML is rewritten by ``transform`` (bytes → bytes)."""
    import zipfile

    import openpyxl

    book = openpyxl.Workbook()
    book.active.append(HEADER.split(","))
    book.active.append(next(csv.reader([ROW])))
    plain = path.with_suffix(".plain.xlsx")
    book.save(plain)
    with zipfile.ZipFile(plain) as src, zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as dst:
        for info in src.infolist():
            data = src.read(info)
            dst.writestr(info.filename, transform(data) if info.filename == "xl/worksheets/sheet1.xml" else data)
    plain.unlink()
    return path


@pytest.mark.parametrize("far_cell", [
    b"<row r='1048576'><c r='XFD1048576' t='n'><v>1</v></c></row>",  # single quotes
    b'<row r="1048576"><c t="n" r = "XFD1048576"><v>1</v></c></row>',  # spaces around =
    b'<row r="1048576"><x:c xmlns:x="urn:x" r="XFD1048576"><x:v>1</x:v></x:c></row>',  # a prefix
    b'<row r="1048576"><c r="&#88;FD1048576"><v>1</v></c></row>',  # a character reference
    b'<row r="3"><c foo=">" r="XFD3"><v>1</v></c></row>',  # a ">" inside a quoted value
    b'<row r="3"><c r="A10000003"><v>1</v></c></row>',  # more than 7 digits
    b'<row r="3"><c r="AAAA3"><v>1</v></c></row>',  # more than 3 letters
])
def test_a_stray_far_cell_in_any_spelling_is_refused_before_the_reader(tmp_path, capsys, far_cell):
    """The reader would reserve the whole rectangle up to the cell (512 GiB: the process aborts,
    no handler can catch it); every XML spelling is scanned."""
    path = _xlsx_with_sheet_xml(tmp_path / "far.xlsx", lambda xml: xml.replace(b"</sheetData>", far_cell + b"</sheetData>"))
    code, _, err = cli("map", path, timeout=60)
    assert code == 2 and "cells as far as" in err and "Traceback" not in err, err


def test_a_damaged_or_bombed_workbook_is_a_clear_error(tmp_path, capsys, monkeypatch):
    import zipfile

    path = _xlsx_with_sheet_xml(tmp_path / "ok.xlsx", lambda xml: xml)
    raw = bytearray(path.read_bytes())
    with zipfile.ZipFile(path) as z:
        info = z.getinfo("xl/worksheets/sheet1.xml")
    start = info.header_offset + 30 + len(info.filename) + len(info.extra)
    raw[start + 5] ^= 0xFF  # one flipped byte of the compressed sheet
    (tmp_path / "crc.xlsx").write_bytes(bytes(raw))
    code, _, err = run(capsys, "map", tmp_path / "crc.xlsx")
    assert code == 2 and "damaged workbook" in err and "Traceback" not in err
    # a part that unpacks beyond the input cap (here lowered to 64 kB), whatever size it declares
    from stabilizer.io import tables

    monkeypatch.setattr(tables, "MAX_INPUT_BYTES", 64 * 1024)
    big = _xlsx_with_sheet_xml(tmp_path / "big.xlsx", lambda xml: xml.replace(b"<sheetData>", b"<sheetData>"
                                                                              + b" " * 200_000))
    code, _, err = run(capsys, "map", big)
    assert code == 2 and "unpacks to more than" in err


def test_a_unit_the_parser_would_take_forever_over_is_refused(tmp_path, capsys):
    for unit, words in (("m**9**9**9", "chained exponents"), ("m**2**2**2**2**2", "chained exponents"),
                        ("m**99", "out of range"), ("m" + "*m" * 40, "characters"),
                        ("(" * 5 + "9**12" + ")**12" * 5, "chained exponents"),  # through parentheses
                        ("((9**12)*m)**12", "a group with an exponent inside"),
                        ("m*9⁹⁹⁹⁹⁹⁹", "out of range")):  # superscripts, as pint reads them
        path = tmp_path / "units.csv"
        path.write_text(HEADER.replace("KG [m]", f"KG [{unit}]") + "\n" + ROW + "\n")
        start = time.monotonic()
        code, _, err = cli("map", path, timeout=60)
        assert code == 2 and words in err and "Traceback" not in err and time.monotonic() - start < 30, err


def test_no_output_replaces_a_file_the_command_read(tmp_path, capsys):
    """A moment table named inside the vessel file is an input too: --csv and --out never replace it,
    and validate never replaces its vessel file with a summary; nothing is written."""
    (tmp_path / "rao.csv").write_text("omega [rad/s],moment [kN*m/m]\n0.3,10\n0.6,40\n0.9,90\n1.2,120\n")
    path = vessel_file(tmp_path, extra_header=",moment_table", extra=",rao.csv")
    table = (tmp_path / "rao.csv").read_text()
    code, _, err = run(capsys, "periodic", "--vessel", path, "--kappa", "0.5", "--Q", "1", "--eta", "1:1:1",
                       "--csv", tmp_path / "rao.csv")
    assert code == 2 and "is the input file" in err
    assert (tmp_path / "rao.csv").read_text() == table
    points = [{"omega [rad/s]": w, "moment [kN*m/m]": m} for w, m in ((0.3, 10), (0.6, 40), (0.9, 90), (1.2, 120))]
    (tmp_path / "rao.json").write_text(json.dumps(points))
    path = vessel_file(tmp_path, extra_header=",moment_table", extra=",rao.json", file="ship_json.csv")
    code, _, err = run(capsys, "design", path, "--out", tmp_path / "rao", "--no-pdf", "--quiet", "--no-nonlinear")
    assert code == 2 and "is the input file" in err and not (tmp_path / "rao.html").exists()
    assert json.loads((tmp_path / "rao.json").read_text()) == points
    (tmp_path / "v").mkdir()
    victim = vessel_file(tmp_path / "v", file="summary.csv")
    before = victim.read_text()
    code, _, err = run(capsys, "validate", "--vessel", victim, "--kappa", "0.5", "--Q", "1", "--eta", "1:1:1",
                       "--out", victim.parent)
    assert code == 2 and "is the input file" in err and victim.read_text() == before
    assert not (victim.parent / "comparison.csv").exists()


def test_an_output_link_is_written_through_and_a_link_to_a_system_path_refused(tmp_path, capsys):
    (tmp_path / "target.csv").write_text("old\n")
    os.symlink("target.csv", tmp_path / "link.csv")
    code, _, _ = run(capsys, "periodic", *PARAMS, "--eta", "1:1:1", "--csv", tmp_path / "link.csv")
    assert code == 0 and os.path.islink(tmp_path / "link.csv")
    assert (tmp_path / "target.csv").read_text().startswith("eta,")
    os.symlink("/proc/self/fd/1", tmp_path / "stdout.csv")
    code, _, err = run(capsys, "periodic", *PARAMS, "--eta", "1:1:1", "--csv", tmp_path / "stdout.csv")
    assert code == 2 and "Traceback" not in err and os.path.islink(tmp_path / "stdout.csv")


def test_a_figure_that_fails_is_that_rows_alone(tmp_path, capsys, monkeypatch):
    from stabilizer.output import plotting

    def broken(row):
        raise ValueError("Contour levels must be increasing")

    monkeypatch.setattr(plotting, "plot_qk_map", broken)
    path = vessel_file(tmp_path)
    code, _, err = run(capsys, "design", path, "--out", tmp_path / "r", "--no-pdf", "--quiet", "--no-nonlinear")
    assert code == 0 and "Traceback" not in err
    assert "(Q, κ) map could not be drawn" in (tmp_path / "r.html").read_text()


def test_a_symlink_loop_as_moment_table_and_an_undecodable_file_name(tmp_path, capsys):
    os.symlink("b.csv", tmp_path / "a.csv")
    os.symlink("a.csv", tmp_path / "b.csv")
    path = vessel_file(tmp_path, extra_header=",moment_table", extra=",a.csv")
    code, _, err = run(capsys, "map", path)
    assert code == 2 and "symbolic-link loop" in err and "Traceback" not in err
    code, _, err = run(capsys, "map", path, "--allow-external-tables")
    assert code == 2 and "symbolic-link loop" in err and "Traceback" not in err
    odd = Path(os.fsdecode(bytes(tmp_path / "plain.csv").replace(b"plain", b"bad\xff")))
    shutil.copy(vessel_file(tmp_path, file="plain.csv"), odd)
    code, _, err = run(capsys, "design", odd, "--out", tmp_path / "odd", "--no-pdf", "--quiet", "--no-nonlinear")
    assert code == 0 and "Traceback" not in err and "\\udcff" in (tmp_path / "odd.html").read_text()
    code, _, err = run(capsys, "study", odd, "--out", tmp_path / "st", "--workers", "1", "--quiet")
    assert code == 0 and (tmp_path / "st" / "summary.html").exists()


def test_another_files_text_is_not_repeated_and_tampered_checkpoints_are_recomputed(tmp_path, capsys):
    (tmp_path / "rao.csv").write_text("omega [SECRETUNIT],moment [kN*m/m]\n0.3,10\n")
    path = vessel_file(tmp_path, extra_header=",moment_table", extra=",rao.csv")
    code, _, err = run(capsys, "map", path)
    assert code == 2 and "SECRETUNIT" not in err and "rao.csv, row 1" in err
    path = vessel_file(tmp_path, file="ok.csv")
    out = tmp_path / "s"
    assert run(capsys, "study", path, "--out", out, "--workers", "1", "--quiet")[0] == 0
    table = (out / "results.csv").read_text()
    (checkpoint,) = list((out / "cases").glob("*.json"))
    doc = json.loads(checkpoint.read_text())
    for field, value in (("status", "\u001b[31mpwned"), ("Q", [1, 2]), ("injected", "x")):
        tampered = {**doc, "records": [{**doc["records"][0], field: value}]}
        checkpoint.write_text(json.dumps(tampered))
        code, _, err = cli("study", path, "--out", out, "--workers", "1", "--quiet", timeout=120)
        assert code == 0 and "Traceback" not in err and (out / "results.csv").read_text() == table


def test_template_output_path_checks(tmp_path, capsys):
    (tmp_path / "file").write_text("")
    for target, words in ((tmp_path / "file" / "t.csv", "is a file, not a directory"),
                          (tmp_path / ("x" * 300 + ".csv"), "bytes long")):
        code, _, err = run(capsys, "template", target)
        assert code == 2 and words in err and "Traceback" not in err
    assert run(capsys, "template", tmp_path / "new" / "dir" / "t.csv")[0] == 0


def test_a_negligible_absorber_is_bad_input(tmp_path, capsys):
    cells = HEADER.split(",")
    for column, value, words in (("absorber_mass", "1e-20", "no effect"),):
        row = next(csv.reader([ROW]))
        row[next(i for i, c in enumerate(cells) if c.startswith(column))] = value
        path = tmp_path / f"{column}.csv"
        with open(path, "w", newline="") as f:
            csv.writer(f).writerows([cells, row])
        code, _, err = run(capsys, "map", path)
        assert code == 2 and column in err and words in err, err


def test_names_that_look_the_same_are_duplicates(tmp_path, capsys):
    """'Ship' and 'Ship' with a zero-width space, or 'Café' in NFC and NFD, would be two rows that no
    reader of the report can tell apart."""
    for first, second in (("Ship", "Ship\u200b"), ("Caf\u00e9", "Cafe\u0301"), ("Ship", "\uff33hip")):
        row = next(csv.reader([ROW]))
        rows = []
        for name in (first, second):
            row[0] = name
            rows.append(list(row))
        path = tmp_path / "twins.csv"
        with open(path, "w", newline="", encoding="utf-8") as f:
            csv.writer(f).writerows([HEADER.split(","), *rows])
        code, _, err = run(capsys, "map", path)
        assert code == 2 and "duplicated vessel name (first used in row 2)" in err, (first, second, err)


def test_yaml_names_stay_the_text_written(tmp_path, capsys):
    """YAML 1.1's implicit types would rename vessels (NO → False, 1.10 → 1.1, a date): a name, a system
    and the notes stay their text, numbers are parsed from theirs as every file's cells are, ~ is empty,
    and a yes/no in a number column is refused naming the column."""
    rows = []
    for name in ("NO", "1.10", "2024-01-05", "yes", "0x10"):
        rows.append("\n  ".join([f"- name: {name}", "system: I", "displacement [t]: 9.5e2", "KG [m]: 4.10",
                                    "KM [m]: 4.72", "roll_inertia [t*m^2]: 15200", "roll_period [s]: 10.19",
                                    "wave_moment [kN*m]: 80.9", "absorber_mass [t]: 3.4", "absorber_KG [m]: 4.2",
                                    "roll_damping_ratio [-]: 0.05", "depth [m]: ~", "notes: 1.10"]))
    path = tmp_path / "names.yaml"
    path.write_text("\n".join(rows) + "\n")
    code, out, _ = run(capsys, "map", path, "--json")
    assert code == 0
    vessels = json.loads(out)["vessels"]
    assert [v["name"] for v in vessels] == ["NO", "1.10", "2024-01-05", "yes", "0x10"]
    from stabilizer.io import read_vessels

    rows = read_vessels(path)
    assert rows[0].vessel.displacement == 950e3 and rows[0].vessel.KG == 4.1 and rows[0].vessel.notes == "1.10"
    assert rows[0].vessel.depth is None
    path.write_text(path.read_text().replace("KG [m]: 4.10", "KG [m]: yes", 1))
    code, _, err = run(capsys, "map", path)
    assert code == 2 and "column 'KG [m]'" in err and "not a number" in err


def test_a_workbook_is_read_from_its_active_visible_sheet(tmp_path, capsys):
    """No hidden sheet is read silently: the active sheet is read if visible (the template's explanation
    sheet never), else the one visible sheet; several visible and none that serves is refused naming them;
    the command says which sheet it read."""
    import openpyxl

    from stabilizer.errors import InputError
    from stabilizer.io.tables import read_table

    rows = list(csv.reader((ROOT / "vessels" / "paper_ship.csv").read_text().splitlines()))

    def book(name, sheets, active, hidden=()):
        wb = openpyxl.Workbook()
        wb.remove(wb.active)
        for title in sheets:
            ws = wb.create_sheet(title)
            for r in rows if title == "vessels" else [["decoy", "header"], ["1", "2"]]:
                ws.append([float(c) if c.replace(".", "", 1).isdigit() else (c or None) for c in r])
            ws.sheet_state = "hidden" if title in hidden else "visible"
        wb.active = sheets.index(active)
        path = tmp_path / name
        wb.save(path)
        return path

    def sheet(path):
        return read_table(path, vessels=True).sheet

    assert sheet(book("a.xlsx", ["old", "vessels"], "vessels", hidden=["old"])) == "vessels"
    assert sheet(book("b.xlsx", ["vessels", "notes"], "notes")) == "notes"  # the active one
    assert sheet(book("c.xlsx", ["vessels", "columns"], "columns")) == "vessels"
    assert sheet(book("d.xlsx", ["old", "vessels"], "old", hidden=["old"])) == "vessels"
    assert read_table(book("g.xlsx", ["old", "scatter"], "scatter", hidden=["old"])).sheet == "scatter"  # not vessels
    crafted = book("e.xlsx", ["old", "vessels", "notes", "more"], "vessels", hidden=["old"])
    import zipfile  # a file can name a hidden sheet active (openpyxl itself would not save one)

    with zipfile.ZipFile(crafted) as z:
        parts = {n: z.read(n) for n in z.namelist()}
    parts["xl/workbook.xml"] = parts["xl/workbook.xml"].replace(b'activeTab="1"', b'activeTab="0"')
    with zipfile.ZipFile(crafted, "w") as z:
        for n, data in parts.items():
            z.writestr(n, data)
    with pytest.raises(InputError, match=r"3 visible sheets \('vessels', 'notes', 'more'\) and its active sheet "
                                         r"'old' is hidden: name the one to read with --sheet NAME"):
        read_table(crafted, vessels=True)
    code, _, err = run(capsys, "map", book("f.xlsx", ["old", "vessels"], "vessels", hidden=["old"]))
    assert code == 0 and "note: read sheet 'vessels'" in err


def test_a_units_mapping_never_chooses_silently(tmp_path, capsys):
    """A 'units' entry that disagrees with the header's own unit (compared to rounding), or a
    column given twice in names that differ only in case, is an error naming it; an entry for a column the
    records leave out is fine (the template lists every column)."""
    record = "\n    ".join(["- name: a", "system: I", "displacement [t]: 936", "KG [m]: 3.69", "KM [m]: 4.42",
                            "roll_inertia [t*m^2]: 12655", "roll_period [s]: 8.63", "wave_moment [kN*m]: 163",
                            "absorber_mass [t]: 28.8", "absorber_KG [m]: 1.56", "roll_damping_ratio [-]: 0.05"])
    path = tmp_path / "u.yaml"
    for units, code_wanted, words in (("{KG: ft}", 2, "the header's unit 'm' and the 'units' mapping's 'ft' disagree"),
                                      ("{KG: m, kg: ft}", 2, "'units' gives the column 'kg' twice"),
                                      ("{kg: ft}", 2, "the 'units' mapping's 'ft' disagree"),
                                      ("{depth: m, KG: metre}", 0, "")):
        path.write_text(f"units: {units}\nvessels:\n  " + record.replace("\n    ", "\n    ") + "\n")
        code, _, err = run(capsys, "map", path)
        assert code == code_wanted and words in err, err


def test_utf32_files_are_named_as_such(tmp_path, capsys):
    """A UTF-32 vessel file with its byte-order mark is read; one without is named (not 'a binary file'), as
    is UTF-16 without its mark."""
    text = (ROOT / "vessels" / "paper_ship.csv").read_text(encoding="utf-8")
    (tmp_path / "marked.csv").write_bytes(text.encode("utf-32"))
    code, _, _ = run(capsys, "map", tmp_path / "marked.csv")
    assert code == 0
    for codec, name in (("utf-32-le", "UTF-32"), ("utf-32-be", "UTF-32"), ("utf-16-le", "UTF-16")):
        (tmp_path / "bare.csv").write_bytes(text.encode(codec))
        code, _, err = run(capsys, "map", tmp_path / "bare.csv")
        assert code == 2 and f"looks like {name} text without a byte-order mark" in err, err


def test_messages_echo_no_huge_value_and_no_python_advice(capsys):
    """A 30 000-character argument is not echoed back whole, and a 5000-digit number gets a user's message,
    not Python's advice to programmers (sys.set_int_max_str_digits)."""
    code, _, err = run(capsys, "tune", "--system", "X" * 30000)
    assert code == 2 and len(err) < 2000 and "(30000 characters)" in err
    code, _, err = run(capsys, "tune", "--system", "I", "--eps", "0.02", "--mu", "0.01", "--alpha", "1",
                       "--kappa0", "0.05", "--starts", "9" * 5000)
    assert code == 2 and "set_int_max_str_digits" not in err and "expected a whole number of starts from 1" in err


def test_a_path_with_control_characters_is_echoed_escaped(tmp_path, capsys):
    """A file name with a newline (or an escape) cannot forge a line of output: every echoed path shows it
    as its escape, in a row's problem and in the messages that name the source file."""
    folder = tmp_path / "evil\ndir"
    folder.mkdir()
    path = folder / "bad\x1b[2Kname.csv"
    path.write_text((ROOT / "vessels" / "paper_ship.csv").read_text().replace(",I,", ",IV,"))
    code, _, err = run(capsys, "map", path)
    assert code == 2 and "evil\\ndir/bad\\u001b[2Kname.csv, row 2" in err and err.count("\n") == 1


def test_the_templates_read_back_filled_whichever_sheet_is_active(tmp_path, capsys):
    """The tool's own templates, filled with the required columns only: the YAML one (its 'units' mapping
    lists every column) reads back, and the XLSX one reads its vessels whether saved on the 'vessels',
    'columns' or 'RAO' tab; an XLS opens at its first sheet."""
    import openpyxl
    import yaml

    from stabilizer.io import read_vessels
    from stabilizer.io.tables import _active_sheet

    required = {"name": "a", "system": "I", "displacement": 936, "KG": 3.69, "KM": 4.42, "roll_inertia": 12655,
                "roll_period": 8.63, "wave_moment": 163, "absorber_mass": 28.8, "absorber_KG": 1.56,
                "roll_damping_ratio": 0.05}
    assert run(capsys, "template", tmp_path / "t.yaml")[0] == 0
    doc = yaml.safe_load((tmp_path / "t.yaml").read_text())
    doc["vessels"] = [required]
    (tmp_path / "t.yaml").write_text(yaml.safe_dump(doc))
    assert read_vessels(tmp_path / "t.yaml")[0].vessel.KG == 3.69
    assert run(capsys, "template", tmp_path / "t.xlsx")[0] == 0
    book = openpyxl.load_workbook(tmp_path / "t.xlsx")
    ws = book["vessels"]
    header = [c.value for c in ws[1]]
    ws.append([required.get(h.split(" [")[0]) if h else None for h in header])
    for active in ("vessels", "columns", "RAO"):
        book.active = book.sheetnames.index(active)
        book.save(tmp_path / f"t_{active}.xlsx")
        assert read_vessels(tmp_path / f"t_{active}.xlsx")[0].name == "a", active
    assert _active_sheet(b"\xd0\xcf\x11\xe0", ".xls", ["Sheet1", "Sheet2"]) == "Sheet1"
