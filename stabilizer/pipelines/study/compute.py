"""Compute one study case (the study-case pipeline): tune, express in physical terms, and judge
in the sea states.

Runs in worker processes (ProcessPoolExecutor or dask); everything here is picklable and
free of I/O. Each case gives one result record per sea state (or one without), flat and
JSON-ready: the rows of the study's tidy table, in :data:`COLUMNS` order.
"""

from __future__ import annotations

import time

from .cases import Case

__all__ = ["run_case", "run_batch", "COLUMNS"]

#: the tidy table's columns, in order (units in the names)
COLUMNS = (
    "case", "row", "vessel", "system", "model", "mass_ratio", "objective", "band_low", "band_high",
    "spectrum", "Hs_m", "Tp_s", "gamma",
    "status", "message",
    "Q", "kappa", "alpha", "mu", "absorber_mass_t", "T_a_s", "damping_kNs_per_m", "zeta_a", "KG_B_m", "tank_fill_m",
    "roll_deg", "bare_roll_deg", "reduction_pct", "reduction_reference_pct", "stroke_m", "worst_period_s", "gm_loss",
    "objective_value", "iterations",
    "sigma_bare_deg", "sigma_tuned_deg", "sigma_reduction_pct", "criterion_deg", "pass_bare", "pass_tuned",
    "loss_coefficient", "orifice_ratio", "roll_deg_as_built", "damping_status",
)


def _describe(exc: BaseException) -> str:
    """A case's failure in words: the message of an input or value error, else with its type."""
    from ...errors import InputError

    return str(exc) if isinstance(exc, (InputError, ValueError)) else f"{type(exc).__name__}: {exc}"


def _blank(case: Case, sea) -> dict:
    v = case.vessel
    rec = dict.fromkeys(COLUMNS)
    rec.update(case=case.index, row=case.row, vessel=v.name, system=v.system, mass_ratio=case.mass_ratio,
               objective=case.objective, band_low=case.band[0], band_high=case.band[1])
    if sea is not None:
        rec.update(spectrum=sea[0], Hs_m=sea[1], Tp_s=sea[2], gamma=sea[3] if sea[0] == "jonswap" else None)
    return rec


def run_case(case: Case) -> list[dict]:
    """The result records of one case (never raises for a bad case: the record says why).

    The case's work shares one :func:`~stabilizer.memo.scope`: the tuner's certificate of its
    optimum is the physical design's, computed once."""
    from ...memo import scope

    with scope():
        return _run_case(case)


def _run_case(case: Case) -> list[dict]:
    from ...analysis.tuning import get_objective
    from ...errors import setting, spelt
    from ...vessel.mapping import map_vessel, vessel_excitation
    from ...waves.spectra import Seaway
    from ...waves.statistics import criterion_value
    from ..assess import linear_statistics
    from ..design import design_vessel
    from ..spec import DesignSpec, Goal

    seas = list(case.sea_states) or [None]
    records = [_blank(case, sea) for sea in seas]

    def all_records(**values):
        for rec in records:
            rec.update(values)
        return records

    objective = get_objective(case.objective)
    if objective.spectral and not case.sea_states:
        return all_records(status="skipped", message=spelt("the rms objective needs a sea state: give the row Hs and "
                                                             f"Tp columns or the study {setting('sea_states')}",
                                                             "StudySettings"))
    try:
        mapping = map_vessel(case.vessel, case.model)
    except Exception as exc:  # noqa: BLE001 - a case's failure is its record
        return all_records(status="failed", message=_describe(exc))
    model = mapping.model
    all_records(model=model.family)
    if objective.linear_only and not model.linear:
        return all_records(status="skipped", message=f"the {case.objective} objective needs a linear model; "
                                                       f"{model.label} has none")
    try:
        seaways = [None if sea is None else Seaway(sea[0], sea[1], sea[2], sea[3]) for sea in seas]
        spec = DesignSpec(goal=Goal(case.objective, case.band), vary=case.vary, gm_loss_max=case.gm_loss_max,
                          sea=seaways[0] if objective.spectral else None)
        design = design_vessel(mapping, spec, detune=False)
    except Exception as exc:  # noqa: BLE001 - a case's failure is its record
        return all_records(status="failed", message=_describe(exc))
    result, physical = design.result, design.physical
    p = result.params
    all_records(status=result.status, message=result.message if result.status != "optimal" else "",
                Q=p.Q, kappa=p.kappa, alpha=p.alpha, mu=p.mu, absorber_mass_t=physical.absorber_mass,
                gm_loss=physical.gm_loss, T_a_s=physical.T_a, damping_kNs_per_m=physical.damping,
                zeta_a=physical.zeta_a, KG_B_m=physical.KG_B, roll_deg=physical.roll_deg,
                bare_roll_deg=physical.bare_roll_deg, reduction_pct=physical.reduction_bare,
                reduction_reference_pct=physical.reduction_reference, stroke_m=physical.stroke,
                worst_period_s=physical.worst_period, objective_value=float(result.value),
                iterations=int(result.iterations), tank_fill_m=None if physical.tank is None else physical.tank["fill"])
    q = design.damping
    if q is not None:  # designed with its quadratic damping: the design as built beside the linear one
        all_records(loss_coefficient=q.loss_coefficient, orifice_ratio=q.orifice_ratio, roll_deg_as_built=q.roll_deg,
                    damping_status=q.status)
        for rec in records:
            rec["message"] = (rec["message"] + "; " if rec["message"] else "") + \
                "quadratic damping: the sea-state statistics hold its linear part (roll_deg_as_built is at the wave height)"
    if not model.linear:
        for rec, sea in zip(records, seas):
            if sea is not None:
                rec["message"] = (rec["message"] + "; " if rec["message"] else "") + \
                    f"no sea-state statistics: {model.label} has no linear statistics (use stabilizer seaway)"
        return records
    _, limit = criterion_value(case.criterion)
    for rec, seaway in zip(records, seaways):
        if seaway is None:
            continue
        try:
            ex = vessel_excitation(mapping, seaway)
            stats = {label: linear_statistics(mapping, params, ex, limit)
                     for label, params in (("bare", model.bare(p)), ("tuned", p))}
        except Exception as exc:  # noqa: BLE001 - a case's failure is its record
            rec["message"] = (rec["message"] + "; " if rec["message"] else "") + f"sea-state statistics: {exc}"
            continue
        bare, tuned = stats["bare"].sigma_roll_deg, stats["tuned"].sigma_roll_deg
        rec.update(sigma_bare_deg=bare, sigma_tuned_deg=tuned, sigma_reduction_pct=100.0 * (1.0 - tuned / bare),
                   criterion_deg=limit, pass_bare=bool(stats["bare"].passed), pass_tuned=bool(stats["tuned"].passed))
    return records


def run_batch(cases: list[Case], spelling: str | None = None) -> list[tuple[str, list[dict], float]]:
    """(key, records, seconds) of each case of a batch, in order: the unit of parallel work. ``spelling``
    is the submitting context's (:func:`stabilizer.errors.current_spelling`), so that a message names the
    settings as it would in that process (a worker process, a dask worker, has none of its own)."""
    from ...errors import spelling as spelt_as

    out = []
    with spelt_as(spelling):
        for case in cases:
            start = time.perf_counter()
            records = run_case(case)
            out.append((case.key, records, time.perf_counter() - start))
    return out
