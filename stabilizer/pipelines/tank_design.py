"""Tanks as built in the design pipeline: the fill as a design variable, the level limits, the tank's
figures (``physical.tank``), the fill chart and one geometry for several loading conditions.

A tank row (:attr:`~stabilizer.vessel.data.VesselRow.tank`) is tuned on the ship model with its
fill as the knob. The fill sets the tank's frequency, so the tuning NLP takes Q for it and the
tank's :class:`~stabilizer.models.links.DesignLink` makes μ and α follow (they are functions of
the fill) and turns the level limits into stroke limits at each Q. The tuned Q maps back to a fill
through the tank's own frequency–fill relation (:meth:`~stabilizer.vessel.tanks.Tank.fill_for_frequency`),
an independent route that :func:`tank_figures` checks against the link's μ and α.
"""

from __future__ import annotations

import math

import numpy as np

from ..errors import SpecError, setting, spelt
from ..vessel.mapping import VesselMapping, map_vessel
from ..vessel.tanks import SHALLOW_DEPTH_RATIO

#: the API's words for settings these messages name (the command line's --model paper, --objective minimax)
_PAPER_FAMILY, _GOAL_MINIMAX = "family='paper'", "Goal('minimax')"

__all__ = ["tank_setup", "tank_figures", "tank_warnings", "fill_chart", "best_fill", "least_height", "tune_robust_tank",
           "tank_fill_of", "tank_bounds", "explain_infeasible", "check_sea_level", "add_levels", "FILL_MARGIN",
           "CHART_SPAN", "CHART_POINTS", "LEVEL_RTOL", "TankSetup"]

#: the fraction of the fill range kept from its ends (a tank at its very end has no level to move)
FILL_MARGIN = 1e-3
#: the relative excess of the level over its limit that counts as within it (the NLP's constraint
#: tolerance is 1e-10 of the stroke; the certificate's peak of r is found to 1e-9)
LEVEL_RTOL = 1e-6
#: the fill chart covers GM·(1 ± CHART_SPAN) at CHART_POINTS points
CHART_SPAN, CHART_POINTS = 0.30, 21


class TankSetup:
    """What the tuner needs for a row: the variables it varies, the design link and the Q bounds.

    ``vary`` names the tuner's variables (``Q`` standing for the fill); ``shown`` the user's
    names (``fill``); ``link`` and ``Q_bounds`` are None for a point absorber.
    """

    def __init__(self, vary, shown, link=None, Q_bounds=None):
        self.vary, self.shown, self.link, self.Q_bounds = tuple(vary), tuple(shown), link, Q_bounds


def tank_fill_of(mapping: VesselMapping, params) -> float:
    """The fill [m] at which the row's tank has the frequency ratio ``params.Q`` (ω_t = Q·ω0; NaN: none)."""
    return mapping.row.tank.fill_for_frequency(params.Q * mapping.omega0)


def _finite_or_inf(x: float) -> float:
    """A level or a ratio for a comparison: NaN (a failed quadrature) counts as unbounded, never as 0."""
    return x if math.isfinite(x) else math.inf


def _ratio(tank, fill, mapping) -> float:
    """Q = ω_t(fill)/ω0."""
    return tank.absorber(fill).omega / mapping.omega0


