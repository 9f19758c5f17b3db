"""Symbolic re-derivation of the paper's equations (shared by the derivation tests).

Everything here starts from the kinetic and potential energies of eqs. (1) and (12)
and derives, independently of the package's code:

* the dimensional equations of motion by Lagrange's equations with Rayleigh damping
  (to compare with the printed eqs. 2 and 13);
* the dimensionless equations with the paper's scalings (to compare with eqs. 3, 14
  and with the code's ``accelerations``);
* the harmonic-balance algebra: truncation by a bookkeeping parameter δ (φ, w and ε
  of order δ), substitution of the ansatz (4) or (15), and projection on the
  harmonics (eqs. 5 and 16), then elimination of the phase (eqs. 8 and 19).

Harmonics are handled exactly as Laurent polynomials in z = e^{iθ}, θ = ητ:
cos nθ = (zⁿ + z⁻ⁿ)/2, sin nθ = (zⁿ − z⁻ⁿ)/(2i), d/dτ = iη z d/dz.
"""

from __future__ import annotations

import functools

import sympy as sp

t = sp.Symbol("t", real=True)
M, m, l, g, k, b, b0, P, Om, Om0 = sp.symbols("M m l g k b b0 P Omega omega0", positive=True)
l0 = sp.Symbol("l0", real=True)
phi_t = sp.Function("phi", real=True)(t)
u_t = sp.Function("u", real=True)(t)

# dimensionless symbols
eps, mu, kappa0, kappa, Q, eta = sp.symbols("epsilon mu kappa0 kappa Q eta", positive=True)
alpha = sp.Symbol("alpha", real=True)
tau = sp.Symbol("tau", real=True)
ph, w, dph, dw, ddph, ddw = sp.symbols("ph w dph dw ddph ddw", real=True)
z = sp.Symbol("z")
R, A, B, w0, cpsi, spsi = sp.symbols("R A B w0 cpsi spsi", real=True)
delta = sp.Symbol("delta", positive=True)

# derived dimensionless groups, eq. (3)
inertia = 1 + mu * (1 + alpha) ** 2
mu_bar = mu / inertia
q2 = inertia / (1 + mu * (1 + alpha))


def energies(system: str):
    """T and U of eq. (1) (System I) or eq. (12) (System II)."""
    dphi_t, du_t = phi_t.diff(t), u_t.diff(t)
    if system == "I":
        T = sp.Rational(1, 2) * M * l**2 * dphi_t**2 + sp.Rational(1, 2) * m * (
            ((l + l0) * dphi_t + du_t) ** 2 + u_t**2 * dphi_t**2
        )
        U = M * g * l * (1 - sp.cos(phi_t)) + m * g * ((l + l0) * (1 - sp.cos(phi_t)) + u_t * sp.sin(phi_t)) + (
            sp.Rational(1, 2) * k * u_t**2
        )
    else:
        T = sp.Rational(1, 2) * M * l**2 * dphi_t**2 + sp.Rational(1, 2) * m * (
            du_t**2 + (l + l0 + u_t) ** 2 * dphi_t**2
        )
        U = M * g * l * (1 - sp.cos(phi_t)) + m * g * (l + l0 + u_t) * (1 - sp.cos(phi_t)) + sp.Rational(1, 2) * k * u_t**2
    return T, U


@functools.lru_cache(maxsize=None)
def lagrange(system: str):
    """Dimensional equations of motion [eq_φ, eq_u] (each "= 0") from T, U, Rayleigh damping
    D = ½ b0 φ̇² + ½ b u̇², and the external moment P l cos Ωt on φ."""
    T, U = energies(system)
    L = T - U
    D = sp.Rational(1, 2) * b0 * phi_t.diff(t) ** 2 + sp.Rational(1, 2) * b * u_t.diff(t) ** 2
    forcing = {phi_t: P * l * sp.cos(Om * t), u_t: 0}
    eqs = []
    for q in (phi_t, u_t):
        qd = q.diff(t)
        eqs.append(sp.expand(sp.diff(L.diff(qd), t) - L.diff(q) + D.diff(qd) - forcing[q]))
    return tuple(eqs)


