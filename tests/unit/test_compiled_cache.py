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


def test_a_private_cache_is_used_only_if_it_is_ours_alone(tmp_path, monkeypatch):
    """A cache folder someone else could write (or made first) could hold a planted library: the fallback
    takes it only when it is a directory of this user that nobody else may write."""
    import os
    import tempfile

    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    own = compiled._private_cache()
    assert own == tmp_path / f"stabilizer-cache-{os.getuid()}" and not own.stat().st_mode & 0o077
    own.chmod(0o777)  # now anyone may write it
    other = compiled._private_cache()
    assert other != own and other.is_dir() and not other.stat().st_mode & 0o077


def test_a_cache_that_cannot_be_created_falls_back(tmp_path, monkeypatch):
    blocker = tmp_path / "file"
    blocker.write_text("not a folder")
    monkeypatch.setenv("STABILIZER_CACHE", str(blocker / "cache"))
    path = compiled._cache_dir()
    assert path.is_dir() and blocker not in path.parents
