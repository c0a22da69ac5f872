r"""det J in DH symbols: the textbook form ``a2 a3 s3 s5 (a2 c2 + a3 c23 - d5 s234)``.

The numeric analysis (:func:`dhkin.singularities.analyse`) works with the lengths of the
robot file as exact rationals; this module repeats the exact part with every non-zero
length of the DH table replaced by a positive symbol named after its row
(:func:`symbolic_table`):

* ``aK`` for the ``a`` of row K, ``dK`` for the ``d`` of row K (revolute joint K; for a
  prismatic joint K, ``dK`` is the joint variable, as everywhere in the package);
* a negative length ``-0.145`` becomes ``-d3`` with ``d3 = 29/200``: symbols are magnitudes
  (positive), the sign stays in the table;
* angles (``alpha``, joint offsets) and prismatic offsets stay exact numbers.

The determinant (or the blocks ``det J11``, ``det J22`` of a spherical wrist; for a 7-joint
arm the 6x6 minors) is factored in these symbols and ``c_k, s_k`` by the same routines as
the numeric one (:mod:`dhkin.singularities.exact`), so substituting the values gives the
numeric determinant exactly (checked in :func:`symbolic_parameters`). Each symbolic factor
is matched to the numeric factor it becomes: substituting ``values`` into
``factors[i]`` gives the numeric factor times a positive constant.

Printing: :func:`abbreviated` writes ``cos(theta2 + theta3)`` as ``c23`` and
``sin(theta2 + theta3 + theta4)`` as ``s234`` (LaTeX ``c_{23}``, ``s_{234}``); angle sums
with other coefficients print in full.

Conventions: joints 1-based in names; lengths in metres, angles in radians.
"""

from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass

import sympy as sp

from ..robot import Robot
from .exact import (
    ExactConstants,
    exact_determinant,
    factor_polynomial,
    jacobian_in_frame,
    middle_frame,
    wrist_blocks,
)
from .trigpoly import TrigVariables, reduce_circle, to_fourier

__all__ = [
    "SymbolicConstants",
    "SymbolicParameters",
    "symbolic_table",
    "symbolic_factorization",
    "symbolic_parameters",
    "abbreviated",
    "with_symbolic_parameters",
    "symbolic_text",
    "PARAMETER_MODES",
]

PARAMETER_MODES = ("numeric", "symbolic")


class SymbolicConstants(ExactConstants):
    """:class:`~dhkin.singularities.exact.ExactConstants` that lets expressions in the DH
    symbols through unchanged (only numbers are turned into ``_k`` symbols).

    >>> constants = SymbolicConstants()
    >>> a2 = sp.Symbol("a2", positive=True)
    >>> constants(-a2), constants(sp.sqrt(2) / 2)
    (-a2, _k1)
    """

    def __call__(self, value: sp.Expr) -> sp.Expr:
        if getattr(value, "free_symbols", None):
            return value
        return super().__call__(value)


def symbolic_table(robot: Robot) -> tuple[Robot, dict[sp.Symbol, sp.Expr]]:
    """The same arm with every non-zero length a positive symbol, and the symbols' values.

    Returns ``(table, values)``: ``table`` a :class:`~dhkin.robot.Robot` whose joints hold
    ``aK`` and ``dK`` (times -1 for a negative length) instead of the numbers, ``values``
    maps each symbol to its exact (positive) value in metres, ordered ``a1, d1, a2, ...``.

    >>> from dhkin import load_robot
    >>> table, values = symbolic_table(load_robot("our"))
    >>> table.joints[2].a, table.joints[2].d
    (a3, -d3)
    >>> {str(k): v for k, v in values.items()}["d3"]
    29/200
    """
    values: dict[sp.Symbol, sp.Expr] = {}
    joints = []
    for k, joint in enumerate(robot.joints, start=1):
        change = {}
        for name in ("a", "d"):
            value = getattr(joint, name)
            if name == "d" and not joint.revolute:
                continue  # dK is the joint variable of a prismatic joint
            value = sp.sympify(value)
            if value == 0:
                continue
            symbol = sp.Symbol(f"{name}{k}", positive=True)
            sign = -1 if value.is_negative or (not value.is_number or float(value) < 0) else 1
            values[symbol] = sp.nsimplify(sign * value) if value.is_Float else sign * value
            change[name] = sign * symbol
        joints.append(dataclasses.replace(joint, **change))
    return Robot.of(dataclasses.replace(robot, joints=tuple(joints))), values


