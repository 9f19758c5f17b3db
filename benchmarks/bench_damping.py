"""Quadratic damping against linear damping, side by side in one run (issue 19).

On the stern trawler's U-tube as built (examples/trawler_utube_two_loadings.csv, the departure row):

  linear      the linear tuning of the row (tune_vessel: fill and κ under the level limits, certified);
  quadratic   the quadratic tuning of the duct's loss coefficient K and the fill at the row's wave height
              (damping_tuning: the harmonic equivalent linearisation's band peak, Nelder–Mead from the
              linear design); "with its start" adds the linear tuning it starts from;
  gaussian    the Gaussian equivalent linearisation of σ_φ in a JONSWAP sea (Hs 2 m, Tp 10.2 s; its secant
              relaxation, as the quadratic tuner uses it);
  monte carlo the Monte Carlo of the full equations it matches (16 realisations × 4000 τ, one batch).

Each figure is the median of repeats, warm (the NLP and the integrators built). Goals: a quadratic
tuning within 3× of the linear one; the Gaussian linearisation at least 100× faster than the Monte Carlo.
Run:  python benchmarks/bench_damping.py [repeats]
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

from stabilizer.analysis.nonlinear.equivalent import equivalent_linearisation
from stabilizer.analysis.nonlinear.random import monte_carlo
from stabilizer.io import read_vessels
from stabilizer.models.quadratic import SHIP_I_QUADRATIC
from stabilizer.pipelines.damping_design import damping_tuning
from stabilizer.pipelines.design import tune_vessel
from stabilizer.vessel import map_vessel
from stabilizer.vessel.mapping import vessel_excitation
from stabilizer.waves.spectra import Seaway
from stabilizer.pipelines.spec import DesignSpec, Goal

ROOT = Path(__file__).resolve().parents[1]


def median_time(fn, repeats):
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def main(repeats: int = 5) -> dict:
    mapping = map_vessel(read_vessels(ROOT / "examples" / "trawler_utube_two_loadings.csv")[0])
    band = (0.8, 1.2)
    linear = tune_vessel(mapping, DesignSpec(goal=Goal("minimax", band)))  # build the NLP once
    q = damping_tuning(mapping, linear, band, vary=("fill", "loss"))  # and the integrators' caches
    figures = {"linear": median_time(lambda: tune_vessel(mapping, DesignSpec(goal=Goal("minimax", band))), repeats),
               "quadratic": median_time(lambda: damping_tuning(mapping, linear, band, vary=("fill", "loss")), repeats)}
    figures["with_start"] = figures["linear"] + figures["quadratic"]
    print(f"linear     tune {1e3 * figures['linear']:7.1f} ms   {linear.status}, peak roll "
          f"{57.29577951308232 * linear.certified_peak_R:.4g}°")
    print(f"quadratic  tune {1e3 * figures['quadratic']:7.1f} ms   K = {q.loss:.4g}, peak roll {57.29577951308232 * q.peak_R:.4g}° "
          f"({q.evaluations} evaluations)")
    ratio = figures["quadratic"] / figures["linear"]
    total = figures["with_start"] / figures["linear"]
    print(f"ratio quadratic / linear tuning (same run): {ratio:5.2f}×   goal ≤ 3×: {'met' if ratio <= 3.0 else 'MISSED'}   "
          f"({total:5.2f}× counting the linear tuning it starts from, which the design reports beside it anyway)")

    sea = Seaway("jonswap", 2.0, 10.2)
    S = vessel_excitation(mapping, sea)
    p = q.params
    el = equivalent_linearisation(SHIP_I_QUADRATIC, p, S, secant=True)
    figures["gaussian"] = median_time(lambda: equivalent_linearisation(SHIP_I_QUADRATIC, p, S, secant=True), repeats)
    monte_carlo(SHIP_I_QUADRATIC, p, S, realisations=2, duration=200.0)  # build the integrator
    t0 = time.perf_counter()
    mc = monte_carlo(SHIP_I_QUADRATIC, p, S, realisations=16, duration=4000.0, seed=1)
    figures["monte_carlo"] = time.perf_counter() - t0
    print(f"gaussian   {1e3 * figures['gaussian']:9.1f} ms   σ_φ = {57.29577951308232 * el.sigma_phi:.4g}° "
          f"({el.iterations} iterations)")
    print(f"monte carlo{1e3 * figures['monte_carlo']:9.1f} ms   σ_φ = {57.29577951308232 * mc.sigma_phi:.4g}° "
          f"[{57.29577951308232 * mc.ci_low:.4g}, {57.29577951308232 * mc.ci_high:.4g}] (95 %)")
    speed = figures["monte_carlo"] / figures["gaussian"]
    print(f"ratio monte carlo / gaussian linearisation (same run): {speed:7.1f}×   goal ≥ 100×: "
          f"{'met' if speed >= 100 else 'MISSED'}")
    return {**figures, "ratio": ratio, "ratio_with_start": total, "speedup": speed}


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 5)