def tank_setup(mapping: VesselMapping, vary) -> TankSetup:
    """The tuner's variables for a row and ``vary`` (None: the row's default).

    A point absorber varies ``vary`` (default Q and κ). A tank varies its fill and its damping κ:
    by default the fill only when ``tank_fill`` is empty; ``Q`` stands for the fill (a tank's
    frequency is set by its fill), and α and the mass follow from the geometry.

    Raises
    ------
    ValueError
        For ``fill`` without a tank, α or the mass varied on a tank, or a tank on a model other
        than the ship model's System I.
    """
    tank = mapping.row.tank
    if tank is None:
        vary = tuple(vary) if vary is not None else mapping.model.default_vary
        if "fill" in vary:
            raise ValueError("cannot vary 'fill': the row has no tank (give the tank column, u_tube or free_surface, "
                             "and its dimensions)")
        return TankSetup(vary, vary)
    if mapping.model.family != "ship":
        raise SpecError(f"a tank is designed with the ship model, not the {mapping.model.family} model (drop "
                        f"{setting('family', 'paper', _PAPER_FAMILY)}: the paper's pendulum analogy has no tank)")
    if vary is None:
        vary = ("kappa",) if mapping.row.tank_fill is not None else ("fill", "kappa")
    wrong = [v for v in vary if v in ("alpha", "mu")]
    if wrong:
        what = "height (alpha)" if wrong[0] == "alpha" else "effective mass"
        raise ValueError(f"cannot vary {wrong[0]!r} of a {tank.type} tank: its {what} follows from its geometry and "
                         "fill; valid are fill and kappa")
    shown = tuple(dict.fromkeys("fill" if v == "Q" else v for v in vary))
    lo, hi = tank.tuning_range()
    margin = FILL_MARGIN * (hi - lo)
    Q_bounds = tuple(sorted(_ratio(tank, f, mapping) for f in (lo + margin, hi - margin)))
    return TankSetup(tuple("Q" if v == "fill" else v for v in shown), shown, tank.link(mapping.vessel, mapping.GM),
                     Q_bounds)


def tank_figures(mapping: VesselMapping, params, stroke: float, stroke_band: float) -> dict:
    """The tuned tank in physical terms (the ``physical.tank`` JSON contract).

    ``stroke`` is the point absorber's stroke at the worst frequency and ``stroke_band`` its largest
    over the band [m], at the row's wave height. The fill comes from the tuned Q through the tank's
    frequency–fill relation; ``check`` holds the relative differences between the tank at that fill
    and the parameters the tuner used (μ, α): both routes must agree.
    """
    row, v = mapping.row, mapping.vessel
    tank = row.tank
    if row.tank_fill is not None and mapping.Q is not None and abs(params.Q - mapping.Q) <= 1e-12 * mapping.Q:
        fill = row.tank_fill  # the given fill, not tuned: no inversion (a deep tank's depth barely moves Q)
    else:
        fill = tank_fill_of(mapping, params)
    a = tank.absorber(fill)
    GM = mapping.GM
    loss = a.free_surface_moment / (v.displacement * GM)
    level, level_band = stroke * a.level_per_stroke, stroke_band * a.level_per_stroke
    fluid = GM * (1.0 - loss)
    out = {
        "type": tank.type, "period": a.period, "effective_mass": a.mass / 1e3, "effective_KG": a.KG, "fill": fill,
        "fill_given": row.tank_fill, "liquid_mass": a.liquid_mass / 1e3, "liquid_KG": tank.liquid_KG(fill),
        "gm_loss": loss,
        "model_gm_loss": a.model_moment / (v.displacement * GM), "GM_solid": GM, "GM_fluid": fluid,
        "gm_min": row.gm_min, "gm_ok": fluid >= row.gm_min, "level": level, "level_band": level_band,
        "level_max": a.level_max, "free_height": tank.fill_range()[1] - fill,
        "level_ok": level_band <= a.level_max * (1.0 + LEVEL_RTOL),
        "damping_ratio": params.kappa / (2.0 * params.Q),
        "inertia_correction": a.inertia_correction / 1e3, "inertia_correction_ratio": a.inertia_correction / v.roll_inertia,
        "geometry": tank.to_dict(), "outline": tank.outline(), "Q": params.Q,
        "periods": sorted(tank.absorber(f).period for f in _inside(tank.tuning_range())),
        "roll_period": v.roll_period,
        "check": {"mu": abs(a.mass / v.displacement - params.mu) / max(params.mu, 1e-300),
                  "alpha": abs((v.KG - a.KG) / GM - params.alpha) / max(abs(params.alpha), 1.0)},
    }
    if tank.type == "free_surface":
        out["depth_ratio"] = fill / tank.breadth
    return out


def _inside(span) -> tuple[float, float]:
    lo, hi = span
    margin = FILL_MARGIN * (hi - lo)
    return lo + margin, hi - margin


