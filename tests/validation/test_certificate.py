"""The certificate of the band peak (issue: "certified means proven").

A linear model's peak is bracketed [lower, upper]: the lower bound is the largest value the tool
evaluated, the upper bound is proven by the Hamiltonian test (Boyd & Balakrishnan 1990; Bruinsma
& Steinbuch 1990). Checked here against dense sampling refined by Brent, a route that shares no
code with the proof, on 10⁴ deterministic random parameter sets covering the corners that broke
the polynomial route (μ = 0, light absorber damping, Q near 1, bands touching the resonance), and
on a 1000-row fleet of plausible U-tank ships.
"""

import math

import numpy as np
import pytest
from scipy.optimize import minimize_scalar

from stabilizer.io import read_vessels
from stabilizer.models import SYSTEM_I, SYSTEM_II, TMD, Params
from stabilizer.pipelines.design import design_vessel
from stabilizer.pipelines.study.fleet import fleet_csv
from stabilizer.vessel import map_vessel


def dense_peak(model, p, band, n=4001, index=0):
    """max over the band of R (index 0) or r (1): dense sampling, then Brent around the five
    highest samples (an independent route: no polynomial, no eigenvalue)."""
    eta = np.linspace(band[0], band[1], n)
    values = model.largest_response(p, eta)[index]
    best = float(values.max())
    h = eta[1] - eta[0]
    for i in np.argsort(values)[-5:]:
        lo, hi = max(band[0], eta[i] - h), min(band[1], eta[i] + h)
        res = minimize_scalar(lambda e: -float(model.largest_response(p, [e])[index][0]), bounds=(lo, hi),
                              method="bounded", options={"xatol": 1e-13})
        best = max(best, -float(res.fun))
    return best


def random_cases(n, seed=20261215):
    """Parameter sets and bands over the corners of the issue: μ = 0, κ to 1e-4, κ0 to 1e-3, Q within
    1e-3 of 1, the whole α range, bands touching the resonance (deterministic: a fixed seed)."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        mu = 0.0 if i % 10 == 0 else float(np.exp(rng.uniform(np.log(1e-4), np.log(0.2))))
        kappa = float(np.exp(rng.uniform(np.log(1e-4), np.log(1.0))))
        kappa0 = float(np.exp(rng.uniform(np.log(1e-3), np.log(0.3))))
        Q = float(1 + rng.uniform(-1e-3, 1e-3)) if i % 3 == 0 else float(rng.uniform(0.6, 1.4))
        alpha = float(rng.uniform(-0.9, 4.0))
        p = Params(eps=1.0, mu=mu, alpha=alpha, kappa0=kappa0, kappa=kappa, Q=Q)
        kind = i % 4
        if kind == 0:
            a = float(rng.uniform(0.3, 1.2))
            band = (a, a + float(rng.uniform(0.05, 1.0)))
        elif kind == 1:  # the resonance at a band end
            band = (1.0, 1.0 + float(rng.uniform(0.05, 0.5))) if rng.random() < 0.5 else (float(rng.uniform(0.5, 0.95)), 1.0)
        elif kind == 2:  # the undamped coupled frequency at a band end
            lam = np.sort(np.abs(np.linalg.eigvals(SYSTEM_I.state_space(p)[0]).imag))[-1]
            band = (float(lam), float(lam) + 0.2) if lam > 0.1 else (0.8, 1.2)
        else:
            band = (0.8, 1.2)
        out.append((SYSTEM_I if i % 2 == 0 else TMD, p, band))
    return out


@pytest.mark.slow
def test_ten_thousand_random_certificates_bracket_the_dense_peak():
    """Every linear certificate closes to 1e-9 and brackets the dense-sampling peak of R and of r;
    its lower bound is never below the value sampling found (to rounding)."""
    failures = []
    for model, p, band in random_cases(10_000):
        cert = model.certify(p, band, check=False)
        for index, (lower, upper) in enumerate(((cert.peak_R, cert.upper_R), (cert.stroke_r, cert.upper_r))):
            sampled = dense_peak(model, p, band, index=index)
            ok = cert.certified and upper <= lower * (1 + 1e-9) and sampled <= upper * (1 + 1e-12) \
                and lower >= sampled * (1 - 1e-12)
            if not ok:
                failures.append((model.name, p, band, index, lower, upper, sampled))
    assert not failures, f"{len(failures)} failures, e.g. {failures[:3]}"


def test_bare_pendulum_peak_is_the_closed_form():
    """μ = 0 (the case the polynomial route lost): max|1/(1 − η² + iκ0η)| = 1/(κ0√(1 − κ0²/4)), at
    η² = 1 − κ0²/2, to 1e-12."""
    for kappa0 in (1e-3, 0.01, 0.1):
        p = Params(eps=1.0, mu=0.0, alpha=1.0, kappa0=kappa0, kappa=1e-4, Q=1.0 + 1e-4)
        cert = SYSTEM_I.certify(p, (0.8, 1.2))
        exact = 1 / (kappa0 * math.sqrt(1 - kappa0**2 / 4))
        assert cert.certified and cert.peak_R == pytest.approx(exact, rel=1e-12)
        assert cert.peak_eta == pytest.approx(math.sqrt(1 - kappa0**2 / 2), rel=1e-7)


def test_system_ii_guarantee():
    """System II: the lower bound is the dense-sampling peak of the largest root; where an upper
    bound is proven (Descartes' rule), the dense peak lies below it."""
    cases = [Params(eps=0.0068, mu=0.01, alpha=1.69, kappa0=0.3, kappa=0.1, Q=2.0),
             Params(eps=0.02, mu=0.01, alpha=1.0, kappa0=0.05, kappa=0.5, Q=2.0)]
    proven = 0
    for p in cases:
        cert = SYSTEM_II.certify(p, (0.8, 1.2))
        sampled = dense_peak(SYSTEM_II, p, (0.8, 1.2))
        assert cert.peak_R >= sampled * (1 - 1e-12) and cert.method == "descartes"
        if math.isfinite(cert.upper_R):
            proven += 1
            assert sampled <= cert.upper_R
    assert proven >= 1


@pytest.mark.slow
def test_thousand_row_fleet_every_row_optimal_and_right(tmp_path):
    """1000 plausible U-tank ships (roll damping 2–6 % of critical): every row optimal, and the bare
    and tuned peak roll equal the dense-sampling peak to 1e-6."""
    path = tmp_path / "fleet.csv"
    path.write_text(fleet_csv(1000, seed=7, damping=(0.02, 0.06)))
    bad = []
    for row in read_vessels(path):
        m = map_vessel(row)
        d = design_vessel(m, detune=False)
        p = d.result.params
        bare = math.degrees(dense_peak(m.model, m.model.bare(p), (0.8, 1.2), n=20001))
        tuned = math.degrees(dense_peak(m.model, p, (0.8, 1.2), n=20001))
        if d.result.status != "optimal" or abs(d.physical.bare_roll_deg / bare - 1) > 1e-6 \
                or abs(d.physical.roll_deg / tuned - 1) > 1e-6:
            bad.append((row.name, d.result.status, d.physical.bare_roll_deg, bare, d.physical.roll_deg, tuned))
    assert not bad, f"{len(bad)} rows wrong, e.g. {bad[:3]}"
