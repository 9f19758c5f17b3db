"""A fleet study of System I minimax tuning: 1000 rows, 1 worker against 2, side by side.

Runs ``stabilizer study FLEET --workers N --json`` as a user would (a fresh process each:
start-up, reading, planning, tuning, checkpoints, CSV/XLSX table and summary report) on a
synthetic fleet (stabilizer.pipelines.study.fleet: the paper's ship, Froude-scaled with seeded
variation), with 1 and with 2 workers, and checks the two tables are identical.
Goals: ≤ 60 s for 1000 rows on this 2-core machine; speed-up from 1 to 2 workers ≥ 1.8×.
Run:  python benchmarks/bench_study.py [ROWS]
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
        print(f"  1000 rows in {w2:.1f} s with 2 workers   goal ≤ 60 s: {'met' if w2 <= 60 else 'MISSED'}")
    print(f"  tables identical: {same}")
    return {"wall_1": w1, "wall_2": w2, "tuning_1": c1, "tuning_2": c2, "same": same, "counts": d2["counts"]}


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 1000)
