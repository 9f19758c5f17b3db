"""The tuning NLP in CasADi, solved by IPOPT with exact derivatives.

One problem is built per (system, objective, number of band points, number of loading
conditions, stroke limit or not) and cached: every numeric input — ε, μ, κ0 of each
condition, the maps from the shared design to each condition, the stroke limits, the
band points and quadrature weights, the scale — is a CasADi *parameter*, and bounds
are call-time inputs, so a study re-solves without rebuilding. A variable that is not
varied is fixed through equal bounds.

Decision variables: the design z = (Q, κ, α) of the reference condition, the epigraph
variable t, and for System II the roots x_ij = R_ij² and slacks y_ij (below). For
condition i the design is Q_i = sQ_i·Q, κ_i = sκ_i·κ, α_i = aα_i + bα_i·α (identity for a
single condition; for several loading conditions of one vessel these maps keep the
absorber's period, damping coefficient and height shared).

Objectives (t is in units of the scale, so that it is of order one):

* ``minimax``/``harmonic``: min t with R_ij² ≤ t·s² at every band point (harmonic: one point);
* ``mean``: min t with Σ_j w_ij R_ij ≤ t·s (Gauss–Legendre weights on the band);
* ``h2``: min t with ∫₀^∞ R_i² dη ≤ t·s (linear models; closed form
  :func:`~stabilizer.systems.system_i.linear_h2`), plus the Hurwitz conditions a4 > 0 and
  a1a2a3 − a0a3² − a1²a4 > 0 that make the closed form valid.

Robust (several conditions): the epigraph bounds every condition, so t is the worst case.

System II's largest root. x_ij is a root of P(x) = c3x³ + c2x² + c1x − ε² (eq. 19). To
keep IPOPT from settling on a smaller root, x_ij must be the *largest* real root, which is
exactly: P(x + s)/s = c3s² + (3c3x + c2)s + P'(x) has no positive root s, i.e.

    P'(x) ≥ 0   and   (3c3x + c2 ≥ 0  or  (3c3x + c2)² ≤ 4c3P'(x)).

With a slack y ≥ 0 this becomes smooth: y² ≤ 4c3P'(x) and 3c3x + c2 + y ≥ 0. At the middle
root P' < 0, and at the smallest of three the quadratic has two positive roots, so both
are infeasible. The epigraph thus bounds the largest root, stable or not — hence also the
largest stable one (a conservative bound where the largest root is Hopf-unstable).
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np

from ..params import derived_groups
from ..systems import System, get_system
from ..systems.system_i import LinearSystem, linear_h2, linear_response_squared
from ..systems.system_ii import cubic_coefficients

__all__ = ["TuningNLP", "get_nlp", "Condition", "OBJECTIVES", "DESIGN"]

OBJECTIVES = ("minimax", "mean", "harmonic", "h2", "rms")
DESIGN = ("Q", "kappa", "alpha")

#: per-condition parameters, in order
_COND = ("eps", "mu", "kappa0", "sQ", "sK", "aA", "bA", "stroke", "weight")

#: margin on the Hurwitz conditions of the h2 objective (relative)
_HURWITZ_MARGIN = 1e-9


@dataclass(frozen=True)
class Condition:
    """One loading condition: its fixed parameters and the map from the shared design.

    ``stroke`` is the stroke limit r_max in units of that condition's l (inf: none);
    ``weight`` the probability of a sea state (the ``rms`` objective's scatter diagram).
    """

    eps: float
    mu: float
    kappa0: float
    sQ: float = 1.0
    sK: float = 1.0
    aA: float = 0.0
    bA: float = 1.0
    stroke: float = float("inf")
    weight: float = 1.0

    def design(self, Q, kappa, alpha):
        """(Q_i, κ_i, α_i) of this condition for the shared design (Q, κ, α)."""
        return self.sQ * Q, self.sK * kappa, self.aA + self.bA * alpha


class TuningNLP:
    """A built tuning problem; call :meth:`solve` with parameters and bounds.

    Band points come in two kinds: ``n_points`` fixed points (parameters: the quadrature
    nodes, the exchange method's slots) and ``n_peaks`` *peak points* per condition whose
    η is a decision variable held at a stationary point of R by dR²/dη = 0 (local
    reduction: the minimax then sees the exact local maxima, not the nearest grid point).
    """

    def __init__(self, system: System, objective: str, n_points: int, n_conditions: int, stroke: bool,
                 n_peaks: int = 0):
        import casadi as ca

        if objective not in OBJECTIVES:
            raise ValueError(f"unknown objective {objective!r}: valid are {', '.join(OBJECTIVES)}")
        linear = isinstance(system, LinearSystem)
        if objective in ("h2", "rms") and not linear:
            raise ValueError(f"objective {objective!r} needs a linear model (system I or tmd); System II's "
                             "irregular-sea response needs the Monte Carlo of the full equations")
        if n_peaks and objective != "minimax":
            raise ValueError("peak points belong to the minimax objective")
        self.system, self.objective = system, objective
        self.n, self.k, self.stroke, self.n_peaks = n_points, n_conditions, stroke, n_peaks
        self.linear = linear
        n, k, m = n_points, n_conditions, n_peaks

        z = ca.SX.sym("z", 3)
        t = ca.SX.sym("t")
        cond = ca.SX.sym("cond", len(_COND), k)
        eta = ca.SX.sym("eta", n, k)
        weight = ca.SX.sym("w", n, k)
        scale = ca.SX.sym("scale")
        eta_p = ca.SX.sym("eta_p", m, k)
        parts_x = [z, t]
        if not linear:
            xr, ys = ca.SX.sym("x", n, k), ca.SX.sym("y", n, k)
            parts_x += [ca.vec(xr), ca.vec(ys)]
        parts_x.append(ca.vec(eta_p))
        if not linear:
            xp, yp = ca.SX.sym("xp", m, k), ca.SX.sym("yp", m, k)
            parts_x += [ca.vec(xp), ca.vec(yp)]
        x = ca.vertcat(*parts_x)
        p = ca.vertcat(ca.vec(cond), ca.vec(eta), ca.vec(weight), scale)

        g, lbg, ubg, epigraph = [], [], [], []

        def add(expr, lo, hi, epi=False):
            g.append(expr)
            size = expr.shape[0] * expr.shape[1]
            lbg.append(np.full(size, lo))
            ubg.append(np.full(size, hi))
            epigraph.append(np.full(size, epi))

        def amplitudes(design, e, roots=None, slack=None):
            """R² and stroke² at the points e (adding System II's root conditions)."""
            eps, mu, k0, Q, kap, alp = design
            if linear:
                _, mb, q2 = derived_groups(mu, alp)
                A2, r2 = linear_response_squared(Q, kap, k0, mb, system.coupling_expr(q2, alp, e), e)
                return eps * eps * A2, eps * eps * r2, None
            (c3, c2, c1, _), hp, den = cubic_coefficients(Q, kap, alp, mu, k0, eps, e)
            P = ((c3 * roots + c2) * roots + c1) * roots
            dP = (3.0 * c3 * roots + 2.0 * c2) * roots + c1
            add(P / (eps * eps) - 1.0, 0.0, 0.0)  # x is a root of eq. (19)
            add(dP, 0.0, ca.inf)  # ... where P increases
            add(4.0 * c3 * dP - slack * slack, 0.0, ca.inf)  # ... and no larger root:
            add(3.0 * c3 * roots + c2 + slack, 0.0, ca.inf)  # P(x+s)/s > 0 for s > 0
            return roots, hp * hp * roots * roots / (16.0 * den), P  # eq. (18) squared

        rms_terms = []
        for i in range(k):
            eps, mu, k0, sQ, sK, aA, bA, rmax, prob = (cond[j, i] for j in range(len(_COND)))
            design = (eps, mu, k0, sQ * z[0], sK * z[1], aA + bA * z[2])
            Q, kap, alp = design[3:]
            R2, stroke2, _ = amplitudes(design, eta[:, i], *(() if linear else (xr[:, i], ys[:, i])))
            if objective in ("minimax", "harmonic"):
                add(R2 / (scale * scale) - t, -ca.inf, 0.0, epi=True)
            elif objective == "mean":
                add(ca.dot(weight[:, i], ca.sqrt(R2)) / scale - t, -ca.inf, 0.0, epi=True)
            elif objective == "rms":  # σ of this sea state: the weights hold quadrature × S_ε(η)
                rms_terms.append(prob * ca.sqrt(ca.dot(weight[:, i], R2) / (eps * eps)))
            else:  # h2
                _, mb, q2 = derived_groups(mu, alp)
                k12, k21 = system.cross_stiffness_expr(mb, q2)
                h2 = eps * eps * linear_h2(Q, kap, k0, mb, alp, k12, k21)
                add(h2 / scale - t, -ca.inf, 0.0, epi=True)
                m12, m21 = mb * (1 + alp), 1 + alp
                a0, a1 = 1 - m12 * m21, k0 + kap
                a2 = 1 + Q * Q + k0 * kap - m12 * k21 - k12 * m21
                a3, a4 = k0 * Q * Q + kap, Q * Q - k12 * k21
                add(a4, _HURWITZ_MARGIN, ca.inf)
                add(a1 * a2 * a3 - a0 * a3 * a3 - a1 * a1 * a4, _HURWITZ_MARGIN, ca.inf)
            if stroke:
                add(stroke2 / (rmax * rmax) - 1.0, -ca.inf, 0.0)
            if m:
                e = eta_p[:, i]
                if linear:
                    R2p, _, _ = amplitudes(design, e)
                    slope = ca.diag(ca.jacobian(R2p, e)) / R2p  # d log R² / dη = 0
                else:
                    R2p, _, P = amplitudes(design, e, xp[:, i], yp[:, i])
                    slope = ca.diag(ca.jacobian(P, e)) / (eps * eps)  # ∂P/∂η = 0 ⇔ dx/dη = 0
                add(slope, 0.0, 0.0)
                add(R2p / (scale * scale) - t, -ca.inf, 0.0, epi=True)

        if rms_terms:  # the probability-weighted mean σ over the sea states
            add(sum(rms_terms) / scale - t, -ca.inf, 0.0, epi=True)

        self.g_expr = ca.vertcat(*g)
        self.lbg = np.concatenate(lbg)
        self.ubg = np.concatenate(ubg)
        #: rows of g of the form "value − t ≤ 0"
        self.epigraph_rows = np.concatenate(epigraph)
        self.nx = x.shape[0]
        self.np = p.shape[0]
        nlp = {"x": x, "p": p, "f": t, "g": self.g_expr}
        opts = {
            "ipopt.print_level": 0, "print_time": 0, "ipopt.sb": "yes",
            "ipopt.tol": 1e-10, "ipopt.acceptable_tol": 1e-7, "ipopt.max_iter": 500,
            "ipopt.mu_strategy": "adaptive", "ipopt.constr_viol_tol": 1e-10,
        }
        self.solver = ca.nlpsol("tuning", "ipopt", nlp, opts)
        self._nlp, self._opts = nlp, opts
        #: the constraint function and its Jacobian, for derivative checks
        self.g_fun = ca.Function("g", [x, p], [self.g_expr])
        self.jac_fun = ca.Function("jac_g", [x, p], [ca.jacobian(self.g_expr, x)])

    # -- packing ------------------------------------------------------------------------
    def pack_parameters(self, conditions, eta, weight, scale):
        """Parameter vector from conditions (k), fixed points and weights (n × k)."""
        cond = np.array([[getattr(c, name) for c in conditions] for name in _COND], dtype=float)
        row = _COND.index("stroke")
        cond[row] = np.where(np.isfinite(cond[row]), cond[row], 1.0)
        eta = np.asarray(eta, dtype=float).reshape(self.n, self.k)
        weight = np.asarray(weight, dtype=float).reshape(self.n, self.k)
        return np.concatenate([cond.ravel(order="F"), eta.ravel(order="F"), weight.ravel(order="F"), [scale]])

    def pack_x(self, z, t, roots=None, slack=None, eta_p=None, roots_p=None, slack_p=None):
        """Decision vector: design, t, (System II roots and slacks), peak points (and theirs)."""
        parts = [np.asarray(z, float), [t]]
        if not self.linear:
            parts += [np.asarray(roots, float).ravel(order="F"), np.asarray(slack, float).ravel(order="F")]
        if self.n_peaks:
            parts.append(np.asarray(eta_p, float).ravel(order="F"))
            if not self.linear:
                parts += [np.asarray(roots_p, float).ravel(order="F"), np.asarray(slack_p, float).ravel(order="F")]
        return np.concatenate(parts)

    def peak_slice(self):
        """Where the peak points' η sit in the decision vector."""
        start = 4 + (0 if self.linear else 2 * self.n * self.k)
        return slice(start, start + self.n_peaks * self.k)

    def epigraph_level(self, x, p) -> float:
        """The smallest t that satisfies the epigraph rows at x (with x's t ignored)."""
        x = np.array(x, dtype=float)
        x[3] = 0.0
        gval = np.asarray(self.g_fun(x, p)).ravel()
        return float(np.max(gval[self.epigraph_rows]))

    def bounds(self, lbz, ubz, band=None):
        lbx = np.full(self.nx, -np.inf)
        ubx = np.full(self.nx, np.inf)
        lbx[:3], ubx[:3] = lbz, ubz
        lbx[3] = 0.0
        if not self.linear:
            lbx[4:] = 0.0  # roots x = R² ≥ 0 and slacks y ≥ 0 (peak η re-bounded below)
        if self.n_peaks:
            sl = self.peak_slice()
            lbx[sl], ubx[sl] = band
        return lbx, ubx

    def solve(self, x0, p, lbz, ubz, band=None):
        """One IPOPT solve. Returns (x, stats)."""
        lbx, ubx = self.bounds(lbz, ubz, band)
        sol = self.solver(x0=x0, p=p, lbx=lbx, ubx=ubx, lbg=self.lbg, ubg=self.ubg)
        return np.asarray(sol["x"]).ravel(), self.solver.stats()


@functools.lru_cache(maxsize=64)
def _cached(system_name: str, objective: str, n_points: int, n_conditions: int, stroke: bool,
            n_peaks: int) -> TuningNLP:
    return TuningNLP(get_system(system_name), objective, n_points, n_conditions, stroke, n_peaks)


def get_nlp(system: System | str, objective: str, n_points: int, n_conditions: int = 1,
            stroke: bool = False, n_peaks: int = 0) -> TuningNLP:
    """The (cached) tuning problem for this structure; built on first use."""
    name = system if isinstance(system, str) else system.name
    return _cached(name, objective, int(n_points), int(n_conditions), bool(stroke), int(n_peaks))
