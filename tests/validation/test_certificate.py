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
from stabilizer.models import SHIP_I, SHIP_II, SYSTEM_I, SYSTEM_II, TMD, Params, ShipParams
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


def bracket_failures(cases):
    """The cases whose linear certificate is not closed to 1e-9, or does not bracket the
    dense-sampling peak of R or of r (its lower bound below the value sampling found, to rounding)."""
    failures = []
    for model, p, band in cases:
        cert = model.certify(p, band, check=False)
        for index, (lower, upper) in enumerate(((cert.peak_R, cert.upper_R), (cert.stroke_r, cert.upper_r))):
            sampled = dense_peak(model, p, band, index=index)
            ok = cert.certified and upper <= lower * (1 + 1e-9) and sampled <= upper * (1 + 1e-12) \
                and lower >= sampled * (1 - 1e-12)
            if not ok:
                failures.append((model.name, p, band, index, lower, upper, sampled))
    return failures


@pytest.mark.slow
def test_ten_thousand_random_certificates_bracket_the_dense_peak():
    """Every linear certificate closes to 1e-9 and brackets the dense-sampling peak of R and of r;
    its lower bound is never below the value sampling found (to rounding)."""
    failures = bracket_failures(random_cases(10_000))
    assert not failures, f"{len(failures)} failures, e.g. {failures[:3]}"


