"""A model added as a plug-in runs through the whole tool with no change to any other file.

The model here is the textbook one: a damped single-degree-of-freedom primary (mass m1,
stiffness k1, damping ratio ζ1) carrying a classical tuned mass damper (m2, k2, c2), in time
scaled by the primary's own frequency ω1 = √(k1/m1), with the absorber's stroke z relative to the
primary (Den Hartog, *Mechanical Vibrations*, 1956, §3.3):

    x'' + 2ζ1 x' + x − μ(κ z' + Q² z) = ε cos ητ,      z'' + κ z' + Q² z = −x'',

μ = m2/m1, Q = ω2/ω1, κ = c2/(m2 ω1). Its parameter set is its own (ζ1 instead of κ0, no α); it
gives only its matrices (the rest is the linear-model machinery) and how a vessel row maps onto
it. The test registers it and runs map, curve, tune, simulate, periodic and design on it through
the command line, and checks the answers against the closed-form response of the same equations.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np
import pytest

from stabilizer.models.linear import LinearModel
from stabilizer.models.parameters import EPS, MU, Q, KAPPA, Parameter, ParameterSet
from ..helpers import registered, run_cli

ZETA1 = Parameter("zeta1", "ζ1", "primary damping ratio ζ1 must be a finite number ≥ 0", 0.0, True,
                  help="primary damping ratio ζ1 ≥ 0 (plug-in model sdof-tmd)")


@dataclass(frozen=True, slots=True)
class SdofParams(ParameterSet):
    eps: float
    mu: float
    zeta1: float
    Q: float
    kappa: float

    SPEC: ClassVar[tuple] = (EPS, MU, ZETA1, Q, KAPPA)


class SdofTMD(LinearModel):
    name = "sdof-tmd"
    system = "sdof-tmd"
    family = "textbook"
    label = "SDOF + TMD"
    title = "damped single-degree-of-freedom primary with a classical tuned mass damper (Den Hartog)"
    params_type = SdofParams
    design = ("Q", "kappa")
    bounds = {"Q": (0.5, 1.5), "kappa": (1e-3, 2.0)}

    def matrices(self, p):
        return (((1.0, 0.0), (1.0, 1.0)), ((2.0 * p.zeta1, -p.mu * p.kappa), (0.0, p.kappa)),
                ((1.0, -p.mu * p.Q * p.Q), (0.0, p.Q * p.Q)), (1.0, 0.0))

    def vessel_params(self, quantities, **design):
        return SdofParams(eps=quantities["eps"], mu=quantities["mu"], zeta1=0.5 * quantities["kappa0"],
                          Q=design["Q"], kappa=design["kappa"])

    def slowest_decay(self, p):
        return max(min(p.zeta1, p.kappa / 2.0), 1e-3)


MODEL = SdofTMD()
P = dict(eps=0.01, mu=0.05, zeta1=0.02, Q=0.95, kappa=0.1)


def closed_form(eta, p=P):
    """x/ε of the equations above: (Q² − η² + iκη) / [(1 − η² + 2iζ1η)(Q² − η² + iκη) − μη²(Q² + iκη)]."""
    d = p["Q"] ** 2 - eta**2 + 1j * p["kappa"] * eta
    den = (1 - eta**2 + 2j * p["zeta1"] * eta) * d - p["mu"] * eta**2 * (p["Q"] ** 2 + 1j * p["kappa"] * eta)
    return p["eps"] * np.abs(d / den)


@pytest.fixture(autouse=True)
def plugin():
    yield from registered(MODEL)


run = run_cli


PARAMS = ["--system", "sdof-tmd", "--eps", "0.01", "--mu", "0.05", "--zeta1", "0.02", "--Q", "0.95", "--kappa", "0.1"]


def test_curve_runs_on_the_plugin_and_matches_the_closed_form(capsys):
    code, out, err = run(capsys, "curve", *PARAMS, "--eta", "0.8:1.2:41", "--json")
    assert code == 0, err
    data = json.loads(out)
    eta = np.array([s["eta"] for s in data["solutions"]])
    R = np.array([s["R"] for s in data["solutions"]])
    np.testing.assert_allclose(R, closed_form(eta), rtol=1e-12)
    assert data["system"] == "sdof-tmd" and data["model"] == "textbook" and data["params"]["zeta1"] == 0.02


def test_tune_finds_den_hartogs_neighbourhood(capsys):
    """H∞ tuning of a lightly damped primary: near Den Hartog's f = 1/(1+μ), ζ = √(3μ/(8(1+μ)³))
    (Ormondroyd & Den Hartog 1928), and the certified peak matches dense sampling of the closed form."""
    code, out, err = run(capsys, "tune", "--system", "sdof-tmd", "--eps", "1", "--mu", "0.05", "--zeta1", "0.001",
                         "--band", "0.7:1.3", "--json")
    assert code == 0, err
    r = json.loads(out)
    assert r["status"] == "optimal" and r["system"] == "sdof-tmd" and "alpha" not in r
    assert r["Q"] == pytest.approx(1 / 1.05, rel=0.02)
    zeta = r["kappa"] / (2 * r["Q"])
    assert zeta == pytest.approx(math.sqrt(3 * 0.05 / (8 * 1.05**3)), rel=0.1)
    eta = np.linspace(0.7, 1.3, 200001)
    best = dict(P, eps=1.0, zeta1=0.001, Q=r["Q"], kappa=r["kappa"])
    assert r["certified_peak_R"] == pytest.approx(closed_form(eta, best).max(), rel=1e-7)


def test_simulate_and_periodic_agree_with_the_linear_response(capsys):
    """The compiled integrator of the plug-in's own equations: its steady state is the linear
    response (the model is linear), and its periodic orbits are stable."""
    code, out, err = run(capsys, "simulate", *PARAMS, "--eta", "0.9:1.1:5", "--json")
    assert code == 0, err
    sim = json.loads(out)["solutions"]
    eta = np.array([s["eta"] for s in sim])
    np.testing.assert_allclose([s["phi_max"] for s in sim], closed_form(eta), rtol=1e-6)
    code, out, err = run(capsys, "periodic", *PARAMS, "--eta", "0.9:1.1:5", "--json")
    assert code == 0, err
    orbits = json.loads(out)["solutions"]
    assert all(o["stable"] for o in orbits)
    np.testing.assert_allclose([o["R"] for o in orbits], closed_form(np.array([o["eta"] for o in orbits])),
                               rtol=1e-6)


def test_vessel_file_map_and_design(tmp_path, capsys):
    """A vessel row that names the plug-in's system maps through the plug-in's own vessel mapping,
    and the design report is written for it."""
    ship = (tmp_path / "tmd_ship.csv")
    ship.write_text("name,system,displacement [t],KG [m],KM [m],roll_inertia [t*m^2],roll_period [s],"
                    "wave_moment [kN*m],absorber_mass [t],absorber_KG [m],roll_damping_ratio [-],gm_source\n"
                    "tmd ship,sdof-tmd,936,3.69,4.42,12655,8.63,163,28.8,1.56,0.05,period\n")
    code, out, err = run(capsys, "map", ship, "--json")
    assert code == 0, err
    (m,) = json.loads(out)["vessels"]
    assert m["system"] == "sdof-tmd" and m["model"] == "textbook"
    out_stem = tmp_path / "report"
    code, out, err = run(capsys, "design", ship, "--out", out_stem, "--no-pdf", "--quiet", "--json")
    assert code == 0, err
    report = json.loads((tmp_path / "report.json").read_text())
    (row,) = report["rows"]
    assert row["tuning"]["status"] == "optimal" and row["tuning"]["system"] == "sdof-tmd"
    assert row["physical"]["reduction_bare"] > 0 and row["nonlinear"] is not None
    assert "tmd ship" in (tmp_path / "report.html").read_text()
