"""The one cache policy (dhkin.model.cache.per_table): per table (its exact content),
bounded."""

import dataclasses

import sympy as sp

from dhkin import load_robot
from dhkin.model.cache import per_table


def test_keyed_on_the_table_content_and_the_arguments():
    calls = []

    @per_table(maxsize=8)
    def build(table, extra):
        calls.append((table.name, extra))
        return len(calls)

    first, second = load_robot("our"), load_robot("our")     # equal tables, two objects
    assert first is not second and first.fingerprint == second.fingerprint
    assert build(first, 1) == build(first, 1) == build(second, 1) == 1
    assert build(first, 2) == 2
    moved = dataclasses.replace(first, tool=sp.Matrix(first.tool))
    assert moved.fingerprint == first.fingerprint             # the same tool, a new matrix
    shifted = dataclasses.replace(first, joints=(dataclasses.replace(
        first.joints[0], a=first.joints[0].a + sp.Rational(1, 1000)),) + first.joints[1:])
    assert build(shifted, 1) == 3                             # a different table
    assert len(calls) == 3


def test_bounded_least_recently_used_first():
    @per_table(maxsize=2)
    def build(table, extra):
        return object()

    arm = load_robot("ur5")
    a, b = build(arm, "a"), build(arm, "b")
    assert build(arm, "a") is a            # "a" is now the most recent
    build(arm, "c")                          # drops "b"
    assert build.cache_size() == 2
    assert build(arm, "a") is a
    assert build(arm, "b") is not b

