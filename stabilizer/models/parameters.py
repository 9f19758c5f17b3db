"""Parameter sets of the models: named, validated, immutable.

Conventions (written down once, used everywhere)
-----------------------------------------------
* Angles are in radians; ``R`` is the roll (pendulum) amplitude in radians.
* Lengths are scaled by the pendulum length ``l`` (for a vessel: ``l = GM``):
  ``w = u / l``, ``alpha = l0 / l``.
* Time is scaled by ``omega0``, the roll natural frequency with the absorber *locked*
  (``u = 0``): ``tau = omega0 * t``; ``eta = omega / omega0``. In the paper's models
  ``omega0 = sqrt(g / l_c)`` with the reduced length
  ``l_c = [M l^2 + m (l + l0)^2] / [M l + m (l + l0)]``, so ``q^2 = g / (l omega0^2) = l_c / l``.
* The excitation amplitude is always the parameter ``eps`` (ε): every model is excited by
  ε cos(ητ) on its roll equation, and statistics normalise by it.

A model's parameters are a frozen dataclass deriving from :class:`ParameterSet`; its
``SPEC`` lists one :class:`Parameter` per field, which carries the valid range and the
command-line help. Only the independent inputs are stored; derived values (the coupling
groups ``mu_bar``, ``q2``, ``arm`` of the equations of motion) are computed, with plain
arithmetic, so that the same formulas serve floats, numpy arrays and CasADi symbols
(:meth:`ParameterSet.symbolic`).

This module needs only the standard library (numpy is imported inside the methods that take
arrays): the command line builds its options from the parameter specifications without
loading numpy.
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from dataclasses import dataclass
from typing import ClassVar

__all__ = ["Parameter", "ParameterSet", "ParameterError", "Params", "ShipParams", "derived_groups",
           "PAPER_PARAMETERS", "SHIP_PARAMETERS", "BUILTIN_SETS"]


class ParameterError(ValueError):
    """An invalid dimensionless parameter.

    Attributes
    ----------
    name : str
        The parameter's name as in its parameter set (``"mu"``, ``"Q"``, ...).
    value : object
        The offending value.
    valid : str
        What would be valid, in words.
    """

    def __init__(self, name: str, value: object, valid: str):
        self.name = name
        self.value = value
        self.valid = valid
        super().__init__(f"{name} = {value!r} is invalid: {valid}")


@dataclass(frozen=True)
class Parameter:
    """One dimensionless input of a model: its name, valid range and command-line help.

    Parameters
    ----------
    name : str
        Field name in the parameter set (and the JSON key).
    symbol : str
        The symbol used in text (ε, μ, ...).
    valid : str
        What is valid, in words (the error message).
    lower : float
        Lower limit; ``inclusive`` says whether the limit itself is valid.
    inclusive : bool
    upper : float
        Upper limit (inclusive); ``inf`` for none.
    help : str
        One-line help for the command line.
    option : str
        The command-line option; default ``--<name>``.
    """

    name: str
    symbol: str
    valid: str
    lower: float = -math.inf
    inclusive: bool = False
    upper: float = math.inf
    help: str = ""
    option: str = ""

    @property
    def dest(self) -> str:
        """The command line's argparse destination of this parameter (``p_<name>``)."""
        return "p_" + self.name

    @property
    def cli_option(self) -> str:
        """The command-line option of this parameter (``--eps``, ``--inertia-ratio``)."""
        return self.option or f"--{self.name}"

    def check(self, raw) -> float:
        """The value as a float, or :class:`ParameterError` naming it and the valid range.

        Booleans, non-numbers, non-finite values and values outside the range are refused;
        whole numbers become floats (they must not change the arithmetic).
        """
        if isinstance(raw, bool) or not isinstance(raw, numbers.Real):
            raise ParameterError(self.name, raw, self.valid)
        try:
            value = float(raw)
        except (OverflowError, ValueError):
            raise ParameterError(self.name, raw, self.valid) from None
        if not math.isfinite(value):
            raise ParameterError(self.name, raw, self.valid)
        below = (value < self.lower) if self.inclusive else (value <= self.lower)
        if below or value > self.upper:
            raise ParameterError(self.name, raw, self.valid)
        return value


