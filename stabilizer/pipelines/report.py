"""The design-report pipeline: vessel file → mapping → tuning → checks → a finished report object.

:func:`build_design` does all the computing (each row through
:func:`~stabilizer.pipelines.design.design_vessel`); the renderer
(:mod:`stabilizer.output.report.render`) only reads the :class:`DesignReport` it returns. Every
number the HTML or PDF shows is in :meth:`DesignReport.to_dict` (the report's JSON).
"""

from __future__ import annotations

import datetime as _dt
import hashlib
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .. import __version__
from ..analysis.response import FrequencyResponse, frequency_response
from ..io import load_vessels
from ..io.columns import FIELDS
from ..vessel.mapping import VesselMapping, map_vessel
from .design import design_robust, design_vessel, reference_params

__all__ = ["build_design", "DesignReport", "RowDesign", "DETUNE_CURVES"]

#: the detuned curves drawn beside the tuned one
DETUNE_CURVES = (0.95, 1.05)

#: (Q, κ) map around the optimum: factors on Q (linear) and κ (logarithmic), points each way
MAP_Q = (0.9, 1.1)
MAP_KAPPA = (0.5, 2.0)
MAP_POINTS = 41


@dataclass
class RowDesign:
    """One vessel row: its mapping, tuning and every check of the design."""

    mapping: VesselMapping
    result: object | None = None  # TuningResult
    error: str | None = None
    physical: dict | None = None
    detuning: list = field(default_factory=list)
    curves: dict = field(default_factory=dict)  # name -> FrequencyResponse
    qk_map: dict | None = None
    nonlinear: object | None = None  # PeriodicResult of the full equations at the design
    nonlinear_note: str = ""
    seastate: object | None = None  # Assessment in the irregular sea state, when one is given
    plot_eta: np.ndarray | None = None

    @property
    def name(self) -> str:
        return self.mapping.vessel.name

    @property
    def ok(self) -> bool:
        return self.result is not None and self.result.status == "optimal"

    @property
    def failure(self) -> str | None:
        """A one-line description of what went wrong, or None."""
        if self.error:
            return self.error
        if self.result is not None and self.result.status != "optimal":
            return f"{self.result.status}: {self.result.message}"
        return None


@dataclass
class DesignReport:
    """A finished design report: inputs, provenance and every computed result."""

    source: Path
    sha256: str
    command: str
    created: str
    version: str
    objective: str
    band: tuple
    vary: tuple
    rows: list
    robust: object | None = None  # TuningResult
    robust_rows: list = field(default_factory=list)  # per-row physical designs of the robust absorber
    robust_error: str | None = None
    seaway: object | None = None  # the irregular sea state of the report, if any
    invalid: list = field(default_factory=list)  # rows left out by skip_invalid: Rejected.to_dict()
    sheet: str | None = None

    @property
    def title(self) -> str:
        names = ", ".join(r.name for r in self.rows)
        return f"Absorber design: {names}"

    @property
    def failures(self) -> list[str]:
        out = [f"{r.name}: {r.failure}" for r in self.rows if r.failure]
        if self.robust_error:
            out.append(f"robust design: {self.robust_error}")
        elif self.robust is not None and self.robust.status != "optimal":
            out.append(f"robust design: {self.robust.status}: {self.robust.message}")
        return out

    def summary(self, files) -> dict:
        """The ``stabilizer design --json`` summary: files, failures, invalid rows, per-row roll."""
        return {"files": files, "failures": self.failures, "invalid": self.invalid,
                "vessels": [{"name": r.name, "status": r.result.status if r.result else "failed",
                             "roll_deg": r.physical["roll_deg"] if r.physical else None,
                             "reduction_bare": r.physical["reduction_bare"] if r.physical else None}
                            for r in self.rows]}

    def to_dict(self) -> dict:
        """Every number in the report (the JSON file)."""
        rows = []
        for r in self.rows:
            fields = r.mapping.row.fields()
            table = r.mapping.row.moment_table
            row = {
                "name": r.name,
                "vessel": {k: fields[k] for k in FIELDS},
                "moment_curve": None if table is None else {
                    "omega_rad_s": list(table.omega), "moment_N_m_per_m": list(table.moment)},
                "vessel_units": VESSEL_SI_UNITS,
                "mapping": r.mapping.to_dict(),
                "tuning": r.result.to_dict() if r.result is not None else None,
                "failure": r.failure,
                "physical": r.physical,
                "detuning": r.detuning,
                "curves": {name: _curve_dict(resp) for name, resp in r.curves.items()},
                "qk_map": r.qk_map,
                "nonlinear": r.nonlinear.to_dict() if r.nonlinear is not None else None,
                "nonlinear_note": r.nonlinear_note,
                "seastate": r.seastate.to_dict() if r.seastate is not None else None,
            }
            rows.append(row)
        return {
            "title": self.title, "source": str(self.source), "sha256": self.sha256, "command": self.command,
            "created": self.created, "version": self.version, "objective": self.objective,
            "band": list(self.band), "vary": list(self.vary), "rows": rows,
            "robust": None if self.robust is None else {
                **self.robust.to_dict(), "rows": self.robust_rows},
            "robust_error": self.robust_error, "failures": self.failures, "sheet": self.sheet,
            "invalid": self.invalid,
            "seaway": None if self.seaway is None else {"spectrum": self.seaway.spectrum, "hs": self.seaway.hs,
                                                        "tp": self.seaway.tp, "gamma": self.seaway.gamma},
        }


