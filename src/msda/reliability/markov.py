"""Continuous-time Markov model of component failures (docs/method.md#markov-model).

Each of ``n`` components is working or failed, giving ``2**n`` failure sets. Set ``i`` is
the bitmask of failed components in config order (bit ``k`` set: component ``k`` failed).
Failure of component ``k`` moves ``i -> i | 2**k`` at rate ``lambda_k`` per hour; repair,
where its rate ``mu_k`` is positive, moves ``i -> i & ~2**k``. The probability vector
obeys Chapman-Kolmogorov, ``dp/dt = A p`` with the generator ``A`` in column convention
(``A[j, i]`` is the rate from ``i`` to ``j``; every column sums to zero), so
``p(t) = expm(A t) p(0)``. Failure sets are then summed into the study's aggregated states
(order of failure ignored, the paper's Table 3).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np


def failure_sets(component_ids: Sequence[str]) -> list[frozenset[str]]:
    """All ``2**n`` failure sets, indexed by bitmask in the order of ``component_ids``."""
    return [
        frozenset(c for k, c in enumerate(component_ids) if mask >> k & 1)
        for mask in range(2 ** len(component_ids))
    ]


def generator(
    failure_rates_per_h: Sequence[float], repair_rates_per_h: Sequence[float] | None = None
) -> np.ndarray:
    """The continuous-time generator over all failure sets.

    Parameters
    ----------
    failure_rates_per_h : sequence of float
        ``lambda_k`` per component (1/h).
    repair_rates_per_h : sequence of float, optional
        ``mu_k`` per component (1/h); none (zeros) by default.

    Returns
    -------
    numpy.ndarray, shape (2**n, 2**n)
        ``A`` with ``A[j, i]`` the transition rate from set ``i`` to set ``j`` (1/h).
    """
    lam = np.asarray(failure_rates_per_h, dtype=float)
    mu = np.zeros_like(lam) if repair_rates_per_h is None else np.asarray(repair_rates_per_h, float)
    if lam.shape != mu.shape:
        raise ValueError(f"{lam.size} failure rates but {mu.size} repair rates")
    n_sets = 2**lam.size
    a = np.zeros((n_sets, n_sets))
    masks = np.arange(n_sets)
    for k in range(lam.size):
        bit = 1 << k
        working = masks[(masks & bit) == 0]
        a[working | bit, working] += lam[k]
        a[working, working | bit] += mu[k]
    a[masks, masks] = -a.sum(axis=0)
    return a


def set_probabilities(
    a: np.ndarray, durations_h: Sequence[float], p0: np.ndarray | None = None
) -> np.ndarray:
    """Solve ``p(t) = expm(A t) p(0)`` at each duration.

    Parameters
    ----------
    a : numpy.ndarray
        Generator from `generator` (1/h).
    durations_h : sequence of float
        Times ``t`` (h).
    p0 : numpy.ndarray, optional
        Initial distribution; by default all probability in set 0 (nothing failed).

    Returns
    -------
    numpy.ndarray, shape (len(durations_h), 2**n)
    """
    from scipy.linalg import expm

    if p0 is None:
        p0 = np.zeros(a.shape[0])
        p0[0] = 1.0
    return np.array([expm(a * t) @ p0 for t in durations_h])


def aggregate(
    p_sets: np.ndarray,
    component_ids: Sequence[str],
    state_failure_sets: Mapping[str, Sequence[frozenset[str]]],
) -> dict[str, np.ndarray]:
    """Sum failure-set probabilities into the configured states.

    Parameters
    ----------
    p_sets : numpy.ndarray, shape (..., 2**n)
        Probabilities per failure set, last axis indexed by bitmask.
    component_ids : sequence of str
        Component order that defines the bitmask.
    state_failure_sets : mapping
        State id to the failure sets it aggregates (each set in exactly one state).

    Returns
    -------
    dict
        State id to its probability array of shape ``p_sets.shape[:-1]``.
    """
    index = {s: i for i, s in enumerate(failure_sets(component_ids))}
    return {
        state: sum(p_sets[..., index[frozenset(s)]] for s in sets)
        for state, sets in state_failure_sets.items()
    }


def state_probabilities(
    components: Mapping[str, Mapping[str, float]],
    state_failure_sets: Mapping[str, Sequence[frozenset[str]]],
    durations_h: Sequence[float],
) -> dict[str, np.ndarray]:
    """Aggregated state probabilities at each duration, from config-style components.

    Parameters
    ----------
    components : mapping
        Component id to ``{"failure_rate_per_h": ..., "repair_rate_per_h": ...}`` (1/h),
        as config ``components`` holds them.
    state_failure_sets : mapping
        State id to its failure sets (`msda.config.Study.state_failure_sets`).
    durations_h : sequence of float
        Mission durations (h).

    Returns
    -------
    dict
        State id to an array of probabilities, one per duration.
    """
    ids = list(components)
    a = generator(
        [components[c]["failure_rate_per_h"] for c in ids],
        [components[c]["repair_rate_per_h"] for c in ids],
    )
    return aggregate(set_probabilities(a, durations_h), ids, state_failure_sets)


def probability_table(
    components: Mapping[str, Mapping[str, float]],
    state_failure_sets: Mapping[str, Sequence[frozenset[str]]],
    durations_h: Sequence[float],
    rate_factors: Sequence[float],
):
    """The state-probability table the sensitivity stage needs.

    Every state at every duration, for the configured rates (``perturbed = "none"``,
    ``rate_factor = 1.0``) and for each component's failure rate scaled by each factor.

    Returns
    -------
    pandas.DataFrame
        Columns ``state, duration_h, perturbed, rate_factor, p``.
    """
    import pandas as pd

    cases = [("none", 1.0, components)]
    for component in components:
        for factor in rate_factors:
            scaled = {c: dict(spec) for c, spec in components.items()}
            scaled[component]["failure_rate_per_h"] *= factor
            cases.append((component, float(factor), scaled))
    rows = []
    for perturbed, factor, comps in cases:
        probs = state_probabilities(comps, state_failure_sets, durations_h)
        for state, p in probs.items():
            for t, pk in zip(durations_h, p, strict=True):
                rows.append((state, float(t), perturbed, factor, float(pk)))
    return pd.DataFrame(rows, columns=["state", "duration_h", "perturbed", "rate_factor", "p"])
