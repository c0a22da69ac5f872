"""The one cache policy: values computed from a DH table, kept per table, bounded.

Several results are costly to build and depend only on the arm: the compiled solvers of the
closed-form IK, the exact analysis behind the distance to each singularity, the single-row
kinematics of the iterative IK. They are kept here, under one rule:

* the key is the table object itself (its identity: a :class:`dhkin.model.DHTable` is
  compared by identity, ``eq=False``) and the extra arguments, which must be hashable;
* at most ``maxsize`` entries per cache, the least recently used dropped first, so a program
  that loads many arms does not keep them all alive;
* an entry goes when its table is garbage-collected.
"""

from __future__ import annotations

import functools
import weakref
from collections import OrderedDict
from collections.abc import Callable
from typing import Any

__all__ = ["per_table"]


def per_table(maxsize: int = 16) -> Callable[[Callable[..., Any]], Callable[..., Any]]:
    """Decorator: cache ``build(table, *args)`` per table object and hashable ``args``.

    The decorated function gains ``cache_clear()`` and ``cache_size()``.

    >>> from dhkin.model import read_robot_file
    >>> calls = []
    >>> @per_table(maxsize=2)
    ... def size(table):
    ...     calls.append(table.name)
    ...     return table.n
    >>> arm = read_robot_file("our")
    >>> size(arm), size(arm), calls
    (6, 6, ['Smokie OUR'])
    """
    if maxsize < 1:
        raise ValueError("maxsize must be at least 1")

    def decorate(build: Callable[..., Any]) -> Callable[..., Any]:
        entries: OrderedDict[tuple, Any] = OrderedDict()

        def forget(ident: int) -> None:
            for key in [k for k in entries if k[0] == ident]:
                del entries[key]

        @functools.wraps(build)
        def cached(table, *args):
            key = (id(table), args)
            if key in entries:
                entries.move_to_end(key)
                return entries[key]
            value = build(table, *args)
            if not any(k[0] == id(table) for k in entries):
                weakref.finalize(table, forget, id(table))
            entries[key] = value
            while len(entries) > maxsize:
                entries.popitem(last=False)
            return value

        cached.cache_clear = entries.clear
        cached.cache_size = lambda: len(entries)
        return cached

    return decorate