#: the unit in which the report shows each vessel field (SI values are converted)
VESSEL_UNITS = {"displacement": "t", "KG": "m", "KM": "m", "roll_inertia": "t·m²", "roll_period": "s",
                "wave_moment": "kN·m", "wave_height": "m", "absorber_mass": "t", "absorber_KG": "m",
                "roll_damping_ratio": "-", "absorber_damping_ratio": "-", "absorber_period": "s",
                "depth": "m", "stroke_max": "m"}
#: the units of the JSON's vessel values (SI, as the package computes)
VESSEL_SI_UNITS = {**VESSEL_UNITS, "displacement": "kg", "roll_inertia": "kg·m²", "wave_moment": "N·m",
                   "absorber_mass": "kg"}
#: SI → report unit factors
VESSEL_FACTORS = {"displacement": 1e-3, "roll_inertia": 1e-3, "wave_moment": 1e-3, "absorber_mass": 1e-3}


def _curve_dict(resp: FrequencyResponse) -> dict:
    return {"eta": resp.eta.tolist(), "R": _nan_to_none(resp.R), "r": _nan_to_none(resp.r),
            "w0": _nan_to_none(resp.w0), "stable": resp.stable.tolist()}


def _nan_to_none(a):
    return [[None if not np.isfinite(x) else float(x) for x in row] for row in np.asarray(a)]


def _sha256(path: Path) -> str:
    h = hashlib.sha256()
    h.update(path.read_bytes())
    return h.hexdigest()


def _qk_map(model, params, band):
    """Peak R over the band (601-point grid) on a (Q, κ) map around the design."""
    Qs = params.Q * np.linspace(*MAP_Q, MAP_POINTS)
    ks = params.kappa * np.exp(np.linspace(np.log(MAP_KAPPA[0]), np.log(MAP_KAPPA[1]), MAP_POINTS))
    eta = np.linspace(band[0], band[1], 601)
    peak = np.empty((MAP_POINTS, MAP_POINTS))
    for i, Q in enumerate(Qs):
        for j, k in enumerate(ks):
            peak[j, i] = float(np.nanmax(model.harmonic_balance(params.replace(Q=Q, kappa=k), eta).R))
    return {"Q": Qs.tolist(), "kappa": ks.tolist(), "peak_R": peak.tolist(), "grid_points": 601}


def _plot_band(band):
    a, b = band
    width = b - a
    return np.linspace(max(0.05, a - 0.5 * width), b + 0.5 * width, 601)


def _row(mapping: VesselMapping, objective, band, vary, nonlinear, say) -> RowDesign:
    row = RowDesign(mapping=mapping)
    model = mapping.model
    eta_star = band[0] if objective == "harmonic" else None
    say(f"tuning {row.name!r}")
    try:
        design = design_vessel(mapping, objective=objective, band=band, vary=vary, eta_star=eta_star)
    except (ValueError, RuntimeError) as exc:
        row.error = f"tuning failed: {exc}"
        return row
    row.result = design.result
    params = row.result.params
    row.physical = design.physical.to_dict()
    row.detuning = design.detuning
    row.plot_eta = _plot_band(band) if band[0] < band[1] else _plot_band((0.8 * band[0], 1.2 * band[0]))
    eta = row.plot_eta
    row.curves["bare"] = frequency_response(model, model.bare(params), eta)
    row.curves["tuned"] = frequency_response(model, params, eta)
    for f in DETUNE_CURVES:
        row.curves[f"Q {100 * (f - 1):+.0f} %"] = frequency_response(model, params.replace(Q=params.Q * f), eta)
    ref = reference_params(mapping, kappa=params.kappa)
    row.curves["reference"] = frequency_response(model, ref, eta)
    if band[0] < band[1]:
        say(f"(Q, κ) map for {row.name!r}")
        row.qk_map = _qk_map(model, params, band)
    if nonlinear:
        say(f"exact response of the full equations for {row.name!r}")
        from ..analysis.nonlinear.periodic import periodic_orbits

        try:
            row.nonlinear = periodic_orbits(model, params, eta[::6])
            diff = _nonlinear_difference(row)
            row.nonlinear_note = diff
        except (RuntimeError, ValueError) as exc:
            row.nonlinear_note = f"the full equations could not be continued: {exc}"
    return row


