"""Time-domain steady states of the full equations: ours against a solve_ivp loop.

A 200-η sweep (band 0.8–1.2, Figures 11/12's settings: ε = 0.02, μ = 0.01, κ0 = 0.05,
κ = 0.02, α = 1; Q = 1.1 for System I, 2.05 for System II), side by side in one run:

  ours, rest   stabilizer.analysis.nonlinear.simulate from rest, batched over η (compiled fixed-step
               DOP853 period map, stroboscopic steady-state criterion, shooting);
  ours, up     the same as an upward sweep carrying the state from one η to the next;
  baseline     per-η scipy.integrate.solve_ivp(method="DOP853", rtol=1e-9, atol=1e-11)
               over 360 forcing periods from rest, extremes on dense output over the last
               period — timed on an evenly spread subset of the η and scaled to 200.

Accuracy: every route's extremes [φ], [w] at the subset against a tight reference
(DOP853, rtol 1e-10, atol 1e-12, 600 periods, dense output at 10⁵ points).
Goal: ours ≥ 300× faster than the baseline at equal accuracy (≤ 1e-4 absolute).
Run:  python benchmarks/bench_simulation.py [subset size]
"""

from __future__ import annotations

import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

from stabilizer.analysis.nonlinear import simulate
from stabilizer.models.parameters import Params
from stabilizer.models import get_model

BASE = Params(eps=0.02, mu=0.01, alpha=1.0, kappa0=0.05, kappa=0.02, Q=1.1)
ETA = np.linspace(0.8, 1.2, 200)


def extremes_ivp(system, p, eta, periods, rtol, atol, samples=20001):
    T = 2 * np.pi / eta
    sol = solve_ivp(lambda t, y: system.rhs(t, y, p, eta), (0.0, periods * T), np.zeros(4), method="DOP853",
                    rtol=rtol, atol=atol, dense_output=True)
    y = sol.sol(np.linspace((periods - 1) * T, periods * T, samples))
    return np.array([y[0].max(), y[0].min(), y[1].max(), y[1].min()])


def main(subset: int = 8) -> dict:
    out = {}
    for name, Q in (("I", 1.1), ("II", 2.05)):
        system, p = get_model(name), BASE.replace(Q=Q)
        simulate(system, p, ETA[:2])  # compile/load the period map once
        t0 = time.perf_counter()
        rest = simulate(system, p, ETA)
        t_rest = time.perf_counter() - t0
        t0 = time.perf_counter()
        up = simulate(system, p, ETA, sweep="up")
        t_up = time.perf_counter() - t0
        pick = np.linspace(0, ETA.size - 1, subset).round().astype(int)
        t0 = time.perf_counter()
        base = np.array([extremes_ivp(system, p, ETA[i], 360, 1e-9, 1e-11) for i in pick])
        t_base = (time.perf_counter() - t0) * ETA.size / subset
        ref = np.array([extremes_ivp(system, p, ETA[i], 600, 1e-10, 1e-12, samples=100001) for i in pick])
        ours = np.column_stack([rest.phi_max, rest.phi_min, rest.w_max, rest.w_min])[pick]
        ours_up = np.column_stack([up.phi_max, up.phi_min, up.w_max, up.w_min])[pick]
        e_ours, e_up, e_base = (float(np.max(np.abs(v - ref))) for v in (ours, ours_up, base))
        print(f"System {name}, 200 η in {ETA[0]}–{ETA[-1]}, Q = {Q}")
        print(f"  ours, from rest  {1e3 * t_rest:9.1f} ms   periods {rest.periods.min()}–{rest.periods.max()}, "
              f"{rest.message}")
        print(f"  ours, sweep up   {1e3 * t_up:9.1f} ms")
        print(f"  baseline         {1e3 * t_base:9.1f} ms   (solve_ivp DOP853 rtol 1e-9, 360 periods; "
              f"{subset} η timed, scaled)")
        print(f"  max |error| of the extremes against the reference: ours {e_ours:.1e}, sweep {e_up:.1e}, "
              f"baseline {e_base:.1e}   (goal ≤ 1e-4)")
        print(f"  ratio baseline / ours: from rest {t_base / t_rest:6.0f}×, sweep {t_base / t_up:6.0f}×   "
              f"goal ≥ 300×: {'met' if min(t_base / t_rest, t_base / t_up) >= 300 else 'MISSED'}")
        out[name] = dict(rest=t_rest, up=t_up, baseline=t_base, err_ours=e_ours, err_up=e_up, err_base=e_base)
    return out


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 8)
