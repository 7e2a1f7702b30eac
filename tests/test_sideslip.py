"""The static forces at large sideslip (msda.aircraft.sideslip, fin, crossflow, stall): at
small angles the tables are the linear derivatives at every alpha; each piece against a
limit, a classical result or a second method (the lattice itself, simple sweep theory,
slender-body theory)."""

import math

import numpy as np
import pytest

from msda.aircraft import sideslip
from msda.aircraft.crossflow import (
    ViscousCrossflow,
    finite_length_factor,
    potential_shape,
    side_area_ft2,
)
from msda.aircraft.fin import (
    FinLattice,
    FinLiftCurve,
    fin_loads,
    fuselage_sidewash,
    helmbold_lift_slope,
    stall_beta_deg,
)
from msda.aircraft.geometry import Body, Planform
from msda.aircraft.stall_blend import blend_for_peak, stall_curves

STABILITY = sideslip.STABILITY_COLUMNS
#: The table's slopes at zero against the derivatives: the issue's requirement.
SLOPE_TOLERANCE = 0.01


def at(table, **where):
    """The rows of a long-form table where every named column has the given value."""
    keep = np.ones(len(table["alpha_deg"]), bool)
    for key, value in where.items():
        keep &= np.abs(np.asarray(table[key]) - value) < 1e-9
    return keep


def value(table, column, **where):
    keep = at(table, **where)
    assert keep.sum() == 1, where
    return float(np.asarray(table[column])[keep][0])


def table_alphas(model):
    return np.unique(model.alpha_beta["alpha_deg"])


def sweep_value(model, key, alpha):
    """The derivative at ``alpha``: the reference one there, else the lattice's sweep."""
    d = model.derivatives
    if abs(alpha - d["alpha_ref_deg"]) < 1e-9:
        return d[key]
    sweep = model.alpha_sweep
    index = int(np.argmin(np.abs(sweep["alpha_deg"] - alpha)))
    assert abs(sweep["alpha_deg"][index] - alpha) < 1e-9
    return float(sweep[key][index])


def total(model, column, alpha, beta, rudder=0.0):
    """The airframe's and the fin's entries of one STABILITY column, summed."""
    return value(model.alpha_beta, column, alpha_deg=alpha, beta_deg=beta) + value(
        model.fin, column, alpha_deg=alpha, beta_deg=beta, rudder_deg=rudder
    )


# ----------------------------------------------------------------- the small-angle limit


def test_sideslip_slopes_are_the_linear_derivatives_at_every_alpha(baseline_model, base_config):
    """JSBSim interpolates linearly, so the slope at zero is the secant over the first
    step of the grid: CY, Cl, Cn (stability axes) within 1 % of the derivatives table at
    every alpha of the table."""
    step = base_config["aero"]["beta_deg"][1]
    for alpha in table_alphas(baseline_model):
        for column, key in (("CY", "CYb"), ("Cl_s", "Clb"), ("Cn_s", "Cnb")):
            slope = (
                total(baseline_model, column, alpha, step)
                - total(baseline_model, column, alpha, -step)
            ) / (2.0 * math.radians(step))
            expected = sweep_value(baseline_model, key, alpha)
            assert slope == pytest.approx(expected, rel=SLOPE_TOLERANCE), (alpha, key)


def test_rudder_slopes_are_the_rudder_derivatives_at_every_alpha(baseline_model, base_config):
    step = base_config["aero"]["rudder_deg"][1]
    for alpha in table_alphas(baseline_model):
        for column, key in (("CY", "CYdr"), ("Cl_s", "Cldr"), ("Cn_s", "Cndr")):
            hi = value(baseline_model.fin, column, alpha_deg=alpha, beta_deg=0.0, rudder_deg=step)
            lo = value(baseline_model.fin, column, alpha_deg=alpha, beta_deg=0.0, rudder_deg=-step)
            slope = (hi - lo) / (2.0 * math.radians(step))
            expected = sweep_value(baseline_model, key, alpha)
            assert slope == pytest.approx(expected, rel=SLOPE_TOLERANCE), (alpha, key)


