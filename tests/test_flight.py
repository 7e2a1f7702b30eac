"""Flights of the baseline through the real workflow scripts' code path: the nominal case
flies without departing and its bank settles, a flight is reproducible to the bit, a
forced departure is a result with finite metrics, and the relay finds the ultimate point."""

import dataclasses
import math
import shutil

import numpy as np
import pytest
from conftest import open_study_case

from msda.aircraft.interface import aircraft_folder
from msda.flight.gains import Gains
from msda.flight.metrics import flight_metrics
from msda.flight.simulate import load_fdm
from msda.tuning.relay import RelaySettings, limit_cycle, tune_case


@pytest.fixture(scope="module")
def nominal(base_config, baseline):
    case = open_study_case(base_config, baseline, "N")
    tuned = tune_case(case, RelaySettings.from_config(base_config["tuning"]))
    return case, {loop: t.gains for loop, t in tuned.items() if t.effector}, tuned


def _fly(case, gains):
    return case.fly(gains)


def test_nominal_flies_the_scenario_and_its_bank_settles(nominal, base_config):
    case, gains, tuned = nominal
    assert all(tuned[loop].relay.oscillated for loop in ("airspeed", "bank", "yaw"))
    flight = _fly(case, gains)
    assert flight.departure_reason == ""
    h = flight.history
    assert h["t_s"][-1] == pytest.approx(60.0)
    s, safety = base_config["scenario"], base_config["safety"]
    m = flight_metrics(
        h, s["metric_window_s"], s["bank_deg"], safety["min_ps_fpm"], safety["max_phi_dev_deg"]
    )
    assert m["phi_dev_max_deg"] < 2.0
    late = h["t_s"] >= 40.0
    assert np.abs(h["vc_kts"][late] - 140.0).max() < 5.0
    assert m["ps_fpm"] > 200.0 and m["safe"]


def test_a_flight_is_reproducible_to_the_bit(nominal, base_config):
    case, gains, _ = nominal
    first, second = _fly(case, gains), _fly(case, gains)
    for column in first.history:
        np.testing.assert_array_equal(first.history[column], second.history[column])


def test_engine_out_is_reproducible_and_yaws_left(base_config, baseline, nominal):
    """S1: the left engine is cut at 10 s in the right-hand climbing turn. The thrust left on
    the right side yaws the nose left, towards the dead engine, until the rudder catches it:
    within the next second the yaw rate reverses (from the turn's +3.4 deg/s to below zero;
    measured -2.4 deg/s), the heading falls, and the sideslip goes positive (wind from the
    right: the nose left of the flight path; measured +2.8 deg). The rudder then holds it."""
    _, gains, _ = nominal
    case = open_study_case(base_config, baseline, "S1")
    a, b = _fly(case, gains), _fly(case, gains)
    np.testing.assert_array_equal(a.history["phi_deg"], b.history["phi_deg"])
    h = a.history
    t = h["t_s"]
    before, after = (t > 9.0) & (t <= 10.0), (t > 10.0) & (t <= 11.0)
    assert h["throttle_left"][t > 10.5].max() < 0.05
    assert h["r_deg_s"][before].min() > 3.0  # the steady right turn
    assert h["r_deg_s"][after].min() < 0.0  # the nose swings left
    psi_10, psi_11 = (np.interp(s, t, np.unwrap(np.radians(h["psi_deg"]))) for s in (10.0, 11.0))
    assert psi_11 < psi_10
    assert h["beta_deg"][after].max() > 1.0 > abs(h["beta_deg"][before]).max()
    assert h["rudder_deg"][after].max() > h["rudder_deg"][before].max() + 5.0  # holds the yaw


