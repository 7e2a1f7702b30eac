"""The gain refinement (`msda.tuning.refinement`) on analytic plants, where the optimum is
known, and on the real King Air, where Ziegler-Nichols is poor or the case cannot be
controlled."""

import copy
import math
import time

import numpy as np
import pytest
from conftest import control_limits, study_surrogate

from msda.flight.case import Case
from msda.flight.gains import Gains
from msda.flight.scenario import Scenario
from msda.flight.simulate import COLUMN_INDEX, Flight
from msda.flight.states import FlightState
from msda.tuning.gains_table import gains_table
from msda.tuning.margins import GainMargin
from msda.tuning.refinement import Box, RefineSettings, initial_box, refine_case
from msda.tuning.relay import RelayResult, TunedLoop
from msda.tuning.search import pattern_search

BANK_SET_DEG = 30.0
STATE = FlightState("T", frozenset(), {"airspeed": None, "bank": "aileron", "yaw": None}, "left")
SCENARIO = Scenario(
    duration_s=60.0,
    altitude_ft=5000.0,
    airspeed_kcas=140.0,
    bank_deg=BANK_SET_DEG,
    throttle=1.0,
    engine_failure_time_s=10.0,
    failed_engine="left",
    metric_window_s=(40.0, 60.0),
)
#: The box of the analytic tests: K_p, K_i, K_d in [0.01, 100], both time constants in
#: [0.01, 100] s.
BOX = Box(np.full(5, 0.01), np.full(5, 100.0), -1.0)
#: A Ziegler-Nichols result whose box (gain range 0.01 to 100 x its PID magnitudes) is
#: `BOX`; its point is the box's centre.
ZN = TunedLoop(
    "bank",
    "aileron",
    Gains(kp=-1.0, ki=-1.0, kd=-1.0),
    RelayResult(True, -1.0, 1.0, 1.0, 1.0, ""),
    "Z-N",
)


class AnalyticPlant:
    """A stand-in simulator and surrogate whose bank error is constant over the flight with
    ``J = cost(z)``, ``z`` the bank gains' normalized point in `BOX`: the refinement's two
    stages see the same known function."""

    record_hz = 10.0
    departure = None

    def __init__(self, cost):
        self.cost = cost
        self.flights = 0

    def fly(
        self, state, gains, setpoints, duration_s, failure_time_s, step_hook=None, stop_when=None
    ):
        self.flights += 1
        error = math.sqrt(float(self.cost(BOX.point(gains["bank"])[None])[0]))
        t = np.arange(int(round(duration_s * self.record_hz)) + 1) / self.record_hz
        row = np.zeros(len(COLUMN_INDEX))
        row[COLUMN_INDEX["phi_deg"]] = setpoints["bank"] + error
        flown = t.size
        if stop_when is not None:
            for k in range(1, t.size):
                if stop_when(row):
                    flown = k + 1
                    break
        history = {
            "t_s": t[:flown],
            "phi_deg": np.full(flown, setpoints["bank"] + error),
            "beta_deg": np.full(flown, setpoints["yaw"]),
            "vc_kts": np.full(flown, setpoints["airspeed"]),
        }
        return Flight(history, "", flown < t.size)

    def costs(self, gains):
        z = np.array([BOX.point(Gains(*g)) for g in np.atleast_2d(gains["bank"])])
        return {"bank": self.cost(z)}

    def use_engine_cut(self, recorder):
        raise AssertionError("no engine fails in the analytic state")


def refine_options(**changes):
    options = {
        "tolerance_rms": {"bank": 1.0, "yaw": 2.0, "airspeed": 5.0},
        "starts": 10,
        "seed": 7,
        "warm_start": False,
        "gain_range": {"min": 0.01, "max": 100.0},
        "time_constant_s": {"min": 0.01, "max": 100.0},
        "bound_margin": 0.02,
        "widen_factor": 2.0,
        "max_widenings": 0,
        "fallback": {
            "full_authority_error": {"bank": 10.0, "yaw": 5.0, "airspeed": 10.0},
            "integral_time_s": 2.0,
            "derivative_time_s": 1.0,
        },
        "abandon_factor": 10.0,
        "surrogate": {
            "dt_s": 1.0 / 60.0,
            "screen_points": 256,
            "distinct": 0.1,
            "step": 0.1,
            "step_min": 0.0125,
            "max_passes": 12,
            "candidates": 3,
        },
        "polish": {
            "starts": 3,
            "step": 0.01,
            "step_min": 0.005,
            "decrease": 1e-4,
            "resolution": 0.0,
            "max_flights": 400,
        },
    }
    for key, value in changes.items():
        section, _, name = key.rpartition(".")
        (options[section] if section else options)[name] = value
    return RefineSettings.from_config(options)


