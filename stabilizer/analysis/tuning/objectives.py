"""What the tuning minimises: each objective is a small immutable object.

An objective knows its band points (the fixed nodes of the NLP and their weights), its NLP
term (added in epigraph form "value − t ≤ 0", t in units of the scale), its value at a
design from the numeric models on those points, its value computed independently of them
(the certificate: the exact band peak, adaptive quadrature, a Lyapunov equation), and the
bare vessel's value that scales it. The tuning driver (:func:`~.optimise.tune`) asks the
objective and loops over none of their names.

* ``minimax``: the peak of R over the band (slots of the exchange method and peak points);
* ``mean``: the band average of R (Gauss–Legendre nodes; doubled until the certificate agrees);
* ``harmonic``: R at one excitation frequency η*;
* ``h2``: ∫₀^∞ R² dη, white-noise excitation (linear models; closed form with its Hurwitz
  conditions);
* ``rms``: σ of the roll in a sea state, or the probability-weighted mean σ over a scatter
  diagram (linear models; spectral quadrature).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

__all__ = ["Objective", "OBJECTIVES", "get_objective", "MINIMAX", "MEAN", "HARMONIC", "H2", "RMS"]

#: margin on the Hurwitz conditions of the h2 objective (relative)
HURWITZ_MARGIN = 1e-9


def _largest_R(model, params, eta):
    return model.largest_response(params, eta)[0]


def _bare_peak(model, params, band, eta_star) -> float:
    """The bare vessel's peak roll over the band (or at η*), for the objective's scale."""
    eta = np.array([eta_star]) if eta_star is not None else np.linspace(band[0], band[1], 201)
    if eta_star is None and band[0] < 1.0 < band[1]:
        eta = np.append(eta, 1.0)
    values = _largest_R(model, model.bare(params), eta)
    peak = float(np.max(values))
    return peak if math.isfinite(peak) else params.eps / 1e-3


@dataclass(frozen=True)
class Objective:
    """A tuning objective (see the module docstring)."""

    name: str
    text: str
    linear_only: bool = False
    peaks: bool = False
    quadrature: tuple | None = None
    #: a statistic in a sea state: needs an excitation spectrum, and the NLP runs at ε = 1 (the
    #: spectrum carries the excitation's size)
    spectral: bool = False

    # -- validity -----------------------------------------------------------------------
    def check_model(self, model) -> None:
        """Raise ValueError if this objective cannot tune ``model``."""
        if self.linear_only and not model.linear:
            raise ValueError(f"objective {self.name!r} needs a linear model; {model.label}'s "
                             "irregular-sea response needs the Monte Carlo of the full equations")

    def check_band(self, band, eta_star) -> None:
        """Raise ValueError for a band this objective cannot use."""
        if not (0.0 < band[0] < band[1]):
            raise ValueError(f"band {band[0]:g}:{band[1]:g} is invalid: need 0 < η1 < η2")

    def conditions(self, conditions, params, excitations, stroke_max):
        """The loading conditions to tune (None: the single condition of ``params``; the rms
        objective makes one per sea state)."""
        return conditions

    # -- band points --------------------------------------------------------------------
    def slots(self, has_stroke: bool) -> bool:
        """Whether the exchange method's movable points are needed (for the objective or for
        a stroke limit between fixed points)."""
        return has_stroke

    def fixed_points(self, band, eta_star, n_nodes, has_stroke):
        """(η, weights) of the fixed band points."""
        return np.array([]), np.array([])

    def weights(self, fixed_w, fixed, excitations, k):
        """The weights of the fixed points per condition, (n_fixed × k)."""
        return np.repeat(fixed_w[:, None], k, axis=1)

    # -- NLP ------------------------------------------------------------------------------
    def add(self, nlp, params, resp, weights, prob, scale, t) -> None:
        """Add this objective's epigraph rows for one condition."""

    def close(self, nlp, scale, t) -> None:
        """Add rows that combine the conditions (default none)."""

    # -- values ---------------------------------------------------------------------------
    def value(self, model, cps, eta, weight, eta_star, probabilities) -> float:
        """The objective at a design from the numeric models on the NLP's points."""
        raise NotImplementedError

    def certified(self, model, cps, certs, band, eta_star, conditions, excitations) -> float:
        """The objective recomputed without the grid."""
        raise NotImplementedError

    def bare_scale(self, model, cps, conditions, band, eta_star, excitations) -> float:
        """Reference size of the objective: the bare vessel's (largest over conditions)."""
        return max(max(_bare_peak(model, p, band, eta_star) for p in cps), 1e-12)

    def matched(self, value, certified, rtol) -> bool:
        return abs(certified - value) <= rtol * max(abs(value), 1e-300)


