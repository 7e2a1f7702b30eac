"""Reachability judged at the linear model's own accuracy: Eising's distance to the nearest
unreachable pair against analytic values, Weyl's bound and a brute-force grid; the verdict
classes; the error measurement on the King Air against the Taylor-series law of central
differences."""

import numpy as np
import pytest
from conftest import AIRFRAME_DT_S, control_limits

from msda.flight.loops import authorities
from msda.linear.linearize import (
    INPUT_STEPS,
    INPUTS,
    STATE_STEPS,
    STATES,
    LinearModel,
    linearize,
)
from msda.linear.reachability import (
    INDISTINGUISHABLE,
    LINEARIZATION_ONLY,
    ROBUST,
    distance_to_uncontrollability,
    error_models_from_table,
    error_steps,
    linear_error_table,
    reachability,
    reachability_table,
    scaled,
    state_scales,
    verdict,
)


def _grid_minimum(a, b, xs, ys):
    n = a.shape[0]
    return min(
        np.linalg.svd(np.hstack([(x + 1j * y) * np.eye(n) - a, b]), compute_uv=False)[-1]
        for x in xs
        for y in ys
    )


def test_one_state_is_as_far_from_unreachable_as_its_input():
    # sigma_min([s - a, b]) = sqrt(|s - a|^2 + b^2): least, |b|, at s = a
    distance, at = distance_to_uncontrollability(np.array([[-0.7]]), np.array([[0.03]]))
    assert distance == pytest.approx(0.03, rel=1e-9)
    assert at == pytest.approx(-0.7, abs=1e-6)


def test_well_separated_modes_are_as_far_as_their_weakest_input():
    """Diagonal A, a weak input b_1 to mode 1: at s = lambda_1, M M^T has the smallest
    eigenvalue b_1^2 (1 - sum_j b_j^2 / ((lambda_1 - lambda_j)^2 + b_j^2)) to first order in
    b_1^2 (a Schur complement), and s = lambda_1 is where it is least."""
    lam, b = np.array([-1.0, -5.0, -20.0]), np.array([1e-3, 0.5, 1.0])
    distance, at = distance_to_uncontrollability(np.diag(lam), b[:, None])
    others = sum(b[j] ** 2 / ((lam[0] - lam[j]) ** 2 + b[j] ** 2) for j in (1, 2))
    assert distance == pytest.approx(b[0] * np.sqrt(1.0 - others), rel=1e-4)
    assert at == pytest.approx(-1.0, abs=1e-3)


def test_the_distance_is_one_lipschitz_in_the_pair():
    """Weyl's inequality for singular values (Horn and Johnson, Matrix Analysis, 2nd ed.,
    Cor. 7.3.5): |sigma_min(M + E) - sigma_min(M)| <= ||E||, at every s, hence for the
    minimum over s."""
    rng = np.random.default_rng(12)
    for _ in range(5):
        a, b = rng.normal(size=(4, 4)), rng.normal(size=(4, 1)) * 0.1
        e_a, e_b = rng.normal(size=(4, 4)), rng.normal(size=(4, 1))
        size = 1e-3 / np.linalg.norm(np.hstack([e_a, e_b]), 2)
        d0, _ = distance_to_uncontrollability(a, b)
        d1, _ = distance_to_uncontrollability(a + size * e_a, b + size * e_b)
        assert abs(d1 - d0) <= 1e-3 * (1 + 1e-6)


def test_the_minimum_off_the_eigenvalues_matches_a_brute_force_grid():
    # a non-normal pair whose nearest unreachable neighbour is at s ~ 0.28, far from the
    # eigenvalues (-0.01, 0.01, -3): the values at the eigenvalues are only an upper bound
    a = np.array([[-1e-2, 1.0, 0.0], [0.0, 1e-2, 1.0], [0.0, 0.0, -3.0]])
    b = np.array([[0.0], [1e-3], [1.0]])
    distance, at = distance_to_uncontrollability(a, b)
    grid = _grid_minimum(a, b, np.linspace(-4.0, 2.0, 601), np.linspace(0.0, 3.0, 61))
    assert distance <= grid * (1 + 1e-9)
    assert distance == pytest.approx(grid, rel=1e-3)
    at_eigenvalues = min(
        np.linalg.svd(np.hstack([s * np.eye(3) - a, b]), compute_uv=False)[-1]
        for s in np.linalg.eigvals(a)
    )
    assert distance < 0.95 * at_eigenvalues and abs(at - 0.28) < 0.01


def test_random_pairs_match_a_brute_force_grid():
    rng = np.random.default_rng(7)
    for _ in range(4):
        a, b = rng.normal(size=(3, 3)), rng.normal(size=(3, 1)) * 0.3
        distance, _ = distance_to_uncontrollability(a, b)
        radius = np.linalg.norm(a, 2) + np.linalg.norm(b, 2)
        grid = _grid_minimum(a, b, np.linspace(-radius, radius, 241), np.linspace(0.0, radius, 121))
        assert distance <= grid * (1 + 1e-9)


def test_verdicts_follow_the_two_errors():
    assert verdict(1e-3, 1e-8, 1e-4) == ROBUST
    assert verdict(1e-6, 1e-8, 1e-4) == LINEARIZATION_ONLY
    assert verdict(1e-9, 1e-8, 1e-4) == INDISTINGUISHABLE
    assert not reachability(np.diag([-1.0, -2.0]), np.array([[1.0], [1e-9]]), 1e-6).reachable
    assert reachability(np.diag([-1.0, -2.0]), np.array([[1.0], [1e-3]]), 1e-6).reachable


