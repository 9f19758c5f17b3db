"""Exact periodic orbits with stability: 200 η points by shooting and continuation.

Figures 11/12's settings (ε = 0.02, μ = 0.01, κ0 = 0.05, κ = 0.02, α = 1), band 0.8–1.2,
200 requested frequencies. Timed side by side: the continuation alone, and with the
up/down sweeps that seed every branch a sweep can reach (the default of
``stabilizer periodic``); both must give the same orbits here (one branch).
Goal: 200 points with stability ≤ 2 s.
Run:  python benchmarks/bench_periodic.py
"""

from __future__ import annotations

import time

import numpy as np

from stabilizer.analysis.nonlinear.compare import FIGURE_SETTINGS
from stabilizer.analysis.nonlinear.periodic import periodic_orbits

ETA = np.linspace(0.8, 1.2, 200)


def main(n: int = 200) -> dict:
    eta = np.linspace(0.8, 1.2, n)
    figures = {}
    for key in (("I", 1.1), ("II", 2.05)):
        p = FIGURE_SETTINGS[key]
        periodic_orbits(key[0], p, eta[:3], sweeps=False)  # load the compiled period map
        t0 = time.perf_counter()
        bare = periodic_orbits(key[0], p, eta, sweeps=False)
        t_cont = time.perf_counter() - t0
        t0 = time.perf_counter()
        full = periodic_orbits(key[0], p, eta)
        t_full = time.perf_counter() - t0
        same = np.allclose(bare.R, full.R, atol=1e-10) if bare.R.size == full.R.size else False
        print(f"System {key[0]}, Q = {key[1]}: {full.message}")
        print(f"  continuation only          {1e3 * t_cont:8.1f} ms")
        print(f"  with seeding sweeps        {1e3 * t_full:8.1f} ms   goal ≤ 2000 ms for 200 points: "
              f"{'met' if t_full <= 2.0 or n != 200 else 'MISSED'}")
        print(f"  ratio sweeps+continuation / continuation: {t_full / t_cont:.1f}×; same orbits: {same}")
        figures[key] = dict(continuation=t_cont, full=t_full, same=same, orbits=full.eta.size)
    return figures


if __name__ == "__main__":
    main()