def test_tables_are_symmetric_and_leave_the_plane_of_symmetry_alone(baseline_model):
    """Side force, roll and yaw are odd in sideslip (and rudder), drag, lift and pitch even;
    at zero sideslip and rudder every entry is zero, so the polar and Cm(alpha) stand."""
    ab, fin = baseline_model.alpha_beta, baseline_model.fin
    odd = {"CY", "Cl_s", "Cn_s"}
    for alpha in table_alphas(baseline_model)[::3]:
        for beta in (4.0, 16.0, 30.0):
            for column in STABILITY:
                sign = -1.0 if column in odd else 1.0
                plus = value(ab, column, alpha_deg=alpha, beta_deg=beta)
                minus = value(ab, column, alpha_deg=alpha, beta_deg=-beta)
                assert minus == pytest.approx(sign * plus, abs=1e-12), (alpha, beta, column)
                plus = value(fin, column, alpha_deg=alpha, beta_deg=beta, rudder_deg=10.0)
                minus = value(fin, column, alpha_deg=alpha, beta_deg=-beta, rudder_deg=-10.0)
                assert minus == pytest.approx(sign * plus, abs=1e-12), (alpha, beta, column)
        for column in STABILITY:
            assert total(baseline_model, column, alpha, 0.0) == pytest.approx(0.0, abs=1e-14)


# ----------------------------------------------------------------- the pieces


def test_wing_dihedral_and_sweep_roll_goes_as_sin_beta_cos_beta(baseline_model):
    """Both mechanisms of the wing's rolling moment at large sideslip go as
    sin(b) cos(b): dihedral (the panels' normal velocity times the chordwise one) and sweep
    (cos^2(L - b) - cos^2(L + b) = sin 2L sin 2b). The lattice without the fin follows it
    within 2 % to 30 deg."""
    ab = baseline_model.alpha_beta
    alpha = baseline_model.derivatives["alpha_ref_deg"]
    cl4 = value(ab, "lattice_Cl", alpha_deg=alpha, beta_deg=4.0)
    for beta in (10.0, 20.0, 30.0):
        ratio = value(ab, "lattice_Cl", alpha_deg=alpha, beta_deg=beta) / cl4
        shape = math.sin(math.radians(2 * beta)) / math.sin(math.radians(8.0))
        assert ratio == pytest.approx(shape, rel=0.02), beta


def test_attached_fin_is_the_lattice_fin(baseline_model, base_config):
    """Below stall the fin's law reproduces the lattice's own fin (the lattice with the fin
    less the lattice without it) at 10 deg of sideslip: its side force, the forward part of
    its lift with its induced drag, and its roll and yaw, within 3 % (the law's curve bends
    by 2 % there; its sidewash moves the local angle, the slope held); the x force, the
    small difference of the lift's forward part and the drag, within 3e-4."""
    from msda.aircraft.geometry import lattice_configuration
    from msda.aircraft.vlm import Lattice

    m = baseline_model
    alpha = m.derivatives["alpha_ref_deg"]
    cg = (m.derivatives["cg_x_ft"], 0.0, m.derivatives["cg_z_ft"])

    def lattice(surfaces):
        config = lattice_configuration(
            m.geometry,
            base_config["lattice"],
            base_config["aero"]["section_lift_slope_factor"],
            cg,
            m.derivatives["mach"],
            surfaces=surfaces,
        )
        return Lattice.from_configuration(config)

    system = sideslip.lattice_body_loads(
        lattice(("wing", "htail", "vtail")), alpha, 10.0, cg
    ) - sideslip.lattice_body_loads(lattice(("wing", "htail")), alpha, 10.0, cg)
    law = [
        value(m.fin, f"fin_{c}", alpha_deg=alpha, beta_deg=10.0, rudder_deg=0.0)
        for c in sideslip.BODY
    ]
    for k in (1, 3, 5):
        assert law[k] == pytest.approx(system[k], rel=0.03), sideslip.BODY[k]
    assert law[0] == pytest.approx(system[0], abs=3e-4)
    assert system[0] > 0.002  # the lift's forward part outweighs the induced drag


