"""The flight checks against public King Air 200 figures at 12,500 lb (docs/calibration.md):
the 1-g stall speed, the static minimum control speed and the climb rates, at the bars of
issue 12 (VS within 5 % of 102 KCAS, VMCA within 10 % of 91 KCAS, climb rates within 10 % of
2,450 and 740 ft/min). Nothing is tuned to them; a bar the model misses is an expected
failure that names its cause. The solvers behind them are checked against the trim where
both apply and against the definitions they implement."""

import math

import pytest
from conftest import control_limits, governor, load_airframe

from msda.flight.trim import straight_climb, trim
from msda.qualities.flying_qualities import Checks, cg_shift_ft
from msda.qualities.stall_speed import stall
from msda.qualities.steady import Engines, SteadyFlight
from msda.qualities.vmca import vmca

CLIMB = ("udot", "vdot", "wdot", "pdot", "qdot", "rdot")
START = {"alpha": 0.09, "beta": 0.0, "gamma": 0.09, "elevator": 0.0, "aileron": 0.0, "rudder": 0.0}


@pytest.fixture(scope="module")
def fdm(airframe_root):
    return load_airframe(airframe_root)


@pytest.fixture(scope="module")
def checks(base_config):
    return Checks.from_config(base_config["checks"], base_config["aircraft"])


@pytest.fixture(scope="module")
def stalled(fdm, base_config, checks):
    return stall(
        fdm,
        governor(base_config),
        checks.weight_lb,
        checks.stall_altitude_ft,
        checks.stall_throttle,
    )


@pytest.fixture(scope="module")
def aft_cg_shift(baseline_model, checks):
    return cg_shift_ft(
        baseline_model.geometry, baseline_model.derivatives["cg_x_ft"], checks.vmca_cg_mac_fraction
    )


def _climb(fdm, base_config, engines) -> float:
    c = base_config["checks"]["climb"]
    with SteadyFlight(fdm, governor(base_config), c["altitude_ft"], engines) as flight:
        point = flight.solve({"airspeed_kcas": c["airspeed_kcas"], "phi": 0.0}, START, CLIMB)
    assert point.converged
    return point.climb_rate_fpm


@pytest.mark.parametrize("failed", [None, "left"])
def test_steady_flight_is_the_trim_where_the_trim_applies(fdm, base_config, failed):
    """A second method: at VYSE both engines, or the left one windmilling, hold the governed
    rpm, so the trim (rpm held, blade balanced) and the steady solve (propellers settled
    under the governor first) describe the same equilibrium."""
    c = base_config["checks"]["climb"]
    gov = governor(base_config)
    tr = trim(fdm, straight_climb(c["airspeed_kcas"], c["altitude_ft"], 1.0, failed), gov)
    with SteadyFlight(fdm, gov, c["altitude_ft"], Engines((1.0, 1.0), failed)) as flight:
        point = flight.solve({"airspeed_kcas": c["airspeed_kcas"], "phi": 0.0}, START, CLIMB)
    assert tr.converged and point.converged
    assert point.climb_rate_fpm == pytest.approx(tr.climb_rate_fpm, abs=0.5)  # measured 0.02
    assert math.degrees(point.values["alpha"]) == pytest.approx(tr.alpha_deg, abs=1e-3)
    assert math.degrees(point.values["beta"]) == pytest.approx(tr.beta_deg, abs=1e-3)
    assert point.values["rudder"] == pytest.approx(tr.rudder_rad, abs=1e-4)


def test_a_feathered_propeller_gains_the_climb_its_windmilling_drag_costs(fdm, base_config):
    """Energy: feathering removes the windmilling propeller's drag D (JSBSim gives a feathered
    propeller, at rest, no thrust), which at airspeed V and weight W is worth D V / W of
    climb, less what the changed sideslip and rudder cost (within 20 %)."""
    c = base_config["checks"]["climb"]
    windmilling = _climb(fdm, base_config, Engines((1.0, 1.0), "left"))
    feathered = _climb(fdm, base_config, Engines((1.0, 1.0), "left", feathered=True))
    tr = trim(
        fdm,
        straight_climb(c["airspeed_kcas"], c["altitude_ft"], 1.0, "left"),
        governor(base_config),
    )
    drag_lb = -tr.thrust_lbs[0]
    energy = drag_lb * tr.true_airspeed_fps / fdm["inertia/weight-lbs"] * 60.0
    assert feathered - windmilling == pytest.approx(energy, rel=0.2)


def test_stall_speed_against_the_published_figure(stalled, base_config):
    """Within 5 % of the published 102 KCAS (the issue's target); the figure and residual
    are docs/calibration.md#stall-speed's, to their printed digits."""
    published = base_config["checks"]["stall"]["published_kcas"]
    print(f"VS {stalled.speed_kcas:.2f} KCAS against {published} ({stalled})")
    assert abs(stalled.speed_kcas / published - 1) <= 0.05
    assert stalled.speed_kcas == pytest.approx(100.5, abs=0.05)
    assert 100 * (stalled.speed_kcas / published - 1) == pytest.approx(-1.5, abs=0.05)


