"""A model of three degrees of freedom, a hull with two tanks, runs through the whole tool as a plug-in.

The n-state linear core (:mod:`stabilizer.models.statespace`) carries any size of linear model; this
test registers one of three degrees of freedom, with no change to any other file, and runs curve,
tune, simulate, periodic, map and design on it through the command line.

The model is the ship-consistent linear hull + U-tube model (Lloyd 1989, ch. 13; docs/theory.md §6)
with two tanks k = 1, 2 (masses μ_k = m_k/M, depths α_k = d_k/GM below G, frequency ratios Q_k and
dampings κ_k), from T = ½Iφ̇² + Σ ½m_k(u̇_k² + 2d_k u̇_k φ̇) and V = ½MgGMφ² + Σ (m_k g u_k φ + ½k_k u_k²)
to first order, in τ = ω0t, w_k = u_k/GM, j = I/(M GM²):

    φ'' + Σ (μ_k α_k/j) w_k'' + κ0 φ' + φ + Σ μ_k w_k = ε cos ητ,
    w_k'' + α_k φ'' + κ_k w_k' + Q_k² w_k + j φ = 0.

The tanks do not couple to each other directly, so the roll has a closed form by eliminating each
tank: Φ = ε / (Z00 − Σ Z0k Zk0 / Zkk) and W_k = −Zk0 Φ / Zkk, with Z00 = 1 − η² + iκ0η,
Z0k = μ_k(1 − η²α_k/j), Zk0 = j − η²α_k, Zkk = Q_k² − η² + iκ_kη. The tool computes the same by LU
of the 3 × 3 system; the two routes are compared. Two identical tanks at one height are one tank of
their joint mass (w1 = w2), which the built-in 2-DOF ship model computes by its own closed forms.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
import pytest

from stabilizer.models.linear import LinearModel
from stabilizer.models.parameters import ALPHA, EPS, INERTIA_RATIO, KAPPA, KAPPA0, MU, Q, Parameter, ParameterSet
from stabilizer.models.ship import SHIP_I, ship_quantities
from ..helpers import registered, run_cli

MU2 = Parameter("mu2", "μ₂", "second tank's mass ratio μ₂ must be a number from 0 to 1", 0.0, True, 1.0,
                help="second tank's mass ratio μ₂ (plug-in hull-two-tanks)")
ALPHA2 = Parameter("alpha2", "α₂", "second tank's depth α₂ must be a number from −100 to 100", -100.0, True, 100.0,
                   help="second tank's depth below G in GM, α₂ (plug-in hull-two-tanks)")
Q2 = Parameter("Q2", "Q₂", "second tank's frequency ratio Q₂ must be a number above 0 and at most 100", 0.0, False,
               100.0, help="second tank's frequency ratio Q₂ (plug-in hull-two-tanks)")
KAPPA2 = Parameter("kappa2", "κ₂", "second tank's damping κ₂ must be a number from 0 to 100", 0.0, True, 100.0,
                   help="second tank's damping κ₂ (plug-in hull-two-tanks)")


@dataclass(frozen=True, slots=True)
class TwoTankParams(ParameterSet):
    eps: float
    mu: float
    alpha: float
    kappa0: float
    kappa: float
    Q: float
    inertia_ratio: float
    mu2: float
    alpha2: float
    Q2: float
    kappa2: float

    SPEC: ClassVar[tuple] = (EPS, MU, ALPHA, KAPPA0, KAPPA, Q, INERTIA_RATIO, MU2, ALPHA2, Q2, KAPPA2)


class HullTwoTanks(LinearModel):
    name = "hull-two-tanks"
    system = "two-tanks"
    family = "ship"
    label = "hull + two tanks"
    title = "ship-consistent hull with two U-tube tanks (linear, three degrees of freedom)"
    params_type = TwoTankParams
    dof = 3
    design = ("Q", "kappa", "Q2", "kappa2")
    bounds = {"Q": (0.5, 1.5), "kappa": (1e-3, 2.0), "Q2": (0.5, 1.5), "kappa2": (1e-3, 2.0)}
    nominal = {"Q": 1.0, "Q2": 1.0}
    defaults = {"kappa": 0.1, "kappa2": 0.1}
    effective_mass = True

    def matrices(self, p):
        j = p.inertia_ratio
        return (((1.0, p.mu * p.alpha / j, p.mu2 * p.alpha2 / j), (p.alpha, 1.0, 0.0), (p.alpha2, 0.0, 1.0)),
                ((p.kappa0, 0.0, 0.0), (0.0, p.kappa, 0.0), (0.0, 0.0, p.kappa2)),
                ((1.0, p.mu, p.mu2), (j, p.Q * p.Q, 0.0), (j, 0.0, p.Q2 * p.Q2)),
                (1.0, 0.0, 0.0))

    def bare(self, p):
        return p.replace(mu=0.0, mu2=0.0)

    def absorber_mass_ratio(self, p):
        return p.mu + p.mu2

    def vessel_quantities(self, vessel):
        return ship_quantities(vessel)

    def vessel_params(self, quantities, **design):
        """The row's absorber mass split equally between two tanks at its height."""
        half = 0.5 * quantities["mu"]
        values = dict(eps=quantities["eps"], mu=half, alpha=quantities["alpha"], kappa0=quantities["kappa0"],
                      inertia_ratio=quantities["inertia_ratio"], mu2=half, alpha2=quantities["alpha"],
                      Q=1.0, kappa=0.1, Q2=1.0, kappa2=0.1)
        values.update({k: v for k, v in design.items() if k in values})
        return TwoTankParams(**values)


