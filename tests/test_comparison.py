"""The comparison of model variants with the main model (msda.report.variant_comparison) and the
attribution of a disagreement to one Table 2 entry (msda.comparison.attribution):
docs/method.md#the-comparison. References: hand-ranked lists (competition ranking, ties and
zeros equal), hand-computed fractions, hand-ordered plans."""

import math

import numpy as np
import pandas as pd
import pytest

from msda.comparison import attribution as A
from msda.report import variant_comparison as C


@pytest.mark.parametrize(
    "values, ranks",
    [
        ([0.3, -0.5, 0.1], [2, 1, 3]),
        # equal magnitudes share the first rank of their group, the next one skips
        ([0.2, -0.2, 0.5, 0.1], [2, 2, 1, 4]),
        # exact zeros tie, after every non-zero value; NaN (E0 = 0) has no rank
        ([0.0, 0.4, 0.0, math.nan, -0.1], [3, 1, 3, math.nan, 2]),
        ([0.0, 0.0], [1, 1]),
        # magnitudes equal to the rounding of a sum of products tie; 1e-6 apart do not
        ([1.0, 1.0 + 1e-12, 1.0 - 1e-6], [1, 1, 3]),
        ([], []),
    ],
)
def test_magnitude_ranks(values, ranks):
    got = C.magnitude_ranks(values)
    assert len(got) == len(ranks)
    for g, r in zip(got, ranks, strict=True):
        assert (math.isnan(g) and math.isnan(r)) or g == r


def _performance(ps, phi, safe):
    rows = []
    for (g, s), p in ps.items():
        rows.append(
            {
                "geometry": g,
                "state": s,
                "safe": safe[(g, s)],
                "ps_fpm": p,
                "phi_dev_deg": phi[(g, s)],
                "bank_mean_deg": 30.0 - phi[(g, s)],
                "valid": True,
                "departed": False,
            }
        )
    return pd.DataFrame(rows)


def _sensitivities(values):
    return pd.DataFrame(
        [
            {
                "variable": v,
                "kind": "design",
                "metric": "ea",
                "duration_h": 8.0,
                "sensitivity_normalized": x,
            }
            for v, x in values.items()
        ]
    )


CASES = [("baseline", "N"), ("baseline", "S4"), ("wing_span_low", "N"), ("wing_span_low", "S4")]


@pytest.fixture
def table():
    main = _performance(
        dict(zip(CASES, [900.0, 150.0, 880.0, 260.0], strict=True)),
        dict(zip(CASES, [0.1, 6.0, 0.2, 2.0], strict=True)),
        dict(zip(CASES, [True, False, True, True], strict=True)),
    )
    variant = _performance(
        dict(zip(CASES, [905.0, 260.0, 700.0, 100.0], strict=True)),
        dict(zip(CASES, [0.1, 3.0, 0.2, 2.5], strict=True)),
        dict(zip(CASES, [True, True, True, False], strict=True)),
    )
    return C.comparison_table(
        {
            "main": (main, _sensitivities({"a": 0.5, "b": -0.2, "c": 0.0})),
            "paper": (variant, _sensitivities({"a": 0.5, "b": 0.3, "c": 0.0})),
        }
    )


def test_the_table_holds_every_models_cases_and_ranked_sensitivities(table):
    cases = table[table["table"] == "case"]
    assert len(cases) == 8 and set(cases["model"]) == {"main", "paper"}
    ranked = table[table["table"] == "sensitivity"].set_index(["model", "variable"])["rank"]
    assert ranked.to_dict() == {
        ("main", "a"): 1, ("main", "b"): 2, ("main", "c"): 3,
        ("paper", "a"): 1, ("paper", "b"): 2, ("paper", "c"): 3,
    }  # fmt: skip


def test_the_largest_disagreements_are_the_label_changes_by_ps_then_phi_dev(table):
    largest = C.disagreements(table, "paper", 3)
    # both label changes first (|dPs| 160 before 110), then the largest |dPs| of the rest
    assert list(zip(largest["geometry"], largest["state"], strict=True)) == [
        ("wing_span_low", "S4"),
        ("baseline", "S4"),
        ("wing_span_low", "N"),
    ]
    assert list(largest["differs"]) == [True, True, False]
    assert largest.loc[0, "d_ps_fpm"] == pytest.approx(-160.0)


def test_label_agreement_per_state(table):
    assert C.label_agreement(table, "paper") == [
        ["N", 2, 2, 2, 2, "-"],
        ["S4", 2, 1, 1, 0, "+baseline, -wing_span_low"],
    ]


def test_a_changed_sign_or_rank_is_named(table):
    changed = C.sensitivity_changes(table, "paper")
    assert list(changed["variable"]) == ["b"]  # -0.2 -> +0.3, its rank stays 2; c's 0 stays 0
    assert changed["sign_changed"].all() and not changed["rank_changed"].any()


