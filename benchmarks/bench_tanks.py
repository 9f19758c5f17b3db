"""A tank as built against the point absorber of the same row, side by side in one run (issue 18).

On the stern trawler (vessels/trawler.csv) and on the container ship (examples/):

  point      the row's point absorber, Q and κ tuned (design_vessel: tuning, certificate, physical
             design, detuning table), the trawler's own row;
  u_tube     the same hull with its U-tube as built (examples/trawler_utube_two_loadings.csv, the
             departure row): the fill and κ tuned under the level limits;
  flume      the container ship's free-surface tank (examples/container_flume_tank.csv): depth and κ;
  chart      the U-tube's fill chart (21 loading conditions, GM ± 30 %), for scale.

Each figure is the median of repeats with the NLP already built (warm). Goal: a tank design within
1.5× of the point-absorber design of the same row (u_tube / point).
Run:  python benchmarks/bench_tanks.py [repeats]
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

from stabilizer.io import read_vessels
from stabilizer.pipelines.design import design_vessel
from stabilizer.pipelines.tank_design import fill_chart
from stabilizer.vessel import map_vessel

ROOT = Path(__file__).resolve().parents[1]


def median_time(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main(repeats: int = 7) -> dict:
    rows = {"point": read_vessels(ROOT / "vessels" / "trawler.csv")[0],
            "u_tube": read_vessels(ROOT / "examples" / "trawler_utube_two_loadings.csv")[0],
            "flume": read_vessels(ROOT / "examples" / "container_flume_tank.csv")[0]}
    figures = {}
    for name, row in rows.items():
        mapping = map_vessel(row)
        d = design_vessel(mapping)  # build the NLP once
        figures[name] = median_time(lambda: design_vessel(mapping), repeats)
        print(f"{name:<7} design {1e3 * figures[name]:7.1f} ms   {d.result.status}, roll {d.physical.roll_deg:.4g}° "
              f"(bare {d.physical.bare_roll_deg:.4g}°)"
              + (f", fill {d.physical.tank['fill']:.4g} m" if d.physical.tank else ""))
    mapping = map_vessel(rows["u_tube"])
    d = design_vessel(mapping, detune=False)
    figures["chart"] = median_time(lambda: fill_chart(mapping, d.result.params, (0.8, 1.2)), max(1, repeats // 3))
    print(f"chart   {1e3 * figures['chart']:7.1f} ms   (21 loading conditions)")
    ratio = figures["u_tube"] / figures["point"]
    print(f"ratio tank / point absorber of the same row (same run): {ratio:5.2f}×   goal ≤ 1.5×: "
          f"{'met' if ratio <= 1.5 else 'MISSED'}")
    print(f"ratio flume tank / point absorber: {figures['flume'] / figures['point']:5.2f}× (another ship)")
    return {**figures, "ratio": ratio}


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 7)
