"""``results/summary.md``: the study's headline numbers, each beside what the paper
publishes (docs/method.md#published-data-msda-uses): its Table 5; the study has to find its
outcomes itself, so most rows have no published counterpart.

Every verdict says why (the criteria an unsafe case fails, with their ranges), and every
verdict reached outside the aerodynamic model's ranges of validity is counted and named
(docs/method.md#range-of-validity), never silently part of the totals.
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

import pandas as pd

from msda.flight.validity import ranges_left


def _table(header: list[str], rows: list[list]) -> list[str]:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return lines + [""]


def _percent(p: float) -> str:
    return f"{100.0 * p:.4g}"


def _span(values, fmt: str) -> str:
    """``"low to high"`` of ``values`` as ``fmt`` prints them, or one number where they agree."""
    low, high = format(float(values.min()), fmt), format(float(values.max()), fmt)
    return low if low == high else f"{low} to {high}"


def _left_counts(outside) -> str:
    """How many cases left each range: ``"lattice 5, tables 3"``."""
    counts = Counter(name for text in outside for name in ranges_left(text))
    return ", ".join(f"{name} {n}" for name, n in counts.items()) or "-"


def _unsafe_by_criterion(performance, min_ps_fpm: float, max_phi_dev_deg: float) -> list[list]:
    """Per state and failed criterion: how many cases and the range of the failing value."""
    rows = []
    for state, cases in performance.groupby("state", sort=False):
        departed = cases["departed"]
        causes = ", ".join(
            f"{reason}: {n}"
            for reason, n in cases.loc[departed, "departure_reason"]
            .value_counts(sort=False)
            .items()
        )
        criteria = (
            ("departed", departed, "flown_s", "at {} s (" + causes + ")", ".1f"),
            (
                f"Ps < {min_ps_fpm:g} ft/min",
                ~(cases["ps_fpm"] >= min_ps_fpm),
                "ps_fpm",
                "{} ft/min",
                ",.0f",
            ),
            (
                f"phi_dev > {max_phi_dev_deg:g} deg",
                ~(cases["phi_dev_deg"] <= max_phi_dev_deg),
                "phi_dev_deg",
                "{} deg",
                ".1f",
            ),
        )
        for name, failed, column, form, fmt in criteria:
            if failed.any():
                spread = form.format(_span(cases.loc[failed, column], fmt))
                rows.append([state, name, int(failed.sum()), spread])
    return rows


@dataclass(frozen=True)
class SummaryTables:
    """The study's tables the summary reads (`msda.tables.read_table` of each).

    Attributes
    ----------
    performance : pandas.DataFrame
        ``results/performance.parquet``: every case's metrics and verdict.
    probabilities : pandas.DataFrame
        ``results/markov/state_probabilities.parquet``.
    expected : pandas.DataFrame
        ``results/expected.parquet``: E_G and E_A per geometry and duration.
    sensitivities : pandas.DataFrame
        ``results/sensitivities.parquet``.
    reachability : pandas.DataFrame
        ``results/reachability.parquet``.
    flying_qualities : pandas.DataFrame
        ``results/flying_qualities.parquet``.
    checks : pandas.DataFrame
        ``results/checks.parquet``: the baseline against public King Air 200 figures.
    """

    performance: pd.DataFrame
    probabilities: pd.DataFrame
    expected: pd.DataFrame
    sensitivities: pd.DataFrame
    reachability: pd.DataFrame
    flying_qualities: pd.DataFrame
    checks: pd.DataFrame

    @property
    def nominal_probabilities(self) -> pd.DataFrame:
        """The state probabilities at the nominal failure rates (no rate perturbed)."""
        return self.probabilities[self.probabilities["perturbed"] == "none"]


def summary_markdown(
    tables: SummaryTables,
    published: dict,
    baseline: str,
    safety: dict,
    margin_limit_db: float,
    top: int = 3,
) -> str:
    """The summary's Markdown text (see the module docstring); every number from the tables.

    Parameters
    ----------
    tables : SummaryTables
    published : dict
        The paper's Table 5 as printed (``state_probabilities_percent``).
    baseline : str
        The baseline geometry's id.
    safety : dict
        The config's thresholds, which the reasons are stated against.
    margin_limit_db : float
        The gain margin asked of a refined bank loop (config ``tuning.margin.limit_db``).
    top : int
        How many sensitivities to list per metric and duration.
    """
    performance = tables.performance
    out = ["# msda study summary", ""]
    out += _safe_cases(performance)
    out += _unsafe_reasons(performance, safety)
    out += _validity(performance)
    out += _margins(performance, margin_limit_db)
    out += _state_probabilities(tables.nominal_probabilities, published)
    out += _expected_values(tables, baseline)
    out += _sensitivities(tables.sensitivities, top)
    out += _reachability(tables.reachability)
    out += _checks(tables.checks)
    out += _flying_qualities(tables.flying_qualities, baseline)
    out += [
        "Of the paper's outcomes only Table 5 is compared here: msda finds the rest itself "
        "(docs/method.md#published-data-msda-uses), so the other sections have no published "
        "column.",
        "",
    ]
    return "\n".join(out)


def _safe_cases(performance) -> list[str]:
    """Per state: the cases, safe, unsafe, departed and outside the ranges, and the fewer of
    the safe and the unsafe named."""
    out = [
        "## Safe cases per state",
        "",
        f"A case is safe when Ps and the bank deviation over the metric window meet the "
        f"config's thresholds and it did not depart; {len(performance)} cases. Where most of a "
        "state's cases are unsafe, its safe ones are named.",
        "",
    ]
    rows = []
    for state, cases in performance.groupby("state", sort=False):
        unsafe = ~cases["safe"]
        named = (
            f"unsafe: {', '.join(cases.loc[unsafe, 'geometry'])}"
            if unsafe.sum() <= (~unsafe).sum()
            else f"safe: {', '.join(cases.loc[~unsafe, 'geometry']) or 'none'}"
        )
        rows.append(
            [
                state,
                len(cases),
                int((~unsafe).sum()),
                int(unsafe.sum()),
                int(cases["departed"].sum()),
                int((~cases["valid"]).sum()),
                named if unsafe.any() else "-",
            ]
        )
    return out + _table(
        ["state", "cases", "safe", "unsafe", "departed", "outside range", "named"], rows
    )


def _unsafe_reasons(performance, safety: dict) -> list[str]:
    """Per state and failed criterion (`_unsafe_by_criterion`), or that every case is safe."""
    out = [
        "## Why the unsafe cases are unsafe",
        "",
        "Each failed criterion, how many cases fail it and the range of the failing value "
        "(every case's reason is in the `reason` column of results/performance.parquet).",
        "",
    ]
    if not (~performance["safe"]).any():
        return out + ["Every case is safe.", ""]
    return out + _table(
        ["state", "criterion failed", "cases", "range"],
        _unsafe_by_criterion(performance, safety["min_ps_fpm"], safety["max_phi_dev_deg"]),
    )


def _validity(performance) -> list[str]:
    """Per state: the cases and samples inside the ranges of validity, the largest angles
    flown and the ranges left."""
    out = [
        "## Inside the model's ranges of validity (docs/method.md#range-of-validity)",
        "",
        "A flight is inside when every recorded sample's angle of attack and sideslip lie in "
        "every range of config `validity`; a verdict reached outside keeps its place in the "
        "totals above and is flagged here.",
        "",
    ]
    rows = []
    for state, cases in performance.groupby("state", sort=False):
        rows.append(
            [
                state,
                f"{int(cases['valid'].sum())} of {len(cases)}",
                f"{int(cases['valid_window'].sum())} of {len(cases)}",
                f"{100.0 * cases['samples_inside'].sum() / cases['samples'].sum():.1f}",
                _span(cases["alpha_abs_max_deg"], ".1f"),
                _span(cases["beta_abs_max_deg"], ".1f"),
                _span(cases["beta_abs_max_window_deg"], ".1f"),
                _some(cases.loc[~cases["valid"], "geometry"], cases["geometry"]),
                _left_counts(cases["outside"]),
            ]
        )
    return out + _table(
        [
            "state",
            "inside, whole flight",
            "inside, window",
            "samples inside, %",
            "max abs alpha, deg",
            "max abs beta, deg",
            "max abs beta in the window, deg",
            "outside",
            "ranges left (cases)",
        ],
        rows,
    )


def _state_probabilities(nominal, published: dict) -> list[str]:
    """Per state and duration: the nominal probability beside Table 5's as printed."""
    printed = dict(published["state_probabilities_percent"])
    durations = printed.pop("durations_h")
    out = ["## State probabilities, percent (ours / the paper's Table 5 as printed)", ""]
    rows = []
    for state, p in nominal.groupby("state", sort=False):
        by_t = dict(zip(p["duration_h"], p["p"], strict=True))
        rows.append(
            [state]
            + [
                f"{_percent(by_t[t])} / {v}" if t in by_t else f"- / {v}"
                for t, v in zip(durations, printed.get(state, ["-"] * len(durations)), strict=True)
            ]
        )
    return out + _table(["state"] + [f"{t:,.0f} h" for t in durations], rows)


