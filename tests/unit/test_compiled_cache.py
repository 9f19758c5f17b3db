"""The compiled-code cache is keyed on the generated C code itself (issue 20: a key from the Python
source of some methods missed what they call, e.g. a parameter set's derived properties, and could
serve a stale library)."""

from __future__ import annotations

import shutil

import casadi as ca
import numpy as np
import pytest

from stabilizer.analysis.nonlinear import compiled

pytestmark = pytest.mark.skipif(shutil.which("gcc") is None and shutil.which("cc") is None,
                                reason="needs a C compiler")


def _function(scale):
    x = ca.SX.sym("x")
    return ca.Function("cache_probe", [x], [scale * ca.sin(x)])


def test_same_code_same_library_changed_code_new_library(tmp_path, monkeypatch):
    monkeypatch.setenv("STABILIZER_CACHE", str(tmp_path))
    f1 = compiled._compile(_function(2.0))
    libraries = sorted(p.name for p in tmp_path.glob("*.so"))
    assert len(libraries) == 1
    f1_again = compiled._compile(_function(2.0))  # the same equations: the cached library, no new one
    assert sorted(p.name for p in tmp_path.glob("*.so")) == libraries
    # the same name and inputs but a different expression (as a changed derived property would make)
    f2 = compiled._compile(_function(3.0))
    assert len(list(tmp_path.glob("*.so"))) == 2
    assert float(f1(0.5)) == pytest.approx(2.0 * np.sin(0.5), rel=1e-15)
    assert float(f1_again(0.5)) == pytest.approx(2.0 * np.sin(0.5), rel=1e-15)
    assert float(f2(0.5)) == pytest.approx(3.0 * np.sin(0.5), rel=1e-15)
    assert not list(tmp_path.glob("tmp*"))  # no build folder left behind