class ParameterSet:
    """Base of the models' parameter dataclasses (frozen, validated on construction).

    Subclasses are ``@dataclass(frozen=True, slots=True)`` with one field per entry of
    ``SPEC``, in the same order.
    """

    __slots__ = ()
    SPEC: ClassVar[tuple[Parameter, ...]] = ()

    def __post_init__(self) -> None:
        for par in self.SPEC:
            object.__setattr__(self, par.name, par.check(getattr(self, par.name)))
        self._validate()

    def _validate(self) -> None:
        """Cross-checks between parameters (raise :class:`ParameterError`)."""

    # -- conveniences ------------------------------------------------------------------
    def replace(self, **changes) -> "ParameterSet":
        """Return a copy with some inputs changed (validated again)."""
        return dataclasses.replace(self, **changes)

    def as_dict(self) -> dict[str, float]:
        """The inputs as a plain dict (JSON-ready), in ``SPEC`` order."""
        return {par.name: getattr(self, par.name) for par in self.SPEC}

    def derived(self) -> dict[str, float]:
        """The η-independent derived values as a plain dict."""
        return {}

    def vector(self) -> list[float]:
        """The inputs as floats in ``SPEC`` order (what compiled functions take)."""
        return [float(getattr(self, par.name)) for par in self.SPEC]

    @classmethod
    def field_names(cls) -> tuple[str, ...]:
        """Names of the inputs, in ``SPEC`` order."""
        return tuple(par.name for par in cls.SPEC)

    @classmethod
    def parameter(cls, name: str) -> Parameter:
        """The :class:`Parameter` called ``name``.

        Raises
        ------
        KeyError
            If this set has no such parameter.
        """
        for par in cls.SPEC:
            if par.name == name:
                return par
        raise KeyError(name)

    @classmethod
    def symbolic(cls, values) -> "ParameterSet":
        """An unvalidated instance holding ``values`` (e.g. CasADi symbols) in ``SPEC`` order.

        The derived properties work on it unchanged: they are plain arithmetic. Used to build
        the compiled integrators and the tuning problems from the models' own equations.
        """
        obj = object.__new__(cls)
        for par, value in zip(cls.SPEC, values):
            object.__setattr__(obj, par.name, value)
        return obj


# -- the parameters of the paper's models (eq. 3) ----------------------------------------
EPS = Parameter("eps", "ε", "excitation amplitude ε must be a number from 0 to 10 (a static heel of ε rad; "
                 "vessels and the paper: 0.001–0.1)", 0.0, True, 10.0, help="excitation amplitude ε ≥ 0")
MU = Parameter("mu", "μ", "mass ratio μ = m/M must be a number from 0 to 1 (0 is the bare pendulum; an absorber "
                          "is lighter than the body it stabilises)", 0.0, True, 1.0, help="mass ratio μ = m/M ≥ 0")
ALPHA = Parameter("alpha", "α", "absorber offset α = l0/l must be a number from −10⁶ to 10⁶ (the absorber within "
                                "a million GM of the centre of gravity)", -1e6, True, 1e6,
                  help="absorber offset α = l0/l (below the centre of gravity > 0)")
KAPPA0 = Parameter("kappa0", "κ0", "pendulum damping κ0 must be a number from 0 to 10 (κ0 = 2ζ0: up to five times "
                                   "critical)", 0.0, True, 10.0, help="pendulum (roll) damping κ0 ≥ 0; for a vessel 2ζ")
KAPPA = Parameter("kappa", "κ", "absorber damping κ must be a number from 0 to 100", 0.0, True, 100.0,
                  help="absorber damping κ ≥ 0")
Q = Parameter("Q", "Q", "absorber frequency ratio Q must be a number above 0 and at most 100", 0.0, False, 100.0,
              help="absorber frequency ratio Q > 0")

#: the six inputs of eq. (3), in order
PAPER_PARAMETERS = (EPS, MU, ALPHA, KAPPA0, KAPPA, Q)