def tank_warnings(figures: dict, band=None) -> list[str]:
    """What a designer must know about a tank: stability, the level, the linear model's validity, and a
    tank whose frequency lies outside the tuning ``band`` (it is not tuned to the roll)."""
    out = []
    t = figures
    if band is not None and not band[0] <= t["Q"] <= band[1]:
        lo, hi = t["periods"]
        out.append(f"tank: its period {t['period']:.4g} s (Q = {t['Q']:.4g}) lies outside the band's (η "
                   f"{band[0]:g}–{band[1]:g}): it is not tuned to the roll (T0 = {t['roll_period']:.4g} s); its fills "
                   f"give periods {lo:.4g}–{hi:.4g} s")
    if not t["gm_ok"]:
        out.append(f"tank: the fluid GM {t['GM_fluid']:.3f} m (solid GM {t['GM_solid']:.3f} m less the free-surface "
                   f"correction {100 * t['gm_loss']:.1f} %) is below gm_min = {t['gm_min']:g} m (IS Code Part A 2.2): "
                   "a narrower tank, or shorter reservoirs fore and aft, carries less free-surface moment")
    if not t["level_ok"]:
        out.append(f"tank: the level change reaches {t['level_band']:.3g} m over the band, beyond the "
                   f"{t['level_max']:.3g} m the tank allows at fill {t['fill']:.3f} m (it overflows or runs dry): "
                   "the linear answer no longer holds there")
    if t.get("depth_ratio") is not None and t["depth_ratio"] < SHALLOW_DEPTH_RATIO:
        out.append(f"tank: the depth ratio h/b = {t['depth_ratio']:.3f} is below {SHALLOW_DEPTH_RATIO:g}: shallow-water "
                   "sloshing forms bores near resonance (Verhagen & van Wijngaarden 1965), and the linear model is a "
                   "first approximation")
    if abs(t["inertia_correction_ratio"]) > 0.01:
        out.append(f"tank: the liquid's roll inertia with its modes locked is {100 * t['inertia_correction_ratio']:.2g} % "
                   "of the row's inertia less than as a solid weight; the design uses the row's inertia")
    return out


def least_height(mapping: VesselMapping, result_params, stroke_band: float) -> dict:
    """What the level limits would need at a design tuned without them: its fill and level change over
    the band, the least tank height (the fill plus the level change), and, in words, each limit the
    level breaks (``needs``: the height, a U-tube's fill above the duct's top, a flume tank's depth)."""
    tank = mapping.row.tank
    fill = tank_fill_of(mapping, result_params)
    a = tank.absorber(fill)
    level = stroke_band * a.level_per_stroke
    top = tank.fill_range()[1]
    out = {"fill": fill, "level": level, "least_height": fill + level, "needs": []}
    if fill + level > top:
        out["needs"].append(f"a tank height of at least {fill + level:.3f} m (it has {top:g} m)")
    if tank.type == "u_tube":
        duct = tank.duct_height / 2.0
        if fill - duct < level:
            out["least_fill"] = duct + level
            out["needs"].append(f"a fill at least {duct + level:.3f} m above the duct's centreline (the level change "
                                f"{level:.3g} m above the duct's top)")
    elif fill < level:
        out["least_fill"] = level
        out["needs"].append(f"a depth of at least {level:.3f} m (the trough bares the bottom)")
    return out


def add_levels(mapping: VesselMapping, params, records: list) -> list:
    """A tank row's response records (``stroke_m`` each) get ``level_m``, the level change at the tank's
    wall or in its reservoirs, and ``level_ok`` against what the tank allows at the fill of ``params.Q``
    (the curve's Q is the fill's); a point absorber's are returned as they are."""
    tank = mapping.row.tank
    if tank is None:
        return records
    fill = tank_fill_of(mapping, params)
    lo, hi = tank.fill_range()
    if not (math.isfinite(fill) and lo < fill < hi):
        for rec in records:
            rec["level_m"], rec["level_ok"] = None, None  # no fill gives this Q: not the tank
        return records
    a = tank.absorber(fill)
    for rec in records:
        level = None if rec.get("stroke_m") is None else rec["stroke_m"] * a.level_per_stroke
        rec["level_m"] = level
        rec["level_ok"] = None if level is None else level <= a.level_max * (1.0 + LEVEL_RTOL)
    return records


