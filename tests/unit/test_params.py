"""Unit tests of stabilizer.models.parameters (the parameter set of eq. 3)."""

import math

import numpy as np
import pytest

from stabilizer.models.parameters import ParameterError, Params

GOOD = dict(eps=0.02, mu=0.01, alpha=1.0, kappa0=0.05, kappa=0.02, Q=1.0)


@pytest.mark.parametrize(
    "name, value",
    [("mu", -0.1), ("kappa", -1e-9), ("kappa0", -0.5), ("Q", 0.0), ("Q", -1.0), ("eps", -0.01),
     ("mu", math.nan), ("alpha", math.inf), ("Q", -math.inf), ("eps", math.nan), ("kappa", "0.1"),
     ("mu", True), ("alpha", None)],
)
def test_invalid_value_names_parameter_and_range(name, value):
    with pytest.raises(ParameterError) as info:
        Params(**{**GOOD, name: value})
    err = info.value
    assert isinstance(err, ValueError)
    assert err.name == name
    message = str(err)
    assert message.startswith(f"{name} = ")
    assert repr(value) in message
    assert "must be" in message  # says what is valid


def test_bare_pendulum_and_zero_forcing_are_valid():
    p = Params(**{**GOOD, "mu": 0.0, "eps": 0.0, "kappa": 0.0, "kappa0": 0.0})
    assert p.mu_bar == 0.0 and p.q2 == 1.0


def test_locked_system_without_restoring_moment_is_rejected():
    """1 + μ(1+α) ≤ 0 means l_c ≤ 0: no natural frequency ω0 = sqrt(g/l_c)."""
    with pytest.raises(ParameterError) as info:
        Params(**{**GOOD, "mu": 0.5, "alpha": -3.0})
    assert info.value.name == "alpha" and "restoring" in str(info.value)


def test_derived_values_follow_eq3():
    p = Params(**{**GOOD, "mu": 0.03, "alpha": 2.9})
    inertia = 1 + 0.03 * 3.9**2
    assert p.mu_bar == pytest.approx(0.03 / inertia, rel=1e-15)
    assert p.q2 == pytest.approx(inertia / (1 + 0.03 * 3.9), rel=1e-15)
    eta = np.array([0.5, 1.0, 1.5])
    np.testing.assert_allclose(p.f(eta), p.q2 - 3.9 * eta**2, rtol=1e-15)
    np.testing.assert_allclose(p.h_minus(eta), p.q2 - 2 * 3.9 * eta**2, rtol=1e-15)
    np.testing.assert_allclose(p.h_plus(eta), p.q2 + 2 * 3.9 * eta**2, rtol=1e-15)


def test_frozen_and_whole_numbers_cast_to_float():
    p = Params(eps=1, mu=0, alpha=2, kappa0=0, kappa=0, Q=np.int64(1))
    assert all(type(v) is float for v in p.as_dict().values())
    with pytest.raises(AttributeError):
        p.mu = 0.5  # frozen
    assert p.replace(Q=2).Q == 2.0
    with pytest.raises(ParameterError):
        p.replace(Q=-2)


def test_as_dict_round_trip():
    p = Params(**GOOD)
    assert Params(**p.as_dict()) == p
    assert Params.field_names() == ("eps", "mu", "alpha", "kappa0", "kappa", "Q")
