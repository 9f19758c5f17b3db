"""``stabilizer study``: a real process killed with SIGKILL or interrupted with Ctrl-C, rerun
with the same command, gives the same table as an uninterrupted run; and bad input."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from stabilizer.cli import main
from stabilizer.pipelines.study.fleet import fleet_csv

ROOT = Path(__file__).resolve().parents[2]
SHIP = str(ROOT / "vessels" / "paper_ship.csv")
RUN = "import sys\nfrom stabilizer.cli import main\nsys.exit(main(sys.argv[1:]))\n"
N = 160  # rows: a few seconds of work on two workers


def study_command(fleet, out):
    return [sys.executable, "-c", RUN, "study", str(fleet), "--out", str(out), "--workers", "2"]


@pytest.fixture(scope="module")
def fleet(tmp_path_factory):
    path = tmp_path_factory.mktemp("fleet") / "fleet.csv"
    path.write_text(fleet_csv(N, seed=11))
    return path


@pytest.fixture(scope="module")
def reference(fleet, tmp_path_factory):
    """An uninterrupted run of the same study."""
    out = tmp_path_factory.mktemp("reference") / "study"
    proc = subprocess.run(study_command(fleet, out) + ["--quiet"], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    return out


def checkpoints(out: Path) -> int:
    """Finished cases: the checkpoint files (not the temporaries of a write in progress)."""
    if not (out / "cases").exists():
        return 0
    return sum(1 for p in (out / "cases").glob("*.json") if not p.name.startswith("."))


def start_and_stop(fleet, out, how):
    """Start the study, wait for some checkpoints, then stop it with SIGKILL (the main
    process only, as `kill -9 PID`) or SIGINT (the whole process group, as Ctrl-C)."""
    logs = out.parent / f"{how}.stdout", out.parent / f"{how}.stderr"
    with open(logs[0], "w") as stdout, open(logs[1], "w") as stderr:
        # the study starts with Ctrl-C's default disposition, as from a terminal: an ignored SIGINT would be
        # inherited from this test process (some library of an earlier test may leave it ignored), and a
        # process that starts with SIGINT ignored keeps it ignored (POSIX; nohup relies on it)
        proc = subprocess.Popen(study_command(fleet, out), stdout=stdout, stderr=stderr, start_new_session=True,
                                preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 300
    while checkpoints(out) < 25:
        assert proc.poll() is None, logs[1].read_text()
        assert time.monotonic() < deadline
        time.sleep(0.02)
    if how == "kill":
        os.kill(proc.pid, signal.SIGKILL)
    else:
        os.killpg(proc.pid, signal.SIGINT)
    code = proc.wait(timeout=120)
    # no process of the study outlives it (the workers end with their parent)
    deadline = time.monotonic() + 30
    while _group_alive(proc.pid):
        assert time.monotonic() < deadline, "worker processes outlived the killed study"
        time.sleep(0.1)
    return code, logs[0].read_text(), logs[1].read_text()


def _group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    return True


def assert_same_table(out, reference):
    assert (out / "results.csv").read_bytes() == (reference / "results.csv").read_bytes()
    table = pd.read_csv(out / "results.csv")
    assert list(table["case"]) == list(range(N))  # no duplicated or missing rows
    assert table["status"].eq("optimal").all()
    assert pd.read_excel(out / "results.xlsx", engine="calamine").equals(
        pd.read_excel(reference / "results.xlsx", engine="calamine"))


@pytest.mark.slow
def test_kill_9_and_resume(fleet, reference, tmp_path):
    out = tmp_path / "study"
    code, _, _ = start_and_stop(fleet, out, "kill")
    assert code == -signal.SIGKILL
    done = checkpoints(out)
    assert 25 <= done < N and not (out / "results.csv").exists()
    proc = subprocess.run(study_command(fleet, out) + ["--json"], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    doc = json.loads(proc.stdout)
    assert doc["run"]["reused"] == done and doc["run"]["computed"] == N - done
    assert not [p for p in (out / "cases").iterdir() if p.name.startswith(".")]  # no temporaries left
    assert_same_table(out, reference)


@pytest.mark.slow
def test_ctrl_c_and_resume(fleet, reference, tmp_path):
    out = tmp_path / "study"
    code, stdout, stderr = start_and_stop(fleet, out, "int")
    assert code == 130, stderr
    assert "interrupted:" in stderr and "rerun the same command to resume" in stderr
    assert "Traceback" not in stderr and stdout == ""
    done = checkpoints(out)
    assert done < N and not (out / "results.csv").exists()
    proc = subprocess.run(study_command(fleet, out) + ["--quiet"], capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr
    assert f"{done} resumed from checkpoints" in proc.stdout
    assert_same_table(out, reference)


def test_study_json_and_files(capsys, tmp_path):
    out = tmp_path / "s"
    code = main(["study", str(ROOT / "vessels" / "paper_vessels.csv"), "--out", str(out), "--workers", "1",
                 "--mass-ratios", "0.005,0.02", "--objective", "minimax,rms", "--sea-state", "jonswap:2:8.63",
                 "--json"])
    captured = capsys.readouterr()
    assert code == 0, captured.err
    doc = json.loads(captured.out)
    assert doc["counts"] == {"optimal": 6, "skipped": 2}  # the TLP has no rms (System II)
    assert sorted(Path(f).name for f in doc["files"]) == ["results.csv", "results.xlsx", "summary.html",
                                                          "summary.json"]
    table = pd.read_csv(out / "results.csv")
    assert len(table) == 8 and set(table["objective"]) == {"minimax", "rms"}
    ship = table[(table["system"] == "I") & (table["mass_ratio"] == 0.02)].set_index("objective")
    # in its own sea state the rms-tuned tank rolls less than the minimax-tuned one
    assert ship.loc["rms", "sigma_tuned_deg"] < ship.loc["minimax", "sigma_tuned_deg"] < ship.loc["rms",
                                                                                                 "sigma_bare_deg"]
    html = (out / "summary.html").read_text()
    assert "<svg" in html and "roll reduction against mass ratio" in html.lower()
    summary = json.loads((out / "summary.json").read_text())
    assert summary["tables"][0]["mass_ratios"] == [0.005, 0.02]


@pytest.mark.parametrize("argv, words", [
    (["study", SHIP, "--sea-state", "jonswap:2"], "argument --sea-state: invalid value 'jonswap:2'"),
    (["study", SHIP, "--sea-state", "pm:2:8:3.3"], "γ is the JONSWAP peak factor"),
    (["study", SHIP, "--mass-ratios", "0.01,1.5"], "option --mass-ratios: invalid value 0.01,1.5"),
    (["study", SHIP, "--objective", "fastest"], "valid objectives are minimax, mean, h2, rms"),
    (["study", SHIP, "--objective", "rms"], "option --objective rms: no sea state"),
    (["study", SHIP, "--workers", "0"], "argument --workers: invalid value '0'"),
    (["study", SHIP, "--workers", "2", "--scheduler", "tcp://127.0.0.1:9"], "give one of the two"),
    (["study", SHIP, "--band", "1.0"], "a study needs a band A:B"),
    (["study", str(ROOT / "tests" / "corpus" / "bad" / "km_below_kg.csv")], "KM must exceed KG"),
])
def test_bad_input_exit_2(capsys, tmp_path, argv, words):
    code = main(argv + ["--out", str(tmp_path / "s")])
    out, err = capsys.readouterr()
    assert code == 2 and out == "" and "Traceback" not in err
    assert words in err, err
    assert not (tmp_path / "s").exists()  # no output written


def test_unreachable_scheduler(capsys, tmp_path):
    pytest.importorskip("distributed", reason="dask.distributed is the optional 'cluster' extra")
    code = main(["study", SHIP, "--out", str(tmp_path / "s"), "--scheduler", "tcp://127.0.0.1:9", "--quiet"])
    out, err = capsys.readouterr()
    assert code == 2 and out == "" and "Traceback" not in err
    assert "option --scheduler: cannot connect to the dask scheduler tcp://127.0.0.1:9" in err