def printed_dimensional(system: str):
    """The printed eq. (2) (System I) or eq. (13) (System II), each as "lhs − rhs"."""
    p, u = phi_t, u_t
    pd, ud = p.diff(t), u.diff(t)
    pdd, udd = p.diff(t, 2), u.diff(t, 2)
    if system == "I":
        e1 = ((M * l**2 + m * (l + l0) ** 2) * pdd + b0 * pd + (M * l + m * (l + l0)) * g * sp.sin(p)
              + m * (u**2 * pdd + (l + l0) * udd + 2 * u * ud * pd + g * u * sp.cos(p)) - P * l * sp.cos(Om * t))
        e2 = m * udd + b * ud + k * u + m * ((l + l0) * pdd - u * pd**2 + g * sp.sin(p))
    else:  # eq. (13) exactly as printed, including "b0 u̇"
        e1 = ((M * l**2 + m * (l + l0) ** 2) * pdd + b0 * ud + (M * l + m * (l + l0)) * g * sp.sin(p)
              + m * ((2 * (l + l0) + u) * u * pdd + 2 * (l + l0 + u) * ud * pd + g * u * sp.sin(p))
              - P * l * sp.cos(Om * t))
        e2 = m * udd + b * ud + k * u - m * (l + l0 + u) * pd**2 + m * g * (1 - sp.cos(p))
    return sp.expand(e1), sp.expand(e2)


def _scalings():
    """The paper's dimensionless groups (eq. 3) as substitutions for the dimensional symbols.

    ω0² = g / l_c is imposed by eliminating g = ω0² l_c, with ω0 kept as the symbol
    ``Om0``; every ω0 must then cancel from the dimensionless equations.
    """
    lc = (M * l**2 + m * (l + l0) ** 2) / (M * l + m * (l + l0))
    return {
        g: Om0**2 * lc,
        k: Q**2 * m * Om0**2,
        b: kappa * m * Om0,
        b0: kappa0 * Om0 * M * l**2 * (1 + mu * (1 + alpha) ** 2),
        P: eps * M * l * Om0**2 * (1 + mu * (1 + alpha) ** 2),
        Om: eta * Om0,
    }


@functools.lru_cache(maxsize=None)
def dimensionless(system: str):
    """Dimensionless equations [E_φ, E_w] in the symbols (ph, w, dph, dw, ddph, ddw, tau).

    E_φ = eq_φ / (M l² [1 + μ(1+α)²] ω0²), E_w = eq_u / (m l ω0²), with u = l w,
    τ = ω0 t, m = μ M, l0 = α l and the groups of eq. (3). The forcing phase ψ of
    eq. (3) is a shift of τ and is left out (ψ = 0).
    """
    subs = _scalings()
    state = {
        phi_t.diff(t, 2): ddph * Om0**2,
        u_t.diff(t, 2): l * ddw * Om0**2,
        phi_t.diff(t): dph * Om0,
        u_t.diff(t): l * dw * Om0,
    }
    out = []
    for eq, norm in zip(lagrange(system), (M * l**2 * inertia * Om0**2, m * l * Om0**2)):
        e = eq.subs(state).subs({phi_t: ph, u_t: l * w}).subs(subs).subs(t, tau / Om0)
        e = (e / norm).subs({m: mu * M, l0: alpha * l})
        out.append(sp.cancel(sp.together(e)))
    return tuple(out)


def printed_dimensionless(system: str):
    """The printed eq. (3) or eq. (14), each "lhs − rhs", with ψ = 0."""
    force = eps * sp.cos(eta * tau)
    if system == "I":
        e1 = ddph + kappa0 * dph + sp.sin(ph) + mu_bar * (
            w**2 * ddph + (1 + alpha) * ddw + 2 * w * dw * dph + q2 * w * sp.cos(ph)) - force
        e2 = ddw + kappa * dw + Q**2 * w + (1 + alpha) * ddph - w * dph**2 + q2 * sp.sin(ph)
    else:
        e1 = ddph + kappa0 * dph + sp.sin(ph) + mu_bar * (
            (2 * (1 + alpha) + w) * w * ddph + 2 * (1 + alpha + w) * dw * dph + q2 * w * sp.sin(ph)) - force
        e2 = ddw + kappa * dw + Q**2 * w - (1 + alpha + w) * dph**2 + q2 * (1 - sp.cos(ph))
    return e1, e2