def _refine(plant, **changes):
    setpoints = {"bank": BANK_SET_DEG, "yaw": 0.0, "airspeed": 140.0}
    case = Case("geometry/T", plant, STATE, SCENARIO, setpoints)
    tuned = {"bank": ZN, "yaw": TunedLoop("yaw", None, Gains(), None, "open")}
    tuned["airspeed"] = TunedLoop("airspeed", None, Gains(), None, "open")
    return refine_case(case, plant, tuned, {"aileron": 0.35}, refine_options(**changes))


def _bowl(centre, floor=0.0, scale=1.0):
    centre = np.asarray(centre)
    return lambda z: floor + scale * ((np.atleast_2d(z) - centre) ** 2).sum(axis=1)


def _response(g: Gains, omega: np.ndarray) -> np.ndarray:
    """The controller's frequency response, PID times lead-lag (an unused filter is 1)."""
    s = 1j * omega
    pid = g.kp + g.ki / s + g.kd * s
    return pid * ((g.c1 * s + g.c2) / (g.c3 * s + g.c4) if g.uses_lead_lag else 1.0)


def test_the_box_holds_the_controller_and_not_its_seven_numbers():
    """Seven gains hold two directions that change nothing (the four filter coefficients
    scaled alike; the filter's static gain against the PID's): every controller of one
    family maps to one point, and back to gains of the same frequency response."""
    omega = np.logspace(-2, 2, 9)
    g = Gains(kp=-0.4, ki=-0.2, kd=-0.05, c1=2.0, c2=3.0, c3=0.5, c4=4.0)
    same = [
        Gains(g.kp, g.ki, g.kd, *(7.0 * c for c in (g.c1, g.c2, g.c3, g.c4))),
        Gains(2.0 * g.kp, 2.0 * g.ki, 2.0 * g.kd, g.c1 / 2.0, g.c2 / 2.0, g.c3, g.c4),
    ]
    z = BOX.point(g)
    assert z.shape == (5,)
    for other in same:
        np.testing.assert_allclose(_response(other, omega), _response(g, omega), rtol=1e-12)
        np.testing.assert_allclose(BOX.point(other), z, rtol=1e-12, atol=1e-15)
    back = BOX.gains(z)
    assert (back.c2, back.c4) == (1.0, 1.0)
    np.testing.assert_allclose(_response(back, omega), _response(g, omega), rtol=1e-12)
    # PID alone: the identity filter, in the middle of the time constants' range
    assert BOX.point(Gains(kp=-1.0, ki=-1.0, kd=-1.0)) == pytest.approx([0.5] * 5)
    wide = BOX.widened(np.array([True] + [False] * 4), 2.0)
    assert wide.upper[0] == 200.0 and np.array_equal(wide.upper[1:], BOX.upper[1:])


def test_bounds_come_from_ziegler_nichols_or_the_effector_authority():
    relay = RelayResult(True, -1.0, 0.02, 3.0, 1.0, "")
    zn = TunedLoop("bank", "aileron", Gains(-0.012, -0.008, -0.0045), relay, "Z-N")
    box = initial_box(zn, {"aileron": 0.35}, refine_options())
    assert box.sign == -1.0
    np.testing.assert_allclose(box.upper[:3], [1.2, 0.8, 0.45])
    np.testing.assert_allclose(box.lower[:3], [1.2e-4, 8e-5, 4.5e-5])
    np.testing.assert_allclose([box.lower[3:], box.upper[3:]], [[0.01] * 2, [100.0] * 2])
    untuned = TunedLoop("bank", "rudder", Gains(), RelayResult(False, 1.0, 0, 0, 0, ""), "open")
    box = initial_box(untuned, {"rudder": 0.35}, refine_options())
    # the gain that commands the whole 0.35 rad at a 10 deg error; Ti 2 s, Td 1 s
    np.testing.assert_allclose(box.upper[:3], 100.0 * np.array([0.035, 0.0175, 0.035]))
    assert box.sign == 1.0  # rudder to bank: the physical sign (EXPECTED_SIGN)


OPTIMUM_Z = np.array([0.3, 0.6, 0.2, 0.65, 0.55])