class _Minimax(Objective):
    def slots(self, has_stroke):
        return True

    def add(self, nlp, params, resp, weights, prob, scale, t):
        nlp.constraint(resp.R2 / (scale * scale) - t, -math.inf, 0.0, epigraph=True)

    def value(self, model, cps, eta, weight, eta_star, probabilities):
        return max(float(np.max(_largest_R(model, p, eta[:, i]))) for i, p in enumerate(cps))

    def certified(self, model, cps, certs, band, eta_star, conditions, excitations):
        return max(c.peak_R for c in certs)


class _Harmonic(_Minimax):
    def slots(self, has_stroke):
        return False

    def check_band(self, band, eta_star):
        if eta_star is None or not eta_star > 0:
            raise ValueError("the harmonic objective needs the excitation frequency eta_star > 0")
        if not 0.0 < band[0] <= band[1]:
            raise ValueError(f"band {band[0]:g}:{band[1]:g} is invalid: need 0 < η1 ≤ η2")

    def fixed_points(self, band, eta_star, n_nodes, has_stroke):
        return np.array([float(eta_star)]), np.array([1.0])

    def value(self, model, cps, eta, weight, eta_star, probabilities):
        return max(float(_largest_R(model, p, [eta_star])[0]) for p in cps)

    def certified(self, model, cps, certs, band, eta_star, conditions, excitations):
        return self.value(model, cps, None, None, eta_star, None)


class _Mean(Objective):
    def fixed_points(self, band, eta_star, n_nodes, has_stroke):
        nodes, w = np.polynomial.legendre.leggauss(n_nodes)
        return band[0] + (nodes + 1.0) * (band[1] - band[0]) / 2.0, w / 2.0

    def add(self, nlp, params, resp, weights, prob, scale, t):
        import casadi as ca

        nlp.constraint(ca.dot(weights, ca.sqrt(resp.R2)) / scale - t, -math.inf, 0.0, epigraph=True)

    def value(self, model, cps, eta, weight, eta_star, probabilities):
        return max(float(np.dot(weight[:, i], _largest_R(model, p, eta[:, i]))) for i, p in enumerate(cps))

    def certified(self, model, cps, certs, band, eta_star, conditions, excitations):
        from scipy.integrate import quad

        out = []
        for p, cert in zip(cps, certs):
            points = [e for e in cert.local_maxima if band[0] < e < band[1]]
            value, _ = quad(lambda e: float(_largest_R(model, p, [e])[0]), band[0], band[1],
                            points=points or None, limit=400, epsabs=0, epsrel=1e-11)
            out.append(value / (band[1] - band[0]))
        return max(out)


class _H2(Objective):
    def check_model(self, model) -> None:
        """Linear models with the closed-form quartic (two degrees of freedom): the NLP needs h2 and
        its Hurwitz conditions as expressions."""
        super().check_model(model)
        if not getattr(model, "closed_form", True):
            raise ValueError(f"objective 'h2' needs the closed-form white-noise variance of two degrees of "
                             f"freedom; {model.label} has {model.dof}: use 'rms' with a sea state, or 'minimax'")

    def fixed_points(self, band, eta_star, n_nodes, has_stroke):
        if has_stroke:
            return np.array([]), np.array([])
        return np.array([1.0]), np.array([0.0])  # a dummy point: h2 needs none

    def add(self, nlp, params, resp, weights, prob, scale, t):
        model = nlp.model
        eps2 = params.eps * params.eps
        nlp.constraint(eps2 * model.h2(params) / scale - t, -math.inf, 0.0, epigraph=True)
        for expr in model.hurwitz(params):
            nlp.constraint(expr, HURWITZ_MARGIN, math.inf)

    def value(self, model, cps, eta, weight, eta_star, probabilities):
        return max(p.eps**2 * float(model.h2(p)) for p in cps)

    def certified(self, model, cps, certs, band, eta_star, conditions, excitations):
        return max(_h2_lyapunov(model, p) for p in cps)

    def bare_scale(self, model, cps, conditions, band, eta_star, excitations):
        from scipy.integrate import quad

        out = []
        for p in cps:
            bare = model.bare(p)

            def R2(e):
                return float(_largest_R(model, bare, [e])[0]) ** 2

            with np.errstate(all="ignore"), warnings.catch_warnings():
                warnings.simplefilter("ignore")
                value = quad(R2, 0.0, 1.0, limit=200)[0] + quad(R2, 1.0, math.inf, limit=200)[0]
            out.append(value if math.isfinite(value) and value > 0 else p.eps**2 * math.pi / 2e-3)
        return max(max(out), 1e-12)