def derived_groups(mu, alpha):
    """(1 + μ(1+α)², μ̄, q²) of eq. (3), by plain arithmetic.

    Works for floats, numpy arrays and CasADi expressions alike, so that the
    optimiser's symbolic model and the numeric code share one formula.
    """
    inertia = 1.0 + mu * (1.0 + alpha) ** 2
    return inertia, mu / inertia, inertia / (1.0 + mu * (1.0 + alpha))


class CouplingGroups:
    """The coupling functions of the pendulum–absorber equations, from three groups.

    The equations of Systems I and II are written with three groups: the absorber's mass
    coupling ``mu_bar``, the gravity ratio ``q2`` and the inertial arm ``arm``. For the
    paper's models (eq. 3) they are μ̄, q² and 1 + α.
    """

    __slots__ = ()

    def f(self, eta):
        """System I coupling f(η) = q² − arm·η² (eq. 6; arm = 1 + α). Vectorised over ``eta``."""
        import numpy as np

        eta = np.asarray(eta, dtype=float)
        return self.q2 - self.arm * eta**2

    def h_minus(self, eta):
        """System II coupling h₋(η) = q² − 2·arm·η² (eq. 17). Vectorised over ``eta``."""
        import numpy as np

        eta = np.asarray(eta, dtype=float)
        return self.q2 - 2.0 * self.arm * eta**2

    def h_plus(self, eta):
        """System II coupling h₊(η) = q² + 2·arm·η² (eq. 17). Vectorised over ``eta``."""
        import numpy as np

        eta = np.asarray(eta, dtype=float)
        return self.q2 + 2.0 * self.arm * eta**2


@dataclass(frozen=True, slots=True)
class Params(CouplingGroups, ParameterSet):
    """Dimensionless parameters of eq. (3) (System I, the TMD) and eq. (14) (System II).

    Parameters
    ----------
    eps : float
        Excitation amplitude ε = P / (M l ω0² [1 + μ(1+α)²]) ≥ 0 (eq. 3).
    mu : float
        Mass ratio μ = m / M ≥ 0. ``mu = 0`` is the bare pendulum.
    alpha : float
        Absorber offset α = l0 / l; positive when the absorber sits below the
        pendulum's centre of gravity. Must satisfy 1 + μ(1+α) > 0 (positive
        restoring moment of the locked system).
    kappa0 : float
        Pendulum damping κ0 = b0 / (ω0 M l² [1 + μ(1+α)²]) ≥ 0; for a vessel κ0 = 2ζ.
    kappa : float
        Absorber damping κ = b / (ω0 m) ≥ 0.
    Q : float
        Absorber frequency ratio Q = sqrt(k/m) / ω0 > 0.

    Raises
    ------
    ParameterError
        A ``ValueError`` naming the parameter, its value and the valid range.
    """

    eps: float
    mu: float
    alpha: float
    kappa0: float
    kappa: float
    Q: float

    SPEC: ClassVar[tuple[Parameter, ...]] = PAPER_PARAMETERS

    def _validate(self) -> None:
        if 1.0 + self.mu * (1.0 + self.alpha) <= 0.0:
            raise ParameterError(
                "alpha",
                self.alpha,
                f"1 + μ(1+α) must be > 0 (here μ = {self.mu!r}); otherwise the pendulum "
                "with the absorber locked has no positive restoring moment (l_c ≤ 0)",
            )

    # -- derived values (eq. 3, 6, 17) -------------------------------------------------
    @property
    def inertia_factor(self):
        """1 + μ(1+α)²: the locked system's inertia about the pivot over M l² (eq. 3)."""
        return derived_groups(self.mu, self.alpha)[0]

    @property
    def mu_bar(self):
        """μ̄ = μ / [1 + μ(1+α)²] (eq. 3)."""
        return derived_groups(self.mu, self.alpha)[1]

    @property
    def q2(self):
        """q² = g/(l ω0²) = l_c/l = [1 + μ(1+α)²] / [1 + μ(1+α)] (eq. 3)."""
        return derived_groups(self.mu, self.alpha)[2]

    @property
    def arm(self):
        """The inertial arm 1 + α: the absorber's distance from the pivot over l (eq. 3)."""
        return 1.0 + self.alpha

    def derived(self) -> dict[str, float]:
        """The η-independent derived values μ̄ and q² as a plain dict."""
        return {"mu_bar": self.mu_bar, "q2": self.q2}


