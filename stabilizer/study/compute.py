"""Compute one study case: tune, express in physical terms, and judge in the sea states.

Runs in worker processes (ProcessPoolExecutor or dask); everything here is picklable and
free of I/O. Each case gives one result record per sea state (or one without), flat and
JSON-ready: the rows of the study's tidy table, in :data:`COLUMNS` order.
"""

from __future__ import annotations

import math
import time

from .cases import Case

__all__ = ["run_case", "run_batch", "COLUMNS"]

#: the tidy table's columns, in order (units in the names)
COLUMNS = (
    "case", "row", "vessel", "system", "mass_ratio", "objective", "band_low", "band_high",
    "spectrum", "Hs_m", "Tp_s", "gamma",
    "status", "message",
    "Q", "kappa", "alpha", "T_a_s", "damping_kNs_per_m", "zeta_a", "KG_B_m",
    "roll_deg", "bare_roll_deg", "reduction_pct", "reduction_reference_pct", "stroke_m", "worst_period_s",
    "objective_value", "iterations",
    "sigma_bare_deg", "sigma_tuned_deg", "sigma_reduction_pct", "criterion_deg", "pass_bare", "pass_tuned",
)


def _blank(case: Case, sea) -> dict:
    v = case.vessel
    rec = dict.fromkeys(COLUMNS)
    rec.update(case=case.index, row=case.row, vessel=v.name, system=v.system, mass_ratio=case.mass_ratio,
               objective=case.objective, band_low=case.band[0], band_high=case.band[1])
    if sea is not None:
        rec.update(spectrum=sea[0], Hs_m=sea[1], Tp_s=sea[2], gamma=sea[3] if sea[0] == "jonswap" else None)
    return rec


def run_case(case: Case) -> list[dict]:
    """The result records of one case (never raises for a bad case: the record says why)."""
    from ..irregular import linear_variance, vessel_excitation
    from ..seastate import criterion_value
    from ..seaway import Seaway, roll_statistics
    from ..tuning.design import physical_design, tune_vessel
    from ..vessel import map_vessel

    seas = list(case.sea_states) or [None]
    records = [_blank(case, sea) for sea in seas]

    def all_records(**values):
        for rec in records:
            rec.update(values)
        return records

    v = case.vessel
    if case.objective == "rms" and not case.sea_states:
        return all_records(status="skipped", message="the rms objective needs a sea state: give the row Hs and "
                                                       "Tp columns or the study --sea-state")
    if case.objective in ("rms", "h2") and v.system == "II":
        return all_records(status="skipped", message=f"the {case.objective} objective needs a linear model; "
                                                       "System II has none")
    try:
        mapping = map_vessel(v)
        excitations = None
        seaways = [None if sea is None else Seaway(sea[0], sea[1], sea[2], sea[3]) for sea in seas]
        if case.objective == "rms":
            excitations = [vessel_excitation(mapping, seaways[0])]
        result = tune_vessel(mapping, objective=case.objective, band=case.band, vary=case.vary,
                             excitations=excitations)
        design = physical_design(mapping, result.params, case.band)
    except (ValueError, RuntimeError, ArithmeticError) as exc:
        return all_records(status="failed", message=f"{type(exc).__name__}: {exc}")
    p = result.params
    all_records(status=result.status, message=result.message if result.status != "optimal" else "",
                Q=p.Q, kappa=p.kappa, alpha=p.alpha, T_a_s=design.T_a, damping_kNs_per_m=design.damping,
                zeta_a=design.zeta_a, KG_B_m=design.KG_B, roll_deg=design.roll_deg,
                bare_roll_deg=design.bare_roll_deg, reduction_pct=design.reduction_bare,
                reduction_reference_pct=design.reduction_reference, stroke_m=design.stroke,
                worst_period_s=design.worst_period, objective_value=float(result.value),
                iterations=int(result.iterations))
    if v.system == "II":
        for rec, sea in zip(records, seas):
            if sea is not None:
                rec["message"] = (rec["message"] + "; " if rec["message"] else "") + \
                    "no sea-state statistics: System II has no linear statistics (use stabilizer seaway)"
        return records
    _, limit = criterion_value(case.criterion)
    for rec, seaway in zip(records, seaways):
        if seaway is None:
            continue
        try:
            ex = vessel_excitation(mapping, seaway)
            stats = {}
            for label, params in (("bare", p.replace(mu=0.0)), ("tuned", p)):
                sigma = math.sqrt(linear_variance(v.system, params, ex))
                stats[label] = roll_statistics(sigma, criterion_deg=limit)
        except (ValueError, RuntimeError, ArithmeticError) as exc:
            rec["message"] = (rec["message"] + "; " if rec["message"] else "") + f"sea-state statistics: {exc}"
            continue
        bare, tuned = stats["bare"].sigma_roll_deg, stats["tuned"].sigma_roll_deg
        rec.update(sigma_bare_deg=bare, sigma_tuned_deg=tuned, sigma_reduction_pct=100.0 * (1.0 - tuned / bare),
                   criterion_deg=limit, pass_bare=bool(stats["bare"].passed), pass_tuned=bool(stats["tuned"].passed))
    return records


def run_batch(cases: list[Case]) -> list[tuple[str, list[dict], float]]:
    """(key, records, seconds) of each case of a batch, in order: the unit of parallel work."""
    out = []
    for case in cases:
        start = time.perf_counter()
        records = run_case(case)
        out.append((case.key, records, time.perf_counter() - start))
    return out