def test_refinement_converges_on_a_known_interior_optimum():
    """J = 2 + 100 |z - z*|^2 in the normalized box: the refinement ends converged within one
    poll step of z* and reports J to within the resolution of that step."""
    plant = AnalyticPlant(_bowl(OPTIMUM_Z, floor=2.0, scale=100.0))
    refined = _refine(plant)
    bank = refined.loops["bank"]
    assert bank.refined and bank.converged and "converged" in bank.stop_reason
    assert np.abs(BOX.point(refined.gains["bank"]) - OPTIMUM_Z).max() <= 0.005 + 1e-9
    assert refined.j_opt == pytest.approx(2.0, abs=100 * 5 * 0.005**2)
    assert bank.starts == 10 + 1 and bank.evaluations > 10


def test_an_optimum_past_an_upper_bound_widens_it_and_converges_inside():
    """J = 100 |z - z*|^2 with z*'s K_p at 1.04 of the box (K_p = 145, past the upper bound
    100): without widening the search ends on the bound; widened once by 2 (to 200) it
    converges at z*, its K_p within a poll step (0.005, a ratio of 1.05)."""
    beyond = OPTIMUM_Z.copy()
    beyond[0] = 1.04
    kp_star = BOX.values(beyond)[0]
    on_bound = _refine(AnalyticPlant(_bowl(beyond, scale=100.0)))
    assert on_bound.loops["bank"].widenings == 0
    assert abs(on_bound.gains["bank"].kp) == pytest.approx(BOX.upper[0], rel=1e-9)
    widened = _refine(AnalyticPlant(_bowl(beyond, scale=100.0)), max_widenings=1)
    bank = widened.loops["bank"]
    assert bank.widenings == 1 and bank.converged
    assert abs(widened.gains["bank"].kp) == pytest.approx(kp_star, rel=0.05)
    assert np.abs(BOX.point(widened.gains["bank"])[1:] - OPTIMUM_Z[1:]).max() <= 0.005 + 1e-9


def two_minima(z):
    """A broad basin of floor 40 around (0.45, 0.45) in the first two coordinates, holding the
    Ziegler-Nichols point (0.5, 0.5), and a narrow one of floor 0 around (0.85, 0.85), 8 %
    of the box's area; the other three coordinates have their minimum at 0.5."""
    z = np.atleast_2d(z)
    rest = 10.0 * ((z[:, 2:] - 0.5) ** 2).sum(axis=1)
    broad = 40.0 + 100.0 * ((z[:, :2] - 0.45) ** 2).sum(axis=1)
    narrow = 4000.0 * ((z[:, :2] - 0.85) ** 2).sum(axis=1)
    return np.minimum(broad, narrow) + rest


def test_a_budget_stop_ends_in_the_broad_basin_and_the_refinement_does_not():
    """From the Ziegler-Nichols point a local search on a budget (30 evaluations, as a
    start of a budget-limited multi-start is) ends in the broad basin, unconverged; the
    refinement screens the box on the surrogate, finds the narrow one and converges there."""
    zn_point = BOX.point(ZN.gains)

    def cost(z, above):
        return float(two_minima(z)[0])

    budget = pattern_search(cost, zn_point, cost(zn_point, 0), 0.05, 0.005, lambda j: 0.0, 30)
    assert not budget.converged and budget.j >= 40.0
    assert np.abs(budget.z[:2] - 0.45).max() < 0.1
    refined = _refine(AnalyticPlant(two_minima))
    assert refined.loops["bank"].converged
    assert refined.j_opt < 1.0
    assert np.abs(BOX.point(refined.gains["bank"])[:2] - 0.85).max() <= 0.005 + 1e-9


class MisleadingPlant(AnalyticPlant):
    """An analytic plant whose surrogate is not its simulator: ``surrogate(z)`` ranks the
    box, ``cost(z)`` decides."""

    def __init__(self, cost, surrogate):
        super().__init__(cost)
        self.surrogate = surrogate

    def costs(self, gains):
        z = np.array([BOX.point(Gains(*g)) for g in np.atleast_2d(gains["bank"])])
        return {"bank": self.surrogate(z)}


A, B = np.full(5, 0.2), np.full(5, 0.8)
#: B's basin in the simulator, 0.075 from the surrogate's optimum there
B_TRUE = B + np.array([0.075, 0, 0, 0, 0])


def _basins(z):
    """The simulator: a basin of floor 10 at A, one of floor 0 at `B_TRUE`; at the
    surrogate's two optima it flies J 10 (A) and 11.25 (B), at any other point at least
    0.1 from A (the candidates' spacing) and outside B's basin, 20 or more."""
    z = np.atleast_2d(z)
    return np.minimum(
        10.0 + 1000.0 * ((z - A) ** 2).sum(axis=1), 2000.0 * ((z - B_TRUE) ** 2).sum(axis=1)
    )


