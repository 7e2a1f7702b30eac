"""The large-sideslip aerodynamics as JSBSim flies them: the wind-axis drag JSBSim reports is
the component-by-component sum of the tables; at small sideslip the flight model's slopes,
the propellers' normal force included, are the linear derivatives at every alpha of the
tables; and each propeller's normal force follows its own engine."""

import math

import numpy as np
import pytest
from conftest import governor, load_airframe
from conftest import scenario as typed_scenario
from test_sideslip import table_alphas, value

from msda.aircraft import propeller_normal_force as pnf
from msda.aircraft import properties as prop
from msda.aircraft import sideslip
from msda.aircraft.propeller import PropellerDesign
from msda.flight import restart as R
from msda.flight import trim as T
from msda.flight import trim_result as TR
from msda.flight.restart import body_state, set_initial_state


@pytest.fixture(scope="module")
def fdm(airframe_root):
    return load_airframe(airframe_root)


@pytest.fixture(scope="module")
def turn(fdm, base_config):
    """The climbing turn's trim: both engines at full power, their propellers governed."""
    return T.trim(fdm, T.climbing_turn(typed_scenario(base_config)), governor(base_config))


def _set(fdm, vt_fps, alpha_deg, beta_deg):
    """The state at (alpha, beta), wings level, no rates, the surface trims at zero (the
    tables' rudder-neutral plane, no aileron side force); the engines as they were."""
    a, b = math.radians(alpha_deg), math.radians(beta_deg)
    set_initial_state(fdm, body_state(5000.0, vt_fps, a, b, 0.0, a, 0.0, 0.0, 0.0))
    for s in prop.SURFACES:
        fdm[prop.surface_trim(s)] = 0.0
    fdm.run_ic()


def _stability(fdm, with_external: bool):
    """Side force, roll and yaw coefficients in stability axes from JSBSim's body-axis aero
    (and, if asked, external) forces and moments about the CG."""
    a = fdm[prop.ALPHA_RAD]
    ca, sa = math.cos(a), math.sin(a)
    qs = fdm[prop.QBAR_PSF] * fdm[prop.WING_AREA_FT2]
    b = fdm[prop.WING_SPAN_FT]
    force = [fdm[p] for p in prop.BODY_AERO_FORCES]
    moment = [fdm[p] for p in prop.AERO_MOMENTS]
    if with_external:
        force = [f + fdm[p] for f, p in zip(force, prop.BODY_EXTERNAL_FORCES, strict=True)]
        moment = [m + fdm[p] for m, p in zip(moment, prop.EXTERNAL_MOMENTS, strict=True)]
    roll, _, yaw = moment
    return np.array(
        [force[1] / qs, (roll * ca + yaw * sa) / (qs * b), (yaw * ca - roll * sa) / (qs * b)]
    )


def test_wind_axis_drag_is_the_component_sum(fdm, turn, baseline_model):
    """forces/fwx-aero-lbs against q S times the polar's drag turned by the sideslip plus
    each component's drag along the flight path (airframe lattice, bodies' potential and
    viscous crossflow, fin), at a grid alpha and grid sideslips to 30 deg: to 1e-6."""
    m = baseline_model
    alpha = 4.0
    cd_polar = float(np.interp(alpha, m.polar["alpha_deg"], m.polar["CD"]))
    drags = []
    for beta in (0.0, 10.0, 16.0, 20.0, 24.0, 30.0):
        _set(fdm, turn.true_airspeed_fps, alpha, beta)
        qs = fdm[prop.QBAR_PSF] * fdm[prop.WING_AREA_FT2]
        parts = cd_polar * math.cos(math.radians(beta))
        for component in sideslip.AIRFRAME_COMPONENTS:
            loads = [
                value(m.alpha_beta, f"{component}_{c}", alpha_deg=alpha, beta_deg=beta)
                for c in sideslip.BODY
            ]
            parts += sideslip.wind_drag(np.array(loads), alpha, beta)
        loads = [
            value(m.fin, f"fin_{c}", alpha_deg=alpha, beta_deg=beta, rudder_deg=0.0)
            for c in sideslip.BODY
        ]
        parts += sideslip.wind_drag(np.array(loads), alpha, beta)
        drag = fdm[prop.WIND_AERO_FORCES[0]]
        assert drag == pytest.approx(qs * parts, rel=1e-6), beta
        drags.append(drag)
    assert np.all(np.diff(drags) > 0)  # drag grows with sideslip, as the components say


