"""Damping as built in the design pipeline: the duct's loss coefficient, the hull's quadratic damping,
the roll against wave height and the exact check.

A row with quadratic damping (a U-tube's ``tank_loss_coefficient`` or ``tank_orifice_ratio``, the
hull's ``roll_damping_quadratic``, or ``--vary loss``) is first designed as before, with linear
dampings: that certified design is the *linear tank* shown beside. Then the tank is designed with
its quadratic losses at the row's wave height (:func:`~stabilizer.analysis.tuning.quadratic.tune_quadratic`,
the harmonic equivalent linearisation; in a sea state the Gaussian one): the loss coefficient K where
it is varied, the fill where it is free. The result (:class:`DampingDesign`) gives

* K and the orifice that gives it (Idelchik's orifice plus the duct's friction,
  :mod:`stabilizer.vessel.damping`), and the equivalent damping ratio at the design height;
* the roll and the level change at wave heights from 0.5 to 8 m, beside the linear tank re-tuned at
  each, and where the level leaves the tank (there the time domain with end stops gives the roll,
  and the equivalent answer no longer holds);
* an exact check at the design height: the steady state of the full equations with the quadratic
  terms (simulation, finished by shooting), against the equivalent linearisation;
* the number of fixed points of the equivalent linearisation over the band (uniqueness).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..analysis.tuning.quadratic import LOSS_BOUNDS, QuadraticTuning, band_peak, start_loss, tune_quadratic
from ..errors import InputError, Problem, setting
from ..models.quadratic import (HARMONIC, NO_STOP, SHIP_I_QUADRATIC, QuadraticShipParams, amplitudes, damps_quadratically,
                               fixed_points)
from ..vessel.damping import duct_friction, loss_factor, orifice_for_loss
from ..vessel.mapping import VesselMapping
from ..records import fields_dict

#: the API's words for the ship model (the command line's --model ship)
_SHIP_FAMILY = "family='ship'"

__all__ = ["DampingDesign", "damping_wanted", "design_damping", "damping_tuning", "hull_equivalent", "linear_vary", "WAVE_HEIGHTS", "CHECK_TOLERANCE"]

#: the wave heights of the roll against wave height [m]
WAVE_HEIGHTS = (0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0)
#: a relative difference between the equivalent linearisation and the time domain above which a warning is given
CHECK_TOLERANCE = 0.05


def damping_wanted(mapping: VesselMapping, vary) -> bool:
    """Whether the row is designed with quadratic damping (module docstring)."""
    return mapping.row.losses.any or (vary is not None and "loss" in vary)


def linear_vary(mapping: VesselMapping, vary):
    """The variables of the linear design for a row designed with quadratic damping: ``vary`` without
    ``loss`` (κ stands in for it: the linear tank); None stays the row's default."""
    if vary is None or "loss" not in vary:
        return vary
    rest = tuple(v for v in vary if v != "loss")
    return rest if "kappa" in rest else (*rest, "kappa")


def _check_row(mapping: VesselMapping, vary) -> None:
    row = mapping.row
    problems = []
    if not damps_quadratically(mapping.model):
        model = mapping.model
        what = model.label if model.family == "ship" else f"{model.label} of the {model.family} model"
        if row.hull_damping is not None and not row.losses.tank_given:  # β came from the main dimensions
            column, value = "length_pp", None
            why = "the main dimensions give the hull a quadratic roll damping (the simplified Ikeda method), which "
        else:
            column = next((c for c, v in row.losses.to_dict().items() if v is not None), None)
            value = row.losses.to_dict().get(column) if column else None
            why = ""
        problems.append(Problem(f"{why}quadratic damping is modelled for System I on the ship model "
                                f"({setting('family', 'ship', _SHIP_FAMILY)}), not for {what}"
                                + ("; give roll_damping_ratio instead of the main dimensions" if why else ""),
                                column=column, value=value, option=None if column else setting("vary")))
    if vary is not None and "loss" in vary:
        if row.tank is None or row.tank.type != "u_tube":
            problems.append(Problem(f"{setting('vary', 'loss')} tunes a U-tube duct's loss coefficient: the row needs "
                                    "tank = u_tube", option=setting("vary"), value=",".join(vary)))
        elif row.losses.tank_given:
            column = "tank_loss_coefficient" if row.losses.loss_coefficient is not None else "tank_orifice_ratio"
            problems.append(Problem(f"{setting('vary', 'loss')} tunes the loss coefficient, which this row gives: clear "
                                    f"the column or drop loss from {setting('vary')}", column=column,
                                    value=getattr(row.losses, column[5:])))
    if problems:
        raise InputError(problems)


