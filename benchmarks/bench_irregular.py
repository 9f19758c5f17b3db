"""Roll σ in irregular seas, three routes side by side in one run: linear spectral quadrature,
equivalent (statistical) linearisation of System I, and Monte Carlo of the full equations.

The paper's ship with its minimax tank and with the tank locked (bare), JONSWAP Tp = T0,
Hs = 2, 4, 8 m; Monte Carlo with 32 realisations of 8000 time units (the `seaway
--linearity` setting). Prints the times, the ratios (Monte Carlo / equivalent), and each
route's σ with its difference from Monte Carlo.
Run:  python benchmarks/bench_irregular.py
"""

from __future__ import annotations

import math
import time
from pathlib import Path

from stabilizer.io import read_vessels
from stabilizer.analysis.irregular import linear_variance
from stabilizer.vessel import vessel_excitation
from stabilizer.analysis.nonlinear.equivalent import equivalent_linearisation, quadrature_nodes
from stabilizer.analysis.nonlinear.random import monte_carlo
from stabilizer.waves.spectra import Seaway
from stabilizer.vessel import map_vessel
SHIP = Path(__file__).resolve().parents[1] / "vessels" / "paper_ship.csv"


def timed(fn):
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def main(heights=(2.0, 4.0, 8.0), realisations: int = 32, duration: float = 8000.0) -> dict:
    mapping = map_vessel(read_vessels(SHIP)[0], "paper")  # the paper model: its tank (docs/irregular.md)
    tank = mapping.params(Q=0.8532, kappa=0.3646)
    quadrature_nodes()  # built once per process (cached)
    monte_carlo(mapping.model, tank, vessel_excitation(mapping, Seaway("jonswap", 1.0, 8.63)), realisations=2,
                duration=300.0)  # load the compiled integrator
    rows = []
    print(f"{'Hs':>4} {'case':<6} {'σ lin':>7} {'σ eq.':>7} {'σ MC':>7}  {'lin−MC':>7} {'eq.−MC':>7}   "
          f"{'t lin':>8} {'t eq.':>8} {'t MC':>8}  MC/eq.")
    for hs in heights:
        ex = vessel_excitation(mapping, Seaway("jonswap", hs, 8.63))
        for case, p in (("bare", tank.replace(mu=0.0)), ("tank", tank)):
            lin, t_lin = timed(lambda: math.sqrt(linear_variance(mapping.model, p, ex)))
            el, t_eq = timed(lambda: equivalent_linearisation(mapping.model, p, ex))
            mc, t_mc = timed(lambda: monte_carlo(mapping.model, p, ex, realisations=realisations, duration=duration, seed=1))
            d = [math.degrees(x) for x in (lin, el.sigma_phi, mc.sigma_phi)]
            row = dict(hs=hs, case=case, lin=d[0], eq=d[1], mc=d[2], se=math.degrees(mc.standard_error),
                       t_lin=t_lin, t_eq=t_eq, t_mc=t_mc, converged=el.converged and el.stable)
            rows.append(row)
            print(f"{hs:>4g} {case:<6} {d[0]:>6.3f}° {d[1]:>6.3f}° {d[2]:>6.3f}°  {100 * (d[0] / d[2] - 1):>+6.2f}% "
                  f"{100 * (d[1] / d[2] - 1):>+6.2f}%   {1e3 * t_lin:>6.1f}ms {1e3 * t_eq:>6.1f}ms {1e3 * t_mc:>6.0f}ms "
                  f" {t_mc / t_eq:>5.0f}×")
    ratio = sorted(r["t_mc"] / r["t_eq"] for r in rows)[len(rows) // 2]
    print(f"median ratio Monte Carlo / equivalent linearisation (same run): {ratio:.0f}×; "
          f"largest |eq. − MC| {max(abs(r['eq'] / r['mc'] - 1) for r in rows):.2%}, "
          f"largest |lin − MC| {max(abs(r['lin'] / r['mc'] - 1) for r in rows):.2%}")
    return {"rows": rows, "ratio": ratio}


if __name__ == "__main__":
    main()