@pytest.mark.parametrize("ratio, steady", [(1.01, True), (0.99, False)])
def test_a_steady_idle_glide_exists_just_above_the_stall_speed_only(
    fdm, base_config, stalled, ratio, steady
):
    """The definition: VS is the lowest speed of steady 1-g flight. An idle glide (all six
    accelerations zero, climb angle free) converges 1 % above it and not 1 % below (the
    glide's lift, W cos(gamma), is within 0.4 % of the weight)."""
    with SteadyFlight(fdm, governor(base_config), 0.0, Engines((0.0, 0.0))) as flight:
        point = flight.solve(
            {"airspeed_kcas": ratio * stalled.speed_kcas, "phi": 0.0},
            {**START, "alpha": math.radians(stalled.alpha_deg - 1.0), "gamma": -0.1},
            CLIMB,
        )
    assert point.converged == steady
    if steady:
        assert math.degrees(point.values["alpha"]) < stalled.alpha_deg


@pytest.fixture(scope="module")
def minimum_control(fdm, base_config, checks, stalled, aft_cg_shift):
    from dataclasses import replace

    condition = replace(checks.vmca, cg_shift_ft=aft_cg_shift)
    limits = control_limits(base_config)
    return {
        side: vmca(fdm, governor(base_config), limits, side, condition, checks.vmca_search, stalled)
        for side in ("left", "right")
    }


def test_vmca_of_either_engine(minimum_control, base_config):
    """The critical engine's VMCA is the higher: with co-rotating clockwise propellers the
    p-factor moves both thrust lines right, so losing the left engine leaves the longer arm:
    the left engine is critical (FAA-H-8083-3, Airplane Flying Handbook, ch. 12). The
    figures are docs/calibration.md#minimum-control-speed's, to their printed digits."""
    left, right = minimum_control["left"], minimum_control["right"]
    published = base_config["checks"]["vmca"]["published_kcas"]
    print(f"VMCA left {left.speed_kcas:.2f}, right {right.speed_kcas:.2f} KCAS ({left})")
    assert left.converged and right.converged
    assert left.speed_kcas > right.speed_kcas
    assert left.speed_kcas == pytest.approx(107.7, abs=0.05)
    assert right.speed_kcas == pytest.approx(106.6, abs=0.05)
    assert 100 * (left.speed_kcas / published - 1) == pytest.approx(18.4, abs=0.05)
    # the balance reported is the controllable one at VMCA, within 0.01 kt of losing it
    assert left.limited_by == "rudder" and left.rudder_deg == pytest.approx(25.0, abs=0.05)
    assert right.rudder_deg == pytest.approx(-25.0, abs=0.05)
    assert left.bank_deg == pytest.approx(5.0) and right.bank_deg == pytest.approx(-5.0)


@pytest.mark.xfail(
    strict=True,
    reason="missed: at full deflection near VMCA the fin is close to its stall (the rudder "
    "takes 18 of the fin's 22 deg of local incidence), so the rudder's yawing moment is 24 % "
    "below linear (docs/calibration.md#minimum-control-speed)",
)
def test_vmca_within_ten_percent_of_the_published_figure(minimum_control, base_config):
    """The issue's target: the critical engine's VMCA within 10 % of the published 91 KCAS."""
    published = base_config["checks"]["vmca"]["published_kcas"]
    assert abs(minimum_control["left"].speed_kcas / published - 1) <= 0.10


@pytest.mark.parametrize("offset_kt, controllable", [(1.0, True), (-1.0, False)])
def test_vmca_is_where_the_rudder_runs_out(
    fdm, base_config, checks, minimum_control, aft_cg_shift, offset_kt, controllable
):
    """The definition, by a second solve: with the rudder free within its travel, the lateral
    balance at 5 deg of bank holds 1 kt above the left engine's VMCA and not 1 kt below."""
    v = minimum_control["left"]
    limits = control_limits(base_config)
    travel = {
        "rudder": tuple(math.radians(x) for x in limits.rudder_deg),
        "aileron": tuple(math.radians(x) for x in limits.aileron_deg),
    }
    with SteadyFlight(
        fdm, governor(base_config), 0.0, Engines((1.0, 1.0), "left"), checks.weight_lb, aft_cg_shift
    ) as flight:
        point = flight.solve(
            {
                "airspeed_kcas": v.speed_kcas + offset_kt,
                "phi": math.radians(v.bank_deg),
                "gamma": 0.0,
                "alpha": math.radians(v.alpha_deg),
            },
            {
                "beta": math.radians(v.beta_deg),
                "aileron": math.radians(v.aileron_deg),
                "rudder": math.radians(20.0),
                "elevator": math.radians(v.elevator_deg),
            },
            ("vdot", "pdot", "rdot", "qdot"),
            bounds=travel,
        )
    assert point.converged == controllable
    if not controllable:
        assert point.values["rudder"] == pytest.approx(math.radians(25.0))


