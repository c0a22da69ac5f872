"""The exact expression grammar of robot files.

A value in a robot file is either a plain YAML number or a short string such as
``"pi/2"`` or ``"sqrt(0.55**2 + 0.045**2)"``. This module turns such a string into an
exact sympy number with a small recursive-descent parser of its own. File text never
reaches ``eval``, ``sympify`` or ``parse_expr`` (all three can execute code).

The grammar, in order of increasing precedence::

    expr   := term (("+" | "-") term)*
    term   := unary (("*" | "/") unary)*
    unary  := ("+" | "-") unary | power
    power  := atom ("**" unary)?              # right-associative, as in Python
    atom   := NUMBER | "pi" | "sqrt" "(" expr ")" | "(" expr ")"
    value  := expr ["deg"]                    # "deg": the whole value is in degrees

``deg`` may only end the value, and only where the caller allows degrees
(``parse_expression(text, degrees=True)``, the angle fields of robot files): it multiplies
the whole expression by ``pi/180``, exactly, so ``"90 deg"`` is ``pi/2`` and
``"45 + 45 deg"`` is ``pi/2`` too.

Decimal numbers become exact rationals (``0.43`` is ``43/100``). Limits keep every answer
instant, even for hostile input: at most 200 characters, 20 levels of nesting, exponents
that are rationals with numerator and denominator at most 64, and exact rationals of at most
200 digits.

>>> parse_expression("sqrt(0.55**2 + 0.045**2)")
sqrt(12181)/200
>>> parse_expression("-pi/2")
-pi/2
>>> parse_expression("-170 deg", degrees=True)
-17*pi/18
"""

from __future__ import annotations

import math
import re

import sympy as sp

__all__ = ["ExpressionError", "parse_expression", "exact_number"]

MAX_LENGTH = 200
MAX_DEPTH = 20
MAX_EXPONENT = 64
MAX_DIGITS = 200

_TOKEN = re.compile(
    r"\s*(?:"
    r"(?P<number>(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?)"
    r"|(?P<name>[A-Za-z_][A-Za-z_0-9]*)"
    r"|(?P<op>\*\*|[-+*/()])"
    r")"
)


class ExpressionError(ValueError):
    """A value string that is not an allowed exact expression."""


def _check_size(value: sp.Expr) -> sp.Expr:
    if value.is_Rational:
        digits = len(str(abs(value.p))) + len(str(value.q))
        if digits > MAX_DIGITS:
            raise ExpressionError("the number is too large to represent exactly")
    return value


def exact_number(text: str) -> sp.Rational:
    """The exact rational of a decimal literal such as ``"0.43"`` or ``"1e-3"``."""
    mantissa, _, exponent = text.lower().partition("e")
    if exponent and abs(int(exponent)) > MAX_DIGITS // 2:
        hint = " (a tiny value is written 0)" if int(exponent) < 0 else ""
        raise ExpressionError(f"the exponent of {text!r} is beyond +-{MAX_DIGITS // 2}{hint}")
    if len(mantissa) > MAX_DIGITS // 2:
        raise ExpressionError(f"{text!r} has too many digits")
    return sp.Rational(text)


#: The unit word that may end an angle: the value is in degrees.
DEGREES = "deg"