def _fourier_form(polynomial: sp.Expr, variables: TrigVariables, constants: ExactConstants,
                  values: dict) -> tuple[sp.Expr, sp.Expr]:
    """``(form, scale)`` with ``polynomial == scale * form``: ``form`` the Fourier sum with
    its rational content taken out and the sign of its numerically largest term positive."""
    fourier = sp.expand(to_fourier(constants.restore(polynomial), variables))
    content, primitive = sp.factor_terms(fourier).as_coeff_Mul()
    primitive = sp.expand(primitive)
    terms = sp.Add.make_args(primitive)
    sizes = [abs(float(t.as_independent(*variables.angles)[0].subs(values))) for t in terms]
    largest = terms[max(range(len(terms)), key=sizes.__getitem__)]
    sign = 1 if float(largest.as_independent(*variables.angles)[0].subs(values)) > 0 else -1
    return sp.expand(sign * primitive), sign * content


def symbolic_factorization(table: Robot, values: dict, columns: list[int] | None = None,
                           decouple: bool = True):
    """The factored determinant of a symbolic table (:func:`symbolic_table`).

    Returns ``(constant, [(form, multiplicity, block), ...], blocks)``: det J (or the minor
    of ``columns``, 0-based joints, for a redundant arm) equals
    ``constant * prod(form**multiplicity)``; ``blocks`` is ``{"det_J11": ..., "det_J22":
    ...}`` when a spherical wrist decouples J (else None). Forms are Fourier sums in the
    joint symbols with symbolic coefficients (see :func:`_fourier_form`).
    """
    variables = TrigVariables.of(table)
    constants = SymbolicConstants()
    if decouple and columns is None and table.has_spherical_wrist:
        j11, j22 = wrist_blocks(table, variables, constants)
        pieces = {"det_J11": j11, "det_J22": j22}
    else:
        jac = jacobian_in_frame(table, middle_frame(table), None, variables, constants)
        pieces = {None: jac if columns is None else jac[:, columns]}
    constant, listed, blocks = sp.Integer(1), [], {}
    for name, matrix in pieces.items():
        c, raw = factor_polynomial(exact_determinant(matrix), variables, constants)
        block_constant, block_factors = c, []
        for polynomial, multiplicity in raw:
            form, scale = _fourier_form(polynomial, variables, constants, values)
            block_constant *= scale ** multiplicity
            block = name.replace("det_", "") if name else None
            block_factors.append((form, int(multiplicity), block))
        block_constant = sp.factor(sp.radsimp(block_constant))
        constant *= block_constant
        listed += block_factors
        if name:
            blocks[name] = sp.Mul(block_constant, *[f ** m for f, m, _ in block_factors])
    return sp.factor(constant), listed, (blocks or None)


