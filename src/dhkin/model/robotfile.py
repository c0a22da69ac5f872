"""Robot files: reading and checking the YAML that describes a DH table.

A robot file is YAML, read with a safe loader that also refuses tags, anchors, aliases and
duplicate keys. Its layout::

    name: Smokie OUR
    source: "Yazdanpanah 2017 (arXiv:1707.04821), Table 1"
    convention: standard        # standard (Spong/Siciliano) or modified (Craig)
    joints:
      - {type: revolute, a: 0, alpha: pi/2, d: 0, offset: 0, limits: [-pi, pi]}
      - {type: prismatic, a: 0, alpha: 0, theta: 0, offset: 0, limits: [0, 0.5]}
      - {type: revolute, a: 0, alpha: 0, d: 0.1, offset: pi, flip: true, limits: [-pi, pi]}
    tool: {xyz: [0, 0, 0.1], rpy: [0, 0, 0]}    # optional, after the last joint
    base: {xyz: [0, 0, 0], rpy: [0, 0, 0]}      # optional, before the first joint

A joint may say ``flip: true`` (default false) when it turns the other way: its variable
enters the table with a minus sign, ``theta = -q + offset`` (revolute) or
``d = -q + offset`` (prismatic), as some published tables write it (e.g. Kinova's Jaco).
Limits are always limits of ``q``.

Units: lengths in metres, angles in radians, or in degrees written ``"170 deg"`` (exact:
``"90 deg"`` is ``pi/2``). A value is a plain number or an exact expression string (see
:mod:`dhkin.model.expr`); decimals become exact rationals. Every value is finite; lengths
are within :data:`MAX_DIMENSION` and angles within :data:`MAX_ANGLE` (4 pi: limits of
``[-170, 170]`` meant as degrees are refused, suggesting ``-170 deg``). Every field is
documented on the book's Reference page "Robot files" (``book/reference/robot-file.md``). The DH
conventions are stated in :mod:`dhkin.model.dh`. ``tool`` and ``base`` are fixed
transforms ``Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll)`` with ``rpy = [roll, pitch, yaw]``.

Every problem with a file raises :class:`RobotFileError` with one line that names the file,
the joint (1-based) and the field. Nothing in a file is ever executed: values go through the
grammar of :mod:`dhkin.model.expr`, never through ``eval`` or ``sympify``. Only the errors
that bad input can cause become a :class:`RobotFileError` (:data:`INPUT_ERRORS`); any other
exception is a bug of dhkin and is raised as it is.
"""

from __future__ import annotations

import difflib
import math
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import sympy as sp
import yaml

from .dh import CONVENTIONS, JOINT_TYPES, DHTable, Joint, rpy_transform
from .expr import ExpressionError, exact_number, parse_expression
from .files import InputFileError, read_bounded

__all__ = ["RobotFileError", "MAX_FILE_BYTES", "MAX_JOINTS", "MAX_NESTING", "INPUT_ERRORS",
           "MAX_DIMENSION", "MAX_ANGLE", "SEE_REFERENCE", "read_robot_file", "table_from_dict",
           "shipped_robots", "robots_folder"]

#: The largest robot file read (bytes).
MAX_FILE_BYTES = 1 << 20
#: The most joints a robot file may list.
MAX_JOINTS = 64
#: The largest length (metres) in a robot file: a value beyond it is a typo or an attack,
#: and would make the numeric analysis meaningless (rows that look identically zero).
MAX_DIMENSION = 1e6
#: The largest angle (radians) in a robot file, 4 pi: limits of 170 meant as degrees would
#: be 9740 degrees. Angles in degrees are written ``"170 deg"``.
MAX_ANGLE = 4 * math.pi
#: Where the robot-file format is documented; robot-file errors about a value point to it.
SEE_REFERENCE = "see 'Robot files' in the book's Reference"