@dataclass(frozen=True)
class DampingDesign:
    """A row's design with quadratic damping (module docstring); ``to_dict`` is its JSON.

    Lengths in m, angles in degrees where named ``_deg``, R in rad.
    """

    loss_coefficient: float | None
    loss_given: bool
    orifice_ratio: float | None
    friction_loss: float | None
    roll_damping_quadratic: float | None
    fill: float | None
    Q: float
    period: float
    kappa: float
    kappa_q: float
    kappa0_q: float
    wave_height: float
    peak_R: float
    peak_eta: float
    roll_deg: float
    peak_r: float
    bare_roll_deg: float
    reduction_bare: float
    linear_roll_deg: float
    equivalent_damping_ratio: float
    hull_equivalent_damping_ratio: float
    stroke: float
    level: float | None
    level_max: float | None
    level_ok: bool
    check: dict
    fixed_points: dict
    roll_vs_wave_height: list
    roll_vs_significant_height: list
    tuning: dict
    status: str
    message: str
    warnings: tuple = ()
    sea: dict = field(default_factory=dict)
    params: QuadraticShipParams | None = None  # the design in the model's terms, at the row's wave height
    hull_damping: dict | None = None  # ζ0 and β from the simplified Ikeda method, where the row gave main dimensions

    @property
    def model(self):
        return SHIP_I_QUADRATIC

    def to_dict(self) -> dict:
        out = fields_dict(self)
        del out["params"]
        out["warnings"] = list(self.warnings)
        out["parameters"] = None if self.params is None else self.params.as_dict()
        return out

    def tank_keys(self) -> dict:
        """What ``physical.tank`` carries of it (the issue's contract)."""
        return {"loss_coefficient": self.loss_coefficient, "orifice_ratio": self.orifice_ratio,
                "equivalent_damping_ratio": self.equivalent_damping_ratio, "roll_vs_wave_height": self.roll_vs_wave_height}

    def tank_as_built(self, mapping: VesselMapping, linear_tank: dict) -> dict:
        """``physical.tank`` for a tank row designed with its quadratic damping: the tank as built (its fill,
        period, level and figures at this design, :func:`~stabilizer.pipelines.tank_design.tank_figures`,
        its damping ratio the equivalent one at the design height's peak) with :meth:`tank_keys`; the linear
        design's tank record under ``linear``. One fill, one orifice, one record: what gets built."""
        from .tank_design import tank_figures

        p = self.params
        built = tank_figures(mapping, p.linear_part(), self.peak_r * mapping.GM, self.stroke)
        built["damping_ratio"] = self.equivalent_damping_ratio
        built["linear_damping_ratio"] = p.kappa / (2.0 * p.Q)
        return {**built, **self.tank_keys(), "linear": {k: v for k, v in linear_tank.items() if k != "linear"}}


def _base(mapping: VesselMapping, params, kappa_q: float = 0.0) -> QuadraticShipParams:
    """The quadratic model's parameters for a row's design ``params``: the row's own linear roll damping
    κ0 = 2ζ0 (not an equivalent one) and its β."""
    beta = mapping.row.losses.roll_damping_quadratic or 0.0
    return QuadraticShipParams(**{**params.as_dict(), "kappa0": mapping.kappa0}, kappa_q=kappa_q, kappa0_q=beta,
                               stop=NO_STOP)


#: the relative change of the hull's equivalent damping at which its fixed point stops
HULL_TOL = 1e-4
#: the largest equivalent roll damping κ0 = 2ζ the models take
KAPPA0_MAX = 10.0


