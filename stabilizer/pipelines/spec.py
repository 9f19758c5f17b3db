"""What a design is asked for: one frozen :class:`DesignSpec` in, immutable results out.

The command line builds a spec from its options, and so does a Python user; the pipelines
(:func:`~stabilizer.pipelines.design.design_vessel`, :func:`~stabilizer.pipelines.design.tune_vessel`,
:func:`~stabilizer.pipelines.design.design_rows`, :func:`~stabilizer.pipelines.design.design_robust`,
:func:`~stabilizer.pipelines.report.build_design`) take it instead of loose keyword arguments. A spec is
checked when it is made, with errors that name its fields (``DesignSpec.stroke_max_m``), never a
command-line option: the pipelines parse no options.

* :class:`Goal` — the objective as an object that carries its own frequencies: a band (η1, η2), or for
  the harmonic objective the one frequency η* (``Goal.at(η*)``, the band (η*, η*)).
* :class:`DesignSpec` — the goal; the variables to tune; the ranges that narrow the design bounds; the
  limits (stroke, GM loss, a roll target for a varied mass); the sea state of a spectral objective;
  the multi-start count.

Standard library only (the objectives are looked up by name when a spec is made).
"""

from __future__ import annotations

import dataclasses
import math
import numbers
from dataclasses import dataclass, field

from ..errors import SpecError

__all__ = ["Goal", "DesignSpec", "SpecError"]

#: the most multi-starts a spec accepts
MAX_STARTS = 1000


def _number(owner: str, name: str, value, *, positive: bool = True, upper: float = math.inf):
    if isinstance(value, bool) or not isinstance(value, numbers.Real) or not math.isfinite(value):
        raise SpecError(f"invalid value {value!r}: expected a finite number", field=name, owner=owner)
    value = float(value)
    if (positive and not value > 0) or value > upper:
        valid = f"> 0{'' if upper == math.inf else f' and ≤ {upper:g}'}"
        raise SpecError(f"invalid value {value!r}: expected a number {valid}", field=name, owner=owner)
    return value


def _range(owner: str, name: str, value):
    if value is None:
        return None
    if isinstance(value, str) or not hasattr(value, "__len__") or len(value) != 2:
        raise SpecError(f"invalid value {value!r}: expected (lower, upper)", field=name, owner=owner)
    lo, hi = (_number(owner, name, v, positive=False) for v in value)
    if not lo <= hi:
        raise SpecError(f"invalid value {value!r}: expected lower ≤ upper", field=name, owner=owner)
    return lo, hi


@dataclass(frozen=True)
class Goal:
    """What the tuning minimises and over which frequencies (η = ω/ω0).

    Attributes
    ----------
    objective : str
        ``minimax``, ``mean``, ``harmonic``, ``h2`` or ``rms``
        (:mod:`~stabilizer.analysis.tuning.objectives`).
    band : (float, float)
        The band η1 < η2; for the harmonic objective (η*, η*), the one frequency.
    """

    objective: str = "minimax"
    band: tuple = (0.8, 1.2)

    def __post_init__(self):
        from ..analysis.tuning.objectives import OBJECTIVES

        if not isinstance(self.objective, str) or self.objective not in OBJECTIVES:
            raise SpecError(f"invalid value {self.objective!r}: valid are {', '.join(OBJECTIVES)}", field="objective",
                            owner="Goal")
        band = _range("Goal", "band", self.band)
        if band is None or not band[0] > 0:
            raise SpecError(f"invalid value {self.band!r}: expected (η1, η2) with 0 < η1", field="band", owner="Goal")
        if self.objective == "harmonic" and band[0] != band[1]:
            raise SpecError(f"invalid value {self.band!r}: the harmonic objective takes one frequency, "
                            f"Goal.at(η*) or band (η*, η*)", field="band", owner="Goal")
        if self.objective != "harmonic" and not band[0] < band[1]:
            raise SpecError(f"invalid value {self.band!r}: the {self.objective} objective needs η1 < η2", field="band",
                            owner="Goal")
        object.__setattr__(self, "band", band)

    @classmethod
    def at(cls, eta: float) -> "Goal":
        """The harmonic objective at the one frequency η*."""
        return cls("harmonic", (eta, eta))

    @property
    def eta_star(self) -> float | None:
        """The harmonic objective's frequency η* (None for the others)."""
        return self.band[0] if self.objective == "harmonic" else None

    @property
    def spectral(self) -> bool:
        """Whether the objective is a sea-state statistic (it needs a sea state)."""
        from ..analysis.tuning.objectives import get_objective

        return get_objective(self.objective).spectral