def _surrogate_basins(z):
    z = np.atleast_2d(z)
    return np.minimum(10.0 * ((z - A) ** 2).sum(axis=1), 0.01 + 10.0 * ((z - B) ** 2).sum(axis=1))


def test_the_jsbsim_stage_polishes_several_starts_where_the_surrogate_misranks():
    """The surrogate ranks A first and the simulator flies A better at the candidates, but
    B's basin is the lower one: polishing only the best point flown ends at A's floor, 10;
    screening three starts finds B's, 0, and converges there."""
    plant = MisleadingPlant(_basins, _surrogate_basins)
    options = {"surrogate.candidates": 10}
    one = _refine(plant, **options, **{"polish.starts": 1})
    three = _refine(MisleadingPlant(_basins, _surrogate_basins), **options)
    assert one.loops["bank"].converged and one.j_opt == pytest.approx(10.0, abs=0.05)
    assert three.loops["bank"].converged and three.j_opt < 0.05
    assert np.abs(BOX.point(three.gains["bank"]) - B_TRUE).max() <= 0.01
    assert sum("start " in line for line in three.loops["bank"].log) == 3


def test_the_account_says_what_one_polished_start_gives_and_costs():
    """The misranked basins again: the three-start run's record of its first start is the
    one-start run, flight for flight and J to the bit, and names the later start the result
    came from; its flights split into candidates, the first start and the later ones."""
    options = {"surrogate.candidates": 10}
    one = _refine(MisleadingPlant(_basins, _surrogate_basins), **options, **{"polish.starts": 1})
    three = _refine(MisleadingPlant(_basins, _surrogate_basins), **options)
    single, several = one.loops["bank"], three.loops["bank"]
    assert several.first_start_j == one.j_opt and single.first_start_j == one.j_opt
    assert several.candidate_flights == single.candidate_flights > 0
    assert several.candidate_flights + several.first_start_flights == single.evaluations
    assert single.result_start == 1 and several.result_start > 1
    assert several.evaluations > single.evaluations
    assert three.j_opt < several.first_start_j


def test_a_budget_spent_on_a_later_start_leaves_the_certified_optimum():
    """J = 2 + 100 |z - z*|^2: the surrogate's optimum, the best start, is polished first to
    the last step and certified; the Ziegler-Nichols start (J 18.5), still descending into
    the same basin when the flights run out, is counted unfinished, and the loop stands
    converged at z*. A budget that runs out before the first start is certified leaves the
    loop unconverged."""
    bowl = _bowl(OPTIMUM_Z, floor=2.0, scale=100.0)
    ample = _refine(AnalyticPlant(bowl), **{"polish.max_flights": 400}).loops["bank"]
    assert ample.converged and ample.unfinished_starts == 0 and ample.evaluations < 400
    for budget in (50, 60):
        refined = _refine(AnalyticPlant(bowl), **{"polish.max_flights": budget})
        bank = refined.loops["bank"]
        assert bank.evaluations == budget and bank.converged and bank.unfinished_starts == 1
        assert "converged" in bank.stop_reason and refined.j_opt == pytest.approx(2.0)
        assert np.abs(BOX.point(refined.gains["bank"]) - OPTIMUM_Z).max() <= 0.005 + 1e-9
        assert any("1 of 2 starts not finished" in line for line in bank.log)
    short = _refine(AnalyticPlant(bowl), **{"polish.max_flights": 40}).loops["bank"]
    assert not short.converged and short.unfinished_starts == 2
    assert "budget" in short.stop_reason


def test_a_budget_spent_below_the_certified_optimum_keeps_the_lower_point_unconverged():
    """`_basins`: the first start certifies A's floor, 10; the second descends into B's basin
    and is below 10 when the flights run out: the result is that lower point, unconverged."""
    plant = MisleadingPlant(_basins, _surrogate_basins)
    refined = _refine(plant, **{"surrogate.candidates": 10, "polish.max_flights": 60})
    bank = refined.loops["bank"]
    assert not bank.converged and bank.unfinished_starts == 2 and "budget" in bank.stop_reason
    assert refined.j_opt < 1.0
    assert any("the result is the lowest point flown" in line for line in bank.log)


def test_the_refinement_is_reproducible_to_the_bit_and_depends_on_the_seed():
    runs = [_refine(AnalyticPlant(_bowl(OPTIMUM_Z, 2.0, 100.0)), seed=s) for s in (7, 7, 8)]
    first, again, other = ([r.loops["bank"].log, r.gains["bank"].as_dict()] for r in runs)
    assert first == again
    assert first[0] != other[0]