def hull_equivalent(mapping: VesselMapping, tune_at, max_iter: int = 8):
    """The linear design of a row whose hull damps quadratically, with the hull's harmonic equivalent damping
    at the design's own peak: κ0_e = κ0 + (8/3π)β·η·R at the tuned peak (η, R), iterated to a fixed point
    (each step a certified linear tuning, ``tune_at(mapping)``). Returns (the mapping with κ0_e, the tuning,
    a note); a row without β is tuned as it is."""
    import dataclasses

    beta = mapping.row.losses.roll_damping_quadratic or 0.0
    if not beta:
        return mapping, tune_at(mapping), None
    m, result = mapping, tune_at(mapping)
    for _ in range(max_iter):
        R, eta = float(result.certified_peak_R), float(result.certified_peak_eta)
        k0 = mapping.kappa0 + HARMONIC * beta * eta * R
        if not math.isfinite(k0) or abs(k0 - m.kappa0) <= HULL_TOL * k0:
            break
        if k0 > KAPPA0_MAX:
            raise InputError([Problem(f"the hull's equivalent roll damping at this wave height, ζ0 + (4/3π)βηR = "
                                      f"{k0 / 2:.3g}, is beyond {KAPPA0_MAX / 2:g} times critical: β = {beta:g} per rad "
                                      f"with wave_height = {mapping.vessel.wave_height:g} m is not a ship's (ships: β "
                                      "about 0.01–0.5)", column="roll_damping_quadratic", value=beta)])
        m = dataclasses.replace(mapping, kappa0=k0)
        result = tune_at(m)
    note = (f"linear design: the hull's quadratic damping β = {beta:.4g} as its harmonic equivalent at the design's "
            f"peak roll {math.degrees(float(result.certified_peak_R)):.3g}° (ζ0 {mapping.kappa0 / 2:.4g} → "
            f"{m.kappa0 / 2:.4g}); its bare roll and reduction use that damping too, the quadratic design's are "
            "under 'damping as built'")
    return m, result, note


def _fill(mapping, Q):
    tank = mapping.row.tank
    return None if tank is None else tank.fill_for_frequency(Q * mapping.omega0)


def _level(mapping, Q, stroke_gm):
    """(level [m], level_max [m], overflow, dry) of a tank row at the fill of Q for a stroke r [GM]."""
    tank = mapping.row.tank
    if tank is None:
        return None, None, False, False
    a = tank.absorber(_fill(mapping, Q))
    level = stroke_gm * mapping.GM * a.level_per_stroke
    lo, hi = tank.fill_range()
    # overflow above (the reservoirs' or the tank's top), running dry below (the duct's top or the bottom)
    return level, a.level_max, level > (hi - a.fill) * (1 + 1e-6), level > (a.fill - lo) * (1 + 1e-6)


#: fixed steps per forcing period where the end stops act (their spring is 10³ times the tank's: √10³ ≈ 32 times
#: faster, and the explicit integrator needs h·ω_stop ≈ 1)
STOP_STEPS = 256


def _steps(params, etas) -> int:
    """Fixed steps per forcing period for the explicit integrator: the quadratic damping's local rate
    κ + 2κq|w'| (and the roll's) times the step kept below about 3, in powers of two from 24 (each
    distinct count is one compiled integrator); the end stops need :data:`STOP_STEPS`."""
    R, r, *_ = amplitudes(params, etas)
    eta = np.asarray(etas, dtype=float)
    rate = float(np.max(np.maximum(params.kappa + 2.0 * params.kappa_q * eta * r,
                                   params.kappa0 + 2.0 * params.kappa0_q * eta * R) / eta))
    steps = 24
    while steps < MAX_STEPS and 2.0 * math.pi * rate / steps > 3.0:
        steps *= 2
    return max(steps, STOP_STEPS if params.stop < NO_STOP else 0)


#: the most fixed steps per period the exact check takes (beyond, it says it could not check)
MAX_STEPS = 1536