@dataclass(frozen=True)
class SymbolicParameters:
    """The determinant of an analysis in DH symbols (built by :func:`symbolic_parameters`).

    ``values`` maps each symbol to its exact value (metres); ``determinant`` is det J in the
    symbols (None for a redundant arm); ``constant`` its constant part (a product of
    symbols); ``factors`` one expression for each entry of the analysis' ``factors`` (same
    order: the constant first when the analysis lists one); ``blocks`` the block
    determinants; ``minors`` (redundant arms) ``{left out joint: [forms]}`` and
    ``minor_constants`` (each minor is its constant times the product of its forms; a
    one-angle factor of degree 2 with symbolic coefficients is not split, so a minor may
    have fewer symbolic forms than numeric factors);
    ``cancelled`` the symbols of the table that do not appear; ``seconds`` the time taken.
    """

    values: dict[sp.Symbol, sp.Expr]
    determinant: sp.Expr | None
    constant: sp.Expr
    factors: tuple[sp.Expr, ...]
    blocks: dict[str, sp.Expr] | None
    minors: dict[str, list[sp.Expr]] | None
    cancelled: tuple[str, ...]
    seconds: float
    conditions: tuple[tuple[sp.Expr, ...], ...] = ()
    minor_constants: dict[str, sp.Expr] | None = None
    #: the symbols whose length is negative in the table (it enters as ``-aK`` / ``-dK``)
    negated: tuple[str, ...] = ()

    def substitute(self, expression: sp.Expr) -> sp.Expr:
        """``expression`` with the symbols replaced by their values."""
        return expression.subs(self.values)

    @property
    def factored(self) -> str:
        """The factored determinant with abbreviations (``a2 a3 s3 s5 (...)``)."""
        if self.determinant is None:
            return ""
        return abbreviated(self.determinant)

    @property
    def factored_latex(self) -> str:
        if self.determinant is None:
            return ""
        return abbreviated(self.determinant, latex=True)

    def values_latex(self) -> str:
        """``$a_{2} = 0.43$ m, ...`` (exact values shown as decimals) and the cancelled
        symbols, as a Markdown sentence fragment."""
        shown = ", ".join(f"${_name(k, True)} = {float(v):.6g}$"
                          for k, v in self.values.items())
        cancelled = ", ".join(f"${_name(sp.Symbol(c), True)}$" for c in self.cancelled)
        text = f"{shown} (metres)" + (f"; {cancelled} cancel" if cancelled else "")
        if self.negated:
            names = [_name(sp.Symbol(n), True) for n in self.negated]
            text += ("; the symbols are the lengths' magnitudes: the table's "
                     + ", ".join(f"${n} = -{float(self.values[sp.Symbol(m, positive=True)]):.6g}$"
                                 for n, m in zip(names, self.negated, strict=True))
                     + (" enters" if len(names) == 1 else " enter") + " the formula as "
                     + ", ".join(f"$-{n}$" for n in names))
        return text

    def update_json(self, data: dict, analysis) -> dict:
        """The JSON form of ``analysis`` (``data``) with the expressions in the symbols:
        ``determinant``, ``blocks``, ``factors[].expression`` (the numeric one kept as
        ``expression_numeric``) replaced; ``parameters``, ``cancelled``, ``factored`` and
        ``factored_latex`` added."""
        data = dict(data)
        data["parameters"] = {str(k): sp.sstr(v) for k, v in self.values.items()}
        data["cancelled"] = list(self.cancelled)
        if self.determinant is not None:
            data["determinant"] = sp.sstr(self.determinant)
            data["constant"] = sp.sstr(self.constant)
            data["factored"] = self.factored
            data["factored_latex"] = self.factored_latex
        if self.blocks is not None:
            data["blocks"] = {k: sp.sstr(v) for k, v in self.blocks.items()}
        if self.minors is not None:
            names = {m["left_out"]: m for m in data.get("minors", [])}
            data["minors"] = [dict(names[k], factors=[sp.sstr(f) for f in forms],
                                   factors_numeric=names[k]["factors"],
                                   constant=sp.sstr(self.minor_constants[k]),
                                   constant_numeric=names[k]["constant"])
                              for k, forms in self.minors.items() if k in names]
        if self.conditions:
            data["conditions"] = [dict(entry, factors=[sp.sstr(f) for f in forms],
                                       factors_numeric=entry["factors"],
                                       condition=" and ".join(f"{sp.sstr(f)} = 0"
                                                              for f in forms))
                                  for entry, forms in zip(data["conditions"], self.conditions,
                                                          strict=True)]
        entries = []
        for factor, symbolic in zip(analysis.factors, self.factors, strict=True):
            entries += [symbolic] * factor.multiplicity
        data["factors"] = [dict(entry, expression=sp.sstr(symbolic),
                                expression_numeric=entry["expression"],
                                abbreviated=abbreviated(symbolic))
                           for entry, symbolic in zip(data["factors"], entries, strict=True)]
        data["seconds_symbolic"] = round(self.seconds, 3)
        return data


