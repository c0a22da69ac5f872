r"""The nearest point of a singular set in joint space, for a batch of configurations.

``q`` is (N, n), radians; the distance is ``|wrap(q* - q)|``, the Euclidean norm in joint
space with each difference wrapped to ``[-pi, pi)``, for the nearest ``q*`` of the zero set
of a :class:`~dhkin.singularities.compiled.CompiledSet`.

* **One-variable factors**: exact, from the roots on the whole circle.
* **Several variables**: the nearest point satisfies the Lagrange condition
  ``q* - q = G^T lambda`` (``G`` the gradient at ``q*``). :func:`project` iterates the
  least-norm point of the linearised zero set seen from ``q``,
  ``x <- q - G^T (G G^T)^-1 (f(x) + G (q - x))``; :func:`newton` then solves the Lagrange
  conditions with the Hessian (one factor), quadratically. The starts are ``q`` and, for
  each joint in which the first factor is of first degree, the points where the line
  through ``q`` along that joint meets the zero set (:func:`line_meetings`, closed form).
  A point counts only when every factor there is below
  :data:`dhkin.tolerances.ON_ZERO_SET`; the nearest one found is kept.
* **Where those starts are not enough**: at a start where a factor's gradient vanishes
  (``sin(theta2 + theta3 + theta4) = 1``, ``cos(theta1) = 1``: a local extremum of the
  factor) the linearised zero set is empty and the projection has no direction, and a
  condition of several factors (or a set of isolated points) has several local nearest
  points. So a condition of several factors always, and a single factor wherever no start
  converged, is also started from the coordinate starts of :func:`coordinate_starts`
  (``q`` moved along each joint of the set by +-0.1 rad, +-90 and 180 degrees), all in one
  batch (:func:`descend_all`). The distance is then finite for every non-empty set in the
  tests (``tests/test_singularities_proximity.py`` compares it with an independent
  search), but a projection is a local method: it is the nearest of the points found.
"""

from __future__ import annotations

import math

import numpy as np

from ..spatial import wrap_to_pi
from ..tolerances import ANGLE, ON_ZERO_SET, PROJECTION_STEP
from .compiled import CompiledSet

__all__ = ["nearest", "line_meetings", "project", "newton", "coordinate_starts",
           "descend_all"]

#: The smallest divisor of a step's size (no division by zero; any value below 0.5 gives
#: the same damped steps).
_TINY = np.finfo(float).tiny


def line_meetings(compiled: CompiledSet, q: np.ndarray, k: int) -> list[np.ndarray]:
    """Where the line through ``q`` (N, n) along joint ``k`` meets the first factor's zero
    set, for a factor ``A cos + B sin + C`` in that joint: two angles (N,) each, radians
    (NaN where there is no meeting)."""
    probes = []
    for angle in (0.0, math.pi / 2, math.pi):
        x = q.copy()
        x[:, k] = angle
        probes.append(compiled.first_values(x))
    c = (probes[0] + probes[2]) / 2
    a, b = probes[0] - c, probes[1] - c
    radius = np.hypot(a, b)
    with np.errstate(invalid="ignore", divide="ignore"):
        spread = np.arccos(np.where(radius > 0, -c / radius, np.nan))
    base = np.arctan2(b, a)
    return [base + spread, base - spread]


def _keep(compiled, q, point, best_distance, best_point) -> None:
    """Where ``point`` is on the zero set and nearer than the best so far, keep it (in
    place)."""
    with np.errstate(invalid="ignore"):
        ok = np.all(np.abs(compiled.values(np.nan_to_num(point))) < ON_ZERO_SET,
                    axis=1) & np.all(np.isfinite(point), axis=1)
        gap = np.linalg.norm(wrap_to_pi(np.nan_to_num(point) - q), axis=1)
    better = ok & (gap < best_distance)
    best_distance[better] = gap[better]
    best_point[better] = point[better]


def project(compiled: CompiledSet, q: np.ndarray, start: np.ndarray,
            iterations: int = 60) -> np.ndarray:
    """The linearised projection of the module docstring from ``start`` (N, n), damped to
    steps of at most 0.5 rad; a row stops once its step is below
    :data:`dhkin.tolerances.PROJECTION_STEP`. Returns the points (N, n)."""
    x = start.copy()
    active = np.arange(q.shape[0])
    for _ in range(iterations):
        if active.size == 0:
            break
        here, anchor = x[active], q[active]
        f, g = compiled.values_and_gradients(here)
        rhs = f + np.einsum("nmj,nj->nm", g, anchor - here)
        if g.shape[1] == 1:
            norm2 = np.einsum("nj,nj->n", g[:, 0], g[:, 0])
            with np.errstate(invalid="ignore", divide="ignore"):
                lam = rhs / norm2[:, None]
        else:
            gram = np.einsum("nmj,nlj->nml", g, g)
            lam = np.einsum("nml,nl->nm", np.linalg.pinv(gram), rhs)
        step = anchor - np.einsum("nmj,nm->nj", g, lam) - here
        size = np.linalg.norm(step, axis=1)
        scale = np.minimum(1.0, 0.5 / np.maximum(size, _TINY))  # damped
        x[active] = here + step * scale[:, None]
        active = active[~(size < PROJECTION_STEP) & np.isfinite(size)]
    return x


