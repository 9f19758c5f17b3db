"""Unit tests of the tuning driver: status honesty, constraints, robust and detuning."""

import math

import numpy as np
import pytest

from stabilizer.io import read_vessels
from stabilizer.models.parameters import Params
from stabilizer.models import SYSTEM_I
from stabilizer.analysis.tuning import Bounds, tune
from stabilizer.models.certificate import certify
from stabilizer.pipelines.design import (detuning, physical_design, robust_conditions, tune_robust, tune_vessel,
                                      vessel_bounds)
from stabilizer.vessel import map_vessel
from stabilizer.pipelines.spec import DesignSpec
from ..helpers import PAPER

SHIP = map_vessel(read_vessels("vessels/paper_ship.csv")[0], "paper")
BASE = Params(**PAPER, alpha=1.0, Q=1.0).replace(kappa=0.1)


def test_result_contract_and_honest_status():
    r = tune("I", BASE, vary=("Q", "kappa"))
    d = r.to_dict()
    for key in ("system", "objective", "Q", "kappa", "alpha", "value", "peak_R", "peak_eta", "certified_peak_R",
                "status", "iterations", "message"):
        assert key in d
    assert r.status == "optimal" and r.success
    assert r.certified_peak_R == pytest.approx(r.value, rel=1e-6)
    assert r.certified_peak_R >= r.peak_R  # the continuous band never has a lower peak than a grid
    assert r.alpha == 1.0  # not varied: fixed


def test_without_refinement_a_sharp_peak_is_not_called_optimal():
    """Sixteen spread points miss the sharp peaks; without the refinement the certificate
    exceeds the objective and the status says so, never a silent 'optimal'."""
    sharp = BASE.replace(kappa0=0.005)
    r = tune("I", sharp, vary=("Q", "kappa"), bounds=Bounds(Q=(0.5, 1.5), kappa=(1e-3, 0.01), alpha=(1, 1)), max_refine=0)
    assert r.status == "not certified" and "differs from the grid objective" in r.message
    assert r.certified_peak_R > r.value * 1.01
    good = tune("I", sharp, vary=("Q", "kappa"), bounds=Bounds(Q=(0.5, 1.5), kappa=(1e-3, 0.01), alpha=(1, 1)))
    assert good.status == "optimal"


def test_stroke_limit_is_met_over_the_continuous_band():
    free = tune("I", BASE, vary=("Q", "kappa"))
    limit = 0.7 * free.stroke_r
    r = tune("I", BASE, vary=("Q", "kappa"), stroke_max=limit)
    assert r.status == "optimal", r.message
    assert r.stroke_r <= limit * (1 + 1e-6)
    assert r.stroke_r == pytest.approx(limit, rel=1e-4)  # active
    assert r.certified_peak_R > free.certified_peak_R  # a price in roll


def test_impossible_stroke_limit_is_reported_in_one_line():
    r = tune("I", BASE, vary=("Q", "kappa"), stroke_max=0.3, bounds=Bounds(Q=(0.5, 1.5), kappa=(1e-3, 0.05), alpha=(1, 1)))
    assert r.status == "infeasible" and not r.success
    assert r.message.startswith("IPOPT: infeasible — stroke limit") and "band 0.8–1.2" in r.message


@pytest.mark.parametrize("objective", ["minimax", "mean", "harmonic", "h2"])
def test_every_objective_certifies(objective):
    r = tune("I", BASE, objective=objective, vary=("Q", "kappa"), eta_star=1.05)
    assert r.status == "optimal", r.message
    assert r.certified_value == pytest.approx(r.value, rel=1e-6)


def test_invalid_requests():
    with pytest.raises(ValueError, match="cannot vary 'beta'"):
        tune("I", BASE, vary=("beta",))
    with pytest.raises(ValueError, match="band 1.2:0.8 is invalid"):
        tune("I", BASE, band=(1.2, 0.8))
    with pytest.raises(ValueError, match="eta_star"):
        tune("I", BASE, objective="harmonic")
    with pytest.raises(ValueError, match="linear model"):
        tune("II", BASE.replace(Q=2.0), objective="h2")


def test_detuning_table():
    r = tune("I", BASE, vary=("Q", "kappa"))
    rows = detuning("I", r.params, r.band)
    assert [row["case"] for row in rows] == ["Q −5 %", "Q −2 %", "tuned", "Q +2 %", "Q +5 %", "κ −20 %", "κ +20 %"]
    by = {row["case"]: row for row in rows}
    assert by["tuned"]["change_pct"] == 0.0
    assert by["Q +5 %"]["Q"] == pytest.approx(1.05 * r.Q) and by["κ −20 %"]["kappa"] == pytest.approx(0.8 * r.kappa)
    # at a minimax optimum in (Q, κ) every detuning raises the peak
    assert all(row["change_pct"] > 0 for row in rows if row["case"] != "tuned")


def test_physical_design_formulas():
    r = tune_vessel(SHIP)
    d = physical_design(SHIP, r.params, r.band)
    v = SHIP.vessel
    assert d.T_a == pytest.approx(v.roll_period / r.Q)
    assert d.damping == pytest.approx(r.kappa * v.absorber_mass * SHIP.omega0 / 1e3)
    assert d.zeta_a == pytest.approx(r.kappa / (2 * r.Q))
    assert d.KG_B == pytest.approx(v.KG - r.alpha * SHIP.GM)
    assert d.roll_deg == pytest.approx(math.degrees(r.certified_peak_R))
    eta = d.worst_eta
    assert d.stroke == pytest.approx(SYSTEM_I.harmonic_balance(r.params, [eta]).r[0, 0] * SHIP.GM)
    assert d.bare_roll_deg == pytest.approx(math.degrees(certify(SYSTEM_I, r.params.replace(mu=0), r.band).peak_R))
    assert 0 < d.reduction_reference < d.reduction_bare < 100