def test_forced_departure_is_a_result_with_finite_metrics(base_config, baseline, nominal):
    _, gains, _ = nominal
    case = open_study_case(base_config, baseline, "N")
    # the study's departure limits (config flight.departure), the ground raised to 10 ft
    # below the start
    case.simulator.departure = dataclasses.replace(case.simulator.departure, min_agl_ft=4990.0)
    bad = {**gains, "bank": Gains(kp=-gains["bank"].kp * 20)}  # positive feedback on bank
    flight = _fly(case, bad)
    assert flight.departure_reason and flight.departed
    # the time is the first record past the limit, one record after the last one kept
    assert flight.departure_time_s == pytest.approx(flight.history["t_s"][-1] + 0.1)
    s, safety = base_config["scenario"], base_config["safety"]
    m = flight_metrics(
        flight.history,
        s["metric_window_s"],
        s["bank_deg"],
        safety["min_ps_fpm"],
        safety["max_phi_dev_deg"],
        flight.departure_reason,
    )
    assert m["departed"] and not m["safe"]
    assert all(math.isfinite(v) for v in m.values() if isinstance(v, float))


def test_a_flight_starts_without_an_error_step(base_config, baseline, nominal):
    """The restart runs its frozen frames with the setpoints set, so the PID's derivative
    (the frame's difference of its error) sees no step from ``0 - measured`` at the first
    frame: the airspeed PID's output there is its kp, ki and kd times an error of about
    1e-12 kt, where a setpoint set after the restart gave kd x 140 kt x 120 /s."""
    from msda.aircraft.properties import loop_property

    _, gains, _ = nominal
    case = open_study_case(base_config, baseline, "N")
    first = []

    def read(fdm):
        if len(first) < 2:
            first.append(fdm[loop_property("airspeed", "pid")])

    case.fly({**gains, "airspeed": Gains(kp=1e-3, ki=1e-3, kd=0.05)}, 1.0, step_hook=read)
    assert abs(first[1]) < 1e-9


def test_generated_folder_flies_from_a_copy(baseline, tmp_path, base_config):
    """The aircraft folder is self-contained: a copy elsewhere loads alone and flies 1 s from
    the same initial condition exactly as the original does (every recorded property equal
    to the bit), and the flight moved (it is not a frozen or failed load)."""
    folder, _, _ = baseline
    copy = aircraft_folder(tmp_path, "baseline")
    shutil.copytree(folder, copy)
    watched = (
        "position/h-sl-ft",
        "velocities/vc-kts",
        "attitude/theta-rad",
        "velocities/q-rad_sec",
    )

    def fly_one_second(path):
        fdm = load_fdm(path, base_config["flight"]["dt_s"])
        fdm["ic/h-sl-ft"] = 5000.0
        fdm["ic/vc-kts"] = 140.0
        fdm.run_ic()
        out = []
        for _ in range(int(round(1.0 / base_config["flight"]["dt_s"]))):
            fdm.run()
            out.append([fdm[p] for p in watched])
        return np.array(out)

    original, copied = fly_one_second(folder), fly_one_second(copy)
    np.testing.assert_array_equal(copied, original)
    assert np.all(np.isfinite(copied))
    assert np.ptp(copied[:, 0]) > 0.1 and np.ptp(copied[:, 3]) > 0.0  # it flew


def test_limit_cycle_of_a_known_sinusoid():
    t = np.linspace(0.0, 30.0, 3001)
    period, amplitude = limit_cycle(t, 0.7 + 2.5 * np.sin(2 * math.pi * t / 4.0), 3)
    assert period == pytest.approx(4.0, rel=1e-3)
    assert amplitude == pytest.approx(2.5, rel=1e-3)
    assert limit_cycle(t, t * 0.1, 3) is None


def test_loading_an_aircraft_prints_nothing(baseline):
    """JSBSim prints its start-up banner once per process, through a logger that writes to
    Python's stdout: a fresh process that loads the aircraft must print nothing, else every
    library user's output (and docs/library.md's printed examples) carries it."""
    import subprocess
    import sys

    code = (
        "import sys; from msda.flight.simulate import load_fdm; "
        "load_fdm(sys.argv[1], 1 / 120); print('loaded', end='')"
    )
    run = subprocess.run(
        [sys.executable, "-c", code, str(baseline[0])], capture_output=True, text=True
    )
    assert run.returncode == 0, run.stderr
    assert run.stdout == "loaded"
