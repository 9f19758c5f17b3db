"""The design report for the paper's two vessels (one file, two rows): time per step.

Runs ``stabilizer design vessels/paper_vessels.csv`` in-process (tuning, detuning, the
(Q, κ) map, the exact response of the full equations, HTML, PDF and JSON) and, side by side,
the same without the nonlinear check and without the PDF, to show what each costs.
Goal: ≤ 30 s for the full report. Run:  python benchmarks/bench_design.py
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

from stabilizer.pipelines.report import build_design  # noqa: E402
from stabilizer.output.report.render import write_report  # noqa: E402

VESSELS = Path(__file__).resolve().parents[1] / "vessels" / "paper_vessels.csv"


def run(nonlinear=True, pdf=True):
    steps = []
    t0 = time.perf_counter()
    report = build_design(VESSELS, nonlinear=nonlinear, progress=lambda m: steps.append((m, time.perf_counter())))
    t_build = time.perf_counter() - t0
    with tempfile.TemporaryDirectory() as tmp:
        t1 = time.perf_counter()
        write_report(report, Path(tmp) / "paper_vessels", pdf=pdf)
        t_write = time.perf_counter() - t1
    return t_build, t_write, report


def main() -> dict:
    run(nonlinear=True, pdf=False)  # load the compiled period maps once (first use compiles them)
    full = run()
    light = run(nonlinear=False, pdf=False)
    total = full[0] + full[1]
    print(f"design report, {VESSELS.name}: {len(full[2].rows)} vessels, failures: {full[2].failures or 'none'}")
    print(f"  full report          {total:6.2f} s  (computing {full[0]:.2f} s, HTML+PDF+JSON {full[1]:.2f} s)"
          f"   goal ≤ 30 s: {'met' if total <= 30 else 'MISSED'}")
    print(f"  without nonlinear, without PDF   {light[0] + light[1]:6.2f} s")
    print(f"  ratio full / light   {total / (light[0] + light[1]):.1f}×")
    return {"full": total, "light": light[0] + light[1], "failures": full[2].failures}


if __name__ == "__main__":
    main()
