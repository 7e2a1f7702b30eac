"""The model variants beside the main model (docs/method.md#the-comparison):
``results/variants/comparison.parquet`` and the comparison's section of
``results/variants/summary.md``.

The comparison table is long, one row per model and item, ``table`` saying which:

- ``case``: per model, geometry and state, the case's ``safe``, ``ps_fpm``, ``phi_dev_deg``,
  ``bank_mean_deg``, ``valid`` and ``departed`` (the performance table's);
- ``sensitivity``: per model, expected value (``metric``), mission duration and variable,
  ``sensitivity_normalized`` and its ``rank`` (`magnitude_ranks`).

**Ranks.** Within one model, metric and duration the sensitivities are ranked by magnitude,
1 the largest; magnitudes equal to a relative `TIE_RTOL` (the rounding of a sum of
products: equal failure rates give equal sensitivities that differ in the last bits) share
a rank, the next rank skipping as many ("1, 2, 2, 4"); exact zeros are such a tie, ranked
after every non-zero value; a sensitivity that is not a number (E0 = 0) has no rank.

**Disagreements.** A variant disagrees with the main model on a case whose safe label
differs; the largest disagreements are those cases, by the magnitude of the difference in
Ps, then in phi_dev, followed by the cases whose label agrees, ordered the same way
(`disagreements`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from msda.variants import MAIN

#: Magnitudes that agree to this relative tolerance share a rank.
TIE_RTOL = 1e-9
#: The case columns the comparison keeps of each model's performance table.
CASE_COLUMNS = ("safe", "ps_fpm", "phi_dev_deg", "bank_mean_deg", "valid", "departed")
#: The fraction of a disagreement an entry must explain to be its cause ("most of the way").
MOST = 0.5
#: The sensitivity columns it keeps of each model's sensitivity table.
SENSITIVITY_COLUMNS = ("variable", "kind", "metric", "duration_h", "sensitivity_normalized")


def magnitude_ranks(values: Sequence[float]) -> list[float]:
    """Competition ranks of ``values`` by magnitude, 1 the largest (see the module
    docstring): ties within `TIE_RTOL` share the first rank of their group, exact zeros
    tie, NaN has no rank (NaN)."""
    values = [float(v) for v in values]
    order = sorted(
        (k for k, v in enumerate(values) if not math.isnan(v)), key=lambda k: -abs(values[k])
    )
    ranks = [math.nan] * len(values)
    first = None
    for position, k in enumerate(order, start=1):
        magnitude = abs(values[k])
        if first is None or not math.isclose(magnitude, first[1], rel_tol=TIE_RTOL, abs_tol=0.0):
            first = (position, magnitude)
        ranks[k] = float(first[0])
    return ranks


def sign(value: float) -> float:
    """-1, 0 or +1; NaN for NaN."""
    return float(np.sign(value)) if not math.isnan(value) else math.nan


def comparison_table(models: Mapping[str, tuple]):
    """The comparison table (see the module docstring) of every model.

    Parameters
    ----------
    models : mapping
        Model name (`msda.variants.MAIN` first, then each variant) to its performance and
        sensitivity tables (`msda.reliability.expected.performance_table`,
        `msda.reliability.sensitivity.sensitivity_table`).
    """
    import pandas as pd

    frames = []
    for name, (performance, _) in models.items():
        cases = performance[["geometry", "state", *CASE_COLUMNS]].copy()
        cases.insert(0, "model", name)
        cases.insert(0, "table", "case")
        frames.append(cases)
    for name, (_, sensitivities) in models.items():
        ranked = sensitivities[list(SENSITIVITY_COLUMNS)].copy()
        ranked["rank"] = np.nan
        for _, group in ranked.groupby(["metric", "duration_h"], sort=False):
            ranked.loc[group.index, "rank"] = magnitude_ranks(group["sensitivity_normalized"])
        ranked.insert(0, "model", name)
        ranked.insert(0, "table", "sensitivity")
        frames.append(ranked)
    table = pd.concat(frames, ignore_index=True)
    for column in ("safe", "valid", "departed"):
        table[column] = table[column].astype("boolean")
    return table


def cases_of(table, model: str):
    """One model's case rows, indexed by (geometry, state)."""
    rows = table[(table["table"] == "case") & (table["model"] == model)]
    return rows.set_index(["geometry", "state"])


def paired_cases(table, variant: str):
    """Every case of the main model beside the variant's: ``*_main``, ``*_variant`` and the
    differences ``d_ps_fpm``, ``d_phi_dev_deg`` (variant less main), ``differs`` (the safe
    labels)."""
    main, other = cases_of(table, MAIN), cases_of(table, variant)
    both = main[list(CASE_COLUMNS)].join(other[list(CASE_COLUMNS)], suffixes=("_main", "_variant"))
    both["d_ps_fpm"] = both["ps_fpm_variant"] - both["ps_fpm_main"]
    both["d_phi_dev_deg"] = both["phi_dev_deg_variant"] - both["phi_dev_deg_main"]
    both["differs"] = both["safe_main"] != both["safe_variant"]
    return both


