"""Trims of the generated JSBSim baseline model: they are steady, and the flight model's
derivatives are the lattice's (the proof that the frames are right)."""

import math
import time

import numpy as np
import pytest
from conftest import AIRFRAME_DT_S, AIRFRAME_NAME, governor, load_airframe, write_airframe
from conftest import scenario as typed_scenario

from msda.aircraft import jsbsim_model as jm
from msda.aircraft import properties as prop
from msda.flight import restart as R
from msda.flight import trim as T
from msda.flight import trim_result as TR
from msda.qualities import probes
from msda.units import G_FT_S2

NAME = AIRFRAME_NAME
DT = AIRFRAME_DT_S
#: The derivatives that must agree (the controls included): within 0.65 % of the derivatives
#: table and 0.45 % of the tables at the trim's alpha, docs/method.md's claim
#: (docs/method.md#jsbsim-model).
REQUIRED = (
    "CLa",
    "Cma",
    "CYb",
    "Clb",
    "Cnb",
    "Clp",
    "Cnr",
    "Cmq",
    "CLde",
    "Cmde",
    "Clda",
    "Cnda",
    "CYdr",
    "Cldr",
    "Cndr",
)


@pytest.fixture(scope="module")
def fdm(airframe_root):
    return load_airframe(airframe_root)


@pytest.fixture(scope="module")
def prop_governor(base_config):
    return governor(base_config)


@pytest.fixture(scope="module")
def turn(fdm, base_config, prop_governor):
    start = time.perf_counter()
    result = T.trim(fdm, T.climbing_turn(typed_scenario(base_config)), prop_governor)
    return result, time.perf_counter() - start


@pytest.fixture(scope="module")
def scenario(base_config):
    return base_config["scenario"]


def fly(fdm, seconds, props):
    out = np.empty((int(round(seconds / DT)), len(props)))
    for k in range(out.shape[0]):
        fdm.run()
        out[k] = [fdm[p] for p in props]
    return dict(zip(props, out.T, strict=True))


def test_run_ic_evaluates_the_accelerations_of_the_state(fdm):
    """The trim's premise: after run_ic (dt = 0) the accelerations are those of the state
    set, the same as a step with the equations of motion frozen."""
    fdm["ic/h-sl-ft"], fdm["ic/vc-kts"], fdm["ic/alpha-deg"], fdm["ic/phi-deg"] = (
        5000.0,
        140.0,
        6.0,
        10.0,
    )
    fdm["ic/q-rad_sec"] = 0.05
    R.settle_alphadot(fdm)
    at_ic = [fdm[a] for a in prop.ACCELERATIONS]
    assert max(abs(a) for a in at_ic) > 0.01  # not a trimmed state
    with R.frozen(fdm):
        fdm.run()
        frozen = [fdm[a] for a in prop.ACCELERATIONS]
    np.testing.assert_allclose(frozen, at_ic, rtol=1e-9, atol=1e-12)
    fdm["ic/q-rad_sec"] = 0.0


def test_climbing_turn_trim_is_converged_and_steady(turn, airframe_root, scenario):
    tr, elapsed = turn
    assert tr.converged and elapsed < 2.0
    assert tr.linear_residual_ft_s2 < 1e-5 and tr.angular_residual_rad_s2 < 1e-6
    assert tr.phi_deg == pytest.approx(scenario["bank_deg"]) and tr.beta_deg == 0.0
    assert tr.throttle == (1.0, 1.0)
    assert tr.airspeed_kcas == pytest.approx(scenario["airspeed_kcas"], abs=1e-6)
    assert tr.extra["jsbsim_gamma_deg"] == pytest.approx(tr.gamma_deg, abs=1e-9)
    assert tr.extra["jsbsim_theta_deg"] == pytest.approx(tr.theta_deg, abs=1e-9)
    # docs/method.md's figure for the study's start (#flight-scenario), to its digits
    assert tr.climb_rate_fpm == pytest.approx(2541.0, abs=0.5)
    # the turn rate a coordinated turn needs, near g tan(phi) / V
    g = G_FT_S2
    assert tr.turn_rate_rad_s == pytest.approx(
        g * math.tan(math.radians(30)) / tr.true_airspeed_fps, rel=0.03
    )
    assert all(r == pytest.approx(2000.0, abs=0.01) for r in tr.propeller_rpm)

    fresh = load_airframe(airframe_root)  # a new FDM: apply_trim spins the propellers up itself
    R.apply_trim(fresh, tr)
    props = [
        "attitude/phi-deg",
        "velocities/vc-kts",
        "velocities/h-dot-fps",
        "aero/beta-deg",
        prop.engine_property(0, "propeller-rpm"),
    ]
    h = fly(fresh, 10.0, props)
    assert np.max(np.abs(h["attitude/phi-deg"] - tr.phi_deg)) < 1.0
    assert np.max(np.abs(h["velocities/vc-kts"] - tr.airspeed_kcas)) < 1.0
    assert (
        np.max(np.abs(h["velocities/h-dot-fps"] * 60 - tr.climb_rate_fpm))
        < 0.05 * tr.climb_rate_fpm
    )
    assert np.max(np.abs(h["aero/beta-deg"])) < 0.1
    assert np.max(np.abs(h[prop.engine_property(0, "propeller-rpm")] - 2000.0)) < 0.1