def _time_domain(params, etas):
    """Steady-state amplitudes (half the peak-to-peak) of the full equations with the quadratic terms (and
    the end stops where ``params.stop`` is one), whether each is periodic, and the steps a period taken."""
    from ..analysis.nonlinear.simulate import simulate

    steps = _steps(params, etas)
    sim = simulate(SHIP_I_QUADRATIC, params, np.asarray(etas, dtype=float), steps=steps)
    return 0.5 * (sim.phi_max - sim.phi_min), 0.5 * (sim.w_max - sim.w_min), sim.periodic, steps


def _tune(mapping, base, band, qvary, link, factor, K, start, Q_bounds, kappa_bounds, excitations):
    tank = mapping.row.tank
    floor = duct_friction(tank) if tank is not None and tank.type == "u_tube" else LOSS_BOUNDS[0]
    return tune_quadratic(base, band, vary=qvary, link=link, loss_factor=factor, loss=K, start=start, Q_bounds=Q_bounds,
                          kappa_bounds=kappa_bounds, excitations=excitations,
                          loss_bounds=(max(LOSS_BOUNDS[0], floor), LOSS_BOUNDS[1]),
                          stroke_limit=None if mapping.bounds.stroke_max is None else mapping.bounds.stroke_max / mapping.GM)


def _setup(mapping: VesselMapping, linear, vary) -> dict:
    """What the quadratic tuning of a row needs: its variables, link, loss factor, fixed K, start and bounds."""
    from . import tank_design

    _check_row(mapping, vary)
    row, tank = mapping.row, mapping.row.tank
    lp = linear.params
    utube = tank is not None and tank.type == "u_tube"
    factor = (lambda Q: loss_factor(tank, _fill(mapping, Q), mapping.GM)) if utube else None
    K_given = row.losses.total_loss(tank) if utube else None
    vary_K = vary is not None and "loss" in vary
    shown = tuple(linear.get("vary") or ())
    qvary = tuple(["Q"] if ("fill" in shown or "Q" in shown) else [])
    if vary_K:
        qvary += ("loss",)
    elif K_given is None and "kappa" in shown:
        qvary += ("kappa",)
    setup = tank_design.tank_setup(mapping, tuple("fill" if v == "Q" and tank is not None else v for v in qvary
                                                  if v != "loss") or ("kappa",)) if tank is not None else None
    # the tank's linear damping: none where the duct's loss is quadratic (unless the row gives one)
    kappa_lin = lp.kappa if (K_given is None and not vary_K) else (mapping.kappa or 0.0)
    start = {"Q": lp.Q, "kappa": lp.kappa}
    if vary_K:
        peak_eta = float(linear.certified_peak_eta)
        r_at = float(SHIP_I_QUADRATIC.largest_response(_base(mapping, lp), [peak_eta])[1][0])
        start["loss"] = start_loss(lp.kappa, peak_eta, r_at, factor(lp.Q))
    return {"utube": utube, "factor": factor, "K_given": K_given, "qvary": qvary,
            "link": setup.link if setup is not None else None,
            "Q_bounds": setup.Q_bounds if setup is not None and setup.Q_bounds else (0.5, 1.5), "kappa_bounds": (1e-3, 2.0),
            "base": _base(mapping, lp).replace(kappa=kappa_lin), "start": start}


def damping_tuning(mapping: VesselMapping, linear, band, *, vary=None, excitations=None) -> QuadraticTuning:
    """The quadratic tuning of :func:`design_damping` alone (its variables from ``linear`` and ``vary``)."""
    ctx = _setup(mapping, linear, vary)
    return _tune(mapping, ctx["base"], band, ctx["qvary"], ctx["link"], ctx["factor"], ctx["K_given"], ctx["start"],
                 ctx["Q_bounds"], ctx["kappa_bounds"], excitations)