def _match(numeric: sp.Expr, candidates: list[sp.Expr], values: dict) -> tuple[int, int]:
    """``(index, sign)`` of the symbolic candidate that becomes ``numeric`` times a non-zero
    constant of that sign after substituting ``values`` (exactly: coefficient vectors in
    the cos/sin atoms); AssertionError when there is none."""
    for i, candidate in enumerate(candidates):
        substituted = sp.expand(candidate.subs(values))
        atoms = sorted((substituted.atoms(sp.cos, sp.sin) | numeric.atoms(sp.cos, sp.sin)
                        | (substituted.free_symbols | numeric.free_symbols)),
                       key=sp.default_sort_key)
        if not atoms:
            continue
        left, right = sp.Poly(substituted, *atoms), sp.Poly(numeric, *atoms)
        if left.monoms() != right.monoms():
            continue
        ratios = {sp.nsimplify(sp.radsimp(a / b)) for a, b in
                  zip(left.coeffs(), right.coeffs(), strict=True)}
        if len(ratios) == 1:
            return i, (1 if ratios.pop().is_positive else -1)
    raise AssertionError(f"no symbolic form of {numeric}")


def symbolic_parameters(analysis) -> SymbolicParameters:
    """The determinant of a numeric :class:`~dhkin.singularities.SingularityAnalysis` in DH
    symbols, checked: substituting the values gives the numeric determinant (or each
    numeric minor) exactly, and each numeric factor is matched to the symbolic one it
    comes from (AssertionError otherwise).

    >>> from dhkin import load_robot
    >>> from dhkin.singularities import analyse
    >>> symbolic = symbolic_parameters(analyse(load_robot("our")))
    >>> symbolic.factored
    'a2 a3 s3 s5 (a2 c2 + a3 c23 - d5 s234)'
    >>> symbolic.cancelled
    ('d2', 'd3', 'd4', 'd6')
    """
    started = time.perf_counter()
    robot = analysis.robot
    table, values = symbolic_table(robot)
    variables = TrigVariables.of(robot)
    if analysis.minors is not None:
        minors, minor_constants, seen = {}, {}, set()
        for k, name in enumerate(robot.joint_names):
            columns = [j for j in range(robot.n) if j != k]
            c, listed, _ = symbolic_factorization(table, values, columns)
            minors[name] = [f for f, _, _ in listed]
            minor_constants[name] = c
            seen |= {str(s) for f in minors[name] for s in f.free_symbols}
            seen |= {str(s) for s in c.free_symbols}
        pool = [f for forms in minors.values() for f in forms]
        factors = []
        for factor in analysis.factors:
            i, sign = _match(factor.expression, pool, values)
            factors.append(sign * pool[i])
        conditions = tuple(tuple(sign * pool[i] for i, sign in
                                 (_match(f, pool, values) for f in condition.factors))
                           for condition in analysis.conditions or ())
        cancelled = tuple(str(s) for s in values if str(s) not in seen)
        return SymbolicParameters(values, None, sp.Integer(1), tuple(factors), None, minors,
                                  cancelled, time.perf_counter() - started, conditions,
                                  minor_constants, _negated(robot, values))
    constant, listed, blocks = symbolic_factorization(table, values,
                                                      decouple=analysis.decoupled)
    forms = [f for f, _, _ in listed]
    matched = {}
    for factor in analysis.factors:
        if factor.variables:
            i, sign = _match(factor.expression, forms, values)
            matched[i] = sign  # the sign of the numeric canonical form
    for i, sign in matched.items():
        forms[i] = sign * forms[i]
        constant *= sign ** listed[i][1]
    determinant = sp.Mul(constant, *[f ** m for f, (_, m, _) in zip(forms, listed,
                                                                    strict=True)])
    if _in_ring(determinant.subs(values), variables) != _in_ring(analysis.determinant,
                                                                  variables):
        raise AssertionError("the symbolic determinant does not reduce to the numeric one")
    factors = [constant if not f.variables else forms[_match(f.expression, forms, values)[0]]
               for f in analysis.factors]
    if len(matched) != len(forms):
        raise AssertionError("a symbolic factor has no numeric counterpart")
    free = {str(s) for s in determinant.free_symbols}
    cancelled = tuple(str(s) for s in values if str(s) not in free)
    return SymbolicParameters(values, determinant, constant, tuple(factors), blocks, None,
                              cancelled, time.perf_counter() - started,
                              negated=_negated(robot, values))


