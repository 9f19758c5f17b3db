"""The true maximum of a response over a continuous frequency band.

Two independent routes:

* **exact** (linear models): with u = η², the amplitudes are rational in u. From the
  model's matrices (:meth:`~stabilizer.models.linear.LinearModel.linear_polynomials`),

      (R/ε)² = N(u)/M(u),   (r/ε)² = F(u)/M(u),

  with N, F the squared moduli of the numerators of Cramer's rule and M that of the
  determinant of K − uM + i√u C (System I: eqs. 7–8). The interior maxima are among the
  real roots of N'M − NM' (degree ≤ 5 in u); with the band ends they give the maximum exactly
  (up to rounding).
* **refined** (any model): dense sampling, then bounded Brent maximisation around every
  local maximum of the samples. For a model with several solutions the function maximised
  is the largest one (what the tuner bounds), and its stroke r.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from numpy.polynomial import polynomial as P

__all__ = ["Certificate", "certify", "certify_linear", "certify_refined", "exact_linear_peaks", "refined_peaks"]


@dataclass(frozen=True)
class Certificate:
    """Certified maxima of R and r over a band.

    Attributes
    ----------
    peak_R, peak_eta : float
        max R over [η1, η2] and where it is.
    stroke_r, stroke_eta : float
        max r (absorber amplitude, units of l) over the band and where it is.
    local_maxima : tuple of float
        η of every interior local maximum of R (used to place refinement points).
    stroke_maxima : tuple of float
        η of every interior local maximum of r.
    method : str
        "exact" (polynomial route) or "refined" (sampling + Brent).
    check_R : float or None
        The other route's max R, for linear models (independent confirmation).
    """

    peak_R: float
    peak_eta: float
    stroke_r: float
    stroke_eta: float
    local_maxima: tuple = field(default=())
    stroke_maxima: tuple = field(default=())
    method: str = "exact"
    check_R: float | None = None


def _critical_points(num, den, u1, u2):
    """Real roots in (u1, u2) of d/du (num/den) = 0, i.e. of num' den − num den'."""
    poly = P.polysub(P.polymul(P.polyder(num), den), P.polymul(num, P.polyder(den)))
    poly = np.trim_zeros(poly, "b")
    if poly.size <= 1:
        return np.array([])
    roots = P.polyroots(poly)
    scale = max(1.0, u2)
    real = roots[np.abs(roots.imag) <= 1e-8 * scale].real
    return np.sort(real[(real > u1) & (real < u2)])


def exact_linear_peaks(model, params, band):
    """Band maxima of R and r for a linear model by the algebraic route.

    Every critical point in the band is a real root of N'M − NM' (or of the stroke's
    analogue); that finds all local maxima, however narrow. Near a sharp resonance the
    expanded polynomials cancel heavily (M ≈ 1e-5 from O(1) coefficients), so each
    critical point is then polished by a bounded Brent step on the phasor form, which is
    accurate to rounding.

    Returns
    -------
    (peak_R, peak_eta, R_maxima, peak_r, r_eta, r_maxima)
        ``R_maxima`` and ``r_maxima`` are the η of interior local maxima.
    """
    from scipy.optimize import minimize_scalar

    eta1, eta2 = float(band[0]), float(band[1])
    u1, u2 = eta1**2, eta2**2
    N, M, F2 = model.linear_polynomials(params)

    def amplitudes(eta):
        phi, w = model.phasors(params, np.atleast_1d(eta))
        return np.abs(phi), np.abs(w)

    out = []
    for index, num in enumerate((N, F2)):
        maxima, values = [], []
        for u in _critical_points(num, M, u1, u2):
            h = 1e-6 * max(u, 1e-6)
            mid, lo, hi = (P.polyval(v, num) / P.polyval(v, M) for v in (u, u - h, u + h))
            if not (mid >= lo and mid >= hi):
                continue  # a minimum or an inflection
            e = float(np.sqrt(u))
            res = minimize_scalar(lambda x: -amplitudes(x)[index][0], bounds=(max(eta1, e * (1 - 1e-4)),
                                  min(eta2, e * (1 + 1e-4))), method="bounded", options={"xatol": 1e-13})
            best_e, best_v = (float(res.x), -float(res.fun))
            if amplitudes(e)[index][0] > best_v:
                best_e, best_v = e, float(amplitudes(e)[index][0])
            maxima.append(best_e)
            values.append(best_v)
        ends = amplitudes(np.array([eta1, eta2]))[index]
        cand_eta = [eta1, eta2] + maxima
        cand_val = list(ends) + values
        best = int(np.argmax(cand_val))
        out += [float(cand_val[best]), float(cand_eta[best]), tuple(maxima)]
    return tuple(out)


def refined_peaks(model, params, band, n: int = 2001, xtol: float = 1e-12):
    """Band maxima of R and r by dense sampling and bounded Brent refinement (any model).

    For a model with several solutions the sampled function is the largest one (and its r).

    Returns
    -------
    (peak_R, peak_eta, R_maxima, peak_r, r_eta, r_maxima)
    """
    from scipy.optimize import minimize_scalar

    eta1, eta2 = float(band[0]), float(band[1])
    grid = np.linspace(eta1, eta2, n)

    def curves(eta):
        return model.largest_response(params, eta)

    R, r = curves(grid)
    out = []
    for index, values in ((0, R), (1, r)):
        best_eta, best = grid[int(np.argmax(values))], float(np.max(values))
        maxima = []
        candidates = list(np.flatnonzero((values[1:-1] >= values[:-2]) & (values[1:-1] >= values[2:])) + 1)
        # a maximum can also hide inside the first or last sampling interval
        ends = [k for k, nb in ((0, 1), (n - 1, n - 2)) if values[k] >= values[nb]]
        for i in candidates + ends:
            lo, hi = grid[max(i - 1, 0)], grid[min(i + 1, n - 1)]
            res = minimize_scalar(lambda e: -curves(e)[index][0], bounds=(lo, hi), method="bounded",
                                  options={"xatol": xtol})
            value = -float(res.fun)
            interior = lo < float(res.x) < hi or i in candidates
            if interior and eta1 < float(res.x) < eta2:
                maxima.append(float(res.x))
            if value > best:
                best, best_eta = value, float(res.x)
        out += [best, float(best_eta), tuple(maxima)]
    return tuple(out)


def _single_frequency(model, params, eta) -> Certificate:
    R, r = model.largest_response(params, [eta])
    return Certificate(float(R[0]), float(eta), float(r[0]), float(eta), (), (), "exact", None)


def certify_linear(model, params, band) -> Certificate:
    """Certified band maxima of a linear model: the exact route, confirmed by the refined one.

    A band (η*, η*) of zero width is the single frequency η*.
    """
    if band[0] == band[1]:
        return _single_frequency(model, params, band[0])
    R, eta, maxima, r, r_eta, r_maxima = exact_linear_peaks(model, params, band)
    check = refined_peaks(model, params, band)[0]
    return Certificate(R, eta, r, r_eta, maxima, r_maxima, "exact", check)


def certify_refined(model, params, band) -> Certificate:
    """Certified band maxima by the refined route (sampling + Brent), for any model."""
    if band[0] == band[1]:
        return _single_frequency(model, params, band[0])
    R, eta, maxima, r, r_eta, r_maxima = refined_peaks(model, params, band)
    return Certificate(R, eta, r, r_eta, maxima, r_maxima, "refined", None)


def certify(model, params, band) -> Certificate:
    """Certified band maxima of R and r by the model's own certificate route
    (:meth:`~stabilizer.models.base.Model.certify`).

    Parameters
    ----------
    model : Model or str
    params : ParameterSet
        The model's parameters.
    band : (float, float)
        The band [η1, η2]; (η*, η*) is the single frequency η*.

    Returns
    -------
    Certificate
    """
    from .registry import get_model

    return get_model(model).certify(params, band)
