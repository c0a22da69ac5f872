"""The one cache policy: values computed from a DH table, kept per table, bounded.

Several results are costly to build and depend only on the arm: the compiled solvers of the
closed-form IK, the exact analysis behind the distance to each singularity, the single-row
kinematics of the iterative IK. They are kept here, under one rule:

* the key is the table's identity, :attr:`dhkin.model.DHTable.fingerprint` (its exact
  content: the same robot file loaded twice is one table, and its analysis is built once),
  and the extra arguments, which must be hashable;
* at most ``maxsize`` entries per cache, the least recently used dropped first, so a program
  that loads many arms does not keep them all alive (a cached value may hold its table: it
  goes with the entry).
"""

from __future__ import annotations

import functools
from collections import OrderedDict
from collections.abc import Callable
from typing import Any

__all__ = ["per_table"]


def per_table(maxsize: int = 16) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Decorator: cache ``build(table, *args)`` per table (its fingerprint) and hashable
    ``args``.

    The decorated function gains ``cache_clear()`` and ``cache_size()``.

    >>> from dhkin.model import read_robot_file
    >>> calls = []
    >>> @per_table(maxsize=2)
    ... def size(table):
    ...     calls.append(table.name)
    ...     return table.n
    >>> size(read_robot_file("our")), size(read_robot_file("our")), calls
    (6, 6, ['Smokie OUR'])
    """
    if maxsize < 1:
        raise ValueError("maxsize must be at least 1")

    def decorate(build: Callable[..., Any]) -> Callable[..., Any]:
        entries: OrderedDict[tuple, Any] = OrderedDict()

        @functools.wraps(build)
        def cached(table, *args):
            key = (table.fingerprint, args)
            if key in entries:
                entries.move_to_end(key)
                return entries[key]
            value = entries[key] = build(table, *args)
            while len(entries) > maxsize:
                entries.popitem(last=False)
            return value

        cached.cache_clear = entries.clear
        cached.cache_size = lambda: len(entries)
        return cached

    return decorate