def random_ship_cases(n, seed=20261216):
    """The ship model's corners: as :func:`random_cases` (μ = 0, κ to 1e-4, κ0 to 1e-3, Q within 1e-3
    of 1, bands touching the resonance and the undamped coupled frequency), with j = 5–80 and
    a GM loss μj/Q² up to 0.9 (statically stable: Q² > μj)."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        j = float(np.exp(rng.uniform(np.log(5.0), np.log(80.0))))
        Q = float(1 + rng.uniform(-1e-3, 1e-3)) if i % 3 == 0 else float(rng.uniform(0.6, 1.4))
        mu = 0.0 if i % 10 == 0 else float(np.exp(rng.uniform(np.log(1e-4), np.log(0.9)))) * Q * Q / j
        p = ShipParams(eps=1.0, mu=mu, alpha=float(rng.uniform(-3.0, 3.0)),
                       kappa0=float(np.exp(rng.uniform(np.log(1e-3), np.log(0.3)))),
                       kappa=float(np.exp(rng.uniform(np.log(1e-4), np.log(1.0)))), Q=Q, inertia_ratio=j)
        kind = i % 4
        if kind == 0:
            a = float(rng.uniform(0.3, 1.2))
            band = (a, a + float(rng.uniform(0.05, 1.0)))
        elif kind == 1:
            band = (1.0, 1.0 + float(rng.uniform(0.05, 0.5))) if rng.random() < 0.5 else (float(rng.uniform(0.5, 0.95)), 1.0)
        elif kind == 2:
            lam = np.sort(np.abs(np.linalg.eigvals(SHIP_I.state_space(p)[0]).imag))
            e = float(lam[-1] if rng.random() < 0.5 else lam[0])
            band = (e, e + 0.2) if e > 0.1 else (0.8, 1.2)
        else:
            band = (0.8, 1.2)
        out.append((SHIP_I, p, band))
    return out


@pytest.mark.slow
def test_random_ship_certificates_bracket_the_dense_peak():
    """The ship model (issue: "the ship model when it lands"): 3000 random certificates close to
    1e-9 and bracket the dense-sampling peaks of R and r."""
    failures = bracket_failures(random_ship_cases(3000))
    assert not failures, f"{len(failures)} failures, e.g. {failures[:3]}"


def test_an_undamped_mode_in_the_band_is_never_certified():
    """κ0 = κ = 0 puts poles on the imaginary axis, where |G| is unbounded and the Hamiltonian test
    (which needs iηI − A invertible) proves nothing: the bracket stays open, whatever was evaluated
    near the pole."""
    for model, p in ((SHIP_I, ShipParams(eps=0.01, mu=0.003, alpha=0.0, kappa0=0.0, kappa=0.0, Q=1.0, inertia_ratio=40)),
                     (SYSTEM_I, Params(eps=0.01, mu=0.01, alpha=1.0, kappa0=0.0, kappa=0.0, Q=1.0))):
        poles = np.abs(np.linalg.eigvals(model.state_space(p)[0]).imag)
        band = (float(poles.min()) - 0.05, float(poles.max()) + 0.05)
        cert = model.certify(p, band)
        assert not cert.certified and math.isinf(cert.upper_R) and math.isinf(cert.upper_r)
    # with a little damping the same system is certified again
    p = ShipParams(eps=0.01, mu=0.003, alpha=0.0, kappa0=1e-3, kappa=1e-3, Q=1.0, inertia_ratio=40)
    assert SHIP_I.certify(p, (0.8, 1.2)).certified


def test_system_ii_sharp_peak_is_proven_in_exact_arithmetic():
    """The tuned TLP of vessels/paper_tlp.csv (ship model): its peak sits next to a near-fold of
    eq. (19), where P(X)·|d2|⁴ is ~1e-12 of its coefficients 1 % above the peak, below what float
    Bernstein coefficients can prove; exact rational arithmetic proves the level 1 + 5e-10 (closed
    to 1e-9), and the dense-sampling peak lies below it."""
    from stabilizer.models.system_ii import _no_root_above

    p = ShipParams(eps=0.006733269197946698, mu=0.01, alpha=1.6914893617021272, kappa0=0.2,
                   kappa=0.016313590941899, Q=1.9790166517202972, inertia_ratio=3.5537820194397174)
    cert = SHIP_II.certify(p, (0.8, 1.2))
    sampled = dense_peak(SHIP_II, p, (0.8, 1.2), n=20001)
    assert cert.certified and cert.upper_R <= cert.peak_R * (1 + 1e-9)
    assert cert.peak_R >= sampled * (1 - 1e-12) and sampled <= cert.upper_R
    level = (cert.peak_R * (1 + 1e-3)) ** 2
    assert not _no_root_above(p, level, 0.64, 1.44)  # floats cannot prove even 0.1 % above the peak
    assert _no_root_above(p, level, 0.64, 1.44, exact=True)
    below = (sampled * (1 - 1e-6)) ** 2  # a level below the true peak is never "proven", exactly or not
    assert not _no_root_above(p, below, 0.64, 1.44, exact=True)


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
    """System II: the lower bound is the dense-sampling peak of the largest root, and the upper
    bound (Descartes' rule, else the tensor Bernstein form in exact arithmetic) closes the bracket
    to 1e-9 above it."""
    cases = [Params(eps=0.0068, mu=0.01, alpha=1.69, kappa0=0.3, kappa=0.1, Q=2.0),
             Params(eps=0.02, mu=0.01, alpha=1.0, kappa0=0.05, kappa=0.5, Q=2.0),
             # tuned designs whose peaks the quick Descartes test proves only 10⁻³ above
             Params(eps=0.012643352641864284, mu=0.017929338584255203, alpha=2.846935391926345,
                    kappa0=0.04685805248724025, kappa=0.09804789519326829, Q=1.9943706546089004)]
    for p in cases:
        cert = SYSTEM_II.certify(p, (0.8, 1.2))
        sampled = dense_peak(SYSTEM_II, p, (0.8, 1.2))
        assert cert.peak_R >= sampled * (1 - 1e-12) and cert.method == "descartes"
        assert cert.certified and sampled <= cert.upper_R <= cert.peak_R * (1 + 1e-9)


def random_system_ii_cases(n, seed=20261217):
    """System II, paper and ship models: μ 1e-3–0.05, κ 1e-3–1, κ0 0.01–0.4, Q 1.6–2.4 (the 1:2
    internal resonance in or near the band), α −0.9–3, ε 1e-3–0.05 (deterministic)."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        values = dict(eps=float(np.exp(rng.uniform(np.log(1e-3), np.log(0.05)))),
                      mu=float(np.exp(rng.uniform(np.log(1e-3), np.log(0.05)))), alpha=float(rng.uniform(-0.9, 3.0)),
                      kappa0=float(np.exp(rng.uniform(np.log(1e-2), np.log(0.4)))),
                      kappa=float(np.exp(rng.uniform(np.log(1e-3), np.log(1.0)))), Q=float(rng.uniform(1.6, 2.4)))
        j = float(rng.uniform(2.0, 10.0))
        out.append((SYSTEM_II, Params(**values)) if i % 2 else (SHIP_II, ShipParams(**values, inertia_ratio=j)))
    return out


@pytest.mark.slow
def test_random_system_ii_certificates_close_and_bracket_the_dense_peak():
    """300 System II certificates (paper and ship models) close to 1e-9 and contain the
    dense-sampling peak of the largest root of eq. (19)."""
    failures = []
    for model, p in random_system_ii_cases(300):
        cert = model.certify(p, (0.8, 1.2))
        sampled = dense_peak(model, p, (0.8, 1.2))
        if not (cert.certified and cert.peak_R >= sampled * (1 - 1e-12) and sampled <= cert.upper_R
                and cert.upper_R <= cert.peak_R * (1 + 1e-9)):
            failures.append((model.name, p, cert.peak_R, cert.upper_R, sampled))
    assert not failures, f"{len(failures)} failures, e.g. {failures[:3]}"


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
