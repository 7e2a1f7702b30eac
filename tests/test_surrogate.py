"""The refinement's surrogate (`msda.tuning.surrogate`) against independent references: the
exact solution of a linear system for its integration, JSBSim's own step recursions for its
controller, and the JSBSim flight of the same case for the closed loop."""

import dataclasses
import math

import numpy as np
import pytest
from conftest import study_surrogate

from msda.flight.gains import Gains
from msda.flight.metrics import tracking_cost
from msda.tuning.search import directions, distinct, multistart, pattern_search
from msda.tuning.surrogate import KEPT, EngineCut, Integration


def test_integration_converges_to_the_matrix_exponential():
    """JSBSim's integrators (Euler, Adams-Bashforth 2 and 3) on a damped oscillator in every
    kept state pair: at 1/120 s the free response after 5 s matches expm(A t) x0 (scipy's
    Pade approximant, an independent method) to 0.5 %, and the error halves with the step
    (first order: the Euler rows)."""
    from scipy.linalg import expm

    n = len(KEPT)
    rng = np.random.default_rng(3)
    q, _ = np.linalg.qr(rng.normal(size=(n, n)))
    a = q @ np.diag(-np.linspace(0.3, 3.0, n)) @ q.T
    x0 = rng.normal(size=n)
    exact = expm(a * 5.0) @ x0
    errors = []
    for dt in (1 / 60, 1 / 120):
        step = Integration(a, dt)
        z = np.concatenate([x0, np.zeros(step.size - n)])
        z[n:] = step.start(a @ x0)[n:]
        for _ in range(int(round(5.0 / dt))):
            z = step.m @ z
        errors.append(np.linalg.norm(z[:n] - exact) / np.linalg.norm(exact))
    assert errors[1] < 5e-3
    assert errors[0] / errors[1] == pytest.approx(2.0, rel=0.2)


def _jsbsim_costs(case, gains):
    flight = case.fly(gains)
    return {
        name: tracking_cost(flight.history, *_column(case, name), case.scenario.duration_s, 180.0)
        for name in case.state.active_loops
    }, flight


def _column(case, name):
    from msda.flight.loops import loop

    return loop(name).column, case.setpoints[name]


def _arrays(gains):
    return {k: g.as_array() for k, g in gains.items()}


#: Rudder-bank gains with a lead-lag filter, near the surrogate's optimum for the baseline
#: in S3 (measured), and a PID without it that lets the sideslip diverge.
S3_LEAD_LAG = Gains(0.0185, 0.0218, 0.0218, 4.56, 4.58, 0.102, 3.91)
S3_DEPARTING = Gains(0.01, 0.005, 0.01)


def test_closed_loop_j_matches_the_jsbsim_flight_of_the_same_gains(
    base_config, baseline, linear_model
):
    """Bank on the rudder alone (S3, no engine cut): the surrogate at the study's step and
    JSBSim fly the same lead-lag gains to the same J within 15 % and bank histories 0.05
    deg RMS apart; a PID without the filter departs in both (sideslip beyond 30 deg), with
    J within 5 %. The reference is JSBSim itself, the flight that decides."""
    case, surrogate = study_surrogate(base_config, baseline, linear_model, "S3")
    gains = {"bank": S3_LEAD_LAG, "yaw": Gains(), "airspeed": Gains()}
    jsbsim, flight = _jsbsim_costs(case, gains)
    assert not flight.departed
    assert surrogate.costs(_arrays(gains))["bank"][0] == pytest.approx(jsbsim["bank"], rel=0.15)
    history = surrogate.history(_arrays(gains))
    error = history["phi_deg"] - flight.history["phi_deg"]
    assert np.sqrt(np.mean(error**2)) < 0.05
    gains["bank"] = S3_DEPARTING
    jsbsim, flight = _jsbsim_costs(case, gains)
    predicted = surrogate.costs(_arrays(gains))["bank"][0]
    assert flight.departed and len(surrogate.history(_arrays(gains))["t_s"]) < 601
    assert predicted == pytest.approx(jsbsim["bank"], rel=0.05)


