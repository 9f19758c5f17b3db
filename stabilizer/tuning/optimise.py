"""Tuning of Q, κ and α: multi-start IPOPT, exchange refinement, certification.

:func:`tune` solves the problem of :mod:`stabilizer.tuning.nlp` from several starts,
keeps the best, then certifies it over the continuous band (:mod:`.certify`). Where the
certified peak (or stroke) exceeds what the grid saw, the problem's spare band points
("slots") are moved to the certified local maxima and the problem is re-solved, warm
started — an exchange method — until the certificate matches the objective.

``status`` is "optimal" only when IPOPT reported success *and* the certificate matches
the objective (and the stroke limit) to ``rtol``; otherwise it says what happened.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import OptimizeResult

from ..params import Params
from ..systems import System, get_system
from ..systems.system_i import LinearSystem
from .certify import Certificate, certify, exact_linear_peaks
from .nlp import DESIGN, OBJECTIVES, Condition, get_nlp

__all__ = ["tune", "TuningResult", "default_bounds", "Bounds"]

#: IPOPT statuses that count as converged
_CONVERGED = ("Solve_Succeeded",)
_ACCEPTABLE = ("Solved_To_Acceptable_Level",)


@dataclass(frozen=True)
class Bounds:
    """Bounds of the design variables (lower, upper)."""

    Q: tuple[float, float]
    kappa: tuple[float, float]
    alpha: tuple[float, float]

    def as_arrays(self):
        lo = np.array([self.Q[0], self.kappa[0], self.alpha[0]], dtype=float)
        hi = np.array([self.Q[1], self.kappa[1], self.alpha[1]], dtype=float)
        return lo, hi


def default_bounds(system: System) -> Bounds:
    """Default design bounds: Q around the paper's tuning rule, κ ∈ [1e-3, 2], α ∈ [−0.9, 4]."""
    Q = (1.0, 3.0) if system.name == "II" else (0.5, 1.5)
    return Bounds(Q=Q, kappa=(1e-3, 2.0), alpha=(-0.9, 4.0))


class TuningResult(OptimizeResult):
    """The result of :func:`tune` (a scipy ``OptimizeResult``: a dict with attributes).

    Keys: ``system``, ``objective``, ``vary``, ``band``, ``params`` (the tuned Params of
    the reference condition), ``Q``, ``kappa``, ``alpha``, ``value`` (objective, in units
    of R — or ∫R²dη for h2), ``peak_R``, ``peak_eta`` (on the grid),
    ``certified_peak_R``, ``certified_peak_eta`` (continuous band, worst condition),
    ``certified_value`` (the objective recomputed independently of the grid),
    ``stroke_r`` (certified max r), ``status``, ``success``, ``iterations``, ``message``,
    ``ipopt_status``, ``starts`` (per start), ``refinements``, ``conditions``,
    ``certificates`` (per condition).
    """

    def to_dict(self) -> dict:
        """The JSON contract of ``stabilizer tune``."""
        keys = ("system", "objective", "Q", "kappa", "alpha", "value", "peak_R", "peak_eta",
                "certified_peak_R", "status", "iterations", "message")
        out = {k: _jsonable(self[k]) for k in keys}
        out.update(certified_peak_eta=self.certified_peak_eta, certified_value=self.certified_value,
                   stroke_r=_jsonable(self.stroke_r), vary=list(self.vary), band=list(self.band),
                   ipopt_status=self.ipopt_status, refinements=self.refinements, starts=len(self.starts))
        return out

    def to_frame(self):
        """A one-row pandas DataFrame of the design and its figures."""
        import pandas as pd

        return pd.DataFrame([self.to_dict()])

    def response(self, eta, condition: int = 0):
        """The tuned design's :class:`~stabilizer.response.FrequencyResponse` at ``eta``."""
        from ..response import frequency_response

        return frequency_response(self.system, self.condition_params[condition], eta)

    def plot(self, ax=None, **kwargs):
        """R(η) of the tuned design and of the bare pendulum; see :mod:`stabilizer.plotting`."""
        from ..plotting import plot_tuning

        return plot_tuning(self, ax=ax, **kwargs)