def _negated(robot: Robot, values: dict) -> tuple[str, ...]:
    """The names of the symbols (``a2``, ``d3``) whose table length is negative."""
    return tuple(str(symbol) for symbol in values
                 if float(getattr(robot.joints[int(str(symbol)[1:]) - 1], str(symbol)[0])) < 0)


def _in_ring(expression: sp.Expr, variables: TrigVariables) -> sp.Expr:
    """``expression`` (in cos/sin of angle sums) as its normal form in ``c_k, s_k``."""
    table = {}
    for angle, c, s in zip(variables.angles, variables.cosines, variables.sines, strict=True):
        if c is not None:
            table[sp.cos(angle)], table[sp.sin(angle)] = c, s
    return reduce_circle(sp.expand(sp.expand_trig(expression)).xreplace(table), variables)


# ----- printing with abbreviations -----------------------------------------------------------


def _abbreviation(atom, latex: bool):
    """``c23`` for ``cos(theta2 + theta3)`` (``c_{23}`` in LaTeX), None if the argument is
    not a plain sum of distinct ``thetaK``."""
    argument = atom.args[0]
    terms = sp.Add.make_args(argument)
    digits = []
    for term in terms:
        name = str(term)
        if not (term.is_Symbol and name.startswith("theta") and name[5:].isdigit()):
            return None
        digits.append(int(name[5:]))
    if len(set(digits)) != len(digits) or (len(digits) > 1 and max(digits) > 9):
        return None
    letter = "c" if atom.func is sp.cos else "s"
    index = "".join(str(d) for d in sorted(digits))
    return sp.Symbol(f"{letter}_{{{index}}}" if latex else f"{letter}{index}")


def _abbreviate(expression: sp.Expr, latex: bool) -> sp.Expr:
    table = {}
    for atom in expression.atoms(sp.cos, sp.sin):
        short = _abbreviation(atom, latex)
        if short is not None:
            table[atom] = short
    return expression.xreplace(table)


def _is_length(symbol) -> bool:
    name = str(symbol)
    return symbol.is_Symbol and name[:1] in "ad" and name[1:].isdigit()


def _name(symbol, latex: bool) -> str:
    name = str(symbol)
    if not latex:
        return name
    if name.startswith("theta"):
        return f"\\theta_{{{name[5:]}}}"
    if _is_length(symbol):
        return f"{name[0]}_{{{name[1:]}}}"
    return sp.latex(symbol)


def _monomial(term: sp.Expr, latex: bool) -> tuple[int, str]:
    """``(sign, text)`` of one product: number, then lengths, then the rest."""
    number, rest = term.as_coeff_Mul()
    sign = -1 if number < 0 else 1
    number = abs(number)
    parts = sp.Mul.make_args(rest) if rest != 1 else ()
    lengths = sorted((p for p in parts if _is_length(p.as_base_exp()[0])), key=str)
    others = sorted((p for p in parts if not _is_length(p.as_base_exp()[0])),
                    key=sp.default_sort_key)
    words = []
    if number != 1 or not parts:
        words.append(sp.latex(number) if latex else sp.sstr(number))
    for part in lengths + others:
        base, exponent = part.as_base_exp()
        if base.is_Symbol:
            text = _name(base, latex)
        elif latex:
            text = sp.latex(base, symbol_names={s: _name(s, True) for s in base.free_symbols})
        else:
            text = sp.sstr(base)
        if exponent != 1:
            text += f"^{{{exponent}}}" if latex else f"^{exponent}"
        words.append(text)
    return sign, " ".join(words)


def _sum_text(expression: sp.Expr, latex: bool) -> tuple[int, str]:
    """``(sign, text)`` of a sum, its first printed term made positive."""
    terms = [_monomial(t, latex) for t in sp.Add.make_args(expression)]
    terms.sort(key=lambda st: (st[1][:1] not in "ad", st[1]))
    sign = terms[0][0]
    text = terms[0][1]
    for term_sign, term in terms[1:]:
        text += (" + " if term_sign == sign else " - ") + term
    return sign, text