def test_flight_model_slopes_are_the_derivatives_propellers_included(
    fdm, turn, baseline_model, base_config
):
    """At every alpha of the tables, the slopes in sideslip of JSBSim's side force, roll and
    yaw (stability axes) are the derivatives table's: the aerodynamic ones alone, and with
    the external forces the propellers' normal force at full power added to the
    derivatives' propeller increments for the engines' state there; both within 1 %."""
    m = baseline_model
    d = m.derivatives
    R.apply_trim(fdm, turn)
    design = PropellerDesign.from_engines(base_config["aircraft"]["engines"])
    hubs = [p.hub_ft for p in m.geometry.propulsors]
    cg = (d["cg_x_ft"], 0.0, d["cg_z_ft"])
    step_deg = math.degrees(1e-3)
    for alpha in table_alphas(m):
        slopes = {}
        for with_external in (False, True):
            ends = []
            for beta in (step_deg, -step_deg):
                _set(fdm, turn.true_airspeed_fps, alpha, beta)
                ends.append(_stability(fdm, with_external))
            slopes[with_external] = (ends[0] - ends[1]) / 2e-3
        engines = tuple(fdm[prop.propeller_normal_force_slope(side)] for side in prop.ENGINE_SIDES)
        increments = pnf.increments(
            engines,
            hubs,
            cg,
            d["propeller_upwash_gradient"],
            design.diameter_ft,
            d["sref_ft2"],
            d["bref_ft"],
            d["cref_ft"],
            alpha,
        )
        for k, key in enumerate(("CYb", "Clb", "Cnb")):
            sweep = (
                d[key]
                if abs(alpha - d["alpha_ref_deg"]) < 1e-9
                else float(np.interp(alpha, m.alpha_sweep["alpha_deg"], m.alpha_sweep[key]))
            )
            assert slopes[False][k] == pytest.approx(sweep, rel=0.01), (alpha, key)
            expected = sweep + getattr(increments, key)
            assert slopes[True][k] == pytest.approx(expected, rel=0.01), (alpha, key, "propellers")
        assert min(engines) > 0.2  # full power: the inflow factor above 1


def test_each_propeller_follows_its_engine(fdm, base_config, baseline_model):
    """One engine inoperative, its propeller windmilling: each propeller's normal-force
    slope in JSBSim is Ribner's at that engine's own blade angle and thrust coefficient, the
    windmilling one's a third lower; and the external side force is -q S_p (sum of slopes)
    sin(beta)."""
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
        governor(base_config),
    )
    assert tr.converged
    R.apply_trim(fdm, tr)
    fdm.run_ic()
    design = PropellerDesign.from_engines(base_config["aircraft"]["engines"])
    slopes = {}
    for i, side in zip(prop.ENGINES, prop.ENGINE_SIDES, strict=True):
        tc = pnf.thrust_coefficient(
            fdm[prop.engine_property(i, "thrust-lbs")],
            fdm[prop.DENSITY_SLUG_FT3],
            fdm[prop.TRUE_AIRSPEED_FPS],
            design.diameter_ft,
        )
        assert fdm[prop.propeller_thrust_coefficient(side)] == pytest.approx(tc, rel=1e-9)
        expected = pnf.normal_force_slope(design, fdm[prop.engine_property(i, "blade-angle")], tc)
        slopes[side] = fdm[prop.propeller_normal_force_slope(side)]
        assert slopes[side] == pytest.approx(float(expected), rel=1e-9), side
    assert slopes["left"] < 0.7 * slopes["right"]
    assert slopes["left"] == pytest.approx(
        baseline_model.derivatives["propeller_normal_force_slope_windmilling"], rel=0.03
    )
    disk = math.pi / 4 * design.diameter_ft**2
    side_force = fdm[prop.BODY_EXTERNAL_FORCES[1]]
    beta = fdm[prop.BETA_RAD]
    assert side_force == pytest.approx(
        -fdm[prop.QBAR_PSF] * disk * sum(slopes.values()) * math.sin(beta), rel=1e-9, abs=1e-9
    )