#: The exceptions that a bad robot description can raise while it is checked and built
#: (sympy's errors from the grammar's exact arithmetic are ValueErrors, TypeErrors or
#: ArithmeticErrors): the last safety net of :func:`read_robot_file` turns them into a
#: one-line :class:`RobotFileError`. Everything else (a RuntimeError, an AttributeError...)
#: is a programming error and propagates.
INPUT_ERRORS = (ValueError, TypeError, KeyError, ArithmeticError, RecursionError)

_TOP_FIELDS = ("name", "source", "description", "convention", "joints", "tool", "base")
_TOP_REQUIRED = ("name", "convention", "joints")
_JOINT_FIELDS = ("type", "a", "alpha", "d", "theta", "offset", "flip", "limits")
_TRANSFORM_FIELDS = ("xyz", "rpy")


class RobotFileError(ValueError):
    """A robot file that cannot be used, with a one-line message.

    Attributes ``path``, ``joint`` (1-based, or None) and ``field`` (or None) say where.
    """

    def __init__(self, reason: str, path: str | None = None, joint: int | None = None,
                 field: str | None = None):
        self.reason = reason
        self.path = path
        self.joint = joint
        self.field = field
        parts = [str(path) if path is not None else "<robot>"]
        if joint is not None:
            parts.append(f"joint {joint}")
        if field is not None:
            parts.append(f"field '{field}'")
        message = ": ".join(parts + [reason])
        super().__init__(" ".join(message.split()))


class _StrictLoader(yaml.SafeLoader):
    """Safe YAML loader that refuses duplicate keys and keeps huge integers as text."""

    def construct_yaml_int(self, node):
        if len(node.value) > 30:
            return _TooLarge(node.value)
        return super().construct_yaml_int(node)

    def construct_mapping(self, node, deep=False):
        keys = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            try:
                duplicate = key in keys
            except TypeError:
                duplicate = False
            if duplicate:
                raise yaml.constructor.ConstructorError(
                    None, None, f"duplicate key {key!r}", key_node.start_mark)
            try:
                keys.add(key)
            except TypeError:
                pass
        return super().construct_mapping(node, deep=deep)


_StrictLoader.add_constructor("tag:yaml.org,2002:int", _StrictLoader.construct_yaml_int)


_OPENING = (yaml.FlowSequenceStartToken, yaml.FlowMappingStartToken,
            yaml.BlockSequenceStartToken, yaml.BlockMappingStartToken)
_CLOSING = (yaml.FlowSequenceEndToken, yaml.FlowMappingEndToken, yaml.BlockEndToken)
#: The deepest nesting of YAML collections accepted.
MAX_NESTING = 32


class _TooLarge(str):
    """An integer literal too long to be a robot dimension (kept as text for the message)."""


def _read_yaml(text: str, where: str) -> Any:
    try:
        depth = 0
        for token in yaml.scan(text, Loader=yaml.SafeLoader):
            if isinstance(token, _OPENING):
                depth += 1
                if depth > MAX_NESTING:
                    line = token.start_mark.line + 1
                    raise RobotFileError(f"line {line}: YAML nested more than {MAX_NESTING} "
                                         "levels deep", where)
            elif isinstance(token, _CLOSING):
                depth -= 1
            if isinstance(token, (yaml.TagToken, yaml.AnchorToken, yaml.AliasToken)):
                kind = {yaml.TagToken: "tags", yaml.AnchorToken: "anchors",
                        yaml.AliasToken: "aliases"}[type(token)]
                line = token.start_mark.line + 1
                raise RobotFileError(f"line {line}: YAML {kind} are not allowed", where)
        return yaml.load(text, Loader=_StrictLoader)  # noqa: S506 - a SafeLoader subclass
    except RobotFileError:
        raise
    except yaml.MarkedYAMLError as error:
        mark = error.problem_mark or error.context_mark
        at = f"line {mark.line + 1}, column {mark.column + 1}: " if mark else ""
        problem = error.problem or error.context or "unreadable"
        raise RobotFileError(f"{at}invalid YAML ({problem})", where) from None
    except RecursionError:
        raise RobotFileError("invalid YAML (nested too deeply)", where) from None
    except (yaml.YAMLError, ValueError, TypeError, OverflowError) as error:
        reason = " ".join(str(error).split())[:120]
        raise RobotFileError(f"invalid YAML ({reason})", where) from None


