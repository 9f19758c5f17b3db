"""Irregular seas: Monte Carlo against the spectral (linear) answer, and the H2 optimum.

Sources: the linear spectral variance σ² = ∫|H|²S dη (any text on random vibration, e.g.
Crandall & Mark 1963); Crandall & Mark / Warburton's H2 optimum (docs/references.md);
Parseval's identity for the random-phase realisations.
"""

import math

import numpy as np
import pytest
from scipy.integrate import quad

from tests.validation.reference import crandall_mark_h2
from stabilizer.io import read_vessels
from stabilizer.analysis.irregular import linear_variance
from stabilizer.vessel import vessel_excitation
from stabilizer.waves import white_noise
from stabilizer.analysis.nonlinear.random import monte_carlo, synthesise
from stabilizer.waves.spectra import Seaway
from stabilizer.models.tmd import from_den_hartog, to_den_hartog
from stabilizer.analysis.tuning import Bounds, tune
from stabilizer.vessel import map_vessel
from stabilizer.pipelines.spec import DesignSpec, Goal
SHIP = map_vessel(read_vessels("vessels/paper_ship.csv")[0], "paper")
DESIGN = SHIP.params(Q=0.8532, kappa=0.3646)  # the ship's minimax tank


def test_parseval_for_the_realisations():
    """A realisation's variance over its FFT period is Σ a_k²/2 exactly, and that sum is the
    spectrum's variance ∫S_ε dη to the discretisation of the frequency grid."""
    ex = vessel_excitation(SHIP, Seaway("jonswap", 2.0, 8.63))
    rng = np.random.default_rng(0)
    delta, duration = 0.05, 2000.0
    n = 1 << int(math.ceil(math.log2(duration / delta) + 1))
    values, eta_k, a_k = synthesise(ex, np.arange(n) * delta, rng=rng, fine_step=delta, duration=duration,
                                    eta_max=4.0)
    assert np.var(values) == pytest.approx(np.sum(a_k**2) / 2, rel=1e-9)
    spectral = quad(lambda e: float(ex(np.array([e]))[0]), 0.0, 4.0, points=[0.9, 1.0, 1.1], limit=400)[0]
    assert np.sum(a_k**2) / 2 == pytest.approx(spectral, rel=1e-3)


@pytest.mark.slow
@pytest.mark.parametrize("system, params, hs", [("tmd", DESIGN, 4.0), ("tmd", DESIGN.replace(mu=0.0), 2.0),
                                                ("I", DESIGN, 0.5), ("I", DESIGN.replace(mu=0.0), 0.5)])
def test_linear_spectral_sigma_against_monte_carlo(system, params, hs):
    """σ from the spectrum equals Monte Carlo of linear (or, at 0.5 m, practically linear)
    equations within 3.3 standard errors (a 99.9 % interval)."""
    ex = vessel_excitation(SHIP, Seaway("jonswap", hs, 8.63))
    lin = math.sqrt(linear_variance(system, params, ex))
    mc = monte_carlo(system, params, ex, realisations=32, duration=8000.0, seed=11)
    assert abs(mc.sigma_phi - lin) <= 3.3 * mc.standard_error


@pytest.mark.slow
def test_linear_answer_degrades_as_hs_grows():
    """The full equations part from the linear answer as the roll grows: within 3 standard
    errors at Hs = 1 m, beyond them and growing at 4 and 8 m (the bare vessel's roll is
    lower than linear theory says: the pendulum softens)."""
    from stabilizer.pipelines.assess import linearity
    rows = [r for r in linearity(SHIP, "jonswap", 8.63, [1.0, 4.0, 8.0], realisations=24, duration=6000.0)
            if r["case"] == "bare"]
    assert rows[0]["consistent"]
    assert not rows[1]["consistent"] and not rows[2]["consistent"]
    assert rows[2]["difference_pct"] < rows[1]["difference_pct"] < 0


def test_monte_carlo_is_reproducible_by_seed():
    ex = vessel_excitation(SHIP, Seaway("pm", 2.0, 8.63))
    a = monte_carlo("I", DESIGN, ex, realisations=4, duration=1500.0, seed=5)
    b = monte_carlo("I", DESIGN, ex, realisations=4, duration=1500.0, seed=5)
    c = monte_carlo("I", DESIGN, ex, realisations=4, duration=1500.0, seed=6)
    assert a.sigma_phi == b.sigma_phi and a.sigma_phi != c.sigma_phi


