"""The report on synthetic tables: every figure function writes its files, the same figure
gives the same bytes, names never overprint, the pages are HTML tables, the summary says why
and names what it should, and each geometry's change from the baseline is the hand-computed
difference."""

import math
import re

import numpy as np
import pandas as pd
import pytest
from conftest import CONFIG_DIR

from msda.report.changes import derivative_changes
from msda.report.figures import (
    bank_versus_ps_figure,
    sensitivity_figure,
    state_probability_figure,
)
from msda.report.histories import case_history_figure, unwrapped_bank_deg, worst_cases_figure
from msda.report.pages import markdown_page, table_page
from msda.report.plotting import place_labels, plt, save
from msda.report.summary import SummaryTables, summary_markdown

STATES = ("N", "S5")
GEOMETRIES = ("baseline", "a_low", "a_high", "b_low", "b_high")
SAFETY = {"min_ps_fpm": 200.0, "max_phi_dev_deg": 5.0}


def _performance():
    """N: every case safe and inside the ranges; S5: one safe case (b_high), the others
    short of Ps, a_low also past phi_dev; every S5 flight outside a range but b_high."""
    rows = []
    for k, g in enumerate(GEOMETRIES):
        rows.append(_case(g, "N", 2500.0 + 10 * k, 0.01, True, ""))
        ps = 250.0 if g == "b_high" else -200.0 - 50 * k
        dev = 7.5 if g == "a_low" else 0.05
        inside = g == "b_high"
        case = _case(g, "S5", ps, dev, inside, "" if inside else "tables: beta 23.9 > 15.0")
        # S5's bank loops refined: b_high's (safe) 0.4 dB up, a_low's 3.2 dB down, others 6
        case["bank_gain_margin_up_db"] = 0.4 if g == "b_high" else 6.0
        case["bank_gain_margin_down_db"] = 3.2 if g == "a_low" else 6.0
        rows.append(case)
    return pd.DataFrame(rows)


def _case(geometry, state, ps, dev, valid, outside):
    safe = ps >= 200.0 and dev <= 5.0
    reasons = [f"Ps {ps:.0f} < 200 ft/min"] if ps < 200.0 else []
    reasons += [f"phi_dev {dev:.1f} > 5 deg"] if dev > 5.0 else []
    return {
        "geometry": geometry,
        "state": state,
        "ps_fpm": ps,
        "phi_dev_deg": dev,
        "bank_mean_deg": 30.0 - dev,
        "safe": safe,
        "reason": "; ".join(reasons),
        "departed": False,
        "departure_reason": "",
        "flown_s": 60.0,
        "valid": valid,
        "valid_window": valid,
        "outside": outside,
        "alpha_abs_max_deg": 5.0,
        "beta_abs_max_deg": 10.0 if valid else 23.9,
        "beta_abs_max_window_deg": 8.0 if valid else 20.0,
        "samples": 601,
        "samples_inside": 601 if valid else 301,
        "bank_gain_margin_up_db": float("nan"),
        "bank_gain_margin_down_db": float("nan"),
    }


def _history(bank_jump=False):
    t = np.linspace(0.0, 60.0, 601)
    phi = 30.0 + 2.0 * np.sin(t)
    if bank_jump:  # a roll through -180 deg, recorded wrapped
        phi = ((-40.0 * t + 180.0) % 360.0) - 180.0
    return {
        "t_s": t,
        "h_ft": 5000.0 + 10.0 * t,
        "vt_kts": np.full_like(t, 150.0),
        "vc_kts": np.full_like(t, 140.0),
        "phi_deg": phi,
        "alpha_deg": 5.0 + np.sin(t),
        "beta_deg": 16.0 * np.sin(0.2 * t),
        "aileron_deg": np.sin(t),
        "rudder_deg": np.cos(t),
        "elevator_deg": -2.0 + 0.1 * t,
        "throttle_left": np.where(t < 10.0, 1.0, 0.0),
        "throttle_right": np.ones_like(t),
    }


def _written(fig, tmp_path, name):
    png, pdf = tmp_path / f"{name}.png", tmp_path / f"{name}.pdf"
    save(fig, png, pdf)
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 10_000
    assert pdf.read_bytes()[:5] == b"%PDF-" and pdf.stat().st_size > 5_000
    return png, pdf


def test_the_same_figure_gives_the_same_bytes_without_a_version_or_date(tmp_path):
    first = _written(bank_versus_ps_figure(_performance(), "baseline", 200, 5, 30), tmp_path, "a")
    again = _written(bank_versus_ps_figure(_performance(), "baseline", 200, 5, 30), tmp_path, "b")
    for one, other in zip(first, again, strict=True):
        assert one.read_bytes() == other.read_bytes(), one.name
    assert b"matplotlib" not in first[0].read_bytes()  # no Software stamp in the PNG
    pdf = first[1].read_bytes()
    assert b"/CreationDate" not in pdf and b"/Producer" not in pdf