def tank_bounds(mapping: VesselMapping, setup: TankSetup, base, Q_range, alpha_range):
    """The tuner's bounds for a tank row: Q within the tank's fills (``setup.Q_bounds``) and the Q limits
    asked for (``Q_range``, the row's ``Q_min``/``Q_max``), κ as ``base`` has it.

    Raises
    ------
    ValueError
        For α limits (a tank's height follows its geometry and fill) and Q limits no fill meets.
    """
    b = mapping.bounds
    if alpha_range is not None or b.alpha_min is not None or b.alpha_max is not None:
        raise SpecError(f"a tank's height follows its geometry and fill: {setting('alpha_range')} and the "
                        "alpha_min/alpha_max columns do not apply to a tank row")
    lo, hi = setup.Q_bounds
    asked = [x for x in (Q_range[0] if Q_range else None, b.Q_min) if x is not None]
    lo = max([lo, *asked])
    asked_hi = [x for x in (Q_range[1] if Q_range else None, b.Q_max) if x is not None]
    hi = min([hi, *asked_hi])
    if not lo <= hi:
        raise ValueError(f"no fill of the tank gives a frequency ratio Q within the Q limits asked for (--Q-range, "
                         f"Q_min/Q_max: they leave Q {lo:.4g}–{hi:.4g}; its fills give Q {setup.Q_bounds[0]:.4g}–"
                         f"{setup.Q_bounds[1]:.4g})")
    return base.replace(Q=(lo, hi))


def explain_infeasible(mapping: VesselMapping, result, setup: TankSetup, gm_limit, tune_with):
    """Say why no fill works, the likeliest cause first: a tank that is statically unstable at any fill,
    a GM loss the geometry fixes above the accepted one, or the level limits, with what they would need
    (``tune_with(link)`` tunes the row with another design link, or is None). Returns the result derived
    with that ``message`` (and ``least_height``).

    The least height is found by bisection on the tank's height, each trial a tuning (to 1 cm), where the
    design tuned without the level limits shows that height alone can do (its level stays above the duct's
    top, or the bottom); otherwise the message gives what that design needs."""
    import dataclasses

    lam = setup.link.constants[0]  # μj/Q² of the modelled absorber: the geometry's, whatever the fill
    head = "no fill of the tank works" if "fill" in setup.shown else "the tank at its given fill does not work"
    tank = mapping.row.tank
    if lam >= 1.0 - 1e-3:
        smaller = "narrower or shorter reservoirs, or a shorter tank" if tank.type == "u_tube" else \
            "a narrower or shorter tank"
        return result.derive(message=f"{head}: its free-surface moment takes {100 * lam:.1f} % of GM (ΔGM/GM = μj/Q², "
                                     "the same at any fill), so the ship with the tank free is statically unstable; a "
                                     f"smaller tank ({smaller}) is needed")
    if gm_limit is not None and lam > gm_limit * (1.0 + 1e-9):
        return result.derive(message=f"{head}: its GM loss ΔGM/GM = μj/Q² = {lam:.4g} is fixed by its geometry, "
                                     f"whatever the fill, and exceeds the accepted {gm_limit:g}; a smaller tank is needed")
    free = None if tune_with is None else tune_with(setup.link.without_limits())
    if free is None or free.status not in ("optimal", "acceptable"):
        return result.derive(message=f"{head}: no design meets the other limits even without the tank's level limits "
                                     "(a stroke limit, the Q or κ bounds)" if free is not None else result.message)
    need = least_height(mapping, free.params, free.stroke_r * mapping.GM)
    if need["needs"] and "least_fill" not in need:  # the height alone would do: find the least
        lo, hi = tank.fill_range()[1], need["least_height"]

        def works(height):
            taller = dataclasses.replace(tank, height=height)
            return tune_with(taller.link(mapping.vessel, mapping.GM)).status in ("optimal", "acceptable")

        if works(hi):
            while hi - lo > 0.01:
                mid = 0.5 * (lo + hi)
                lo, hi = (lo, mid) if works(mid) else (mid, hi)
            need["least_height"] = hi
            need["needs"] = [f"a tank height of at least {hi:.2f} m (it has {tank.fill_range()[1]:g} m; found by "
                             "tuning at each height)"]
    what = "; ".join(need["needs"]) or "its level limits"
    return result.derive(least_height=need,
                         message=f"{head} within the tank's level limits: tuned without them, its level changes by "
                                 f"{need['level']:.3g} m at fill {need['fill']:.3f} m; it needs {what}")


