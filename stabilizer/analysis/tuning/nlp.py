"""The tuning NLP in CasADi, solved by IPOPT with exact derivatives.

One problem is built per (model, objective, number of band points, number of loading
conditions, stroke limit or not, number of peak points) and cached: every numeric input —
each condition's parameters, the maps from the shared design to each condition, the stroke
limits, the band points and quadrature weights, the scale — is a CasADi *parameter*, and
bounds are call-time inputs, so a study re-solves without rebuilding. A variable that is not
varied is fixed through equal bounds.

Decision variables: the design z (the model's design variables, e.g. (Q, κ, α), and μ for the
ship models) of the
reference condition, the epigraph variable t, the peak points' η (minimax), and the variables
a model adds for its response (System II: the roots x_ij = R_ij² and slacks y_ij, see
:meth:`~stabilizer.models.system_ii.SystemII.nlp_response`). For condition i the design is
affine in z, per variable: d_i = scale_i·d + offset_i (identity for a single condition; for
several loading conditions of one vessel these maps keep the absorber's period, damping
coefficient and height shared).

The objective (:mod:`.objectives`) adds its terms in the epigraph form "value − t ≤ 0",
with t in units of the scale so that it is of order one; the robust problem (several
conditions) bounds every condition, so t is the worst case.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass, field

import numpy as np

from ...models.base import Model
from ...models.registry import get_model
from .objectives import get_objective

__all__ = ["TuningNLP", "get_nlp", "Condition", "Block"]


@dataclass(frozen=True)
class Condition:
    """One loading condition: its fixed parameters and the map from the shared design.

    Attributes
    ----------
    fixed : dict
        The condition's parameter values (name → value); design entries are ignored (the
        design supplies them).
    scale, offset : dict
        Per design variable, the affine map d_i = scale·d + offset from the shared design
        (defaults 1 and 0).
    stroke : float
        The stroke limit r_max in units of that condition's l (inf: none).
    gm_loss : float
        The accepted free-surface loss of GM, ΔGM/GM (inf: none; :meth:`Model.gm_loss`).
    weight : float
        The probability of a sea state (the ``rms`` objective's scatter diagram).
    link : DesignLink or None
        Parameters that follow the design (:mod:`stabilizer.models.links`: a tank's μ and α follow
        its fill, which Q stands for), with their stroke limits (a tank's level limits).
    """

    fixed: dict
    scale: dict = field(default_factory=dict)
    offset: dict = field(default_factory=dict)
    stroke: float = float("inf")
    weight: float = 1.0
    gm_loss: float = float("inf")
    link: object = None

    def design(self, z: dict) -> dict:
        """This condition's design values for the shared design ``z`` (name → value)."""
        return {name: self.scale.get(name, 1.0) * value + self.offset.get(name, 0.0) for name, value in z.items()}

    def values(self, z: dict) -> dict:
        """Every parameter value at the shared design ``z``: fixed, designed, then linked."""
        values = {**self.fixed, **self.design(z)}
        return values if self.link is None else self.link.apply(values)

    def params(self, model: Model, z: dict):
        """This condition's (validated) parameters at the shared design ``z``."""
        return model.params_type(**self.values(z))

    def stroke_limit(self, z: dict) -> float:
        """The stroke limit at design ``z``: the condition's own and its link's (units of l)."""
        own = self.stroke
        return own if self.link is None else min(own, self.link.stroke_limit(self.values(z)))

    @property
    def limited(self) -> bool:
        """Whether the stroke is limited (by the condition or by its link)."""
        return math.isfinite(self.stroke) or (self.link is not None and self.link.limits_stroke)


@dataclass
class Block:
    """Decision variables a model (or the NLP) added for one condition and point set."""

    name: str
    condition: int
    points: str  # "fixed" (the band points) or "peak" (the minimax's peak points)
    symbol: object
    lower: float
    upper: float
    init: object = None  # init(params, eta) -> initial values, or None (zeros)
    start: int = 0

    @property
    def key(self) -> tuple:
        return self.name, self.condition, self.points

    @property
    def size(self) -> int:
        return self.symbol.shape[0]


class TuningNLP:
    """A built tuning problem; call :meth:`solve` with parameters and bounds.

    Band points come in two kinds: ``n_points`` fixed points (parameters: the quadrature
    nodes, the exchange method's slots) and ``n_peaks`` *peak points* per condition whose
    η is a decision variable held at a stationary point of R (local reduction: the minimax
    then sees the exact local maxima, not the nearest grid point).
    """

    def __init__(self, model: Model, objective, n_points: int, n_conditions: int, stroke: bool,
                 n_peaks: int = 0, gm_limit: bool = False, link=None):
        import casadi as ca

        model = get_model(model)
        objective = get_objective(objective)
        objective.check_model(model)
        if n_peaks and not objective.peaks:
            raise ValueError("peak points belong to the minimax objective")
        self.model, self.objective = model, objective
        self.n, self.k, self.stroke, self.n_peaks, self.gm_limit = n_points, n_conditions, stroke, n_peaks, gm_limit
        self.link = link  # the kind (class) of design link, or None
        self.design = tuple(model.design)
        names = model.params_type.field_names()
        nd, npar = len(self.design), len(names)
        n, k, m = n_points, n_conditions, n_peaks
        self._base_rows = npar + 2 * nd + 3  # parameters, (scale, offset) per design variable, stroke, weight, GM loss
        self._rows = self._base_rows + (link.size if link is not None else 0)  # and the link's constants

        z = ca.SX.sym("z", nd)
        t = ca.SX.sym("t")
        cond = ca.SX.sym("cond", self._rows, k)
        eta = ca.SX.sym("eta", n, k)
        weight = ca.SX.sym("w", n, k)
        scale = ca.SX.sym("scale")
        self.blocks: list[Block] = []
        self._g, self._lbg, self._ubg, self._epigraph = [], [], [], []
        self._context = (0, "fixed")

        for i in range(k):
            column = [cond[j, i] for j in range(self._rows)]
            values = dict(zip(names, column[:npar]))
            for d, name in enumerate(self.design):
                values[name] = column[npar + 2 * d] * z[d] + column[npar + 2 * d + 1]
            rmax, prob, gmax = column[npar + 2 * nd], column[npar + 2 * nd + 1], column[npar + 2 * nd + 2]
            constants = column[self._base_rows:]
            if link is not None:
                values.update(link.expressions(values, constants))
            p = model.params_type.symbolic([values[name] for name in names])
            self._context = (i, "fixed")
            resp = model.nlp_response(self, p, eta[:, i])
            objective.add(self, p, resp, weight[:, i], prob, scale, t)
            if stroke:
                self.constraint(resp.r2 / (rmax * rmax) - 1.0, -ca.inf, 0.0)
            if link is not None:
                for limit in link.stroke_limits(values, constants):  # e.g. a tank's level limits
                    self.constraint(limit, 0.0, ca.inf)
                    self.constraint(resp.r2 / (limit * limit) - 1.0, -ca.inf, 0.0)
            for expr, lo, hi in model.design_constraints(p):
                self.constraint(expr, lo, hi)
            loss = model.gm_loss(p) if gm_limit else None
            if loss is not None:
                self.constraint(loss - gmax, -ca.inf, 0.0)  # the accepted GM loss
            if m:
                e = self.variable("eta_p", m, lower=-ca.inf, upper=ca.inf, points="peak")
                self._context = (i, "peak")
                resp_p = model.nlp_response(self, p, e)
                if resp_p.stationary is not None:
                    slope = resp_p.stationary()
                else:
                    slope = ca.diag(ca.jacobian(resp_p.R2, e)) / resp_p.R2  # d log R² / dη = 0
                self.constraint(slope, 0.0, 0.0)
                self.constraint(resp_p.R2 / (scale * scale) - t, -ca.inf, 0.0, epigraph=True)
        objective.close(self, scale, t)

        start = nd + 1
        for block in self.blocks:
            block.start = start
            start += block.size
        x = ca.vertcat(z, t, *[b.symbol for b in self.blocks])
        p_all = ca.vertcat(ca.vec(cond), ca.vec(eta), ca.vec(weight), scale)
        self.g_expr = ca.vertcat(*self._g)
        self.lbg = np.concatenate(self._lbg)
        self.ubg = np.concatenate(self._ubg)
        #: rows of g of the form "value − t ≤ 0"
        self.epigraph_rows = np.concatenate(self._epigraph)
        self.nx = x.shape[0]
        self.np = p_all.shape[0]
        nlp = {"x": x, "p": p_all, "f": t, "g": self.g_expr}
        opts = {
            "ipopt.print_level": 0, "print_time": 0, "ipopt.sb": "yes",
            "ipopt.tol": 1e-10, "ipopt.acceptable_tol": 1e-7, "ipopt.max_iter": 500,
            "ipopt.mu_strategy": "adaptive", "ipopt.constr_viol_tol": 1e-10,
        }
        self.solver = ca.nlpsol("tuning", "ipopt", nlp, opts)
        #: the constraint function and its Jacobian, for derivative checks
        self.g_fun = ca.Function("g", [x, p_all], [self.g_expr])
        self.jac_fun = ca.Function("jac_g", [x, p_all], [ca.jacobian(self.g_expr, x)])

    # -- building (called by the models and the objectives) ---------------------------------
    def variable(self, name: str, size: int, *, lower: float = 0.0, upper: float = math.inf, init=None,
                 points: str | None = None):
        """Add ``size`` decision variables for the current condition and point set; returns
        their CasADi symbol. ``init(params, eta)`` gives their initial values at solve time
        (default zeros)."""
        import casadi as ca

        i, kind = self._context
        kind = points or kind
        symbol = ca.SX.sym(f"{name}_{kind}_{i}", size)
        self.blocks.append(Block(name, i, kind, symbol, lower, upper, init))
        return symbol

    def constraint(self, expr, lower: float, upper: float, *, epigraph: bool = False) -> None:
        """Add the constraint lower ≤ expr ≤ upper (elementwise); ``epigraph``: of the form
        "value − t ≤ 0"."""
        size = expr.shape[0] * expr.shape[1]
        self._g.append(expr)
        self._lbg.append(np.full(size, lower))
        self._ubg.append(np.full(size, upper))
        self._epigraph.append(np.full(size, epigraph))

    # -- packing ------------------------------------------------------------------------
    def pack_parameters(self, conditions, eta, weight, scale):
        """Parameter vector from conditions (k), fixed points and weights (n × k)."""
        names = self.model.params_type.field_names()
        cond = np.zeros((self._rows, self.k))
        for i, c in enumerate(conditions):
            values = [float(c.fixed.get(name, 0.0)) if name not in self.design else 0.0 for name in names]
            for name in self.design:
                values += [float(c.scale.get(name, 1.0)), float(c.offset.get(name, 0.0))]
            # a condition without a limit of its own gets none (1e12 l), also where others have one
            values += [c.stroke if math.isfinite(c.stroke) else 1e12, c.weight,
                       c.gm_loss if math.isfinite(c.gm_loss) else 1e3]
            if self.link is not None:
                if type(c.link) is not self.link:
                    raise ValueError(f"every condition of this problem needs a {self.link.__name__}")
                values += list(c.link.constants)
            cond[:, i] = values
        eta = np.asarray(eta, dtype=float).reshape(self.n, self.k)
        weight = np.asarray(weight, dtype=float).reshape(self.n, self.k)
        return np.concatenate([cond.ravel(order="F"), eta.ravel(order="F"), weight.ravel(order="F"), [scale]])

    def pack_x(self, z, t, blocks: dict | None = None):
        """Decision vector: design, t, and each block's values (``blocks``: key → array;
        missing blocks are zero)."""
        x = np.zeros(self.nx)
        x[: len(self.design)] = np.asarray(z, float)
        x[len(self.design)] = t
        for block in self.blocks:
            if blocks and block.key in blocks:
                x[block.start: block.start + block.size] = np.asarray(blocks[block.key], float).ravel()
        return x

    def initial_x(self, z, t, cond_params, eta, peaks=None):
        """Decision vector at design z: each block from its ``init`` at that condition's
        parameters and points (peak points: ``peaks``, m × k)."""
        values = {}
        for block in self.blocks:
            e = eta[:, block.condition] if block.points == "fixed" else peaks[:, block.condition]
            if block.name == "eta_p":
                values[block.key] = e
            elif block.init is not None:
                values[block.key] = block.init(cond_params[block.condition], e)
        return self.pack_x(z, t, values)

    def peak_values(self, x):
        """The peak points' η in ``x``, shape (m × k)."""
        out = np.zeros((self.n_peaks, self.k))
        for block in self.blocks:
            if block.name == "eta_p":
                out[:, block.condition] = x[block.start: block.start + block.size]
        return out

    def epigraph_level(self, x, p) -> float:
        """The smallest t that satisfies the epigraph rows at x (with x's t ignored)."""
        x = np.array(x, dtype=float)
        x[len(self.design)] = 0.0
        gval = np.asarray(self.g_fun(x, p)).ravel()
        return float(np.max(gval[self.epigraph_rows]))

    def bounds(self, lbz, ubz, band=None):
        lbx = np.full(self.nx, -np.inf)
        ubx = np.full(self.nx, np.inf)
        nd = len(self.design)
        lbx[:nd], ubx[:nd] = lbz, ubz
        lbx[nd] = 0.0
        for block in self.blocks:
            sl = slice(block.start, block.start + block.size)
            if block.name == "eta_p":
                lbx[sl], ubx[sl] = band
            else:
                lbx[sl], ubx[sl] = block.lower, block.upper
        return lbx, ubx

    def solve(self, x0, p, lbz, ubz, band=None):
        """One IPOPT solve. Returns (x, stats)."""
        lbx, ubx = self.bounds(lbz, ubz, band)
        sol = self.solver(x0=x0, p=p, lbx=lbx, ubx=ubx, lbg=self.lbg, ubg=self.ubg)
        return np.asarray(sol["x"]).ravel(), self.solver.stats()


@functools.lru_cache(maxsize=64)
def _cached(model: Model, objective: str, n_points: int, n_conditions: int, stroke: bool,
            n_peaks: int, gm_limit: bool, link) -> TuningNLP:
    return TuningNLP(model, objective, n_points, n_conditions, stroke, n_peaks, gm_limit, link)


def get_nlp(model: Model | str, objective, n_points: int, n_conditions: int = 1,
            stroke: bool = False, n_peaks: int = 0, gm_limit: bool = False, link=None) -> TuningNLP:
    """The (cached) tuning problem for this structure; built on first use. ``link`` is the kind
    (class) of the conditions' design link, or None; its constants are parameters."""
    return _cached(get_model(model), get_objective(objective).name, int(n_points), int(n_conditions), bool(stroke),
                   int(n_peaks), bool(gm_limit), link)