def _value(raw: Any, where: str, joint: int | None, name: str, unit: str) -> sp.Expr:
    """An exact finite real from a YAML number or an expression string, in ``unit``
    (``"m"``: within :data:`MAX_DIMENSION`; ``"rad"``: within :data:`MAX_ANGLE`, and the
    degree form allowed)."""
    if isinstance(raw, np.generic) and not isinstance(raw, np.bool_):  # from Python callers
        raw = raw.item()
    if isinstance(raw, _TooLarge):
        raise RobotFileError(f"the number {raw[:12]}... ({len(raw)} digits) is too large",
                             where, joint, name)
    if isinstance(raw, (bool, np.bool_)):
        raise RobotFileError(f"expected a number or expression, got a boolean ({raw})",
                             where, joint, name)
    if isinstance(raw, int):
        if abs(raw) > 10 ** 12:
            digits = int(abs(raw).bit_length() * math.log10(2)) + 1
            raise RobotFileError(f"the integer of about {digits} digits is too large",
                                 where, joint, name)
        value = sp.Integer(raw)
    elif isinstance(raw, float):
        if not math.isfinite(raw):
            raise RobotFileError(f"expected a finite real number, got {raw}", where, joint, name)
        _check_range(raw, where, joint, name, unit)
        try:
            value = exact_number(repr(raw))
        except ExpressionError as error:
            raise RobotFileError(f"the number {raw!r} cannot be used: {error}", where, joint,
                                 name) from None
    elif isinstance(raw, str):
        try:
            value = parse_expression(raw, degrees=unit == "rad")
        except ExpressionError as error:
            shown = raw if len(raw) <= 40 else raw[:37] + "..."
            raise RobotFileError(f"{shown!r} is not an allowed expression: {error}",
                                 where, joint, name) from None
    else:
        kind = "nothing" if raw is None else type(raw).__name__
        raise RobotFileError(f"expected a number or expression, got {kind}", where, joint, name)
    _check_range(float(value), where, joint, name, unit)
    return value


def _check_range(number: float, where: str, joint: int | None, name: str, unit: str) -> None:
    """A :class:`RobotFileError` when ``number`` is beyond the range of a ``unit`` value."""
    if unit == "m" and abs(number) > MAX_DIMENSION:
        raise RobotFileError(f"{number:.6g} m is beyond the range of a robot dimension "
                             f"(|x| <= {MAX_DIMENSION:g} m; {SEE_REFERENCE})", where, joint, name)
    if unit == "rad" and abs(number) > MAX_ANGLE:
        raise RobotFileError(f"{number:.6g} rad is beyond +-4 pi: angles are radians, or "
                             f"degrees written as '{number:g} deg' ({SEE_REFERENCE})",
                             where, joint, name)


def _check_fields(mapping: dict, allowed, required, where, joint, context) -> None:
    for key in mapping:
        if not isinstance(key, str):
            raise RobotFileError(f"field names must be text, got {key!r}", where, joint)
        if key not in allowed:
            close = difflib.get_close_matches(key, allowed, n=1)
            hint = f" (did you mean '{close[0]}'?)" if close else ""
            raise RobotFileError(f"unknown {context}field{hint}; allowed: {', '.join(allowed)} "
                                 f"({SEE_REFERENCE})", where, joint, key)
    for key in required:
        if key not in mapping:
            raise RobotFileError("missing required field", where, joint, key)


def _text(raw, where, name) -> str:
    if type(raw) is not str or not raw.strip():
        raise RobotFileError("expected non-empty text", where, None, name)
    return raw.strip()


