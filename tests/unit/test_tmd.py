"""Unit tests of the classical TMD limit and its map to Den Hartog's parameters."""

import numpy as np
import pytest

from stabilizer.models.parameters import Params
from stabilizer.models import SYSTEM_I, TMD
from stabilizer.models.tmd import from_den_hartog, to_den_hartog

from ..helpers import assert_close


@pytest.mark.parametrize("alpha", [0.0, 1.0, 2.9, -0.5])
def test_den_hartog_round_trip(alpha):
    dh = to_den_hartog(from_den_hartog(0.05, 0.95, 0.13, 0.02, alpha=alpha))
    assert_close([dh.mass_ratio, dh.f, dh.zeta, dh.zeta1], [0.05, 0.95, 0.13, 0.02], rtol=1e-14, what="round trip")


def test_tmd_response_is_classical_two_mass_system():
    """R/ε equals |x1/x_st| of the classical primary–absorber pair (Den Hartog's formula
    with a damped primary), in Den Hartog's variables g = ω/ω1, f, ζ, ζ1, μ."""
    p = Params(eps=1.0, mu=0.02, alpha=1.5, kappa0=0.04, kappa=0.1, Q=0.97)
    dh = to_den_hartog(p)
    eta = np.linspace(0.3, 2.0, 400)
    g = dh.frequency(eta)
    mu, f, z, z1 = dh.mass_ratio, dh.f, dh.zeta, dh.zeta1
    # (−g² + 2iζ1 g + 1) X + μ(... ) : solve the 2×2 classical system directly
    num = f**2 - g**2 + 2j * z * f * g
    den = (1 - g**2 + 2j * z1 * g) * num - mu * g**2 * (f**2 + 2j * z * f * g)
    classical = np.abs(num / den)
    assert_close(TMD.harmonic_balance(p, eta).R[:, 0], classical, rtol=1e-12, what="x1/x_st")


def test_tmd_is_system_i_without_gravity_coupling():
    """Same inertia coupling as System I; differs only through q² cross terms."""
    p = Params(eps=0.02, mu=0.01, alpha=2.0, kappa0=0.05, kappa=0.02, Q=1.0)
    y = np.array([0.1, -0.05, 0.02, 0.3])
    d_tmd = TMD.rhs(0.0, y, p, 1.0)
    d_i = SYSTEM_I.rhs(0.0, y, p.replace(mu=0.0), 1.0)
    d_t0 = TMD.rhs(0.0, y, p.replace(mu=0.0), 1.0)
    assert not np.allclose(d_tmd, d_i)
    # with μ = 0 the pendulum equations agree up to sin φ vs φ (TMD is linear)
    assert_close(d_t0[2] - d_i[2], np.sin(y[0]) - y[0], rtol=1e-12, what="φ'' difference")


def test_alpha_minus_one_cannot_be_mapped():
    with pytest.raises(ValueError, match="alpha = -1"):
        from_den_hartog(0.05, 0.95, 0.1, alpha=-1.0)
