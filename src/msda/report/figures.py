"""The study's figures: the baseline's drag polar, mean bank against Ps per state (the
paper's Fig. 10), the normalized sensitivities (Figs. 11-13), the state probabilities and the
Dutch roll against MIL-F-8785C's levels.
Time histories are in `msda.report.histories`, the drawings of the geometries in
`msda.report.drawings`."""

from __future__ import annotations

import numpy as np

from msda.qualities import milf8785c as mil
from msda.report.plotting import place_labels, plt, thousands


def drag_polar_figure(polar, derivatives, published_cd0: float):
    """Lift and drag versus alpha, and the drag polar, of one geometry.

    Parameters
    ----------
    polar : pandas.DataFrame
        Columns ``alpha_deg, CL, CD``.
    derivatives : pandas.Series
        The geometry's derivative row (``CD0``, ``CLmax``, ``alpha_stall_deg``,
        ``e_oswald``, ``mach``, ``geometry``).
    published_cd0 : float
        The published clean CD0, drawn for comparison.
    """
    fig, (ax_a, ax_p) = plt.subplots(1, 2, figsize=(11, 4.5), constrained_layout=True)
    ax_a.plot(polar["alpha_deg"], polar["CL"], color="C0", label="CL")
    ax_a.set_xlabel("angle of attack, deg")
    ax_a.set_ylabel("CL", color="C0")
    ax_a.axvline(derivatives["alpha_stall_deg"], color="0.6", ls=":", lw=1)
    ax_a.annotate(
        f"CLmax {derivatives['CLmax']:.2f}",
        (derivatives["alpha_stall_deg"], derivatives["CLmax"]),
        textcoords="offset points",
        xytext=(6, -14),
    )
    ax_d = ax_a.twinx()
    ax_d.plot(polar["alpha_deg"], polar["CD"], color="C3", label="CD")
    ax_d.set_ylabel("CD", color="C3")
    ax_a.grid(alpha=0.3)
    ax_a.set_title(f"{derivatives['geometry']}: lift and drag, M {derivatives['mach']:.2f}")

    stall = derivatives["alpha_stall_deg"]
    attached = polar[polar["alpha_deg"].abs() <= stall + 2]
    ax_p.plot(attached["CD"], attached["CL"], color="C0", label="msda (buildup + lattice)")
    ax_p.axvline(
        derivatives["CD0"],
        color="C0",
        ls="--",
        lw=1,
        label=f"msda CD0 {derivatives['CD0']:.4f} (this condition)",
    )
    ax_p.axvline(
        derivatives["CD0_cruise"],
        color="C2",
        ls=":",
        lw=1.5,
        label=f"msda CD0 {derivatives['CD0_cruise']:.4f} (cruise)",
    )
    ax_p.axvline(
        published_cd0, color="k", ls="--", lw=1, label=f"published CD0 {published_cd0:.4f} (cruise)"
    )
    ax_p.set_xlabel("CD")
    ax_p.set_ylabel("CL")
    ax_p.set_title(f"drag polar, Oswald e {derivatives['e_oswald']:.2f}")
    ax_p.grid(alpha=0.3)
    ax_p.legend(loc="lower right", fontsize=8)
    return fig


def _limits(values, also=(), margin: float = 0.06) -> tuple[float, float]:
    """``(low, high)`` spanning ``values`` and ``also``, widened by ``margin`` of the span."""
    both = np.concatenate([np.asarray(values, float), np.asarray(also, float)])
    low, high = float(both.min()), float(both.max())
    pad = margin * (high - low or 1.0)
    return low - pad, high + pad