def _model(a, b):
    return LinearModel(a, b, np.zeros(a.shape[0]), np.zeros(b.shape[1]))


def test_the_table_measures_each_error_in_the_scaled_relative_norm():
    """A step-study model that differs by one entry of A: its numerical error is that entry's
    size over ||[A~, B~]|| (a rank-one difference's 2-norm is its one entry), in the scaled
    system."""
    rng = np.random.default_rng(3)
    n, m = 12, len(INPUTS)
    a, b = rng.normal(size=(n, n)) * 0.1 - np.eye(n), rng.normal(size=(n, m))
    settings = {
        "state_scales": {
            "velocity_fps": 10.0,
            "rate_rad_s": 0.1,
            "angle_rad": 0.1,
            "position_ft": 100.0,
        },
        "step_study_ratio": 0.1,
        "secant_input_fraction": 0.2,
    }
    delta = np.zeros((n, n))
    delta[0, 1] = 1e-7
    secant = _model(a * 1.01, b)
    models = {"g": (_model(a, b), True, {"step_study": _model(a + delta, b), "secant": secant})}
    scales = dict.fromkeys(INPUTS, 1.0)
    effectors = {"aileron": ["aileron"], "rudder": ["rudder"], "differential_thrust": ["engine"]}
    table = reachability_table(models, {"N": []}, effectors, scales, settings)
    tx = state_scales(settings["state_scales"])
    at, bt = scaled(a, b, tx, np.ones(m))
    norm = np.linalg.norm(np.hstack([at, bt]), 2)
    row = table.iloc[0]
    assert row["numerical_error"] == pytest.approx(1e-7 * tx[1] / tx[0] / norm, rel=1e-9)
    assert row["linearization_error"] == pytest.approx(
        np.linalg.norm(np.hstack([0.01 * at, 0 * bt]), 2) / norm, rel=1e-9
    )
    assert row["margin_numerical"] == pytest.approx(row["distance"] / row["numerical_error"])
    assert row["reachable"] == (row["distance"] > row["numerical_error"])
    assert row["robust"] == (row["verdict"] != LINEARIZATION_ONLY)
    back = error_models_from_table(
        linear_error_table({"step_study": models["g"][2]["step_study"], "secant": secant})
    )
    np.testing.assert_array_equal(back["step_study"].a, a + delta)


def test_error_steps_are_a_tenth_and_a_significant_change():
    settings = {
        "state_scales": {
            "velocity_fps": 10.0,
            "rate_rad_s": 0.1,
            "angle_rad": 0.1,
            "position_ft": 100.0,
        },
        "step_study_ratio": 0.1,
        "secant_input_fraction": 0.2,
    }
    authority = {"elevator": 0.35, "aileron": 0.37, "rudder": 0.44, "differential_thrust": 1.0}
    steps = error_steps(settings, authority)
    assert steps["step_study"][0] == pytest.approx([0.1 * h for h in STATE_STEPS])
    assert steps["step_study"][1] == pytest.approx([0.1 * h for h in INPUT_STEPS])
    states, inputs = steps["secant"]
    assert states[0] == 10.0 and states[3] == 0.1 and states[6] == 0.1 and states[11] == 100.0
    assert states[9] == states[10] == 0.0  # position enters no force
    assert inputs == pytest.approx([0.2 * authority[u] for u in INPUTS])


@pytest.fixture(scope="module")
def turn_models(baseline):
    from msda.flight.simulate import load_fdm
    from msda.flight.trim_result import read_trim

    folder, trim_path, _ = baseline
    fdm, start = load_fdm(folder, AIRFRAME_DT_S), read_trim(trim_path)

    def at(k):
        return linearize(
            fdm,
            start,
            state_steps=tuple(k * h for h in STATE_STEPS),
            input_steps=tuple(k * h for h in INPUT_STEPS),
        )

    return {k: at(k) for k in (10.0, 1.0, 0.1)}


def test_the_step_study_measures_the_truncation_error_of_central_differences(turn_models):
    """Central differences err by (h^2/6) f''' (Taylor): a tenth of the step moves the
    velocity and angle columns a hundredth as far (or less: a coarse step that straddles a
    breakpoint of the alpha tables adds a kink), so these columns are in the truncation
    regime, not round-off (which would give a ratio below 1), and M(h) - M(h/10) is the
    error of M(h) to about 1 %."""
    big, mid, small = (turn_models[k] for k in (10.0, 1.0, 0.1))
    for state in ("U", "V", "W", "phi", "theta"):
        column = STATES.index(state)
        coarse = np.linalg.norm(big.a[:, column] - mid.a[:, column])
        fine = np.linalg.norm(mid.a[:, column] - small.a[:, column])
        assert coarse / fine > 30.0, (state, coarse / fine)  # measured 100 to 450


def test_king_air_s4_is_nearer_unreachable_than_its_eigenvalues_say(turn_models, base_config):
    """Elevator and rudder only (S4): the nearest unreachable pair lies off the eigenvalues,
    in the slow cluster (altitude-density, heading), more than ten times below the PBH
    margin at them (measured 1.9e-8 against 1.2e-6)."""
    model = turn_models[1.0]
    config = base_config
    tx = state_scales(config["reachability"]["state_scales"])
    scales = authorities(control_limits(config))
    columns = [INPUTS.index("elevator"), INPUTS.index("rudder")]
    a, b = scaled(model.a, model.b[:, columns], tx, [scales[INPUTS[c]] for c in columns])
    r = reachability(a, b, 1e-12)
    assert r.distance < 0.1 * r.pbh_margin
    assert abs(r.distance_at) < 1e-3  # in the slow cluster
