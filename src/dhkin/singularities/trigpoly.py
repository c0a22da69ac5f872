"""Trigonometric polynomials in the joint angles, exactly.

The singularity analysis works with polynomials in ``c_k = cos(theta_k)`` and
``s_k = sin(theta_k)`` instead of sympy's trigonometric functions: products, determinants,
reduction modulo ``c_k**2 + s_k**2 - 1`` and factoring are then fast polynomial
arithmetic over the rationals. This module converts between the two forms.

* :func:`to_fourier` writes a polynomial in ``c_k, s_k`` as a canonical finite Fourier
  series, a sum of ``A cos(k1 theta1 + k2 theta2 + ...)`` and ``B sin(...)`` terms. It is
  exact and unique, and it reads well: ``c2*c3 - s2*s3`` becomes ``cos(theta2 + theta3)``.
* :func:`half_angle_polynomial` substitutes ``t = tan(theta/2)`` for one angle, which turns
  a trigonometric equation in that angle into a polynomial equation in ``t``.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Callable
from dataclasses import dataclass
from fractions import Fraction

import sympy as sp

__all__ = [
    "TrigVariables",
    "to_fourier",
    "half_angle_polynomial",
    "reduce_circle",
    "reduce_poly",
    "determinant",
    "maximal_minors",
    "split_one_variable_factor",
    "factor_one_angle",
]


@dataclass(frozen=True)
class TrigVariables:
    """The polynomial variables of a robot's joints.

    For revolute joint k (1-based): ``c_k``, ``s_k`` stand for cos and sin of ``theta_k``;
    for prismatic joint k, ``d_k`` is used as it is.
    """

    angles: tuple[sp.Symbol, ...]    # theta_k or d_k, one per joint
    cosines: tuple[sp.Symbol | None, ...]
    sines: tuple[sp.Symbol | None, ...]

    @classmethod
    def of(cls, robot) -> TrigVariables:
        """The variables of ``robot``'s joints: ``c_k, s_k`` for a revolute joint, None for
        a prismatic one (its variable ``d_k`` enters plainly)."""
        cosines, sines = [], []
        for k, joint in enumerate(robot.joints, start=1):
            if joint.revolute:
                cosines.append(sp.Symbol(f"c{k}"))
                sines.append(sp.Symbol(f"s{k}"))
            else:
                cosines.append(None)
                sines.append(None)
        return cls(tuple(robot.symbols), tuple(cosines), tuple(sines))

    def generators(self, expression: sp.Expr) -> list[sp.Symbol]:
        """The polynomial variables present in ``expression``, in a fixed order."""
        present = expression.free_symbols
        gens = []
        for angle, c, s in zip(self.angles, self.cosines, self.sines, strict=True):
            if c is None:
                if angle in present:
                    gens.append(angle)
            else:
                gens += [g for g in (c, s) if g in present]
        return gens

    def circle_relations(self, gens) -> list[sp.Expr]:
        """``c_k**2 + s_k**2 - 1`` for each revolute joint with ``c_k`` or ``s_k`` in
        ``gens``."""
        return [c ** 2 + s ** 2 - 1 for c, s in zip(self.cosines, self.sines, strict=True)
                if c is not None and (c in gens or s in gens)]

    def angle_of(self, symbol: sp.Symbol) -> sp.Symbol:
        """The joint symbol (``theta_k`` or ``d_k``) that ``symbol`` (itself, ``c_k`` or
        ``s_k``) belongs to."""
        for angle, c, s in zip(self.angles, self.cosines, self.sines, strict=True):
            if symbol in (angle, c, s):
                return angle
        raise KeyError(symbol)

    def to_trig(self) -> dict[sp.Symbol, sp.Expr]:
        """Substitution ``c_k -> cos(theta_k)``, ``s_k -> sin(theta_k)``."""
        table = {}
        for angle, c, s in zip(self.angles, self.cosines, self.sines, strict=True):
            if c is not None:
                table[c] = sp.cos(angle)
                table[s] = sp.sin(angle)
        return table


def reduce_circle(expression: sp.Expr, variables: TrigVariables,
                  extra_relations=()) -> sp.Expr:
    """Normal form modulo ``c_k**2 + s_k**2 = 1`` (every ``c_k`` to degree at most 1).

    ``extra_relations`` are polynomials ``k**2 - r`` (``r`` rational) for symbols ``k``
    standing for square roots; ``k`` is then reduced to degree at most 1 as well.
    """
    expression = sp.expand(expression)
    gens = variables.generators(expression)
    squares = {}
    for relation in extra_relations:
        (symbol,) = relation.free_symbols
        squares[symbol] = -relation.subs(symbol, 0)
    gens += sorted((g for g in squares if expression.has(g) and g not in gens), key=str)
    if not gens:
        return expression
    poly = sp.Poly(expression, *gens)
    return reduce_poly(poly, variables, squares).as_expr()


def reduce_poly(poly: sp.Poly, variables: TrigVariables, squares=None) -> sp.Poly:
    """:func:`reduce_circle` on a Poly: rewrite ``c^2 -> 1 - s^2`` and ``k^2 -> r`` termwise."""
    squares = squares or {}
    gens = list(poly.gens)
    pairs = []
    for c, s in zip(variables.cosines, variables.sines, strict=True):
        if c is not None and c in gens:
            pairs.append((gens.index(c), gens.index(s) if s in gens else None))
    roots = [(gens.index(k), r) for k, r in squares.items() if k in gens]
    if not pairs and not roots:
        return poly
    needs_s = [(ic, is_) for ic, is_ in pairs if is_ is None]
    if needs_s:
        # make sure every sine is a generator
        extra = [variables.sines[variables.cosines.index(gens[ic])] for ic, _ in needs_s]
        poly = sp.Poly(poly.as_expr(), *(gens + extra))
        return reduce_poly(poly, variables, squares)
    result: dict[tuple[int, ...], object] = {}
    domain = poly.domain
    for monomial, coefficient in poly.as_dict(native=True).items():
        terms = {tuple(monomial): coefficient}
        for ic, is_ in pairs:
            expanded = {}
            for mono, coef in terms.items():
                power = mono[ic]
                if power < 2:
                    expanded[mono] = expanded.get(mono, domain.zero) + coef
                    continue
                half, rest = divmod(power, 2)
                # c^(2h + r) = c^r (1 - s^2)^h = c^r sum_j binom(h, j) (-1)^j s^(2j)
                for j in range(half + 1):
                    new = list(mono)
                    new[ic] = rest
                    new[is_] += 2 * j
                    new = tuple(new)
                    value = coef * domain.convert(math.comb(half, j) * (-1) ** j)
                    expanded[new] = expanded.get(new, domain.zero) + value
            terms = expanded
        for ik, r in roots:
            reduced_terms = {}
            for mono, coef in terms.items():
                power = mono[ik]
                if power >= 2:
                    half, rest = divmod(power, 2)
                    new = list(mono)
                    new[ik] = rest
                    mono = tuple(new)
                    coef = coef * domain.convert(r) ** half
                reduced_terms[mono] = reduced_terms.get(mono, domain.zero) + coef
            terms = reduced_terms
        for mono, coef in terms.items():
            result[mono] = result.get(mono, domain.zero) + coef
    result = {m: c for m, c in result.items() if c}
    return sp.Poly.from_dict(result, *poly.gens, domain=domain) if result else sp.Poly(
        0, *poly.gens, domain=domain)


def to_fourier(expression: sp.Expr, variables: TrigVariables) -> sp.Expr:
    """A polynomial in ``c_k, s_k`` as a canonical sum of cosines and sines of angle sums.

    >>> theta2, theta3 = sp.symbols("theta2 theta3")
    >>> v = TrigVariables((theta2, theta3), sp.symbols("c2 c3"), sp.symbols("s2 s3"))
    >>> c2, c3, s2, s3 = sp.symbols("c2 c3 s2 s3")
    >>> to_fourier(c2*c3 - s2*s3 + 2*s2, v)
    2*sin(theta2) + cos(theta2 + theta3)
    """
    expression = sp.expand(expression)
    pairs = [(angle, c, s) for angle, c, s in zip(variables.angles, variables.cosines,
                                                 variables.sines, strict=True)
             if c is not None and (expression.has(c) or expression.has(s))]
    if not pairs:
        return expression
    gens = [g for _, c, s in pairs for g in (c, s)]
    poly = sp.Poly(expression, *gens)
    # sum of coefficient * (re + i im) * z^key per key, z_k = exp(i theta_k)
    real: dict[tuple[int, ...], list] = {}
    imaginary: dict[tuple[int, ...], list] = {}
    rational = all(c.is_Rational for _, c in poly.terms())  # then sums in Fractions
    for monomial, coefficient in poly.terms():
        if rational:
            coefficient = Fraction(int(coefficient.p), int(coefficient.q))
        products = {(): (Fraction(1), Fraction(0))}
        for k in range(len(pairs)):
            laurent = _laurent(monomial[2 * k], monomial[2 * k + 1])
            products = {key + (e,): (x * u - y * v, x * v + y * u)
                        for key, (x, y) in products.items() for e, (u, v) in laurent.items()}
        for key, (x, y) in products.items():
            if not (key in real or all(k >= 0 for k in _first_nonzero(key))):
                continue  # a mirror key: carries the conjugate of its partner's coefficient
            for part, value in ((real, x), (imaginary, y)):
                if value:
                    part.setdefault(key, []).append(
                        coefficient * value if rational else
                        coefficient * sp.Rational(value.numerator, value.denominator))

    def total(terms, factor):
        if rational:
            value = factor * sum(terms, Fraction(0))
            return sp.Rational(value.numerator, value.denominator)
        return sp.expand(factor * sp.Add(*terms))

    result = []
    for key in sorted(set(real) | set(imaginary)):
        if all(k == 0 for k in key):
            result.append(total(real.get(key, []), 1))  # real for a real polynomial
            continue
        phase = sum(k * angle for (angle, _, _), k in zip(pairs, key, strict=True))
        # a z^key + conj(a) z^-key = 2 Re(a) cos(phase) - 2 Im(a) sin(phase)
        cos_part = total(real.get(key, []), 2)
        sin_part = total(imaginary.get(key, []), -2)
        result += [cos_part * sp.cos(phase), sin_part * sp.sin(phase)]
    return sp.Add(*result)


def _first_nonzero(key: tuple[int, ...]) -> tuple[int, ...]:
    """``(k,)`` for the first non-zero entry ``k`` of ``key`` (empty for the zero key)."""
    return next(((k,) for k in key if k != 0), ())


@functools.cache
def _laurent(a: int, b: int) -> dict[int, tuple[Fraction, Fraction]]:
    """``c^a s^b`` with ``c = (z + 1/z)/2``, ``s = (z - 1/z)/(2i)``: ``{power of z:
    (real, imaginary) coefficient}``."""
    unit = [(1, 0), (0, -1), (-1, 0), (0, 1)][b % 4]  # (-i)^b = 1 / i^b
    scale = Fraction(1, 2 ** (a + b))
    out: dict[int, tuple[Fraction, Fraction]] = {}
    for j in range(a + 1):
        for m in range(b + 1):
            e = a - 2 * j + b - 2 * m
            value = scale * math.comb(a, j) * math.comb(b, m) * (-1) ** m
            x, y = out.get(e, (Fraction(0), Fraction(0)))
            out[e] = (x + value * unit[0], y + value * unit[1])
    return {e: v for e, v in out.items() if v != (0, 0)}


def half_angle_polynomial(expression: sp.Expr, c: sp.Symbol, s: sp.Symbol,
                          t: sp.Symbol) -> tuple[sp.Expr, int]:
    """Substitute ``c = (1-t^2)/(1+t^2)``, ``s = 2t/(1+t^2)`` and clear the denominator.

    Returns ``(p, D)``: the polynomial numerator ``p(t)`` and the power ``D`` of
    ``(1 + t^2)`` that was multiplied in. A root ``t`` gives ``theta = 2 atan(t)``; if
    ``deg p < 2 D`` the equation also holds at ``theta = pi`` (``t`` at infinity).
    """
    poly = sp.Poly(sp.expand(expression), c, s)
    degree = max((a + b for a, b in poly.monoms()), default=0)
    total = sp.Integer(0)
    for (a, b), coefficient in poly.terms():
        total += coefficient * (1 - t ** 2) ** a * (2 * t) ** b * (1 + t ** 2) ** (degree - a - b)
    return sp.expand(total), degree


# ----- one-variable factors of a trigonometric polynomial -------------------------------
#
# The ring of trigonometric polynomials Q[c, s]/(c^2 + s^2 - 1) is not a unique-
# factorization domain (s^2 = (1 - c)(1 + c)), so factoring the normal form as an ordinary
# polynomial can miss factors: for example (d4 c3 - a3 s3)(a2 c2 + a3 c23 + d4 s23) has
# c3^2 terms, and its normal form no longer looks like a product. The functions below find
# the factors that depend on a single angle x: write F = sum_m coef_m(x) m(others); a
# trigonometric polynomial e(x) divides F exactly when it divides every coef_m, and the
# common zeros of the coef_m follow from the gcd of their half-angle numerators.


def _from_zeros(numerator: sp.Poly, degree: int, c: sp.Symbol, s: sp.Symbol) -> sp.Expr:
    """The trigonometric polynomial of degree ``degree`` whose half-angle form is ``numerator``.

    Uses ``t = s / (1 + c)``: ``t^j (1 + t^2)^-d = 2^-d s^j (1 + c)^(d-j)`` for ``j <= d`` and
    ``2^-d s^(2d-j) (1 - c)^(j-d)`` for ``j > d`` (from ``s^2 = (1 - c)(1 + c)``).
    """
    result = sp.Integer(0)
    for (j,), coefficient in numerator.terms():
        if j <= degree:
            result += coefficient * s ** j * (1 + c) ** (degree - j)
        else:
            result += coefficient * s ** (2 * degree - j) * (1 - c) ** (j - degree)
    return sp.expand(result)


def _divide_one_variable(numerator_expr, divisor_expr, c, s):
    """Exact quotient of two trigonometric polynomials in one angle, or None.

    Works in the exponential form ``z = exp(i x)`` (``c = (z + 1/z)/2``,
    ``s = (z - 1/z)/(2i)``), where trigonometric polynomials are Laurent polynomials over
    the Gaussian rationals and exact division is ordinary polynomial division.
    """
    z = sp.Symbol("_z")
    to_z = {c: (z + 1 / z) / 2, s: (z - 1 / z) / (2 * sp.I)}

    def laurent(expression):
        shift = sp.Poly(expression, c, s).total_degree()  # |powers of z| are at most this
        value = sp.expand(sp.expand(expression).subs(to_z) * z ** shift)
        if value.free_symbols - {z}:  # symbolic DH lengths: let sympy pick QQ_I[a2, ...]
            return sp.Poly(value, z), shift
        return sp.Poly(value, z, domain="QQ_I"), shift

    top, top_shift = laurent(numerator_expr)
    bottom, bottom_shift = laurent(divisor_expr)
    quotient, remainder = sp.div(top, bottom)
    if not remainder.is_zero:
        return None
    shift = top_shift - bottom_shift
    result = sp.Integer(0)
    for (k,), coefficient in quotient.terms():
        power = k - shift
        base = (c + sp.I * s) if power >= 0 else (c - sp.I * s)
        result += coefficient * base ** abs(power)
    result = sp.expand(result)
    conjugate = result.subs(sp.I, -sp.I)
    real = sp.expand((result + conjugate) / 2)
    imaginary = sp.expand((result - conjugate) / (2 * sp.I))
    circle = c ** 2 + s ** 2 - 1
    if imaginary != 0 and sp.reduced(imaginary, [circle], c, s)[1] != 0:
        return None
    return sp.reduced(real, [circle], c, s)[1] if real.has(c) else real


def split_one_variable_factor(expression: sp.Expr, c: sp.Symbol, s: sp.Symbol,
                              others: list[sp.Symbol], relations) -> tuple[sp.Expr, sp.Expr] | None:
    """Find ``e(x)`` (in ``c, s``) with ``expression = e * h`` modulo the circle relations.

    ``others`` are the remaining polynomial variables. Returns ``(e, h)`` with ``e`` of
    degree at least 1, or None when no one-variable factor exists.
    """
    poly = sp.Poly(sp.expand(expression), *others) if others else None
    coefficients = [term for _, term in poly.terms()] if poly is not None else [expression]
    # short coefficients first: a gcd of degree 0 (no factor) is then found early
    coefficients.sort(key=lambda e: (sp.Poly(e, c, s).total_degree() if e.has(c, s) else 0,
                                     len(sp.Add.make_args(e))))
    t = sp.Symbol("_t")
    common = None
    infinite = None
    for coefficient in coefficients:
        numerator, degree = half_angle_polynomial(coefficient, c, s, t)
        numerator = sp.Poly(numerator, t)
        if numerator.is_zero:
            continue
        at_infinity = 2 * degree - numerator.degree()
        common = numerator if common is None else sp.gcd(common, numerator)
        infinite = at_infinity if infinite is None else min(infinite, at_infinity)
        if common.degree() == 0 and infinite == 0:
            return None
    if common is None:
        return None
    zeros = common.degree() + infinite
    if zeros == 0 or zeros % 2:
        return None
    factor = _from_zeros(common.monic(), zeros // 2, c, s)
    quotient = sp.Integer(0)
    if poly is None:
        q = _divide_one_variable(expression, factor, c, s)
        if q is None:
            return None
        quotient = q
    else:
        for monomial, coefficient in poly.terms():
            q = _divide_one_variable(coefficient, factor, c, s)
            if q is None:
                return None
            quotient += q * sp.Mul(*[g ** k for g, k in zip(others, monomial, strict=True)])
    return factor, sp.expand(quotient)


def factor_one_angle(expression: sp.Expr, c: sp.Symbol, s: sp.Symbol) -> list[sp.Expr] | None:
    """Split a trigonometric polynomial in one angle into factors of lower degree.

    Factors the half-angle numerator over the rationals and regroups its irreducible
    factors (and the zeros at ``theta = pi``) into real trigonometric polynomials: every
    group needs an even number of zeros. Returns the factors (their product equals
    ``expression`` up to a constant), or None if it does not split.
    """
    t = sp.Symbol("_t")
    numerator, degree = half_angle_polynomial(expression, c, s, t)
    if degree < 2 or numerator.free_symbols - {t}:
        return None
    poly = sp.Poly(numerator, t)
    at_infinity = 2 * degree - poly.degree()
    _, parts = sp.factor_list(poly)
    even, odd = [], []
    for part, multiplicity in parts:
        for _ in range(multiplicity):
            (odd if part.degree() % 2 else even).append(part)
    groups = [(part, part.degree() // 2) for part in even]
    while odd and at_infinity:
        part = odd.pop(0)
        groups.append((part, (part.degree() + 1) // 2))
        at_infinity -= 1
    while len(odd) >= 2:
        first, second = odd.pop(0), odd.pop(0)
        groups.append((first * second, (first.degree() + second.degree()) // 2))
    if odd:
        return None  # cannot happen for a real polynomial; be safe
    while at_infinity >= 2:
        groups.append((sp.Poly(1, t), 1))
        at_infinity -= 2
    if len(groups) < 2:
        return None
    return [_from_zeros(part, d, c, s) for part, d in groups]


def determinant(matrix: sp.Matrix, gens, check: Callable[[], None] | None = None) -> sp.Poly:
    """Exact determinant of a square matrix of polynomials, as a Poly in ``gens``
    (``check``: see :func:`maximal_minors`).

    Cofactor expansion along the rows, keeping every minor of the rows seen so far by its
    set of columns (2^n minors in all): fast for the sparse 6x6 matrices of joint twists.
    """
    size = matrix.shape[0]
    zero = sp.Poly(0, *gens, domain="QQ")
    return maximal_minors(matrix, gens, check).get(tuple(range(size)), zero)


def maximal_minors(matrix: sp.Matrix, gens,
                   check: Callable[[], None] | None = None) -> dict[tuple[int, ...], sp.Poly]:
    """Every ``r x r`` minor of an ``r x n`` matrix (``r <= n``) of polynomials, as Polys in
    ``gens``, keyed by its columns (sorted tuple, 0-based); minors that vanish identically
    may be missing.

    The same row-by-row cofactor expansion as :func:`determinant`: after the last row the
    partial minors *are* the maximal minors, so all ``C(n, r)`` of them cost about as much
    as one determinant (the seven 6x6 minors of a 7-joint arm share every partial minor).
    ``check()``, if given, is called before each partial minor is extended (it may raise to
    stop: :meth:`dhkin.singularities.budget.Budget.check`).

    >>> c, s = sp.symbols("c s")
    >>> {k: v.as_expr() for k, v in maximal_minors(sp.Matrix([[c, s, 1]]), [c, s]).items()}
    {(0,): c, (1,): s, (2,): 1}
    """
    size, width = matrix.shape
    rows = [[sp.Poly(matrix[i, j], *gens, domain="QQ") for j in range(width)]
            for i in range(size)]
    zero = sp.Poly(0, *gens, domain="QQ")
    minors = {(): sp.Poly(1, *gens, domain="QQ")}
    for i in range(size):
        following = {}
        for columns, value in minors.items():
            if value.is_zero:
                continue
            if check:
                check()
            for j in range(width):
                if j in columns or rows[i][j].is_zero:
                    continue
                key = tuple(sorted(columns + (j,)))
                sign = -1 if sum(1 for c in columns if c > j) % 2 else 1
                term = rows[i][j] * value
                following[key] = following.get(key, zero) + (term if sign > 0 else -term)
        minors = following
    return minors
