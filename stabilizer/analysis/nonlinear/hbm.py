"""Multi-harmonic balance of the *full* equations: an improved closed-form-style model.

The paper's harmonic balance keeps one harmonic (System II: the mean and the second of w)
*and* truncates the equations to second order. Here the ansatz keeps H harmonics of both
coordinates,

    φ(θ) = a0 + Σ_k (a_k cos kθ + b_k sin kθ),   w(θ) likewise,   θ = ητ,

and the full equations (3) or (14) — no truncation — are balanced on those harmonics
by collocation (alternating frequency–time): the residual of the equations of motion is
evaluated at M equally spaced phases and projected on the Fourier basis. The result is a
square algebraic system in 2(2H+1) unknowns, solved by Newton's method with CasADi's exact
Jacobian and continued in η like the periodic orbits (:class:`~.periodic.Continuation`).

H = 1 is the first-harmonic balance of the full equations: the pendulum's softening
(the first harmonic of sin(R cos θ) is 2 J1(R) cos θ) and all cubic couplings included.
System II needs H ≥ 2 for its 1:2 resonance. As H grows the solution converges to the
exact periodic orbit; the comparison of :mod:`.compare` reports the error of each.
"""

from __future__ import annotations

import functools

import numpy as np

from ...models.base import Model
from ...models.registry import get_model
from .compiled import _symbolic_numpy, param_vector, period_map, symbolic_params
from .periodic import Continuation

__all__ = ["HarmonicBalance", "harmonic_balance_curve", "fourier_coefficients"]


class HarmonicBalance:
    """The collocated multi-harmonic residual of one model, built once (CasADi)."""

    def __init__(self, model: Model, harmonics: int, points: int | None = None):
        import casadi as ca

        if model.dof != 2:
            raise ValueError(f"the multi-harmonic balance is written for two degrees of freedom; {model.label} has "
                             f"{model.dof} (a linear model's harmonic balance is its exact phasor response)")
        self.model, self.H = model, harmonics
        self.M = points or max(64, 8 * harmonics + 8)
        self.size = 2 * (2 * harmonics + 1)  # unknowns: both coordinates
        H, M = self.H, self.M
        c = ca.SX.sym("c", self.size)
        eta = ca.SX.sym("eta")
        pv = ca.SX.sym("p", len(model.params_type.SPEC))
        theta = 2 * np.pi * np.arange(M) / M
        k = np.arange(1, H + 1)
        cos = np.cos(np.outer(k, theta))  # (H, M)
        sin = np.sin(np.outer(k, theta))

        def signal(coef):
            a0, a, b = coef[0], coef[1::2], coef[2::2]
            x = a0 + ca.mtimes(a.T, ca.DM(cos)) + ca.mtimes(b.T, ca.DM(sin))
            dx = eta * (ca.mtimes((b * k).T, ca.DM(cos)) - ca.mtimes((a * k).T, ca.DM(sin)))
            ddx = -eta**2 * (ca.mtimes((a * k**2).T, ca.DM(cos)) + ca.mtimes((b * k**2).T, ca.DM(sin)))
            return x.T, dx.T, ddx.T

        n1 = 2 * H + 1
        phi, dphi, ddphi = signal(c[:n1])
        w, dw, ddw = signal(c[n1:])
        P = symbolic_params(model, pv)
        with _symbolic_numpy(ca):  # the excitation ε cos ητ = ε cos θ at the collocation phases
            acc_phi, acc_w = model.accelerations(phi, w, dphi, dw, P, P.eps * ca.cos(ca.DM(theta)))
        parts = []
        for E in (ddphi - acc_phi, ddw - acc_w):
            parts.append(ca.sum1(E) / M)
            for kk in range(H):
                parts.append(2.0 / M * ca.dot(E, ca.DM(cos[kk])))
                parts.append(2.0 / M * ca.dot(E, ca.DM(sin[kk])))
        r = ca.vertcat(*parts)
        X = ca.vertcat(c, eta)
        self.fun = ca.Function("hbm", [X, pv], [r, ca.jacobian(r, X)])

    def residual_for(self, params):
        p = param_vector(params)

        def residual(X):
            r, J = self.fun(X, p)
            return np.asarray(r).ravel(), np.asarray(J)

        return residual

    def waveforms(self, coef, samples=512):
        """φ(θ) and w(θ) over one period on ``samples`` phases."""
        theta = 2 * np.pi * np.arange(samples) / samples
        k = np.arange(1, self.H + 1)
        out = []
        n1 = 2 * self.H + 1
        for part in (coef[:n1], coef[n1:]):
            a0, a, b = part[0], part[1::2], part[2::2]
            out.append(a0 + a @ np.cos(np.outer(k, theta)) + b @ np.sin(np.outer(k, theta)))
        return out


@functools.lru_cache(maxsize=16)
def _hbm(model: Model, harmonics: int) -> HarmonicBalance:
    return HarmonicBalance(model, harmonics)


def fourier_coefficients(model, params, y0, eta, harmonics):
    """Fourier coefficients (up to ``harmonics``) of the orbit through y0 (period map samples)."""
    pm = period_map(model)
    Ys, _ = pm.run_samples(np.asarray(y0).reshape(4, 1), param_vector(params), np.array([eta]))
    N = pm.steps
    coefs = []
    for row in (0, 1):
        x = np.concatenate([[np.asarray(y0).ravel()[row]], Ys[row, 0, :-1]])  # θ_j = 2πj/N
        F = np.fft.rfft(x) / N
        c = [F[0].real]
        for kk in range(1, harmonics + 1):
            c += [2 * F[kk].real, -2 * F[kk].imag]
        coefs.append(np.array(c))
    return np.concatenate(coefs)


def harmonic_balance_curve(model: Model | str, params, eta, harmonics: int, start_state, tol=1e-11):
    """The H-harmonic balance continued over ``eta`` from the orbit through ``start_state``
    at eta[0]. Returns (η, R = max|φ|, w_max, w_min, w_mean) arrays at the requested η."""
    model = get_model(model)
    grid = np.sort(np.asarray(eta, float))
    hb = _hbm(model, harmonics)
    cont = Continuation(hb.residual_for(params), hb.size, grid, tol)
    c0 = fourier_coefficients(model, params, start_state, grid[0], harmonics)
    c0, ok, _ = cont.correct_fixed_eta(c0, grid[0])
    if not ok:
        raise RuntimeError(f"the {harmonics}-harmonic balance does not converge at η = {grid[0]:g}")
    path = cont.trace(np.concatenate([c0, [grid[0]]]), +1)
    rows = []
    for e, c, _ in cont.land(path):
        phi, w = hb.waveforms(c)
        rows.append((e, float(np.max(np.abs(phi))), float(w.max()), float(w.min()), float(w.mean())))
    rows.sort()
    return tuple(np.array(v) for v in zip(*rows))
