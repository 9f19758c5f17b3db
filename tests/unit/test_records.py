"""The one converter of results to plain data (stabilizer.records), which every writer uses."""

import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from stabilizer.records import fields_dict, finite_or_none, json_ready, plain


@dataclass(frozen=True)
class _Fields:
    a: float
    b: tuple


class _Contract:
    def to_dict(self):
        return {"renamed": np.float64(2.5), "inf": math.inf}


def test_plain_data_of_numpy_tuples_dataclasses_and_contracts():
    data = {"array": np.array([[1.0, np.nan]]), "scalar": np.int64(3), "tuple": (1, (2, 3)), "set": {4},
            "path": Path("a/b"), "fields": _Fields(1.0, (np.float32(0.5),)), "contract": _Contract(), "none": None}
    out = plain(data)
    assert out["array"][0][0] == 1.0 and math.isnan(out["array"][0][1])  # plain keeps NaN; json_ready does not
    assert out["scalar"] == 3 and type(out["scalar"]) is int
    assert out["tuple"] == [1, [2, 3]] and out["set"] == [4] and out["path"] == "a/b"
    assert out["fields"] == {"a": 1.0, "b": [0.5]}
    assert out["contract"] == {"renamed": 2.5, "inf": math.inf}  # a result's own to_dict is its contract
    assert fields_dict(_Fields(1.0, ())) == {"a": 1.0, "b": ()}


def test_json_ready_is_strict_json():
    """Every non-finite number becomes null (never a number that looks like one), at any depth."""
    data = {"x": [math.inf, -math.inf, math.nan, 1.0], "y": np.array([np.inf]), "z": _Contract()}
    text = json.dumps(json_ready(data), allow_nan=False)
    assert json.loads(text) == {"x": [None, None, None, 1.0], "y": [None], "z": {"renamed": 2.5, "inf": None}}
    assert finite_or_none(np.float64("nan")) is None and finite_or_none(np.float32(2.0)) == 2.0