def disagreements(table, variant: str, count: int):
    """The ``count`` largest disagreements of ``variant`` with the main model (see the
    module docstring): paired cases (`paired_cases`), ordered."""
    both = paired_cases(table, variant).reset_index()
    both["_ps"], both["_phi"] = both["d_ps_fpm"].abs(), both["d_phi_dev_deg"].abs()
    ordered = both.sort_values(
        ["differs", "_ps", "_phi", "geometry", "state"],
        ascending=[False, False, False, True, True],
        kind="mergesort",
    )
    return ordered.drop(columns=["_ps", "_phi"]).head(count).reset_index(drop=True)


def label_agreement(table, variant: str) -> list[list]:
    """Per state: cases, safe in the main model, safe in the variant, cases with the same
    label, and the geometries whose label differs (``+`` safe only in the variant, ``-``
    only in the main model)."""
    both = paired_cases(table, variant).reset_index()
    rows = []
    for state, cases in both.groupby("state", sort=False):
        differ = cases[cases["differs"]]
        named = ", ".join(
            f"{'+' if r.safe_variant else '-'}{r.geometry}" for r in differ.itertuples()
        )
        rows.append(
            [
                state,
                len(cases),
                int(cases["safe_main"].sum()),
                int(cases["safe_variant"].sum()),
                int((~cases["differs"]).sum()),
                named or "-",
            ]
        )
    return rows


def sensitivity_changes(table, variant: str):
    """The sensitivities whose sign or rank differs between the main model and
    ``variant``: per metric, duration and variable, both values and ranks, and which
    changed."""
    rows = table[table["table"] == "sensitivity"]
    keys = ["metric", "duration_h", "variable"]
    main = rows[rows["model"] == MAIN].set_index(keys)
    other = rows[rows["model"] == variant].set_index(keys)
    both = main[["sensitivity_normalized", "rank"]].join(
        other[["sensitivity_normalized", "rank"]], suffixes=("_main", "_variant")
    )
    main_sign = both["sensitivity_normalized_main"].map(sign)
    other_sign = both["sensitivity_normalized_variant"].map(sign)
    both["sign_changed"] = ~((main_sign == other_sign) | (main_sign.isna() & other_sign.isna()))
    both["rank_changed"] = ~(
        (both["rank_main"] == both["rank_variant"])
        | (both["rank_main"].isna() & both["rank_variant"].isna())
    )
    return both[both["sign_changed"] | both["rank_changed"]].reset_index()