def design_damping(mapping: VesselMapping, linear, band, *, vary=None, excitations=None, linear_roll_deg=None,
                   linear_tank=None, seaway=None, progress=None) -> DampingDesign:
    """The row's design with quadratic damping from its certified linear design ``linear`` (a
    :class:`~stabilizer.analysis.tuning.TuningResult`), see the module docstring.

    ``vary``: the user's variables (``loss`` among them tunes K; ``fill`` free as in the linear design);
    ``linear_roll_deg`` and ``linear_tank`` the linear design's certified roll and ``physical.tank``;
    ``seaway`` the one sea state of an rms design (then the roll against Hs too).

    Raises
    ------
    InputError
        For a row or option the quadratic damping does not apply to, naming it.
    """
    ctx = _setup(mapping, linear, vary)
    if progress:
        progress("tuning the tank with its quadratic damping at the design wave height")
    result = _tune(mapping, ctx["base"], band, ctx["qvary"], ctx["link"], ctx["factor"], ctx["K_given"], ctx["start"],
                   ctx["Q_bounds"], ctx["kappa_bounds"], excitations)
    row, tank, utube = mapping.row, mapping.row.tank, ctx["utube"]
    qvary, link, factor, K_given = ctx["qvary"], ctx["link"], ctx["factor"], ctx["K_given"]
    Q_bounds, kappa_bounds = ctx["Q_bounds"], ctx["kappa_bounds"]
    p = result.params
    K = result.loss
    # the stroke the level limits judge: over the band at the wave height, or the significant 2σ in the sea
    peak, eta, r_at, r_max = result.peak_R, result.peak_eta, result.peak_r, result.stroke_r
    _, _, k0e, ke, _ = amplitudes(p, [eta])
    level, level_max, _, _ = _level(mapping, p.Q, r_max)
    friction = duct_friction(tank) if utube else None
    orifice = None
    if K is not None and utube:
        orifice = orifice_for_loss(K - friction) if K >= friction else math.nan
    if progress:
        progress("checking the equivalent linearisation against the time domain")
    check = _check(p, eta, band)
    roots = fixed_points(p, np.linspace(band[0], band[1], 41))
    bare = band_peak(p.replace(mu=0.0, kappa=1.0, kappa_q=0.0), band, precise=True)[0]  # tank locked (decoupled)
    heights = _roll_vs_height(mapping, result, band, qvary, link, factor, K, Q_bounds, kappa_bounds, linear_roll_deg,
                              linear_tank, _unconstrained(mapping, linear, linear_tank))
    by_hs = _roll_vs_hs(mapping, p, linear.params, excitations, seaway) if excitations is not None and seaway else []
    warnings = _warnings(mapping, result, check, roots, heights, K, friction, orifice)
    message = result.message
    if not result.limits_ok:
        status = "infeasible"
        if level is not None:
            message = (f"the tank's level changes by {level:.3g} m at the design wave height, beyond the {level_max:.3g} m "
                       f"it allows at the fill {_fill(mapping, p.Q):.3f} m" +
                       (" with this loss coefficient" if "loss" not in qvary else " with any loss coefficient tried") +
                       ": a larger K (a smaller orifice), a taller tank or a lower design wave height")
        else:
            message = (f"the stroke {r_max * mapping.GM:.3g} m exceeds the row's stroke_max "
                       f"{mapping.bounds.stroke_max:g} m at the design wave height")
    elif not result.success:
        status = "failed"
    else:  # a search that converged, or a design evaluated as given: never "optimal" (nothing is proven)
        status = "converged" if qvary else "evaluated"
    return DampingDesign(
        loss_coefficient=K, loss_given=K_given is not None, orifice_ratio=orifice, friction_loss=friction,
        roll_damping_quadratic=row.losses.roll_damping_quadratic, fill=_fill(mapping, p.Q) if tank is not None else None,
        Q=p.Q, period=mapping.vessel.roll_period / p.Q, kappa=p.kappa, kappa_q=p.kappa_q, kappa0_q=p.kappa0_q,
        wave_height=mapping.vessel.wave_height, peak_R=peak, peak_eta=eta, roll_deg=math.degrees(peak), peak_r=r_at,
        bare_roll_deg=math.degrees(bare), reduction_bare=100.0 * (1.0 - peak / bare),
        linear_roll_deg=float(linear_roll_deg) if linear_roll_deg is not None else math.degrees(linear.certified_peak_R),
        equivalent_damping_ratio=float(ke[0]) / (2.0 * p.Q), hull_equivalent_damping_ratio=float(k0e[0]) / 2.0,
        stroke=r_max * mapping.GM, level=level, level_max=level_max,
        level_ok=level is None or level <= level_max * (1 + 1e-6), check=check,
        fixed_points={"frequencies": int(roots.size), "unique": bool(np.all(roots == 1)), "most": int(roots.max())},
        roll_vs_wave_height=heights, roll_vs_significant_height=by_hs,
        tuning={"vary": list(("fill" if v == "Q" and tank is not None else v) for v in qvary),
                "objective": result.objective, "evaluations": result.evaluations, "success": result.success,
                "message": result.message},
        status=status, message=message, warnings=tuple(warnings),
        sea=dict(result.statistics) if excitations is not None else {}, params=p,
        hull_damping=None if row.hull_damping is None else row.hull_damping.to_dict())


