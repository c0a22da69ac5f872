"""The one cache policy (dhkin.model.cache.per_table): per table object, bounded, freed."""

import gc

from dhkin import load_robot
from dhkin.model.cache import per_table


def test_keyed_on_the_table_object_and_the_arguments():
    calls = []

    @per_table(maxsize=8)
    def build(table, extra):
        calls.append((table.name, extra))
        return len(calls)

    first, second = load_robot("our"), load_robot("our")     # equal tables, two objects
    assert build(first, 1) == build(first, 1) == 1
    assert build(first, 2) == 2
    assert build(second, 1) == 3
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


def test_entries_go_with_their_table():
    @per_table(maxsize=4)
    def build(table):
        return table.n

    arm = load_robot("wam6")
    build(arm)
    assert build.cache_size() == 1
    del arm
    gc.collect()
    assert build.cache_size() == 0