def _expected_values(tables: SummaryTables, baseline: str) -> list[str]:
    """The baseline's expected values per duration, with the probability of the states it
    flew outside the ranges and the part of E_A that rests on them."""
    expected, nominal = tables.expected, tables.nominal_probabilities
    base = expected[(expected["geometry"] == baseline) & (expected["perturbed"] == "none")]
    cases = tables.performance[tables.performance["geometry"] == baseline].set_index("state")
    outside = [s for s in cases.index if not cases.loc[s, "valid"]]
    out = [
        f"## Expected values of the {baseline} geometry",
        "",
        f"States flown outside the model's ranges: {', '.join(outside) or 'none'}; the last two "
        "columns give their probability and the part of E_A that rests on their verdicts.",
        "",
    ]
    rows = []
    for r in base.itertuples():
        p = nominal[nominal["duration_h"] == r.duration_h].set_index("state")["p"]
        p_outside = float(p.reindex(outside).sum())
        ea_outside = float(p.reindex([s for s in outside if cases.loc[s, "safe"]]).sum())
        rows.append(
            [
                f"{r.duration_h:,.0f}",
                f"{r.eg_ps_fpm:.1f}",
                f"{r.eg_phi_dev_deg:.3f}",
                f"{r.ea:.6f}",
                f"{p_outside:.4g}",
                f"{ea_outside:.4g}",
            ]
        )
    return out + _table(
        [
            "duration, h",
            "E_G(Ps), ft/min",
            "E_G(phi_dev), deg",
            "E_A",
            "p of states outside",
            "E_A from them",
        ],
        rows,
    )


