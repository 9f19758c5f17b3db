"""Unit tests of the FrequencyResponse result object."""

import numpy as np
import pytest

from stabilizer.models.parameters import Params
from stabilizer.analysis.response import frequency_response
from stabilizer.models import SYSTEM_II

from ..helpers import PAPER

THREE = Params(eps=0.005, mu=0.01, alpha=2.0, kappa0=0.01, kappa=0.01, Q=2.0)


def test_records_one_per_solution_sorted():
    eta = np.linspace(0.97, 0.99, 11)
    resp = frequency_response("II", THREE, eta)
    records = resp.solutions()
    assert len(records) == int(resp.count.sum()) > eta.size
    keys = [(r["eta"], r["branch"]) for r in records]
    assert keys == sorted(keys)
    for r in records:
        assert set(r) == {"eta", "branch", "R", "r", "w0", "stable"}
    # within one η, branch order is ascending R
    for e in eta:
        Rs = [r["R"] for r in records if r["eta"] == e]
        assert Rs == sorted(Rs)
    assert "coexisting" in resp.message and resp.status == "ok"


def test_to_frame_and_to_dict():
    resp = frequency_response("I", Params(**PAPER, alpha=1.0, Q=1.0), [0.9, 1.0, 1.1])
    frame = resp.to_frame()
    assert list(frame.columns) == ["eta", "branch", "R", "r", "w0", "stable"]
    assert len(frame) == 3 and frame.attrs["system"] == "I"
    d = resp.to_dict()
    assert d["system"] == "I" and d["params"]["Q"] == 1.0 and len(d["solutions"]) == 3


def test_plot_draws_unstable_dashed():
    import matplotlib

    matplotlib.use("Agg")
    resp = frequency_response(SYSTEM_II, THREE, np.linspace(0.95, 1.05, 301))
    axes = resp.plot(label="Q = 2")
    assert len(axes) == 3  # R, r, w0
    styles = {line.get_linestyle() for line in axes[0].get_lines()}
    assert styles == {"-", "--"}
    assert axes[-1].get_xlabel().startswith("η")
    import matplotlib.pyplot as plt

    plt.close("all")


def test_unbounded_response_is_reported_not_hidden():
    p = Params(eps=0.02, mu=0.0, alpha=1.0, kappa0=0.0, kappa=0.0, Q=1.0)
    resp = frequency_response("I", p, [1.0])
    assert resp.status == "non-finite" and resp.solutions()[0]["R"] is None


@pytest.mark.parametrize("system, eta, words", [
    ("I", [-0.1], "≥ 0"), ("I", [np.nan], "finite"), ("II", [0.0], "> 0 for System II"),
    ("tmd", [[1.0]], "one-dimensional"),
])
def test_bad_frequencies(system, eta, words):
    with pytest.raises(ValueError, match=words):
        frequency_response(system, Params(**PAPER, alpha=1.0, Q=1.0), eta)


def test_unknown_system_name():
    with pytest.raises(ValueError, match="valid are I, II, tmd"):
        frequency_response("III", Params(**PAPER, alpha=1.0, Q=1.0), [1.0])