class _Rms(Objective):
    def conditions(self, conditions, params, excitations, stroke_max):
        from dataclasses import replace

        from .nlp import Condition

        if not excitations:
            raise ValueError("the rms objective needs a sea state (an excitation spectrum)")
        if conditions is not None or stroke_max is not None:
            raise ValueError("the rms objective takes one loading condition and no stroke limit")
        pairs = [e if isinstance(e, tuple) else (e, 1.0) for e in excitations]
        fixed = {**params.as_dict(), "eps": 1.0}
        out = [Condition(fixed=fixed, weight=float(w)) for _, w in pairs]
        total = sum(c.weight for c in out)
        return [replace(c, weight=c.weight / total) for c in out]

    def fixed_points(self, band, eta_star, n_nodes, has_stroke):
        from ..irregular import spectral_nodes

        return spectral_nodes(n_nodes)

    def weights(self, fixed_w, fixed, excitations, k):
        # each condition is a sea state: the quadrature weights × its spectrum S_ε(η)
        return np.stack([fixed_w * ex(fixed) for ex in excitations], axis=1)

    def slots(self, has_stroke):
        return False

    def add(self, nlp, params, resp, weights, prob, scale, t):
        import casadi as ca

        terms = getattr(nlp, "_rms_terms", [])
        terms.append(prob * ca.sqrt(ca.dot(weights, resp.R2) / (params.eps * params.eps)))
        nlp._rms_terms = terms

    def close(self, nlp, scale, t):
        # the probability-weighted mean σ over the sea states
        nlp.constraint(sum(nlp._rms_terms) / scale - t, -math.inf, 0.0, epigraph=True)

    def value(self, model, cps, eta, weight, eta_star, probabilities):
        return float(sum(pr * math.sqrt(np.dot(weight[:, i], _largest_R(model, p.replace(eps=1.0), eta[:, i]) ** 2))
                         for i, (p, pr) in enumerate(zip(cps, probabilities))))

    def certified(self, model, cps, certs, band, eta_star, conditions, excitations):
        from ..irregular import linear_variance

        return sum(c.weight * math.sqrt(linear_variance(model, cp.replace(eps=1.0), ex))
                   for c, cp, ex in zip(conditions, cps, excitations))

    def bare_scale(self, model, cps, conditions, band, eta_star, excitations):
        from ..irregular import linear_variance

        from scipy.integrate import quad

        total = 0.0
        for c, p, ex in zip(conditions, cps, excitations):
            bare = model.bare(p.replace(eps=1.0))
            with np.errstate(all="ignore"), warnings.catch_warnings():
                warnings.simplefilter("ignore")
                try:
                    variance = linear_variance(model, bare, ex)
                except ZeroDivisionError:  # a closed form degenerate for the locked absorber: integrate
                    def f(e):
                        return float(_largest_R(model, bare, [e])[0] ** 2 * ex(np.array([e]))[0])

                    variance = quad(f, 0.0, 1.0, limit=200)[0] + quad(f, 1.0, math.inf, limit=200)[0]
            value = math.sqrt(max(variance, 0.0))
            total += c.weight * (value if math.isfinite(value) else 1e3)
        return max(total, 1e-300)


def _h2_lyapunov(model, p) -> float:
    """∫₀^∞ R² dη from the Lyapunov equation of the model's own state matrix, obtained by
    finite differences of its equations of motion (a route independent of the closed form)."""
    from scipy.linalg import solve_continuous_lyapunov

    h, S = 1e-6, model.states
    A = np.zeros((S, S))
    p0 = p.replace(eps=0.0)
    for j in range(S):
        e = np.zeros(S)
        e[j] = h
        A[:, j] = (model.rhs(0.0, e, p0, 1.0) - model.rhs(0.0, -e, p0, 1.0)) / (2 * h)
    # input: the unit excitation enters as the rhs difference at rest with ε = 1, cos(0) = 1
    B = model.rhs(0.0, np.zeros(S), p.replace(eps=1.0), 0.0) - model.rhs(0.0, np.zeros(S), p0, 0.0)
    P = solve_continuous_lyapunov(A, -np.outer(B, B))
    return float(p.eps**2 * math.pi * P[0, 0])


MINIMAX = _Minimax("minimax", "minimise the peak roll over the band", peaks=True)
MEAN = _Mean("mean", "minimise the band-average roll", quadrature=(96, 768))
HARMONIC = _Harmonic("harmonic", "minimise the roll at one excitation frequency")
H2 = _H2("h2", "minimise the roll variance under white-noise excitation", linear_only=True)
RMS = _Rms("rms", "minimise the RMS roll in the sea state", linear_only=True, quadrature=(240, 1920),
           spectral=True)

#: the objectives by name
OBJECTIVES = {o.name: o for o in (MINIMAX, MEAN, HARMONIC, H2, RMS)}


def get_objective(objective) -> Objective:
    """The objective called ``objective`` (an :class:`Objective` is returned as it is).

    Raises
    ------
    ValueError
        Naming the value and the valid objectives.
    """
    if isinstance(objective, Objective):
        return objective
    try:
        return OBJECTIVES[str(objective)]
    except KeyError:
        raise ValueError(f"unknown objective {objective!r}: valid are {', '.join(OBJECTIVES)}") from None