def _lagrange_step(compiled, x, q, lam):
    """One Newton step ``(delta_x, delta_lambda)`` on ``x - q = lambda grad f``, ``f = 0``,
    in the joints the factor has: shape (N, k + 1)."""
    columns = list(compiled.present)
    k = len(columns)
    f, g, h = compiled.with_hessian(x)
    system = np.zeros((x.shape[0], k + 1, k + 1))
    system[:, :k, :k] = np.eye(k) - lam[:, None, None] * h
    system[:, :k, k] = -g
    system[:, k, :k] = g
    residual = np.concatenate([x[:, columns] - q[:, columns] - lam[:, None] * g,
                               f[:, None]], axis=1)
    try:
        return np.linalg.solve(system, -residual[..., None])[..., 0]
    except np.linalg.LinAlgError:
        return np.einsum("nij,nj->ni", np.linalg.pinv(system), -residual)


def newton(compiled: CompiledSet, q: np.ndarray, start: np.ndarray,
           iterations: int = 30) -> np.ndarray:
    """Newton's method on the Lagrange conditions ``x - q = lambda grad f(x)``, ``f(x) = 0``
    of one factor (in the joints it has; the others stay at ``start``), from ``start``
    (N, n), with the Hessian of ``f``, damped to steps of at most 0.5 rad; a row stops once
    its step is below :data:`dhkin.tolerances.ANGLE`. Returns the points (N, n)."""
    columns = list(compiled.present)
    k = len(columns)
    x = start.copy()
    _, g, _ = compiled.with_hessian(x)
    with np.errstate(invalid="ignore", divide="ignore"):
        lam = np.einsum("nj,nj->n", g, x[:, columns] - q[:, columns]) / np.einsum(
            "nj,nj->n", g, g)
    active = np.flatnonzero(np.isfinite(lam) & np.all(np.isfinite(x), axis=1))
    lam = np.nan_to_num(lam)
    for _ in range(iterations):
        if active.size == 0:
            break
        delta = _lagrange_step(compiled, x[active], q[active], lam[active])
        size = np.abs(delta[:, :k]).max(axis=1)
        scale = np.minimum(1.0, 0.5 / np.maximum(size, _TINY))
        rows = x[active]
        rows[:, columns] = rows[:, columns] + scale[:, None] * delta[:, :k]
        x[active] = rows
        lam[active] = lam[active] + scale * delta[:, k]
        active = active[~(size < ANGLE) & np.isfinite(size)]
    return x


def _descend(compiled, q, starts, best_distance, best_point, iterations=8) -> None:
    """Refine each start (projection, then Newton for one factor or more projection for
    several) and keep the nearest zero found (in place)."""
    for start in starts:
        point = project(compiled, q, start, iterations=iterations)
        if len(compiled.set.expressions) == 1:
            point = newton(compiled, q, point)
        else:
            point = project(compiled, q, point)
        _keep(compiled, q, point, best_distance, best_point)


def _exact(compiled: CompiledSet, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The nearest root of a one-variable factor: distance (N,), point (N, n)."""
    s = compiled.set
    if not s.roots:
        return np.full(q.shape[0], np.inf), np.full(q.shape, np.nan)
    roots = np.array(s.roots)
    gaps = wrap_to_pi(roots[None, :] - q[:, s.joint, None])
    best = np.argmin(np.abs(gaps), axis=1)
    point = q.copy()
    point[:, s.joint] = roots[best]
    return np.abs(gaps[np.arange(q.shape[0]), best]), point


def _line_start(compiled: CompiledSet, q: np.ndarray) -> np.ndarray:
    """For each row, the nearest of the meetings along each linear joint's line (the row
    of ``q`` itself where there is none): (N, n)."""
    line_gap = np.full(q.shape[0], np.inf)
    line_start = q.copy()
    for k in compiled.linear:
        for angle in line_meetings(compiled, q, k):
            gap = wrap_to_pi(np.where(np.isfinite(angle), angle, 0.0) - q[:, k])
            better = np.isfinite(angle) & (np.abs(gap) < line_gap)
            line_gap[better] = np.abs(gap[better])
            line_start[better] = q[better]
            line_start[better, k] = q[better, k] + gap[better]
    return line_start


def _every_meeting(compiled: CompiledSet, q: np.ndarray) -> list[np.ndarray]:
    """Every meeting along every linear joint's line, as starts (N, n) each."""
    starts = []
    for k in compiled.linear:
        for angle in line_meetings(compiled, q, k):
            start = q.copy()
            start[:, k] += wrap_to_pi(np.where(np.isfinite(angle), angle, 0.0) - start[:, k])
            starts.append(start)
    return starts