def _check(p, eta, band) -> dict:
    """The equivalent linearisation against the time domain at the peak and the band's ends. ``ok`` is
    False (and the errors NaN) where the time domain found no periodic steady state or none finite."""
    etas = sorted({float(eta), float(band[0]), float(band[1])})
    R_eq, r_eq, *_ = amplitudes(p, etas)
    R_td, r_td, periodic, steps = _time_domain(p, etas)
    points = []
    for e, a, b, c, d, q in zip(etas, R_eq, R_td, r_eq, r_td, periodic):
        good = bool(q) and math.isfinite(b) and math.isfinite(d) and b > 0 and d > 0
        points.append({"eta": e, "R_equivalent": float(a), "R_time_domain": float(b) if good else None,
                       "error": float(a / b - 1.0) if good else None, "r_equivalent": float(c),
                       "r_time_domain": float(d) if good else None, "stroke_error": float(c / d - 1.0) if good else None,
                       "periodic": bool(q)})
    at = next(pt for pt in points if pt["eta"] == float(eta))
    ok = all(pt["error"] is not None for pt in points)
    return {"method": "steady state of the full equations with the quadratic terms (fixed-step DOP853, "
                      f"{steps} steps a period, finished by shooting)", "eta": float(eta),
            "R_equivalent": at["R_equivalent"], "R_time_domain": at["R_time_domain"], "error": at["error"],
            "stroke_error": at["stroke_error"], "points": points, "ok": ok,
            "max_error": max((abs(pt["error"]) for pt in points if pt["error"] is not None), default=None)}


def _roll_vs_height(mapping, result: QuadraticTuning, band, qvary, link, factor, K, Q_bounds, kappa_bounds,
                    linear_roll_deg, linear_tank=None, linear_free=False) -> list:
    """The roll and the level at each of :data:`WAVE_HEIGHTS` for the chosen design, beside the linear tank
    re-tuned at each height under the same limits (the linear design's certified tuning at that height; with
    a quadratic hull, the linear tank tuned with it). At the first height where the level leaves the tank,
    the time domain with end stops gives the roll (``roll_deg_saturated``)."""
    p = result.params
    H0 = mapping.vessel.wave_height
    eps_per_m = p.eps / H0
    out = []
    saturated = False
    linear = _LinearAt(mapping, band, qvary, link, Q_bounds, kappa_bounds, linear_roll_deg)
    linear.tank_figures = linear_tank
    linear.free = linear_free
    for H in WAVE_HEIGHTS:
        ph = p.replace(eps=eps_per_m * H)
        peak, eta, r_at, r_max = band_peak(ph, band)
        level, level_max, overflow, dry = _level(mapping, ph.Q, r_max)
        rec = {"wave_height": H, "peak_R": peak, "roll_deg": math.degrees(peak), "eta": eta, "stroke": r_max * mapping.GM,
               "level": level, "level_max": level_max, "overflow": overflow, "dry": dry}
        rec.update(linear.at(ph, H))
        if (overflow or dry) and not saturated:
            saturated = True
            limit = (level_max / level) * r_max if level else NO_STOP
            R_td, *_ = _time_domain(ph.replace(stop=max(limit, 1e-9)), [eta])
            rec["roll_deg_saturated"] = math.degrees(float(R_td[0]))
        out.append(rec)
    return out


