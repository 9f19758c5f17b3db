"""The true maximum of a response over a continuous frequency band, bracketed and proven.

A certificate gives, for the roll R and the stroke r, a **lower bound** — the largest value the
tool evaluated (band ends, dense sampling refined by Brent, the critical points of the
polynomial route, the test points of the proof) — and an **upper bound** proven by a route that
does not sample. The peak is *certified* when the bracket is closed to :data:`TOLERANCE`
relative.

Linear models: the Hamiltonian test (Boyd & Balakrishnan 1990; Bruinsma & Steinbuch 1990),
restricted to the band. With x' = Ax + Bu, y = Cx the frequency response G(iη) = C(iηI − A)⁻¹B
(SISO, D = 0) has |G(iη)| = γ exactly where iη is an eigenvalue of

    H_γ = [[A, BBᵀ/γ²], [−CᵀC, −Aᵀ]].

So when H_γ has no eigenvalue iη with η in the band, and |G| < γ at a band point, |G| < γ on
the whole band (continuity). The iteration starts at γ = L(1 + δ) with L the best evaluated
value; where H_γ shows crossings it evaluates the midpoints of the crossing intervals and
maximises around each crossing (Brent), raises L and tries again (quadratic convergence). An
eigenvalue is flagged as on the axis when |Re λ| ≤ 10⁻⁶ max(1, |λ|) — generous, because near a
tangency (two crossings about to merge at the peak) the computed real part of a genuine crossing
is of order √(machine ε), not ε — and a flagged one whose neighbourhood holds no value above γ
(maximised directly) is no crossing; so the decision never rests on the sign of a rounding-sized
real part. H_γ is formed with its off-diagonal blocks balanced (BBᵀ/γ and CᵀC/γ, a similar
matrix), which keeps the eigenvalues accurate when the response is large (a stroke of 10⁵).

System II: the largest real root x(η) = R² of eq. (19), P(x; η) = c3x³ + c2x² + c1x − ε². For
a level X, if for every η in the band P(X) > 0, P'(X) ≥ 0 and 3c3X + c2 ≥ 0, then P(X + s) has
only non-negative coefficients in s (c3 ≥ 0) and, by Descartes' rule of signs, no positive root:
no root of eq. (19) reaches X anywhere in the band. Multiplied by |d2|⁴ these three are
polynomials in u = η²; their positivity on the band is proven by their Bernstein coefficients,
with subdivision. Where this quick test fails, the complete one: (1 − t)³P(X + Xt/(1 − t)) in the
tensor Bernstein form in (t, u), positive on [0, 1] × band exactly when no root reaches X
(:func:`positive_on_box`). Both run in exact rational arithmetic. An undamped
mode in the band (a pole on the imaginary axis) leaves a linear model's bracket open. The
stroke r of System II is sampled and refined (a lower bound, not proven).

The polynomial route of earlier versions (the real roots of N'M − NM') is kept to propose
candidate peaks (:func:`exact_linear_peaks`); it loses roots where N and M share a factor (μ = 0)
or at near-double roots, so it is never trusted alone.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np
from numpy.polynomial import polynomial as P

from ..memo import once

__all__ = ["Certificate", "certify", "certify_linear", "certify_refined", "exact_linear_peaks", "refined_peaks",
           "hamiltonian_bracket", "below_level", "roll_below", "positive_on", "positive_on_box", "TOLERANCE", "DELTA"]

#: the relative width at which a bracket counts as closed
TOLERANCE = 1e-9
#: the proof's level above the best evaluated value: γ = L(1 + DELTA)
DELTA = 5e-10
#: |Re λ| ≤ AXIS·max(1, |λ|): an eigenvalue of H_γ flagged as on the imaginary axis (generous:
#: near a tangency the computed real part of a genuine crossing is ~√(machine ε); every flagged
#: one is confirmed or dismissed by maximising g around it)
AXIS = 1e-6
#: |Re λ| ≤ UNDAMPED·max(1, |λ|) for an eigenvalue λ of A (a pole): an undamped mode. In the band it
#: makes |G| unbounded, so no bracket is closed (the Hamiltonian test needs iηI − A invertible)
UNDAMPED = 1e-12


@dataclass(frozen=True)
class Certificate:
    """Certified maxima of R and r over a band.

    Attributes
    ----------
    peak_R, peak_eta : float
        The largest R evaluated over [η1, η2] (the bracket's lower bound) and where it is.
    stroke_r, stroke_eta : float
        The same for the absorber amplitude r (units of l).
    local_maxima, stroke_maxima : tuple of float
        η of every interior local maximum found of R and of r (they place refinement points).
    method : str
        "hamiltonian" (linear models), "descartes" (System II) or "refined" (sampling only).
    check_R : float or None
        The largest R of dense sampling refined by Brent (the second route).
    upper_R, upper_r : float
        Proven upper bounds of R and r over the band (inf where none is proven).
    certified : bool
        Whether the R bracket (and, where proven, the r bracket) is closed to :data:`TOLERANCE`.
    guarantee : str
        What the certificate proves, in words.
    """

    peak_R: float
    peak_eta: float
    stroke_r: float
    stroke_eta: float
    local_maxima: tuple = field(default=())
    stroke_maxima: tuple = field(default=())
    method: str = "hamiltonian"
    check_R: float | None = None
    upper_R: float = math.inf
    upper_r: float = math.inf
    certified: bool = False
    guarantee: str = ""

    def bracket(self) -> dict:
        """``{"R": [lower, upper], "r": [lower, upper], "certified", "method", "guarantee"}`` (JSON)."""
        return {"R": [self.peak_R, self.upper_R], "r": [self.stroke_r, self.upper_r], "certified": self.certified,
                "method": self.method, "guarantee": self.guarantee}


def _closed(lower, upper) -> bool:
    """Whether [lower, upper] is closed to :data:`TOLERANCE`: both ends finite (an unbounded peak,
    inf = inf, is never a closed bracket, whatever the CPU's last bits make of the pole)."""
    if not (math.isfinite(lower) and math.isfinite(upper)):
        return False
    return upper <= lower * (1.0 + TOLERANCE) + 1e-300 or lower == upper


# -- candidates -------------------------------------------------------------------------------
def _critical_points(num, den, u1, u2):
    """Real roots in (u1, u2) of d/du (num/den) = 0, i.e. of d = num' den − num den', each polished
    by up to three Newton steps on d (kept only where they reduce |d|)."""
    poly = P.polysub(P.polymul(P.polyder(num), den), P.polymul(num, P.polyder(den)))
    poly = np.trim_zeros(poly, "b")
    if poly.size <= 1:
        return np.array([])
    roots = P.polyroots(poly)
    scale = max(1.0, u2)
    real = roots[np.abs(roots.imag) <= 1e-8 * scale].real
    slope = P.polyder(poly)
    u = real.copy()
    for _ in range(3):
        d, dd = P.polyval(u, poly), P.polyval(u, slope)
        with np.errstate(divide="ignore", invalid="ignore"):
            v = u - d / dd
        better = np.isfinite(v) & (np.abs(P.polyval(v, poly)) < np.abs(d))
        u = np.where(better, v, u)
    out = u
    return np.sort(out[(out > u1) & (out < u2)])


def _maximise(f, lo, hi, xtol=1e-13):
    """(η, f) of the bounded Brent maximum of f on [lo, hi], never below f at the midpoint."""
    from scipy.optimize import minimize_scalar

    # Brent's tolerance is sqrt(machine ε)·|x| + xatol/3: searched in the offset t = x − mid, it
    # resolves the maximum to ~1e-8 of the half-width, not of η (a sharp peak needs that)
    mid = 0.5 * (lo + hi)
    res = minimize_scalar(lambda t: -f(mid + t), bounds=(lo - mid, hi - mid), method="bounded",
                          options={"xatol": xtol * max(1.0, abs(mid))})
    best = (mid + float(res.x), -float(res.fun))
    value = f(mid)
    return (mid, value) if value > best[1] else best


def _parabolic_polish(g, x0, f0, lo, hi, *, max_iter=12):
    """(x, g(x)) near the local maximum of g next to x0 (g(x0) = f0), by successive parabolic
    interpolation on three points x0 ± h (h from 10⁻⁶x0 down to the last step), walking uphill
    where the maximum lies outside. Returns a point no lower than x0; stops when a step no
    longer raises g."""
    h = 1e-6 * max(x0, 1e-3)
    for _ in range(max_iter):
        a, b = max(lo, x0 - h), min(hi, x0 + h)
        if not a < x0 < b:
            break
        fa, fb = g(a), g(b)
        if fa > f0 or fb > f0:  # the maximum is beyond a or b: walk there, with a longer step
            x0, f0 = (a, fa) if fa > fb else (b, fb)
            h *= 2.0
            continue
        da, db = f0 - fa, f0 - fb
        denom = (x0 - a) * db + (b - x0) * da
        if denom <= 0.0:
            break
        x = x0 - 0.5 * ((x0 - a) ** 2 * db - (b - x0) ** 2 * da) / denom
        x = min(max(x, a), b)
        fx = g(x)
        if not fx > f0:
            break
        step = abs(x - x0)
        x0, f0 = x, fx
        if step <= 1e-15 * x0:
            break
        h = max(step, 1e-12 * x0)
    return f0, x0


def exact_linear_peaks(model, params, band):
    """Band maxima of R and r for a linear model by the polynomial route (candidates only).

    The critical points are the real roots of N'M − NM' (or of the stroke's analogue), polished by
    Newton's method on that polynomial and evaluated on the phasor form. This route can lose roots (see the
    module docstring): :func:`certify_linear` proves the peak independently.

    Returns
    -------
    (peak_R, peak_eta, R_maxima, peak_r, r_eta, r_maxima)
        ``R_maxima`` and ``r_maxima`` are the η of interior local maxima.
    """
    if not model.closed_form:  # no response polynomials beyond two degrees of freedom: sampled candidates
        return refined_peaks(model, params, band, n=401)
    eta1, eta2 = float(band[0]), float(band[1])
    u1, u2 = eta1**2, eta2**2
    N, M, F2 = model.linear_polynomials(params)
    H = model.transfer(params)

    def amplitude(index):
        return lambda e: abs(H(float(e))[index])

    out = []
    for index, num in enumerate((N, F2)):
        f = amplitude(index)
        maxima, critical, values = [], [], []
        for u in _critical_points(num, M, u1, u2):
            e = float(np.sqrt(u))
            value = f(e)
            critical.append(e)  # every critical point is a candidate: a minimum only loses the argmax
            values.append(value)
            h = 1e-6 * max(u, 1e-6)
            with np.errstate(divide="ignore", invalid="ignore"):  # an undamped pole: compared as inf/NaN below
                mid, lo, hi = (P.polyval(v, num) / P.polyval(v, M) for v in (u, u - h, u + h))
            step = 1e-7 * e  # a maximum by the polynomial's own test, or by the phasor's where that is flat
            if (mid >= lo and mid >= hi) or (value >= f(e - step) and value >= f(e + step)):
                maxima.append(e)
        cand_eta = [eta1, eta2] + critical
        cand_val = [f(eta1), f(eta2)] + values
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
            x, value = _maximise(lambda e: float(curves(e)[index][0]), lo, hi, xtol)
            interior = lo < x < hi or i in candidates
            if interior and eta1 < x < eta2:
                maxima.append(x)
            if value > best:
                best, best_eta = value, x
        out += [best, float(best_eta), tuple(maxima)]
    return tuple(out)


# -- the Hamiltonian proof (linear models) ---------------------------------------------------
def _undamped_in(poles, eta1, eta2) -> list:
    """The frequencies in [η1, η2] of the undamped poles (|Re λ| ≤ :data:`UNDAMPED`·max(1, |λ|))."""
    return [float(abs(p.imag)) for p in poles if abs(p.real) <= UNDAMPED * max(1.0, abs(p))
            and eta1 <= abs(p.imag) <= eta2]


def _hamiltonian_axis(A, BBt, CtC, gamma):
    """(eigenvalues, flagged as on the imaginary axis) of H_γ (Boyd & Balakrishnan 1990), formed as
    [[A, BBᵀ/γ], [−CᵀC/γ, −Aᵀ]]: similar to H_γ (diag(I, γI)), its off-diagonal blocks balanced."""
    lam = np.linalg.eigvals(np.block([[A, BBt / gamma], [-CtC / gamma, -A.T]]))
    return lam, np.abs(lam.real) <= AXIS * np.maximum(1.0, np.abs(lam))


def hamiltonian_bracket(A, B, C, band, g, candidates, *, max_iter: int = 60, unstable: bool = False):
    """Bracket of max over the band of g(η) = |C(iηI − A)⁻¹B| (see the module docstring).

    Parameters
    ----------
    A, B, C : ndarray
        A state-space realisation: (n × n), (n × 1), (1 × n).
    band : (float, float)
    g : callable
        g(η) for a float η: the accurate pointwise value of |G(iη)|.
    candidates : iterable of float
        Frequencies to evaluate first (known or suspected maxima).
    unstable : bool
        Leave the bracket open when A has a pole in the right half plane (no steady state). The
        general linear core asks for it; the two-degree-of-freedom models report their stability
        beside the bracket (the detuning table's ``stable``), as they always have.

    Returns
    -------
    (lower, η of lower, upper, list of the η evaluated near maxima)
        ``upper`` is inf when the iteration did not close the bracket.
    """
    eta1, eta2 = float(band[0]), float(band[1])
    poles = np.linalg.eigvals(A)
    undamped = _undamped_in(poles, eta1, eta2)
    points = sorted({eta1, eta2, *undamped, *(float(e) for e in candidates if eta1 <= e <= eta2)})
    values = [g(e) for e in points]
    k = int(np.argmax(values))
    lower, at = values[k], points[k]
    if not math.isfinite(lower):
        return lower, at, lower, [at]
    if undamped:  # a pole on the imaginary axis in the band: |G| is unbounded there, and the
        return lower, at, math.inf, [at]  # test (which needs iηI − A invertible) proves nothing
    if unstable and any(p.real > UNDAMPED * max(1.0, abs(p)) for p in poles):  # no steady state to bound
        return lower, at, math.inf, [at]
    if lower == 0.0:
        return 0.0, at, 0.0, []

    def polish(lower, at):
        """The local maximum next to the best point so far, so that the lower bound is the maximum
        itself and not merely within DELTA of it (the best candidate may be the root of an
        ill-conditioned polynomial, or the midpoint of a crossing interval)."""
        if eta1 < at < eta2:
            return _parabolic_polish(g, at, lower, eta1, eta2)
        return lower, at

    lower, at = polish(lower, at)
    polished = at
    BBt, CtC = B @ B.T, C.T @ C
    found = []
    for _ in range(max_iter):
        gamma = lower * (1.0 + DELTA)
        lam, axis = _hamiltonian_axis(A, BBt, CtC, gamma)
        flagged = {float(w): abs(float(x)) for w, x in zip(lam[axis].imag, lam[axis].real) if eta1 < w < eta2}
        crossings = sorted(flagged)
        if not crossings:
            if at != polished:  # the last iteration moved the best point: polish it, and prove again
                lower, at = polish(lower, at)
                polished = at
                continue
            return lower, at, gamma, found
        previous = lower
        edges = [eta1, *crossings, eta2]
        tests = [(a, b, 0.5 * (a + b)) for a, b in zip(edges[:-1], edges[1:])]
        for a, b, mid in tests:  # the midpoints of the intervals between crossings (Boyd–Balakrishnan)
            value = g(mid)
            if value > lower:
                lower, at = value, mid
            if b - a < 1e-3 * max(1.0, b):  # a narrow one: maximise over it
                x, value = _maximise(g, a, b)
                found.append(x)
                if value > lower:
                    lower, at = value, x
        for w in crossings:  # and directly around each flagged crossing
            h = max(1e-6 * w, 10 * flagged[w], 1e-9)
            x, value = _maximise(g, max(eta1, w - h), min(eta2, w + h))
            found.append(x)
            if value > lower:
                lower, at = value, x
        if lower <= previous * (1.0 + DELTA / 4):
            # H_γ flagged crossings, but nothing near them exceeds γ (maximised directly): a
            # genuine crossing would have g = γ there, so there is none and g < γ on the band
            if at != polished:
                lower, at = polish(lower, at)
            return lower, at, gamma, found
    return lower, at, math.inf, found


def below_level(A, B, C, band, g, level) -> bool:
    """Whether g(η) = |C(iηI − A)⁻¹B| < ``level`` on the whole band is proven by one Hamiltonian test.

    True when A has no undamped pole in the band, g(η1) < level, and H_level (balanced as in
    :func:`hamiltonian_bracket`) has no eigenvalue flagged as on the imaginary axis at an η in the
    closed band: g never equals the level there (Boyd & Balakrishnan 1990), so by continuity it
    stays below it. False means "not proven" (a crossing, a near-axis eigenvalue or an undamped pole),
    never "above": the caller then brackets the maximum itself.
    """
    eta1, eta2 = float(band[0]), float(band[1])
    if not (level > 0.0 and math.isfinite(level)):
        return False
    if _undamped_in(np.linalg.eigvals(A), eta1, eta2):
        return False
    start = g(eta1)
    if not start < level:  # NaN too
        return False
    lam, axis = _hamiltonian_axis(A, B @ B.T, C.T @ C, level)
    return not np.any(axis & (lam.imag >= eta1) & (lam.imag <= eta2))


def roll_below(model, params, band, level) -> bool:
    """Whether the roll R of a linear model stays below ``level`` over the band, proven by
    :func:`below_level` (one eigenvalue problem instead of a certificate); False: not proven."""
    eps = float(params.eps)
    if not eps > 0.0:
        return False
    A, B, C, _ = model.state_space(params)
    H = model.transfer(params.replace(eps=1.0))
    return below_level(A, B, C[0:1], band, lambda e: abs(H(float(e))[0]), level / eps)


def _linear_bracket(model, params, band, candidates, index):
    """(lower, η, upper, maxima found) of R (index 0) or r (index 1) of a linear model.

    With several absorbers r = maxₖ|W_k|, and its band maximum is the largest of the absorbers' own:
    each is bracketed by its own output row, and the brackets combine as (max of the lowers, max of the
    uppers) — a bound on every absorber is a bound on the largest."""
    A, B, C, _ = model.state_space(params)
    eps = float(params.eps)
    if index == 0 or model.closed_form:
        H = model.transfer(params.replace(eps=1.0))

        def g(e):
            return abs(H(float(e))[index])

        lower, at, upper, found = hamiltonian_bracket(A, B, C[index:index + 1], band, g, candidates,
                                                      unstable=not model.closed_form)
        return eps * lower, at, eps * upper, found
    Q = model.coordinates(params.replace(eps=1.0))
    best = (-math.inf, float(band[0]), -math.inf, [])
    found_all = []
    for row in range(1, model.dof):
        lower, at, upper, found = hamiltonian_bracket(A, B, C[row:row + 1], band,
                                                      lambda e, row=row: abs(Q(float(e))[row]), candidates,
                                                      unstable=True)
        found_all += found
        if math.isnan(lower) or math.isnan(best[0]):  # an undefined value: the bracket is undefined (never closed)
            best = (math.nan, at, math.nan, found_all)
            continue
        if lower > best[0]:
            best = (lower, at, best[2], found_all)
        top = math.nan if math.isnan(upper) or math.isnan(best[2]) else max(best[2], upper)
        best = (best[0], best[1], top, found_all)
    return eps * best[0], best[1], eps * best[2], found_all


@once
def certify_linear(model, params, band, *, check: bool = True) -> Certificate:
    """Certified band maxima of a linear model (the Hamiltonian proof; see the module docstring).

    Candidates come from the polynomial route and, with ``check``, from dense sampling refined by
    Brent (the second route, also reported as ``check_R``). A band (η*, η*) of zero width is the
    single frequency η*.
    """
    if band[0] == band[1]:
        return _single_frequency(model, params, band[0])
    R0, eta0, maxima, r0, r_eta0, r_maxima = exact_linear_peaks(model, params, band)
    cand_R, cand_r = [eta0, *maxima], [r_eta0, *r_maxima]
    check_R = None
    if check:
        sR, seta, smax, sr, sreta, srmax = refined_peaks(model, params, band)
        cand_R += [seta, *smax]
        cand_r += [sreta, *srmax]
        maxima, r_maxima, check_R = tuple(_merge(maxima, smax)), tuple(_merge(r_maxima, srmax)), sR
    R, eta, upper_R, found_R = _linear_bracket(model, params, band, cand_R, 0)
    r, r_eta, upper_r, found_r = _linear_bracket(model, params, band, cand_r, 1)
    maxima = tuple(_merge(maxima, [e for e in found_R + [eta] if band[0] < e < band[1]]))
    r_maxima = tuple(_merge(r_maxima, [e for e in found_r + [r_eta] if band[0] < e < band[1]]))
    closed = _closed(R, upper_R) and _closed(r, upper_r)
    return Certificate(R, eta, r, r_eta, maxima, r_maxima, "hamiltonian", check_R, upper_R, upper_r, closed,
                       "R and r over the whole band lie in [lower, upper]: the upper bounds are proven by the "
                       "imaginary-axis eigenvalues of the Hamiltonian at that level (Boyd–Balakrishnan)")


def _merge(a, b, tol=1e-7):
    out = []
    for v in sorted(float(x) for x in (*a, *b)):
        if not out or abs(v - out[-1]) > tol * max(1.0, abs(v)):
            out.append(v)
    return out


def _single_frequency(model, params, eta) -> Certificate:
    R, r = model.largest_response(params, [eta])
    return Certificate(float(R[0]), float(eta), float(r[0]), float(eta), (), (), "exact", None, float(R[0]),
                       float(r[0]), True, "the response at the one frequency, evaluated directly")


@once
def certify_refined(model, params, band) -> Certificate:
    """Band maxima by dense sampling and Brent refinement only (any model): lower bounds, no proof."""
    if band[0] == band[1]:
        return _single_frequency(model, params, band[0])
    R, eta, maxima, r, r_eta, r_maxima = refined_peaks(model, params, band)
    return Certificate(R, eta, r, r_eta, maxima, r_maxima, "refined", R, math.inf, math.inf, False,
                       "sampled and refined values (lower bounds); no upper bound is proven")


# -- positivity on an interval: Bernstein coefficients (System II's proof) -----------------------
def _shift_scale(coeffs, lo, hi):
    """Power coefficients in t of p(lo + (hi − lo)t) from those in u (low → high); exact when the
    coefficients and the ends are :class:`~fractions.Fraction` (object arrays)."""
    out = np.array([coeffs[0] * 0])
    for c in coeffs[::-1]:  # Horner in polynomials of t
        out = P.polyadd(P.polymul(out, np.array([lo, hi - lo])), np.array([c]))
    return out


def _bernstein(coeffs_t):
    """Bernstein coefficients on [0, 1] of a polynomial with power coefficients in t (exact for
    Fractions)."""
    n = len(coeffs_t) - 1
    exact = isinstance(coeffs_t[0], Fraction)
    ratio = (lambda i, k: Fraction(math.comb(i, k), math.comb(n, k))) if exact else \
        (lambda i, k: math.comb(i, k) / math.comb(n, k))
    return np.array([sum((ratio(i, k) * coeffs_t[k] for k in range(1, i + 1)), coeffs_t[0])
                     for i in range(n + 1)])


def _de_casteljau(b):
    """Bernstein coefficients of the halves [0, ½] and [½, 1] (exact for Fractions)."""
    half = Fraction(1, 2) if isinstance(b[0], Fraction) else 0.5
    left, right, work = [b[0]], [b[-1]], np.array(b)
    for _ in range(len(b) - 1):
        work = half * (work[:-1] + work[1:])
        left.append(work[0])
        right.append(work[-1])
    return np.array(left), np.array(right[::-1])


def exact(values) -> np.ndarray:
    """Floats as exact :class:`~fractions.Fraction` (an object array), for the exact proofs."""
    return np.array([Fraction(float(v)) for v in np.atleast_1d(values)], dtype=object)


def positive_on(coeffs, lo, hi, *, strict=True, max_depth=48) -> bool:
    """True when the polynomial (power coefficients in u, low → high) is > 0 (``strict``) or ≥ 0 on
    [lo, hi], proven by its Bernstein coefficients (all positive ⇒ positive), subdividing where
    they are not; False when not proven (or a value is not positive).

    Float coefficients are proven with a margin for the rounding of the arithmetic (so a positive
    minimum below about 10⁻¹³ of the coefficients cannot be proven); Fraction coefficients (see
    :func:`exact`) exactly, with no margin."""
    coeffs = np.trim_zeros(np.asarray(coeffs, dtype=object if _is_exact(coeffs) else float), "b")
    if coeffs.size == 0:
        return not strict
    if isinstance(coeffs[0], Fraction):
        lo, hi, margin = Fraction(lo), Fraction(hi), 0
    else:
        scale = float(np.max(np.abs(coeffs))) * max(1.0, abs(lo), abs(hi)) ** (coeffs.size - 1)
        margin = 64 * np.finfo(float).eps * scale * coeffs.size  # rounding of the coefficients' arithmetic
    stack = [(_bernstein(_shift_scale(coeffs, lo, hi)), 0)]
    while stack:
        b, depth = stack.pop()
        if b[0] <= margin if strict else b[0] < -margin:
            return False  # an endpoint value is not (provably) positive
        if b[-1] <= margin if strict else b[-1] < -margin:
            return False
        if all(x > margin for x in b) or (not strict and all(x >= -margin for x in b)):
            continue
        if depth >= max_depth:
            return False
        left, right = _de_casteljau(b)
        stack += [(left, depth + 1), (right, depth + 1)]
    return True


def _halves(b, axis):
    """de Casteljau along ``axis`` of an array of Bernstein coefficients: the two halves."""
    b = np.moveaxis(np.asarray(b), axis, 0)
    half = Fraction(1, 2) if isinstance(b.flat[0], Fraction) else 0.5
    left, right, work = [b[0]], [b[-1]], b
    for _ in range(len(b) - 1):
        work = half * (work[:-1] + work[1:])
        left.append(work[0])
        right.append(work[-1])
    return np.moveaxis(np.array(left), 0, axis), np.moveaxis(np.array(right[::-1]), 0, axis)


def positive_on_box(rows, lo, hi, *, max_cells=4000) -> bool:
    """True when F(t, u) = Σₖ βₖ(u)·Bₖ(t) > 0 on [0, 1] × [lo, hi], proven by the tensor Bernstein
    coefficients of F (all positive ⇒ positive), subdividing in t or u where they are not; False
    when not proven within ``max_cells`` subdivisions (or a corner value is not positive).

    ``rows`` are the coefficients βₖ of the Bernstein basis Bₖ of degree len(rows) − 1 in t, each
    a polynomial in u (power coefficients, low → high): floats (with the rounding margin of
    :func:`positive_on`) or Fractions (exact). Bernstein subdivision converges for a polynomial
    that is positive on the closed box, so the test is complete there, given the cells."""
    exact = any(_is_exact(r) for r in rows)
    width = max(len(np.trim_zeros(np.asarray(r, dtype=object), "b")) for r in rows) or 1
    zero, kind = (Fraction(0), object) if exact else (0.0, float)

    def pad(r):  # to the common degree (the power coefficients of a lower degree, zeros above)
        return np.array([*np.asarray(r, dtype=kind), *[zero] * width][:width], dtype=kind)

    padded = [pad(r) for r in rows]
    if exact:
        lo, hi, margin = Fraction(lo), Fraction(hi), 0
    else:
        scale = max(float(np.max(np.abs(r))) for r in padded) * max(1.0, abs(lo), abs(hi)) ** (width - 1)
        margin = 64 * np.finfo(float).eps * scale * width * len(rows)
    B = np.array([_bernstein(pad(_shift_scale(r, lo, hi))) for r in padded], dtype=kind)
    stack, cells = [(B, 0)], 0
    while stack:
        b, depth = stack.pop()
        if not all(x > margin for x in (b[0, 0], b[0, -1], b[-1, 0], b[-1, -1])):
            return False  # a corner is a value of F: not (provably) positive
        if all(x > margin for x in b.flat):
            continue
        cells += 1
        if cells > max_cells:
            return False
        k, i = np.unravel_index(int(np.argmin(np.array([float(x) for x in b.flat]))), b.shape)
        inner_t, inner_u = 0 < k < b.shape[0] - 1, 0 < i < b.shape[1] - 1
        axis = 1 if inner_u and (not inner_t or depth % 2) else 0  # split where the low coefficient is inner
        stack += [(half, depth + 1) for half in _halves(b, axis)]
    return True


def _is_exact(coeffs) -> bool:
    return any(isinstance(c, Fraction) for c in np.atleast_1d(np.asarray(coeffs, dtype=object)))


def cases_cover(conditions, lo, hi, *, max_depth=16) -> bool:
    """True when every point of [lo, hi] satisfies one of ``conditions`` (each a list of
    polynomials, power coefficients in u, all proven positive by :func:`positive_on`), proven on
    pieces of a subdivision; False when not proven. Exact with Fraction coefficients."""
    if any(_is_exact(c) for case in conditions for c in case):
        lo, hi = Fraction(lo), Fraction(hi)
    stack = [(lo, hi, 0)]
    while stack:
        a, b, depth = stack.pop()
        if any(all(positive_on(c, a, b, max_depth=6) for c in case) for case in conditions):
            continue
        if depth >= max_depth:
            return False
        mid = (a + b) / 2
        stack += [(a, mid, depth + 1), (mid, b, depth + 1)]
    return True


@once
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