# -- the ship-consistent models (docs/theory.md §6) -----------------------------------------
INERTIA_RATIO = Parameter("inertia_ratio", "j", "inertia ratio j = I/(M GM²) must be a number above 0 and at most "
                          "10000 (ships: about 20–60)", 0.0, False, 1e4,
                          help="inertia ratio j = I/(M GM²) = (k_xx/GM)² (--model ship)", option="--inertia-ratio")

#: the seven inputs of the ship-consistent equations, in order
SHIP_PARAMETERS = (*PAPER_PARAMETERS, INERTIA_RATIO)


@dataclass(frozen=True, slots=True)
class ShipParams(CouplingGroups, ParameterSet):
    """Dimensionless parameters of the ship-consistent models (a hull rolling about G).

    Derived from T = ½Iφ̇² + ½m(u̇² + u²φ̇² + 2du̇φ̇), V = MgGM(1 − cos φ) + mgu sin φ + ½ku²
    (``tests/validation/test_ship_derivation.py``); time scaled by ω0² = MgGM/I.

    Parameters
    ----------
    eps : float
        Excitation ε = M_w H/(I ω0²) = M_w H/(M g GM) ≥ 0.
    mu : float
        Effective mass ratio μ = m/M ≥ 0 (M includes the absorber, locked).
    alpha : float
        Track offset α = d/GM, positive below G.
    kappa0 : float
        Roll damping κ0 = 2ζ0 ≥ 0.
    kappa : float
        Absorber damping κ = c/(m ω0) ≥ 0.
    Q : float
        Absorber frequency ratio Q = ω_a/ω0 > 0.
    inertia_ratio : float
        j = I/(M GM²) = (k_xx/GM)² > 0; the hull's own inertia must be positive, μα² < j
        (I includes the absorber as a locked weight, m d²).

    Notes
    -----
    The equations have the structure of the paper's eq. (3) with the coupling groups
    μ̄ = μ/j, q² = j and arm = α (:class:`CouplingGroups`).
    """

    eps: float
    mu: float
    alpha: float
    kappa0: float
    kappa: float
    Q: float
    inertia_ratio: float

    SPEC: ClassVar[tuple[Parameter, ...]] = SHIP_PARAMETERS

    def _validate(self) -> None:
        if self.mu * self.alpha**2 >= self.inertia_ratio:
            raise ParameterError(
                "alpha", self.alpha,
                f"μα² must be < j (here μ = {self.mu!r}, j = {self.inertia_ratio!r}): the roll inertia I includes "
                "the absorber as a locked weight m d², so the hull's own inertia I − m d² must be positive")

    @property
    def mu_bar(self):
        """μ̄ = μ/j: the absorber's inertial coupling m GM²/I."""
        return self.mu / self.inertia_ratio

    @property
    def q2(self):
        """q² = j = g/(GM ω0²): the gravity drive along the track."""
        return self.inertia_ratio

    @property
    def arm(self):
        """The inertial arm α = d/GM (the track's distance below the roll axis at G)."""
        return self.alpha

    @property
    def gm_loss(self):
        """The free-surface loss of GM, ΔGM/GM = μ j/Q² (static stiffness with the absorber free)."""
        return self.mu * self.inertia_ratio / (self.Q * self.Q)

    def derived(self) -> dict[str, float]:
        """μ̄, q² and the GM loss μj/Q² as a plain dict."""
        return {"mu_bar": self.mu_bar, "q2": self.q2, "gm_loss": self.gm_loss}


#: the parameter sets of the built-in models (the command line's options come from these)
BUILTIN_SETS = (Params, ShipParams)