def test_every_refined_row_records_its_convergence_margin_and_both_flights_departures():
    refined = _refine(AnalyticPlant(_bowl(OPTIMUM_Z, floor=2.0, scale=100.0)))
    tuned = {"bank": ZN, "yaw": TunedLoop("yaw", None, Gains(), None, "open")}
    tuned["airspeed"] = TunedLoop("airspeed", None, Gains(), None, "open")
    margins = {"bank": GainMargin(2.5, 6.0, 9)}
    rows = gains_table(tuned, refined, {"bank": 1, "yaw": 2, "airspeed": 5}, margins)
    rows = {r["loop"]: r for r in rows}
    bank = rows["bank"]
    assert (bank["gain_margin_up_db"], bank["gain_margin_down_db"], bank["margin_flights"]) == (
        2.5,
        6.0,
        9,
    )
    assert math.isnan(rows["yaw"]["gain_margin_up_db"]) and rows["yaw"]["margin_flights"] == 0
    assert bank["refined"] and bank["converged"] and bank["stop_reason"].startswith("converged")
    assert bank["poll_step"] == pytest.approx(0.005)
    for row in rows.values():
        for suffix in ("_zn", ""):
            assert row[f"departed{suffix}"] is False
            assert math.isnan(row[f"departure_time{suffix}_s"])
            assert row[f"departure_reason{suffix}"] == ""


# -- the real aircraft -------------------------------------------------------------------


def _study_refine(base_config, baseline, linear_model, state, **changes):
    from msda.flight.loops import authorities
    from msda.tuning.relay import RelaySettings, tune_case

    config = copy.deepcopy(base_config)
    config["tuning"]["refine"].update(changes)
    case, surrogate = study_surrogate(
        config, baseline, linear_model, state, config["tuning"]["refine"]["surrogate"]["dt_s"]
    )
    tuned = tune_case(case, RelaySettings.from_config(config["tuning"]))
    refine = RefineSettings.from_config(config["tuning"]["refine"])
    assert case.key == f"baseline/{state}"
    return refine_case(case, surrogate, tuned, authorities(control_limits(config)), refine)


@pytest.fixture(scope="module")
def thrust_bank(base_config, baseline, linear_model):
    """S6, bank on differential thrust alone (ailerons and rudder failed): Ziegler-Nichols
    from the thrust relay rolls the King Air over (RMS bank error over the window about
    90 deg), so the refinement has real work; twice."""
    return [_study_refine(base_config, baseline, linear_model, "S6") for _ in range(2)]


def test_refinement_lowers_a_poor_ziegler_nichols_j_a_thousandfold_and_converges(thrust_bank):
    refined, _ = thrust_bank
    bank = refined.loops["bank"]
    assert bank.rms_zn > 45.0  # Ziegler-Nichols: rolled over
    assert bank.refined and bank.converged and refined.j_opt < refined.j_zn / 1000.0
    assert bank.starts >= 10 and bank.log
    assert not refined.final_flight.departed


def test_refinement_is_reproducible_to_the_bit(thrust_bank):
    first, again = thrust_bank
    assert first.j_opt == again.j_opt
    assert {k: g.as_dict() for k, g in first.gains.items()} == {
        k: g.as_dict() for k, g in again.gains.items()
    }


def test_a_case_that_cannot_be_controlled_ends_quickly_with_its_reason(
    base_config, baseline, linear_model
):
    started = time.perf_counter()
    refined = _study_refine(base_config, baseline, linear_model, "S7")
    assert time.perf_counter() - started < 5.0  # the relay runs and one flight, no search
    assert "no effector" in refined.note
    assert not any(account.refined for account in refined.loops.values())
    assert all(account.evaluations == 0 for account in refined.loops.values())
    assert refined.zn_flight.departed and refined.zn_flight.departure_time_s > 0.0


def test_tuned_baseline_holds_bank_and_airspeed_in_state_n(base_config, baseline, linear_model):
    from msda.flight.metrics import window_rms

    refined = _study_refine(base_config, baseline, linear_model, "N")
    case, _ = study_surrogate(base_config, baseline, linear_model, "N")
    h = case.fly(refined.gains).history
    window = (h["t_s"] >= 40.0) & (h["t_s"] <= 60.0)
    assert np.abs(h["phi_deg"][window] - 30.0).max() <= 2.0
    assert np.abs(h["vc_kts"][window] - 140.0).max() <= 5.0
    # within tolerance already, so Ziegler-Nichols is kept and the account says so
    assert all(a.note.startswith("kept") for a in refined.loops.values() if a.loop != "yaw")
    assert (
        window_rms(h, "phi_deg", 30.0, (40.0, 60.0))
        <= base_config["tuning"]["refine"]["tolerance_rms"]["bank"]
    )