def rms_fill_search(mapping: VesselMapping, result, excitations, tune_at):
    """The fill for a sea state within the level limit there, when the rms tuning with the fill free
    ran the level over (its spectral NLP holds no level limit): the fills scanned, each with κ tuned for
    the sea (``tune_at(mapping)``), the rms roll penalised by 100× the relative excess of the
    significant level 2σ over what the tank allows, then Brent's method; the result is that fill's
    tuning, ``infeasible`` still if no fill keeps the level in the tank."""
    from scipy.optimize import minimize_scalar

    tank = mapping.row.tank
    lo, hi = _inside(tank.tuning_range())
    cache = {}

    def at(fill):
        if fill not in cache:
            r = tune_at(map_vessel(mapping.row.with_fill(float(fill)), mapping.model.family))
            level = r.get("sea_level")
            excess = math.inf if level is None else \
                max(0.0, _finite_or_inf(level["significant_level"]) / max(level["level_max"], 1e-300) - 1.0)
            cache[fill] = (r, _finite_or_inf(float(r.value)) * (1.0 + 100.0 * excess))
        return cache[fill]

    grid = np.linspace(lo, hi, 9)
    values = [at(f)[1] for f in grid]
    i = int(np.argmin(values))
    a, b = grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]
    minimize_scalar(lambda f: at(f)[1], bounds=(a, b), method="bounded", options={"xatol": 1e-4 * (hi - lo)})
    best = min(cache.values(), key=lambda rv: rv[1])[0]  # every fill tried is in the cache
    changes = {"vary": ("fill", "kappa"),
               "fill_search": {"fills": len(cache), "reason": "the rms tuning with the fill free ran the level over in "
                                                              "the sea"}}
    if best.status == "infeasible":
        changes["message"] = spelt(f"no fill, with κ tuned for the rms roll, keeps the tank's level within it in that sea "
                                   f"(more damping may: {setting('kappa_range')}; or a taller tank); {best.message}")
    return best.derive(**changes)


def sea_level(mapping: VesselMapping, params, excitations) -> dict:
    """The tank's significant level change 2σ [m] at the fill of ``params.Q``, the worst over the sea states
    (``excitations``: Excitation or (Excitation, probability)), and the level the tank allows there:
    ``{"significant_level", "level_max", "fill", "ok"}`` (linear statistics of the absorber's stroke)."""
    from ..analysis.irregular import linear_variance

    tank = mapping.row.tank
    a = tank.absorber(tank_fill_of(mapping, params))
    worst = 0.0
    for ex in excitations:
        ex = ex[0] if isinstance(ex, tuple) else ex
        variance = _finite_or_inf(linear_variance(mapping.model, params, ex, output=1))
        worst = max(worst, 2.0 * math.sqrt(max(variance, 0.0)) * mapping.GM * a.level_per_stroke)
    return {"significant_level": worst, "level_max": a.level_max, "fill": a.fill,
            "ok": worst <= a.level_max * (1.0 + LEVEL_RTOL)}


def check_sea_level(mapping: VesselMapping, result, excitations):
    """A tank tuned for a sea state (rms): its significant level change 2σ in each sea state against the
    level it allows at the tuned fill; beyond it the design is ``infeasible`` (the tank overflows or runs
    dry in that sea, and the linear answer no longer holds). Returns the result derived with ``sea_level``."""
    level = sea_level(mapping, result.params, excitations)
    worst = level["significant_level"]
    a = mapping.row.tank.absorber(level["fill"])
    if not worst > a.level_max * (1.0 + LEVEL_RTOL):
        return result.derive(sea_level=level)
    return result.derive(sea_level=level, status="infeasible", success=False,
                         message=(f"the tank tuned for the sea state (fill {a.fill:.3f} m) has a significant level change "
                             f"2σ = {worst:.3g} m, beyond the {a.level_max:.3g} m it allows at that fill: it overflows or "
                             "runs dry in that sea and the linear answer does not hold; tune for regular waves at a design "
                             f"wave height ({spelt(setting('objective', 'minimax', _GOAL_MINIMAX))}, the level "
                             "limits are constraints there)"))