def _jsonable(value):
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    return value


# ---------------------------------------------------------------------------------------
#: movable band points of the minimax NLP (the exchange method's active set)
N_SLOTS = 16
#: Gauss–Legendre nodes of the mean objective: first try, and the most before giving up
MEAN_NODES = (96, 768)
#: dense nodes of the rms objective's spectral quadrature (irregular.spectral_nodes)
RMS_NODES = (240, 1920)


def _condition_params(system, conditions, z):
    out = []
    for c in conditions:
        Q, kappa, alpha = c.design(*z)
        out.append(Params(eps=c.eps, mu=c.mu, alpha=alpha, kappa0=c.kappa0, kappa=kappa, Q=Q))
    return out


def _bare_scale(objective, conditions, band, eta_star, excitations=None):
    """Reference size of the objective: the bare pendulum's (largest over conditions)."""
    if objective == "rms":
        from ..irregular import linear_variance
        from ..systems import SYSTEM_I

        return max(sum(c.weight * math.sqrt(linear_variance(SYSTEM_I, Params(eps=1.0, mu=0.0, alpha=0.0,
                                                                               kappa0=max(c.kappa0, 1e-3),
                                                                               kappa=0.1, Q=1.0), ex))
                       for c, ex in zip(conditions, excitations)), 1e-300)
    values = []
    for c in conditions:
        k0 = max(c.kappa0, 1e-3)
        if objective == "h2":
            values.append(c.eps**2 * math.pi / (2.0 * k0))  # ∫₀^∞ ε²/|z0|² dη
            continue
        eta = np.array([eta_star]) if objective == "harmonic" else np.linspace(band[0], band[1], 201)
        if objective != "harmonic" and band[0] < 1.0 < band[1]:
            eta = np.append(eta, 1.0)
        values.append(float(np.max(c.eps / np.abs(1.0 - eta**2 + 1j * k0 * eta))))
    return max(max(values), 1e-12)


def _starts(system, params, vary, lo, hi, n_starts):
    """Start points: the paper's / Den Hartog's tuning first, then a Halton sample."""
    z_fixed = np.clip([params.Q, params.kappa, params.alpha], lo, hi)
    free = np.array([name in vary for name in DESIGN])
    first = z_fixed.copy()
    if system.name == "II":
        first[0] = 2.0
    else:  # the TMD-equivalent Den Hartog tuning at this position
        mdh = params.mu * (1.0 + first[2]) ** 2
        first[0] = 1.0 / math.sqrt(1.0 + mdh)
        first[1] = 2.0 * math.sqrt(3.0 * mdh / (8.0 * (1.0 + mdh) ** 3)) * first[0] if mdh > 0 else 0.1
    first = np.where(free, np.clip(first, lo, hi), z_fixed)
    starts = [first]
    if n_starts > 1 and free.any():
        from scipy.stats import qmc

        idx = np.flatnonzero(free)
        for u in qmc.Halton(d=idx.size, scramble=False).random(n_starts)[1:]:
            z = z_fixed.copy()
            for j, var in enumerate(idx):
                if var == 1:  # κ on a log scale: its useful range spans decades
                    klo, khi = max(lo[1], 1e-6), hi[1]
                    z[1] = math.exp(math.log(klo) + u[j] * (math.log(khi) - math.log(klo)))
                else:
                    z[var] = lo[var] + u[j] * (hi[var] - lo[var])
            starts.append(z)
    return starts