@functools.lru_cache(maxsize=None)
def accelerations(system: str):
    """(φ'', w'') solved from the derived dimensionless equations."""
    e1, e2 = dimensionless(system)
    sol = sp.solve([e1, e2], [ddph, ddw], dict=True)[0]
    return sol[ddph], sol[ddw]


# ---------------------------------------------------------------------------------------
# Harmonic balance
# ---------------------------------------------------------------------------------------
def truncate(expr, order: int):
    """Keep terms up to δ^order after scaling φ, w (and derivatives) and ε by δ."""
    scaled = expr.subs({ph: delta * ph, w: delta * w, dph: delta * dph, dw: delta * dw,
                        ddph: delta * ddph, ddw: delta * ddw, eps: delta * eps}, simultaneous=True)
    series = sp.series(scaled, delta, 0, order + 1).removeO()
    return sp.expand(series.subs(delta, 1))


def _d(expr):
    """d/dτ of a Laurent polynomial in z = e^{iητ}."""
    return sp.expand(sp.I * eta * z * sp.diff(expr, z))


def cos_n(n):
    return (z**n + z**-n) / 2


def sin_n(n):
    return (z**n - z**-n) / (2 * sp.I)


def harmonic(poly, n):
    """(cos coefficient, sin coefficient) of harmonic n ≥ 1 of a Laurent polynomial in z
    (no z in any denominator); for n = 0 the mean, returned twice."""
    terms = sp.collect(sp.expand(poly), z, evaluate=False)
    if n == 0:
        mean = terms.get(sp.S.One, sp.S.Zero)
        return mean, mean
    cp, cm = terms.get(z**n, sp.S.Zero), terms.get(z**-n, sp.S.Zero)
    return sp.expand(cp + cm), sp.expand(sp.I * (cp - cm))


def _forcing_to_z(expr):
    """Replace ε cos ητ by the phase-shifted ε cos(ητ + ψ) in harmonic form."""
    return expr.subs(sp.cos(eta * tau), cpsi * cos_n(1) - spsi * sin_n(1))


@functools.lru_cache(maxsize=None)
def balance_equations(system: str):
    """The harmonic-balance equations derived from the truncated dimensionless equations.

    System I (order δ¹, ansatz 4): [cos₁ E_φ, sin₁ E_φ, cos₁ E_w, sin₁ E_w].
    System II (order δ², ansatz 15): [cos₁ E_φ, sin₁ E_φ, cos₂ E_w, sin₂ E_w, mean E_w].
    Each is "lhs − rhs" in R, A, B (, w0), cψ = cos ψ, sψ = sin ψ.
    """
    order = 1 if system == "I" else 2
    phi_z = R * cos_n(1)
    if system == "I":
        w_z = A * cos_n(1) + B * sin_n(1)
    else:
        w_z = w0 + A * cos_n(2) + B * sin_n(2)
    values = {ph: phi_z, w: w_z, dph: _d(phi_z), dw: _d(w_z), ddph: _d(_d(phi_z)), ddw: _d(_d(w_z))}
    projected = []
    for e in dimensionless(system):
        # E = N / D with D free of the state, so only the polynomial N is projected
        num, den = sp.fraction(sp.together(truncate(e, order)))
        assert not den.free_symbols & {ph, w, dph, dw, ddph, ddw, tau}
        projected.append((sp.expand(_forcing_to_z(num).subs(values, simultaneous=True)), den))
    (n1, d1), (n2, d2) = projected
    out = [c / d1 for c in harmonic(n1, 1)]
    if system == "I":
        out += [c / d2 for c in harmonic(n2, 1)]
    else:
        out += [c / d2 for c in harmonic(n2, 2)]
        out.append(harmonic(n2, 0)[0] / d2)
    return tuple(sp.cancel(e) for e in out)


# compact symbols for μ̄ and q², used once the balance equations are verified identical
# to the printed ones (keeps the elimination small)
MB, Q2 = sp.symbols("mubar q2", positive=True)


