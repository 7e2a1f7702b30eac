"""Expected performance and expected availability over the states (docs/method.md#expected-values).

``E_G = sum_k p_k G_k`` (Eq. 6) for a performance metric ``G`` and
``E_A = sum_{k safe} p_k`` (Eq. 11, single interval ``T_M = T``).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np


def _aligned(p: Mapping[str, float], values: Mapping[str, object], what: str) -> list[str]:
    states = list(p)
    missing = sorted(set(states) - set(values))
    if missing:
        raise ValueError(f"{what} missing for state(s) {missing}")
    return states


def expected_performance(p: Mapping[str, float], g: Mapping[str, float]) -> float:
    """``E_G = sum_k p_k G_k``.

    Parameters
    ----------
    p : mapping
        State id to probability at one mission duration.
    g : mapping
        State id to the metric in that state (any unit; the result has the same unit).

    Raises
    ------
    ValueError
        If a state lacks a value or a value is not finite: a departed run must already
        carry finite metrics (docs/method.md#departures), so a NaN here is an upstream defect.
    """
    states = _aligned(p, g, "performance")
    values = np.array([g[s] for s in states], dtype=float)
    if not np.all(np.isfinite(values)):
        bad = [s for s, v in zip(states, values, strict=True) if not np.isfinite(v)]
        raise ValueError(f"non-finite performance in state(s) {bad}")
    return float(np.dot([p[s] for s in states], values))


def expected_availability(p: Mapping[str, float], safe: Mapping[str, bool]) -> float:
    """``E_A``: the probability of being in a safe state.

    Parameters
    ----------
    p : mapping
        State id to probability at one mission duration.
    safe : mapping
        State id to whether that state's case is safe.
    """
    states = _aligned(p, safe, "safety flag")
    return float(sum(p[s] for s in states if bool(safe[s])))


#: The expected values in the expected table: (column, performance column or None for E_A).
EXPECTED_COLUMNS = {"eg_ps_fpm": "ps_fpm", "eg_phi_dev_deg": "phi_dev_deg", "ea": None}


def expected_table(performance, probabilities, baseline: str):
    """E_G(Ps), E_G(phi_dev) and E_A of every geometry at every mission duration.

    Parameters
    ----------
    performance : pandas.DataFrame
        One row per (geometry, state): ``geometry, state, ps_fpm, phi_dev_deg, safe``.
    probabilities : pandas.DataFrame
        The Markov stage's ``state, duration_h, perturbed, rate_factor, p``.
    baseline : str
        The baseline geometry's id: it is also weighted with every perturbed failure rate,
        for the rate sensitivities.

    Returns
    -------
    pandas.DataFrame
        ``geometry, perturbed, rate_factor, duration_h, eg_ps_fpm, eg_phi_dev_deg, ea``;
        ``perturbed = none`` (rate factor 1) for every geometry, and each component's rate
        scaled by each factor for the baseline.
    """
    import pandas as pd

    rows = []
    weightings = probabilities.groupby(["perturbed", "rate_factor", "duration_h"], sort=False)
    for geometry, cases in performance.groupby("geometry", sort=False):
        by_state = cases.set_index("state")
        safe = by_state["safe"].to_dict()
        metrics = {c: by_state[m].to_dict() for c, m in EXPECTED_COLUMNS.items() if m is not None}
        for (perturbed, factor, duration), p in weightings:
            if perturbed != "none" and geometry != baseline:
                continue
            p_state = dict(zip(p["state"], p["p"], strict=True))
            row = {
                "geometry": geometry,
                "perturbed": perturbed,
                "rate_factor": float(factor),
                "duration_h": float(duration),
            }
            for column in EXPECTED_COLUMNS:
                row[column] = (
                    expected_performance(p_state, metrics[column])
                    if column in metrics
                    else expected_availability(p_state, safe)
                )
            rows.append(row)
    return pd.DataFrame(rows)


#: The performance table's columns, in order (the angle and deflection ranges follow): the
#: metrics, the verdict and why (`msda.flight.metrics`), whether the flight stayed inside
#: the model's ranges of validity (`msda.flight.validity`), and the gain margin of its bank
#: loop where refinement changed it (`msda.tuning.margins`; NaN otherwise).
PERFORMANCE_COLUMNS = (
    "geometry",
    "state",
    "ps_fpm",
    "phi_dev_deg",
    "phi_dev_max_deg",
    "bank_mean_deg",
    "safe",
    "reason",
    "departed",
    "departure_reason",
    "flown_s",
    "valid",
    "valid_window",
    "outside",
    "alpha_abs_max_deg",
    "beta_abs_max_deg",
    "alpha_abs_max_window_deg",
    "beta_abs_max_window_deg",
    "samples",
    "samples_inside",
    "bank_gain_margin_up_db",
    "bank_gain_margin_down_db",
)


def performance_table(summaries, geometries, states):
    """One row per (geometry, state) from the flights' one-row summaries, in study order.

    Raises
    ------
    ValueError
        Naming any (geometry, state) missing or repeated.
    """
    from collections import Counter

    import pandas as pd

    table = pd.concat(summaries, ignore_index=True)
    keys = list(zip(table["geometry"], table["state"], strict=True))
    expected = [(g, s) for g in geometries for s in states]
    counts = Counter(keys)
    if counts != Counter(expected):
        missing = sorted(set(expected) - set(keys))
        extra = sorted(k for k, n in counts.items() if n > 1 or k not in set(expected))
        raise ValueError(f"flight summaries: missing {missing}, repeated or unknown {extra}")
    order = {k: i for i, k in enumerate(expected)}
    table = table.iloc[sorted(range(len(keys)), key=lambda i: order[keys[i]])]
    ranges = [
        c
        for c in table.columns
        if c.endswith(("_min_deg", "_max_deg")) and c not in PERFORMANCE_COLUMNS
    ]
    return table[[*PERFORMANCE_COLUMNS, *ranges]].reset_index(drop=True)
