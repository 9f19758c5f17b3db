"""Every tuning the tool offers runs on the ship-consistent model (issue: ship-consistent dynamics):
each objective, a robust design over loading conditions with a shared tank, System II on a ship,
and the certificate's bracket."""

import math

import numpy as np
import pytest

from stabilizer.analysis.tuning import tune
from stabilizer.io import read_vessels
from stabilizer.models import SHIP_I, SHIP_II, ShipParams
from stabilizer.pipelines.design import design_robust, design_vessel
from stabilizer.vessel import map_vessel
from stabilizer.waves.excitation import white_noise
from stabilizer.waves.spectra import Seaway
from stabilizer.pipelines.spec import DesignSpec, Goal

TRAWLER = read_vessels("vessels/trawler.csv")[0]
P = ShipParams(eps=0.014, mu=0.15 / 41.6, alpha=-0.16, kappa0=0.1, kappa=0.5, Q=0.98, inertia_ratio=41.6)


@pytest.mark.parametrize("objective", ["minimax", "mean", "harmonic", "h2"])
def test_every_objective_certifies_on_the_ship_model(objective):
    r = tune(SHIP_I, P, objective=objective, vary=("Q", "kappa"), eta_star=1.0 if objective == "harmonic" else None,
             band=(1.0, 1.0) if objective == "harmonic" else (0.8, 1.2),
             excitations=None)
    assert r.status == "optimal", r.message
    assert r.model == "ship" and r.gm_loss == pytest.approx(P.mu * P.inertia_ratio / r.Q**2, rel=1e-12)


def test_rms_objective_in_a_sea_state_and_under_white_noise():
    m = map_vessel(TRAWLER)
    d = design_vessel(m, DesignSpec(goal=Goal("rms"), sea=Seaway("jonswap", 2.0, 10.2)), detune=False)
    assert d.result.status == "optimal" and d.result.model == "ship"
    r = tune(SHIP_I, P, objective="rms", vary=("Q", "kappa"), excitations=[white_noise(1.0)])
    h2 = tune(SHIP_I, P, objective="h2", vary=("Q", "kappa"))
    # white-noise rms and h2 are the same optimum (two routes: spectral quadrature, Lyapunov closed form)
    assert r.Q == pytest.approx(h2.Q, rel=1e-4) and r.kappa == pytest.approx(h2.kappa, rel=1e-3)


def test_robust_design_shares_the_tank_over_two_loading_conditions():
    light = TRAWLER.replace(name="trawler light", displacement=850e3, KG=4.0,
                            roll_period=TRAWLER.vessel.roll_period * 0.96)
    maps = [map_vessel(TRAWLER), map_vessel(light)]
    r = design_robust(maps, DesignSpec(vary=("Q", "kappa"), gm_loss_max=0.2))
    assert r.result.status == "optimal", r.result.message
    (p1, p2) = r.result.condition_params
    assert p2.mu == pytest.approx(p1.mu * 950 / 850, rel=1e-12)  # one tank: μ_i = m/M_i
    assert p1.inertia_ratio != p2.inertia_ratio
    assert max(p.gm_loss for p in (p1, p2)) <= 0.2 * (1 + 1e-6)
    # the shared absorber's period is the same in both rows
    T = [row["physical"]["T_a"] for row in r.rows]
    assert T[0] == pytest.approx(T[1], rel=1e-12)


def test_system_ii_on_a_freely_floating_tlp():
    m = map_vessel(read_vessels("vessels/paper_tlp.csv")[0])
    assert m.model is SHIP_II and m.inertia_ratio == pytest.approx(3.55, abs=0.01)
    d = design_vessel(m, detune=False)
    assert d.result.status == "optimal" and d.physical.gm_loss == 0.0  # axial: no static roll coupling
    assert 1.9 < d.result.Q < 2.1  # the 1:2 internal resonance, as in the paper


def test_certificate_bracket_on_the_ship_model():
    rng = np.random.default_rng(8)
    for _ in range(50):
        p = P.replace(Q=float(rng.uniform(0.8, 1.2)), kappa=float(np.exp(rng.uniform(np.log(1e-3), 0.0))),
                      mu=float(rng.uniform(0.0, 0.006)))
        if p.gm_loss >= 1:
            continue
        cert = SHIP_I.certify(p, (0.8, 1.2), check=True)
        assert cert.certified and cert.upper_R <= cert.peak_R * (1 + 1e-9)
        assert cert.check_R <= cert.upper_R * (1 + 1e-12)
        dense = SHIP_I.harmonic_balance(p, np.linspace(0.8, 1.2, 4001)).R.max()
        assert dense <= cert.upper_R * (1 + 1e-12) and math.isfinite(cert.upper_r)
