"""A vessel in a sea state: roll statistics bare, with the tuned absorber, and pass/fail.

For each vessel row :func:`assess` gives short-term statistics for

* ``bare``: the absorber locked — in the paper's normalisation μ → 0 at the same ω0, κ0, ε;
* ``tuned``: the absorber tuned for this sea state (``rms`` objective), or the vessel's own
  Q and κ when the file gives both (absorber_period and absorber_damping_ratio);
* ``minimax``: the absorber tuned for regular waves (minimax over the band), for the
  comparison of the two tunings in the same sea.

System I and the TMD use linear spectral statistics (:mod:`stabilizer.irregular`); System II
is nonlinear, so its statistics come from Monte Carlo of the full equations (its tuned
absorber is the minimax one). ``monte_carlo`` > 0 adds Monte Carlo of the full equations for
every system, beside the linear answer; ``equivalent`` adds the equivalent (statistical)
linearisation of System I (:mod:`stabilizer.nonlinear.equivalent`), the fast approximation
of the full equations' statistics at large roll.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from .irregular import linear_variance, vessel_excitation
from .seaway import CRITERIA, RollStatistics, Seaway, rayleigh_exceedance, roll_statistics
from .tuning import tune
from .tuning.design import tune_vessel, vessel_bounds
from .vessel import VesselMapping

__all__ = ["assess", "assess_scatter", "Assessment", "criterion_value", "linearity"]


def criterion_value(criterion) -> tuple[str, float]:
    """(label, RMS limit in degrees) from a criterion name of :data:`CRITERIA` or a number."""
    if criterion is None:
        return "merchant ship", CRITERIA["merchant ship"]
    if isinstance(criterion, (int, float)):
        return f"{criterion:g}° (user)", float(criterion)
    key = str(criterion).strip().lower()
    if key in CRITERIA:
        return key, CRITERIA[key]
    try:
        value = float(key)
    except ValueError:
        raise ValueError(f"unknown criterion {criterion!r}: give an RMS limit in degrees or one of "
                         f"{', '.join(CRITERIA)}") from None
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"criterion {criterion!r} is invalid: an RMS roll limit must be > 0 degrees")
    return f"{value:g}° (user)", value


@dataclass
class Assessment:
    """Statistics of one vessel row in one sea state."""

    name: str
    system: str
    seaway: Seaway
    criterion: str
    cases: dict = field(default_factory=dict)  # "bare" / "tuned" / "minimax" -> RollStatistics
    designs: dict = field(default_factory=dict)  # the same -> {"Q", "kappa", "alpha", "source"}
    method: str = "linear"
    notes: list = field(default_factory=list)
    roll_moment: str = ""

    def to_dict(self) -> dict:
        return {"name": self.name, "system": self.system, "method": self.method, "criterion": self.criterion,
                "roll_moment": self.roll_moment, "sea_state": self.seaway.to_dict(),
                **{k: v.to_dict() for k, v in self.cases.items()}, "designs": self.designs, "notes": self.notes}


def _equivalent(params, excitation, mapping, duration_s, limit) -> dict:
    """Statistics of the equivalent linearisation of System I (σ, 2σ, MPM, pass), or why none."""
    from .nonlinear.equivalent import equivalent_linearisation

    el = equivalent_linearisation(params, excitation)
    out = {"converged": el.converged, "stable": el.stable, "iterations": el.iterations,
           "stiffness_factor": el.c}
    if not (el.converged and el.stable):
        return {**out, "sigma_roll_deg": None, "note": "no stable fixed point: the approximation breaks down here"}
    st = roll_statistics(el.sigma_phi, m2_rad=el.sigma_dphi**2, omega0=mapping.omega0, duration_s=duration_s,
                         criterion_deg=limit)
    return {**out, "sigma_roll_deg": st.sigma_roll_deg, "significant_roll_deg": st.significant_roll_deg,
            "mpm_roll_deg": st.mpm_roll_deg, "pass": st.passed}


def _stats(sigma, m2, mapping, duration_s, limit, angle, extra=None):
    s = roll_statistics(sigma, m2_rad=m2, omega0=mapping.omega0, duration_s=duration_s, criterion_deg=limit)
    more = dict(extra or {})
    if angle is not None:
        p1 = rayleigh_exceedance(s.sigma_roll_deg, angle)
        more.update(angle_deg=angle, p_exceed_per_cycle=p1, p_exceed_duration=1 - (1 - p1) ** s.cycles)
    return RollStatistics(s.sigma_roll_deg, s.significant_roll_deg, s.mpm_roll_deg, s.cycles,
                          s.zero_crossing_period, s.criterion_deg, s.passed, more)


def assess(mapping: VesselMapping, seaway: Seaway, *, criterion=None, duration_s=3 * 3600.0, angle=None,
           monte_carlo: int = 0, seed: int = 0, band=(0.8, 1.2), progress=None, equivalent: bool = False) -> Assessment:
    """Roll statistics of a vessel row in a sea state (see the module docstring)."""
    say = progress or (lambda message: None)
    label, limit = criterion_value(criterion)
    v = mapping.vessel
    excitation = vessel_excitation(mapping, seaway)
    out = Assessment(name=v.name, system=v.system, seaway=seaway, criterion=label, roll_moment=v.moment_source)
    base = mapping.params(kappa=mapping.kappa if mapping.kappa is not None else 0.1)
    designs = {"bare": (base.replace(mu=0.0), "absorber locked: μ → 0 at the same ω0, κ0, ε")}
    minimax = tune_vessel(mapping, band=band)
    designs["minimax"] = (minimax.params, f"tuned for regular waves (minimax over η {band[0]:g}–{band[1]:g})")
    linear = v.system != "II"
    if mapping.Q is not None and mapping.kappa is not None:
        designs["tuned"] = (base, "the vessel's own absorber (absorber_period, absorber_damping_ratio)")
    elif linear:
        say(f"rms tuning of {v.name!r}")
        bounds = vessel_bounds(mapping)
        if not bounds.alpha[0] <= base.alpha <= bounds.alpha[1]:
            from dataclasses import replace

            bounds = replace(bounds, alpha=(base.alpha, base.alpha))
        r = tune(v.system, base, objective="rms", vary=("Q", "kappa"), bounds=bounds, excitations=[excitation])
        designs["tuned"] = (r.params, f"tuned for this sea state (rms objective): {r.status}")
        if r.status != "optimal":
            out.notes.append(f"rms tuning: {r.status}: {r.message}")
    else:
        designs["tuned"] = (minimax.params, "System II: the minimax absorber (no linear rms tuning)")
        out.notes.append("System II is nonlinear: statistics from Monte Carlo of the full equations")
    use_mc = monte_carlo if linear else max(monte_carlo, 16)
    out.method = "linear" if linear and not monte_carlo else ("linear and Monte Carlo" if linear else "Monte Carlo")
    if equivalent and v.system == "I":
        out.method += " and equivalent linearisation"
    for case, (params, source) in designs.items():
        extra = {}
        if linear:
            s2 = linear_variance(v.system, params, excitation)
            m2 = linear_variance(v.system, params, excitation, moment=2)
            sigma = math.sqrt(s2)
            if equivalent and v.system == "I":
                extra["equivalent_linearisation"] = _equivalent(params, excitation, mapping, duration_s, limit)
        if use_mc:
            from .nonlinear.random import monte_carlo as run_mc

            say(f"Monte Carlo of the full equations: {v.name!r}, {case}")
            mc = run_mc(v.system, params, excitation, realisations=use_mc, seed=seed)
            extra["monte_carlo"] = {"sigma_roll_deg": math.degrees(mc.sigma_phi),
                                    "ci_low_deg": math.degrees(mc.ci_low), "ci_high_deg": math.degrees(mc.ci_high),
                                    "realisations": mc.realisations, "seed": mc.seed}
            if not linear:
                sigma = mc.sigma_phi
                # zero-crossing period from the simulated series: m2 = σ² (2π/Tz)²
                m2 = sigma**2 * (2 * math.pi / mc.zero_crossing_period) ** 2
        out.cases[case] = _stats(sigma, m2, mapping, duration_s, limit, angle, extra)
        out.designs[case] = ({"Q": None, "kappa": None, "alpha": None, "source": source} if case == "bare" else
                             {"Q": params.Q, "kappa": params.kappa, "alpha": params.alpha, "source": source})
    return out


def linearity(mapping: VesselMapping, spectrum: str, tp: float, heights, *, gamma=3.3, realisations=32, seed=0,
              duration=8000.0, progress=None) -> list[dict]:
    """Linear spectral σ against Monte Carlo of the full equations as Hs grows (System I/TMD).

    For the bare vessel and for the minimax-tuned absorber: σ_lin, σ_MC with its 95 % interval
    and standard error, their relative difference, and ``consistent``: the difference is within
    three standard errors (the Monte Carlo cannot tell them apart). The same for the equivalent
    (statistical) linearisation of System I (:mod:`stabilizer.nonlinear.equivalent`):
    ``sigma_equivalent_deg`` (None where it has no stable fixed point), its difference from the
    Monte Carlo and ``equivalent_consistent``. Every Hs uses its own seed.
    """
    from .nonlinear.equivalent import equivalent_linearisation
    from .nonlinear.random import monte_carlo as run_mc

    say = progress or (lambda message: None)
    if mapping.system == "II":
        raise ValueError("the linearity check compares with linear statistics, which System II has not")
    tuned = tune_vessel(mapping).params
    rows = []
    for hs in heights:
        seaway = Seaway(spectrum, hs, tp, gamma)
        excitation = vessel_excitation(mapping, seaway)
        for case, params in (("bare", tuned.replace(mu=0.0)), ("tuned", tuned)):
            say(f"Hs = {hs:g} m, {case}")
            lin = math.degrees(math.sqrt(linear_variance(mapping.system, params, excitation)))
            if mapping.system == "I":
                el = equivalent_linearisation(params, excitation)
                equivalent = math.degrees(el.sigma_phi) if el.converged and el.stable else None
            else:
                equivalent = lin  # the TMD model is linear: its equivalent linearisation is itself
            mc = run_mc(mapping.system, params, excitation, realisations=realisations, seed=seed + len(rows),
                        duration=duration)
            lo, hi, mid, se = (math.degrees(v) for v in (mc.ci_low, mc.ci_high, mc.sigma_phi, mc.standard_error))
            rows.append({"hs": hs, "case": case, "sigma_linear_deg": lin, "sigma_mc_deg": mid, "ci_low_deg": lo,
                         "ci_high_deg": hi, "standard_error_deg": se, "difference_pct": 100 * (mid / lin - 1),
                         "consistent": abs(mid - lin) <= 3 * se, "max_roll_deg": math.degrees(mc.max_phi),
                         "sigma_equivalent_deg": equivalent,
                         "equivalent_difference_pct": None if equivalent is None else 100 * (mid / equivalent - 1),
                         "equivalent_consistent": None if equivalent is None else abs(mid - equivalent) <= 3 * se})
    return rows


def assess_scatter(mapping: VesselMapping, scatter, *, criterion=None, duration_s=3 * 3600.0, band=(0.8, 1.2),
                   progress=None) -> dict:
    """A vessel over a scatter diagram: one absorber tuned for the whole diagram (rms, the
    probability-weighted mean σ), judged in every sea state against the criterion.

    Linear models only. Returns a JSON-ready dict with one record per sea state and the
    probability-weighted summary (mean σ and probability of passing) per case.
    """
    from dataclasses import replace

    say = progress or (lambda message: None)
    v = mapping.vessel
    if v.system == "II":
        raise ValueError("a scatter diagram needs linear statistics; System II has none (use one sea state)")
    label, limit = criterion_value(criterion)
    excitations = [vessel_excitation(mapping, s) for s in scatter.seaways]
    base = mapping.params(kappa=mapping.kappa if mapping.kappa is not None else 0.1)
    bounds = vessel_bounds(mapping)
    if not bounds.alpha[0] <= base.alpha <= bounds.alpha[1]:
        bounds = replace(bounds, alpha=(base.alpha, base.alpha))
    say(f"rms tuning of {v.name!r} over {len(excitations)} sea states")
    rms = tune(v.system, base, objective="rms", vary=("Q", "kappa"), bounds=bounds,
               excitations=list(zip(excitations, scatter.probabilities)))
    minimax = tune_vessel(mapping, band=band)
    designs = {"bare": base.replace(mu=0.0), "tuned": rms.params, "minimax": minimax.params}
    states = []
    summary = {c: {"mean_sigma_deg": 0.0, "p_pass": 0.0} for c in designs}
    for seaway, ex, prob in zip(scatter.seaways, excitations, scatter.probabilities):
        rec = {"hs": seaway.hs, "tp": seaway.tp, "probability": prob}
        for case, params in designs.items():
            sigma = math.sqrt(linear_variance(v.system, params, ex))
            m2 = linear_variance(v.system, params, ex, moment=2)
            st = _stats(sigma, m2, mapping, duration_s, limit, None)
            rec[case] = st.to_dict()
            summary[case]["mean_sigma_deg"] += prob * st.sigma_roll_deg
            summary[case]["p_pass"] += prob * (1.0 if st.passed else 0.0)
        states.append(rec)
    return {"name": v.name, "system": v.system, "criterion": label, "roll_moment": v.moment_source,
            "sea_states": states, "summary": summary,
            "designs": {"tuned": {"Q": rms.params.Q, "kappa": rms.params.kappa, "status": rms.status},
                        "minimax": {"Q": minimax.params.Q, "kappa": minimax.params.kappa}}}