def test_fin_lift_is_normal_to_the_flow():
    """A fin that neither stalls nor drags: its force has no component along the flight
    path at any alpha and sideslip; all its wind-axis drag is its drag."""
    curve = FinLiftCurve(2.9, 1.15, blend_centre_rad=10.0, blend_rate_per_rad=50.0)
    fin = FinLattice(-0.31, -0.19, -6.6, -19.2, -5.0, -22.7, -5.7, induced_drag_factor=0.0)
    for alpha in (-4.0, 4.8, 12.0):
        beta = np.array([-30.0, -10.0, 5.0, 20.0, 30.0])
        loads = fin_loads(curve, fin, 0.1, 0.0, 0.19, 54.0, 5.7, alpha, beta, np.radians(8.0))
        np.testing.assert_allclose(sideslip.wind_drag(loads, alpha, beta), 0.0, atol=1e-15)
        assert np.all(np.abs(loads[:, 1]) > 0.01)


def test_fin_stalls_at_datcom_angle_with_the_lattice_strength(baseline_model, base_config):
    """The fin's side force peaks where its local angle reaches DATCOM's 22 deg (the
    reported stall sideslip, within the grid), and its peak is DATCOM's CLmax scaled by the
    lattice's over DATCOM's slope."""
    m = baseline_model
    d = m.derivatives
    alpha = d["alpha_ref_deg"]
    fin = m.fin
    keep = at(fin, alpha_deg=alpha, rudder_deg=0.0) & (np.asarray(fin["beta_deg"]) >= 0)
    beta = np.asarray(fin["beta_deg"])[keep]
    cy = np.asarray(fin["CY"])[keep]
    peak = beta[np.argmin(cy)]
    grid = np.asarray(base_config["aero"]["beta_deg"])
    assert abs(peak - d["fin_stall_beta_deg"]) <= np.max(np.diff(grid)) + 1e-9
    assert 17.0 < d["fin_stall_beta_deg"] < 23.0
    assert d["fin_lift_slope_lattice_per_rad"] < d["fin_lift_slope_datcom_per_rad"]


def test_helmbold_slope_limits():
    """Slender-wing theory (R. T. Jones) at vanishing aspect ratio, pi A / 2; thin-airfoil
    theory, 2 pi, at infinite aspect ratio; Prandtl-Glauert's 1/sqrt(1 - M^2) in 2-D."""
    assert helmbold_lift_slope(1e-4, 0.0, 0.0, 1.0) == pytest.approx(math.pi * 1e-4 / 2, rel=1e-6)
    assert helmbold_lift_slope(1e6, 0.0, 0.0, 1.0) == pytest.approx(2 * math.pi, rel=1e-5)
    assert helmbold_lift_slope(1e6, 0.0, 0.5, 1.0) == pytest.approx(
        2 * math.pi / math.sqrt(0.75), rel=1e-5
    )


def test_blend_puts_the_peak_at_its_value_and_angle():
    centre, rate = blend_for_peak(2.9, 0.84, 22.0, 1.16)
    alpha = np.linspace(0.0, 40.0, 40001)
    cl, _, _ = stall_curves(alpha, 0.0, 2.9, 0.84, 0.0, 0.0, 1.16, rate)
    assert cl.max() == pytest.approx(0.84, abs=1e-4)
    assert alpha[np.argmax(cl)] == pytest.approx(22.0, abs=0.02)
    post, _, _ = stall_curves(60.0, 0.0, 2.9, 0.84, 0.0, 0.0, 1.16, rate)
    flat_plate = 1.16 * math.sin(math.radians(60)) * math.cos(math.radians(60))
    assert post == pytest.approx(flat_plate, rel=0.01)
    with pytest.raises(ValueError, match="cannot be reached"):
        blend_for_peak(2.9, 0.84, 10.0, 1.16)  # before the linear curve even reaches it


def test_fuselage_sidewash_is_the_crossflow_round_a_cylinder():
    """An untapered, unswept fin from z1 to z2 above a cylinder of radius r: the mean of
    (r/z)^2 over its height is r^2 (1/z1 - 1/z2) / (z2 - z1)."""
    fin = Planform(
        "fin", 3.0, 2.0, 2.0, (20.0, 0.0, 1.5), 0.0, 0.0, 0.0, 0.0, "0012", "0012", vertical=True
    )
    body = Body("tube", (0.0, 0.0, 0.0), 40.0, 2.0, 1.0, 1.0)
    expected = 1.0 * (1 / 1.5 - 1 / 4.5) / 3.0
    assert fuselage_sidewash(fin, body) == pytest.approx(expected, rel=1e-4)


