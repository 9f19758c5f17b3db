"""Tuning speed and quality: ours against scipy's differential evolution, side by side.

The problem (issue 4): System I, 3-variable minimax of R over the band 0.8–1.2 with
400 band points, varying Q ∈ [0.5, 1.5], κ ∈ [1e-3, 2], α ∈ [−0.9, 4] at ε = 0.02,
μ = 0.01, κ0 = 0.05.

  ours       stabilizer.analysis.tuning.tune: IPOPT from 4 starts, local reduction / exchange,
             certification (the band peak bracketed and proven: Hamiltonian test, Boyd–Balakrishnan);
  baseline   scipy.optimize.differential_evolution on the grid objective
             max_j R(η_j) over the same 400 points, vectorised over η, tol=1e-8,
             polish on (the issue's fair baseline).

Both answers are certified by the same routine (the proven bracket's lower bound, closed to
1e-9); the comparison is of the certified objectives. Goals: ours ≥ 5× faster at an equal or better certified
objective, and ≤ 0.3 s median.
Cold start (issue 13): one `stabilizer tune` process (the same 3-variable problem from the
command line) against one `stabilizer curve` process on the same parameters (400 band
points), medians of alternating runs; goal: tune within 0.35 s of curve. The warm solve (the
first figure) must stay at or under the 28 ms it took when the issue was filed.
Run:  python benchmarks/bench_tuning.py [repeats] [cold-repeats]
"""

from __future__ import annotations

import statistics
import sys
import time

import numpy as np

from stabilizer.models.parameters import Params
from stabilizer.models import SYSTEM_I
from stabilizer.analysis.tuning import Bounds, tune

BASE = Params(eps=0.02, mu=0.01, alpha=1.0, kappa0=0.05, kappa=0.1, Q=1.0)
BAND = (0.8, 1.2)
BOUNDS = Bounds(Q=(0.5, 1.5), kappa=(1e-3, 2.0), alpha=(-0.9, 4.0))
ETA = np.linspace(BAND[0], BAND[1], 400)


def grid_objective(z):
    """max_j R(η_j): the baseline's objective, vectorised over the 400 band points."""
    p = BASE.replace(Q=z[0], kappa=z[1], alpha=z[2])
    return float(SYSTEM_I.harmonic_balance(p, ETA).R.max())


def certified(z) -> float:
    return SYSTEM_I.certify(BASE.replace(Q=z[0], kappa=z[1], alpha=z[2]), BAND).peak_R


def ours():
    r = tune("I", BASE, objective="minimax", band=BAND, vary=("Q", "kappa", "alpha"), bounds=BOUNDS, n_band=400)
    return r, np.array([r.Q, r.kappa, r.alpha])


def baseline(seed):
    from scipy.optimize import differential_evolution

    res = differential_evolution(grid_objective, [BOUNDS.Q, BOUNDS.kappa, BOUNDS.alpha], tol=1e-8, polish=True,
                                 seed=seed)
    return res, res.x


CLI = ["--system", "I", "--eps", "0.02", "--mu", "0.01", "--alpha", "1", "--kappa0", "0.05", "--kappa", "0.1",
       "--Q", "1", "--json"]


def cold_start(repeats: int = 5) -> tuple[float, float]:
    """Median wall times (s) of fresh `stabilizer curve` and `stabilizer tune` processes."""
    import subprocess

    def run(*args):
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "stabilizer.cli", *args], stdout=subprocess.DEVNULL, check=True)
        return time.perf_counter() - t0

    curve, tuned = [], []
    for _ in range(repeats):
        curve.append(run("curve", *CLI, "--eta", "0.8:1.2:400"))
        tuned.append(run("tune", *CLI))
    return statistics.median(curve), statistics.median(tuned)


def main(repeats: int = 5, cold_repeats: int = 5) -> dict:
    ours()  # build the NLPs once (cached for every later solve), import scipy & casadi
    t_ours, t_base = [], []
    for i in range(repeats):
        t0 = time.perf_counter()
        result, z_ours = ours()
        t_ours.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        res, z_base = baseline(seed=i)
        t_base.append(time.perf_counter() - t0)
    build_t0 = time.perf_counter()
    from stabilizer.analysis.tuning.nlp import TuningNLP

    TuningNLP(SYSTEM_I, "minimax", 16, 1, False, 2)
    t_build = time.perf_counter() - build_t0
    c_ours, c_base = certified(z_ours), certified(z_base)
    m_ours, m_base = statistics.median(t_ours), statistics.median(t_base)
    print(f"System I minimax, vary Q, κ, α; band {BAND[0]}–{BAND[1]}, 400 points; median of {repeats}")
    print(f"  ours      {1e3 * m_ours:8.1f} ms   status {result.status}, {result.iterations} IPOPT iterations, "
          f"{len(result.starts)} starts")
    print(f"  baseline  {1e3 * m_base:8.1f} ms   differential_evolution (tol=1e-8, polish), {res.nfev} evaluations")
    print(f"  (one NLP build, done once and cached: {1e3 * t_build:.1f} ms)")
    print("designs (Q, κ, α)")
    print(f"  ours      {z_ours.round(6).tolist()}   grid peak {grid_objective(z_ours):.9f}")
    print(f"  baseline  {z_base.round(6).tolist()}   grid peak {grid_objective(z_base):.9f}")
    print("certified peak R over the continuous band (the same proven bracket for both)")
    print(f"  ours      {c_ours:.9f}")
    print(f"  baseline  {c_base:.9f}   ({100 * (c_base / c_ours - 1):+.4f} % against ours)")
    if cold_repeats:
        t_curve, t_tune = cold_start(cold_repeats)
        print(f"cold start, one process each, median of {cold_repeats}")
        print(f"  stabilizer curve          {1e3 * t_curve:8.1f} ms")
        print(f"  stabilizer tune           {1e3 * t_tune:8.1f} ms   (tune − curve {1e3 * (t_tune - t_curve):.0f} ms)")
    print("ratios (same run)")
    print(f"  baseline / ours time        {m_base / m_ours:6.1f}×   goal ≥ 5×: {'met' if m_base >= 5 * m_ours else 'MISSED'}")
    print(f"  ours median                 {1e3 * m_ours:6.1f} ms  goal ≤ 300 ms: {'met' if m_ours <= 0.3 else 'MISSED'}")
    print(f"  certified objective         {'equal or better' if c_ours <= c_base * (1 + 1e-9) else 'WORSE'}")
    print(f"  warm solve                  {1e3 * m_ours:6.1f} ms  goal ≤ 28 ms (issue 13): "
          f"{'met' if m_ours <= 0.028 else 'MISSED'}")
    figures = {}
    if cold_repeats:
        figures = {"cold_curve": t_curve, "cold_tune": t_tune}
        print(f"  cold tune − cold curve      {1e3 * (t_tune - t_curve):6.0f} ms  goal ≤ 350 ms: "
              f"{'met' if t_tune - t_curve <= 0.35 else 'MISSED'}")
    return {**figures, "ours": m_ours, "baseline": m_base, "certified_ours": c_ours, "certified_baseline": c_base,
            "status": result.status}


if __name__ == "__main__":
    main(*(int(a) for a in sys.argv[1:3]))
