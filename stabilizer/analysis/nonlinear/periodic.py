"""Exact periodic responses of the full equations, continued in η, with Floquet stability.

A T-periodic response (T = 2π/η) is a fixed point of the period map: G(y0, η) =
P(y0; η) − y0 = 0 (shooting). Its Jacobian [M − I, ∂P/∂η] comes with the compiled period
map (:mod:`.compiled`); M is the monodromy matrix, whose eigenvalues are the Floquet
multipliers: the orbit is stable when all lie inside the unit circle.

Branches are traced by pseudo-arclength continuation in (y0, η): a tangent predictor
and a Newton corrector on [G; t·(X − X_pred)] = 0, so folds are passed. Wherever a step
crosses one of the requested frequencies the orbit there is computed exactly (Newton at
fixed η), so every branch reports at every requested η it covers — several records per η
where branches coexist.

Completeness: the up and down sweeps of :func:`~stabilizer.nonlinear.simulate.simulate`
are run as well; every periodic state they land on that no traced branch contains seeds a
new continuation (both directions). So every branch a sweep can reach is traced.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ...models.base import Model
from ...models.registry import get_model
from .compiled import DEFAULT_STEPS, param_vector, period_map
from .simulate import orbit_extremes, simulate

__all__ = ["periodic_orbits", "PeriodicResult", "Continuation", "shooting_residual", "SWEEP_PERIODS"]

#: forcing periods the seeding sweeps may use per frequency
SWEEP_PERIODS = 600


@dataclass(frozen=True)
class PeriodicResult:
    """Periodic orbits at the requested frequencies, on every branch found.

    Record arrays (one entry per orbit at a requested η): ``eta``, ``branch``, ``R``
    (max |φ|), ``phi_max``, ``phi_min``, ``w_max``, ``w_min``, ``w_mean``, ``stable``,
    ``floquet_max`` (largest |multiplier|), ``multipliers`` (M × S), ``states`` (S × M), S = 2·dof.
    ``path`` holds each branch's continuation points (η, R-proxy) for plotting.
    """

    model: Model
    params: object
    eta: np.ndarray
    branch: np.ndarray
    R: np.ndarray
    phi_max: np.ndarray
    phi_min: np.ndarray
    w_max: np.ndarray
    w_min: np.ndarray
    w_mean: np.ndarray
    stable: np.ndarray
    floquet_max: np.ndarray
    multipliers: np.ndarray = field(repr=False)
    states: np.ndarray = field(repr=False)
    paths: list = field(default_factory=list, repr=False)
    status: str = "ok"
    message: str = ""

    def solutions(self) -> list[dict]:
        """One record per orbit (the ``stabilizer periodic --json`` contract)."""
        keys = ("eta", "branch", "R", "phi_max", "phi_min", "w_max", "w_min", "w_mean", "stable", "floquet_max")
        out = []
        for i in range(self.eta.size):
            rec = {}
            for k in keys:
                v = getattr(self, k)[i]
                rec[k] = bool(v) if k == "stable" else int(v) if k == "branch" else float(v)
            out.append(rec)
        return out

    def to_frame(self):
        import pandas as pd

        return pd.DataFrame.from_records(self.solutions())

    def to_dict(self) -> dict:
        return {"system": self.model.system, "model": self.model.family, "params": self.params.as_dict(), "status": self.status,
                "message": self.message, "solutions": self.solutions()}

    def plot(self, ax=None, **kwargs):
        from ...output.plotting import plot_periodic

        return plot_periodic(self, ax=ax, **kwargs)


class Continuation:
    """Pseudo-arclength continuation of the zeros of a residual g(x, η) = 0, x ∈ Rⁿ.

    ``residual(X)`` with X = (x, η) returns (g, J): g (n,) and its Jacobian J (n × (n+1)).
    Requested frequencies crossed by a traced path are landed on exactly (Newton at fixed η).
    """

    def __init__(self, residual, n, grid, tol):
        self.residual, self.n, self.grid, self.tol = residual, n, np.sort(grid), tol
        self.lo, self.hi = self.grid[0], self.grid[-1]
        self.span = self.hi - self.lo
        #: the largest arclength step in (x, η): a tenth of the band (the step control and
        #: the exact landing at every requested η keep the accuracy)
        self.ds_max = max(0.1 * self.span, 1e-6)

    def correct_fixed_eta(self, x, eta, max_iter=12):
        """Newton at fixed η. Returns (x, converged, Jacobian at the solution)."""
        x = np.asarray(x, float).copy()
        for _ in range(max_iter):
            g, J = self.residual(np.concatenate([x, [eta]]))
            if np.max(np.abs(g)) < 0.1 * self.tol:
                return x, True, J
            step = np.linalg.solve(J[:, : self.n], -g)
            if not np.all(np.isfinite(step)):
                break
            x = x + step
        return x, False, None

    @staticmethod
    def tangent(J, previous=None):
        """Unit null vector of the n × (n+1) Jacobian, oriented along ``previous``."""
        _, _, vt = np.linalg.svd(J)
        t = vt[-1]
        if previous is not None and np.dot(t, previous) < 0:
            t = -t
        return t / np.linalg.norm(t)

    def trace(self, X0, direction, max_steps=4000):
        """Follow the branch from X0 (on it) in ``direction`` (+1: increasing η first).

        Step control: a step is accepted when Newton converges in at most five iterations
        and the tangent turns by less than ~18° (cos > 0.95), which keeps the corrector on
        the branch at folds; the step grows by 1.5 after easy steps and halves on rejection.
        """
        X = X0.copy()
        _, J = self.residual(X)
        t = self.tangent(J)
        if np.sign(t[-1]) != np.sign(direction) and abs(t[-1]) > 1e-12:
            t = -t
        points = [X.copy()]
        ds = 0.25 * self.ds_max
        for _ in range(max_steps):
            Xp = X + ds * t
            Xn, ok, J, iterations = self._correct(Xp, t)
            t_new = self.tangent(J, previous=t) if ok else None
            if not ok or np.dot(t_new, t) < 0.95:
                ds *= 0.5
                if ds < 1e-9:
                    break
                continue
            t = t_new
            X = Xn
            points.append(X.copy())
            if X[-1] < self.lo - 1e-12 or X[-1] > self.hi + 1e-12:
                break
            if len(points) > 10 and np.linalg.norm(X - X0) < 0.5 * ds and np.dot(t, points[1] - X0) > 0:
                break  # closed loop (an isola) back at the start
            if iterations <= 2:
                ds = min(ds * 1.5, self.ds_max)
        return np.array(points)

    def _correct(self, Xp, t, max_iter=5):
        X = Xp.copy()
        for it in range(max_iter + 1):
            g, J = self.residual(X)
            if np.max(np.abs(g)) < 0.1 * self.tol:
                return X, True, J, it
            if it == max_iter:
                break
            F = np.concatenate([g, [np.dot(t, X - Xp)]])
            step = np.linalg.solve(np.vstack([J, t]), -F)
            if not np.all(np.isfinite(step)):
                break
            X = X + step
        return X, False, None, max_iter

    def land(self, path):
        """Exact solutions at every requested η crossed by a traced path: (η, x, J) list."""
        out = []
        for a, b in zip(path[:-1], path[1:]):
            lo, hi = sorted((a[-1], b[-1]))
            if hi == lo:
                continue
            for e in self.grid[(self.grid >= lo) & (self.grid <= hi)]:
                w = (e - a[-1]) / (b[-1] - a[-1])
                x, ok, J = self.correct_fixed_eta(a[:-1] + w * (b[:-1] - a[:-1]), e)
                if ok:
                    out.append((e, x, J))
        return out


def shooting_residual(pm, p):
    """g(y0, η) = P(y0; η) − y0 and its Jacobian [M − I, ∂P/∂η] from the period map."""
    S = pm.states
    eye = np.hstack([np.eye(S), np.zeros((S, 1))])

    def residual(X):
        yT, J = pm.run_flow(X[:S, None], p, np.array([X[S]]))
        return yT[:, 0] - X[:S], J[0] - eye

    return residual


def periodic_orbits(model: Model | str, params, eta, *, tol: float = 1e-10, sweeps: bool = True,
                    steps: int = DEFAULT_STEPS) -> PeriodicResult:
    """Every periodic branch over the frequencies ``eta``, by continuation, with stability.

    Parameters
    ----------
    model : Model or str
    params : Params
    eta : array_like
        The frequencies to report at (sorted; the band is their range).
    tol : float
        Newton tolerance on the period map (absolute, on the state).
    sweeps : bool
        Seed extra branches from up and down sweeps (see the module docstring).
    steps : int
        Fixed steps of the compiled period map per forcing period.

    Returns
    -------
    PeriodicResult
    """
    model = get_model(model)
    grid = np.unique(np.atleast_1d(np.asarray(eta, dtype=float)))
    if grid.size < 1 or np.any(grid <= 0) or not np.all(np.isfinite(grid)):
        raise ValueError("periodic orbits need finite frequencies > 0")
    pm = period_map(model, steps)
    p = param_vector(params)
    S = pm.states
    cont = Continuation(shooting_residual(pm, p), S, grid, tol)
    landed, paths = [], []
    if grid.size == 1:  # one frequency: shooting from the states reached from rest and by sweeps into it
        _single_frequency(model, params, grid[0], cont, landed, sweeps)
        return _result(model, params, pm, p, grid, landed, paths)

    seeds = []
    start = simulate(model, params, grid[:1])
    seeds.append((grid[0], start.final_states[:, 0]))
    sims = []
    if sweeps:  # only to seed branches: a response not periodic within 600 periods seeds nothing
        sims = [simulate(model, params, grid, sweep=s, max_periods=SWEEP_PERIODS) for s in ("up", "down")]


    def on_known_branch(e, y):
        return any(abs(e0 - e) < 1e-12 and np.max(np.abs(y0 - y)) < 1e-6 for e0, y0, _, _ in landed)

    def trace_from(e, y, directions):
        y, ok, _ = cont.correct_fixed_eta(y, e)
        if not ok or on_known_branch(e, y):
            return
        branch = len(paths)
        X0 = np.concatenate([y, [e]])
        for d in directions:
            path = cont.trace(X0, d)
            paths.append(path)
            for e1, y1, J1 in cont.land(path):
                if not on_known_branch(e1, y1):
                    landed.append((e1, y1, J1[:, :S] + np.eye(S), branch))  # monodromy M

    trace_from(*seeds[0], (+1,))
    for sim in sims:
        for i in np.flatnonzero(sim.multiplicity == 1):
            if not on_known_branch(sim.eta[i], sim.final_states[:, i]):
                trace_from(sim.eta[i], sim.final_states[:, i], (+1, -1))

    return _result(model, params, pm, p, grid, landed, paths)


def _single_frequency(model, params, e, cont, landed, sweeps) -> None:
    """The periodic orbits at one frequency ``e``: Newton on the period map from the steady state
    reached from rest and (``sweeps``) from up and down sweeps ending at ``e`` (coexisting
    orbits); each distinct converged orbit is one branch."""
    starts = [simulate(model, params, np.array([e])).final_states[:, 0]]
    if sweeps:
        for grid, sweep in ((np.linspace(0.9 * e, e, 12), "up"), (np.linspace(e, 1.1 * e, 12), "down")):
            sim = simulate(model, params, grid, sweep=sweep, max_periods=SWEEP_PERIODS)
            i = int(np.argmin(np.abs(sim.eta - e)))
            if sim.multiplicity[i] == 1:
                starts.append(sim.final_states[:, i])
    for y0 in starts:
        y, ok, J = cont.correct_fixed_eta(y0, e)
        if ok and not any(np.max(np.abs(y1 - y)) < 1e-6 for _, y1, _, _ in landed):
            S = cont.n
            landed.append((e, y, J[:, :S] + np.eye(S), len(landed)))


def _result(model, params, pm, p, grid, landed, paths) -> PeriodicResult:
    landed.sort(key=lambda r: (r[0], r[3]))
    if not landed:
        raise RuntimeError("no periodic orbit found: the response is not periodic at the first frequency")
    E = np.array([r[0] for r in landed])
    Y = np.array([r[1] for r in landed]).T
    mult = np.array([np.linalg.eigvals(r[2]) for r in landed])
    branch = np.array([r[3] for r in landed])
    ext = orbit_extremes(pm, Y, p, E)
    phi_max, phi_min, w_max, w_min, w_mean = ext
    fmax = np.max(np.abs(mult), axis=1)
    stable = fmax < 1.0
    n_branches = len(set(branch.tolist()))
    message = (f"{E.size} orbits at {np.unique(E).size} of {grid.size} frequencies on {n_branches} "
               f"branch{'es' if n_branches != 1 else ''}, {int(np.sum(~stable))} unstable")
    missing = grid.size - np.unique(E).size
    if missing:
        message += f"; {missing} frequencies have no periodic orbit on the traced branches"
    return PeriodicResult(
        model=model, params=params, eta=E, branch=branch, R=np.maximum(np.abs(phi_max), np.abs(phi_min)),
        phi_max=phi_max, phi_min=phi_min, w_max=w_max, w_min=w_min, w_mean=w_mean, stable=stable,
        floquet_max=fmax, multipliers=mult, states=Y, paths=paths,
        status="ok" if not missing else "incomplete", message=message,
    )