def _largest_roots(system, cond_params, eta):
    """Initial x = R² (largest root) and slack y for System II at each point (n × k)."""
    from ..systems.system_ii import coefficients

    X, Y = np.zeros(eta.shape), np.zeros(eta.shape)
    for i, p in enumerate(cond_params):
        e = eta[:, i]
        x = np.nanmax(system.harmonic_balance(p, e).R, axis=1) ** 2
        c3, c2, c1, _ = coefficients(p, e).cubic
        dP = (3 * c3 * x + 2 * c2) * x + c1
        b = 3 * c3 * x + c2
        ymax = 2.0 * np.sqrt(np.maximum(c3 * dP, 0.0))
        X[:, i] = x
        Y[:, i] = np.clip(0.5 * (np.maximum(0.0, -b) + ymax), 0.0, None)
    return X, Y


def _largest_R(system, p, eta):
    """R of the largest harmonic-balance solution at each η (what the tuner bounds)."""
    return np.nanmax(system.harmonic_balance(p, np.atleast_1d(eta)).R, axis=1)


def _objective_value(system, objective, cps, eta, weight, eta_star, probabilities=None):
    """The (grid) objective at a design, evaluated with the numeric models."""
    from ..systems.system_i import linear_h2

    if objective == "rms":
        return float(sum(pr * math.sqrt(np.dot(weight[:, i], _largest_R(system, p.replace(eps=1.0), eta[:, i]) ** 2))
                         for i, (p, pr) in enumerate(zip(cps, probabilities))))
    values = []
    for i, p in enumerate(cps):
        if objective in ("minimax",):
            values.append(float(np.max(_largest_R(system, p, eta[:, i]))))
        elif objective == "harmonic":
            values.append(float(_largest_R(system, p, [eta_star])[0]))
        elif objective == "mean":
            values.append(float(np.dot(weight[:, i], _largest_R(system, p, eta[:, i]))))
        else:
            k12, k21 = system.cross_stiffness(p)
            values.append(p.eps**2 * float(linear_h2(p.Q, p.kappa, p.kappa0, p.mu_bar, p.alpha, k12, k21)))
    return max(values)


def _certified_value(system, objective, p, band, eta_star, cert: Certificate):
    """The objective recomputed without the grid: exact peak, adaptive quadrature, Lyapunov."""
    if objective == "minimax":
        return cert.peak_R
    if objective == "harmonic":
        return float(_largest_R(system, p, [eta_star])[0])
    if objective == "mean":
        from scipy.integrate import quad

        points = [e for e in cert.local_maxima if band[0] < e < band[1]]
        value, _ = quad(lambda e: float(_largest_R(system, p, [e])[0]), band[0], band[1], points=points or None,
                        limit=400, epsabs=0, epsrel=1e-11)
        return value / (band[1] - band[0])
    return _h2_lyapunov(system, p)


def _h2_lyapunov(system: LinearSystem, p: Params) -> float:
    """∫₀^∞ R² dη from the Lyapunov equation of the model's own state matrix (second route)."""
    from scipy.linalg import solve_continuous_lyapunov

    h = 1e-6
    A = np.zeros((4, 4))
    p0 = p.replace(eps=0.0)
    for j in range(4):
        e = np.zeros(4)
        e[j] = h
        A[:, j] = (system.rhs(0.0, e, p0, 1.0) - system.rhs(0.0, -e, p0, 1.0)) / (2 * h)
    # input: the unit excitation enters as the rhs difference at rest with ε = 1, cos(0) = 1
    B = system.rhs(0.0, np.zeros(4), p.replace(eps=1.0), 0.0) - system.rhs(0.0, np.zeros(4), p0, 0.0)
    P = solve_continuous_lyapunov(A, -np.outer(B, B))
    return float(p.eps**2 * math.pi * P[0, 0])