MODEL = HullTwoTanks()
P = dict(eps=0.01, mu=0.01, alpha=0.5, kappa0=0.02, kappa=0.13, Q=0.92, inertia_ratio=30.0, mu2=0.01, alpha2=-0.5,
         Q2=1.11, kappa2=0.1)


def closed_form(eta, p=P):
    """(|Φ|, |W1|, |W2|) by eliminating each tank (module docstring)."""
    eta = np.asarray(eta, dtype=float)
    e2, j = eta**2, p["inertia_ratio"]
    z00 = 1 - e2 + 1j * p["kappa0"] * eta
    tanks = [(p["mu"], p["alpha"], p["Q"], p["kappa"]), (p["mu2"], p["alpha2"], p["Q2"], p["kappa2"])]
    z = [(mu * (1 - e2 * a / j), j - e2 * a, q * q - e2 + 1j * k * eta) for mu, a, q, k in tanks]
    phi = p["eps"] / (z00 - sum(z0k * zk0 / zkk for z0k, zk0, zkk in z))
    return np.abs(phi), *(np.abs(zk0 * phi / zkk) for _, zk0, zkk in z)


@pytest.fixture(autouse=True)
def plugin():
    yield from registered(MODEL)


run = run_cli


def options(p=P):
    return ["--system", "two-tanks", *[x for name, v in p.items()
                                       for x in (MODEL.params_type.parameter(name).cli_option, repr(v))]]


def test_curve_matches_the_closed_form_of_three_degrees_of_freedom(capsys):
    code, out, err = run(capsys, "curve", *options(), "--eta", "0.6:1.4:81", "--json")
    assert code == 0, err
    data = json.loads(out)
    eta = np.array([s["eta"] for s in data["solutions"]])
    R, w1, w2 = closed_form(eta)
    np.testing.assert_allclose([s["R"] for s in data["solutions"]], R, rtol=1e-12)
    np.testing.assert_allclose([s["r"] for s in data["solutions"]], np.maximum(w1, w2), rtol=1e-12)
    assert data["system"] == "two-tanks" and data["params"]["Q2"] == 1.11


def test_two_identical_tanks_are_one_tank_of_their_joint_mass():
    """w1 = w2: the general routes on 3 × 3 against the built-in ship model's 2-DOF closed forms
    (Cramer's rule, the quartic's h2, Routh–Hurwitz, μj/Q²), and the two certificates."""
    p3 = MODEL.params(**dict(P, alpha2=P["alpha"], Q2=P["Q"], kappa2=P["kappa"]))
    p2 = SHIP_I.params(eps=P["eps"], mu=P["mu"] + P["mu2"], alpha=P["alpha"], kappa0=P["kappa0"], kappa=P["kappa"],
                       Q=P["Q"], inertia_ratio=P["inertia_ratio"])
    eta = np.linspace(0.5, 1.5, 201)
    b3, b2 = MODEL.harmonic_balance(p3, eta), SHIP_I.harmonic_balance(p2, eta)
    np.testing.assert_allclose(b3.R, b2.R, rtol=1e-12)
    np.testing.assert_allclose(b3.r, b2.r, rtol=1e-12)
    assert MODEL.h2(p3) == pytest.approx(float(SHIP_I.h2(p2)), rel=1e-10)
    assert MODEL.gm_loss(p3) == pytest.approx(SHIP_I.gm_loss(p2), rel=1e-14)
    assert MODEL.stable(p3) and SHIP_I.stable(p2)
    c3, c2 = MODEL.certify(p3, (0.8, 1.2)), SHIP_I.certify(p2, (0.8, 1.2))
    assert c3.certified and c2.certified
    assert c3.peak_R == pytest.approx(c2.peak_R, rel=1e-9) and c3.upper_R == pytest.approx(c2.upper_R, rel=1e-9)
    assert c3.stroke_r == pytest.approx(c2.stroke_r, rel=1e-9) and c3.upper_r == pytest.approx(c2.upper_r, rel=1e-9)