@dataclass(frozen=True)
class DesignSpec:
    """One design's question (see the module docstring).

    Attributes
    ----------
    goal : Goal
        The objective and its frequencies (default minimax over η 0.8–1.2).
    vary : tuple of str, optional
        The variables to tune (None: the row's default, Q and κ, or a tank's fill and κ).
    Q_range, kappa_range, alpha_range : (float, float), optional
        Narrow the design bounds (the hull and the row's bound columns always apply).
    stroke_max_m : float, optional
        Stroke limit [m] instead of the row's ``stroke_max``.
    gm_loss_max : float, optional
        The accepted free-surface GM loss ΔGM/GM (default the row's ``gm_loss_max``).
    roll_max_deg : float, optional
        With the mass varied: the least mass whose peak roll meets this [deg].
    sea : Seaway, ScatterDiagram or Excitation, optional
        The sea state(s) of a spectral objective (None: each row's own).
    starts : int
        The tuner's multi-start count (1–1000).
    """

    goal: Goal = field(default_factory=Goal)
    vary: tuple | None = None
    Q_range: tuple | None = None
    kappa_range: tuple | None = None
    alpha_range: tuple | None = None
    stroke_max_m: float | None = None
    gm_loss_max: float | None = None
    roll_max_deg: float | None = None
    sea: object = None
    starts: int = 4

    def __post_init__(self):
        if not isinstance(self.goal, Goal):
            raise SpecError(f"invalid value {self.goal!r}: expected a Goal, e.g. Goal('minimax', (0.8, 1.2))",
                            field="goal")
        vary = self.vary
        if vary is not None:
            if isinstance(vary, str) or not all(isinstance(v, str) for v in vary) or not vary:
                raise SpecError(f"invalid value {vary!r}: expected a tuple of variable names, e.g. ('Q', 'kappa')",
                                field="vary")
            object.__setattr__(self, "vary", tuple(dict.fromkeys(vary)))
        for name in ("Q_range", "kappa_range", "alpha_range"):
            object.__setattr__(self, name, _range("DesignSpec", name, getattr(self, name)))
        for name, upper in (("stroke_max_m", math.inf), ("gm_loss_max", 1.0), ("roll_max_deg", 90.0)):
            value = getattr(self, name)
            if value is not None:
                object.__setattr__(self, name, _number("DesignSpec", name, value, upper=upper))
        if self.gm_loss_max == 1.0:  # all of GM: the ship with the tank free would have none left
            raise SpecError("invalid value 1.0: expected a fraction of GM between 0 and 1 (exclusive), e.g. 0.15 for "
                            "15 %", field="gm_loss_max")
        if isinstance(self.starts, bool) or not isinstance(self.starts, numbers.Integral) or \
                not 1 <= self.starts <= MAX_STARTS:
            raise SpecError(f"invalid value {self.starts!r}: expected a whole number from 1 to {MAX_STARTS}",
                            field="starts")
        object.__setattr__(self, "starts", int(self.starts))

    def replace(self, **changes) -> "DesignSpec":
        """A new spec with ``changes`` (checked again)."""
        return dataclasses.replace(self, **changes)

    @property
    def objective(self) -> str:
        return self.goal.objective

    @property
    def band(self) -> tuple:
        return self.goal.band

    @property
    def eta_star(self) -> float | None:
        return self.goal.eta_star