class _Problem:
    """The pieces one tuning run shares: model, conditions, bounds, band points, NLPs."""

    def __init__(self, model, objective, band, eta_star, conditions, lbz, ubz, n_nodes, excitations=None):
        self.model, self.objective, self.band, self.eta_star = model, objective, band, eta_star
        self.conditions, self.lbz, self.ubz = conditions, lbz, ubz
        self.k = len(conditions)
        self.has_stroke = any(math.isfinite(c.stroke) for c in conditions)
        # slots: the minimax's exchange points, and where stroke maxima may sit (the harmonic
        # objective's one frequency carries its own stroke constraint)
        n_slots = N_SLOTS if (objective == "minimax" or (self.has_stroke and objective not in ("harmonic", "rms"))) \
            else 0
        if objective == "harmonic":
            fixed, fixed_w = np.array([float(eta_star)]), np.array([1.0])
        elif objective == "mean":
            nodes, w = np.polynomial.legendre.leggauss(n_nodes)
            fixed = band[0] + (nodes + 1.0) * (band[1] - band[0]) / 2.0
            fixed_w = w / 2.0
        elif objective == "h2" and not self.has_stroke:
            fixed, fixed_w = np.array([1.0]), np.array([0.0])  # a dummy point: h2 needs none
        elif objective == "rms":
            from ..irregular import spectral_nodes

            fixed, fixed_w = spectral_nodes(n_nodes)
        else:
            fixed, fixed_w = np.array([]), np.array([])
        self.n_fixed, self.n_slots = fixed.size, n_slots
        # slots start spread over the band, ends included (band-edge maxima are not stationary)
        spread = np.linspace(band[0], band[1], n_slots) if n_slots else np.array([])
        self.eta = np.repeat(np.concatenate([fixed, spread])[:, None], self.k, axis=1)
        self.weight = np.repeat(np.concatenate([fixed_w, np.zeros(n_slots)])[:, None], self.k, axis=1)
        if objective == "rms":  # each condition is a sea state: weights × its spectrum S_ε(η)
            for i, excitation in enumerate(excitations):
                self.weight[: self.n_fixed, i] = fixed_w * excitation(fixed)
        self.excitations = excitations
        self.scale = _bare_scale(objective, conditions, band, eta_star, excitations)

    def nlp(self, n_peaks=0):
        return get_nlp(self.model, self.objective, self.eta.shape[0], self.k, self.has_stroke, n_peaks)

    def cps(self, z):
        return _condition_params(self.model, self.conditions, z)

    def x0(self, nlp, z, p_vec, peaks):
        if nlp.linear:
            x0 = nlp.pack_x(z, 1.0, eta_p=peaks)
        else:
            X, Y = _largest_roots(self.model, self.cps(z), self.eta)
            Xp, Yp = (_largest_roots(self.model, self.cps(z), peaks) if peaks is not None else (None, None))
            x0 = nlp.pack_x(z, 1.0, X, Y, peaks, Xp, Yp)
        x0[3] = max(nlp.epigraph_level(x0, p_vec), 1e-12)
        return x0

    def place_slots(self, z, certs):
        """Move the slots to the design's continuous local maxima (keeping the band ends)."""
        if not self.n_slots:
            return
        rows = np.arange(self.n_fixed, self.n_fixed + self.n_slots)
        for i, (cert, cond, p) in enumerate(zip(certs, self.conditions, self.cps(z))):
            wanted = [self.band[0], self.band[1]]
            if self.objective == "minimax":
                wanted += list(cert.local_maxima) + [cert.peak_eta]
            if math.isfinite(cond.stroke):
                wanted += list(cert.stroke_maxima) + [cert.stroke_eta]
            wanted = _unique(wanted)[: self.n_slots]
            old = self.eta[rows, i]
            keep = [e for e in old[np.argsort(-_largest_R(self.model, p, old))]
                    if all(abs(e - w) > 1e-9 for w in wanted)]
            self.eta[rows, i] = np.array((wanted + keep)[: self.n_slots])

    def solve(self, z, peaks=None):
        """Solve from design z; ``peaks`` (m × k) are initial peak points, or None.

        Returns (design, IPOPT status, iterations, final peak points or None).
        """
        nlp = self.nlp(0 if peaks is None else peaks.shape[0])
        p_vec = nlp.pack_parameters(self.conditions, self.eta, self.weight, self.scale)
        x, stats = nlp.solve(self.x0(nlp, z, p_vec, peaks), p_vec, self.lbz, self.ubz, self.band)
        z_new = np.clip(x[:3], self.lbz, self.ubz)  # IPOPT relaxes bounds by ~1e-8
        peaks_new = None if peaks is None else x[nlp.peak_slice()].reshape(peaks.shape, order="F")
        return z_new, stats["return_status"], int(stats["iter_count"]), peaks_new

    def value(self, z, peaks=None):
        """The NLP's objective at z from the numeric models (its points: fixed and peaks)."""
        value = _objective_value(self.model, self.objective, self.cps(z), self.eta, self.weight, self.eta_star,
                                 [c.weight for c in self.conditions])
        if peaks is not None:
            for i, p in enumerate(self.cps(z)):
                value = max(value, float(np.max(_largest_R(self.model, p, peaks[:, i]))))
        return value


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