def test_certificate_brackets_the_dense_maximum_of_each_tank():
    """r = max over the tanks: its proven upper bound is at or above the dense-sampled maximum of
    either tank's stroke, and the bracket is closed."""
    c = MODEL.certify(MODEL.params(**P), (0.8, 1.2))
    eta = np.linspace(0.8, 1.2, 400001)
    R, w1, w2 = closed_form(eta)
    assert c.certified and c.method == "hamiltonian"
    assert c.peak_R <= R.max() * (1 + 1e-9) and c.upper_R >= R.max()
    assert c.peak_R == pytest.approx(R.max(), rel=1e-8)
    top = max(w1.max(), w2.max())
    assert c.stroke_r == pytest.approx(top, rel=1e-8) and c.upper_r >= top * (1 - 1e-12)


def test_gm_loss_is_the_schur_complement():
    """ΔGM/GM = Σ μ_k j / Q_k²: each tank's free-surface loss, added (K's Schur complement)."""
    p = MODEL.params(**P)
    want = P["mu"] * P["inertia_ratio"] / P["Q"] ** 2 + P["mu2"] * P["inertia_ratio"] / P["Q2"] ** 2
    assert MODEL.gm_loss(p) == pytest.approx(want, rel=1e-14)


def test_tune_four_variables_certified_and_no_worse_than_one_tank(capsys):
    """Minimax over Q, κ, Q2, κ2 with both tanks at one height: optimal and certified; the certified
    peak is the dense maximum of the closed form; and two tanks do at least as well as one tank of
    their joint mass tuned by the built-in model (the two-tank design space contains it)."""
    fixed = dict(P, alpha2=P["alpha"])
    base = [x for name in ("eps", "mu", "alpha", "kappa0", "inertia_ratio", "mu2", "alpha2")
            for x in (MODEL.params_type.parameter(name).cli_option, repr(fixed[name]))]
    code, out, err = run(capsys, "tune", "--system", "two-tanks", *base, "--vary", "Q,kappa,Q2,kappa2",
                         "--band", "0.8:1.2", "--json")
    assert code == 0, err
    r = json.loads(out)
    assert r["status"] == "optimal" and r["certificate"]["certified"] and r["vary"] == ["Q", "kappa", "Q2", "kappa2"]
    best = dict(fixed, Q=r["Q"], kappa=r["kappa"], Q2=r["Q2"], kappa2=r["kappa2"])
    R, _, _ = closed_form(np.linspace(0.8, 1.2, 400001), best)
    assert r["certified_peak_R"] == pytest.approx(R.max(), rel=1e-7)
    code, out, err = run(capsys, "tune", "--model", "ship", "--system", "I", "--eps", repr(P["eps"]), "--mu",
                         repr(P["mu"] + P["mu2"]), "--alpha", repr(P["alpha"]), "--kappa0", repr(P["kappa0"]),
                         "--inertia-ratio", repr(P["inertia_ratio"]), "--band", "0.8:1.2", "--json")
    assert code == 0, err
    one = json.loads(out)
    assert r["certified_peak_R"] <= one["certified_peak_R"] * (1 + 1e-6)


def test_tune_bounds_every_tank_stroke(capsys):
    """A stroke limit below the free optimum's binds each tank: the closed form's strokes of both tanks
    stay within it over the band."""
    limit = 0.8
    code, out, err = run(capsys, "tune", *options(), "--vary", "Q,kappa,Q2,kappa2", "--band", "0.8:1.2",
                         "--stroke-max", limit, "--json")
    assert code == 0, err
    r = json.loads(out)
    assert r["status"] == "optimal"
    best = dict(P, Q=r["Q"], kappa=r["kappa"], Q2=r["Q2"], kappa2=r["kappa2"])
    _, w1, w2 = closed_form(np.linspace(0.8, 1.2, 200001), best)
    assert max(w1.max(), w2.max()) <= limit * (1 + 1e-6)
    assert max(w1.max(), w2.max()) >= limit * (1 - 1e-3)  # the limit binds