def _table(header: list[str], rows: list[list]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return lines + [""]


def _number(value: float, fmt: str = "+.3g") -> str:
    return "n/a" if math.isnan(value) else format(value, fmt)


def _case_result(ps: float, phi: float, safe: bool) -> str:
    return f"Ps {ps:,.0f} ft/min, phi_dev {phi:.2f} deg, {'safe' if safe else 'unsafe'}"


def _sensitivity_section(table, variant: str) -> list[str]:
    changed = sensitivity_changes(table, variant)
    out = [
        "### Sensitivities whose sign or rank changes",
        "",
        "Normalized sensitivities (dE/dx) x0/E0, main model then variant; ranks by magnitude "
        "within each model, metric and duration, equal magnitudes and exact zeros sharing a "
        "rank (docs/method.md#the-comparison).",
        "",
    ]
    if changed.empty:
        return out + ["No sensitivity changes sign or rank.", ""]
    rows = []
    order = {m: k for k, m in enumerate(dict.fromkeys(table["metric"].dropna()))}
    changed = changed.sort_values(
        ["metric", "duration_h"], key=lambda c: c.map(order) if c.name == "metric" else c,
        kind="mergesort",
    )  # fmt: skip
    for (metric, duration), group in changed.groupby(["metric", "duration_h"], sort=False):
        signs = "; ".join(
            f"{r.variable} {_number(r.sensitivity_normalized_main)} -> "
            f"{_number(r.sensitivity_normalized_variant)}"
            for r in group[group["sign_changed"]].itertuples()
        )
        ranks = "; ".join(
            f"{r.variable} {_number(r.rank_main, '.0f')} -> {_number(r.rank_variant, '.0f')}"
            for r in group[group["rank_changed"]].sort_values("rank_main").itertuples()
        )
        rows.append([metric, f"{duration:,.0f}", signs or "-", ranks or "-"])
    return out + _table(["metric", "duration, h", "sign changes", "rank changes"], rows)


def _attribution_section(attribution, variant: str, count: int, account: dict) -> list[str]:
    out = ["### The largest disagreements and their cause", ""]
    out += [
        "The cases whose safe label differs, by the difference in Ps, then in phi_dev; then "
        "the others the same way. The cause is measured: each Table 2 entry anchored alone "
        "(everything else msda's own), the case's aircraft built, tuned and flown; `fraction` "
        "is how far that moves the case from the main model's result to the variant's (1 the "
        "whole way; Ps and phi_dev in units of the safety thresholds).",
        "",
    ]
    if not account["anchors_table2"]:
        return out + [
            "Attribution is by anchored Table 2 entries and is not available for this "
            f"variant, whose overlay changes {', '.join(account['sections'])}: its "
            "disagreements are listed without a cause.",
            "",
        ]
    mine = attribution[attribution["variant"] == variant]
    if mine.empty:
        return out + ["No disagreement to attribute.", ""]
    rows, details = [], []
    for rank, case in mine.groupby("disagreement", sort=True):
        first = case.iloc[0]
        measured = case[case["measured"]].sort_values("fraction", ascending=False, kind="mergesort")
        skipped = case[~case["measured"]]["entry"].tolist()
        most = measured[measured["fraction"] >= MOST]
        if measured.empty:
            cause = "none measured (budget)"
        elif len(most) > 1:
            cause = (
                f"each of {', '.join(most['entry'])} alone moves it most of the way "
                f"({', '.join(_number(f, '.2f') for f in most['fraction'])}): the case "
                "turns on any of several changes, not on one entry"
            )
        elif len(most) == 0:
            best = measured.iloc[0]
            cause = (
                f"no measured entry alone explains most (the most, {best['entry']}: "
                f"{_number(best['fraction'], '.2f')})"
            )
        else:
            best = most.iloc[0]
            flips = first["safe_main"] != first["safe_variant"]
            verdict = (
                "gives the variant's label"
                if bool(best["safe"]) == bool(first["safe_variant"])
                else "keeps the main model's label"
            )
            if not flips:
                verdict = "gives the label both models give"
            cause = (
                f"{best['entry']} ({_number(best['fraction'], '.2f')}, most of the way; "
                f"alone it {verdict})"
            )
        rows.append(
            [
                int(rank),
                f"{first['geometry']} {first['state']}",
                _case_result(first["ps_main_fpm"], first["phi_dev_main_deg"], first["safe_main"]),
                _case_result(
                    first["ps_variant_fpm"], first["phi_dev_variant_deg"], first["safe_variant"]
                ),
                cause,
            ]
        )
        fractions = "; ".join(
            f"{r.entry} {_number(r.fraction, '.2f')} (Ps {_number(r.fraction_ps_fpm, '.2f')}, "
            f"phi_dev {_number(r.fraction_phi_dev_deg, '.2f')})"
            for r in measured.itertuples()
        )
        details.append(
            f"- {first['geometry']} {first['state']}: measured {len(measured)} of "
            f"{len(case)} entries: {fractions or '-'}"
            + (f"; not measured (budget): {', '.join(skipped)}" if skipped else "")
        )
    out += _table(["#", "case", "main model", "variant", "cause (fraction explained)"], rows)
    return out + details + [""]


def comparison_markdown(table, attribution, accounts: Mapping[str, dict], count: int) -> str:
    """``results/variants/summary.md``: for every variant, what it changes, the label
    agreement per state with the main model, the sensitivities whose sign or rank changes,
    and its ``count`` largest disagreements with their measured cause.

    Parameters
    ----------
    table : pandas.DataFrame
        `comparison_table`.
    attribution : pandas.DataFrame
        `msda.comparison.attribution.attribution_table`.
    accounts : mapping
        Per variant: its ``overlay`` leaves, the ``sections`` it changes, the rules it
        ``rerun``\\s and whether it ``anchors_table2`` (`msda.variants.anchors_table2`).
    """
    out = [
        "# Model variants beside the main model",
        "",
        "The main model is results/; each variant is an overlay of the config, run into "
        "results/variants/<name>/, which holds what the overlay reruns and reads the rest "
        "from results/ (docs/method.md#model-variants).",
        "",
    ]
    for variant, account in accounts.items():
        both = paired_cases(table, variant)
        out += [
            f"## {variant}",
            "",
            f"Overlay: {', '.join(f'`{leaf}`' for leaf in account['overlay'])}; it changes "
            f"{', '.join(account['sections'])} and reruns {len(account['rerun'])} rules "
            f"({', '.join(account['rerun'])}).",
            "",
            "### Safe cases per state",
            "",
            f"The safe labels agree on {int((~both['differs']).sum())} of {len(both)} cases; "
            "`+` marks a geometry safe only in the variant, `-` one safe only in the main "
            "model.",
            "",
        ]
        out += _table(
            ["state", "cases", "safe, main", f"safe, {variant}", "same label", "differing"],
            label_agreement(table, variant),
        )
        out += _sensitivity_section(table, variant)
        largest = disagreements(table, variant, count)
        if not account["anchors_table2"]:
            rows = [
                [
                    k + 1,
                    f"{r.geometry} {r.state}",
                    _case_result(r.ps_fpm_main, r.phi_dev_deg_main, r.safe_main),
                    _case_result(r.ps_fpm_variant, r.phi_dev_deg_variant, r.safe_variant),
                ]
                for k, r in enumerate(largest.itertuples())
            ]
            out += _attribution_section(attribution, variant, count, account)
            out += _table(["#", "case", "main model", "variant"], rows)
        else:
            out += _attribution_section(attribution, variant, count, account)
    return "\n".join(out)