def _sensitivities(sensitivities, top: int) -> list[str]:
    """The ``top`` largest normalized sensitivities per metric and duration."""
    out = [f"## Largest normalized sensitivities (top {top} per metric and duration)", ""]
    rows = []
    for (metric, duration), group in sensitivities.groupby(["metric", "duration_h"], sort=False):
        ranked = group.reindex(
            group["sensitivity_normalized"].abs().sort_values(ascending=False).index
        )
        rows.append(
            [
                metric,
                f"{duration:,.0f}",
                "; ".join(
                    f"{r.variable} {r.sensitivity_normalized:+.3g}"
                    for r in ranked.head(top).itertuples()
                ),
            ]
        )
    return out + _table(["metric", "duration, h", "variable and (dE/dx) x0/E0"], rows)


def _margins(performance, limit_db: float) -> list[str]:
    """Per state, the refined bank loops' gain margins and the verdicts flown with less than
    ``limit_db`` of it."""
    out = [
        "## Gain margin of the refined bank loops (docs/method.md#gain-margin)",
        "",
        "Where refinement changed a case's bank loop, its PID gains were flown again times a "
        f"factor up and down: the margin is the largest factor, at most {limit_db:g} dB (the "
        "margin MIL-F-9490D asks of a flight control loop), that does not depart. A verdict "
        "flown with less keeps its place in the totals above and is counted here; Ziegler-"
        "Nichols loops and loops whose final flight departs are not measured.",
        "",
    ]
    rows = []
    for state, cases in performance.groupby("state", sort=False):
        up, down = cases["bank_gain_margin_up_db"], cases["bank_gain_margin_down_db"]
        measured = up.notna()
        if not measured.any():
            continue
        short = measured & ((up < limit_db) | (down < limit_db))
        rows.append(
            [
                state,
                int(measured.sum()),
                _span(up[measured], ".1f"),
                _span(down[measured], ".1f"),
                int(short.sum()),
                int((short & cases["safe"]).sum()),
            ]
        )
    if not rows:
        return out + ["No case's bank loop was refined.", ""]
    return out + _table(
        [
            "state",
            "refined bank loops",
            "margin up, dB",
            "margin down, dB",
            f"below {limit_db:g} dB",
            "of those safe",
        ],
        rows,
    )


