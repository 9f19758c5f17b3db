"""Tuning of the absorber's design variables: multi-start IPOPT, exchange refinement, certification.

:func:`tune` solves the problem of :mod:`stabilizer.analysis.tuning.nlp` from several starts,
keeps the best, then certifies it over the continuous band (the model's certificate route).
Where the certified peak (or stroke) exceeds what the grid saw, the problem's spare band
points ("slots") are moved to the certified local maxima and the problem is re-solved, warm
started — an exchange method — until the certificate matches the objective.

``status`` is "optimal" only when IPOPT reported success *and* the certificate matches
the objective (and the stroke limit) to ``rtol``; otherwise it says what happened.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
from scipy.optimize import OptimizeResult

from ...models.base import Model
from ...models.registry import get_model
from ...records import json_ready
from .nlp import Condition, get_nlp
from .objectives import get_objective

__all__ = ["tune", "TuningResult", "default_bounds", "Bounds"]

#: IPOPT statuses that count as converged
_CONVERGED = ("Solve_Succeeded",)
_ACCEPTABLE = ("Solved_To_Acceptable_Level",)

#: movable band points of the minimax NLP (the exchange method's active set)
N_SLOTS = 16


class Bounds:
    """Bounds of design variables: name → (lower, upper), e.g. ``Bounds(Q=(0.5, 1.5), kappa=(1e-3, 2))``."""

    __slots__ = ("_ranges",)

    def __init__(self, **ranges):
        object.__setattr__(self, "_ranges", {k: (float(v[0]), float(v[1])) for k, v in ranges.items()})

    def __getattr__(self, name):
        try:
            return self._ranges[name]
        except KeyError:
            raise AttributeError(name) from None

    def __setattr__(self, name, value):
        raise AttributeError("Bounds are immutable; use replace()")

    def __eq__(self, other):
        return isinstance(other, Bounds) and self._ranges == other._ranges

    def __repr__(self):
        return "Bounds(" + ", ".join(f"{k}={v}" for k, v in self._ranges.items()) + ")"

    def names(self) -> tuple:
        return tuple(self._ranges)

    def items(self):
        return self._ranges.items()

    def replace(self, **changes) -> "Bounds":
        """A copy with some ranges changed."""
        return Bounds(**{**self._ranges, **changes})

    def as_arrays(self, names):
        """(lower, upper) arrays in the order of ``names``."""
        lo = np.array([self._ranges[n][0] for n in names], dtype=float)
        hi = np.array([self._ranges[n][1] for n in names], dtype=float)
        return lo, hi


def default_bounds(model: Model | str) -> Bounds:
    """The model's default design bounds (System I and TMD: Q ∈ [0.5, 1.5], System II:
    Q ∈ [1, 3]; κ ∈ [1e-3, 2], α ∈ [−0.9, 4])."""
    return Bounds(**get_model(model).bounds)


class TuningResult(OptimizeResult):
    """The result of :func:`tune` (a scipy ``OptimizeResult``: a dict with attributes).

    Keys: ``system``, ``model`` (the model's family), ``objective``, ``vary``, ``band``,
    ``params`` (the tuned parameters of the reference condition), one key per design
    variable (``Q``, ``kappa``, ``alpha``), ``design`` (the same as a dict), ``value``
    (objective, in units of R — or ∫R²dη for h2), ``peak_R``, ``peak_eta`` (on the grid),
    ``certified_peak_R``, ``certified_peak_eta`` (continuous band, worst condition),
    ``certified_value`` (the objective recomputed independently of the grid), ``stroke_r``
    (certified max r), ``status``, ``success``, ``iterations``, ``message``,
    ``ipopt_status``, ``starts`` (per start), ``refinements``, ``conditions``,
    ``certificates`` (per condition), ``model_object``.

    Immutable: a result is not changed after it is returned (item assignment, attribute assignment,
    deletion and the dict's mutating methods raise ``TypeError``). A later step that revises it (a
    tank's GM check, the design as built) makes a new result with :meth:`derive`, which holds the one
    it came from (``derived_from``).
    """

    def _refuse(self, *args, **kwargs):
        raise TypeError("a TuningResult is immutable: make a revised one with .derive(...)")

    __setitem__ = __delitem__ = __setattr__ = __delattr__ = _refuse
    update = pop = popitem = setdefault = clear = __ior__ = _refuse

    def __reduce__(self):  # pickled as its items (unpickling must not go through __setitem__)
        return type(self), (dict(self),)

    def __copy__(self):
        return type(self)(dict(self))

    def derive(self, **changes) -> "TuningResult":
        """A new result with ``changes``, holding this one as ``derived_from`` (``success`` follows a
        changed ``status``: only "optimal" is a success)."""
        if "status" in changes and "success" not in changes:
            changes["success"] = changes["status"] == "optimal"
        return type(self)({**self, **changes, "derived_from": self})

    def to_dict(self) -> dict:
        """The JSON contract of ``stabilizer tune``."""
        keys = ("system", "model", "objective", *self.design, "value", "peak_R", "peak_eta", "certified_peak_R",
                "status", "iterations", "message")
        out = {k: json_ready(self[k]) for k in keys}
        out.update(certified_peak_eta=self.certified_peak_eta, certified_value=self.certified_value,
                   certificate=json_ready(self.certificate),
                   stroke_r=json_ready(self.stroke_r), gm_loss=json_ready(self.get("gm_loss")), vary=list(self.vary), band=list(self.band),
                   ipopt_status=self.ipopt_status, refinements=self.refinements, starts=len(self.starts))
        if "mass_search" in self:
            out["mass_search"] = json_ready(self["mass_search"])
        # tanks: what a level limit needs, the level in a sea state, one geometry's shared damping and fills
        for key in ("least_height", "sea_level", "fill_search", "damping_ratio", "fills", "search"):
            if key in self:
                out[key] = json_ready(self[key])
        return out

    def to_frame(self):
        """A one-row pandas DataFrame of the design and its figures."""
        import pandas as pd

        return pd.DataFrame([self.to_dict()])

    def response(self, eta, condition: int = 0):
        """The tuned design's :class:`~stabilizer.analysis.response.FrequencyResponse` at ``eta``."""
        from ..response import frequency_response

        return frequency_response(self.model_object, self.condition_params[condition], eta)

    def bare_response(self, eta, condition: int = 0):
        """The same for the bare vessel (absorber locked)."""
        from ..response import frequency_response

        model = self.model_object
        return frequency_response(model, model.bare(self.condition_params[condition]), eta)

    def plot(self, ax=None, **kwargs):
        """R(η) of the tuned design and of the bare pendulum; see :mod:`stabilizer.output.plotting`."""
        from ...output.plotting import plot_tuning

        return plot_tuning(self, ax=ax, **kwargs)


class _Problem:
    """The pieces one tuning run shares: model, objective, conditions, bounds, band points, NLPs."""

    def __init__(self, model, objective, band, eta_star, conditions, lbz, ubz, z_ref, n_nodes, excitations=None):
        self.model, self.objective, self.band, self.eta_star = model, objective, band, eta_star
        self.conditions, self.lbz, self.ubz = conditions, lbz, ubz
        self.design = tuple(model.design)
        self.k = len(conditions)
        self.has_stroke = any(c.limited for c in conditions)
        kinds = {type(c.link) for c in conditions if c.link is not None}
        if len(kinds) > 1 or (kinds and any(c.link is None for c in conditions)):
            raise ValueError("the conditions of one tuning need one kind of design link (one tank type)")
        self.link = kinds.pop() if kinds else None
        self.has_gm = any(math.isfinite(c.gm_loss) for c in conditions)
        n_slots = N_SLOTS if objective.slots(self.has_stroke) else 0
        fixed, fixed_w = objective.fixed_points(band, eta_star, n_nodes, self.has_stroke)
        self.n_fixed, self.n_slots = fixed.size, n_slots
        # slots start spread over the band, ends included (band-edge maxima are not stationary)
        spread = np.linspace(band[0], band[1], n_slots) if n_slots else np.array([])
        self.eta = np.repeat(np.concatenate([fixed, spread])[:, None], self.k, axis=1)
        self.weight = np.concatenate([objective.weights(np.asarray(fixed_w, float), fixed, excitations, self.k),
                                      np.zeros((n_slots, self.k))], axis=0)
        self.excitations = excitations
        cps = self.cps(z_ref)
        self.scale = objective.bare_scale(model, cps, conditions, band, eta_star, excitations)

    def nlp(self, n_peaks=0):
        return get_nlp(self.model, self.objective, self.eta.shape[0], self.k, self.has_stroke, n_peaks, self.has_gm,
                       self.link)

    def stroke_limits(self, z):
        """Each condition's stroke limit at design z (its own and its link's)."""
        values = dict(zip(self.design, (float(v) for v in z)))
        return [c.stroke_limit(values) for c in self.conditions]

    def cps(self, z):
        values = dict(zip(self.design, (float(v) for v in z)))
        return [c.params(self.model, values) for c in self.conditions]

    def x0(self, nlp, z, p_vec, peaks):
        x0 = nlp.initial_x(z, 1.0, self.cps(z), self.eta, peaks)
        x0[len(self.design)] = max(nlp.epigraph_level(x0, p_vec), 1e-12)
        return x0

    def place_slots(self, z, certs):
        """Move the slots to the design's continuous local maxima (keeping the band ends)."""
        if not self.n_slots:
            return
        rows = np.arange(self.n_fixed, self.n_fixed + self.n_slots)
        for i, (cert, cond, p) in enumerate(zip(certs, self.conditions, self.cps(z))):
            wanted = [self.band[0], self.band[1]]
            if self.objective.peaks:
                wanted += list(cert.local_maxima) + [cert.peak_eta]
            if cond.limited:
                wanted += list(cert.stroke_maxima) + [cert.stroke_eta]
            wanted = _unique(wanted)[: self.n_slots]
            old = self.eta[rows, i]
            keep = [e for e in old[np.argsort(-self.model.largest_response(p, old)[0])]
                    if all(abs(e - w) > 1e-9 for w in wanted)]
            chosen = (wanted + keep)[: self.n_slots]
            if len(chosen) < self.n_slots:  # old slots that repeated a wanted point: spread the rest over the band
                spare = [e for e in np.linspace(self.band[0], self.band[1], 2 * self.n_slots + 1)
                         if all(abs(e - c) > 1e-9 for c in chosen)]
                chosen += spare[: self.n_slots - len(chosen)]
            self.eta[rows, i] = np.array(chosen)

    def solve(self, z, peaks=None):
        """Solve from design z; ``peaks`` (m × k) are initial peak points, or None.

        Returns (design, IPOPT status, iterations, final peak points or None).
        """
        nlp = self.nlp(0 if peaks is None else peaks.shape[0])
        p_vec = nlp.pack_parameters(self.conditions, self.eta, self.weight, self.scale)
        x, stats = nlp.solve(self.x0(nlp, z, p_vec, peaks), p_vec, self.lbz, self.ubz, self.band)
        z_new = np.clip(x[: len(self.design)], self.lbz, self.ubz)  # IPOPT relaxes bounds by ~1e-8
        peaks_new = None if peaks is None else nlp.peak_values(x)
        return z_new, stats["return_status"], int(stats["iter_count"]), peaks_new

    def value(self, z, peaks=None):
        """The NLP's objective at z from the numeric models (its points: fixed and peaks)."""
        cps = self.cps(z)
        value = self.objective.value(self.model, cps, self.eta, self.weight, self.eta_star,
                                     [c.weight for c in self.conditions])
        if peaks is not None:
            for i, p in enumerate(cps):
                value = max(value, float(np.max(self.model.largest_response(p, peaks[:, i])[0])))
        return value

    def certify(self, z):
        cps = self.cps(z)
        certs = [self.model.certify(cp, self.band) for cp in cps]
        value = self.objective.certified(self.model, cps, certs, self.band, self.eta_star, self.conditions,
                                         self.excitations)
        return cps, certs, value


_PRIMES = (2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71, 73, 79, 83, 89, 97)


def halton(n: int, d: int) -> np.ndarray:
    """The first ``n`` points (n × d) of the unscrambled Halton sequence in [0, 1)^d, from 0: the
    radical inverse of the index in the first d prime bases (Halton 1960). Equal to
    ``scipy.stats.qmc.Halton(d, scramble=False).random(n)``, without importing scipy.stats
    (a quarter of a second of a cold start)."""
    if d > len(_PRIMES):
        raise ValueError(f"halton: at most {len(_PRIMES)} dimensions, got {d}")
    out = np.zeros((n, d))
    for j, base in enumerate(_PRIMES[:d]):
        for i in range(n):
            f, k, x = 1.0, i, 0.0
            while k:
                f /= base
                x += f * (k % base)
                k //= base
            out[i, j] = x
    return out


def _starts(model, params, design, free, lo, hi, n_starts):
    """Start points: the model's own start (the paper's or Den Hartog's tuning) first, then a
    Halton sample of the free variables (κ on a log scale: its useful range spans decades)."""
    z_fixed = np.clip([getattr(params, name) for name in design], lo, hi)
    first = z_fixed.copy()
    clipped = params.replace(**dict(zip(design, (float(v) for v in z_fixed))))
    for name, value in model.start(clipped).items():
        if name in design:
            first[design.index(name)] = value
    first = np.where(free, np.clip(first, lo, hi), z_fixed)
    starts = [first]
    if n_starts > 1 and free.any():
        idx = np.flatnonzero(free)
        for u in halton(n_starts, idx.size)[1:]:
            z = z_fixed.copy()
            for j, var in enumerate(idx):
                if design[var] == "kappa":
                    klo, khi = max(lo[var], 1e-6), hi[var]
                    z[var] = math.exp(math.log(klo) + u[j] * (math.log(khi) - math.log(klo)))
                else:
                    z[var] = lo[var] + u[j] * (hi[var] - lo[var])
            starts.append(z)
    return starts


def _peak_points(certs):
    """Initial peak points (m × k): each condition's m highest interior local maxima."""
    maxima = [sorted(c.local_maxima) for c in certs]
    m = min(min(len(v) for v in maxima), 4)
    if m == 0:
        return None
    chosen = []
    for cert, values in zip(certs, maxima):
        # the m maxima nearest the global peak first (they set the objective)
        ranked = sorted(values, key=lambda e: abs(e - cert.peak_eta))[:m]
        chosen.append(sorted(ranked))
    return np.array(chosen).T


def _quick_certificate(model, p, band):
    """The certificate used inside the refinement loop (linear models: the proof without the
    dense-sampling check route)."""
    return model.certify(p, band, check=False)


def _refine(problem: _Problem, z, rtol, max_refine):
    """Refine a design (peak points, exchange) until its certificate matches the objective.

    Returns (design, IPOPT status, iterations, refinements, objective value).
    """
    status, iterations, refinements = "Solve_Succeeded", 0, 0
    peaks_now = None
    if not problem.objective.peaks:  # one polish at the new scale, kept if it converged
        z_try, status_try, iterations, _ = problem.solve(z)
        if status_try in _CONVERGED:
            z, status = z_try, status_try
    value = problem.value(z)
    for _ in range(max_refine):
        certs = [_quick_certificate(problem.model, p, problem.band) for p in problem.cps(z)]
        peak = max(c.peak_R for c in certs)
        need_R = problem.objective.peaks and peak > value * (1 + rtol)
        need_r = any(c.stroke_r > limit * (1 + rtol) for c, limit in zip(certs, problem.stroke_limits(z)))
        if not (need_R or need_r):
            break
        problem.place_slots(z, certs)
        peaks = _peak_points(certs) if problem.objective.peaks else None
        z_try, status_try, it, peaks_try = problem.solve(z, peaks)
        iterations += it
        if peaks is not None and status_try not in _CONVERGED + _ACCEPTABLE:
            z_try, status_try, it, peaks_try = problem.solve(z)  # fall back to the slots alone
            iterations += it
        z, status, peaks_now = z_try, status_try, peaks_try
        value = problem.value(z, peaks_now)
        refinements += 1
    return z, status, iterations, refinements, value


def _refine_in_order(problem: _Problem, runs, rtol, max_refine):
    """Refine the starts' designs, best lower bound first, until no start can still win.

    A start's initial solve uses 16 band points: a subset of the continuous problem's
    constraints, i.e. a relaxation, so its value bounds from below (locally, in that
    start's basin) what refining that design can reach. Designs are refined in increasing
    order of that bound; the search stops when the next bound is no better than the best
    refined value (and skips designs that coincide with one already refined).
    """
    span = np.where(problem.ubz > problem.lbz, problem.ubz - problem.lbz, 1.0)
    ordered = sorted(runs, key=lambda r: (r["status"] not in _CONVERGED + _ACCEPTABLE, r["value"]))
    refined, iterations, best = [], 0, math.inf
    for run in ordered:
        if run["value"] >= best * (1 - rtol):
            break
        if any(np.max(np.abs(run["z"] - r["start_z"]) / span) <= 1e-3 for r in refined):
            continue
        z, status, it, ref, value = _refine(problem, run["z"], rtol, max_refine)
        iterations += it
        refined.append(dict(run, start_z=run["z"], z=z, status=status if ref else run["status"], value=value,
                            refinements=ref))
        if status in _CONVERGED + _ACCEPTABLE or not ref:
            best = min(best, value)
    return refined, iterations


def _search(problem, params, free, starts, rtol, max_refine, on_start=None):
    """Solve from every start, rescale, refine: (best run, runs, iterations); ``on_start(done,
    total, 0)`` after each start (a progress bar for long multi-starts)."""
    runs, iterations = [], 0
    points = _starts(problem.model, params, problem.design, free, problem.lbz, problem.ubz, starts)
    for i, z0 in enumerate(points):
        z, status, it, _ = problem.solve(z0)
        iterations += it
        runs.append(dict(z0=z0.tolist(), z=z, status=status, value=problem.value(z), refinements=0))
        if on_start is not None:
            on_start(i + 1, len(points), 0)
    # rescale so that the refined objective t is of order one (IPOPT's tolerances are
    # absolute; a bare-pendulum scale can be far off, e.g. without pendulum damping)
    problem.scale = max(min(r["value"] for r in runs), 1e-300)
    refined, it = _refine_in_order(problem, runs, rtol, max_refine)
    ok = [r for r in refined if r["status"] in _CONVERGED + _ACCEPTABLE]
    return min(ok or refined, key=lambda r: r["value"]), runs, iterations + it


def tune(model: Model | str, params, *, objective="minimax", band=(0.8, 1.2), vary=("Q", "kappa"),
         bounds: Bounds | None = None, stroke_max: float | None = None, eta_star: float | None = None,
         conditions: list[Condition] | None = None, n_band: int = 400, starts: int = 4, rtol: float = 1e-6,
         max_refine: int = 12, excitations=None, gm_loss_max: float | None = None, on_start=None,
         link=None) -> TuningResult:
    """Tune the absorber: choose the varied design variables to minimise the objective.

    Parameters
    ----------
    model : Model or str
        "I", "II", "tmd" or a registered model.
    params : ParameterSet
        The reference condition; its design values are the values of the variables not varied.
    objective : str or Objective
        "minimax" (peak of R over the band), "mean" (band average of R), "harmonic" (R at
        ``eta_star``), "h2" (∫₀^∞ R² dη, white noise; linear models) or "rms" (σ_φ in
        irregular seas, ``excitations``; linear models), see :mod:`.objectives`.
    band : (float, float)
        The frequency band [η1, η2].
    vary : sequence of str
        The design variables to tune (a subset of the model's ``design``).
    bounds : Bounds, optional
        Default :func:`default_bounds`.
    stroke_max : float, optional
        Limit on the absorber amplitude r over the band (units of l), single condition.
    eta_star : float, optional
        The excitation frequency of the ``harmonic`` objective.
    conditions : list of Condition, optional
        Several loading conditions with one absorber (robust tuning: the worst case is
        minimised). Default: the single condition of ``params``.
    n_band : int
        The reported grid: the peak on ``n_band`` equally spaced band points
        (``peak_R``), besides the certified continuous peak.
    starts : int
        Multi-start count.
    rtol : float
        Relative agreement required between the certificate and the objective.
    max_refine : int
        Most exchange refinements of one design.
    excitations : list of Excitation or of (Excitation, probability), optional
        The sea state(s) of the ``rms`` objective (see :mod:`stabilizer.waves.excitation`).
    gm_loss_max : float, optional
        The accepted free-surface loss of GM, ΔGM/GM ≤ gm_loss_max in every condition (a
        constraint of the NLP; models with static roll coupling, :meth:`Model.gm_loss`).
    on_start : callable, optional
        Called as ``on_start(done, total, 0)`` after each start (progress of long multi-starts).
    link : DesignLink, optional
        Parameters that follow the design in every condition (:mod:`stabilizer.models.links`: a
        tank's μ and α follow its fill, for which Q stands), with their stroke limits.

    Returns
    -------
    TuningResult
    """
    model = get_model(model)
    obj = get_objective(objective)
    design = tuple(model.design)
    unknown = [v for v in vary if v not in design]
    if unknown:
        raise ValueError(f"cannot vary {unknown[0]!r}: valid are {', '.join(design)}")
    obj.check_model(model)
    conditions = obj.conditions(conditions, params, excitations, stroke_max)
    excitations = None if excitations is None else [e[0] if isinstance(e, tuple) else e for e in excitations]
    band = (float(band[0]), float(band[1]))
    obj.check_band(band, eta_star)
    bounds = bounds or default_bounds(model)
    lo, hi = bounds.as_arrays(design)
    if np.any(lo > hi):
        raise ValueError(f"empty bounds: {bounds}")
    if conditions is None:
        conditions = [Condition(fixed=params.as_dict(), stroke=stroke_max if stroke_max is not None else math.inf)]
    if link is not None:
        conditions = [replace(c, link=link) for c in conditions]
    if gm_loss_max is not None:
        if model.gm_loss(params) is None:
            raise ValueError(f"a GM-loss limit needs a model with static roll coupling; {model.label} has none")
        conditions = [replace(c, gm_loss=min(c.gm_loss, float(gm_loss_max))) for c in conditions]
    free = np.array([name in vary for name in design])
    z_now = np.array([getattr(params, name) for name in design], dtype=float)
    lbz, ubz = np.where(free, lo, z_now), np.where(free, hi, z_now)
    z_ref = np.clip(z_now, lbz, ubz)

    nodes = obj.quadrature[0] if obj.quadrature else 0
    while True:
        problem = _Problem(model, obj, band, eta_star, conditions, lbz, ubz, z_ref, nodes, excitations)
        best, runs, iterations = _search(problem, params, free, starts, rtol, max_refine, on_start)
        z = best["z"]
        cps, certs, certified_value = problem.certify(z)
        value = best["value"]
        matched = obj.matched(value, certified_value, rtol)
        if obj.quadrature is None or matched or nodes >= obj.quadrature[1]:
            break
        nodes *= 2  # the quadrature needs more nodes: rebuild with twice as many

    if obj.spectral:
        # the sea state's spectrum carries the excitation's size, so the NLP ran at ε = 1;
        # the design is reported (and certified over the band) at the vessel's own ε
        cps = [cp.replace(eps=params.eps) for cp in cps]
        certs = [model.certify(cp, band) for cp in cps]
    grid = np.linspace(band[0], band[1], n_band)
    grid_peaks = [(float(np.max(R)), float(grid[int(np.argmax(R))]))
                  for R in (model.largest_response(cp, grid)[0] for cp in cps)]
    grid_R = max(grid_peaks)
    worst = int(np.argmax([c.peak_R for c in certs]))
    stroke_ok = all(c.stroke_r <= limit * (1 + rtol) for c, limit in zip(certs, problem.stroke_limits(z)))
    losses = [model.gm_loss(cp) for cp in cps]
    gm_loss = None if losses[0] is None else max(float(x) for x in losses)
    gm_ok = gm_loss is None or all(float(x) <= c.gm_loss * (1 + rtol) for x, c in zip(losses, conditions))
    # a peak is certified only with its bracket closed (the Hamiltonian test, System II's Descartes proof)
    proven = all(c.certified for c in certs)
    status, message = _status(best["status"], matched, stroke_ok and gm_ok, proven, obj.name, value, certified_value,
                              conditions, band, certs)
    values = dict(zip(design, (float(v) for v in z)))
    if conditions[0].link is not None:  # the linked parameters are those the link gave (a tank's μ, α)
        values.update({name: float(getattr(cps[0], name)) for name in conditions[0].link.names if name in values})
    return TuningResult(
        system=model.system, model=model.family, model_object=model, objective=obj.name, vary=tuple(vary),
        band=band, params=cps[0], condition_params=cps, design=values, **values, value=value,
        peak_R=grid_R[0], peak_eta=grid_R[1], certified_peak_R=max(certs[worst].peak_R, grid_R[0]),
        certified_peak_eta=certs[worst].peak_eta if certs[worst].peak_R >= grid_R[0] else grid_R[1],
        certified_value=certified_value, certificate=certs[worst].bracket(),
        stroke_r=max(c.stroke_r for c in certs), gm_loss=gm_loss, status=status, success=status == "optimal",
        iterations=iterations, message=message, ipopt_status=best["status"],
        starts=[{k: r[k] for k in ("z0", "value", "status", "refinements")} for r in runs],
        refinements=best["refinements"], conditions=conditions, certificates=certs, eta_star=eta_star,
        x=z.copy(), fun=value, nit=iterations,
    )


def _unique(values, tol=1e-9):
    out = []
    for v in sorted(set(float(x) for x in values)):
        if not out or abs(v - out[-1]) > tol * max(1.0, abs(v)):
            out.append(v)
    return out


_PROOF = {"hamiltonian": "Hamiltonian test", "descartes": "Descartes/Bernstein bound of eq. (19)"}


def _status(ipopt, matched, limits_ok, check_ok, objective, value, certified, conditions, band, certs):
    band_text = f"{band[0]:g}–{band[1]:g}"
    if ipopt == "Infeasible_Problem_Detected":
        limits = [c.stroke for c in conditions if math.isfinite(c.stroke)]
        losses = [c.gm_loss for c in conditions if math.isfinite(c.gm_loss)]
        text = ([f"stroke limit r ≤ {min(limits):.4g}"] if limits else []) + \
            ([f"GM loss ≤ {min(losses):.4g}"] if losses else []) + \
            (["the tank's level limits"] if any(c.link is not None and c.link.limits_stroke for c in conditions) else [])
        if text:
            return "infeasible", (f"IPOPT: infeasible — {' and '.join(text)} cannot be met in band "
                                  f"{band_text} within the bounds")
        return "infeasible", "IPOPT: infeasible — the bounds admit no design"
    if ipopt not in _CONVERGED + _ACCEPTABLE:
        return "failed", f"IPOPT: {ipopt.replace('_', ' ').lower()}"
    if not limits_ok:
        worst = max(c.stroke_r for c in certs)
        return "not certified", (f"the certified stroke r = {worst:.6g} or the GM loss exceeds its limit; "
                                 "increase n_band or max_refine")
    if not check_ok:
        lo, hi, how = max(((c.peak_R, c.upper_R, c.method) for c in certs if not c.certified),
                          default=(math.nan, math.nan, ""))
        return "not certified", (f"the bracket of the band peak [{lo:.12g}, {hi:.12g}] is not closed to 1e-9 relative "
                                 f"(the {_PROOF.get(how, how)} found no proof)")
    if not matched:
        return "not certified", (f"the certified {objective} value {certified:.8g} differs from the grid "
                                 f"objective {value:.8g}; increase n_band or max_refine")
    if ipopt in _ACCEPTABLE:
        return "acceptable", "IPOPT: solved to acceptable level only; certificate matches"
    return "optimal", f"IPOPT converged; certified {objective} value matches the objective"
