"""The ship-consistent model against the paper's System I, side by side in one run (issue 12).

The same three jobs on each model, on a realistic ship (j = 42, μj = 0.15, κ0 = 0.08, α = −0.16,
ε = 0.014) and on the paper's settings of System I (ε = 0.02, μ = 0.01, α = 1, κ0 = 0.05):

  curve       harmonic balance at 2000 frequencies (closed form), median of repeats;
  tune        3-variable minimax (Q, κ, α) over η 0.8–1.2, certified (warm: the NLP is built once);
  simulate    the full equations to steady state at 100 frequencies (compiled period map).

Goal: each ship-model figure within 1.5× of System I's (the ship model is System I's equations
with other coupling groups, so it should cost the same).
Run:  python benchmarks/bench_ship.py [repeats]
"""

from __future__ import annotations

import statistics
import sys
import time

import numpy as np

from stabilizer.analysis.nonlinear import simulate
from stabilizer.analysis.tuning import Bounds, tune
from stabilizer.models import SHIP_I, SYSTEM_I, Params, ShipParams

J = 42.0
SHIP = ShipParams(eps=0.014, mu=0.15 / J, alpha=-0.16, kappa0=0.08, kappa=0.5, Q=0.98, inertia_ratio=J)
PAPER = Params(eps=0.02, mu=0.01, alpha=1.0, kappa0=0.05, kappa=0.1, Q=1.0)
CASES = ((SYSTEM_I, PAPER, Bounds(Q=(0.5, 1.5), kappa=(1e-3, 2.0), alpha=(-0.9, 4.0))),
         (SHIP_I, SHIP, Bounds(Q=(0.5, 1.5), kappa=(1e-3, 2.0), alpha=(-1.5, 1.5), mu=(SHIP.mu, SHIP.mu))))
ETA = np.linspace(0.3, 3.0, 2000)
SIM = np.linspace(0.8, 1.2, 100)


def median_time(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main(repeats: int = 5) -> dict:
    figures = {}
    for model, p, bounds in CASES:
        tune(model, p, vary=("Q", "kappa", "alpha"), bounds=bounds)  # build the NLP once
        simulate(model, p, SIM[:2])  # compile/load the period map once
        t_curve = median_time(lambda: model.harmonic_balance(p, ETA), repeats)
        t_tune = median_time(lambda: tune(model, p, vary=("Q", "kappa", "alpha"), bounds=bounds), repeats)
        t_sim = median_time(lambda: simulate(model, p, SIM), max(1, repeats // 2))
        r = tune(model, p, vary=("Q", "kappa", "alpha"), bounds=bounds)
        figures[model.name] = {"curve": t_curve, "tune": t_tune, "simulate": t_sim, "status": r.status}
        print(f"{model.label:<24} curve {1e3 * t_curve:7.2f} ms   tune {1e3 * t_tune:7.1f} ms ({r.status})   "
              f"simulate {1e3 * t_sim:7.1f} ms")
    ratios = {job: figures["I-ship"][job] / figures["I"][job] for job in ("curve", "tune", "simulate")}
    print("ratios ship model / System I (same run)")
    for job, ratio in ratios.items():
        print(f"  {job:<9} {ratio:5.2f}×   goal ≤ 1.5×: {'met' if ratio <= 1.5 else 'MISSED'}")
    return {"figures": figures, "ratios": ratios}


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 5)