def test_restart_from_trim_is_repeatable_and_the_trim_file_round_trips(turn, fdm, tmp_path):
    tr, _ = turn
    path = TR.write_trim(tr, tmp_path / "trim.json")
    back = TR.read_trim(path)
    assert back == tr
    props = ["attitude/phi-deg", "velocities/vc-kts", "position/h-sl-ft", "velocities/r-rad_sec"]
    R.apply_trim(fdm, tr)
    first = fly(fdm, 5.0, props)
    R.apply_trim(fdm, back)
    second = fly(fdm, 5.0, props)
    for p in props:
        np.testing.assert_array_equal(first[p], second[p])


def test_level_cruise_holds_altitude_and_speed_for_30_s(fdm, scenario, prop_governor):
    tr = T.trim(
        fdm, T.level_cruise(scenario["altitude_ft"], scenario["airspeed_kcas"]), prop_governor
    )
    assert tr.converged and tr.gamma_deg == 0.0 and 0.1 < tr.throttle[0] < 0.6
    R.apply_trim(fdm, tr)
    h = fly(fdm, 30.0, ["position/h-sl-ft", "velocities/vc-kts", "attitude/phi-deg"])
    assert np.max(np.abs(h["position/h-sl-ft"] - 5000.0)) < 2.0
    assert np.max(np.abs(h["velocities/vc-kts"] - 140.0)) < 0.1
    assert np.max(np.abs(h["attitude/phi-deg"])) < 0.1


#: The rudder's derivatives, which the fin's table carries at every alpha: in stability axes
#: Cldr moves by Cndr sin(alpha), 1.7 % over the trim's 0.2 deg from the reference alpha.
RUDDER = ("CYdr", "Cldr", "Cndr")


def _lattice_at(baseline_model, alpha_deg):
    tables = jm.lateral_tables(baseline_model.derivatives, baseline_model.alpha_sweep)
    sweep = baseline_model.alpha_sweep  # rising alpha
    tables |= {k: (sweep["alpha_deg"], sweep[k]) for k in RUDDER}
    return {
        k: float(np.interp(alpha_deg, *tables[k])) if k in tables else baseline_model.derivatives[k]
        for k in baseline_model.derivatives
    }


def test_flight_model_derivatives_equal_the_lattice(turn, fdm, baseline_model):
    """JSBSim's own aero forces and moments about the climbing-turn trim, differenced and
    turned into stability axes, give the aero stage's derivatives, docs/method.md's claim: within
    0.65 % of the derivatives table (at the reference alpha, 0.22 deg from the trim's; measured
    worst Cl_beta -0.61 %, which follows alpha) and within 0.45 % of the tables at the trim's
    alpha (measured worst CY_beta +0.44 %: the (alpha, beta) table's first beta interval)."""
    tr, _ = turn
    R.apply_trim(fdm, tr)
    d = probes.stability_derivatives(fdm, tr)
    assert d["alpha_deg"] == pytest.approx(tr.alpha_deg)
    assert abs(tr.alpha_deg - baseline_model.derivatives["alpha_ref_deg"]) < 0.5
    local = _lattice_at(baseline_model, d["alpha_deg"])
    for key in REQUIRED:
        expected = (local if key in RUDDER else baseline_model.derivatives)[key]
        assert d[key] == pytest.approx(expected, rel=0.0065), key
    for key in (
        "CYb",
        "Clb",
        "Cnb",
        "CYp",
        "Clp",
        "Cnp",
        "CYr",
        "Clr",
        "Cnr",
        "CLq",
        "Cmq",
        "CYda",
        *RUDDER,
        "Cma",
        "CLa",
    ):
        assert d[key] == pytest.approx(local[key], rel=0.0045), key


