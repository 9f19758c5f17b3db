"""The cases of a fleet study: every vessel row × mass ratio × objective × sea state.

A case is a frozen, picklable description of one tuning job. Its ``key`` is a hash of
everything that determines the result (the row's data in SI, the variant, the settings,
the tool version), so a rerun recognises finished cases and never reuses a stale one.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
from dataclasses import dataclass

from ...vessel.data import VesselRow

__all__ = ["Case", "StudySettings", "plan_cases", "OBJECTIVES"]

OBJECTIVES = ("minimax", "mean", "h2", "rms")


@dataclass(frozen=True)
class StudySettings:
    """What every case of a study shares.

    Attributes
    ----------
    objectives : tuple of str
        Tuning objectives (each is a variant): minimax, mean, h2, rms.
    mass_ratios : tuple of float, or None
        μ variants (absorber mass = μ × displacement); None keeps each row's own absorber mass.
    sea_states : tuple of (spectrum, Hs, Tp, γ)
        Sea states applied to every row, besides a row's own (its Hs/Tp columns).
    band : (float, float)
        Frequency band of the minimax and mean objectives.
    vary : tuple of str
        The tuned variables.
    criterion : str
        RMS roll criterion for the sea-state statistics.
    model : str or None
        The dynamics family ("ship" or "paper"); None: each system's ship model where it has one.
    gm_loss_max : float or None
        The accepted free-surface GM loss of every row (a row's gm_loss_max column also applies).
    """

    objectives: tuple = ("minimax",)
    mass_ratios: tuple | None = None
    sea_states: tuple = ()
    band: tuple = (0.8, 1.2)
    vary: tuple = ("Q", "kappa")
    criterion: str = "merchant ship"
    model: str | None = None
    gm_loss_max: float | None = None

    def __post_init__(self) -> None:
        """Variants that repeat are merged, the same way for every kind (objectives, mass ratios, sea states),
        keeping the first order: a repeated variant would plan the same case twice."""
        for name in ("objectives", "mass_ratios", "sea_states"):
            value = getattr(self, name)
            if value is not None:
                items = [tuple(v) if isinstance(v, list) else v for v in value]
                object.__setattr__(self, name, tuple(dict.fromkeys(items)))

    def check(self) -> "StudySettings":
        """These settings, or :class:`~stabilizer.errors.SpecError` naming the setting a study cannot use."""
        from ...errors import SpecError, setting
        from ...waves.statistics import criterion_value

        def bad(name, reason):
            return SpecError(reason, field=name, owner="StudySettings")

        try:
            criterion_value(self.criterion)
        except ValueError as exc:
            raise bad("criterion", str(exc)) from None
        if self.band[0] == self.band[1]:
            raise bad("band", f"invalid value '{self.band[0]:g}': a study needs a band A:B with A < B")
        if self.gm_loss_max is not None and not 0.0 < self.gm_loss_max < 1.0:
            raise bad("gm_loss_max", f"invalid value {self.gm_loss_max:g}: the accepted GM loss is a fraction of GM "
                                     "between 0 and 1 (e.g. 0.15)")
        if "mu" in self.vary and self.gm_loss_max is None:
            raise bad("vary", f"a study that varies the mass needs {setting('gm_loss_max')} (more mass always rolls "
                              "less)")
        if self.mass_ratios and not all(1e-6 <= m < 1.0 for m in self.mass_ratios):
            raise bad("mass_ratios", f"invalid value {','.join(f'{m:g}' for m in self.mass_ratios)}: each μ must be "
                                     "from 1e-6 (below that an absorber has no effect) to below 1")
        return self

    def to_dict(self) -> dict:
        return {"objectives": list(self.objectives),
                "mass_ratios": None if self.mass_ratios is None else list(self.mass_ratios),
                "sea_states": [list(s) for s in self.sea_states], "band": list(self.band), "vary": list(self.vary),
                "criterion": self.criterion, "model": self.model, "gm_loss_max": self.gm_loss_max}


@dataclass(frozen=True)
class Case:
    """One tuning job of a study.

    Attributes
    ----------
    index : int
        Position in the results table (the plan's order).
    row : int
        The vessel's row in the input file.
    vessel : VesselRow
        The row, with the absorber mass of the mass-ratio variant.
    mass_ratio : float
        μ of this case.
    objective : str
    sea_states : tuple of (spectrum, Hs, Tp, γ)
        For rms, the one sea state tuned for; for the other objectives, the sea states in
        which the tuned absorber's roll statistics are computed (one result row each).
    band, vary, criterion, model, gm_loss_max :
        As in :class:`StudySettings`.
    key : str
        Hash of everything that determines the result.
    """

    index: int
    row: int
    vessel: VesselRow
    mass_ratio: float
    objective: str
    sea_states: tuple
    band: tuple
    vary: tuple
    criterion: str
    model: str | None = None
    gm_loss_max: float | None = None
    key: str = ""


def _key(case: Case, version: str) -> str:
    data = {"version": version, "vessel": dataclasses.asdict(case.vessel), "mass_ratio": case.mass_ratio,
            "objective": case.objective, "sea_states": [list(x) for x in case.sea_states], "band": list(case.band),
            "vary": list(case.vary), "criterion": case.criterion, "model": case.model,
            "gm_loss_max": case.gm_loss_max}
    text = json.dumps(data, sort_keys=True, default=repr)
    return hashlib.sha256(text.encode()).hexdigest()[:24]


def plan_cases(vessels, rows, settings: StudySettings, version: str) -> list[Case]:
    """Every case, in table order: rows, then mass ratios, then objectives (rms: one case per
    sea state).

    A row's sea states are its own (its Hs/Tp columns) first, then the study's. An rms case
    of a row without any sea state is still planned: its result says why it was skipped.
    """
    cases = []
    for vessel, row in zip(vessels, rows):
        hull = vessel.vessel
        ratios = settings.mass_ratios or (hull.absorber_mass / hull.displacement,)
        if vessel.tank is not None:  # a tank's effective mass follows its geometry and fill: its own only
            ratios = (hull.absorber_mass / hull.displacement,)
        own = vessel.sea_state
        seas = tuple(dict.fromkeys(tuple(x) for x in ([own.as_tuple()] if own is not None else [])
                                   + list(settings.sea_states)))  # a row's own sea state given again: once
        for mu in ratios:
            v = vessel if settings.mass_ratios is None or vessel.tank is not None else \
                vessel.replace(absorber_mass=mu * hull.displacement)
            for objective in settings.objectives:
                groups = [seas] if objective != "rms" else ([(x,) for x in seas] or [()])
                for group in groups:
                    case = Case(len(cases), row, v, float(mu), objective, group, tuple(settings.band),
                                tuple(settings.vary), settings.criterion, settings.model, settings.gm_loss_max)
                    cases.append(dataclasses.replace(case, key=_key(case, version)))
    return cases