def test_the_engine_cut_as_flown_matches_jsbsims_open_loop_response(
    base_config, baseline, linear_model
):
    """S1 with every loop open: after the cut, the roll and yaw rates the surrogate predicts
    with the cut it recorded match JSBSim's within 10 % over the first second (the linear
    model's throttle step alone is 1.2 to 1.8 times too weak there)."""
    case, surrogate = study_surrogate(base_config, baseline, linear_model, "S1")
    recorder = EngineCut("left")
    open_loops = {"bank": Gains(), "yaw": Gains(), "airspeed": Gains()}
    flight = case.fly(open_loops, step_hook=recorder)
    surrogate.use_engine_cut(recorder)
    history = surrogate.history(_arrays(open_loops))
    window = slice(101, 111)  # 10.1 s to 11.0 s
    for column in ("p_deg_s", "r_deg_s"):
        flown = flight.history[column][window] - flight.history[column][100]
        predicted = history[column][window] - history[column][100]
        assert np.abs(predicted - flown).max() < 0.1 * np.abs(flown).max(), column


def test_a_departure_is_charged_the_worst_error(base_config, baseline, linear_model):
    """Positive feedback on bank rolls the linear aircraft past 120 deg/s: the flight ends
    there and J is the worst error's square for the rest, as `tracking_cost` charges
    JSBSim's departures."""
    _, surrogate = study_surrogate(base_config, baseline, linear_model, "N", dt_s=1 / 60)
    wild = {"bank": Gains(kp=0.5), "yaw": Gains(), "airspeed": Gains()}
    history = surrogate.history(_arrays(wild))
    j = surrogate.costs(_arrays(wild))["bank"][0]
    flown = len(history["t_s"])
    assert flown < 601
    errors = np.minimum((history["phi_deg"] - 30.0) ** 2, 180.0**2)
    assert j == pytest.approx((errors.sum() + (601 - flown) * 180.0**2) / 601, rel=1e-12)


def test_a_batch_flies_each_gain_set_as_it_would_fly_alone(base_config, baseline, linear_model):
    """Up to the last bits (the matrix products' summation order depends on the batch's
    shape; a given batch repeats to the bit, which is what reruns need)."""
    _, surrogate = study_surrogate(base_config, baseline, linear_model, "S6", dt_s=1 / 60)
    rng = np.random.default_rng(1)
    batch = np.abs(rng.normal(size=(4, 7))) * [0.05, 0.05, 0.05, 1, 1, 1, 1]
    fixed = {"airspeed": np.zeros(7)}
    together = surrogate.costs({**fixed, "bank": -batch})["bank"]
    alone = [surrogate.costs({**fixed, "bank": -row})["bank"][0] for row in batch]
    np.testing.assert_allclose(together, alone, rtol=1e-9)
    np.testing.assert_array_equal(together, surrogate.costs({**fixed, "bank": -batch})["bank"])


def test_a_trim_beyond_the_travel_puts_the_surface_on_its_stop_at_once(
    base_config, baseline, linear_model
):
    """N with every loop open and the rudder's travel ending 0.2 rad short of its trim: the
    rudder sits on its stop from the first step, as JSBSim's clip of trim plus autopilot
    part puts it there (not ramped at the rate limit). The reference is the same aircraft
    with the rudder failed at 0 rad from a trim of 0.2 rad, the same constant step of -0.2
    rad through the failed surface's path."""
    _, short = study_surrogate(base_config, baseline, linear_model, "N", dt_s=1 / 60)
    _, failed = study_surrogate(base_config, baseline, linear_model, "N", dt_s=1 / 60)
    rudder = 2
    act = short.actuators
    upper = act.upper_rad.copy()
    upper[rudder] = act.trim_rad[rudder] - 0.2
    short.actuators = dataclasses.replace(act, upper_rad=upper)
    trim = act.trim_rad.copy()
    trim[rudder] = 0.2
    held = act.failed.copy()
    held[rudder] = True
    failed.actuators = dataclasses.replace(act, trim_rad=trim, failed=held)
    open_loops = _arrays({"bank": Gains(), "yaw": Gains(), "airspeed": Gains()})
    on_stop, reference = short.history(open_loops), failed.history(open_loops)
    assert len(on_stop["t_s"]) == len(reference["t_s"]) > 20
    for column in ("r_deg_s", "beta_deg", "phi_deg"):
        np.testing.assert_allclose(on_stop[column][:20], reference[column][:20], atol=1e-9)
    assert abs(on_stop["r_deg_s"][10]) > 1e-3  # the step moved the aircraft