def bank_versus_ps_figure(
    performance,
    baseline: str,
    min_ps_fpm: float,
    max_phi_dev_deg: float,
    bank_set_deg: float,
    shared_axes: bool = True,
):
    """Mean bank angle against Ps, one panel per state, every geometry a point (the paper's
    Fig. 10): with ``shared_axes`` every panel on the same axes, so the states compare;
    without, each panel on its own, to read a state's spread.

    The safe box is shaded, the baseline circled, a case flown outside the model's ranges of
    validity (``valid`` false) boxed. The fewer of a state's safe and unsafe cases are named
    (the unsafe ones where none is safe) where a name fits without overprinting
    (`msda.report.plotting.place_labels`); the panel says how many it could not name
    (``results/summary.md`` lists them all).
    """
    states = list(dict.fromkeys(performance["state"]))
    cols = 4
    rows = -(-len(states) // cols)
    fig, axes = plt.subplots(
        rows,
        cols,
        figsize=(4.1 * cols, 3.5 * rows + 0.9),
        sharex=shared_axes,
        sharey=shared_axes,
        squeeze=False,
    )
    fig.subplots_adjust(
        left=0.06,
        right=0.99,
        bottom=0.1,
        top=0.86,
        wspace=0.06 if shared_axes else 0.22,
        hspace=0.28 if shared_axes else 0.42,
    )
    band = (bank_set_deg - max_phi_dev_deg, bank_set_deg + max_phi_dev_deg)
    for ax, state in zip(axes.flat, states, strict=False):
        cases = performance[performance["state"] == state]
        shown = performance if shared_axes else cases
        _bank_ps_panel(ax, cases, shown, band, min_ps_fpm, baseline, state)
    for ax in list(axes.flat)[len(states) :]:
        ax.axis("off")
    for ax in axes[-1] if shared_axes else axes.flat:
        ax.set_xlabel("Ps over the window, ft/min")
    for ax in axes[:, 0] if shared_axes else axes.flat:
        ax.set_ylabel("mean bank, deg")
    # names last: they need the final layout and limits
    for ax, state in zip(axes.flat, states, strict=False):
        _name_cases(ax, performance[performance["state"] == state])
    handles, labels = axes.flat[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=8, frameon=False)
    scales = "every panel on the same axes" if shared_axes else "each state on its own axes"
    fig.suptitle(
        f"Mean bank versus Ps, {scales}; safe: Ps >= {min_ps_fpm:g} ft/min (dashed) and bank "
        f"within {max_phi_dev_deg:g} deg of {bank_set_deg:g} deg (shaded)",
        fontsize=11,
    )
    return fig


def _bank_ps_panel(ax, cases, shown, band, min_ps_fpm: float, baseline: str, title: str):
    """One state's panel of `bank_versus_ps_figure`: its cases on limits that span
    ``shown`` and the safe box (``band`` of bank, ``min_ps_fpm``), titled ``title``."""
    ax.set_xlim(*_limits(shown["ps_fpm"], [min_ps_fpm]))
    ax.set_ylim(*_limits(shown["bank_mean_deg"], band))
    safe = cases[cases["safe"]]
    unsafe = cases[~cases["safe"]]
    outside = cases[~cases["valid"]]
    ax.axhspan(*band, color="C2", alpha=0.1, lw=0)
    ax.axvline(min_ps_fpm, color="C2", lw=1, ls="--")
    ax.scatter(safe["ps_fpm"], safe["bank_mean_deg"], s=16, color="C0", label="safe")
    ax.scatter(
        unsafe["ps_fpm"], unsafe["bank_mean_deg"], s=22, color="C3", marker="x", label="unsafe"
    )
    ax.scatter(
        outside["ps_fpm"],
        outside["bank_mean_deg"],
        s=70,
        marker="s",
        facecolors="none",
        edgecolors="0.45",
        lw=0.8,
        label="flown outside the model's range",
    )
    base = cases[cases["geometry"] == baseline]
    ax.scatter(
        base["ps_fpm"],
        base["bank_mean_deg"],
        s=110,
        facecolors="none",
        edgecolors="k",
        label=baseline,
    )
    ax.set_title(
        f"{title}: {len(safe)} of {len(cases)} safe, {len(outside)} outside range", fontsize=9
    )
    ax.grid(alpha=0.3)
    thousands(ax)


def _name_cases(ax, cases) -> None:
    """Name the fewer of a panel's safe and unsafe cases (the unsafe ones where none is
    safe) where a name fits, and say in its title how many."""
    safe = cases[cases["safe"]]
    unsafe = cases[~cases["safe"]]
    # the fewer of the two, unless there are no safe ones to name
    few_safe = 0 < len(safe) < len(unsafe)
    named, kind, color = (safe, "safe", "C0") if few_safe else (unsafe, "unsafe", "C3")
    rest = cases.drop(named.index)[["ps_fpm", "bank_mean_deg"]].to_numpy()
    left_out = place_labels(
        ax,
        named["ps_fpm"],
        named["bank_mean_deg"],
        list(named["geometry"]),
        others=rest,
        color=color,
    )
    if len(named):
        shown = len(named) - len(left_out)
        ax.set_title(f"{ax.get_title()}; {shown} of {len(named)} {kind} named", fontsize=8.5)


def _value_text(value: float) -> str:
    """A bar's printed value: 0 for an exact zero, n/a where it could not be computed."""
    if np.isnan(value):
        return "n/a: E0 = 0"
    if value == 0.0:
        return "0"
    return f"{value:+.3g}"


def sensitivity_figure(sensitivities, metric: str, durations_h, title: str):
    """Normalized sensitivities of one expected value, one panel per mission duration, each
    on its own scale (an 8 h sensitivity of E_A is 1e-8 where the 20,000 h one is 0.05), every
    bar printed with its value: ``0`` for an exact zero, ``n/a`` where E0 = 0 leaves no
    relative change (`msda.reliability.sensitivity.normalized`), ``not computed`` where the
    table has no row. Variables are sorted by magnitude at the longest duration (the paper's
    Figs. 11-13)."""
    table = sensitivities[sensitivities["metric"] == metric]
    wide = table.pivot(index="variable", columns="duration_h", values="sensitivity_normalized")
    durations = list(durations_h)
    wide = wide.reindex(columns=durations)
    order = wide.abs().fillna(-1.0).sort_values(by=durations[::-1]).index
    wide = wide.loc[order]
    kinds = dict(zip(table["variable"], table["kind"], strict=False))
    fig, axes = plt.subplots(
        1,
        len(durations),
        figsize=(3.6 * len(durations) + 1.6, 0.34 * len(wide) + 1.5),
        sharey=True,
        squeeze=False,
        constrained_layout=True,
    )
    y = np.arange(len(wide))
    for k, (ax, duration) in enumerate(zip(axes[0], durations, strict=True)):
        values = wide[duration].to_numpy(float)
        finite = values[np.isfinite(values)]
        scale = float(np.abs(finite).max()) if finite.size and np.abs(finite).max() > 0 else 1.0
        ax.barh(y, np.nan_to_num(values), height=0.6, color=f"C{k}")
        computed = set(table.loc[table["duration_h"] == duration, "variable"])
        for yi, variable, v in zip(y, wide.index, values, strict=True):
            text = _value_text(v) if variable in computed else "not computed"
            x = v if np.isfinite(v) else 0.0
            ax.annotate(
                text,
                (x, yi),
                xytext=(3 if x >= 0 else -3, 0),
                textcoords="offset points",
                ha="left" if x >= 0 else "right",
                va="center",
                fontsize=7,
                color="k" if np.isfinite(v) and v != 0.0 else "0.45",
            )
        ax.set_xlim(-1.6 * scale, 1.6 * scale)
        ax.axvline(0.0, color="k", lw=0.8)
        ax.set_title(f"{duration:,.0f} h", fontsize=10)
        ax.set_xlabel("(dE/dx) x0/E0")
        ax.grid(axis="x", alpha=0.3)
        ax.ticklabel_format(axis="x", style="sci", scilimits=(-3, 3))
    axes[0, 0].set_yticks(y)
    axes[0, 0].set_yticklabels(
        [f"{v} (rate)" if kinds.get(v) == "failure_rate" else v for v in wide.index], fontsize=8
    )
    fig.suptitle(f"{title}: each duration on its own scale", fontsize=11)
    return fig


def _failed_label(state: str, failure_sets) -> str:
    """``"S4: aileron + engine failed"``; an aggregated state's sets joined by ``or``."""
    sets = [" + ".join(s) for s in failure_sets if s]
    return f"{state}: {' or '.join(sets)} failed" if sets else f"{state}: nothing failed"


def state_probability_figure(times_h, probabilities: dict, failure_sets: dict, marked_h):
    """Each state's probability against mission time (log axes), the study's durations
    marked, the legend naming what failed in each state. A curve equal to one drawn before
    it (S3 equals S2 when the rudder and aileron fail at the same rate) is dashed over it and
    says so, so neither hides the other."""
    fig, ax = plt.subplots(figsize=(8.5, 5.5), constrained_layout=True)
    drawn = {}
    for k, (state, p) in enumerate(probabilities.items()):
        p = np.asarray(p, float)
        same = [s for s, q in drawn.items() if np.allclose(p, q, rtol=1e-9, atol=0.0)]
        label = _failed_label(state, failure_sets[state])
        style = {"ls": "-", "lw": 1.8}
        if same:
            label += f" (equal to {same[0]})"
            style = {"ls": (0, (3, 3)), "lw": 2.4}
        ax.loglog(times_h, p, color=f"C{k % 10}", label=label, **style)
        drawn[state] = p
    for t in marked_h:
        ax.axvline(t, color="0.5", ls=":", lw=1)
        ax.annotate(f"{t:,.0f} h", (t, 1.0), fontsize=7, rotation=90, va="top", ha="right")
    ax.set_ylim(1e-12, 1.5)
    ax.set_xlabel("mission time, h")
    ax.set_ylabel("state probability")
    ax.set_title("Markov state probabilities (no repair)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8, loc="lower right")
    return fig


def dutch_roll_figure(flying_qualities, baseline: str, named: int = 3):
    """Dutch-roll damping ratio against natural frequency, every geometry a point, with
    MIL-F-8785C's Class II, Category B level boundaries (`msda.qualities.milf8785c`): the zeta and
    zeta omega_n minima of Levels 1 and 2 and the omega_n minimum. The ``named`` least and
    most damped geometries and the baseline are named."""

    fq = flying_qualities.dropna(subset=["dr_zeta", "dr_wn_rad_s"])
    fig, ax = plt.subplots(figsize=(7.5, 5.2), constrained_layout=True)
    wn_top = max(2.0, 1.15 * fq["dr_wn_rad_s"].max())
    zeta_top = max(0.12, 1.4 * fq["dr_zeta"].max())
    wn = np.linspace(1e-3, wn_top, 400)
    for level, color in ((1, "C2"), (2, "C1")):
        zeta_min = mil.DUTCH_ROLL_ZETA[level - 1]
        zeta_wn_min = mil.DUTCH_ROLL_ZETA_WN[level - 1]
        bound = np.maximum(zeta_min, zeta_wn_min / wn)
        ax.plot(wn, bound, color=color, lw=1.2, label=f"Level {level} minimum (zeta, zeta wn)")
        ax.fill_between(
            wn,
            bound,
            zeta_top,
            where=wn >= mil.DUTCH_ROLL_WN[level - 1],
            color=color,
            alpha=0.06,
        )
    ax.axvline(mil.DUTCH_ROLL_WN[0], color="0.4", ls="--", lw=1, label="omega_n minimum")
    ax.scatter(fq["dr_wn_rad_s"], fq["dr_zeta"], s=18, color="C0", label="geometries")
    base = fq[fq["geometry"] == baseline]
    ax.scatter(
        base["dr_wn_rad_s"],
        base["dr_zeta"],
        s=90,
        facecolors="none",
        edgecolors="k",
        label=baseline,
    )
    ranked = fq.sort_values("dr_zeta")
    for k, row in enumerate(
        _unique_rows(ranked.head(named), ranked.tail(named), base).itertuples()
    ):
        ax.annotate(
            row.geometry,
            (row.dr_wn_rad_s, row.dr_zeta),
            fontsize=7,
            textcoords="offset points",
            xytext=(-5, -10) if k % 2 else (5, 6),
            ha="right" if k % 2 else "left",
        )
    raised = fq[fq["dr_wn2_phi_beta"] > mil.DUTCH_ROLL_PHI_BETA_THRESHOLD]
    note = (
        f"zeta wn minima raised for {len(raised)} geometries (wn^2 |phi/beta| > 20)"
        if len(raised)
        else "wn^2 |phi/beta| < 20 for every geometry: no raise of the zeta wn minima"
    )
    ax.text(0.01, 0.01, note, transform=ax.transAxes, fontsize=7, color="0.3")
    ax.set_xlim(0.0, wn_top)
    ax.set_ylim(0.0, zeta_top)
    ax.set_xlabel("Dutch roll natural frequency omega_n, rad/s")
    ax.set_ylabel("Dutch roll damping ratio zeta")
    ax.set_title("Dutch roll at wings-level trim; MIL-F-8785C Class II, Category B", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, loc="upper right")
    return fig


def _unique_rows(*frames):
    """The rows of ``frames``, each once."""
    import pandas as pd

    return pd.concat(frames).drop_duplicates(subset="geometry")


def _model_panels(fig, grid, comparison, names, states, thresholds, baseline, cols):
    """Each model's block of bank-versus-Ps panels, one per state, all on the first panel's
    axes; return each panel with its cases."""
    from msda.report.variant_comparison import cases_of

    state_rows = -(-len(states) // cols)
    safeties = [thresholds[n]["safety"] for n in names]
    bands = [
        (
            thresholds[n]["bank_deg"] - s["max_phi_dev_deg"],
            thresholds[n]["bank_deg"] + s["max_phi_dev_deg"],
        )
        for n, s in zip(names, safeties, strict=True)
    ]
    all_cases = comparison[comparison["table"] == "case"]
    shown = all_cases.astype({"ps_fpm": float, "bank_mean_deg": float})  # every model's
    first = None
    panels = []
    for k, (name, safety, band) in enumerate(zip(names, safeties, bands, strict=True)):
        cases = cases_of(comparison, name).reset_index()
        cases = cases.astype({"safe": bool, "valid": bool})
        for j, state in enumerate(states):
            ax = fig.add_subplot(
                grid[k * state_rows + j // cols, j % cols], sharex=first, sharey=first
            )
            first = first or ax
            in_state = cases[cases["state"] == state]
            _bank_ps_panel(ax, in_state, shown, band, safety["min_ps_fpm"], baseline, state)
            if j == 0:  # the block's model, beside its first row
                box = ax.get_position()
                fig.text(0.008, box.y0 + box.height / 2, name, rotation=90, va="center",
                         ha="left", fontsize=12, weight="bold")  # fmt: skip
            if j % cols == 0:
                ax.set_ylabel("mean bank, deg")
            if j // cols == state_rows - 1:
                ax.set_xlabel("Ps over the window, ft/min")
            panels.append((ax, in_state))
    return panels


def _sensitivity_bars(ax, sensitivities, metric: str, duration_h: float, names, top: int):
    """The ``top`` largest normalized sensitivities of ``metric`` at ``duration_h`` in any
    model, each model's bar beside the others' with its rank in its own model."""
    rows_m = sensitivities[
        (sensitivities["metric"] == metric) & (sensitivities["duration_h"] == duration_h)
    ]
    wide = rows_m.pivot(index="variable", columns="model", values="sensitivity_normalized")
    ranks = rows_m.pivot(index="variable", columns="model", values="rank")
    wide = wide.reindex(columns=names)
    largest = wide.abs().max(axis=1).fillna(-1.0).sort_values(ascending=False, kind="mergesort")
    chosen = list(largest.index[:top])[::-1]
    y = np.arange(len(chosen))
    height = 0.8 / len(names)
    scale = float(np.nanmax(np.abs(wide.loc[chosen].to_numpy(float)))) if chosen else 1.0
    scale = scale if np.isfinite(scale) and scale > 0 else 1.0
    for k, name in enumerate(names):
        values = wide.loc[chosen, name].to_numpy(float)
        offset = (k - (len(names) - 1) / 2) * height
        ax.barh(y + offset, np.nan_to_num(values), height=height * 0.9, color=f"C{k}", label=name)
        for yi, variable, v in zip(y + offset, chosen, values, strict=True):
            rank = ranks.loc[variable, name]
            text = "n/a" if np.isnan(v) else f"#{rank:.0f} {_value_text(v)}"
            x = 0.0 if np.isnan(v) else v
            ax.annotate(
                text, (x, yi), xytext=(3 if x >= 0 else -3, 0), textcoords="offset points",
                ha="left" if x >= 0 else "right", va="center", fontsize=6,
            )  # fmt: skip
    ax.set_yticks(y)
    ax.set_yticklabels(chosen, fontsize=7)
    ax.set_xlim(-1.7 * scale, 1.7 * scale)
    ax.axvline(0.0, color="k", lw=0.8)
    ax.grid(axis="x", alpha=0.3)
    ax.ticklabel_format(axis="x", style="sci", scilimits=(-3, 3))
    ax.set_title(f"{metric} at {duration_h:,.0f} h: top {len(chosen)}", fontsize=9)
    ax.set_xlabel("(dE/dx) x0/E0, #rank in its model")


def comparison_figure(
    comparison,
    thresholds: dict,
    baseline: str,
    durations_h: dict,
    top: int,
):
    """The models side by side (docs/method.md#the-comparison): each model's mean bank
    against Ps per state (the paper's Fig. 10, `bank_versus_ps_figure`'s panels, every
    panel of every model on the same axes), a block of rows per model; below, per expected
    value at the longest duration drawn for it (``durations_h``, config
    ``report.sensitivity_durations_h``), the ``top`` largest normalized sensitivities in any
    model, each model's bar beside the others' with its rank.

    Parameters
    ----------
    comparison : pandas.DataFrame
        `msda.report.variant_comparison.comparison_table`.
    thresholds : dict
        Per model: its ``safety`` thresholds and ``bank_deg`` setpoint.
    """
    names = list(dict.fromkeys(comparison["model"]))
    all_cases = comparison[comparison["table"] == "case"]
    states = list(dict.fromkeys(all_cases["state"]))
    cols = 4
    state_rows = -(-len(states) // cols)
    metrics = list(durations_h)
    rows = state_rows * len(names) + 1
    fig = plt.figure(figsize=(4.1 * cols, 3.0 * state_rows * len(names) + 0.45 * top * 1.6 + 2))
    heights = [3.0] * (rows - 1) + [0.45 * top * 1.6]
    grid = fig.add_gridspec(rows, cols, height_ratios=heights, hspace=0.45, wspace=0.08)
    fig.subplots_adjust(left=0.07, right=0.99, bottom=0.04, top=0.95)
    panels = _model_panels(fig, grid, comparison, names, states, thresholds, baseline, cols)
    # named once every panel is drawn: the panels share their axes, whose limits (and so
    # the room for a label) are known only then
    for ax, in_state in panels:
        _name_cases(ax, in_state)
    handles, labels = panels[0][0].get_legend_handles_labels()
    sensitivities = comparison[comparison["table"] == "sensitivity"]
    for m, metric in enumerate(metrics[:cols]):
        ax = fig.add_subplot(grid[rows - 1, m])
        _sensitivity_bars(ax, sensitivities, metric, max(durations_h[metric]), names, top)
        if m == 0:
            bars = ax.get_legend_handles_labels()
    legend = fig.add_subplot(grid[rows - 1, cols - 1]) if len(metrics) < cols else None
    if legend is not None:
        legend.axis("off")
        legend.legend(handles + bars[0], labels + [f"sensitivity: {n}" for n in bars[1]],
                      loc="center", fontsize=8, frameon=False)  # fmt: skip
    fig.suptitle(
        f"Models side by side: {', '.join(names)}; mean bank versus Ps per state, every panel "
        "on the same axes, and the largest normalized sensitivities",
        fontsize=11,
    )
    return fig