def _reachability(reachability) -> list[str]:
    out = ["## Reachability of the linearized aircraft (docs/method.md#reachability)", ""]
    out += [
        "Each case's distance to the nearest unreachable pair is judged against its linear "
        "model's own error: reachable when it exceeds the numerical error of the central "
        "differences (step study); robust when the verdict does not change if the tolerance is "
        "anywhere between that and the linearization error (JSBSim against A, B over a "
        "significant change of state).",
        "",
    ]
    rows = []
    for state, cases in reachability.groupby("state", sort=False):
        judged = cases[cases["note"] == ""]
        fragile = judged[~judged["robust"]]
        rows.append(
            [
                state,
                cases["inputs"].iloc[0],
                f"{int(cases['reachable'].sum())} of {len(cases)}",
                f"{len(judged) - len(fragile)} of {len(cases)}",
                f"{judged['distance'].min():.3g}" if len(judged) else "-",
                f"{judged['margin_numerical'].min():.3g}" if len(judged) else "-",
                ", ".join(
                    f"{v} {int((judged['verdict'] == v).sum())}"
                    for v in dict.fromkeys(judged["verdict"])
                )
                or "-",
                _some(fragile["geometry"], judged["geometry"]),
            ]
        )
    return out + _table(
        [
            "state",
            "inputs",
            "reachable",
            "robust verdicts",
            "smallest distance",
            "smallest distance / numerical error",
            "verdicts",
            "not robust (the tolerance decides)",
        ],
        rows,
    )


def _checks(checks) -> list[str]:
    out = [
        "## Checks against public King Air 200 figures (docs/calibration.md)",
        "",
        "The baseline flight model; nothing is tuned to these figures.",
        "",
    ]
    return out + _table(
        ["check", "model", "published", "residual", "target", "condition"],
        [
            [
                r.check,
                f"{r.model:.1f} {r.unit}",
                f"{r.published:g} {r.unit}",
                f"{r.residual_percent:+.1f} %",
                f"{r.target_percent:g} % ({'met' if r.within_target else 'missed'})",
                r.condition,
            ]
            for r in checks.itertuples()
        ],
    )


def _flying_qualities(flying_qualities, baseline: str) -> list[str]:
    out = [
        "## Flying qualities at wings-level trim (MIL-F-8785C, Class II, Category B)",
        "",
        "Bare airframe, no yaw damper; levels 1-3, 4 worse than Level 3, 0 mode not found. "
        "The baseline, and the range over every geometry.",
        "",
    ]
    fq = flying_qualities
    base = fq[fq["geometry"] == baseline].iloc[0]
    rows = []
    for label, column, level in (
        ("Dutch roll zeta", "dr_zeta", "dr_zeta_level"),
        ("Dutch roll omega_n, rad/s", "dr_wn_rad_s", "dr_wn_level"),
        ("Dutch roll zeta omega_n, rad/s", "dr_zeta_wn_rad_s", "dr_zeta_wn_level"),
        ("Dutch roll abs(phi/beta)", "dr_phi_beta", None),
        ("roll time constant, s", "roll_tau_s", "roll_level"),
        ("spiral time to double, s", "spiral_time_to_double_s", "spiral_level"),
        ("spiral time to half, s", "spiral_time_to_half_s", "spiral_level"),
        ("short period zeta", "sp_zeta", "sp_zeta_level"),
        ("short period CAP, (rad/s)^2 per g/rad", "sp_cap", "sp_cap_level"),
        ("phugoid zeta", "phugoid_zeta", "phugoid_level"),
        ("abs(Cn_beta / Cl_beta)", "cnb_over_clb", None),
        ("stall speed VS, KCAS", "vs_kcas", None),
        ("VMCA, critical engine, KCAS", "vmca_kcas", None),
        ("VMCA, left engine failed, KCAS", "vmca_left_kcas", None),
        ("VMCA, right engine failed, KCAS", "vmca_right_kcas", None),
    ):
        values = fq[column]
        low = fq.loc[values.idxmin(), "geometry"] if values.notna().any() else "-"
        high = fq.loc[values.idxmax(), "geometry"] if values.notna().any() else "-"
        rows.append(
            [
                label,
                "-" if base[column] != base[column] else f"{base[column]:.4g}",  # NaN: none
                "-" if level is None else int(base[level]),
                f"{values.min():.4g} ({low}) to {values.max():.4g} ({high})",
                "-"
                if level is None
                else ", ".join(
                    f"L{lv}: {int((fq[level] == lv).sum())}" for lv in sorted(set(fq[level]))
                ),
            ]
        )
    return out + _table(
        ["quantity", baseline, "level", "range over the geometries", "levels"], rows
    )


def _some(names, among) -> str:
    """``names`` (a subset of ``among``) as a short list: "-", "all", "all but ...", or them."""
    names, among = list(names), list(among)
    if not names:
        return "-"
    if len(names) == len(among):
        return "all"
    if len(names) > len(among) / 2:
        return "all but " + ", ".join(g for g in among if g not in names)
    return ", ".join(names)