def _chart_row(row, GM: float):
    """The row at another solid GM: KM, displacement, gyradius and tank kept; KG = KM − GM and the roll
    period T0·√(GM0/GM) (the same inertia); the fill the tool's to choose."""
    v = row.vessel
    GM0 = v.GM
    return row.replace(KG=v.KG + (GM0 - GM), roll_period=v.roll_period * math.sqrt(GM0 / GM), tank_fill=None)


def best_fill(mapping: VesselMapping, zeta: float, band, level: bool = False, Q_bounds=None,
              stroke: float = math.inf) -> dict:
    """The fill that minimises the certified band peak with the tank's damping ratio ζ held; the fill
    at its limit when the optimum lies beyond the fill range (the tank can no longer follow).

    ``level``: the level limits (and a ``stroke`` limit, units of GM) as a penalty, the peak times
    1 + 100·excess where the stroke over the band exceeds what they allow, so that a fill within them
    is preferred. ``Q_bounds`` narrows the fills (equal bounds: a given fill).

    Returns ``{"params", "cert", "at_limit", "level_ok", "value"}`` (value: the penalised peak).
    """
    from scipy.optimize import minimize_scalar

    from .design import proven_peak, reference_params

    model = mapping.model
    setup = tank_setup(mapping, ("fill",))
    link = setup.link
    base = reference_params(mapping, kappa=0.1)
    lo, hi = setup.Q_bounds if Q_bounds is None else Q_bounds

    def params(Q):
        values = link.apply({**base.as_dict(), "Q": float(Q), "kappa": 2.0 * zeta * float(Q)})
        return model.params_type(**values)

    def allowed(p):
        return min(link.stroke_limit(p.as_dict()), stroke)

    def penalised(Q):
        p = params(Q)
        cert = model.certify(p, band, check=False)
        return cert.peak_R * (1.0 + 100.0 * max(0.0, _finite_or_inf(cert.stroke_r) / allowed(p) - 1.0))

    def peak(Q):
        if level:
            return penalised(Q)
        return model.certify(params(Q), band, check=False).peak_R

    if hi - lo <= 1e-12 * hi:
        Q = 0.5 * (lo + hi)
    else:  # a coarse scan first (the peak against the fill can have a second basin), then Brent's method
        grid = np.linspace(lo, hi, 9)
        values = [peak(q) for q in grid]
        i = int(np.argmin(values))
        a, b = grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]
        found = minimize_scalar(peak, bounds=(a, b), method="bounded", options={"xatol": 1e-7 * (hi - lo)})
        Q = float(found.x) if found.fun <= values[i] else float(grid[i])
    p = params(Q)
    cert = proven_peak(model, p, band)
    full = setup.Q_bounds
    at_limit = min(Q - full[0], full[1] - Q) <= 1e-4 * (full[1] - full[0])
    level_ok = cert.stroke_r <= allowed(p) * (1.0 + LEVEL_RTOL)
    value = cert.peak_R if level_ok or not level else penalised(Q)
    return {"params": p, "cert": cert, "at_limit": at_limit, "level_ok": level_ok, "value": value}


def fill_chart(mapping: VesselMapping, params, band, points: int = CHART_POINTS, span: float = CHART_SPAN) -> list[dict]:
    """The tank-tuning chart: the fill that tunes the tank against the solid GM (the row's GM ± ``span``),
    with the tank's damping ratio and the row's displacement, KM and gyradius kept (:func:`_chart_row`).

    Each point: ``GM`` [m], ``fill`` [m], ``period`` [s] of the tank, ``peak_R`` and ``roll_deg`` at the
    row's wave height, ``reduction_bare`` [%], ``level`` [m] over the band, ``level_ok``, ``at_limit``
    (the tuning fill lies beyond the fill range: the tank cannot follow), ``GM_fluid`` [m],
    ``certified``; or ``{GM, error}`` where the loading condition is impossible.
    """
    from ..errors import InputError
    from .design import proven_peak

    zeta = params.kappa / (2.0 * params.Q)
    GM0 = mapping.GM
    out = []
    for GM in np.linspace(GM0 * (1.0 - span), GM0 * (1.0 + span), points):
        GM = float(GM)
        try:
            m = map_vessel(_chart_row(mapping.row, GM), mapping.model.family)
        except (InputError, ValueError) as exc:
            out.append({"GM": GM, "error": str(exc)})
            continue
        best = best_fill(m, zeta, band)
        p, cert = best["params"], best["cert"]
        _, r = m.model.largest_response(p, [cert.peak_eta])
        figures = tank_figures(m, p, float(r[0]) * m.GM, cert.stroke_r * m.GM)
        bare = proven_peak(m.model, m.model.bare(p), band).peak_R
        out.append({"GM": GM, "fill": figures["fill"], "period": figures["period"], "peak_R": cert.peak_R,
                    "roll_deg": math.degrees(cert.peak_R), "reduction_bare": 100.0 * (1.0 - cert.peak_R / bare),
                    "level": figures["level_band"], "level_ok": figures["level_ok"], "at_limit": best["at_limit"],
                    "GM_fluid": figures["GM_fluid"], "certified": bool(cert.certified)})
    return out