def printed_balance_equations(system: str, compact: bool = False):
    """The printed eqs. (5) or (16), each "lhs − rhs", in the same order as
    :func:`balance_equations`. With ``compact``, μ̄ and q² are the symbols MB, Q2."""
    mb, qq = (MB, Q2) if compact else (mu_bar, q2)
    if system == "I":
        f = qq - (1 + alpha) * eta**2  # eq. (6)
        return (
            (1 - eta**2) * R + mb * f * A - eps * cpsi,
            -kappa0 * eta * R + mb * f * B + eps * spsi,
            (Q**2 - eta**2) * A + kappa * eta * B + f * R,
            -kappa * eta * A + (Q**2 - eta**2) * B,
        )
    hm, hp = qq - 2 * (1 + alpha) * eta**2, qq + 2 * (1 + alpha) * eta**2  # eq. (17)
    return (
        (1 - eta**2) * R + sp.Rational(1, 2) * mb * hp * A * R + mb * hm * w0 * R - eps * cpsi,
        -kappa0 * eta * R + sp.Rational(1, 2) * mb * hp * B * R + eps * spsi,
        (Q**2 - 4 * eta**2) * A + 2 * kappa * eta * B + sp.Rational(1, 4) * hp * R**2,
        -2 * kappa * eta * A + (Q**2 - 4 * eta**2) * B,
        Q**2 * w0 + sp.Rational(1, 4) * hm * R**2,
    )


@functools.lru_cache(maxsize=None)
def amplitude_equation(system: str):
    """Eliminate the absorber and the phase from eqs. (5) or (16) (compact symbols).

    Returns ``(poly, absorber)``: ``poly`` is the amplitude equation "poly = 0" as a
    polynomial in R whose constant term is −ε² (eq. 8 squared; eq. 19), and
    ``absorber`` the solution for A, B (and w0) in terms of R.
    """
    eqs = printed_balance_equations(system, compact=True)
    unknowns = [A, B] if system == "I" else [A, B, w0]
    absorber = sp.solve(list(eqs[2:]), unknowns, dict=True)[0]  # linear in the unknowns
    c_eq = sp.expand(eqs[0].subs(absorber))  # = X R − ε cψ, linear in cψ
    s_eq = sp.expand(eqs[1].subs(absorber))  # = Y R + ε sψ, linear in sψ
    # ε cψ = X R and ε sψ = −Y R, so (X² + Y²) R² − ε² = 0
    X_R = c_eq.subs(cpsi, 0)
    Y_R = s_eq.subs(spsi, 0)
    return sp.together(X_R**2 + Y_R**2 - eps**2), absorber


def printed_eq19(sign_as_printed: bool = True):
    """Eq. (19) with eq. (20), compact symbols: as printed ("(1 − η²)² − κ0²η²") or with
    the corrected "+" sign."""
    hm, hp = Q2 - 2 * (1 + alpha) * eta**2, Q2 + 2 * (1 + alpha) * eta**2
    H0, H1, H2 = printed_eq20()
    s = -1 if sign_as_printed else 1
    return (MB**2 * (sp.Rational(1, 4) * hp**2 * (H1**2 + H2**2) + hp * hm * H0 * H1 + hm**2 * H0**2) * R**6
            + MB * (hp * ((1 - eta**2) * H1 - kappa0 * eta * H2) + 2 * hm * (1 - eta**2) * H0) * R**4
            + ((1 - eta**2) ** 2 + s * kappa0**2 * eta**2) * R**2 - eps**2)


def printed_eq20():
    """(H0, H1, H2) of eq. (20), compact symbols."""
    hm, hp = Q2 - 2 * (1 + alpha) * eta**2, Q2 + 2 * (1 + alpha) * eta**2
    den = (Q**2 - 4 * eta**2) ** 2 + 4 * kappa**2 * eta**2
    return (-hm / (4 * Q**2), -sp.Rational(1, 4) * hp * (Q**2 - 4 * eta**2) / den,
            -sp.Rational(1, 4) * hp * (2 * kappa * eta) / den)


def printed_eq9():
    """(f, F1, F2) of eqs. (6) and (9), compact symbols."""
    f = Q2 - (1 + alpha) * eta**2
    den = (Q**2 - eta**2) ** 2 + kappa**2 * eta**2
    return f, -f * (Q**2 - eta**2) / den, -f * kappa * eta / den