def _nonlinear_difference(row) -> str:
    """A sentence comparing the harmonic balance with the exact response at the design."""
    nl = row.nonlinear
    tuned = row.curves["tuned"]
    stable = nl.stable
    if not stable.any():
        return "no stable periodic response of the full equations over the plotted band"
    hb = np.nanmax(tuned.R, axis=1)
    exact_peak = float(np.max(nl.R[stable]))
    i = int(np.argmax(np.where(stable, nl.R, -np.inf)))
    hb_at = float(np.interp(nl.eta[i], tuned.eta, hb))
    diff = 100.0 * (exact_peak / hb_at - 1.0) if hb_at > 0 else float("nan")
    return (f"full equations: largest stable periodic roll {math.degrees(exact_peak):.3f}° at η = {nl.eta[i]:.3f}, "
            f"harmonic balance there {math.degrees(hb_at):.3f}° ({diff:+.2f} %)")


def build_design(path, *, objective="minimax", band=(0.8, 1.2), vary=("Q", "kappa"), robust=None,
                 nonlinear=True, command="", progress=None, seaway=None, criterion=None, sheet=None,
                 skip_invalid=False) -> DesignReport:
    """Map, tune and check every row of a vessel file; see the module docstring.

    Parameters
    ----------
    path : str or Path
        Vessel CSV file.
    objective, band, vary :
        As for :func:`stabilizer.tuning.tune`.
    robust : bool, optional
        Also tune one absorber for all rows (default: when the file has several rows of one
        system).
    nonlinear : bool
        Overlay the exact periodic response of the full equations (shooting).
    seaway : Seaway, optional
        An irregular sea state for every row: adds roll statistics bare, rms-tuned and
        minimax-tuned. Without it, rows with their own sea state (spectrum, Hs, Tp columns) get
        those statistics in that sea state.
    criterion : str or float, optional
        RMS roll limit for the sea-state table (default merchant ship, 6°).
    command : str
        The command line that asked for the report (its provenance).
    progress : callable, optional
        Called with a message before each step.
    sheet, skip_invalid :
        As for :func:`stabilizer.io.load_vessels`; the rows left out are listed in the report.
    """
    path = Path(path)
    say = progress or (lambda message: None)
    loaded = load_vessels(path, sheet=sheet, skip_invalid=skip_invalid)
    vessels = loaded.vessels
    mappings = [map_vessel(v) for v in vessels]
    rows = [_row(m, objective, tuple(band), tuple(vary), nonlinear, say) for m in mappings]
    report = DesignReport(
        source=path, sha256=_sha256(path), command=command,
        created=_dt.datetime.now(_dt.timezone.utc).strftime("%Y-%m-%d %H:%M UTC"), version=__version__,
        objective=objective, band=tuple(band), vary=tuple(vary), rows=rows, seaway=seaway,
        invalid=loaded.rejected_dicts(), sheet=loaded.sheet,
    )
    seas = [seaway if seaway is not None else m.row.sea_state for m in mappings]
    if any(s is not None for s in seas):
        from .assess import assess

        for row, sea in zip(rows, seas):
            if sea is None:
                continue
            say(f"irregular sea state for {row.name!r}")
            try:
                row.seastate = assess(row.mapping, sea, criterion=criterion, band=band if band[0] < band[1]
                                      else (0.8, 1.2), equivalent=True)
            except (ValueError, RuntimeError) as exc:
                row.error = (row.error + "; " if row.error else "") + f"irregular seas: {exc}"
    models = {m.model for m in mappings}
    if robust is None:
        robust = len(mappings) > 1 and len(models) == 1
    if robust:
        say("robust design over all rows")
        try:
            r = design_robust(mappings, objective=objective, band=band, vary=vary,
                              eta_star=band[0] if objective == "harmonic" else None)
            report.robust = r.result
            report.robust_rows = r.rows
        except (ValueError, RuntimeError) as exc:
            report.robust_error = str(exc)
    return report