def _refine(problem: _Problem, z, rtol, max_refine):
    """Refine a design (peak points, exchange) until its certificate matches the objective.

    Returns (design, IPOPT status, iterations, refinements, objective value).
    """
    status, iterations, refinements = "Solve_Succeeded", 0, 0
    peaks_now = None
    if problem.objective != "minimax":  # one polish at the new scale, kept if it converged
        z_try, status_try, iterations, _ = problem.solve(z)
        if status_try in _CONVERGED:
            z, status = z_try, status_try
    value = problem.value(z)
    for _ in range(max_refine):
        certs = [_quick_certificate(problem.model, p, problem.band) for p in problem.cps(z)]
        peak = max(c.peak_R for c in certs)
        need_R = problem.objective == "minimax" and peak > value * (1 + rtol)
        need_r = any(c.stroke_r > cond.stroke * (1 + rtol) for c, cond in zip(certs, problem.conditions))
        if not (need_R or need_r):
            break
        problem.place_slots(z, certs)
        peaks = _peak_points(certs) if problem.objective == "minimax" else None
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
    start's basin) what refining that design can reach. Designs are refined in increasing order of that bound; the search
    stops when the next bound is no better than the best refined value (and skips designs
    that coincide with one already refined).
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


def tune(system: System | str, params: Params, *, objective: str = "minimax", band=(0.8, 1.2),
         vary=("Q", "kappa"), bounds: Bounds | None = None, stroke_max: float | None = None,
         eta_star: float | None = None, conditions: list[Condition] | None = None, n_band: int = 400,
         starts: int = 4, rtol: float = 1e-6, max_refine: int = 12, excitations=None) -> TuningResult:
    """Tune the absorber: choose the varied subset of (Q, κ, α) to minimise the objective.

    Parameters
    ----------
    system : System or str
        "I", "II" or "tmd".
    params : Params
        The reference condition; its Q, κ, α are the values of the variables not varied.
    objective : {"minimax", "mean", "harmonic", "h2", "rms"}
        Peak of R over the band; band average of R; R at ``eta_star``; ∫₀^∞ R² dη
        (white-noise excitation; linear models); σ_φ in irregular seas (``excitations``;
        linear models), the probability-weighted mean over a scatter diagram.
    band : (float, float)
        The frequency band [η1, η2].
    vary : sequence of {"Q", "kappa", "alpha"}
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
    excitations : list of Excitation or of (Excitation, probability), optional
        The sea state(s) of the ``rms`` objective (see :mod:`stabilizer.irregular`).

    Returns
    -------
    TuningResult
    """
    model = get_system(system) if isinstance(system, str) else system
    if objective not in OBJECTIVES:
        raise ValueError(f"unknown objective {objective!r}: valid are {', '.join(OBJECTIVES)}")
    unknown = [v for v in vary if v not in DESIGN]
    if unknown:
        raise ValueError(f"cannot vary {unknown[0]!r}: valid are Q, kappa, alpha")
    if objective in ("h2", "rms") and not isinstance(model, LinearSystem):
        raise ValueError(f"objective {objective!r} needs a linear model (system I or tmd); System II's "
                         "irregular-sea response needs the Monte Carlo of the full equations")
    if objective == "rms":
        if not excitations:
            raise ValueError("the rms objective needs a sea state (an excitation spectrum)")
        if conditions is not None or stroke_max is not None:
            raise ValueError("the rms objective takes one loading condition and no stroke limit")
        pairs = [e if isinstance(e, tuple) else (e, 1.0) for e in excitations]
        excitations = [e for e, _ in pairs]
        conditions = [Condition(eps=1.0, mu=params.mu, kappa0=params.kappa0, weight=float(w)) for _, w in pairs]
        total = sum(c.weight for c in conditions)
        conditions = [replace(c, weight=c.weight / total) for c in conditions]
    band = (float(band[0]), float(band[1]))
    if objective == "harmonic":
        if eta_star is None or not eta_star > 0:
            raise ValueError("the harmonic objective needs the excitation frequency eta_star > 0")
        if not 0.0 < band[0] <= band[1]:
            raise ValueError(f"band {band[0]:g}:{band[1]:g} is invalid: need 0 < η1 ≤ η2")
    elif not (0.0 < band[0] < band[1]):
        raise ValueError(f"band {band[0]:g}:{band[1]:g} is invalid: need 0 < η1 < η2")
    bounds = bounds or default_bounds(model)
    lo, hi = bounds.as_arrays()
    if np.any(lo > hi):
        raise ValueError(f"empty bounds: {bounds}")
    if conditions is None:
        conditions = [Condition(eps=params.eps, mu=params.mu, kappa0=params.kappa0,
                                stroke=stroke_max if stroke_max is not None else math.inf)]
    free = np.array([name in vary for name in DESIGN])
    z_now = np.array([params.Q, params.kappa, params.alpha], dtype=float)
    lbz = np.where(free, lo, z_now)
    ubz = np.where(free, hi, z_now)

    nodes = RMS_NODES[0] if objective == "rms" else MEAN_NODES[0]
    while True:
        problem = _Problem(model, objective, band, eta_star, conditions, lbz, ubz, nodes, excitations)
        runs = []
        iterations = 0
        for z0 in _starts(model, params, vary, lbz, ubz, starts):
            z, status, it, _ = problem.solve(z0)
            iterations += it
            runs.append(dict(z0=z0.tolist(), z=z, status=status, value=problem.value(z), refinements=0))
        # rescale so that the refined objective t is of order one (IPOPT's tolerances are
        # absolute; a bare-pendulum scale can be far off, e.g. without pendulum damping)
        problem.scale = max(min(r["value"] for r in runs), 1e-300)
        refined, it = _refine_in_order(problem, runs, rtol, max_refine)
        iterations += it
        ok = [r for r in refined if r["status"] in _CONVERGED + _ACCEPTABLE]
        best = min(ok or refined, key=lambda r: r["value"])
        z = best["z"]
        cps = problem.cps(z)
        certs = [certify(model, cp, band) for cp in cps]
        if objective == "rms":
            from ..irregular import linear_variance

            certified_value = sum(c.weight * math.sqrt(linear_variance(model, cp.replace(eps=1.0), ex))
                                  for c, cp, ex in zip(conditions, cps, excitations))
        else:
            certified_value = max(_certified_value(model, objective, cp, band, eta_star, c)
                                  for cp, c in zip(cps, certs))
        value = best["value"]
        matched = abs(certified_value - value) <= rtol * max(abs(value), 1e-300)
        limit = RMS_NODES[1] if objective == "rms" else MEAN_NODES[1]
        if objective not in ("mean", "rms") or matched or nodes >= limit:
            break
        nodes *= 2  # the quadrature needs more nodes: rebuild with twice as many

    if objective == "rms":
        # the sea state's spectrum carries the excitation's size, so the NLP ran at ε = 1;
        # the design is reported (and certified over the band) at the vessel's own ε
        cps = [cp.replace(eps=params.eps) for cp in cps]
        certs = [certify(model, cp, band) for cp in cps]
    grid = np.linspace(band[0], band[1], n_band)
    grid_peaks = [(float(np.max(R)), float(grid[int(np.argmax(R))]))
                  for R in (_largest_R(model, cp, grid) for cp in cps)]
    grid_R = max(grid_peaks)
    worst = int(np.argmax([c.peak_R for c in certs]))
    stroke_ok = all(c.stroke_r <= cond.stroke * (1 + rtol) for c, cond in zip(certs, conditions))
    check_ok = all(c.check_R is None or abs(c.check_R - c.peak_R) <= 1e-7 * c.peak_R for c in certs)
    status, message = _status(best["status"], matched, stroke_ok, check_ok, objective, value, certified_value,
                              conditions, band, certs)
    return TuningResult(
        system=model.name, objective=objective, vary=tuple(vary), band=band, params=cps[0],
        condition_params=cps, Q=float(z[0]), kappa=float(z[1]), alpha=float(z[2]), value=value,
        peak_R=grid_R[0], peak_eta=grid_R[1], certified_peak_R=certs[worst].peak_R,
        certified_peak_eta=certs[worst].peak_eta, certified_value=certified_value,
        stroke_r=max(c.stroke_r for c in certs), status=status, success=status == "optimal",
        iterations=iterations, message=message, ipopt_status=best["status"],
        starts=[{k: r[k] for k in ("z0", "value", "status", "refinements")} for r in runs],
        refinements=best["refinements"], conditions=conditions, certificates=certs, eta_star=eta_star,
        x=z.copy(), fun=value, nit=iterations,
    )


