"""The Markov stage against the paper's Table 5, closed forms and a hand-derived steady state."""

import math

import numpy as np
import pytest
import yaml
from conftest import CONFIG_DIR

from msda.config import check
from msda.reliability.markov import (
    failure_sets,
    generator,
    probability_table,
    set_probabilities,
    state_probabilities,
)

# The paper's Table 5 in percent as printed (config ``published``); None stands for "<0.001%".
_PUBLISHED = dict(
    yaml.safe_load((CONFIG_DIR / "config.yaml").read_text())["published"][
        "state_probabilities_percent"
    ]
)
DURATIONS_H = tuple(_PUBLISHED.pop("durations_h"))
TABLE5 = {
    state: tuple(None if v.startswith("<") else v for v in printed)
    for state, printed in _PUBLISHED.items()
}


@pytest.fixture(scope="module")
def probabilities(base_config):
    study = check(base_config)
    return state_probabilities(base_config["components"], study.state_failure_sets, DURATIONS_H)


def _printed_forms(percent: float, decimals: int) -> set[str]:
    """The value truncated and rounded at the printed precision (the paper does both)."""
    scale = 10**decimals
    return {f"{math.floor(percent * scale) / scale:.{decimals}f}", f"{percent:.{decimals}f}"}


@pytest.mark.parametrize("state", TABLE5)
def test_table5_at_printed_precision(probabilities, state):
    for duration, printed, p in zip(DURATIONS_H, TABLE5[state], probabilities[state], strict=True):
        percent = 100.0 * p
        if printed is None:
            if state in ("S2", "S3") and duration == 8.0:
                # the paper's stated rates give 0.0016%, the table prints <0.001%
                assert f"{percent:.4f}" == "0.0016"
            else:
                assert percent < 0.001, (state, duration, percent)
        else:
            decimals = len(printed.split(".")[1])
            assert printed in _printed_forms(percent, decimals), (state, duration, percent)


def test_independent_components_match_closed_form(base_config):
    """Without repair the components are independent: p = prod of exp(-lt) or 1 - exp(-lt)."""
    rates = {c: spec["failure_rate_per_h"] for c, spec in base_config["components"].items()}
    ids = list(rates)
    sets = failure_sets(ids)
    p = set_probabilities(generator([rates[c] for c in ids]), DURATIONS_H)
    for row, t in zip(p, DURATIONS_H, strict=True):
        for i, failed in enumerate(sets):
            expected = math.prod(
                -math.expm1(-rates[c] * t) if c in failed else math.exp(-rates[c] * t) for c in ids
            )
            assert row[i] == pytest.approx(expected, abs=1e-12, rel=1e-12)


def test_probabilities_sum_to_one(probabilities):
    total = sum(np.asarray(p) for p in probabilities.values())
    np.testing.assert_allclose(total, 1.0, atol=1e-13)


def test_generator_columns_sum_to_zero_with_repair():
    a = generator([1e-3, 2e-3, 5e-4], [0.1, 0.0, 0.05])
    np.testing.assert_allclose(a.sum(axis=0), 0.0, atol=1e-15)
    assert np.all(a - np.diag(np.diag(a)) >= 0.0)


def test_two_engines_with_repair_reach_hand_derived_steady_state():
    """The paper's two-engine repair generator (docs/method.md#markov-model); independent
    engines with repair each spend mu/(lambda+mu) of the time working, so the steady state is
    a product of those."""
    la, lb, mua, mub = 1e-3, 3e-3, 0.02, 0.05
    paper = np.array(
        [
            [-(la + lb), mua, mub, 0.0],
            [la, -(mua + lb), 0.0, mub],
            [lb, 0.0, -(mub + la), mua],
            [0.0, lb, la, -(mub + mua)],
        ]
    )
    a = generator([la, lb], [mua, mub])
    np.testing.assert_allclose(a, paper, rtol=0, atol=0)
    up_a, up_b = mua / (la + mua), mub / (lb + mub)
    steady = np.array([up_a * up_b, (1 - up_a) * up_b, up_a * (1 - up_b), (1 - up_a) * (1 - up_b)])
    np.testing.assert_allclose(a @ steady, 0.0, atol=1e-15)
    p_long = set_probabilities(a, [1e5])[0]
    np.testing.assert_allclose(p_long, steady, rtol=1e-9)


def test_five_components_list_all_32_states():
    names = ["rudder", "aileron", "engine", "elevator", "flap"]
    components = {
        c: {"failure_rate_per_h": 1e-5 * (k + 1), "repair_rate_per_h": 0.0}
        for k, c in enumerate(names)
    }
    sets = failure_sets(names)
    assert len(sets) == 32 and len(set(sets)) == 32
    state_sets = {("N" if not s else f"S{i}"): [s] for i, s in enumerate(sets)}
    probs = state_probabilities(components, state_sets, [1000.0])
    assert len(probs) == 32
    assert sum(float(p[0]) for p in probs.values()) == pytest.approx(1.0, abs=1e-13)
    # every state reachable with positive probability, the all-failed one smallest
    values = {s: float(p[0]) for s, p in probs.items()}
    assert min(values.values()) > 0.0
    assert min(values, key=values.get) == f"S{len(sets) - 1}"


def test_aggregating_sets_sums_their_probabilities():
    components = {
        "a": {"failure_rate_per_h": 1e-3, "repair_rate_per_h": 0.0},
        "b": {"failure_rate_per_h": 2e-3, "repair_rate_per_h": 0.0},
    }
    each_set = {("N" if not s else "+".join(sorted(s))): [s] for s in failure_sets(["a", "b"])}
    fine = state_probabilities(components, each_set, [100.0])
    coarse = state_probabilities(
        components,
        {"N": [frozenset()], "one": [frozenset("a"), frozenset("b")], "both": [frozenset("ab")]},
        [100.0],
    )
    assert coarse["one"][0] == pytest.approx(fine["a"][0] + fine["b"][0], rel=1e-15)


def test_probability_table_covers_every_perturbation(base_config):
    study = check(base_config)
    table = probability_table(
        base_config["components"], study.state_failure_sets, DURATIONS_H, [0.9, 1.1]
    )
    assert list(table.columns) == ["state", "duration_h", "perturbed", "rate_factor", "p"]
    n_cases = 1 + 2 * len(base_config["components"])
    assert len(table) == n_cases * len(study.state_ids) * len(DURATIONS_H)
    sums = table.groupby(["perturbed", "rate_factor", "duration_h"])["p"].sum()
    np.testing.assert_allclose(sums.to_numpy(), 1.0, atol=1e-13)
    # a higher engine rate moves probability out of N, by exp(-0.1 * lambda_e * t) exactly
    lam_e = base_config["components"]["engine"]["failure_rate_per_h"]

    def pick(perturbed, factor):
        rows = table[
            (table.state == "N")
            & (table.duration_h == 20000.0)
            & (table.perturbed == perturbed)
            & (table.rate_factor == factor)
        ]
        return rows["p"].item()

    assert pick("engine", 1.1) / pick("none", 1.0) == pytest.approx(
        math.exp(-0.1 * lam_e * 20000.0)
    )
    assert set(table["perturbed"]) == {"none", *base_config["components"]}