class _LinearAt:
    """The linear tank re-tuned at each wave height: ``linear_roll_deg`` (None where no linear tank meets the
    limits there) and ``linear_feasible``.

    On a linear hull the linear design's roll and level are proportional to H. Where the design at the
    row's own height H0 is the unconstrained optimum (feasible, no level or stroke limit binding), the
    design re-tuned at H is the same design, in proportion, as long as its level at H stays within the
    tank; otherwise a tuning under the limits at H (same band, same limits), and once none meets them, none
    does at a larger H (a design meeting them at H meets them at any smaller height). On a quadratic hull
    the linear tank is tuned with it at each height (:func:`tune_quadratic` with κq = 0, the same limits).
    """

    def __init__(self, mapping, band, qvary, link, Q_bounds, kappa_bounds, linear_roll_deg):
        self.mapping, self.band, self.qvary, self.link = mapping, band, qvary, link
        self.Q_bounds, self.kappa_bounds, self.roll = Q_bounds, kappa_bounds, linear_roll_deg
        self.infeasible = False
        self.tank_figures = None  # the linear design's physical.tank (its level over the band at H0)
        self.free = None  # whether the linear design at H0 is the unconstrained optimum (set by the caller)

    def at(self, ph, H) -> dict:
        m = self.mapping
        if self.infeasible and not ph.kappa0_q > 0:
            return {"linear_roll_deg": None, "linear_feasible": False}
        if ph.kappa0_q > 0:
            lin_vary = tuple(v for v in self.qvary if v == "Q") + ("kappa",)
            lin = tune_quadratic(ph.replace(kappa_q=0.0), self.band, vary=lin_vary, link=self.link,
                                 start={"Q": ph.Q, "kappa": max(ph.kappa, 0.05)}, Q_bounds=self.Q_bounds,
                                 kappa_bounds=self.kappa_bounds,
                                 stroke_limit=None if m.bounds.stroke_max is None else m.bounds.stroke_max / m.GM)
            return {"linear_roll_deg": math.degrees(lin.peak_R) if lin.limits_ok else None,
                    "linear_feasible": lin.limits_ok}
        H0 = m.vessel.wave_height
        if self.free and self.roll is not None:
            t = self.tank_figures
            if t is None or t["level_band"] * H / H0 <= t["level_max"] * (1 + 1e-6):
                return {"linear_roll_deg": self.roll * H / H0, "linear_feasible": True}
        from ..vessel.mapping import map_vessel
        from .design import tune_vessel
        from .spec import DesignSpec, Goal

        shown = ["fill" if v == "Q" and m.row.tank is not None else v for v in self.qvary if v != "loss"]
        single = self.band[0] == self.band[1]  # the harmonic objective's one frequency
        goal = Goal("harmonic" if single else "minimax", self.band)
        r = tune_vessel(map_vessel(m.row.replace(wave_height=H), m.model.family),
                        DesignSpec(goal=goal, vary=tuple(dict.fromkeys([*shown, "kappa"])), starts=2), explain=False)
        ok = r.status in ("optimal", "acceptable", "not certified")
        self.infeasible = not ok  # on a linear hull: infeasible at every larger height too
        return {"linear_roll_deg": math.degrees(r.certified_peak_R) if ok else None, "linear_feasible": ok}


def _unconstrained(mapping, linear, linear_tank) -> bool:
    """Whether the linear design at the row's height is feasible with no level or stroke limit binding (so that
    it stays the optimum, in proportion, at other heights while its level fits)."""
    if linear.status not in ("optimal", "acceptable"):
        return False
    if linear_tank is not None and linear_tank["level_band"] >= (1 - 1e-4) * linear_tank["level_max"]:
        return False
    limit = mapping.bounds.stroke_max
    return limit is None or linear.stroke_r * mapping.GM < (1 - 1e-4) * limit