#: the tank damping ratios the robust search scans before Brent's method (log-spaced)
ROBUST_ZETA = (0.01, 1.0, 9)


def tune_robust_tank(mappings: list, *, objective="minimax", band=(0.8, 1.2), Q_range=None, kappa_range=None,
                     alpha_range=None, gm_loss_max=None):
    """One tank for several loading conditions: the geometry is the tank's, each condition gets its own
    fill (a given ``tank_fill`` stays), and the tank's damping ratio ζ is shared (it is the tank's,
    whatever the fill).

    The worst condition's certified band peak is minimised over ζ (a log-spaced scan, then Brent's
    method), each condition at the fill that is best for it at that ζ (:func:`best_fill`, with the
    level and stroke limits as a penalty). Every condition's limits hold: its Q limits (``Q_range``,
    its ``Q_min``/``Q_max``) on the fill, its κ limits (``kappa_range``, ``kappa_min``/``kappa_max``)
    on κ = 2ζQ, its ``stroke_max``, the accepted GM loss (``gm_loss_max``, its column) and ``gm_min``.
    Returns a :class:`~stabilizer.analysis.tuning.TuningResult` whose ``condition_params`` are the
    conditions' designs; its status is ``optimal`` only when every condition's bracket is closed and
    every limit met, else ``infeasible`` (a limit) or ``not certified``.

    Raises
    ------
    ValueError
        When the rows do not share one tank geometry, some have no tank, the objective is not the
        minimax, or a condition's limits leave no fill.
    """
    from scipy.optimize import minimize_scalar

    from ..analysis.tuning import TuningResult
    from .design import vessel_bounds

    tanks = [m.row.tank for m in mappings]
    if any(t is None for t in tanks):
        raise ValueError("a robust design over tanks needs a tank in every row (some rows have a point absorber)")
    if any(t != tanks[0] for t in tanks[1:]):
        other = next(m.vessel.name for m, t in zip(mappings, tanks) if t != tanks[0])
        differ = sorted(tanks[0].COLUMNS[k] for k, v in tanks[0].to_dict().items()
                        if k in tanks[0].COLUMNS and (type(tanks[0]) is not type(next(t for t in tanks if t != tanks[0]))
                                                      or getattr(next(t for t in tanks if t != tanks[0]), k) != v))
        raise ValueError(f"a robust tank design keeps one geometry: row {other!r} gives another tank than row "
                         f"{mappings[0].vessel.name!r} ({', '.join(differ) or 'the tank type'}); only the fill changes "
                         "with the loading condition")
    if objective != "minimax":
        raise ValueError(f"a robust tank design minimises the worst condition's band peak (minimax), not {objective!r}")
    limits = []
    for m in mappings:
        setup = tank_setup(m, ("fill",))
        bounds = tank_bounds(m, setup, vessel_bounds(m, None, kappa_range, None), Q_range, alpha_range)
        Qb = (m.Q, m.Q) if m.row.tank_fill is not None else bounds.Q
        stroke = m.bounds.stroke_max / m.GM if m.bounds.stroke_max is not None else math.inf
        loss = gm_loss_max if gm_loss_max is not None else m.bounds.gm_loss_max
        limits.append({"Q": Qb, "kappa": bounds.kappa, "stroke": stroke, "gm_loss_max": loss,
                       "lambda": setup.link.constants[0]})
    zlo = max([ROBUST_ZETA[0], *(lim["kappa"][0] / (2.0 * lim["Q"][1]) for lim in limits)])
    zhi = min([ROBUST_ZETA[1], *(lim["kappa"][1] / (2.0 * lim["Q"][0]) for lim in limits)])
    if not zlo < zhi:
        raise ValueError(f"no damping ratio of the tank keeps κ = 2ζQ within every condition's κ limits (they leave "
                         f"ζ {zlo:.4g}–{zhi:.4g})")
    cache = {}

    def fills(zeta):
        if zeta not in cache:
            cache[zeta] = [best_fill(m, zeta, band, level=True, Q_bounds=lim["Q"], stroke=lim["stroke"])
                           for m, lim in zip(mappings, limits)]
        return cache[zeta]

    def worst(log_zeta):
        return max(b["value"] for b in fills(math.exp(log_zeta)))

    n = ROBUST_ZETA[2]
    grid = np.linspace(math.log(zlo), math.log(zhi), n)
    values = [worst(x) for x in grid]
    i = int(np.argmin(values))
    a, b = grid[max(i - 1, 0)], grid[min(i + 1, n - 1)]
    found = minimize_scalar(worst, bounds=(a, b), method="bounded", options={"xatol": 1e-5})
    x = float(found.x) if found.fun <= values[i] else float(grid[i])
    best = fills(math.exp(x))
    cps = [f["params"] for f in best]
    certs = [f["cert"] for f in best]
    k = int(np.argmax([c.peak_R for c in certs]))
    problems = []
    for m, f, lim, p in zip(mappings, best, limits, cps):
        name = repr(m.vessel.name)
        if not f["level_ok"]:
            problems.append(f"{name}: the level (or stroke) limit at its best fill")
        if lim["gm_loss_max"] is not None and lim["lambda"] > lim["gm_loss_max"] * (1.0 + 1e-9):
            problems.append(f"{name}: the GM loss {lim['lambda']:.4g}, fixed by the geometry, above the accepted "
                            f"{lim['gm_loss_max']:g}")
        a_ = m.row.tank.absorber(tank_fill_of(m, p))
        fluid = m.GM * (1.0 - a_.free_surface_moment / (m.vessel.displacement * m.GM))
        if fluid < m.row.gm_min:
            problems.append(f"{name}: the fluid GM {fluid:.3f} m below gm_min = {m.row.gm_min:g} m")
        if not lim["kappa"][0] * (1 - 1e-9) <= p.kappa <= lim["kappa"][1] * (1 + 1e-9):
            problems.append(f"{name}: κ = {p.kappa:.4g} outside its κ limits")
    proven = all(c.certified for c in certs)
    if problems:
        status, message = "infeasible", "one tank cannot meet every condition's limits: " + "; ".join(problems)
    elif not proven:
        status, message = "not certified", "a condition's band peak bracket is not closed to 1e-9"
    else:
        status, message = "optimal", ("the worst condition's certified band peak is least at this damping ratio "
                                      "(each condition at its own best fill)")
    p0 = cps[0]
    design = {name: float(getattr(p0, name)) for name in mappings[0].model.design}
    evaluations = int(getattr(found, "nfev", 0)) + n
    return TuningResult(
        system=mappings[0].model.system, model=mappings[0].model.family, model_object=mappings[0].model,
        objective=objective, vary=("fill", "kappa"), band=tuple(band), params=p0, condition_params=cps,
        design=design, **design, value=certs[k].peak_R, peak_R=certs[k].peak_R, peak_eta=certs[k].peak_eta,
        certified_peak_R=certs[k].peak_R, certified_peak_eta=certs[k].peak_eta, certified_value=certs[k].peak_R,
        certificate=certs[k].bracket(), stroke_r=max(c.stroke_r for c in certs),
        gm_loss=max(float(mappings[0].model.gm_loss(p)) for p in cps), status=status, success=status == "optimal",
        iterations=evaluations, message=message, ipopt_status="none (a scalar search over the damping ratio)",
        starts=[], refinements=0, conditions=[], certificates=certs, eta_star=None, damping_ratio=math.exp(x),
        search=f"a scalar search over the tank's damping ratio ({evaluations} evaluations), each condition's "
               "fill by Brent's method",
        fills=[tank_fill_of(m, p) for m, p in zip(mappings, cps)], x=np.array([x]), fun=certs[k].peak_R,
        nit=evaluations)