@pytest.mark.parametrize("shared_axes", [True, False])
def test_bank_versus_ps_names_the_fewer_and_marks_the_cases_outside(tmp_path, shared_axes):
    fig = bank_versus_ps_figure(
        _performance(), "baseline", 200.0, 5.0, 30.0, shared_axes=shared_axes
    )
    texts = {a.get_title(): [t.get_text() for t in a.texts] for a in fig.axes if a.get_title()}
    # S5 has one safe case among five: the safe one is named, not the four unsafe
    s5 = texts["S5: 1 of 5 safe, 4 outside range; 1 of 1 safe named"]
    assert "b_high" in s5 and not {"a_low", "a_high", "b_low"} & set(s5)
    assert texts["N: 5 of 5 safe, 0 outside range"] == []
    axes = [a for a in fig.axes if a.get_title()]
    limits = {a.get_xlim() for a in axes}
    assert (len(limits) == 1) == shared_axes  # one shared Ps scale, or one per state
    _written(fig, tmp_path, "bank")


def test_names_that_would_overprint_are_left_out():
    fig, ax = plt.subplots(figsize=(3, 2))
    ax.set_xlim(0, 10)
    ax.set_ylim(0, 10)
    x = np.r_[np.full(12, 5.0), 1.0]
    y = np.r_[np.linspace(4.9, 5.1, 12), 9.0]
    names = [f"geometry_{k}" for k in range(13)]
    unnamed = np.array([[2.0, 9.5]])  # right above the lone point: its name must go elsewhere
    left_out = place_labels(ax, x, y, names, others=unnamed)
    placed = [t for t in ax.texts]
    renderer = fig.canvas.get_renderer()
    boxes = [t.get_window_extent(renderer) for t in placed]
    assert 1 <= len(placed) < 13 and len(placed) + len(left_out) == 13
    for i, a in enumerate(boxes):
        for b in boxes[i + 1 :]:
            assert not a.overlaps(b)
    assert "geometry_12" not in left_out  # the lone point always has room
    lone = placed[[t.get_text() for t in placed].index("geometry_12")]
    box = lone.get_window_extent(renderer)
    point = ax.transData.transform(unnamed[0])
    assert not (box.x0 <= point[0] <= box.x1 and box.y0 <= point[1] <= box.y1)
    plt.close(fig)


def _sensitivities():
    rows = []
    values = {"wing_span": (0.0, 0.3), "vtail_area": (1e-8, -0.05), "rudder_rate": (math.nan, 0.01)}
    for variable, by_duration in values.items():
        for duration, v in zip((8.0, 20000.0), by_duration, strict=True):
            kind = "failure_rate" if variable.endswith("_rate") else "design"
            rows.append(
                {
                    "variable": variable,
                    "kind": kind,
                    "metric": "ea",
                    "duration_h": duration,
                    "sensitivity_normalized": v,
                }
            )
    return pd.DataFrame(rows[:-1])  # rudder_rate has no 20,000 h row: not computed


def test_sensitivity_panels_scale_apart_and_tell_zero_from_not_computed(tmp_path):
    fig = sensitivity_figure(_sensitivities(), "ea", [8.0, 20000.0], "E_A")
    eight, long = fig.axes[:2]
    assert eight.get_xlim()[1] < 1e-6 < long.get_xlim()[1]  # the 1e-8 bar fills its panel
    by_panel = [{t.get_text() for t in ax.texts} for ax in (eight, long)]
    assert {"0", "+1e-08", "n/a: E0 = 0"} <= by_panel[0]
    assert {"+0.3", "-0.05", "not computed"} <= by_panel[1]
    _written(fig, tmp_path, "sensitivity")


def test_state_probabilities_say_what_failed_and_which_curves_coincide(tmp_path):
    t = np.logspace(0, 4, 20)
    p = {"N": np.exp(-1e-5 * t), "S2": 1e-6 * t, "S3": 1e-6 * t}
    sets = {"N": [[]], "S2": [["rudder"]], "S3": [["aileron"]]}
    fig = state_probability_figure(t, p, sets, [8.0])
    labels = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert labels == [
        "N: nothing failed",
        "S2: rudder failed",
        "S3: aileron failed (equal to S2)",
    ]
    lines = fig.axes[0].get_lines()
    assert lines[1].get_linestyle() == "-" and lines[2].get_linestyle() != "-"
    _written(fig, tmp_path, "probabilities")


