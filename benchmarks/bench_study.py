"""A fleet study of System I minimax tuning: 1000 rows, 1 worker against 2, side by side; and the
same study on a dask LocalCluster at two sizes, for its scaling in time and memory.

Runs ``stabilizer study FLEET --workers N --json`` as a user would (a fresh process each:
start-up, reading, planning, tuning, checkpoints, CSV/XLSX table and summary report) on a
synthetic fleet (stabilizer.pipelines.study.fleet: the paper's ship, Froude-scaled with seeded
variation), with 1 and with 2 workers, and checks the two tables are identical.
Goals: ≤ 60 s for 1000 rows on this 2-core machine; speed-up from 1 to 2 workers ≥ 1.8×.
Issue 20's goal of ≤ 8 s for 1000 rows is printed beside it (not met: see docs/performance.md).

Scaling: ``stabilizer study FLEET --scheduler ADDRESS`` on a LocalCluster of 2 one-thread worker
processes, at SMALL and 4 × SMALL rows: the time per case and the peak memory of the command (its
resident set, which holds no table: the records stay in the checkpoints and the tables are streamed)
and of the busiest worker. Goals: time per case at 4× the rows within 1.25× (linear time); the
command's peak memory grows by less than 25 % (flat; ≤ 1 GB at 10⁵ rows by its slope).
Run:  python benchmarks/bench_study.py [ROWS] [SMALL]
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from stabilizer.pipelines.study.fleet import fleet_csv

RUN = "import sys\nfrom stabilizer.cli import main\nsys.exit(main(sys.argv[1:]))\n"


def study(fleet: Path, out: Path, workers: int) -> tuple[float, dict]:
    start = time.perf_counter()
    proc = subprocess.run([sys.executable, "-c", RUN, "study", str(fleet), "--out", str(out), "--workers",
                           str(workers), "--json", "--quiet"], capture_output=True, text=True)
    wall = time.perf_counter() - start
    if proc.returncode != 0:
        raise SystemExit(f"study failed ({proc.returncode}): {proc.stderr[-2000:]}")
    return wall, json.loads(proc.stdout)


def _communicate(proc):
    """(stdout, stderr) of a process, read together (neither pipe can fill and block), leaving the
    process to be reaped by the caller (os.wait4 gives its peak memory)."""
    import threading

    err = []
    reader = threading.Thread(target=lambda: err.append(proc.stderr.read()))
    reader.start()
    out = proc.stdout.read()
    reader.join()
    return out, err[0]


def scaling(small: int = 500) -> dict:
    """The study on a dask LocalCluster at ``small`` and 4 × ``small`` rows: time per case and memory."""
    import resource

    from distributed import Client, LocalCluster

    sizes, rows_out = (small, 4 * small), []
    with tempfile.TemporaryDirectory() as tmp, \
            LocalCluster(n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1",
                         dashboard_address=None) as cluster, Client(cluster) as client:
        tmp = Path(tmp)
        for n in sizes:
            fleet = tmp / f"fleet{n}.csv"
            fleet.write_text(fleet_csv(n, seed=0))
            before = time.perf_counter()
            proc = subprocess.Popen([sys.executable, "-c", RUN, "study", str(fleet), "--out", str(tmp / f"s{n}"),
                                     "--scheduler", cluster.scheduler_address, "--json", "--quiet"],
                                    stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
            out_text, err_text = _communicate(proc)
            _, status, usage = os.wait4(proc.pid, 0)
            wall = time.perf_counter() - before
            if status != 0:
                raise SystemExit(f"study on dask failed: {err_text[-2000:]}")
            d = json.loads(out_text)
            worker_mb = max(client.run(lambda: resource.getrusage(resource.RUSAGE_SELF).ru_maxrss).values()) / 1024
            rows_out.append({"rows": n, "wall": wall, "per_case_ms": 1e3 * d["run"]["seconds"] / n,
                             "command_mb": usage.ru_maxrss / 1024, "worker_mb": worker_mb, "counts": d["counts"]})
    a, b = rows_out
    print("dask LocalCluster (2 worker processes, 1 thread each), stabilizer study --scheduler; per case: the "
          "computing phase over the rows")
    print(f"  {'rows':>7}{'wall [s]':>10}{'per case [ms]':>15}{'command peak [MB]':>19}{'worker peak [MB]':>18}")
    for r in rows_out:
        print(f"  {r['rows']:7d}{r['wall']:10.1f}{r['per_case_ms']:15.1f}{r['command_mb']:19.0f}{r['worker_mb']:18.0f}")
    ratio = b["per_case_ms"] / a["per_case_ms"]
    growth = b["command_mb"] / a["command_mb"] - 1.0
    slope = (b["command_mb"] - a["command_mb"]) / (b["rows"] - a["rows"])
    at_1e5 = b["command_mb"] + slope * (100_000 - b["rows"])
    print(f"  time per case at {b['rows']} rows / at {a['rows']}: {ratio:.2f}×   goal ≤ 1.25× (linear): "
          f"{'met' if ratio <= 1.25 else 'MISSED'}")
    print(f"  command's peak memory +{100 * growth:.0f} % for 4× the rows   goal < 25 % (flat): "
          f"{'met' if growth < 0.25 else 'MISSED'};  by its slope ({1e3 * slope:.1f} MB per 1000 rows) "
          f"{at_1e5:.0f} MB at 10⁵ rows, goal ≤ 1 GB: {'met' if at_1e5 <= 1024 else 'MISSED'}")
    return {"rows": rows_out, "time_ratio": ratio, "memory_growth": growth, "at_1e5_mb": at_1e5}


def main(rows: int = 1000) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        fleet = tmp / "fleet.csv"
        fleet.write_text(fleet_csv(rows, seed=0))
        study(fleet, tmp / "warm", 1) if rows >= 100 else None  # page caches and imports, as for a user's 2nd run
        w1, d1 = study(fleet, tmp / "one", 1)
        w2, d2 = study(fleet, tmp / "two", 2)
        same = (tmp / "one" / "results.csv").read_bytes() == (tmp / "two" / "results.csv").read_bytes()
    c1, c2 = d1["run"]["seconds"], d2["run"]["seconds"]
    print(f"fleet study, {rows} rows of System I, minimax over η 0.8–1.2, cases {d2['counts']}; "
          f"CPUs here: {os.cpu_count()}")
    print(f"  {'':12}{'wall [s]':>10}{'tuning [s]':>12}{'per case [ms]':>15}   tasks (batch sizes)")
    for label, w, d, c in (("1 worker", w1, d1, c1), ("2 workers", w2, d2, c2)):
        r = d["run"]
        print(f"  {label:12}{w:10.2f}{c:12.2f}{1e3 * r['case_seconds'] / max(r['computed'], 1):15.1f}   "
              f"{r['tasks']} ({r['batch_size_min']}–{r['batch_size_max']})")
    print(f"  speed-up 1 → 2 workers: wall {w1 / w2:.2f}×, tuning phase {c1 / c2:.2f}×   goal ≥ 1.8×: "
          f"{'met' if w1 / w2 >= 1.8 else 'MISSED'} (wall)")
    if rows == 1000:
        print(f"  1000 rows in {w2:.1f} s with 2 workers   goal ≤ 60 s: {'met' if w2 <= 60 else 'MISSED'};  "
              f"issue 20's ≤ 8 s: {'met' if w2 <= 8 else 'MISSED'}")
    print(f"  tables identical: {same}")
    return {"wall_1": w1, "wall_2": w2, "tuning_1": c1, "tuning_2": c2, "same": same, "counts": d2["counts"]}


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 1000)
    scaling(int(sys.argv[2]) if len(sys.argv) > 2 else 500)