def test_the_plan_takes_one_entry_of_each_case_before_the_next_and_stops_at_the_budget():
    planned = A.plan([["Cma", "Cnb", "Clb"], ["Cnr"], ["Cmq", "CL0"]], budget=4)
    assert [(p.case, p.entry, p.order) for p in planned] == [
        (0, "Cma", 0),
        (1, "Cnr", 1),
        (2, "Cmq", 2),
        (0, "Cnb", 3),
        (2, "CL0", None),
        (0, "Clb", None),
    ]
    assert all(p.order is None for p in A.plan([["Cma"]], budget=0))


def test_fractions_of_the_difference_an_entry_explains():
    main = {"ps_fpm": 100.0, "phi_dev_deg": 8.0}
    variant = {"ps_fpm": 300.0, "phi_dev_deg": 2.0}
    scales = {"ps_fpm": 200.0, "phi_dev_deg": 5.0}
    half = A.fractions(main, variant, {"ps_fpm": 200.0, "phi_dev_deg": 5.0}, scales)
    assert half == pytest.approx(
        {"fraction_ps_fpm": 0.5, "fraction_phi_dev_deg": 0.5, "fraction": 0.5}
    )
    assert A.fractions(main, variant, variant, scales)["fraction"] == pytest.approx(1.0)
    assert A.fractions(main, variant, main, scales)["fraction"] == 0.0
    # Ps all the way, phi_dev none of it: Ps weighs (200/200)^2 = 1, phi_dev (6/5)^2 = 1.44
    mixed = A.fractions(main, variant, {"ps_fpm": 300.0, "phi_dev_deg": 8.0}, scales)
    assert mixed["fraction"] == pytest.approx(1.0 / 2.44)
    same = A.fractions(main, main, {"ps_fpm": 120.0, "phi_dev_deg": 8.0}, scales)
    assert np.isnan(same["fraction"]) and np.isnan(same["fraction_ps_fpm"])


def test_entries_are_ordered_by_how_much_anchoring_changes_them():
    own = {k: 1.0 for k in A.REFERENCE}
    anchored = dict(own, Cma=0.2, Cnb=1.1, Clb=-1.0)
    order = A.entry_order(own, anchored)
    assert order[:3] == ["Clb", "Cma", "Cnb"] and len(order) == 12
    assert order[3:] == [k for k in A.REFERENCE if k not in ("Cma", "Cnb", "Clb")]


def _measured(disagreement, case, entry, fraction, safe, *, safe_main, safe_variant):
    return {
        "variant": "paper",
        "disagreement": disagreement,
        "geometry": case[0],
        "state": case[1],
        "entry": entry,
        "order": 0 if fraction is not None else None,
        "measured": fraction is not None,
        "note": "" if fraction is not None else "not measured: past the budget",
        "safe_main": safe_main,
        "safe_variant": safe_variant,
        "safe": safe,
        "departed": False,
        "ps_main_fpm": 100.0,
        "ps_variant_fpm": 300.0,
        "ps_fpm": 200.0,
        "phi_dev_main_deg": 6.0,
        "phi_dev_variant_deg": 2.0,
        "phi_dev_deg": 4.0,
        "fraction_ps_fpm": fraction,
        "fraction_phi_dev_deg": fraction,
        "fraction": fraction,
    }


def test_the_summary_names_the_measured_cause_and_only_a_measured_one(table):
    """An entry that alone moves a case at least half way (`MOST`) is its cause; several such
    are named together; below half way none is the cause; nothing measured says so."""
    flip = {"safe_main": False, "safe_variant": True}
    same = {"safe_main": True, "safe_variant": True}
    rows = [
        _measured(1, ("baseline", "S4"), "Cnb", 0.8, True, **flip),
        _measured(1, ("baseline", "S4"), "Cma", 0.1, False, **flip),
        _measured(2, ("wing_span_low", "S4"), "Clb", 0.3, False, **flip),
        _measured(2, ("wing_span_low", "S4"), "Cnr", None, None, **flip),
        _measured(3, ("wing_span_low", "N"), "Cma", 0.6, True, **same),
        _measured(3, ("wing_span_low", "N"), "Cmq", 0.9, True, **same),
        _measured(4, ("baseline", "N"), "Cma", None, None, **same),
    ]
    account = {
        "overlay": ["anchoring.table2"],
        "sections": ["anchoring"],
        "rerun": ["flight_model"],
        "anchors_table2": True,
    }
    text = C.comparison_markdown(table, A.attribution_table(rows), {"paper": account}, 4)
    lines = {line.split(" | ")[1]: line for line in text.splitlines() if line.startswith("| ")}
    assert "Cnb (0.80, most of the way; alone it gives the variant's label)" in lines["baseline S4"]
    assert (
        "no measured entry alone explains most (the most, Clb: 0.30)" in lines["wing_span_low S4"]
    )
    assert (
        "each of Cmq, Cma alone moves it most of the way (0.90, 0.60)" in lines["wing_span_low N"]
    )
    assert "none measured (budget)" in lines["baseline N"]
    assert "not measured (budget): Cnr" in text
