"""The gain margin of a tuned loop (`msda.tuning.margins`) against departure boundaries
known in closed form, and on the real King Air against flights of the factors it reports."""

import math

import numpy as np
import pytest

from msda.flight.case import Case
from msda.flight.gains import Gains
from msda.flight.scenario import Scenario
from msda.flight.simulate import Flight
from msda.flight.states import FlightState
from msda.tuning.margins import GainMargin, MarginSettings, factor, gain_margin, loop_margins

SETTINGS = MarginSettings(limit_db=6.0, resolution_db=0.1)


def _departing_above_and_below(up_db: float, down_db: float):
    def departs(k: float) -> bool:
        return k > factor(up_db) or k < factor(-down_db)

    return departs


def test_the_bisection_brackets_a_known_departure_factor_from_below():
    """Departure above +2.37 dB and below -4.1 dB: each margin is within the resolution
    below the true one (the largest factor flown that did not depart), from the limit's
    flight and six halvings of the 6 dB bracket per sense."""
    margin = gain_margin(_departing_above_and_below(2.37, 4.1), SETTINGS)
    assert 2.37 - 0.1 <= margin.up_db <= 2.37
    assert 4.1 - 0.1 <= margin.down_db <= 4.1
    assert margin.flights == 2 * (1 + math.ceil(math.log2(6.0 / 0.1)))


def test_a_loop_that_holds_at_the_limit_has_the_limit_and_two_flights():
    margin = gain_margin(_departing_above_and_below(9.0, 7.0), SETTINGS)
    assert (margin.up_db, margin.down_db, margin.flights) == (6.0, 6.0, 2)


def test_factor_is_the_decibel_gain():
    assert factor(6.0) == pytest.approx(1.9953, abs=1e-4)
    assert factor(-20.0) == pytest.approx(0.1)


class _GainLimitedPlant:
    """A stand-in simulator that departs once the bank loop's proportional gain exceeds
    ``kp_max`` (a loop that goes unstable at a known gain), whatever the other loops fly."""

    record_hz = 10.0

    def __init__(self, kp_max: float):
        self.kp_max = kp_max
        self.flights = 0

    def fly(
        self, state, gains, setpoints, duration_s, failure_time_s, step_hook=None, stop_when=None
    ):
        self.flights += 1
        departed = abs(gains["bank"].kp) > self.kp_max
        t = np.arange(11) / self.record_hz
        history = {"t_s": t, "phi_deg": np.zeros_like(t)}
        return Flight(history, "roll rate beyond 120 deg/s" if departed else "")


STATE = FlightState("T", frozenset(), {"airspeed": None, "bank": "aileron", "yaw": None}, "left")
SCENARIO = Scenario(60.0, 5000.0, 140.0, 30.0, 1.0, 10.0, "left", (40.0, 60.0))


def test_loop_margins_fly_the_case_with_the_loops_pid_scaled():
    """The bank loop departs above K_p = 0.05 and its gains hold 0.02 (the filter is not
    scaled, so only the PID's factor counts): its margin up is 20 log10(2.5) = 7.96 dB,
    beyond the limit of 10 dB's bisection by less than its resolution, and it never departs
    below; a departed final flight has no margin and flies nothing."""
    plant = _GainLimitedPlant(kp_max=0.05)
    case = Case("geometry/T", plant, STATE, SCENARIO, {"bank": 30.0, "yaw": 0.0, "airspeed": 140.0})
    gains = {"bank": Gains(kp=-0.02, ki=-0.01, kd=-0.005, c1=3.0, c2=1.0, c3=0.1, c4=1.0)}
    settings = MarginSettings(limit_db=10.0, resolution_db=0.05)
    margins = loop_margins(case, gains, ["bank"], False, settings)
    true_db = 20.0 * math.log10(0.05 / 0.02)
    assert true_db - 0.05 <= margins["bank"].up_db <= true_db
    assert margins["bank"].down_db == 10.0
    assert plant.flights == margins["bank"].flights
    undefined = loop_margins(case, gains, ["bank"], True, settings)["bank"]
    assert math.isnan(undefined.up_db) and undefined.flights == 0
    assert plant.flights == margins["bank"].flights


def test_the_margins_hold_on_the_real_king_air(base_config, baseline, linear_model):
    """Baseline S3 (bank on the rudder, ailerons failed) flown with the Ziegler-Nichols
    gains the relay finds, the bank loop's scaled (it departs about 8 dB up, measured): the
    margin the bisection reports is a factor that does not depart, and a factor one
    resolution beyond it does (both flown again here); where it reports the limit, the
    limit does not depart."""
    from conftest import study_surrogate

    from msda.tuning.relay import RelaySettings, tune_case

    case, _ = study_surrogate(base_config, baseline, linear_model, "S3")
    tuned = tune_case(case, RelaySettings.from_config(base_config["tuning"]))
    gains = {name: t.gains for name, t in tuned.items() if t.effector is not None}
    settings = MarginSettings(limit_db=20.0, resolution_db=0.5)
    margin = loop_margins(case, gains, ["bank"], case.fly(gains).departed, settings)["bank"]
    assert isinstance(margin, GainMargin) and margin.up_db < settings.limit_db

    def departs(db: float) -> bool:
        return case.fly({**gains, "bank": gains["bank"].scaled(factor(db))}).departed

    for sense, db in ((1.0, margin.up_db), (-1.0, margin.down_db)):
        assert not departs(sense * db)
        if db < settings.limit_db:
            assert departs(sense * (db + settings.resolution_db))