def abbreviated(expression: sp.Expr, latex: bool = False) -> str:
    r"""A product of factors printed the textbook way: sign, rational constant, lengths and
    one-term factors, then sums in parentheses (each with its first term positive);
    ``cos(theta2 + theta3)`` as ``c23``.

    >>> theta2, theta3, theta4 = sp.symbols("theta2 theta3 theta4")
    >>> a2, a3, d5 = sp.symbols("a2 a3 d5", positive=True)
    >>> f = (a2 * sp.cos(theta2) + a3 * sp.cos(theta2 + theta3)
    ...      - d5 * sp.sin(theta2 + theta3 + theta4))
    >>> abbreviated(a2 * a3 * sp.sin(theta3) * f)
    'a2 a3 s3 (a2 c2 + a3 c23 - d5 s234)'
    >>> abbreviated(-a2 * a3 * sp.sin(theta3) * f, latex=True)
    '-a_{2} a_{3} s_{3} \\left(a_{2} c_{2} + a_{3} c_{23} - d_{5} s_{234}\\right)'
    """
    expression = _abbreviate(expression, latex)
    if isinstance(expression, sp.Add):
        sign, text = _sum_text(expression, latex)
        return text if sign > 0 else f"-({text})"
    number, rest = expression.as_coeff_Mul()
    sign = -1 if number < 0 else 1
    singles, sums = [], []
    for part in (sp.Mul.make_args(rest) if rest != 1 else ()):
        base = part.as_base_exp()[0]
        (sums if isinstance(base, sp.Add) else singles).append(part)
    words = []
    if singles or abs(number) != 1:
        single_sign, single_text = _monomial(abs(number) * sp.Mul(*singles), latex)
        words.append(single_text)
    for part in sorted(sums, key=lambda p: sp.count_ops(p)):
        base, exponent = part.as_base_exp()
        part_sign, inner = _sum_text(base, latex)
        if part_sign < 0 and exponent % 2:
            sign = -sign
        wrapped = f"\\left({inner}\\right)" if latex else f"({inner})"
        if exponent != 1:
            wrapped += f"^{{{exponent}}}" if latex else f"^{exponent}"
        words.append(wrapped)
    text = " ".join(words) if words else "1"
    return f"-{text}" if sign < 0 else text


def with_symbolic_parameters(analysis, parameters: str = "symbolic"):
    """``analysis`` with :attr:`symbolic` set (``parameters="symbolic"``), for
    :func:`dhkin.singularities.analyse`; ValueError for an unknown mode."""
    if parameters not in PARAMETER_MODES:
        raise ValueError(f"unknown parameters {parameters!r}: use 'numeric' or 'symbolic'")
    if parameters == "numeric":
        return analysis
    return dataclasses.replace(analysis, symbolic=symbolic_parameters(analysis))


def symbolic_text(analysis) -> str:
    """The lines ``dhkin singularities ROBOT --symbolic-parameters`` adds to the report:
    the symbols and their values, the factored determinant with abbreviations (or, for a
    redundant arm, each minor's factors), and the cancelled parameters."""
    symbolic = analysis.symbolic
    lines = ["", "in DH symbols (lengths in metres; c23 = cos(theta2 + theta3), "
             "s234 = sin(theta2 + theta3 + theta4)):"]
    lines.append("  " + ", ".join(f"{k} = {sp.sstr(v)}" for k, v in symbolic.values.items()))
    if symbolic.determinant is not None:
        lines.append(f"  det J = {symbolic.factored}")
        for name, block in (symbolic.blocks or {}).items():
            lines.append(f"  {name} = {abbreviated(block)}")
    for name, forms in (symbolic.minors or {}).items():
        lines.append(f"  minor without {name}: factors " +
                     ", ".join(abbreviated(f) for f in forms))
    for forms in symbolic.conditions:
        lines.append("  condition: " + " and ".join(f"{abbreviated(f)} = 0" for f in forms))
    cancelled = ", ".join(symbolic.cancelled) if symbolic.cancelled else "none"
    lines.append(f"  cancelled (absent from the result): {cancelled}")
    return "\n".join(lines)
