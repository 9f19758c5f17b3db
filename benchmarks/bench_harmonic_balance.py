"""Harmonic-balance speed: 10^5 frequencies, side by side in one run.

Routes compared for System II (all roots of eq. 19 with stability):
  ours       closed-form cubic (both ends + Vieta + Newton) and closed-form slow-flow
             characteristic polynomial with Routh–Hurwitz;
  batched    the obvious vectorised alternative: np.linalg.eigvals of batched 3×3
             companion matrices, then of the batched 4×4 slow-flow Jacobians;
  loop       a per-η Python loop with np.roots and np.linalg.eigvals (timed on a
             subset and scaled per point).
System I and the TMD are one complex division per η.

Goals (issue 2, this 2-core machine): System I ≤ 20 ms, System II ≤ 200 ms per 10^5 η.
Run:  python benchmarks/bench_harmonic_balance.py [N]
"""

from __future__ import annotations

import statistics
import sys
import time

import numpy as np

from stabilizer.models.parameters import Params
from stabilizer.models import SYSTEM_I, SYSTEM_II, TMD
from stabilizer.models.system_ii import coefficients, slow_flow_jacobian

REPEAT = 7
PARAMS_I = Params(eps=0.02, mu=0.01, alpha=1.0, kappa0=0.05, kappa=0.02, Q=1.0)
#: a System II setting with one, and over part of the band three, solutions
PARAMS_II = Params(eps=0.005, mu=0.01, alpha=2.0, kappa0=0.01, kappa=0.01, Q=2.0)


def timed(fn, repeat=REPEAT):
    fn()  # warm-up: page faults, caches
    times = []
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), out


def system_ii_batched_eig(p, eta):
    """All real roots and stability via batched eigenvalues (no closed forms)."""
    c = coefficients(p, eta)
    c3, c2, c1, c0 = c.cubic
    comp = np.zeros((eta.size, 3, 3))
    comp[:, 0, :] = -np.stack([c2, c1, c0], axis=-1) / c3[:, None]
    comp[:, 1, 0] = comp[:, 2, 1] = 1.0
    roots = np.linalg.eigvals(comp)
    real = np.abs(roots.imag) <= 1e-9 * np.abs(roots)
    x = np.where(real & (roots.real > 0), roots.real, np.nan)
    x = np.sort(x, axis=1)
    col = (slice(None), None)
    with np.errstate(invalid="ignore"):
        Phi = p.eps / (c.z0[col] + p.mu_bar * c.s[col] * x)
        W = -0.25 * c.h_plus[col] * Phi**2 / c.d2[col]
    ok = ~np.isnan(x)
    J = slow_flow_jacobian(p, eta[col], np.where(ok, Phi, 0), np.where(ok, W, 0))
    stable = (np.linalg.eigvals(J).real.max(axis=-1) < 0) & ok
    return np.sqrt(x), stable


def system_ii_loop(p, eta):
    """The per-η loop a first implementation would write."""
    out_R, out_stable = [], []
    for e in eta:
        c = coefficients(p, np.array([e]))
        coeffs = [float(v[0]) for v in c.cubic]
        for root in np.roots(coeffs):
            if abs(root.imag) > 1e-9 * abs(root) or root.real <= 0:
                continue
            x = root.real
            Phi = p.eps / (c.z0[0] + p.mu_bar * c.s[0] * x)
            W = -0.25 * c.h_plus[0] * Phi**2 / c.d2[0]
            J = slow_flow_jacobian(p, e, np.array(Phi), np.array(W))
            out_R.append(np.sqrt(x))
            out_stable.append(np.linalg.eigvals(J).real.max() < 0)
    return out_R, out_stable


def main(n: int = 100_000, repeat: int = REPEAT) -> dict:
    """Run the comparison for ``n`` frequencies; print and return the figures [s]."""
    ETA = np.linspace(0.5, 1.5, n)
    timed_ = lambda fn, r=repeat: timed(fn, r)  # noqa: E731
    t_i, br_i = timed_(lambda: SYSTEM_I.harmonic_balance(PARAMS_I, ETA))
    t_tmd, _ = timed_(lambda: TMD.harmonic_balance(PARAMS_I, ETA))
    t_ii, br_ii = timed_(lambda: SYSTEM_II.harmonic_balance(PARAMS_II, ETA))
    t_batch, (R_b, st_b) = timed_(lambda: system_ii_batched_eig(PARAMS_II, ETA), min(repeat, 3))
    subset = ETA[:: max(1, n // 2000)]
    t_loop_sub, _ = timed_(lambda: system_ii_loop(PARAMS_II, subset), 1)
    t_loop = t_loop_sub * n / subset.size

    # same answers: roots and stability flags of the two vectorised routes agree
    ok = ~np.isnan(br_ii.R) & ~np.isnan(R_b)
    assert np.array_equal(np.isnan(br_ii.R), np.isnan(R_b)), "root counts differ"
    max_dR = float(np.max(np.abs(br_ii.R[ok] - R_b[ok]) / br_ii.R[ok]))
    flag_agree = float(np.mean(br_ii.stable[ok] == st_b[ok]))

    ms = lambda t: f"{1e3 * t:9.1f} ms"  # noqa: E731
    print(f"harmonic balance, {n:,} frequencies, median of {repeat} (after a warm-up)")
    scale = 100_000 / n  # the goals are per 10^5 frequencies
    print(f"  System I                    {ms(t_i)}   goal ≤ 20 ms per 10^5: "
          f"{'met' if t_i * scale <= 0.020 else 'MISSED'}")
    print(f"  TMD                         {ms(t_tmd)}")
    print(f"  System II, ours             {ms(t_ii)}   goal ≤ 200 ms per 10^5: "
          f"{'met' if t_ii * scale <= 0.200 else 'MISSED'}")
    print(f"  System II, batched eigvals  {ms(t_batch)}")
    print(f"  System II, per-η loop       {ms(t_loop)}   (timed on {subset.size} points, scaled)")
    print("ratios (same run)")
    print(f"  System II / System I                 {t_ii / t_i:8.1f}")
    print(f"  batched eigvals / ours (System II)   {t_batch / t_ii:8.1f}×")
    print(f"  per-η loop / ours (System II)        {t_loop / t_ii:8.0f}×")
    print("agreement of ours with batched eigvals")
    print(f"  solutions: {int(br_ii.count.sum()):,} (same count per η); max relative |ΔR| = {max_dR:.1e}; "
          f"stability flags agree on {100 * flag_agree:.3f} %")
    return {"system_i": t_i, "tmd": t_tmd, "system_ii": t_ii, "batched": t_batch, "loop": t_loop,
            "max_dR": max_dR, "flag_agree": flag_agree}


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 100_000)