@pytest.mark.parametrize("mu", [0.01, 0.05, 0.2])
def test_rms_tuning_under_white_noise_is_crandall_mark(mu):
    """The rms objective (spectral route: quadrature of |H|²·S on fixed nodes, certified
    by adaptive quadrature) with white noise reproduces the H2 optimum to 1e-4."""
    p = from_den_hartog(mu, 1.0, 0.1, 0.0)
    r = tune("tmd", p, objective="rms", vary=("Q", "kappa"), bounds=Bounds(Q=(0.5, 1.5), kappa=(1e-3, 2.0), alpha=(0, 0)),
             excitations=[white_noise(1.0)])
    assert r.status == "optimal", r.message
    f, zeta, integral = crandall_mark_h2(mu)
    dh = to_den_hartog(r.params)
    assert dh.f == pytest.approx(f, rel=1e-4) and dh.zeta == pytest.approx(zeta, rel=1e-4)
    assert r.value**2 / math.sqrt(1 + mu) == pytest.approx(integral, rel=1e-4)


def test_rms_tuning_beats_minimax_tuning_in_its_sea():
    """In the sea it was tuned for, the rms-tuned tank rolls less than the minimax-tuned one,
    and the probability-weighted objective over a scatter diagram lies between its states."""
    ex = vessel_excitation(SHIP, Seaway("jonswap", 2.0, 8.63))
    rms = tune("I", SHIP.params(kappa=0.1), objective="rms", vary=("Q", "kappa"), excitations=[ex])
    assert rms.status == "optimal"
    assert rms.value < math.sqrt(linear_variance("I", DESIGN, ex))
    ex2 = vessel_excitation(SHIP, Seaway("jonswap", 3.0, 11.0))
    both = tune("I", SHIP.params(kappa=0.1), objective="rms", vary=("Q", "kappa"),
                excitations=[(ex, 0.7), (ex2, 0.3)])
    assert both.status == "optimal"
    s1 = math.sqrt(linear_variance("I", both.params, ex))
    s2 = math.sqrt(linear_variance("I", both.params, ex2))
    assert both.value == pytest.approx(0.7 * s1 + 0.3 * s2, rel=1e-6)


def test_scatter_assessment_two_routes():
    """Over a scatter diagram the rms-tuned tank minimises the probability-weighted σ: the
    summary recomputed from the per-state variances (quadrature) equals the weighted sums,
    and perturbing the tuned Q or κ by ±2 % raises the weighted σ (a local optimum)."""
    from stabilizer.io.scatter import read_scatter
    from stabilizer.pipelines.assess import assess_scatter
    from stabilizer.waves.spectra import ScatterDiagram
    hs, tp, P = read_scatter("examples/scatter_north_atlantic_sample.csv")
    scatter = ScatterDiagram.from_table("jonswap", hs, tp, P)
    out = assess_scatter(SHIP, scatter, criterion="merchant ship")
    states, summary = out["sea_states"], out["summary"]
    assert len(states) == 17
    for case in ("bare", "tuned", "minimax"):
        mean = sum(s["probability"] * s[case]["sigma_roll_deg"] for s in states)
        p_pass = sum(s["probability"] for s in states if s[case]["pass"])
        assert summary[case]["mean_sigma_deg"] == pytest.approx(mean, rel=1e-12)
        assert summary[case]["p_pass"] == pytest.approx(p_pass, abs=1e-12)
    assert summary["tuned"]["mean_sigma_deg"] < summary["minimax"]["mean_sigma_deg"] < summary["bare"]["mean_sigma_deg"]
    d = out["designs"]["tuned"]
    excitations = [vessel_excitation(SHIP, s) for s in scatter.seaways]

    def weighted(Q, kappa):
        p = SHIP.params(Q=Q, kappa=kappa)
        return sum(w * math.sqrt(linear_variance("I", p, ex)) for ex, w in zip(excitations, scatter.probabilities))

    best = weighted(d["Q"], d["kappa"])
    assert math.degrees(best) == pytest.approx(summary["tuned"]["mean_sigma_deg"], rel=1e-9)
    for dQ, dk in ((1.02, 1), (0.98, 1), (1, 1.02), (1, 0.98)):
        assert weighted(d["Q"] * dQ, d["kappa"] * dk) > best


def test_rms_design_keeps_the_vessels_excitation():
    """Regression: the rms NLP runs at ε = 1 (the spectrum carries the size), but the tuned
    design must carry the vessel's ε, so that its regular-wave figures (bare roll, peak
    roll) are the vessel's and equal those of any other tuning of the same vessel."""
    from stabilizer.pipelines.design import physical_design, tune_vessel

    ex = vessel_excitation(SHIP, Seaway("jonswap", 2.0, 8.63))
    rms = tune_vessel(SHIP, DesignSpec(goal=Goal("rms")), excitations=[ex])
    minimax = tune_vessel(SHIP)
    assert rms.params.eps == SHIP.eps == minimax.params.eps
    a, b = physical_design(SHIP, rms.params, (0.8, 1.2)), physical_design(SHIP, minimax.params, (0.8, 1.2))
    assert a.bare_roll_deg == pytest.approx(b.bare_roll_deg, rel=1e-12)
    assert b.roll_deg < a.roll_deg < a.bare_roll_deg  # minimax is best at its own objective