def test_vessel_bounds_keep_the_absorber_in_the_hull():
    lo, hi = vessel_bounds(SHIP).alpha
    v = SHIP.row
    assert v.KG - hi * SHIP.GM == pytest.approx(0.0, abs=1e-12)  # at the keel
    assert v.KG - lo * SHIP.GM == pytest.approx(v.KM, abs=1e-12)  # at KM (no depth given)
    deep = map_vessel(v.replace(depth=6.0), "paper")
    assert v.KG - vessel_bounds(deep).alpha[0] * deep.GM == pytest.approx(6.0)
    r = tune_vessel(SHIP, DesignSpec(vary=("Q", "kappa", "alpha")))
    kgb = physical_design(SHIP, r.params, r.band).KG_B
    assert -1e-9 <= kgb <= v.KM + 1e-9


def conditions_of_ship():
    """Three loading conditions of the paper's ship: GM, T0 and ε differ."""
    v = SHIP.row
    rows = [v, v.replace(name="light", KG=3.50, displacement=880e3, roll_period=8.0, wave_moment=150e3,
                       roll_inertia=11800e3),
            v.replace(name="deep", KG=3.80, displacement=990e3, roll_period=9.4, wave_moment=170e3,
                    roll_inertia=13400e3)]
    return [map_vessel(r.replace(gm_source="period"), "paper") for r in rows]


def test_robust_tuning_holds_every_rows_bound_columns():
    """Each row's Q_max / kappa_min hold for that row's own Q and κ, not only the first row's
    (the 'deep' row has the longest period, so its Q = T0/T_a is the largest)."""
    mappings = conditions_of_ship()
    free = tune_robust(mappings)
    deep_Q = free.condition_params[2].Q
    limit = round(0.97 * deep_Q, 4)
    bounded = [*mappings[:2], map_vessel(mappings[2].row.replace(Q_max=limit, kappa_min=0.5), "paper")]
    r = tune_robust(bounded)
    assert r.status == "optimal", r.message
    assert r.condition_params[2].Q <= limit * (1 + 1e-9)
    assert r.condition_params[2].Q == pytest.approx(limit, rel=1e-6)  # the bound is active
    assert r.condition_params[2].kappa >= 0.5 * (1 - 1e-9)
    assert r.certified_peak_R >= free.certified_peak_R * (1 - 1e-9)  # a narrower choice is no better
    clash = [map_vessel(mappings[0].row.replace(Q_min=1.2), "paper"), *bounded[1:]]
    with pytest.raises(ValueError, match=r"no shared Q satisfies every loading condition's bounds \(of the first "
                                         r"row, 'deep' \(Q_max = "):
        tune_robust([clash[0], clash[1], map_vessel(mappings[2].row.replace(Q_max=1.0), "paper")])


def test_robust_tuning_minimises_the_worst_condition():
    mappings = conditions_of_ship()
    robust = tune_robust(mappings)
    assert robust.status == "optimal", robust.message
    conditions = robust_conditions(mappings)
    # the shared absorber: one period, one damping coefficient, one height
    Ta = [m.vessel.roll_period / p.Q for m, p in zip(mappings, robust.condition_params)]
    b = [p.kappa * m.vessel.absorber_mass * m.omega0 for m, p in zip(mappings, robust.condition_params)]
    kgb = [m.vessel.KG - p.alpha * m.GM for m, p in zip(mappings, robust.condition_params)]
    assert np.ptp(Ta) < 1e-9 * Ta[0] and np.ptp(b) < 1e-9 * b[0] and np.ptp(kgb) < 1e-9
    worst_robust = max(certify(SYSTEM_I, p, robust.band).peak_R for p in robust.condition_params)
    assert worst_robust == pytest.approx(robust.certified_peak_R, rel=1e-9)
    # any single-condition design, applied to all conditions, is no better in the worst case
    for m in mappings:
        single = tune_vessel(m)
        # express that design in the first row's variables, then in every condition
        T_a = m.vessel.roll_period / single.Q
        b_coef = single.kappa * m.vessel.absorber_mass * m.omega0
        Q0 = mappings[0].vessel.roll_period / T_a
        k0 = b_coef / (mappings[0].vessel.absorber_mass * mappings[0].omega0)
        worst = max(certify(SYSTEM_I, c.params(SYSTEM_I, {"Q": Q0, "kappa": k0, "alpha": robust.alpha}),
                            robust.band).peak_R for c in conditions)
        assert worst_robust <= worst * (1 + 1e-9)


def test_halton_starts_equal_scipy_qmc():
    """The tuner's own Halton sequence (no scipy.stats import at a cold start) against
    scipy.stats.qmc.Halton(scramble=False): the same points to rounding."""
    from scipy.stats import qmc

    from stabilizer.analysis.tuning.optimise import halton

    for d in (1, 2, 3, 6):
        np.testing.assert_allclose(halton(64, d), qmc.Halton(d=d, scramble=False).random(64), rtol=0, atol=1e-15)