class _Parser:
    def __init__(self, text: str, degrees: bool = False):
        self.tokens = self._tokenize(text)
        self.position = 0
        self.depth = 0
        self.in_degrees = bool(self.tokens) and self.tokens[-1] == ("name", DEGREES)
        if self.in_degrees:
            if not degrees:
                raise ExpressionError(f"'{DEGREES}' (degrees) is allowed only for an angle, "
                                      "not for a length (metres)")
            self.tokens.pop()

    @staticmethod
    def _tokenize(text: str) -> list[tuple[str, str]]:
        tokens: list[tuple[str, str]] = []
        position = 0
        stripped = text.rstrip()
        while position < len(stripped):
            match = _TOKEN.match(stripped, position)
            if match is None or match.end() == position:
                bad = stripped[position:].lstrip()[:1]
                raise ExpressionError(f"unexpected character {bad!r}")
            kind = match.lastgroup
            tokens.append((kind, match.group(kind)))
            position = match.end()
        return tokens

    def peek(self) -> tuple[str, str] | None:
        return self.tokens[self.position] if self.position < len(self.tokens) else None

    def take(self, value: str | None = None) -> tuple[str, str]:
        token = self.peek()
        if token is None:
            raise ExpressionError("the expression ends too early")
        if value is not None and token[1] != value:
            raise ExpressionError(f"expected {value!r} but found {token[1]!r}")
        self.position += 1
        return token

    def nested(self):
        self.depth += 1
        if self.depth > MAX_DEPTH:
            raise ExpressionError("the expression is nested too deeply")

    def parse(self) -> sp.Expr:
        if not self.tokens:
            raise ExpressionError("the expression is empty")
        value = self.expr()
        if self.peek() is not None:
            raise ExpressionError(f"unexpected {self.peek()[1]!r}")
        return value * sp.pi / 180 if self.in_degrees else value

    def expr(self) -> sp.Expr:
        value = self.term()
        while self.peek() is not None and self.peek()[1] in "+-":
            op = self.take()[1]
            right = self.term()
            value = _check_size(value + right if op == "+" else value - right)
        return value

    def term(self) -> sp.Expr:
        value = self.unary()
        while self.peek() is not None and self.peek()[1] in ("*", "/"):
            op = self.take()[1]
            right = self.unary()
            if op == "*":
                value = value * right
            else:
                if right == 0:
                    raise ExpressionError("division by zero")
                value = value / right
            value = _check_size(value)
        return value

    def unary(self) -> sp.Expr:
        token = self.peek()
        if token is not None and token[1] in "+-":
            self.take()
            self.nested()
            value = self.unary()
            self.depth -= 1
            return -value if token[1] == "-" else value
        return self.power()

    def power(self) -> sp.Expr:
        base = self.atom()
        token = self.peek()
        if token is None or token[1] != "**":
            return base
        self.take()
        self.nested()
        exponent = self.unary()
        self.depth -= 1
        if not exponent.is_Rational:
            raise ExpressionError("an exponent must be a rational number")
        if abs(exponent.p) > MAX_EXPONENT or exponent.q > MAX_EXPONENT:
            raise ExpressionError(f"the exponent {exponent} is too large (limit {MAX_EXPONENT})")
        if base == 0 and exponent < 0:
            raise ExpressionError("division by zero")
        if base.is_Rational:
            size = max(len(str(abs(base.p))), len(str(base.q)))
            if size * abs(exponent.p) > MAX_DIGITS:
                raise ExpressionError("the power is too large to represent exactly")
        return _check_size(sp.Pow(base, exponent))

    def atom(self) -> sp.Expr:
        kind, text = self.take()
        if kind == "number":
            return _check_size(exact_number(text))
        if kind == "name":
            if text == "pi":
                return sp.pi
            if text == "sqrt":
                self.take("(")
                self.nested()
                argument = self.expr()
                self.depth -= 1
                self.take(")")
                return sp.sqrt(argument)
            if text == DEGREES:
                raise ExpressionError(f"'{DEGREES}' may only end the value, once (e.g. "
                                      "'-170 deg')")
            raise ExpressionError(f"unknown name {text!r} (allowed: pi, sqrt)")
        if text == "(":
            self.nested()
            value = self.expr()
            self.depth -= 1
            self.take(")")
            return value
        raise ExpressionError(f"unexpected {text!r}")


def parse_expression(text: str, degrees: bool = False) -> sp.Expr:
    """Parse an exact expression string to a finite real sympy number.

    Parameters
    ----------
    text : str
        Numbers, ``+ - * / **``, parentheses, ``pi`` and ``sqrt``; with ``degrees``, a
        final ``deg`` (the whole value in degrees, converted exactly to radians).
    degrees : bool
        Whether the value is an angle that may be written in degrees.

    Returns
    -------
    sympy.Expr
        An exact, finite, real number (a Rational, or an expression in pi and square roots).

    Raises
    ------
    ExpressionError
        With a short reason, for anything outside the grammar, too large, not real or not
        finite.
    """
    if not isinstance(text, str):
        raise ExpressionError("an expression must be a string")
    if len(text) > MAX_LENGTH:
        raise ExpressionError(f"the expression is longer than {MAX_LENGTH} characters")
    try:
        value = _Parser(text, degrees).parse()
    except ExpressionError:
        raise
    except (ArithmeticError, ValueError, TypeError, RecursionError, MemoryError) as error:
        raise ExpressionError(f"cannot evaluate it ({type(error).__name__})") from None
    if value.has(sp.zoo, sp.oo, -sp.oo, sp.nan):
        raise ExpressionError("the value is not finite")
    if value.is_real is not True:
        raise ExpressionError("the value is not a real number")
    approximate = float(value)
    if not math.isfinite(approximate):
        raise ExpressionError("the value is not finite")
    return value