def test_body_axis_moments_would_move_cn_beta_by_twenty_percent(
    turn, baseline_model, base_config, tmp_path
):
    """The same aircraft with its roll and yaw axes declared in body axes: the derivative
    test above catches it (Cn_beta off by ~20 % at 4.7 deg)."""
    body_axes = write_airframe(baseline_model, base_config, tmp_path)
    path = body_axes / "aircraft" / NAME / f"{NAME}.xml"
    text = path.read_text()
    for axis in ("ROLL", "PITCH", "YAW"):
        text = text.replace(
            f'<axis name="{axis}" frame="STABILITY">', f'<axis name="{axis}" frame="BODY">'
        )
    path.write_text(text)
    wrong = load_airframe(body_axes)
    R.apply_trim(wrong, turn[0])
    d = probes.stability_derivatives(wrong, turn[0])
    assert d["Cnb"] / baseline_model.derivatives["Cnb"] - 1 > 0.15
    assert abs(d["Clp"] / baseline_model.derivatives["Clp"] - 1) < 0.02  # roll damping barely moves


def test_engine_out_climb_is_trimmed_with_the_rudder_toward_the_live_engine(fdm, base_config):
    """One engine inoperative at the published VYSE (config ``checks.climb``: 122 KCAS, sea
    level), wings level: the dead propeller windmills (negative thrust) and the rudder pushes
    the nose toward the live right engine. The climb rates against the published ones are
    in tests/test_checks.py."""
    c = base_config["checks"]["climb"]
    tr = T.trim(
        fdm,
        T.straight_climb(c["airspeed_kcas"], c["altitude_ft"], 1.0, "left"),
        governor(base_config),
    )
    assert tr.converged
    assert tr.thrust_lbs[0] < 0 < tr.thrust_lbs[1]
    assert tr.rudder_rad > 0  # rudder pushes the nose towards the live (right) engine
    assert abs(tr.phi_deg) == 0.0


def test_windmilling_drag_lies_between_feathered_and_stopped(fdm, baseline_model, prop_governor):
    tr = T.trim(
        fdm,
        TR.TrimCondition(
            5000.0,
            140.0,
            bank_deg=0.0,
            throttle=1.0,
            gamma_deg=None,
            beta_deg=None,
            failed_engine="left",
        ),
        prop_governor,
    )
    assert tr.converged
    qbar = 0.5 * fdm["atmosphere/rho-slugs_ft3"] * tr.true_airspeed_fps**2
    drag = -tr.thrust_lbs[0]
    d = baseline_model.derivatives
    assert (
        qbar * d["propeller_drag_area_feathered_ft2"]
        < drag
        < qbar * d["propeller_drag_area_stopped_ft2"]
    )
    assert tr.propeller_rpm[0] == pytest.approx(2000.0, abs=0.01)  # governed while windmilling
    assert drag == pytest.approx(51.0, abs=0.5)  # docs/method.md's figure at 140 KCAS, 5,000 ft


def test_flight_path_helpers():
    alpha, beta, phi, gamma = 0.08, 0.02, math.radians(30), math.radians(9)
    theta = T.theta_from_flight_path(alpha, beta, phi, gamma)
    a = math.cos(alpha) * math.cos(beta)
    b = math.sin(phi) * math.sin(beta) + math.cos(phi) * math.sin(alpha) * math.cos(beta)
    assert a * math.sin(theta) - b * math.cos(theta) == pytest.approx(math.sin(gamma), abs=1e-14)
    p, q, r = T.turn_body_rates(theta, phi, 0.07)
    assert math.sqrt(p * p + q * q + r * r) == pytest.approx(0.07)
    with pytest.raises(ValueError):
        TR.TrimCondition(5000.0, 140.0, bank_deg=30.0, beta_deg=None).unknowns()
