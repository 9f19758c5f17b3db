"""A vessel row to a certified design in physical terms: the tuning pipeline.

* :func:`design_vessel` — the job: tune one row (bounds from the hull and the row's bound
  columns), express the tuned absorber in physical units and check it against detuning;
  returns a :class:`VesselDesign`. The command line, the design report and the study call it.
* :func:`design_robust` — one absorber for several loading conditions (rows): the absorber's
  natural period T_a, damping coefficient b and height KG_B are shared, so each row sees
  Q_i = T0_i/T_a, κ_i = b/(m_i ω0_i), α_i = (KG_i − KG_B)/GM_i; the worst condition is
  minimised; returns a :class:`RobustDesign`.
* :func:`physical_design` maps a tuned row back to seconds, kN·s/m, metres and degrees
  (paper Section 3 scales): T_a = T0/Q, b = κ m ω0, ζ_a = κ/(2Q), KG_B = KG − α·GM,
  stroke u = r·GM, roll R in degrees, and the reductions against the bare vessel and
  against a reference absorber.
* :func:`detuning` gives the certified peak with Q off by ±2 %, ±5 % and κ by ±20 %.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace


from ..analysis.tuning import Bounds, Condition, TuningResult, default_bounds, tune
from ..errors import InputError, setting, shown_path, spelt
from ..memo import once
from ..memo import scope as memo_scope
from .spec import DesignSpec, SpecError
from ..vessel.data import BOUND_FIELDS
from ..vessel.mapping import VesselMapping, vessel_excitation
from ..waves.excitation import Excitation
from ..waves.spectra import ScatterDiagram, Seaway
from ..records import fields_dict

#: the API's words for settings the messages name (the command line's --model ship, --objective rms)
_SHIP_FAMILY, _GOAL_RMS = "family='ship'", "Goal('rms')"

__all__ = ["design_vessel", "design_robust", "VesselDesign", "RobustDesign", "tune_vessel", "tune_robust",
           "physical_design", "detuning", "PhysicalDesign", "vessel_bounds", "reference_params", "robust_conditions",
           "excitations_for", "DETUNING"]

#: the detuning cases reported: (label, factor on Q, factor on κ)
DETUNING = (("Q −5 %", 0.95, 1.0), ("Q −2 %", 0.98, 1.0), ("tuned", 1.0, 1.0), ("Q +2 %", 1.02, 1.0),
            ("Q +5 %", 1.05, 1.0), ("κ −20 %", 1.0, 0.8), ("κ +20 %", 1.0, 1.2))


def reference_params(mapping: VesselMapping, kappa: float | None = None):
    """The vessel's own absorber: Q and κ from its data, else the model's nominal tuning rule
    (the paper's Q = 1 for System I and the TMD, 2 for System II) and the given κ (default the
    model's, 0.1)."""
    k = kappa if kappa is not None else mapping.model.defaults["kappa"]
    return mapping.params(Q=mapping.Q if mapping.Q is not None else mapping.model.nominal["Q"],
                          kappa=mapping.kappa if mapping.kappa is not None else k)


def hull_alpha(mapping: VesselMapping) -> tuple[float, float]:
    """The α range of an absorber inside the hull (:meth:`~stabilizer.vessel.data.Vessel.alpha_range`:
    keel to depth, or without a depth to the higher of KM and the absorber's own height), with the
    locked system's restoring moment kept positive, 1 + μ(1+α) > 0."""
    lo, hi = mapping.vessel.alpha_range()
    if mapping.mu > 0:
        lo = max(lo, -1.0 - 0.99 / mapping.mu)
    return lo, hi


def vessel_bounds(mapping: VesselMapping, Q_range=None, kappa_range=None, alpha_range=None) -> Bounds:
    """Design bounds for a vessel: the model's defaults, narrowed by the row's bound
    columns (``Q_min`` … ``alpha_max``) and by the given ranges, with α limited to positions
    inside the hull (:func:`hull_alpha`).

    Raises
    ------
    ValueError
        If the row's bounds and the given ranges leave nothing to choose from.
    """
    base = default_bounds(mapping.model)
    lo, hi = hull_alpha(mapping)
    ranges = {"Q": list(Q_range or base.Q), "kappa": list(kappa_range or base.kappa), "alpha": [lo, hi]}
    if alpha_range is not None:
        ranges["alpha"] = [max(lo, alpha_range[0]), min(hi, alpha_range[1])]
    for name, value in mapping.bounds.given().items():
        var, side = BOUND_FIELDS[name]
        ranges[var][side] = max(ranges[var][side], value) if side == 0 else min(ranges[var][side], value)
    for var, (a, b) in ranges.items():
        if not a <= b:
            raise ValueError(f"no {var} satisfies both the vessel's bound columns ({var}_min, {var}_max) and "
                             f"the requested range: they leave [{a:g}, {b:g}]")
    extra = {k: v for k, v in base.items() if k not in ranges}
    return Bounds(**{k: tuple(v) for k, v in ranges.items()}, **extra)


def excitations_for(mapping: VesselMapping, sea=None):
    """The excitation(s) of the rms objective for a row: ``sea`` is a
    :class:`~stabilizer.waves.spectra.Seaway`, a :class:`~stabilizer.waves.spectra.ScatterDiagram`
    (excitation, probability pairs), an :class:`~stabilizer.waves.excitation.Excitation` (white
    noise), or None for the row's own sea state.

    Raises
    ------
    ValueError
        When ``sea`` is None and the row has no sea state.
    """
    if sea is None:
        sea = mapping.row.sea_state
        if sea is None:
            raise ValueError(f"vessel {mapping.vessel.name!r} has no sea state (Hs and Tp columns)")
    if isinstance(sea, Excitation):
        return [sea]
    if isinstance(sea, ScatterDiagram):
        return [(vessel_excitation(mapping, s), p) for s, p in zip(sea.seaways, sea.probabilities)]
    if isinstance(sea, Seaway):
        return [vessel_excitation(mapping, sea)]
    raise TypeError(f"a sea state is a Seaway, a ScatterDiagram or an Excitation, not {type(sea).__name__}")


@once
def tune_vessel(mapping: VesselMapping, spec: DesignSpec = DesignSpec(), *, excitations=None, on_start=None,
                explain: bool = True) -> TuningResult:
    """Tune one vessel row as ``spec`` asks (see :func:`vessel_bounds`). Computed once per
    :func:`~stabilizer.memo.scope` (the design and its sea-state assessment share it).

    Parameters
    ----------
    mapping : VesselMapping
        The row, mapped onto its model.
    spec : DesignSpec
        The objective and band, the variables, ranges, limits, sea state and multi-start count.
    excitations : list, optional
        The spectral objective's excitations (default from ``spec.sea``, :func:`excitations_for`).
    on_start : callable, optional
        ``on_start(done, total, 0)`` reports the multi-start.
    explain : bool
        False skips the tunings that say what an infeasible tank would need.

    ``spec.gm_loss_max`` (default the row's ``gm_loss_max`` column) limits the free-surface GM loss.
    With the mass among the varied variables (``"mu"``), ``spec.roll_max_deg`` asks for the least
    effective mass whose tuned peak roll meets it (:func:`least_mass`); without it, a GM-loss
    limit makes the tuning the best roll for that accepted loss.

    ``spec.vary`` None is the row's default (:func:`~stabilizer.pipelines.tank_design.tank_setup`: Q and κ;
    for a tank, its fill and κ, the fill only when ``tank_fill`` is empty). A tank's fill is tuned
    through Q under its level limits; the result's ``vary`` names ``fill``.

    Raises
    ------
    ValueError
        For a varied mass with neither a roll target nor a GM-loss limit, or bounds that leave
        nothing to choose from.
    """
    from . import tank_design

    if excitations is None and spec.goal.spectral:
        excitations = excitations_for(mapping, spec.sea)
    Q_range, kappa_range, alpha_range = spec.Q_range, spec.kappa_range, spec.alpha_range
    setup = tank_design.tank_setup(mapping, spec.vary)
    vary = setup.vary
    check_vary(mapping.model, vary)
    start = reference_params(mapping)
    limit = spec.stroke_max_m if spec.stroke_max_m is not None else mapping.bounds.stroke_max
    gm_limit = spec.gm_loss_max if spec.gm_loss_max is not None else mapping.bounds.gm_loss_max
    if gm_limit is not None and mapping.model.gm_loss(start) is None:
        gm_limit = None  # the model has no static roll coupling: no GM loss to limit
    if setup.link is None:
        bounds = vessel_bounds(mapping, Q_range, kappa_range, alpha_range)
    else:  # a tank: Q stands for the fill, within the fill range; its height follows the fill
        bounds = tank_design.tank_bounds(mapping, setup, vessel_bounds(mapping, None, kappa_range, None), Q_range,
                                         alpha_range)
    for name in mapping.model.design:  # a fixed value is the vessel's own, whatever the bounds
        value = getattr(start, name)
        lo, hi = getattr(bounds, name)
        if name not in vary and not lo <= value <= hi:
            bounds = bounds.replace(**{name: (value, value)})
    link = setup.link
    if excitations is not None:
        limit = None  # the rms objective takes no stroke limit (nor a tank's level limits: they hold at a wave height)
        link = None if link is None else link.without_limits()
    kwargs = dict(objective=spec.objective, band=spec.band, bounds=bounds,
                  stroke_max=None if limit is None else limit / mapping.GM, eta_star=spec.eta_star, starts=spec.starts,
                  excitations=excitations, gm_loss_max=gm_limit, on_start=on_start)
    if "mu" in vary and spec.roll_max_deg is not None:
        return least_mass(mapping.model, start, math.radians(spec.roll_max_deg), vary=vary, **kwargs)
    if "mu" in vary and gm_limit is None:
        raise SpecError(f"varying the absorber mass needs a roll target ({setting('roll_max_deg')}) or an accepted GM "
                        f"loss ({setting('gm_loss_max')} or a gm_loss_max column): more mass rolls less until the tank "
                        "takes the vessel's GM")
    result = tune(mapping.model, start, vary=vary, link=link, **kwargs)
    if setup.link is None:
        if result.status == "infeasible":
            hints = [_stroke_estimate(mapping, limit)] if limit is not None else []
            hints += _static_hint(mapping, start, bounds, vary)
            result = result.derive(message="; ".join([result.message, *hints]))
        return result
    result = result.derive(vary=setup.shown)
    if result.status == "infeasible" and explain:  # what the limits would need (tunings by bisection)
        result = tank_design.explain_infeasible(mapping, result, setup, gm_limit,
                                                None if excitations is not None else
                                                lambda link: tune(mapping.model, start, vary=vary, link=link, **kwargs))
    elif excitations is not None:
        result = tank_design.check_sea_level(mapping, result, excitations)
        if result.status == "infeasible" and "fill" in setup.shown:  # the spectral NLP had no level limit
            kappa_only = DesignSpec(goal=spec.goal, vary=("kappa",), kappa_range=kappa_range, starts=spec.starts,
                                    gm_loss_max=spec.gm_loss_max, sea=spec.sea)
            result = tank_design.rms_fill_search(mapping, result, excitations,
                                                 lambda m: tune_vessel(m, kappa_only, excitations=excitations))
    return result


def _static_hint(mapping: VesselMapping, start, bounds, vary) -> list[str]:
    """Why no Q in the bounds is statically stable (Q² > μj: the absorber's spring must beat the
    gravity drive along its track), where that is why a tuning is infeasible."""
    model = mapping.model
    Q_hi = bounds.Q[1] if "Q" in vary else start.Q
    probe = start.replace(Q=Q_hi)
    loss = model.gm_loss(probe)
    if loss is None or float(loss) < 1.0 - 1e-3:
        return []
    need = Q_hi / math.sqrt(float(loss))
    return [f"{model.family} model: the absorber is statically unstable for every Q up to {Q_hi:g} (ΔGM/GM = μj/Q² = "
            f"{float(loss):.3g} there): stability needs Q > {need:.4g} (T_a < {mapping.vessel.roll_period / need:.4g} s) "
            "or a smaller effective mass (a U-tube's moving mass is 30–50 % of its water)"]


def check_vary(model, vary) -> None:
    """Every varied name is a design variable of the model, or a ValueError naming the valid ones."""
    unknown = [v for v in vary if v not in model.design]
    if unknown:
        mass = f" (the mass is a design variable of the ship model, {setting('family', 'ship', _SHIP_FAMILY)})" \
            if "mu" in unknown else ""
        raise SpecError(f"cannot vary {unknown[0]!r} with {model.label}: valid are {', '.join(model.design)}{mass}")


def _stroke_estimate(mapping: VesselMapping, limit_m: float) -> str:
    """The static moment balance behind a stroke limit: the absorber must supply the wave moment,
    m·g·u ≈ M_w·H, so u ≈ M_w·H/(m·g), and a stroke of ``limit_m`` needs m ≈ M_w·H/(g·limit)."""
    from ..vessel.data import G

    v = mapping.vessel
    moment = v.wave_moment * v.wave_height
    u = moment / (v.absorber_mass * G)
    need = moment / (G * limit_m)
    return (f"the absorber must supply the wave moment, u ≈ M_w·H/(m·g) = {u:.3g} m for m = {v.absorber_mass / 1e3:.4g} t; "
            f"a stroke of {limit_m:g} m needs about m ≈ M_w·H/(g·u) = {need / 1e3:.4g} t")


def least_mass(model, start, roll_max: float, *, vary, bounds, gm_loss_max=None, rtol: float = 1e-4,
               **kwargs) -> TuningResult:
    """The least effective mass ratio μ whose tuned peak roll meets ``roll_max`` [rad].

    The peak of the tuning of the other varied variables at fixed μ decreases with μ; it is
    bracketed between the smallest μ of the bounds and the best design with μ free (under the
    GM-loss limit, if any), and the least μ is found by Brent's method on the certified peak
    (relative tolerance ``rtol`` in μ), then tuned once more just above it. The result carries
    ``mass_search`` (target, iterations, bracket).

    When no mass within the bounds (and the GM-loss limit) meets the target, the result is the
    best design with status "infeasible" and a message giving the best roll reachable.
    """
    from scipy.optimize import brentq

    others = tuple(v for v in vary if v != "mu")
    lo, hi = bounds.mu
    # the best design with the mass free: under the GM-loss limit, or the static stability Q² > μj
    best = tune(model, start, vary=vary, bounds=bounds, gm_loss_max=gm_loss_max, **kwargs)
    best = best.derive(mass_search={"roll_max": roll_max, "tunings": 1, "mu_bracket": [lo, best.mu]})
    if best.status not in ("optimal", "acceptable"):
        return best
    if best.certified_peak_R > roll_max:
        limit = f" and the accepted GM loss {gm_loss_max:g}" if gm_loss_max is not None else ""
        return best.derive(status="infeasible", success=False,
                           message=f"no absorber mass within the bounds{limit} meets the roll target "
                                   f"{math.degrees(roll_max):.4g}°: the best is {math.degrees(best.certified_peak_R):.4g}° "
                                   f"at μ = {best.mu:.4g}")
    calls = []

    def excess(mu):
        known = [r for m, r in calls if m == mu]
        if known:
            r = known[0]
        else:
            r = tune(model, start.replace(mu=mu), vary=others, bounds=bounds.replace(mu=(mu, mu)),
                     gm_loss_max=gm_loss_max, **kwargs)
            calls.append((mu, r))
        return r.certified_peak_R / roll_max - 1.0 if r.status in ("optimal", "acceptable") else math.inf

    top = best.mu
    if excess(lo) <= 0.0:
        mu = lo
    elif excess(top) > 0.0:  # re-tuned at the joint optimum's own mass, a hair worse than it: no bracket
        mu = top
    else:
        mu = brentq(excess, lo, top, rtol=rtol, xtol=1e-12) * (1.0 + rtol)
        mu = min(mu, top)
    found = [r for m, r in calls if m == mu]
    result = found[0] if found else tune(model, start.replace(mu=mu), vary=others, bounds=bounds.replace(mu=(mu, mu)),
                                         gm_loss_max=gm_loss_max, **kwargs)
    if result.status not in ("optimal", "acceptable") or result.certified_peak_R > roll_max * (1.0 + 1e-9):
        result = best  # the bracket's top meets the target by construction
    return result.derive(vary=tuple(vary),
                         mass_search={"roll_max": roll_max, "tunings": len(calls) + 1, "mu_bracket": [lo, top]})


def robust_conditions(mappings: list[VesselMapping], stroke_max_m: float | None = None) -> list[Condition]:
    """The loading conditions of one shared absorber, relative to the first row; each condition's stroke
    limit is ``stroke_max_m`` [m] where given (the spec's, as for one row), else the row's column."""
    ref = mappings[0]
    v0 = ref.vessel
    out = []
    for m in mappings:
        v = m.vessel
        limit = stroke_max_m if stroke_max_m is not None else m.bounds.stroke_max
        stroke = limit / m.GM if limit is not None else math.inf
        fixed = reference_params(m).as_dict()
        out.append(Condition(
            fixed=fixed,
            scale={"Q": v.roll_period / v0.roll_period,  # T_a shared: Q_i = T0_i/T_a
                   "kappa": (v0.absorber_mass * ref.omega0) / (v.absorber_mass * m.omega0),  # b shared
                   "alpha": ref.GM / m.GM,  # KG_B shared
                   "mu": m.mu / ref.mu if ref.mu > 0 else 1.0},  # the absorber shared: μ_i = m/M_i
            offset={"alpha": (v.KG - v0.KG) / m.GM},
            stroke=stroke,
            gm_loss=m.bounds.gm_loss_max if m.bounds.gm_loss_max is not None else math.inf,
        ))
    return out


def tune_robust(mappings: list[VesselMapping], spec: DesignSpec = DesignSpec()) -> TuningResult:
    """One absorber for every loading condition, as ``spec`` asks: minimise the worst condition.

    The design variables are those of the first row; ``result.condition_params`` holds
    each row's parameters. Every row's bound columns (``Q_min`` … ``alpha_max``) and hull
    hold for that row's own Q, κ and α; ``spec``'s ranges narrow the first row's bounds and its
    ``gm_loss_max`` holds in every condition.
    """
    vary, gm_loss_max = spec.vary, spec.gm_loss_max
    Q_range, kappa_range, alpha_range = spec.Q_range, spec.kappa_range, spec.alpha_range
    if any(m.row.tank is not None for m in mappings):  # one geometry, a fill per condition
        from .tank_design import tune_robust_tank

        if vary is not None and not set(vary) <= {"fill", "kappa", "Q"}:
            raise ValueError("a robust tank design varies each condition's fill and the tank's damping (fill, kappa)")
        if spec.stroke_max_m is not None:  # refused, never dropped
            raise SpecError("a robust tank design limits each condition's level within its tank (the tank's own "
                            "height), not a stroke: leave the stroke limit out, or tune the rows one by one",
                            field="stroke_max_m")
        return tune_robust_tank(mappings, objective=spec.objective, band=spec.band, Q_range=Q_range,
                                kappa_range=kappa_range, alpha_range=alpha_range, gm_loss_max=gm_loss_max)
    vary = vary if vary is not None else mappings[0].model.default_vary
    models = {m.model for m in mappings}
    if len(models) > 1:
        raise ValueError(f"robust tuning needs one absorber system; the rows have "
                         f"{sorted(m.model.system for m in mappings)}")
    # the spec's stroke limit holds in every condition, as for one row (the rms objective takes none)
    conditions = robust_conditions(mappings, None if spec.goal.spectral else spec.stroke_max_m)
    bounds = vessel_bounds(mappings[0], Q_range, kappa_range, alpha_range)
    # α of the first row such that every row's absorber is inside its hull
    lo, hi = bounds.alpha
    for m, c in zip(mappings, conditions):
        a, b = hull_alpha(m)  # the single-row hull rule, each row mapped onto the shared absorber
        aA, bA = c.offset.get("alpha", 0.0), c.scale.get("alpha", 1.0)
        lo, hi = max(lo, (a - aA) / bA), min(hi, (b - aA) / bA)
    if lo > hi:
        raise ValueError("no absorber height fits inside the hull of every loading condition")
    start = reference_params(mappings[0])
    bounds = _shared_bounds(bounds.replace(alpha=(lo, hi)), mappings, conditions)
    if "alpha" in mappings[0].model.design and "alpha" not in vary and not lo <= start.alpha <= hi:
        raise ValueError(f"the absorber height of row {mappings[0].vessel.name!r} is outside the hull or the "
                         "alpha bounds of another loading condition; vary alpha or move the absorber")
    if "mu" in vary and gm_loss_max is None and not any(math.isfinite(c.gm_loss) for c in conditions):
        raise SpecError(f"varying the absorber mass needs an accepted GM loss ({setting('gm_loss_max')} or gm_loss_max "
                        "columns)")
    if gm_loss_max is None or mappings[0].model.gm_loss(start) is None:
        gm_loss_max = None
    return tune(mappings[0].model, start, objective=spec.objective, band=spec.band, vary=vary, bounds=bounds,
                conditions=conditions, eta_star=spec.eta_star, starts=spec.starts, gm_loss_max=gm_loss_max)


def _shared_bounds(bounds: Bounds, mappings, conditions) -> Bounds:
    """Narrow the first row's bounds by every other row's bound columns (``Q_min`` …), each
    mapped to the shared absorber through its condition's map d_i = scale·d + offset (all
    scale factors positive).

    Raises
    ------
    ValueError
        Naming the rows whose bounds leave nothing to choose from.
    """
    ranges = {"Q": list(bounds.Q), "kappa": list(bounds.kappa), "alpha": list(bounds.alpha)}
    binding = {"Q": ["the first row"], "kappa": ["the first row"], "alpha": ["the first row"]}
    for m, c in list(zip(mappings, conditions))[1:]:
        for name, value in m.bounds.given().items():
            var, side = BOUND_FIELDS[name]
            shared = (value - c.offset.get(var, 0.0)) / c.scale.get(var, 1.0)
            if (side == 0 and shared > ranges[var][0]) or (side == 1 and shared < ranges[var][1]):
                ranges[var][side] = shared
                binding[var].append(f"{m.vessel.name!r} ({name} = {value:g})")
    for var, (a, b) in ranges.items():
        if not a <= b:
            raise ValueError(f"no shared {var} satisfies every loading condition's bounds (of "
                             f"{', '.join(binding[var])}): they leave [{a:.4g}, {b:.4g}] in the first row's terms")
    return bounds.replace(**{k: tuple(v) for k, v in ranges.items()})


@dataclass(frozen=True)
class PhysicalDesign:
    """A tuned absorber in physical units, for one vessel row.

    Attributes
    ----------
    T_a : float
        Absorber natural period T0/Q [s].
    damping : float
        Damping coefficient b = κ m ω0 [kN·s/m].
    zeta_a : float
        Absorber damping ratio κ/(2Q) [-].
    KG_B : float
        Absorber centre of gravity above keel, KG − α·GM [m].
    stroke : float
        Absorber stroke amplitude r·GM at the worst frequency (the certified peak of R),
        at the row's wave height [m]; ``stroke_per_m`` per metre of wave height (linear
        models only, else None).
    stroke_max : float
        The largest stroke over the band [m].
    roll_deg : float
        Certified peak roll over the band at the row's wave height [deg];
        ``roll_deg_per_m`` per metre of wave height (linear models only).
    bare_roll_deg, reference_roll_deg : float
        The same peak for the bare vessel and for the reference absorber [deg].
    reduction_bare, reduction_reference : float
        Roll reduction against them [%].
    reference : dict
        The reference absorber's Q, κ and where they came from.
    u_tube : dict or None
        For a transverse absorber in a row with a ``beam``: a U-tube tank that gives T_a with
        the absorber mass (:func:`stabilizer.vessel.utank.size_u_tube`), the reservoir level
        change at the worst frequency and over the band [m], and whether a reservoir would run
        dry; or the reason no such tank exists (``error``).
    model : str
        The dynamics family that produced the design ("ship" or "paper").
    absorber_mass : float
        The effective moving absorber mass μ·M [t] (the row's, unless the mass was tuned).
    gm_loss, GM_fluid : float or None
        The free-surface loss of GM with the absorber free, ΔGM/GM (ship model: μj/Q²), and the
        fluid GM = GM·(1 − ΔGM/GM) [m]; None for a model without static roll coupling.
    tank : dict or None
        For a tank row, the tank as built at its tuned fill
        (:func:`~stabilizer.pipelines.tank_design.tank_figures`: ``type``, ``period``, ``effective_mass``,
        ``effective_KG``, ``fill``, ``liquid_mass``, ``gm_loss``, ``GM_solid``, ``GM_fluid``, ``level``,
        ``free_height``, ``damping_ratio``, …).
    """

    name: str
    system: str
    wave_height: float
    worst_eta: float
    worst_period: float
    T_a: float
    damping: float
    zeta_a: float
    KG_B: float
    stroke: float
    stroke_per_m: float | None
    stroke_max: float
    roll_deg: float
    roll_deg_per_m: float | None
    bare_roll_deg: float
    reference_roll_deg: float
    reduction_bare: float
    reduction_reference: float
    reference: dict
    u_tube: dict | None = None
    model: str = "paper"
    absorber_mass: float = 0.0
    gm_loss: float | None = None
    GM_fluid: float | None = None
    unproven: tuple = ()  # the peaks ("tuned", "bare", "reference") whose bracket is not closed
    tank: dict | None = None

    def to_dict(self) -> dict:
        return {**fields_dict(self), "unproven": list(self.unproven)}


def proven_peak(model, params, band):
    """The certificate of the band peak: the fast route (the proof alone), and where its bracket
    is not closed the full one (dense sampling refined by Brent proposes more candidates)."""
    cert = model.certify(params, band, check=False)
    return cert if cert.certified else model.certify(params, band)


def physical_design(mapping: VesselMapping, params, band) -> PhysicalDesign:
    """The tuned design ``params`` of vessel ``mapping`` in physical units."""
    from .tank_design import tank_figures

    v, model = mapping.vessel, mapping.model
    ratio = model.absorber_mass_ratio(params)  # every absorber's mass (a model with several sums them)
    mass = v.absorber_mass if ratio == mapping.mu else ratio * v.displacement
    loss = model.gm_loss(params)
    cert = model.certify(params, band)
    _, r_worst = model.largest_response(params, [cert.peak_eta])
    stroke = float(r_worst[0]) * mapping.GM
    ref = reference_params(mapping, kappa=params.kappa)
    certs = {"tuned": cert, "bare": proven_peak(model, model.bare(params), band),
             "reference": proven_peak(model, ref, band)}
    bare, ref_peak = certs["bare"].peak_R, certs["reference"].peak_R
    H = v.wave_height
    linear = model.linear
    return PhysicalDesign(
        name=v.name, system=v.system, wave_height=H, worst_eta=cert.peak_eta,
        worst_period=v.roll_period / cert.peak_eta,
        T_a=v.roll_period / params.Q, damping=params.kappa * mass * mapping.omega0 / 1e3,
        zeta_a=params.kappa / (2.0 * params.Q), KG_B=v.KG - getattr(params, "alpha", mapping.alpha) * mapping.GM,
        stroke=stroke, stroke_per_m=stroke / H if linear else None, stroke_max=cert.stroke_r * mapping.GM,
        roll_deg=math.degrees(cert.peak_R), roll_deg_per_m=math.degrees(cert.peak_R) / H if linear else None,
        bare_roll_deg=math.degrees(bare), reference_roll_deg=math.degrees(ref_peak),
        reduction_bare=100.0 * (1.0 - cert.peak_R / bare),
        reduction_reference=100.0 * (1.0 - cert.peak_R / ref_peak),
        reference={"Q": ref.Q, "kappa": ref.kappa,
                   "source": _tank_reference(mapping) if mapping.row.tank is not None else
                   "vessel data" if mapping.Q is not None else
                   f"the paper's rule Q = {model.nominal['Q']:g} with the tuned κ"
                   + ("" if mapping.kappa is None else " (κ from the data)")
                   + ("" if params.mu == mapping.mu else f", the row's absorber_mass {v.absorber_mass / 1e3:.4g} t")},
        u_tube=_u_tube(mapping, v.roll_period / params.Q, stroke, cert.stroke_r * mapping.GM, mass, params, band),
        model=model.family, absorber_mass=mass / 1e3, gm_loss=None if loss is None else float(loss),
        GM_fluid=None if loss is None else mapping.GM * (1.0 - float(loss)),
        unproven=tuple(k for k, c in certs.items() if not c.certified),
        tank=None if mapping.row.tank is None else tank_figures(mapping, params, stroke, cert.stroke_r * mapping.GM),
    )


def _tank_reference(mapping) -> str:
    """Which tank the reference absorber is: the row's given fill, or the fill tuned to the roll period."""
    row = mapping.row
    fill = row.fill
    exact = row.tank.fill_for_frequency(mapping.omega0)
    if row.tank_fill is not None:
        what = "given fill"
    elif math.isfinite(exact) and abs(exact - fill) <= 1e-9 * max(abs(fill), 1.0):
        what = "fill that tunes it to the roll period (Q = 1)"
    else:
        what = f"fill nearest to tuning it to the roll period (kept inside its fill range; Q = {mapping.Q:.4g})"
    return f"the tank at its {what}, {fill:.4g} m, with the tuned κ"


def _u_tube(mapping, T_a, stroke, stroke_max, mass, params=None, band=None) -> dict | None:
    """The U-tube of a transverse absorber in a row with a beam (see :class:`PhysicalDesign`): sized in
    the row's tank room when it has one (:func:`~stabilizer.vessel.utank.size_in_room`, and evaluated
    as built), else from the fixed proportions of the beam."""
    v = mapping.vessel
    if not mapping.model.u_tube or v.beam is None or mapping.row.tank is not None:
        return None  # no proposal for a tank as built
    if v.tank_room_length is not None and mapping.model.effective_mass:
        return _room_tank(mapping, T_a, stroke, stroke_max, mass, params, band)
    from ..vessel.utank import size_u_tube

    try:
        tank = size_u_tube(T_a, mass, v.beam, effective=mapping.model.effective_mass)
    except ValueError as exc:
        return {"error": str(exc)}
    level, level_max = tank.level(stroke), tank.level(stroke_max)
    out = {**tank.to_dict(), "level": level, "level_max": level_max, "runs_dry": level_max >= tank.h_r}
    if mapping.model.effective_mass and params is not None:
        # the ship model's effective point lies the liquid height below the duct (docs/theory.md §7.1)
        KG_B = v.KG - getattr(params, "alpha", mapping.alpha) * mapping.GM
        out["duct_KG"] = KG_B + tank.h_r
        out["liquid_top_KG"] = out["duct_KG"] + tank.h_r
        out["inside_hull"] = v.depth is None or out["liquid_top_KG"] <= v.depth
    return out


def _room_tank(mapping, T_a, stroke, stroke_max, mass, params, band) -> dict:
    """The U-tube sized in the row's tank room for the tuned absorber, and that tank as built: the tank's
    own row (its effective height is where the room puts it) at the sized fill with the design's damping
    ratio, certified; ``as_built`` holds its roll beside the point absorber's."""
    from ..vessel.utank import size_in_room

    v = mapping.vessel
    sized = size_in_room(T_a, mass, stroke_max, v.beam, v.tank_room_bottom_KG, v.tank_room_top_KG, v.tank_room_length)
    if "error" in sized:
        return {"error": sized["error"], "sized_in": "tank room"}
    tank, fill = sized["tank"], sized["fill"]
    out = {"sized_in": "tank room", "rule": sized["rule"], "w": tank.spacing, "w_r": tank.reservoir_width,
           "h_r": fill, "h_d": tank.duct_height, "x_t": tank.length, "duct_KG": tank.duct_KG, "height": tank.height,
           "density": tank.density, "mass": sized["liquid_mass"], "period": T_a, "effective_mass": mass,
           "level": stroke * tank.spacing / (2.0 * tank.pendulum_length(fill)), "level_max": sized["level"],
           "runs_dry": sized["level"] > tank.absorber(fill).level_max * (1.0 + 1e-6), "geometry": tank.to_dict(),
           "fill": fill}
    if params is None or band is None:
        return out
    from ..vessel.mapping import map_vessel

    columns = {column: getattr(tank, name) for name, column in tank.COLUMNS.items()}
    try:
        row = mapping.row.replace(absorber_mass=None, absorber_KG=None, absorber_period=None, tank=tank.type,
                                  tank_fill=fill, tank_room_bottom_KG=None, tank_room_top_KG=None,
                                  tank_room_length=None, **columns)
        built = map_vessel(row, mapping.model.family)
        p = built.params(kappa=params.kappa / params.Q * built.Q)  # the design's damping ratio ζ_a = κ/(2Q)
        cert = proven_peak(built.model, p, band)
    except Exception as exc:  # noqa: BLE001 - the sizing stands without its check
        out["as_built"] = {"error": f"{type(exc).__name__}: {exc}"}
        return out
    out["as_built"] = {"roll_deg": math.degrees(cert.peak_R), "certified": bool(cert.certified),
                       "effective_KG": built.vessel.absorber_KG, "alpha": built.alpha}
    return out


def detuning(model, params, band) -> list[dict]:
    """Certified peak R with Q off by ±2 %, ±5 % and κ off by ±20 % (see :data:`DETUNING`); each
    row says whether its bracket is closed (``certified``) and whether the detuned absorber is
    statically stable (``stable``: a GM loss below 100 %, Q² > μj on the ship model).

    A statically unstable row's peak is that of the linear equations, which then describe a
    vessel that capsizes to a list: it means nothing, and the row says so.
    """
    from ..models.registry import get_model

    model = get_model(model)
    tuned = proven_peak(model, params, band).peak_R
    rows = []
    for label, fq, fk in DETUNING:
        p = params.replace(Q=params.Q * fq, kappa=params.kappa * fk)
        cert = proven_peak(model, p, band)
        loss = model.gm_loss(p)
        rows.append({"case": label, "Q": p.Q, "kappa": p.kappa, "peak_R": cert.peak_R, "peak_eta": cert.peak_eta,
                     "change_pct": 100.0 * (cert.peak_R / tuned - 1.0) if tuned > 0 else math.nan,
                     "certified": bool(cert.certified), "stable": loss is None or float(loss) < 1.0})
    return rows


@dataclass
class VesselDesign:
    """One row's certified design in physical terms (the result of :func:`design_vessel`).

    Attributes
    ----------
    mapping : VesselMapping
    result : TuningResult
    physical : PhysicalDesign
    detuning : list of dict
        The certified peak when the absorber is detuned (:func:`detuning`); empty when not asked.
    cert_band : (float, float)
        The band the design was certified over ((η*, η*) for the harmonic objective).
    notes : list of str
        Warnings about the design (each says which model it holds for): a GM loss above
        20 %, a roll outside the band above the in-band peak (:func:`design_warnings`).
    """

    mapping: VesselMapping
    result: TuningResult
    physical: PhysicalDesign
    detuning: list = field(default_factory=list)
    cert_band: tuple = (0.8, 1.2)
    notes: list = field(default_factory=list)
    damping: object = None  # DampingDesign: the row's design with its quadratic damping (damping_design)

    @property
    def name(self) -> str:
        return self.mapping.vessel.name

    @property
    def params(self):
        return self.result.params

    def to_dict(self) -> dict:
        """``{"name", ...the tuning's fields..., "physical", "detuning", "warnings"}``."""
        out = dict(name=self.name, **self.result.to_dict(), physical=self.physical.to_dict(),
                   detuning=self.detuning, warnings=list(self.mapping.warnings) + list(self.notes))
        if self.damping is not None:
            out["damping"] = self.damping.to_dict()
        return out

    def to_frame(self):
        """A one-row pandas DataFrame: the tuning's fields and the physical design."""
        import pandas as pd

        return pd.DataFrame([{**self.result.to_dict(), **{f"physical.{k}": v for k, v in self.physical.to_dict().items()
                                                         if not isinstance(v, dict)}}])


def design_vessel(mapping: VesselMapping, spec: DesignSpec = DesignSpec(), *, detune: bool = True,
                  on_start=None) -> VesselDesign:
    """A vessel row to a certified design in physical terms (see the module docstring).

    Parameters
    ----------
    mapping : VesselMapping
        The row, mapped onto its model (:func:`~stabilizer.vessel.mapping.map_vessel`).
    spec : DesignSpec
        What is asked (:mod:`~stabilizer.pipelines.spec`): the objective and its band (for the harmonic
        objective the single frequency (η*, η*)), the variables, the ranges that narrow the design
        bounds (the hull and the row's bound columns always apply), the stroke, GM-loss and roll
        limits, the sea state(s) of the rms objective (default the row's own; see
        :func:`excitations_for`) and the multi-start count.
    detune : bool
        Also compute the detuning table.
    on_start : callable, optional
        Progress of the multi-start, ``on_start(done, total, 0)`` (see :func:`~stabilizer.analysis.tuning.tune`).

    Raises
    ------
    ValueError
        If the bounds leave nothing to choose from, or the rms objective has no sea state.
    """
    from . import damping_design

    band, sea = spec.band, spec.sea
    excitations = excitations_for(mapping, sea) if spec.goal.spectral else None
    quadratic = damping_design.damping_wanted(mapping, spec.vary)
    linear = spec.replace(vary=damping_design.linear_vary(mapping, spec.vary))
    row_mapping = mapping

    def tune_at(m):
        return tune_vessel(m, linear, excitations=excitations, on_start=on_start)

    if quadratic and excitations is None:  # a quadratic hull: the linear design with its equivalent damping
        mapping, result, hull_note = damping_design.hull_equivalent(mapping, tune_at)
    else:
        result, hull_note = tune_at(mapping), None
    physical = physical_design(mapping, result.params, band)
    rows = detuning(mapping.model, result.params, band) if detune else []
    notes = design_warnings(mapping, result.params, band, physical)
    if physical.tank is not None:
        if not physical.tank["gm_ok"] and result.status in ("optimal", "acceptable"):
            result = result.derive(
                status="infeasible", success=False,
                message=f"the tank leaves a fluid GM of {physical.tank['GM_fluid']:.3f} m, below gm_min = "
                        f"{physical.tank['gm_min']:g} m (IS Code Part A 2.2): no fill helps (a tank's free-surface "
                        "moment does not depend on its fill); a smaller tank does")
    damping = None
    if hull_note:
        notes = [hull_note, *notes]
    if quadratic:
        seaway = sea if sea is not None else row_mapping.row.sea_state
        try:
            damping = damping_design.design_damping(row_mapping, result, band, vary=spec.vary, excitations=excitations,
                                                    linear_roll_deg=physical.roll_deg, linear_tank=physical.tank,
                                                    seaway=seaway if isinstance(seaway, Seaway) else None)
        except InputError:
            raise
        except (ValueError, ArithmeticError) as exc:  # the linear design stands; the design as built says why not
            notes = [*notes, f"quadratic damping: the design as built could not be computed ({exc})"]
            result = result.derive(status="failed", success=False, message=f"with its quadratic damping: {exc}")
            return VesselDesign(mapping=mapping, result=result, physical=physical, detuning=rows,
                                cert_band=tuple(band), notes=notes)
        if physical.tank is not None:  # the tank as built, with the linear design's record beside it
            physical = replace(physical, tank=damping.tank_as_built(row_mapping, physical.tank))
        notes = [*notes, *damping.warnings]
        if damping.status not in ("converged", "evaluated") and result.status in ("optimal", "acceptable"):
            result = result.derive(status=damping.status, success=False,
                                   message=f"with its quadratic damping: {damping.message}")
    return VesselDesign(mapping=mapping, result=result, physical=physical, detuning=rows, cert_band=tuple(band),
                        notes=notes, damping=damping)


#: the frequency range looked at beyond the tuning band (the response curves' span)
WIDE_BAND = (0.3, 3.0)


def design_warnings(mapping: VesselMapping, params, band, physical: PhysicalDesign) -> list[str]:
    """:func:`tuning_warnings` for a vessel row's design, with its GM and roll period (and the
    in-band peak the physical design already certified); and a proposed U-tube that does not fit
    in the hull where its effective mass must sit."""
    out = tuning_warnings(mapping.model, params, band, GM=mapping.GM, roll_period=mapping.vessel.roll_period,
                          unproven=physical.unproven, inside=math.radians(physical.roll_deg))
    if physical.tank is not None:
        from .tank_design import tank_warnings

        out += tank_warnings(physical.tank, band)
    model = mapping.model
    if model.dof != 2:  # the physical figures are one absorber's: say so, and where the others' are
        others = [v for v in model.design if v not in ("Q", "kappa", "alpha", "mu")]
        out.append(f"{model.label}: {model.dof - 1} absorbers; the absorber mass is their total, but the period T_a, "
                   "damping b, ζ_a, KG_B, stroke and U-tube figures are the first absorber's (Q, κ); the others' tuned "
                   f"values are in the tuning ({', '.join(others)}), the roll and the stroke limit cover every one")
    u = physical.u_tube or {}
    if "error" in u:
        out.append(f"U-tube: {u['error']}")
    if u.get("inside_hull") is False:
        out.append(f"U-tube proposal: its effective mass at KG_B = {physical.KG_B:.3g} m lies the liquid height "
                   f"{u['h_r']:.3g} m below the duct, so the duct is {u['duct_KG']:.3g} m above the keel and the liquid "
                   f"reaches {u['liquid_top_KG']:.3g} m, above the depth {mapping.vessel.depth:g} m: absorber_KG is the "
                   "height of the effective mass, not the tank's; give the tank as built (the tank columns) or a tank "
                   "room (tank_room_*)")
    return out


def tuning_warnings(model, params, band, *, GM=None, roll_period=None, unproven=(), inside=None) -> list[str]:
    """What a designer must know about a tuned design, each saying which model it holds for:

    * a free-surface loss of GM above 20 % — intact-stability criteria (IMO 2008 IS Code, part A)
      must hold with the tank's free-surface effect, so the loss is GM the vessel no longer has;
    * a roll outside the tuning band (η 0.3–3) above the in-band peak — a minimax design can
      move a coupled mode just outside the band; tuning for the rms roll over a wave spectrum
      weighs every frequency by the sea;
    * peaks whose bracket is not closed (``unproven``: "tuned", "bare", "reference").

    ``GM`` [m] and ``roll_period`` [s] (a vessel's) add the fluid GM and the wave periods;
    ``inside`` is the in-band peak R when it is known (else it is certified here).
    """
    from ..models.ship import GM_LOSS_WARNING

    out, label, loss = [], f"{model.family} model", model.gm_loss(params)
    if loss is not None and float(loss) > GM_LOSS_WARNING:
        fluid = "" if GM is None else f", fluid GM {GM * (1.0 - float(loss)):.3f} m of {GM:.3f} m"
        out.append(f"{label}: the absorber costs {100 * float(loss):.1f} % of GM (ΔGM/GM = μj/Q²{fluid}), more than "
                   f"{100 * GM_LOSS_WARNING:.0f} %: intact-stability criteria must hold with the tank's free-surface "
                   "effect")
    if unproven:
        out.append(f"{label}: the band peak of the {', '.join(unproven)} absorber{'s' if len(unproven) > 1 else ''} "
                   "is the best value evaluated; its proven upper bound does not close the bracket to 1e-9 "
                   "(see the certificate), so the reduction rests on a lower bound")
    if band[0] == band[1]:
        return out
    inside = model.certify(params, band, check=False).peak_R if inside is None else inside
    for a, b in ((WIDE_BAND[0], band[0]), (band[1], WIDE_BAND[1])):
        if a < b:
            if model.roll_below(params, (a, b), inside * (1.0 + 1e-6)):  # proven below: no certificate needed
                continue
            cert = model.certify(params, (a, b), check=False)
            if cert.peak_R > inside * (1.0 + 1e-6):
                period = "" if roll_period is None else f" (wave period {roll_period / cert.peak_eta:.3g} s)"
                out.append(f"{label}: outside the tuning band the roll reaches {math.degrees(cert.peak_R):.3g}° at "
                           f"η = {cert.peak_eta:.3f}{period}, above the in-band peak {math.degrees(inside):.3g}°: "
                           "widen the band, or tune for the rms roll over a wave spectrum "
                           f"({spelt(setting('objective', 'rms', _GOAL_RMS))})")
    return out


@dataclass
class RobustDesign:
    """One absorber for several rows (the result of :func:`design_robust`)."""

    mappings: list
    result: TuningResult
    rows: list  # per row: {"name", "Q", "kappa", "alpha", "physical", "warnings"}
    #: why the rows are not loading conditions of one hull (:func:`hull_difference`), or None
    different_hulls: str | None = None

    def to_dict(self) -> dict:
        """The tuning's fields, ``conditions`` (every row's design in physical terms) and
        ``different_hulls`` (None, or why one absorber does not suit these rows)."""
        return dict(**self.result.to_dict(), conditions=self.rows, different_hulls=self.different_hulls)


#: hull dimensions that loading conditions of one ship share (a relative difference beyond 1 %: other hulls)
HULL_DIMENSIONS = ("beam", "depth", "length_pp")
#: without a main dimension to compare, displacements more than this factor apart are taken for different
#: ships (a ship's loading conditions in a stability booklet span less; lightship to full load can span more)
LOADING_RANGE = 2.5


def hull_difference(mappings) -> str | None:
    """Why the rows are not loading conditions of one hull, or None: a main dimension that differs by more
    than 1 % between rows that give it (beam, depth, length_pp), a tank of another geometry, or, where no
    main dimension can be compared, displacements more than :data:`LOADING_RANGE` apart. A robust design
    shares one absorber (one height, one period) between them: for different ships it is one ship's
    absorber on the others."""
    def dims(m):
        v = m.vessel
        return {"beam": v.beam, "depth": v.depth, "length_pp": m.row.main_dimensions.get("length_pp")}

    compared = False
    for name in ("beam", "depth", "length_pp"):
        given = [(m, dims(m)[name]) for m in mappings if dims(m)[name] is not None]
        if len(given) < 2:
            continue
        compared = True
        (ref_m, ref), *others = given
        for m, value in others:
            if abs(value - ref) > 0.01 * max(abs(ref), 1e-9):
                return (f"{name} {ref:g} m in {ref_m.vessel.name!r} but {value:g} m in {m.vessel.name!r}: the rows "
                        "are different hulls, not loading conditions of one")
    first = mappings[0]
    for m in mappings[1:]:
        if (m.row.tank is None) != (first.row.tank is None) or (m.row.tank is not None and m.row.tank != first.row.tank):
            return f"{first.vessel.name!r} and {m.vessel.name!r} have different tanks"
    masses = [m.vessel.displacement for m in mappings]
    if not compared and max(masses) > LOADING_RANGE * min(masses):
        return (f"the displacements range from {min(masses) / 1e3:g} t to {max(masses) / 1e3:g} t, more than "
                f"{LOADING_RANGE:g}× apart: different ships, not loading conditions of one")
    return None


def design_robust(mappings: list[VesselMapping], spec: DesignSpec = DesignSpec()) -> RobustDesign:
    """One absorber for every row (loading conditions), with each row's physical design.

    Parameters
    ----------
    mappings : list of VesselMapping
        The rows (one absorber system).
    spec : DesignSpec
        The objective and band, the variables, the ranges that narrow the first row's design bounds
        (every row's hull and bound columns also apply), and the accepted GM loss in every condition
        (each row's gm_loss_max column also applies); a stroke limit, roll target and sea state do not
        apply to the robust design.

    Returns
    -------
    RobustDesign

    Raises
    ------
    ValueError
        If the rows have different systems, or no shared design fits every row's hull and bounds.
    """
    from .damping_design import linear_vary

    vary, band = spec.vary, spec.band
    losses = (vary is not None and "loss" in vary) or any(m.row.losses.any for m in mappings)
    # one absorber for every row: linear damping (κ stands in for a loss)
    r = tune_robust(mappings, spec.replace(vary=linear_vary(mappings[0], vary)))
    rows = []
    different = hull_difference(mappings)
    hulls = [f"robust design: {different}; one absorber at one height and period for all of them is one ship's "
             "absorber on the others: design each ship alone"] if different else []
    for m, p in zip(mappings, r.condition_params):
        physical = physical_design(m, p, band)
        quadratic = ["robust design: linear damping only; this row's quadratic damping (its loss columns) is designed "
                     "for the row alone, under 'damping as built'"] if losses else []
        rows.append(dict(name=m.vessel.name, Q=p.Q, kappa=p.kappa, alpha=getattr(p, "alpha", None),
                         physical=physical.to_dict(), warnings=hulls + design_warnings(m, p, band, physical) + quadratic))
    return RobustDesign(mappings=list(mappings), result=r, rows=rows, different_hulls=different)


@dataclass
class ParameterTuning:
    """A tuning from parameter values (no vessel), with its detuning table."""

    result: TuningResult
    detuning: list
    warnings: list = field(default_factory=list)  # see :func:`tuning_warnings`

    def to_dict(self) -> dict:
        return {**self.result.to_dict(), "detuning": self.detuning, "warnings": list(self.warnings)}

    def results(self) -> list:
        return [("", self.result)]


def parameter_bounds(model, spec: DesignSpec) -> Bounds:
    """The model's default design bounds narrowed by ``spec``'s ranges (parameter mode, no vessel)."""
    ranges = {"Q": spec.Q_range, "kappa": spec.kappa_range, "alpha": spec.alpha_range}
    bounds = default_bounds(model)
    return bounds.replace(**{k: v for k, v in ranges.items() if v is not None and k in bounds.names()})


def check_parameter_tuning(model, spec: DesignSpec, eps=None) -> None:
    """What a tuning from parameter values (no vessel) cannot take, refused before any work: a tank's
    fill, variables the model has not, an excitation ε ≤ 0 (``eps``, when known), a sea that is not an
    excitation spectrum in η, and a stroke limit in metres (parameter mode's is in units of l).

    Raises
    ------
    SpecError
        Naming the spec's field (the command line spells it as its option)."""
    vary = spec.vary if spec.vary is not None else model.default_vary
    if "fill" in vary:
        raise SpecError("fill is the knob of a tank as built: give a vessel file whose row has a tank "
                        "(the tank column and its dimensions)", field="vary")
    try:
        check_vary(model, vary)
    except SpecError as exc:  # named as the spec's variables
        raise SpecError(exc.reason, field="vary") from None
    if eps is not None and not eps > 0:
        raise SpecError(f"invalid value {eps:g}: tuning needs an excitation ε > 0 (with ε = 0 every design rolls 0°, "
                        "and there is nothing to reduce)", field="eps", owner="params")
    if spec.sea is not None and not isinstance(spec.sea, Excitation):
        raise SpecError(f"a tuning from parameter values takes an excitation spectrum in η "
                        f"(stabilizer.waves.Excitation), not a {type(spec.sea).__name__}: a vessel's sea state needs "
                        "its row", field="sea")
    if spec.stroke_max_m is not None:
        raise SpecError("a tuning from parameter values takes its stroke limit in units of l "
                        "(tune_parameters(..., stroke_max=r)), not metres", field="stroke_max_m")


def tune_parameters(model, params, spec: DesignSpec = DesignSpec(), *, stroke_max: float | None = None,
                    on_start=None) -> ParameterTuning:
    """Tune from parameter values (no vessel), as ``spec`` asks, from the start ``params``.

    The model's default bounds are narrowed by ``spec``'s ranges (:func:`parameter_bounds`);
    ``stroke_max`` is the stroke limit in units of l; ``spec.sea`` is the spectral objective's
    :class:`~stabilizer.waves.excitation.Excitation`; ``spec.gm_loss_max`` the accepted GM loss and
    ``spec.roll_max_deg`` the target of the least-mass search (with ``"mu"`` varied, :func:`least_mass`).

    Raises
    ------
    SpecError
        For settings that cannot apply (:func:`check_parameter_tuning`), naming the spec's field.
    """
    check_parameter_tuning(model, spec, params.eps)
    vary = spec.vary if spec.vary is not None else model.default_vary
    band = spec.band
    kwargs = dict(objective=spec.objective, band=band, bounds=parameter_bounds(model, spec), stroke_max=stroke_max,
                  starts=spec.starts, eta_star=spec.eta_star, gm_loss_max=spec.gm_loss_max,
                  excitations=None if spec.sea is None else [spec.sea], on_start=on_start)
    try:
        if "mu" in vary and spec.roll_max_deg is None and spec.gm_loss_max is None:
            raise SpecError(f"varying the absorber mass needs {setting('roll_max_deg')} or {setting('gm_loss_max')} "
                            "(more mass rolls less until the tank takes the vessel's GM)", field="vary")
        if "mu" in vary and spec.roll_max_deg is not None:
            result = least_mass(model, params, math.radians(spec.roll_max_deg), vary=vary, **kwargs)
        else:
            result = tune(model, params, vary=vary, **kwargs)
    except SpecError:
        raise
    except ValueError as exc:
        raise SpecError(str(exc)) from None
    unproven = () if result.certificate["certified"] else ("tuned",)
    return ParameterTuning(result, detuning(model, result.params, band),
                           tuning_warnings(model, result.params, band, unproven=unproven))


@dataclass
class DesignSet:
    """Every row's design, and the robust one (the result of :func:`design_rows`)."""

    objective: str
    band: tuple
    designs: list
    robust: RobustDesign | None = None
    seas: list | None = None  # each row's own sea state, when the rms objective used them
    failed: list = field(default_factory=list)  # RowFailure of each row whose computing failed

    def to_dict(self) -> dict:
        """``{"objective", "band", "vessels", "robust", "failed"}`` (the ``stabilizer tune VESSEL_FILE --json``
        contract); a failed row is ``{"name", "status": "failed", "message"}``."""
        rows = [d.to_dict() | ({"sea_state": self.seas[i].to_dict()} if self.seas else {})
                for i, d in enumerate(self.designs)]
        return {"objective": self.objective, "band": list(self.band), "vessels": rows,
                "robust": None if self.robust is None else self.robust.to_dict(),
                "failed": [f.to_dict() for f in self.failed]}

    def results(self) -> list:
        """(name, result) of every design (a TuningResult, or a :class:`RowFailure`), the robust one last."""
        return ([(d.name, d.result) for d in self.designs] + [(f.name, f) for f in self.failed]
                + ([("robust", self.robust.result)] if self.robust else []))


@dataclass(frozen=True)
class RowFailure:
    """A row whose computing failed (not its data): its name and why; status "failed"."""

    name: str
    message: str
    status: str = "failed"

    def to_dict(self) -> dict:
        return {"name": self.name, "status": self.status, "message": self.message}


def design_rows(mappings, spec: DesignSpec = DesignSpec(), *, robust=False, source="", progress=None, on_start=None,
                on_row=None) -> DesignSet:
    """:func:`design_vessel` for every row, and :func:`design_robust` over them if asked.

    ``spec.sea`` as for :func:`design_vessel` (None: each row's own sea state for the rms objective);
    ``on_row(done, total)`` is called as each row finishes (a progress bar).

    Raises
    ------
    OptionError
        Naming the row (of ``source``) whose tuning could not be set up.
    """
    from ..errors import OptionError

    say = progress or (lambda message: None)
    designs, failed = [], []
    for i, m in enumerate(mappings):
        say(f"tuning {m.vessel.name!r} ({i + 1}/{len(mappings)})")
        try:
            with memo_scope():  # the row's work, each piece once
                designs.append(design_vessel(m, spec, on_start=on_start))
        except SpecError as exc:  # a setting the row cannot be tuned with
            raise exc.within(f"{shown_path(source)}: vessel {m.vessel.name!r}") from None
        except ValueError as exc:  # the row's data cannot be tuned as asked: bad input
            raise OptionError(f"{shown_path(source)}: vessel {m.vessel.name!r}: {exc}") from None
        except Exception as exc:  # noqa: BLE001 - a failure in one row's computing is that row's alone
            failed.append(RowFailure(m.vessel.name, f"{type(exc).__name__}: {str(exc).strip() or 'no message'}"))
        if on_row is not None:
            on_row(i + 1, len(mappings))
    shared = None
    if robust:
        say(f"robust tuning over {len(mappings)} conditions")
        try:
            shared = design_robust(mappings, spec)
        except ValueError as exc:
            raise SpecError(f"{shown_path(source)}: {setting('robust')}: {exc}", owner="design_rows") from None
    own = [m.row.sea_state for m in mappings if m.vessel.name not in {f.name for f in failed}] \
        if spec.goal.spectral and spec.sea is None else None
    return DesignSet(spec.objective, spec.band, designs, shared, own, failed)
