"""Tuning a vessel's absorber and expressing the result as a buildable design.

* :func:`tune_vessel` tunes one vessel row: the absorber's position is bounded by the
  hull (keel to depth, or to KM), its stroke by the ``stroke_max`` column.
* :func:`tune_robust` tunes one absorber for several loading conditions (rows): the
  absorber's natural period T_a, damping coefficient b and height KG_B are shared, so
  each row sees Q_i = T0_i/T_a, κ_i = b/(m_i ω0_i), α_i = (KG_i − KG_B)/GM_i; the worst
  condition is minimised.
* :func:`physical_design` maps a tuned row back to seconds, kN·s/m, metres and degrees
  (paper Section 3 scales): T_a = T0/Q, b = κ m ω0, ζ_a = κ/(2Q), KG_B = KG − α·GM,
  stroke u = r·GM, roll R in degrees, and the reductions against the bare vessel and
  against a reference absorber.
* :func:`detuning` gives the certified peak with Q off by ±2 %, ±5 % and κ by ±20 %.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from ..params import Params
from ..systems import get_system
from ..vessel import BOUND_FIELDS, NOMINAL_Q, VesselMapping
from .certify import certify
from .nlp import Condition
from .optimise import Bounds, TuningResult, default_bounds, tune

__all__ = ["tune_vessel", "tune_robust", "physical_design", "detuning", "PhysicalDesign",
           "vessel_bounds", "reference_params", "DETUNING"]

#: default starting absorber damping when the vessel data give none
KAPPA_START = 0.1

#: the detuning cases reported: (label, factor on Q, factor on κ)
DETUNING = (("Q −5 %", 0.95, 1.0), ("Q −2 %", 0.98, 1.0), ("tuned", 1.0, 1.0), ("Q +2 %", 1.02, 1.0),
            ("Q +5 %", 1.05, 1.0), ("κ −20 %", 1.0, 0.8), ("κ +20 %", 1.0, 1.2))


def reference_params(mapping: VesselMapping, kappa: float | None = None) -> Params:
    """The vessel's own absorber: Q and κ from its data, else the paper's tuning rule
    Q = 1 (System I, TMD) or 2 (System II) and the given κ (default :data:`KAPPA_START`)."""
    v = mapping.vessel
    k = kappa if kappa is not None else KAPPA_START
    return mapping.params(Q=mapping.Q if mapping.Q is not None else NOMINAL_Q[v.system],
                          kappa=mapping.kappa if mapping.kappa is not None else k)


def vessel_bounds(mapping: VesselMapping, Q_range=None, kappa_range=None, alpha_range=None) -> Bounds:
    """Design bounds for a vessel: the system's defaults, narrowed by the row's bound
    columns (``Q_min`` … ``alpha_max``) and by the given ranges, with α limited to positions
    inside the hull.

    Raises
    ------
    ValueError
        If the row's bounds and the given ranges leave nothing to choose from.
    """
    v = mapping.vessel
    base = default_bounds(get_system(mapping.system))
    lo, hi = v.alpha_range()
    # keep the locked system's restoring moment positive: 1 + μ(1+α) > 0
    lo = max(lo, -1.0 - 0.99 / mapping.mu) if mapping.mu > 0 else lo
    ranges = {"Q": list(Q_range or base.Q), "kappa": list(kappa_range or base.kappa), "alpha": [lo, hi]}
    if alpha_range is not None:
        ranges["alpha"] = [max(lo, alpha_range[0]), min(hi, alpha_range[1])]
    for name, (var, side) in BOUND_FIELDS.items():
        value = getattr(v, name)
        if value is not None:
            ranges[var][side] = max(ranges[var][side], value) if side == 0 else min(ranges[var][side], value)
    for var, (a, b) in ranges.items():
        if not a <= b:
            raise ValueError(f"no {var} satisfies both the vessel's bound columns ({var}_min, {var}_max) and "
                             f"the requested range: they leave [{a:g}, {b:g}]")
    return Bounds(Q=tuple(ranges["Q"]), kappa=tuple(ranges["kappa"]), alpha=tuple(ranges["alpha"]))


def tune_vessel(mapping: VesselMapping, *, objective="minimax", band=(0.8, 1.2), vary=("Q", "kappa"),
                Q_range=None, kappa_range=None, alpha_range=None, stroke_max_m: float | None = None,
                eta_star=None, starts=4, excitations=None) -> TuningResult:
    """Tune one vessel row (see the module docstring for the bounds); ``excitations`` for rms."""
    v = mapping.vessel
    start = reference_params(mapping)
    limit = stroke_max_m if stroke_max_m is not None else v.stroke_max
    bounds = vessel_bounds(mapping, Q_range, kappa_range, alpha_range)
    for name in ("Q", "kappa", "alpha"):  # a fixed value is the vessel's own, whatever the bounds
        value = getattr(start, name)
        if name not in vary and not getattr(bounds, name)[0] <= value <= getattr(bounds, name)[1]:
            bounds = replace(bounds, **{name: (value, value)})
    if objective == "rms":
        limit = None  # the rms objective takes no stroke limit
    return tune(mapping.system, start, objective=objective, band=band, vary=vary, bounds=bounds,
                stroke_max=None if limit is None else limit / mapping.GM, eta_star=eta_star, starts=starts,
                excitations=excitations)


def robust_conditions(mappings: list[VesselMapping]) -> list[Condition]:
    """The loading conditions of one shared absorber, relative to the first row."""
    ref = mappings[0]
    v0 = ref.vessel
    out = []
    for m in mappings:
        v = m.vessel
        stroke = v.stroke_max / m.GM if v.stroke_max is not None else math.inf
        out.append(Condition(
            eps=m.eps, mu=m.mu, kappa0=m.kappa0,
            sQ=v.roll_period / v0.roll_period,  # T_a shared: Q_i = T0_i/T_a
            sK=(v0.absorber_mass * ref.omega0) / (v.absorber_mass * m.omega0),  # b shared
            aA=(v.KG - v0.KG) / m.GM, bA=ref.GM / m.GM,  # KG_B shared
            stroke=stroke,
        ))
    return out


def tune_robust(mappings: list[VesselMapping], *, objective="minimax", band=(0.8, 1.2), vary=("Q", "kappa"),
                Q_range=None, kappa_range=None, alpha_range=None, eta_star=None, starts=4) -> TuningResult:
    """One absorber for every loading condition: minimise the worst condition.

    The design variables are those of the first row; ``result.condition_params`` holds
    each row's parameters. Every row's bound columns (``Q_min`` … ``alpha_max``) and hull
    hold for that row's own Q, κ and α.
    """
    systems = {m.system for m in mappings}
    if len(systems) > 1:
        raise ValueError(f"robust tuning needs one absorber system; the rows have {sorted(systems)}")
    conditions = robust_conditions(mappings)
    bounds = vessel_bounds(mappings[0], Q_range, kappa_range, alpha_range)
    # α of the first row such that every row's absorber is inside its hull
    lo, hi = bounds.alpha
    for m, c in zip(mappings, conditions):
        a, b = m.vessel.alpha_range()
        lo, hi = max(lo, (a - c.aA) / c.bA), min(hi, (b - c.aA) / c.bA)
    if lo > hi:
        raise ValueError("no absorber height fits inside the hull of every loading condition")
    start = reference_params(mappings[0])
    bounds = replace(bounds, alpha=(lo, hi))
    bounds = _shared_bounds(bounds, mappings, conditions)
    if "alpha" not in vary and not lo <= start.alpha <= hi:
        raise ValueError(f"the absorber height of row {mappings[0].vessel.name!r} is outside the hull or the "
                         "alpha bounds of another loading condition; vary alpha or move the absorber")
    return tune(mappings[0].system, start, objective=objective, band=band, vary=vary, bounds=bounds,
                conditions=conditions, eta_star=eta_star, starts=starts)


def _shared_bounds(bounds: Bounds, mappings, conditions) -> Bounds:
    """Narrow the first row's bounds by every other row's bound columns (``Q_min`` …), each
    mapped to the shared absorber through its condition: Q_i = sQ_i·Q, κ_i = sκ_i·κ,
    α_i = aα_i + bα_i·α (all scale factors positive).

    Raises
    ------
    ValueError
        Naming the rows whose bounds leave nothing to choose from.
    """
    ranges = {"Q": list(bounds.Q), "kappa": list(bounds.kappa), "alpha": list(bounds.alpha)}
    binding = {"Q": ["the first row"], "kappa": ["the first row"], "alpha": ["the first row"]}
    for m, c in list(zip(mappings, conditions))[1:]:
        to_shared = {"Q": lambda x: x / c.sQ, "kappa": lambda x: x / c.sK, "alpha": lambda x: (x - c.aA) / c.bA}
        for name, (var, side) in BOUND_FIELDS.items():
            value = getattr(m.vessel, name)
            if value is None:
                continue
            shared = to_shared[var](value)
            if (side == 0 and shared > ranges[var][0]) or (side == 1 and shared < ranges[var][1]):
                ranges[var][side] = shared
                binding[var].append(f"{m.vessel.name!r} ({name} = {value:g})")
    for var, (a, b) in ranges.items():
        if not a <= b:
            raise ValueError(f"no shared {var} satisfies every loading condition's bounds (of "
                             f"{', '.join(binding[var])}): they leave [{a:.4g}, {b:.4g}] in the first row's terms")
    return Bounds(Q=tuple(ranges["Q"]), kappa=tuple(ranges["kappa"]), alpha=tuple(ranges["alpha"]))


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
        For System I rows with a ``beam``: a U-tube tank that gives T_a with the absorber mass
        (:func:`stabilizer.utank.size_u_tube`), the reservoir level change at the worst
        frequency and over the band [m], and whether a reservoir would run dry; or the reason
        no such tank exists (``error``).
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

    def to_dict(self) -> dict:
        return {k: getattr(self, k) for k in self.__dataclass_fields__}


def physical_design(mapping: VesselMapping, params: Params, band) -> PhysicalDesign:
    """The tuned design ``params`` of vessel ``mapping`` in physical units."""
    v = mapping.vessel
    model = get_system(v.system)
    cert = certify(model, params, band)
    br = model.harmonic_balance(params, [cert.peak_eta])
    k = int(np.nanargmax(br.R[0]))
    stroke = float(br.r[0, k]) * mapping.GM
    bare = certify(model, params.replace(mu=0.0), band).peak_R
    ref = reference_params(mapping, kappa=params.kappa)
    ref_peak = certify(model, ref, band).peak_R
    linear = v.system != "II"
    H = v.wave_height
    return PhysicalDesign(
        name=v.name, system=v.system, wave_height=H, worst_eta=cert.peak_eta,
        worst_period=v.roll_period / cert.peak_eta,
        T_a=v.roll_period / params.Q, damping=params.kappa * v.absorber_mass * mapping.omega0 / 1e3,
        zeta_a=params.kappa / (2.0 * params.Q), KG_B=v.KG - params.alpha * mapping.GM,
        stroke=stroke, stroke_per_m=stroke / H if linear else None, stroke_max=cert.stroke_r * mapping.GM,
        roll_deg=math.degrees(cert.peak_R), roll_deg_per_m=math.degrees(cert.peak_R) / H if linear else None,
        bare_roll_deg=math.degrees(bare), reference_roll_deg=math.degrees(ref_peak),
        reduction_bare=100.0 * (1.0 - cert.peak_R / bare),
        reduction_reference=100.0 * (1.0 - cert.peak_R / ref_peak),
        reference={"Q": ref.Q, "kappa": ref.kappa,
                   "source": "vessel data" if mapping.Q is not None else
                   f"the paper's rule Q = {NOMINAL_Q[v.system]:g} with the tuned κ"
                   + ("" if mapping.kappa is None else " (κ from the data)")},
        u_tube=_u_tube(v, v.roll_period / params.Q, stroke, cert.stroke_r * mapping.GM),
    )


def _u_tube(v, T_a, stroke, stroke_max) -> dict | None:
    """The U-tube of a System I row with a beam (see :class:`PhysicalDesign`)."""
    if v.system != "I" or v.beam is None:
        return None
    from ..utank import size_u_tube

    try:
        tank = size_u_tube(T_a, v.absorber_mass, v.beam)
    except ValueError as exc:
        return {"error": str(exc)}
    level, level_max = tank.level(stroke), tank.level(stroke_max)
    return {**tank.to_dict(), "level": level, "level_max": level_max, "runs_dry": level_max >= tank.h_r}


def detuning(system, params: Params, band) -> list[dict]:
    """Certified peak R with Q off by ±2 %, ±5 % and κ off by ±20 % (see :data:`DETUNING`)."""
    model = get_system(system) if isinstance(system, str) else system
    tuned = certify(model, params, band).peak_R
    rows = []
    for label, fq, fk in DETUNING:
        p = params.replace(Q=params.Q * fq, kappa=params.kappa * fk)
        cert = certify(model, p, band)
        rows.append({"case": label, "Q": p.Q, "kappa": p.kappa, "peak_R": cert.peak_R, "peak_eta": cert.peak_eta,
                     "change_pct": 100.0 * (cert.peak_R / tuned - 1.0)})
    return rows
