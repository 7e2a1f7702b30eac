"""The two searches of the gain refinement, on any cost over the unit box
(docs/method.md#refinement): a global multi-start search on a cheap cost evaluated many
points at a time (the surrogate's), and a pattern search on an expensive cost evaluated one
point at a time (JSBSim's), whose end is a convergence test a budget cannot pass.

Both are pattern searches (generalized pattern search, Torczon 1997; with bounds, Lewis
and Torczon 1999): from a point, try a step of size ``h`` along each of ``n`` directions
in both senses (the poll), keep a step that lowers the cost, and halve ``h`` when none
does. A poll that fails is evidence of a minimum: no point around the incumbent, at
distance ``h`` along any of its directions and inside the box, is lower. At the smallest
step this is the test `pattern_search` ends on, with two sets of directions, the
coordinates and ``n`` turned ones: the incumbent is a local minimum of the cost at
resolution ``h_min``, the discrete form of first-order optimality in the box, and it needs
the cost itself at all ``4n`` neighbours, so a search that runs out of evaluations first
does not pass it. It asks nothing of the cost's smoothness: saturation,
departures and stopped flights make the JSBSim cost non-smooth, where a gradient or a
trust region that shrinks because its model is wrong says nothing about optimality.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

#: Poll directions of a box in n dimensions: +e_i then -e_i.


def directions(n: int) -> np.ndarray:
    """The 2n coordinate directions, +e_i then -e_i (a positive spanning set that conforms
    to the box's faces, as bound constraints need)."""
    return np.vstack([np.eye(n), -np.eye(n)])


def rotation(rng: np.random.Generator, n: int, lead: np.ndarray | None = None) -> np.ndarray:
    """``n`` orthonormal directions (the rows): random, uniform over rotations and
    reflections (the QR of a Gaussian matrix, its signs fixed as Mezzadri 2007 shows), or,
    with a nonzero ``lead``, ``lead``'s direction first and random ones orthogonal to it
    (Rosenbrock's 1960 rotation of the search directions onto the progress made)."""
    m = rng.standard_normal((n, n))
    if lead is not None and np.linalg.norm(lead) > 0.0:
        m[:, 0] = lead
    q, r = np.linalg.qr(m)
    return (q * np.sign(np.diag(r))).T


def distinct(points: np.ndarray, costs: np.ndarray, count: int, distance: float) -> np.ndarray:
    """Indices of up to ``count`` points, lowest cost first, each at least ``distance``
    (max-norm) from every one chosen before it."""
    chosen: list[int] = []
    for i in np.argsort(costs, kind="stable"):
        if not np.isfinite(costs[i]):
            break
        if all(np.abs(points[i] - points[j]).max() >= distance for j in chosen):
            chosen.append(int(i))
            if len(chosen) == count:
                break
    return np.array(chosen, dtype=int)


@dataclass
class MultiStart:
    """The local optima of a batched multi-start search, lowest cost first.

    Attributes
    ----------
    z, j : arrays
        Each start's end point and its cost.
    z0 : array
        Each start's starting point.
    step : array
        Each start's poll step at its end (below ``step_min`` once its poll failed there).
    evaluations : int
        Cost evaluations, the screening included.
    passes : int
        Batched evaluations.
    """

    z: np.ndarray
    j: np.ndarray
    z0: np.ndarray
    step: np.ndarray
    evaluations: int
    passes: int


def multistart(
    cost: Callable[[np.ndarray], np.ndarray],
    starts: np.ndarray,
    step: float,
    step_min: float,
    max_passes: int,
    decrease: float,
    prune: float = math.inf,
    duplicate: float = 0.0,
) -> MultiStart:
    """Pattern searches from every row of ``starts`` at once.

    Each batched evaluation (``cost`` of an ``(m, n)`` array, returning ``m`` costs) holds,
    for every active start, its ``2n`` poll points and the point a diagonal Newton step
    from its last complete poll proposes (the central differences of that poll give the
    gradient and curvature; a search step in the sense of Booker et al. 1999, which cannot
    harm the poll's guarantees). A start moves to the best of them when that is lower by
    more than ``decrease`` (relative), doubling its step (up to ``step``) after a Newton
    move, else halves its step; it stops once the step is below ``step_min``, after
    ``max_passes`` evaluations, when its cost is ``prune`` times the best start's, or when
    it comes within ``duplicate`` (max-norm) of a better start (their basins are one).
    """
    z = np.array(starts, float)
    j = cost(z)
    n = z.shape[1]
    h = np.full(len(z), step)
    stopped = np.zeros(len(z), bool)
    newton = np.full_like(z, np.nan)
    dirs = directions(n)
    evaluations, passes = len(z), 1
    for _ in range(max_passes):
        best = np.nanmin(j)
        if best > 0.0 and math.isfinite(prune):
            stopped |= j > prune * best
        order = np.argsort(j, kind="stable")
        for rank, i in enumerate(order):
            better = order[:rank]
            if not stopped[i] and any(
                not stopped[b] and np.abs(z[i] - z[b]).max() < duplicate for b in better
            ):
                stopped[i] = True
        active = np.flatnonzero((h >= step_min) & ~stopped)
        if active.size == 0:
            break
        trial = z[active, None, :] + h[active, None, None] * dirs[None]
        inside = ((trial >= 0.0) & (trial <= 1.0)).all(axis=2)
        proposed = newton[active]
        has_newton = np.isfinite(proposed).all(axis=1)
        points = np.concatenate([np.clip(trial, 0.0, 1.0), np.nan_to_num(proposed)[:, None]], 1)
        flat = points.reshape(-1, n)
        jt = cost(flat).reshape(len(active), len(dirs) + 1)
        evaluations += flat.shape[0]
        passes += 1
        jt[:, :-1] = np.where(inside, jt[:, :-1], np.inf)
        jt[:, -1] = np.where(has_newton, jt[:, -1], np.inf)
        for row, i in enumerate(active):
            poll = jt[row, :-1]
            pick = int(np.argmin(jt[row]))
            jb = jt[row, pick]
            # the Newton step of the next pass, from this poll's central differences
            plus, minus = poll[:n], poll[n:]
            if np.isfinite(poll).all():
                grad = (plus - minus) / (2.0 * h[i])
                curv = (plus - 2.0 * j[i] + minus) / h[i] ** 2
                stepped = np.where(curv > 0.0, -grad / np.where(curv > 0.0, curv, 1.0), 0.0)
                stepped = np.clip(stepped, -4.0 * h[i], 4.0 * h[i])
                newton[i] = np.clip(z[i] + stepped, 0.0, 1.0)
            else:
                newton[i] = np.nan
            if jb < j[i] * (1.0 - decrease):
                z[i], j[i] = points[row, pick], jb
                if pick == len(dirs):
                    h[i] = min(2.0 * h[i], step)
            else:
                h[i] /= 2.0
    order = np.argsort(j, kind="stable")
    return MultiStart(z[order], j[order], np.asarray(starts)[order], h[order], evaluations, passes)


@dataclass
class PatternResult:
    """Where `pattern_search` ended and why.

    Attributes
    ----------
    z : array
        The incumbent.
    j : float
        Its cost.
    converged : bool
        The poll failed at the smallest step: no neighbour at ``step_min`` is lower.
    stop_reason : str
    step : float
        The poll step reached.
    evaluations : int
    polls : int
        Polls that failed (complete).
    """

    z: np.ndarray
    j: float
    converged: bool
    stop_reason: str
    step: float
    evaluations: int
    polls: int = 0


def pattern_search(
    cost: Callable[[np.ndarray, float], float],
    z0: np.ndarray,
    j0: float,
    step: float,
    step_min: float,
    decrease: Callable[[float], float],
    max_evaluations: int,
    seed: int = 0,
    step_max: float | None = None,
) -> PatternResult:
    """A pattern search with opportunistic polls, from ``z0`` whose cost ``j0`` is known.

    ``cost(z, above)`` is the cost at ``z``; it may stop as soon as the cost is proven above
    ``above`` and return ``inf``. A point is better than the incumbent's ``j`` when its cost
    is below ``j - decrease(j)``. A poll tries the neighbours of the incumbent at the
    current step along ``n`` orthogonal directions, then their opposites, and moves to the
    first better one (a turned poll's first direction is the progress made, so a descent
    that goes on is found by its first flight); after a move it also tries the move
    repeated, doubled each time it pays (Hooke and Jeeves' pattern move, 1961, as a line
    search). Above ``step_min`` every poll turns its directions (`rotation`: the first
    along the progress of the last ``2n`` moves, the others random from a generator seeded
    by ``seed``), each neighbour projected onto the box: a valley that runs across the
    coordinates, where a coordinate poll finds no descent at its step and halves it until
    it creeps along in steps of the valley's width, has a turned direction that follows it
    (Rosenbrock 1960; the dense directions of mesh adaptive direct search, Audet and Dennis
    2006). The poll step doubles, up to ``step_max`` (default
    ``step``), after a move whose pattern move paid too: the descent goes on at least twice
    as far as the step, so the step is too small for it (the mesh's coarsening on success
    of Audet and Dennis 2006); measured on the refinement, a search that reached the last
    step far from its optimum, or began there in a widened box, otherwise crept the rest of
    the way at that step and spent its budget. A poll that fails is complete: every
    neighbour was flown, and the step halves. At ``step_min`` the coordinate poll comes first
    (its directions conform to the box's faces, as bound constraints need: Lewis and Torczon
    1999), then one turned poll: when both fail, the search ends converged;
    ``max_evaluations`` spent first ends it unconverged.
    """
    z, j = np.array(z0, float), float(j0)
    h = step
    h_max = max(step if step_max is None else step_max, step)
    n = z.size
    evaluations = polls = 0
    rng = np.random.default_rng(seed)
    coordinate_failed = False
    path = [z]  # the incumbents so far: the last 2n moves set the turned polls' lead

    def evaluate(point: np.ndarray, above: float) -> float:
        nonlocal evaluations
        evaluations += 1
        return cost(point, above)

    def result(converged: bool, reason: str) -> PatternResult:
        return PatternResult(z, j, converged, reason, h, evaluations, polls)

    def spent() -> PatternResult:
        return result(False, f"flight budget ({max_evaluations}) spent at poll step {h:g}")

    def inside(point: np.ndarray) -> bool:
        return bool(((point >= -1e-12) & (point <= 1.0 + 1e-12)).all())

    while True:
        if not np.array_equal(path[-1], z):
            path.append(z)
        # above the last step every poll turns its directions; at the last step the
        # coordinate poll comes first, then one turned poll: convergence needs both to fail
        last_step = h <= step_min * (1.0 + 1e-9)
        turned = not last_step or coordinate_failed
        lead = z - path[max(0, len(path) - 1 - 2 * n)]
        basis = rotation(rng, n, lead) if turned else np.eye(n)
        dirs = np.vstack([basis, -basis])
        trial = z[None, :] + h * dirs
        if turned:  # projected onto the box, as long as it still moves
            trial = np.clip(trial, 0.0, 1.0)
            feasible = [d for d in range(len(dirs)) if np.abs(trial[d] - z).max() > 1e-15]
        else:
            feasible = [d for d in range(len(dirs)) if inside(trial[d])]
            trial = np.clip(trial, 0.0, 1.0)
        target = j - decrease(j)
        moved = False
        for d in feasible:
            if evaluations >= max_evaluations:
                return spent()
            jd = evaluate(trial[d], target)
            if jd < target:
                start, z, j, moved = z, trial[d], float(jd), True
                break
        if moved:
            coordinate_failed = False
            # the pattern move: the displacement again, doubled each time it pays
            reach = z - start
            paid = False
            while evaluations < max_evaluations:
                ahead = z + reach
                if not inside(ahead):
                    break
                target = j - decrease(j)
                ja = evaluate(ahead, target)
                if not ja < target:
                    break
                z, j, reach, paid = ahead, float(ja), 2.0 * reach, True
            if paid:
                h = min(2.0 * h, h_max)
            continue
        polls += 1
        if last_step and not turned:
            coordinate_failed = True
            continue
        if last_step:
            return result(
                True,
                f"converged: no step of {h:g} along any gain or any of {n} other orthogonal "
                f"directions lowers J by more than {decrease(j):.3g}",
            )
        h = max(h / 2.0, step_min)


def unit_distance(a: np.ndarray, b: np.ndarray) -> float:
    """Largest coordinate difference of two normalized points."""
    return float(np.abs(np.asarray(a) - np.asarray(b)).max()) if len(a) else math.nan