def _quick_certificate(system, p, band) -> Certificate:
    """The certificate used inside the refinement loop (exact route only for linear models)."""
    if isinstance(system, LinearSystem):
        R, eta, maxima, r, r_eta, r_maxima = exact_linear_peaks(system, p, band)
        return Certificate(R, eta, r, r_eta, maxima, r_maxima, "exact", None)
    return certify(system, p, band)


def _unique(values, tol=1e-9):
    out = []
    for v in sorted(set(float(x) for x in values)):
        if not out or abs(v - out[-1]) > tol * max(1.0, abs(v)):
            out.append(v)
    return out


def _status(ipopt, matched, stroke_ok, check_ok, objective, value, certified, conditions, band, certs):
    band_text = f"{band[0]:g}–{band[1]:g}"
    if ipopt == "Infeasible_Problem_Detected":
        limits = [c.stroke for c in conditions if math.isfinite(c.stroke)]
        if limits:
            return "infeasible", (f"IPOPT: infeasible — stroke limit r ≤ {min(limits):.4g} cannot be met in band "
                                  f"{band_text} within the bounds")
        return "infeasible", "IPOPT: infeasible — the bounds admit no design"
    if ipopt not in _CONVERGED + _ACCEPTABLE:
        return "failed", f"IPOPT: {ipopt.replace('_', ' ').lower()}"
    if not stroke_ok:
        worst = max(c.stroke_r for c in certs)
        return "not certified", (f"the certified stroke r = {worst:.6g} exceeds the limit between grid points; "
                                 "increase n_band or max_refine")
    if not check_ok:
        return "not certified", "the two certification routes disagree on the peak"
    if not matched:
        return "not certified", (f"the certified {objective} value {certified:.8g} differs from the grid "
                                 f"objective {value:.8g}; increase n_band or max_refine")
    if ipopt in _ACCEPTABLE:
        return "acceptable", "IPOPT: solved to acceptable level only; certificate matches"
    return "optimal", f"IPOPT converged; certified {objective} value matches the objective"