def test_h2_objective_is_refused_with_the_reason(capsys):
    code, out, err = run(capsys, "tune", *options(), "--objective", "h2", "--json")
    assert code == 2 and out == ""
    assert "'h2'" in err and "two degrees of freedom" in err and "has 3" in err and "'rms'" in err


def test_simulate_and_periodic_agree_with_the_closed_form(capsys):
    """The compiled integrators of the 6-state first-order form: steady states and periodic orbits
    are the linear response (the model is linear), and the orbits are stable."""
    code, out, err = run(capsys, "simulate", *options(), "--eta", "0.9:1.1:5", "--json")
    assert code == 0, err
    sim = json.loads(out)["solutions"]
    eta = np.array([s["eta"] for s in sim])
    R, w1, w2 = closed_form(eta)
    np.testing.assert_allclose([s["phi_max"] for s in sim], R, rtol=1e-6)
    np.testing.assert_allclose([s["w_max"] for s in sim], np.maximum(w1, w2), rtol=1e-6)
    code, out, err = run(capsys, "periodic", *options(), "--eta", "0.9:1.1:5", "--json")
    assert code == 0, err
    orbits = json.loads(out)["solutions"]
    assert all(o["stable"] for o in orbits)
    np.testing.assert_allclose([o["R"] for o in orbits], closed_form(np.array([o["eta"] for o in orbits]))[0],
                               rtol=1e-6)


def test_vessel_row_maps_and_designs(tmp_path, capsys):
    ship = tmp_path / "two_tanks.csv"
    ship.write_text("name,system,displacement [t],KG [m],KM [m],roll_inertia [t*m^2],roll_period [s],"
                    "wave_moment [kN*m],absorber_mass [t],absorber_KG [m],roll_damping_ratio [-],gm_source\n"
                    "two tank ship,two-tanks,936,3.69,4.42,12655,8.63,163,28.8,3.0,0.05,period\n")
    code, out, err = run(capsys, "map", ship, "--json")
    assert code == 0, err
    (m,) = json.loads(out)["vessels"]
    assert m["system"] == "two-tanks" and m["model"] == "ship"
    code, out, err = run(capsys, "design", ship, "--out", tmp_path / "report", "--no-pdf", "--quiet",
                         "--vary", "Q,kappa,Q2,kappa2", "--json")
    assert code == 0, err
    (row,) = json.loads((tmp_path / "report.json").read_text())["rows"]
    tuning = row["tuning"]
    assert tuning["status"] == "optimal" and tuning["system"] == "two-tanks"
    assert {"Q", "kappa", "Q2", "kappa2"} <= set(tuning) and tuning["certificate"]["certified"]
    assert row["physical"]["reduction_bare"] > 0.5
    assert row["physical"]["absorber_mass"] == pytest.approx(28.8, rel=1e-12)  # both tanks' mass, not one's
    assert any("2 absorbers" in w and "Q2, kappa2" in w for w in row["warnings"])
    assert "two tank ship" in (tmp_path / "report.html").read_text()


def test_the_default_vary_tunes_every_tank(capsys, tmp_path):
    """Without --vary a model's default is every absorber's Q and κ (Model.default_vary), not only the first's."""
    assert MODEL.default_vary == ("Q", "kappa", "Q2", "kappa2")
    fixed = [x for name in ("eps", "mu", "alpha", "kappa0", "inertia_ratio", "mu2", "alpha2")
             for x in (MODEL.params_type.parameter(name).cli_option, repr(P[name]))]
    code, out, err = run(capsys, "tune", "--system", "two-tanks", *fixed, "--band", "0.8:1.2", "--json")
    assert code == 0, err
    assert json.loads(out)["vary"] == ["Q", "kappa", "Q2", "kappa2"]


def test_an_unstable_design_is_never_certified():
    """Tanks heavy enough that their static coupling beats the roll stiffness (ΔGM/GM > 1): the response
    |G(iη)| exists but there is no steady state, so the certificate stays open, and the tuning keeps
    the GM loss below 1 (the general models' static-stability constraint)."""
    p = MODEL.params(**dict(P, mu=0.04, mu2=0.04, Q=0.9, Q2=0.9))
    assert MODEL.gm_loss(p) > 1 and not MODEL.stable(p)
    c = MODEL.certify(p, (0.8, 1.2))
    assert not c.certified and c.upper_R == float("inf")
    (expr, lo, hi), = MODEL.design_constraints(p)
    assert expr < lo  # the tuner's constraint excludes it
