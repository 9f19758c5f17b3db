"""Time-domain simulation of the full equations (3) and (14): steady-state extremes.

For each frequency the full equations are integrated period by period with the compiled
period map (:mod:`.compiled`), from rest or, in a sweep, from the previous frequency's
final state. Steady state is decided by a criterion, not an end time: successive
stroboscopic samples y(kT) agree to ``tol`` and, with the observed contraction rate ρ of
the differences, the estimated remaining distance Δ·ρ/(1 − ρ) is below ``tol`` too.

To skip long transients, the run tries Newton's method on the period map (shooting:
y = P(y), with the compiled monodromy matrix) every so often; a periodic orbit found this
way is accepted only if it is stable (all Floquet multipliers inside the unit circle) and
the trajectory is seen approaching it (five more periods halve the distance), so the
answer is the attractor the integration itself tends to. The accepted state is then
checked by the stroboscopic criterion like any other.

A response that never settles is classified from its Poincaré (stroboscopic) samples:
periodic with k forcing periods if y(nT) repeats after k samples (k ≤ 8), otherwise not
periodic (quasi-periodic or chaotic); its extremes are then taken over the last sampled
periods.

The extremes [φ] and [w] of a periodic response are located between the step ends by
quintic Hermite interpolation (value, first and second derivative at each step end).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ...models.base import Model
from ...models.registry import get_model
from .compiled import DEFAULT_STEPS, param_vector, period_map

__all__ = ["simulate", "SimulationResult", "orbit_extremes"]

SWEEPS = ("rest", "up", "down")


@dataclass(frozen=True)
class SimulationResult:
    """Steady-state extremes of the full equations at a set of frequencies.

    Arrays have shape ``(N,)`` in the order of ``eta`` as given.

    Attributes
    ----------
    phi_max, phi_min, w_max, w_min, w_mean : ndarray
        Extremes of φ [rad] and w [units of l], and the mean of w, over the steady state.
    periodic : ndarray of bool
        The response repeats after ``multiplicity`` forcing periods.
    multiplicity : ndarray of int
        1 for a T-periodic response, k for kT (subharmonic), 0 when not periodic.
    periods : ndarray of int
        Forcing periods integrated (including the shooting checks).
    spread : ndarray
        Spread of the last Poincaré samples of φ (0 for a converged periodic response).
    shooting : ndarray of bool
        Whether the steady state was reached with the help of shooting.
    """

    model: Model
    params: object
    eta: np.ndarray
    sweep: str
    phi_max: np.ndarray
    phi_min: np.ndarray
    w_max: np.ndarray
    w_min: np.ndarray
    w_mean: np.ndarray
    periodic: np.ndarray
    multiplicity: np.ndarray
    periods: np.ndarray
    spread: np.ndarray
    shooting: np.ndarray
    final_states: np.ndarray = field(repr=False)
    status: str = "ok"
    message: str = ""

    def solutions(self) -> list[dict]:
        """One record per frequency (the ``stabilizer simulate --json`` contract)."""
        return [
            {"eta": float(e), "phi_max": float(a), "phi_min": float(b), "w_max": float(c), "w_min": float(d),
             "w_mean": float(m), "periodic": bool(p), "multiplicity": int(k), "periods": int(n)}
            for e, a, b, c, d, m, p, k, n in zip(self.eta, self.phi_max, self.phi_min, self.w_max, self.w_min,
                                                  self.w_mean, self.periodic, self.multiplicity, self.periods)
        ]

    def to_frame(self):
        import pandas as pd

        return pd.DataFrame.from_records(self.solutions())

    def to_dict(self) -> dict:
        return {"system": self.model.system, "model": self.model.family, "params": self.params.as_dict(), "sweep": self.sweep,
                "status": self.status, "message": self.message, "solutions": self.solutions()}

    def plot(self, ax=None, **kwargs):
        from ...output.plotting import plot_simulation

        return plot_simulation(self, ax=ax, **kwargs)


# ---------------------------------------------------------------------------------------
# extremes over one period from step-end samples: quintic Hermite interpolation
# ---------------------------------------------------------------------------------------
def _hermite5(y0, d0, a0, y1, d1, a1, h, s):
    """Quintic Hermite interpolant on [0, h] at the normalised position s ∈ [0, 1]."""
    s2 = s * s
    s3 = s2 * s
    s4 = s3 * s
    s5 = s4 * s
    H0 = 1 - 10 * s3 + 15 * s4 - 6 * s5
    H1 = s - 6 * s3 + 8 * s4 - 3 * s5
    H2 = 0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5
    H3 = 10 * s3 - 15 * s4 + 6 * s5
    H4 = -4 * s3 + 7 * s4 - 3 * s5
    H5 = 0.5 * s3 - s4 + 0.5 * s5
    return H0 * y0 + h * H1 * d0 + h * h * H2 * a0 + H3 * y1 + h * H4 * d1 + h * h * H5 * a1


def _extreme(v, dv, av, h, sign):
    """max (sign = +1) or min (sign = −1) of a periodic signal sampled with v, v', v''.

    v, dv, av have shape (B, N + 1) with the last sample equal to the first (one period).
    The extreme sample's two neighbouring intervals are interpolated on a fine grid.
    """
    B, n1 = v.shape
    k = np.argmax(sign * v[:, :-1], axis=1)
    best = sign * v[np.arange(B), k]
    s = np.linspace(0.0, 1.0, 257)[None, :]
    for shift in (-1, 0):
        i0 = (k + shift) % (n1 - 1)
        i1 = i0 + 1
        rows = np.arange(B)
        vals = sign * _hermite5(v[rows, i0][:, None], dv[rows, i0][:, None], av[rows, i0][:, None],
                                v[rows, i1][:, None], dv[rows, i1][:, None], av[rows, i1][:, None], h[:, None], s)
        top = np.argmax(vals, axis=1)
        interior = (top > 0) & (top < s.shape[1] - 1)
        j = np.clip(top, 1, s.shape[1] - 2)
        a, b, c = vals[rows, j - 1], vals[rows, j], vals[rows, j + 1]
        curv = 2 * b - a - c
        # an interior fine-grid maximum: the vertex of the parabola through it and its neighbours
        use = interior & (curv > 0)
        vertex = np.where(use, b + (c - a) ** 2 / (8 * np.where(use, curv, 1.0)), b)
        best = np.maximum(best, np.maximum(np.max(vals, axis=1), vertex))
    return sign * best


def orbit_extremes(pm, y0, p, eta):
    """max/min of φ and w and the mean of w over one period from the states y0 (S, B).

    With several absorbers w is, in each column, the absorber of the largest amplitude
    max(|max w|, |min w|) over the period (the one the stroke limit binds)."""
    eta = np.asarray(eta, float).ravel()
    S, dof = pm.states, pm.dof
    Ys, As = pm.run_samples(y0, p, eta)
    acc0 = _accelerations_at(pm, y0, p, eta)
    # prepend the start of the period so that each row covers [0, T] with N + 1 samples
    Y = np.concatenate([np.asarray(y0, float).reshape(S, -1)[:, :, None], Ys], axis=2)
    A = np.concatenate([acc0[:, :, None], As], axis=2)
    h = 2.0 * np.pi / eta / pm.steps
    phi, dphi = Y[0], Y[dof]
    out = (_extreme(phi, dphi, A[0], h, 1), _extreme(phi, dphi, A[0], h, -1))
    absorbers = []
    for k in range(1, dof):
        w, dw = Y[k], Y[dof + k]
        # mean of a smooth periodic signal: the trapezoid rule on the step ends is spectrally accurate
        absorbers.append((_extreme(w, dw, A[k], h, 1), _extreme(w, dw, A[k], h, -1), np.mean(w[:, :-1], axis=1)))
    if len(absorbers) == 1:
        return (*out, *absorbers[0])
    stacked = np.array(absorbers)  # (m, 3, B)
    k = np.argmax(np.maximum(np.abs(stacked[:, 0]), np.abs(stacked[:, 1])), axis=0)
    cols = np.arange(stacked.shape[2])
    return (*out, stacked[k, 0, cols], stacked[k, 1, cols], stacked[k, 2, cols])


def _accelerations_at(pm, y, p, eta):
    """q'' (dof, B) at τ = 0, where the excitation is ε cos 0 = ε, from the model's equations of
    motion (vectorised)."""
    y = np.asarray(y, float).reshape(pm.states, -1)
    params = pm.model.params_type.symbolic(np.asarray(p, float).ravel().tolist())
    derivatives = pm.model.derivatives(list(y), params, params.eps)
    return np.stack(np.broadcast_arrays(*derivatives[pm.dof:2 * pm.dof]))


# ---------------------------------------------------------------------------------------
def _newton(pm, y, p, eta, tol, max_iter=10, max_step=0.5):
    """Shooting: solve P(y) = y for a batch; returns (y*, converged, Floquet multipliers).

    Steps are damped to at most ``max_step`` (∞-norm, state units); a member whose
    iteration leaves the finite numbers is marked failed and left where it was.
    """
    start = y.copy()
    y = y.copy()
    b = y.shape[1]
    done = np.zeros(b, bool)
    failed = np.zeros(b, bool)
    S = pm.states
    eye = np.eye(S)
    mult = np.full((b, S), np.nan, complex)
    for _ in range(max_iter):
        yT, J = pm.run_flow(y, p, eta)
        finite = np.all(np.isfinite(yT), axis=0) & np.all(np.isfinite(J), axis=(1, 2)) & ~failed
        failed |= ~finite
        G = np.where(finite[None, :], yT - y, 0.0)
        done = finite & (np.max(np.abs(G), axis=0) < 0.1 * tol)
        M = J[:, :, :S]
        if finite.any():
            mult[finite] = np.linalg.eigvals(M[finite])
        live = finite & ~done
        if not live.any():
            break
        step = np.zeros_like(y)
        step[:, live] = np.linalg.solve(M[live] - eye, -G[:, live].T[:, :, None])[:, :, 0].T
        size = np.max(np.abs(step), axis=0)
        step *= np.where(size > max_step, max_step / np.maximum(size, 1e-300), 1.0)[None, :]
        bad = ~np.all(np.isfinite(step), axis=0)
        failed |= bad
        y = np.where((live & ~bad)[None, :], y + step, y)
    y = np.where(failed[None, :], start, y)
    return y, done & ~failed, mult


def _advance_many(pm, y, p, eta, periods):
    for _ in range(periods):
        y = pm.advance(y, p, eta)
    return y


def _settle(pm, y, p, eta, *, tol, max_periods, shoot_after, shoot_every, keep):
    """Integrate a batch towards steady state; see the module docstring."""
    b = y.shape[1]
    periods = np.zeros(b, int)
    converged = np.zeros(b, bool)
    shot = np.zeros(b, bool)
    prev_delta = np.full(b, np.inf)
    history = [[] for _ in range(b)]
    pmat = np.asarray(p, float)
    pmat = pmat.reshape(pmat.shape[0], -1)
    per_eta_p = pmat.shape[1] > 1

    def take(mask):
        return pmat[:, mask] if per_eta_p else pmat

    step_count = 0
    while True:
        active = ~converged & (periods < max_periods)
        if not active.any():
            break
        idx = np.flatnonzero(active)
        y_new = pm.advance(y[:, idx], take(idx), eta[idx])
        delta = np.max(np.abs(y_new - y[:, idx]), axis=0)
        y[:, idx] = y_new
        periods[idx] += 1
        for j, i in enumerate(idx):
            history[i].append(y_new[:, j].copy())
            if len(history[i]) > keep:
                history[i].pop(0)
        rho = np.where(np.isfinite(prev_delta[idx]) & (prev_delta[idx] > 0), delta / prev_delta[idx], np.inf)
        remaining = np.where(rho < 1, delta * rho / np.maximum(1 - rho, 1e-300), np.inf)
        ok = (delta < tol) & (remaining < tol)
        converged[idx[ok]] = True
        prev_delta[idx] = delta
        step_count += 1
        due = (step_count >= shoot_after) and ((step_count - shoot_after) % shoot_every == 0)
        if due:
            cand = np.flatnonzero(~converged & (periods < max_periods))
            if cand.size:
                ys, good, mult = _newton(pm, y[:, cand].copy(), take(cand), eta[cand], tol)
                periods[cand] += 5  # Newton iterations cost about this in period integrations
                lam = np.max(np.abs(mult), axis=1)
                stable = good & (lam < 1.0)
                if stable.any():
                    sel = cand[stable]
                    d0 = np.max(np.abs(y[:, sel] - ys[:, stable]), axis=0)
                    # watch the trajectory for the m periods in which the orbit's slowest
                    # Floquet multiplier predicts a halving; accept if it closes in by a quarter
                    m = int(np.clip(np.ceil(np.log(0.5) / np.log(np.max(lam[stable]))), 2, 60))
                    ym = _advance_many(pm, y[:, sel].copy(), take(sel), eta[sel], m)
                    periods[sel] += m
                    dm = np.max(np.abs(ym - ys[:, stable]), axis=0)
                    approaching = dm <= 0.75 * d0 + tol
                    acc = sel[approaching]
                    # accept: continue from the orbit itself; the stroboscopic criterion confirms
                    y[:, acc] = ys[:, stable][:, approaching]
                    shot[acc] = True
                    prev_delta[acc] = np.inf
                    for i in acc:
                        history[i] = []
    return y, periods, converged, shot, history


def _classify(history, tol):
    """(multiplicity, spread) from the last Poincaré samples of a non-settled response."""
    samples = np.array(history)
    if samples.shape[0] < 3:
        return 0, np.inf
    phi = samples[:, 0]
    spread = float(np.ptp(phi))
    for k in range(1, 9):
        if samples.shape[0] > 2 * k and np.max(np.abs(samples[k:] - samples[:-k])) < 1e3 * tol:
            return k, spread
    return 0, spread


def simulate(model: Model | str, params, eta, *, sweep: str = "rest", tol: float = 1e-9,
             max_periods: int = 3000, shoot: bool = True, steps: int = DEFAULT_STEPS,
             keep: int = 64) -> SimulationResult:
    """Steady-state response of the full equations at the frequencies ``eta``.

    Parameters
    ----------
    model : Model or str
        "I", "II" or "tmd".
    params : Params
    eta : array_like, shape (N,)
    sweep : {"rest", "up", "down"}
        "rest": every frequency starts from rest (batched over η). "up"/"down": the
        frequencies are visited in increasing/decreasing order, each starting from the
        previous one's final state (hysteresis and jumps show).
    tol : float
        Stroboscopic agreement that counts as steady (absolute, on the state).
    max_periods : int
        Give up and classify the response after this many forcing periods.
    shoot : bool
        Use shooting to skip long transients (see the module docstring).
    steps : int
        Fixed steps of the compiled integrator per forcing period.
    keep : int
        Poincaré samples kept to classify a response that does not settle.

    Returns
    -------
    SimulationResult
    """
    model = get_model(model)
    if sweep not in SWEEPS:
        raise ValueError(f"unknown sweep {sweep!r}: valid are rest, up, down")
    eta = np.atleast_1d(np.asarray(eta, dtype=float))
    if eta.ndim != 1 or not np.all(np.isfinite(eta)) or np.any(eta <= 0):
        raise ValueError("eta must be a one-dimensional array of finite frequencies > 0")
    pm = period_map(model, steps)
    p = param_vector(params)
    n = eta.size
    big = max_periods if shoot else max_periods
    kwargs = dict(tol=tol, max_periods=big, shoot_every=20 if shoot else 10**9, keep=keep)
    if sweep == "rest":
        y, periods, converged, shot, history = _settle(pm, np.zeros((pm.states, n)), p, eta,
                                                       shoot_after=20 if shoot else 10**9, **kwargs)
        order = np.arange(n)
    else:
        order = np.argsort(eta) if sweep == "up" else np.argsort(-eta)
        y = np.zeros((pm.states, n))
        periods = np.zeros(n, int)
        converged = np.zeros(n, bool)
        shot = np.zeros(n, bool)
        history = [None] * n
        state = np.zeros((pm.states, 1))
        for i in order:
            yi, pi, ci, si, hi = _settle(pm, state.copy(), p, eta[i:i + 1],
                                         shoot_after=1 if shoot else 10**9, **kwargs)
            y[:, i], periods[i], converged[i], shot[i], history[i] = yi[:, 0], pi[0], ci[0], si[0], hi[0]
            state = yi
    # extremes: periodic ones from one period of the orbit; the rest over their last periods
    phi_max, phi_min, w_max, w_min, w_mean = (np.empty(n) for _ in range(5))
    multiplicity = np.where(converged, 1, 0)
    spread = np.zeros(n)
    if converged.any():
        idx = np.flatnonzero(converged)
        ext = orbit_extremes(pm, y[:, idx], p, eta[idx])
        for arr, values in zip((phi_max, phi_min, w_max, w_min, w_mean), ext):
            arr[idx] = values
    for i in np.flatnonzero(~converged):
        k, spread[i] = _classify(history[i], tol)
        multiplicity[i] = k
        starts = np.array(history[i][-max(k, 16):]).T if history[i] else y[:, i:i + 1]
        ext = orbit_extremes(pm, starts, p, np.full(starts.shape[1], eta[i]))
        phi_max[i], phi_min[i], w_max[i], w_min[i] = ext[0].max(), ext[1].min(), ext[2].max(), ext[3].min()
        w_mean[i] = float(np.mean(ext[4]))
    periodic = multiplicity > 0
    n_np = int(np.sum(~periodic))
    message = (f"{n} frequencies ({sweep}), {int(np.sum(converged))} settled to a T-periodic response"
               + (f", {int(np.sum(periodic & ~converged))} subharmonic" if np.any(periodic & ~converged) else "")
               + (f", {n_np} not periodic after {max_periods} periods" if n_np else "")
               + f"; {int(np.sum(shot))} helped by shooting")
    return SimulationResult(
        model=model, params=params, eta=eta, sweep=sweep, phi_max=phi_max, phi_min=phi_min, w_max=w_max,
        w_min=w_min, w_mean=w_mean, periodic=periodic, multiplicity=multiplicity, periods=periods, spread=spread,
        shooting=shot, final_states=y, status="ok" if n_np == 0 else "not periodic", message=message,
    )