#: The climb rates of docs/calibration.md#climb-rates (ft/min, residual percent).
CLIMB_RATES = {"both_engines": (2679.0, 9.3), "one_engine": (875.0, 18.3)}
CLIMB_ENGINES = {
    "both_engines": Engines((1.0, 1.0)),
    "one_engine": Engines((1.0, 1.0), "left", feathered=True),
}


@pytest.mark.parametrize("key", list(CLIMB_RATES))
def test_climb_rates_against_the_published_figures(fdm, base_config, key):
    """The sea-level climb at VYSE, to the printed figures; both engines within the issue's
    10 % of the published 2,450 ft/min (one engine: next test)."""
    published = base_config["checks"]["climb"]["published_fpm"][key]
    rate = _climb(fdm, base_config, CLIMB_ENGINES[key])
    residual = 100 * (rate / published - 1)
    print(f"climb {key}: {rate:.0f} ft/min against {published:.0f} ({residual:+.1f} %)")
    assert rate == pytest.approx(CLIMB_RATES[key][0], abs=0.5)
    assert residual == pytest.approx(CLIMB_RATES[key][1], abs=0.05)
    if key == "both_engines":
        assert abs(rate / published - 1) <= 0.10


@pytest.mark.xfail(
    strict=True,
    reason="missed: the drag residual (CD0 0.0241 against the published 0.0325 in cruise) and "
    "what the model leaves out (the propellers' slipstream); the feathered propeller has no "
    "drag in JSBSim (docs/calibration.md#climb-rates)",
)
def test_one_engine_climb_within_ten_percent_of_the_published_figure(fdm, base_config):
    published = base_config["checks"]["climb"]["published_fpm"]["one_engine"]
    rate = _climb(fdm, base_config, CLIMB_ENGINES["one_engine"])
    assert abs(rate / published - 1) <= 0.10


def test_the_aft_cg_lies_on_the_mac_as_configured(baseline_model, checks, aft_cg_shift):
    """The mass model's CG is near the forward end (about 19 % MAC); the configured aft
    limit lies about a foot behind it on this 5.85 ft MAC."""
    wing = baseline_model.geometry.wing
    leading_edge = wing.mac_quarter_chord_ft[0] - 0.25 * wing.mac_ft
    cg = baseline_model.derivatives["cg_x_ft"]
    assert (cg + aft_cg_shift - leading_edge) / wing.mac_ft == pytest.approx(
        checks.vmca_cg_mac_fraction
    )
    assert 0.15 < (cg - leading_edge) / wing.mac_ft < 0.25


@pytest.mark.parametrize("feathered", [False, True])
def test_a_dead_propeller_settles_where_it_absorbs_no_power(fdm, base_config, feathered):
    """At 95 KCAS the governor cannot hold a windmilling propeller at 2,000 rpm: it settles on
    the low-pitch stop at the lower rpm where its shaft power is zero (a steady rpm means no
    net torque), while the live one absorbs the engine's 850 hp at the governed rpm.
    Feathered, the propeller is at rest at the feather angle, without thrust."""
    from msda.aircraft import properties as prop
    from msda.units import HP_TO_FTLB_S

    gov = governor(base_config)
    v = {
        "airspeed_kcas": 95.0,
        "alpha": math.radians(8.0),
        "beta": 0.0,
        "phi": 0.0,
        "gamma": 0.0,
        "elevator": 0.0,
        "aileron": 0.0,
        "rudder": 0.0,
    }
    with SteadyFlight(fdm, gov, 0.0, Engines((1.0, 1.0), "left", feathered)) as flight:
        flight.settle(v)
        point = flight.point(v)
        dead_power = fdm[prop.engine_property(0, "propeller-power-ftlbps")]
        live_power = fdm[prop.engine_property(1, "propeller-power-ftlbps")]
    rated = base_config["aircraft"]["engines"]["power_shp"] * HP_TO_FTLB_S
    assert point.propeller_rpm[1] == pytest.approx(gov.rpm, abs=0.1)
    assert live_power == pytest.approx(rated, rel=1e-6)
    assert flight.governing == (1,)
    if feathered:
        assert point.propeller_rpm[0] == 0.0 and point.thrust_lbs[0] == 0.0
        assert point.blade_angle_deg[0] == pytest.approx(gov.feather_pitch_deg)
    else:
        assert point.blade_angle_deg[0] == pytest.approx(gov.low_pitch_stop_deg)
        assert 0.5 * gov.rpm < point.propeller_rpm[0] < gov.rpm - 50.0  # measured 1,806 rpm
        assert abs(dead_power) < 1e-3 * rated
        assert point.thrust_lbs[0] < 0.0  # windmilling drag