def test_bank_through_180_deg_is_drawn_unwrapped():
    phi = _history(bank_jump=True)["phi_deg"]
    assert np.abs(np.diff(phi)).max() > 300.0  # recorded wrapped
    unwrapped = unwrapped_bank_deg(phi)
    assert np.abs(np.diff(unwrapped)).max() < 5.0
    assert unwrapped[-1] == pytest.approx(phi[0] - 40.0 * 60.0)  # the roll rate times 60 s


def test_time_history_figures_write_their_files(tmp_path):
    histories = {"S1 baseline": _history(), "S7 baseline (departed)": _history(bank_jump=True)}
    fig = worst_cases_figure(histories, 30.0, (40.0, 60.0))
    assert len(fig.axes) == 6  # bank, Ps, three deflections, differential throttle
    _written(fig, tmp_path, "worst")
    summary = {"ps_fpm": -206.0, "phi_dev_deg": 0.04, "safe": False, "reason": "Ps -206 < 200"}
    summary |= {"outside": "tables: beta 16.0 > 15.0", "window_start_s": 40.0, "window_end_s": 60.0}
    ranges = {
        "tables": {"alpha_deg": [-6.0, 14.0], "beta_deg": [-15.0, 15.0]},
        "crossflow": {"beta_deg": [-60.0, 60.0]},  # far from the 16 deg flown: named, not drawn
    }
    fig = case_history_figure(_history(), summary, "baseline in S5", 30.0, SAFETY, ranges)
    assert "Ps -206 < 200" in fig._suptitle.get_text()
    assert {"tables 14.0", "tables -15.0"} <= {t.get_text() for t in fig.axes[3].texts}
    assert "beta crossflow 60.0" in fig.axes[3].get_title()
    assert fig.axes[3].get_ylim()[1] < 40.0
    _written(fig, tmp_path, "case")


def test_the_geometry_drawing_writes_its_files(tmp_path, base_config):
    from msda.aircraft.geometry import build
    from msda.config import load
    from msda.report.drawings import geometry_figure

    _, study = load(CONFIG_DIR / "config.yaml")
    ids = ("baseline", "wing_span_low", "wing_span_high", "vtail_height_low", "vtail_height_high")
    geometries = {g: build(base_config["aircraft"], study.design_point(g)) for g in ids}
    variables = {v: base_config["design_variables"][v] for v in ("wing_span", "vtail_height")}
    fig = geometry_figure(geometries, "baseline", variables)
    assert len(fig.axes) == 6  # two rows of top, front, side
    # the wing-span row's top view reaches the high level's semispan, and no farther
    top = fig.axes[0]
    reach = max(np.abs(line.get_xdata()).max() for line in top.get_lines())
    assert reach == pytest.approx(59.95 / 2.0)
    _written(fig, tmp_path, "geometries")


def test_derivative_changes_are_the_differences_from_the_baseline():
    table = pd.DataFrame(
        {
            "geometry": ["baseline", "x_low", "x_high"],
            "Cnb": [0.05, 0.04, 0.06],
            "CYr": [0.0, 0.1, 0.0],
        }
    )
    changes = derivative_changes(table, "baseline")
    assert list(changes["geometry"]) == ["x_low", "x_low", "x_high", "x_high"]
    low = changes[(changes["geometry"] == "x_low") & (changes["quantity"] == "Cnb")].iloc[0]
    assert low["change"] == pytest.approx(-0.01) and low["change_percent"] == pytest.approx(-20.0)
    zero = changes[(changes["geometry"] == "x_low") & (changes["quantity"] == "CYr")].iloc[0]
    assert zero["change"] == pytest.approx(0.1) and math.isnan(zero["change_percent"])


def test_a_table_page_is_an_html_table_a_browser_shows():
    html = table_page("performance", _performance(), "From results/performance.parquet.")
    assert html.startswith("<!DOCTYPE html>") and "<script" not in html
    assert html.count("<tr>") == len(_performance())  # one body row per case
    assert "<th>reason</th>" in html and "Ps -300 &lt; 200 ft/min" in html
    wide = table_page(
        "derivatives",
        pd.DataFrame({"geometry": ["baseline", "x_low"], "Cnb": [0.0532, 0.0451]}),
        "From derivatives.",
    )
    assert "<th>baseline</th>" in wide and "<td>0.0451</td>" in wide  # a column per geometry
    header = re.findall(r"<th>(.*?)</th>", wide)
    assert header == ["quantity", "baseline", "x_low"]  # and no stray header cell