# -- the searches, on analytic costs --------------------------------------------------


def _bowl(centre):
    centre = np.asarray(centre)

    def cost(z):
        return ((np.atleast_2d(z) - centre) ** 2).sum(axis=1)

    return cost


def test_multistart_reaches_a_known_minimum_from_every_start():
    centre = [0.3, 0.7, 0.5, 0.2, 0.9, 0.4, 0.6]
    starts = np.random.default_rng(0).uniform(size=(5, 7))
    result = multistart(_bowl(centre), starts, 0.1, 1e-4, 200, 1e-9)
    np.testing.assert_allclose(result.z, np.tile(centre, (5, 1)), atol=1e-3)


def test_turned_polls_follow_a_valley_across_the_coordinates():
    """J = 1000 (x - y)^2 + (x + y - 1)^2, a narrow valley along the diagonal with its
    minimum at (0.5, 0.5). On its floor at (0.1, 0.1) every coordinate step of h > 1.6/1001
    climbs the wall faster than it descends the floor (1000 h^2 + h^2 > 1.6 h), so a
    coordinate poll at the last step, 0.005, fails there, 0.57 from the minimum; the turned
    polls, led by the progress made, go down the floor and converge at the minimum."""

    def valley(z):
        x, y = z
        return 1000.0 * (x - y) ** 2 + (x + y - 1.0) ** 2

    z0 = np.array([0.1, 0.1])
    assert all(valley(z0 + 0.005 * d) > valley(z0) for d in directions(2))
    done = pattern_search(
        lambda z, above: valley(z), z0, valley(z0), 0.05, 0.005, lambda j: 0.0, 10_000
    )
    assert done.converged and "orthogonal directions" in done.stop_reason
    assert np.abs(done.z - 0.5).max() < 0.02 and done.j < 1e-3


def test_the_poll_step_grows_while_the_descent_outruns_it():
    """J = 50 (y - x^2)^2 + (x - 0.8)^2, a curved valley with its minimum at (0.8, 0.64),
    searched from (0.1, 0.01) at the last step 0.001 (as the polish of a widened box
    starts): the pattern move pays only until the valley bends, so a step that cannot grow
    creeps 0.7 along the floor in steps of 0.001, over a thousand evaluations; grown while
    its pattern moves pay it gets there in a few hundred, and both converge at the minimum."""

    def valley(z):
        x, y = z
        return 50.0 * (y - x * x) ** 2 + (x - 0.8) ** 2

    z0 = np.array([0.1, 0.01])
    runs = {
        grow: pattern_search(
            lambda z, above: valley(z),
            z0,
            valley(z0),
            0.001,
            0.001,
            lambda j: 0.0,
            5000,
            step_max=grow,
        )
        for grow in (0.001, 0.064)
    }
    for done in runs.values():
        assert done.converged and np.abs(done.z - [0.8, 0.64]).max() < 0.01
    assert runs[0.001].evaluations > 1000 and runs[0.064].evaluations < 300


def test_distinct_keeps_the_best_of_each_cluster():
    points = np.array([[0.0, 0.0], [0.01, 0.0], [0.5, 0.5], [0.52, 0.5], [1.0, 1.0]])
    costs = np.array([3.0, 1.0, 2.0, 5.0, np.inf])
    assert list(distinct(points, costs, 5, 0.1)) == [1, 2]


def test_pattern_search_converges_only_on_a_failed_poll():
    centre = np.array([0.31, 0.72, 0.5, 0.2, 0.9, 0.4, 0.6])

    def cost(z, above):
        return float(_bowl(centre)(z)[0])

    z0 = np.full(7, 0.5)
    done = pattern_search(cost, z0, cost(z0, math.inf), 0.05, 0.005, lambda j: 0.0, 10_000)
    assert done.converged and "converged" in done.stop_reason
    assert np.abs(done.z - centre).max() <= 0.005 + 1e-12
    cut = pattern_search(cost, z0, cost(z0, math.inf), 0.05, 0.005, lambda j: 0.0, 20)
    assert not cut.converged and "budget" in cut.stop_reason and cut.evaluations == 20