#: The moves (rad) of :func:`coordinate_starts` along each joint of a set: a small one off
#: an extremum of a factor (where its gradient vanishes), and the quarter and half turns.
COORDINATE_MOVES = (0.1, -0.1, np.pi / 2, -np.pi / 2, np.pi)

#: The most rows (configurations times starts) one batch of :func:`descend_all` holds (a
#: memory bound: each row carries a few (m, n) arrays).
_BATCH_ROWS = 50_000


def coordinate_starts(compiled: CompiledSet, q: np.ndarray) -> np.ndarray:
    """The starts (S, N, n) of the rows ``q`` (N, n): ``q`` moved along each joint of the
    set (:attr:`~dhkin.singularities.compiled.CompiledSet.present`) by each of
    ``COORDINATE_MOVES``; ``S = 5 k`` for ``k`` joints."""
    starts = []
    for k in compiled.present:
        for move in COORDINATE_MOVES:
            start = q.copy()
            start[:, k] += move
            starts.append(start)
    return np.stack(starts)


def descend_all(compiled: CompiledSet, q: np.ndarray, starts: np.ndarray,
                best_distance: np.ndarray, best_point: np.ndarray) -> None:
    """Refine every start of ``starts`` (S, N, n) for the rows ``q`` (N, n) in batches
    (projection, then Newton's method for one factor or more projection for several) and
    keep, per row, the nearest zero found (in place)."""
    count, rows, n = starts.shape
    every_q = np.broadcast_to(q, starts.shape).reshape(-1, n)
    flat = starts.reshape(-1, n)
    distance = np.full(count * rows, np.inf)
    point = np.full(flat.shape, np.nan)
    for begin in range(0, len(flat), _BATCH_ROWS):
        part = slice(begin, begin + _BATCH_ROWS)
        sub_q = np.ascontiguousarray(every_q[part])
        refined = project(compiled, sub_q, flat[part], iterations=60)
        refined = (newton(compiled, sub_q, refined) if len(compiled.set.expressions) == 1
                   else project(compiled, sub_q, refined))
        sub_distance, sub_point = distance[part], point[part]
        _keep(compiled, sub_q, refined, sub_distance, sub_point)
        distance[part], point[part] = sub_distance, sub_point
    distance, point = distance.reshape(count, rows), point.reshape(count, rows, n)
    best = np.argmin(distance, axis=0)
    found = distance[best, np.arange(rows)]
    better = found < best_distance
    best_distance[better] = found[better]
    best_point[better] = point[best, np.arange(rows)][better]


def nearest(compiled: CompiledSet, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distance (N,) in radians and nearest point (N, n) of the set for ``q`` (N, n);
    ``inf`` and NaN where no start converged (a set without real zeros)."""
    if compiled.set.joint is not None:
        return _exact(compiled, q)
    line_start = _line_start(compiled, q)
    best_distance = np.full(q.shape[0], np.inf)
    best_point = np.full(q.shape, np.nan)
    _descend(compiled, q, [q.copy(), line_start], best_distance, best_point)
    _keep(compiled, q, line_start, best_distance, best_point)  # an exact zero: a bound
    failed = np.flatnonzero(~np.isfinite(best_distance))
    if failed.size:  # rare: every meeting as a start, then the meetings themselves
        sub_q = q[failed]
        sub_distance, sub_point = best_distance[failed], best_point[failed]
        _descend(compiled, sub_q, _every_meeting(compiled, sub_q), sub_distance, sub_point,
                 iterations=60)
        _keep(compiled, sub_q, line_start[failed], sub_distance, sub_point)
        best_distance[failed], best_point[failed] = sub_distance, sub_point
    if len(compiled.set.expressions) > 1:  # a condition: several local nearest points
        descend_all(compiled, q, coordinate_starts(compiled, q), best_distance, best_point)
    failed = np.flatnonzero(~np.isfinite(best_distance))
    if failed.size:  # a factor's gradient vanishes at every start so far
        sub_distance, sub_point = best_distance[failed], best_point[failed]
        descend_all(compiled, q[failed], coordinate_starts(compiled, q[failed]),
                    sub_distance, sub_point)
        best_distance[failed], best_point[failed] = sub_distance, sub_point
    return best_distance, best_point
