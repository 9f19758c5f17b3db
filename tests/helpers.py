"""Shared comparison helpers and reference closed forms for the tests.

Every tolerance used with these helpers is passed explicitly and scaled to the
quantity compared; the named constants say why a size was chosen.
"""

from __future__ import annotations

import numpy as np

#: rounding-level agreement of two formulas for the same closed form (≈ 1e4 ulp)
ROUNDOFF = 1e-12


def assert_close(actual, expected, *, rtol=0.0, atol=0.0, what=""):
    """``np.testing.assert_allclose`` with an explanation of what is compared."""
    np.testing.assert_allclose(actual, expected, rtol=rtol, atol=atol, err_msg=what)


def bare_pendulum(eps, kappa0, eta):
    """Linear bare pendulum amplitude ε / sqrt((1 − η²)² + κ0² η²)."""
    eta = np.asarray(eta, dtype=float)
    return eps / np.sqrt((1.0 - eta**2) ** 2 + (kappa0 * eta) ** 2)


def printed_eq8(p, eta):
    """R(η) and r(η) written literally as the paper's eqs. (6)–(9) and (7)."""
    eta = np.asarray(eta, dtype=float)
    f = p.q2 - (1 + p.alpha) * eta**2
    den = (p.Q**2 - eta**2) ** 2 + p.kappa**2 * eta**2
    F1 = -f * (p.Q**2 - eta**2) / den
    F2 = -f * p.kappa * eta / den
    R = p.eps / np.sqrt((1 - eta**2 + p.mu_bar * f * F1) ** 2 + (p.kappa0 * eta - p.mu_bar * f * F2) ** 2)
    r = np.abs(f) / np.sqrt(den) * R
    return R, r


# The paper's Section 4 settings (ε, μ, κ0, κ the same for both systems)
PAPER = dict(eps=0.02, mu=0.01, kappa0=0.05, kappa=0.02)


def run_cli(capsys, *argv):
    """(exit status, stdout, stderr) of the command line run in-process on ``argv`` (any objects, as text)."""
    from stabilizer.cli import main

    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    return code, out, err


def registered(model):
    """A pytest fixture body: ``model`` registered as a plug-in for the test, then removed."""
    from stabilizer.models import registry

    registry.register(model, replace=True)
    yield model
    registry.unregister(model.name)