def test_markdown_page_renders_headings_paragraphs_and_pipe_tables():
    text = "# t\n\n## Safe cases\n\nA `valid` case.\n\n| a | b |\n|---|---|\n| 1 | x < y |\n"
    html = markdown_page(text)
    assert "<h1>t</h1>" in html and "<h2>Safe cases</h2>" in html
    assert "<p>A <code>valid</code> case.</p>" in html
    assert "<th>a</th><th>b</th>" in html and "<td>x &lt; y</td>" in html


def _probabilities():
    rows = [(s, 20000.0, "none", 1.0, p) for s, p in (("N", 0.9), ("S5", 0.1))]
    return pd.DataFrame(rows, columns=["state", "duration_h", "perturbed", "rate_factor", "p"])


def test_the_summary_says_why_names_the_few_and_flags_what_lies_outside():
    performance = _performance()
    expected = pd.DataFrame(
        [
            {
                "geometry": "baseline",
                "perturbed": "none",
                "duration_h": 20000.0,
                "eg_ps_fpm": 1.0,
                "eg_phi_dev_deg": 0.0,
                "ea": 0.9,
            }
        ]
    )
    sensitivities = pd.DataFrame(
        [{"metric": "ea", "duration_h": 20000.0, "variable": "a", "sensitivity_normalized": 0.1}]
    )
    reachability = pd.DataFrame(
        [
            {
                "geometry": g,
                "state": st,
                "inputs": "elevator",
                "reachable": True,
                "note": "",
                "robust": True,
                "distance": 1e-3,
                "margin_numerical": 10.0,
                "verdict": "reachable",
            }
            for g in GEOMETRIES
            for st in STATES
        ]
    )
    quantities = [
        "dr_zeta", "dr_wn_rad_s", "dr_zeta_wn_rad_s", "dr_phi_beta", "roll_tau_s",
        "spiral_time_to_double_s", "spiral_time_to_half_s", "sp_zeta", "sp_cap", "phugoid_zeta",
        "cnb_over_clb", "vs_kcas", "vmca_kcas", "vmca_left_kcas", "vmca_right_kcas",
    ]  # fmt: skip
    levels = [
        "dr_zeta_level", "dr_wn_level", "dr_zeta_wn_level", "roll_level", "spiral_level",
        "sp_zeta_level", "sp_cap_level", "phugoid_level",
    ]  # fmt: skip
    flying_qualities = pd.DataFrame(
        [{"geometry": g, **dict.fromkeys(quantities, 1.0), **dict.fromkeys(levels, 1)}
         for g in GEOMETRIES]
    )  # fmt: skip
    checks = pd.DataFrame(
        [
            {
                "check": "stall speed",
                "model": 100.0,
                "unit": "KCAS",
                "published": 102.0,
                "residual_percent": -2.0,
                "target_percent": 5.0,
                "within_target": True,
                "condition": "sea level",
            }
        ]
    )
    published = {"state_probabilities_percent": {"durations_h": [20000.0], "N": ["90"]}}
    tables = SummaryTables(
        performance,
        _probabilities(),
        expected,
        sensitivities,
        reachability,
        flying_qualities,
        checks,
    )
    text = summary_markdown(
        tables,
        published,
        "baseline",
        SAFETY,
        6.0,
    )
    safe_section = text.split("## Why")[0]
    table = dict(re.findall(r"^\| (N|S5) \| 5 \| .* \| ([^|]*) \|$", safe_section, re.MULTILINE))
    assert table == {"N": "-", "S5": "safe: b_high"}  # the one safe case named, not four unsafe
    assert "| S5 | Ps < 200 ft/min | 4 | -350 to -200 ft/min |" in text
    assert "| S5 | phi_dev > 5 deg | 1 | 7.5 deg |" in text
    # validity: S5 has 1 of 5 inside, (601 + 4 x 301) of 5 x 601 samples inside
    share = 100.0 * (601 + 4 * 301) / (5 * 601)
    assert f"| S5 | 1 of 5 | 1 of 5 | {share:.1f} |" in text
    assert "| all but b_high | tables 4 |" in text
    # gain margins: N's loops not refined (no row); S5's five, two short of 6 dB, one safe
    assert "| S5 | 5 | 0.4 to 6.0 | 3.2 to 6.0 | 2 | 1 |" in text
    assert "| N | 5 | " not in text.split("## Gain margin")[1].split("##")[0]
    # the baseline's S5 verdict lies outside: its probability is flagged, none of it in E_A
    assert "States flown outside the model's ranges: S5" in text
    assert "| 20,000 | 1.0 | 0.000 | 0.900000 | 0.1 | 0 |" in text