def _roll_vs_hs(mapping, p, linear_params, excitations, seaway) -> list:
    """The rms roll and level at each Hs of :data:`WAVE_HEIGHTS` in the design's sea state (its spectrum
    scaled by (Hs/Hs0)², its period kept): the Gaussian equivalent linearisation of this tank, beside the
    linear design in the same sea (σ ∝ Hs). ``roll_deg`` and ``level`` are the significant values 2σ."""
    from ..analysis.irregular import linear_variance
    from ..analysis.nonlinear.equivalent import equivalent_linearisation
    from ..models.ship import SHIP_I
    from ..waves.excitation import Excitation

    ex0 = excitations[0][0] if isinstance(excitations[0], tuple) else excitations[0]
    hs0 = seaway.hs
    sigma_lin = math.sqrt(max(linear_variance(SHIP_I, linear_params, ex0), 0.0))
    out = []
    for hs in WAVE_HEIGHTS:
        scale = (hs / hs0) ** 2
        ex = Excitation(function=lambda eta, s=scale: s * ex0(eta), peak=ex0.peak, label=f"{ex0.label} at Hs {hs:g} m")
        el = equivalent_linearisation(SHIP_I_QUADRATIC, p.replace(eps=1.0), ex, secant=True)
        level, level_max, overflow, dry = _level(mapping, p.Q, 2.0 * el.sigma_w)
        out.append({"significant_height": hs, "sigma_R": el.sigma_phi, "roll_deg": math.degrees(2.0 * el.sigma_phi),
                    "level": level, "level_max": level_max, "overflow": overflow, "dry": dry,
                    "linear_roll_deg": math.degrees(2.0 * sigma_lin * hs / hs0), "converged": el.converged})
    return out


def _warnings(mapping, result, check, roots, heights, K, friction, orifice) -> list[str]:
    out = []
    if not check["ok"]:
        missing = ", ".join(f"{pt['eta']:.4g}" for pt in check["points"] if pt["error"] is None)
        out.append(f"quadratic damping: the time domain found no periodic steady state at η = {missing}: the "
                   "equivalent linearisation is not checked there")
    elif abs(check["error"]) > CHECK_TOLERANCE:
        out.append(f"quadratic damping: the equivalent linearisation's peak roll differs from the time domain's by "
                   f"{100 * check['error']:+.1f} % at the design height (η = {check['eta']:.4g})")
    if not np.all(roots == 1):
        out.append(f"quadratic damping: the equivalent linearisation has {int(roots.max())} fixed points at some "
                   "frequencies of the band: the response there depends on the history (check with stabilizer simulate)")
    bad = [h for h in heights if h["overflow"] or h["dry"]]
    if bad:
        first = bad[0]
        tank = mapping.row.tank
        what = "overflows" if first["overflow"] else \
            "runs dry (air into the duct)" if tank is not None and tank.type == "u_tube" else "runs dry (its bottom shows)"
        sat = first.get("roll_deg_saturated")
        out.append(f"quadratic damping: from H = {first['wave_height']:g} m the tank {what}; the equivalent (and the "
                   f"linear) answer no longer holds there" + (f" (the time domain with end stops gives {sat:.3g}° at "
                                                              f"{first['wave_height']:g} m)" if sat is not None else ""))
    if K is not None and not result.loss is None and "loss" in result.vary and K >= LOSS_BOUNDS[1] * (1 - 1e-6):
        out.append(f"quadratic damping: the tuned loss coefficient is at its upper bound {LOSS_BOUNDS[1]:g} (a nearly "
                   "shut valve): at this wave height the duct's loss damps too little at any setting; design for a larger "
                   "wave height")
    if K is not None and friction is not None and K < friction:
        out.append(f"quadratic damping: the loss coefficient K = {K:.3g} is below the open duct's own friction "
                   f"{friction:.3g}: no orifice gives it; a wider or shorter duct does")
    if not result.success:
        out.append(f"quadratic damping: {result.message}")
    return out