def test_crossflow_of_a_cylinder():
    """Side area and centroid of a body are exact for its shape; the viscous force is the
    whole crossflow drag at 90 deg and has no slope at zero; DATCOM's potential shape has
    unit slope and vanishes at 90 deg."""
    body = Body("tube", (2.0, 3.0, -1.0), 20.0, 2.0, 1e-6, 1e-6)
    area, x = side_area_ft2(body)
    assert area == pytest.approx(40.0, rel=1e-3) and x == pytest.approx(12.0, rel=1e-4)
    viscous = ViscousCrossflow.of(body, 1.2, 100.0, (10.0, 0.0, 0.0))
    factor = finite_length_factor(10.0) * 1.2 * area / 100.0
    assert finite_length_factor(10.0) == pytest.approx(0.685)  # halfway between 0.66 and 0.71
    assert viscous.loads(math.pi / 2, 50.0)[1] == pytest.approx(-factor)
    small = viscous.loads(1e-4, 50.0)[1]
    assert abs(small) < 1e-7
    # the centroid 2 ft aft of the CG: a side force to the left yaws the nose right
    assert viscous.loads(0.3, 50.0)[5] > 0.0
    assert potential_shape(1e-6) == pytest.approx(1e-6, rel=1e-9)
    assert potential_shape(math.pi / 2) == pytest.approx(0.0, abs=1e-15)


def test_wind_axis_drag_is_the_sum_of_the_components(baseline_model):
    """The drag along the flight path the tables give equals, component by component, the
    polar's drag turned by the sideslip plus each component's wind-axis drag; and it is only
    drag: the fin's lift and the bodies' potential side force do not cancel, the lattice's
    side force hardly counts."""
    m = baseline_model
    alpha = m.derivatives["alpha_ref_deg"]
    cd_polar = float(np.interp(alpha, m.polar["alpha_deg"], m.polar["CD"]))
    for beta in (0.0, 10.0, 16.0, 24.0, 30.0):
        b = math.radians(beta)
        from_tables = (cd_polar + total(m, "CD_s", alpha, beta)) * math.cos(b) - total(
            m, "CY", alpha, beta
        ) * math.sin(b)
        parts = cd_polar * math.cos(b)
        for component in sideslip.AIRFRAME_COMPONENTS:
            loads = np.array(
                [
                    value(m.alpha_beta, f"{component}_{c}", alpha_deg=alpha, beta_deg=beta)
                    for c in sideslip.BODY
                ]
            )
            parts += sideslip.wind_drag(loads, alpha, beta)
        loads = np.array(
            [
                value(m.fin, f"fin_{c}", alpha_deg=alpha, beta_deg=beta, rudder_deg=0.0)
                for c in sideslip.BODY
            ]
        )
        parts += sideslip.wind_drag(loads, alpha, beta)
        assert from_tables == pytest.approx(parts, rel=1e-12, abs=1e-15), beta
        assert from_tables >= cd_polar * math.cos(b) - 1e-12


def test_stability_frame_round_trip():
    rng = np.random.default_rng(7)
    body = rng.normal(size=(5, 6))
    alpha = rng.uniform(-10, 15, size=5)
    back = sideslip.from_stability(sideslip.to_stability(body, alpha), alpha)
    np.testing.assert_allclose(back, body, atol=1e-14)
    # at zero alpha the STABILITY frame's drag and lift are minus the body x and z forces
    zero = sideslip.to_stability(body, 0.0)
    np.testing.assert_allclose(zero[:, [0, 2]], -body[:, [0, 2]])


def test_stall_beta_inverts_the_local_angle():
    curve = FinLiftCurve(2.9, 1.16, *blend_for_peak(2.9, 0.84, 22.0, 1.16))
    beta = stall_beta_deg(curve, 0.1, 5.0)
    local = math.degrees(
        math.atan2(
            1.1 * math.sin(math.radians(beta)),
            math.cos(math.radians(5.0)) * math.cos(math.radians(beta)),
        )
    )
    assert local == pytest.approx(22.0, abs=0.02)