def _transform(raw, where, name) -> sp.Matrix:
    if not isinstance(raw, dict):
        raise RobotFileError("expected a mapping with 'xyz' and/or 'rpy'", where, None, name)
    _check_fields(raw, _TRANSFORM_FIELDS, (), where, None, f"{name} ")
    parts = {}
    for key in _TRANSFORM_FIELDS:
        values = raw.get(key, [0, 0, 0])
        if not isinstance(values, list) or len(values) != 3:
            raise RobotFileError(f"'{key}' must be a list of three values", where, None, name)
        unit = "m" if key == "xyz" else "rad"
        parts[key] = [_value(v, where, None, f"{name}.{key}", unit) for v in values]
    return rpy_transform(parts["xyz"], parts["rpy"])


def _joint(raw, k: int, where: str) -> Joint:
    if not isinstance(raw, dict):
        raise RobotFileError("expected a mapping of DH parameters", where, k)
    kind = raw.get("type")
    if "type" not in raw:
        raise RobotFileError("missing required field", where, k, "type")
    if kind not in JOINT_TYPES:
        raise RobotFileError(f"unknown joint type {kind!r} (expected revolute or prismatic)",
                             where, k, "type")
    variable, constant = ("theta", "d") if kind == "revolute" else ("d", "theta")
    _check_fields(raw, _JOINT_FIELDS, (), where, k, "")
    if variable in raw:
        raise RobotFileError(f"'{variable}' is the variable of a {kind} joint; give its "
                             "constant part as 'offset'", where, k, variable)
    for key in ("a", "alpha", constant, "limits"):
        if key not in raw:
            raise RobotFileError("missing required field", where, k, key)
    units = {"a": "m", "alpha": "rad", "d": "m", "theta": "rad"}
    values = {key: _value(raw[key], where, k, key, units[key])
              for key in ("a", "alpha", constant)}
    offset = _value(raw.get("offset", 0), where, k, "offset", units[variable])
    flip = raw.get("flip", False)
    if type(flip) is not bool:
        raise RobotFileError(f"expected true or false, got {flip!r}", where, k, "flip")
    limits = raw["limits"]
    if not isinstance(limits, list) or len(limits) != 2:
        raise RobotFileError("expected [lower, upper]", where, k, "limits")
    lower, upper = (_value(v, where, k, "limits", units[variable]) for v in limits)
    if not float(lower) < float(upper):
        raise RobotFileError(f"lower limit {float(lower):.6g} is not below upper limit "
                             f"{float(upper):.6g}", where, k, "limits")
    return Joint(type=kind, a=values["a"], alpha=values["alpha"], d=values.get("d"),
                 theta=values.get("theta"), offset=offset, limits=(lower, upper), flip=flip)


def table_from_dict(data: Any, where: str = "<robot>") -> DHTable:
    """Check a parsed robot description (a dict, as from YAML) and build its :class:`DHTable`.

    Raises :class:`RobotFileError` (one line) for every problem; the errors of
    :data:`INPUT_ERRORS` that slip past the checks become one too (a safety net).
    """
    try:
        return _table(data, where)
    except RobotFileError:
        raise
    except INPUT_ERRORS as error:  # a bad description must never end in a traceback
        reason = " ".join(str(error).split())[:100]
        raise RobotFileError(f"cannot use this robot description ({type(error).__name__}: "
                             f"{reason})", where) from None


def _table(data: Any, where: str) -> DHTable:
    """:func:`table_from_dict` without the safety net."""
    if not isinstance(data, dict):
        kind = "nothing" if data is None else type(data).__name__
        raise RobotFileError(f"expected a mapping at the top level, got {kind}", where)
    _check_fields(data, _TOP_FIELDS, _TOP_REQUIRED, where, None, "")
    name = _text(data["name"], where, "name")
    convention = data["convention"]
    if convention not in CONVENTIONS:
        raise RobotFileError(f"unknown convention {convention!r} (expected standard or "
                             "modified)", where, None, "convention")
    source = _text(data["source"], where, "source") if "source" in data else ""
    description = _text(data["description"], where, "description") if "description" in data \
        else ""
    rows = data["joints"]
    if not isinstance(rows, list):
        raise RobotFileError("expected a list of joints", where, None, "joints")
    if not rows:
        raise RobotFileError("the joint list is empty", where, None, "joints")
    if len(rows) > MAX_JOINTS:
        raise RobotFileError(f"more than {MAX_JOINTS} joints", where, None, "joints")
    joints = tuple(_joint(row, k, where) for k, row in enumerate(rows, start=1))
    base = _transform(data["base"], where, "base") if "base" in data else sp.eye(4)
    tool = _transform(data["tool"], where, "tool") if "tool" in data else sp.eye(4)
    return DHTable(name=name, convention=convention, joints=joints, source=source,
                   description=description, base=base, tool=tool, path=where)


def robots_folder():
    """The shipped robot files: inside the installed package, or the repository's robots/."""
    packaged = resources.files("dhkin") / "robots"
    if packaged.is_dir():
        return packaged
    return Path(__file__).resolve().parents[3] / "robots"


def shipped_robots() -> list[str]:
    """Names of the robot files that ship with dhkin (``dhkin.load_robot(name)`` finds them)."""
    folder = robots_folder()
    if not folder.is_dir():
        return []
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml"))


def _kind(path: Path, shown: str) -> str | None:
    """``"file"``, ``"folder"``, ``"other"`` or None (nothing there) for ``path``; a name
    that cannot be a file name (too long, a NUL byte) is a :class:`RobotFileError`."""
    try:
        if not path.exists():
            return None
        return "folder" if path.is_dir() else "file" if path.is_file() else "other"
    except ValueError:  # an embedded NUL byte
        raise RobotFileError("not a valid file name (it contains a NUL byte)", shown) from None
    except OSError as error:  # e.g. ENAMETOOLONG
        raise RobotFileError(f"not a usable file name ({error.strerror or error})",
                             shown) from None


def read_robot_file(path_or_name: str | Path) -> DHTable:
    """Read a robot file, or a shipped robot by bare name (``"our"``, ``"wam7"``, ...).

    Raises :class:`RobotFileError` (one line naming the file, joint and field) for anything
    wrong with the file; nothing in the file is executed.

    >>> read_robot_file("our").n
    6
    """
    text_path = str(path_or_name)
    # For messages: a path is named whole unless it is absurdly long (then its head and tail).
    shown = text_path if len(text_path) <= 200 else text_path[:100] + "..." + text_path[-60:]
    is_name = (isinstance(path_or_name, str) and "/" not in text_path and "\\" not in text_path
               and not text_path.endswith((".yaml", ".yml"))
               and _kind(Path(text_path), shown) is None)
    if is_name:
        candidate = robots_folder() / f"{text_path}.yaml"
        if _kind(candidate, shown) != "file":
            known = ", ".join(shipped_robots()) or "none"
            raise RobotFileError(f"no such robot file or shipped robot (shipped: {known})",
                                 shown)
        where = f"robots/{text_path}.yaml"
        raw = candidate.read_bytes()
    else:
        where = shown
        path = Path(text_path)
        if _kind(path, shown) == "folder":
            raise RobotFileError("is a folder, not a robot file", where)
        try:
            size = path.stat().st_size
        except OSError:
            size = 0  # read_bounded names the problem
        if size > MAX_FILE_BYTES:
            raise RobotFileError(f"file is too large ({size} bytes; limit {MAX_FILE_BYTES})",
                                 where)
        try:
            raw = read_bounded(path, MAX_FILE_BYTES)
        except InputFileError as error:
            raise RobotFileError(error.reason, where) from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError:
        raise RobotFileError("not UTF-8 text", where) from None
    return table_from_dict(_read_yaml(text, where), where)
