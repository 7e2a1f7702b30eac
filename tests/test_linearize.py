"""The linearized King Air against the nonlinear JSBSim flight it linearizes: small control
steps flown from the trim move the state as x' = A x + B u predicts (within 4.5 %, the claim
of docs/measurements.md; measured worst 3.4 %, the elevator's pitch rate); the trim it is
taken about holds in the nonlinear flight; its eigenvalues are the King Air's five modes,
set against the textbook approximations built from the derivatives table; and the kinematic
rows against their closed forms."""

import math

import numpy as np
import pytest
from conftest import AIRFRAME_DT_S
from scipy.linalg import expm

from msda.aircraft.properties import surface_trim
from msda.flight.restart import apply_trim
from msda.flight.simulate import load_fdm
from msda.flight.trim_result import read_trim
from msda.linear.linearize import INPUTS, STATES, kinematics, linearize

BODY = {
    "U": "velocities/u-fps",
    "V": "velocities/v-fps",
    "W": "velocities/w-fps",
    "P": "velocities/p-rad_sec",
    "Q": "velocities/q-rad_sec",
    "R": "velocities/r-rad_sec",
    "phi": "attitude/phi-rad",
    "theta": "attitude/theta-rad",
}


@pytest.fixture(scope="module")
def linear(baseline):
    folder, trim_path, _ = baseline
    fdm = load_fdm(folder, AIRFRAME_DT_S)
    trim = read_trim(trim_path)
    return fdm, trim, linearize(fdm, trim)


def _fly(fdm, trim, surface: str, delta_rad: float, seconds: float) -> dict[str, float]:
    apply_trim(fdm, trim)
    if delta_rad:
        trim_input = surface_trim(surface)
        fdm[trim_input] = fdm[trim_input] + delta_rad
    for _ in range(int(round(seconds / AIRFRAME_DT_S))):
        fdm.run()
    return {k: fdm[p] for k, p in BODY.items()}


def _predicted(model, column: int, delta: float, seconds: float) -> np.ndarray:
    n = len(STATES)
    block = np.zeros((n + 1, n + 1))
    block[:n, :n] = model.a
    block[:n, n] = model.b[:, column] * delta
    return expm(block * seconds)[:n, n]


@pytest.mark.parametrize(
    "surface, delta_rad, watched",
    [
        ("elevator", -0.005, ("Q", "W", "U")),
        ("aileron", 0.005, ("P", "phi")),
        ("rudder", 0.005, ("R", "V")),
    ],
)
def test_small_steps_move_the_state_as_the_linear_model_predicts(
    linear, surface, delta_rad, watched
):
    fdm, trim, model = linear
    seconds = 1.0
    reference = _fly(fdm, trim, surface, 0.0, seconds)
    stepped = _fly(fdm, trim, surface, delta_rad, seconds)
    predicted = _predicted(model, INPUTS.index(surface), delta_rad, seconds)
    for name in watched:
        flown = stepped[name] - reference[name]
        linear_change = predicted[STATES.index(name)]
        assert abs(flown) > 1e-4 * (1 if name in ("U", "V", "W") else 1e-2)
        assert linear_change == pytest.approx(flown, rel=0.045), (surface, name)


def test_kinematic_rows_in_level_flight():
    x = np.array([250.0, 3.0, 10.0, 0.1, 0.2, 0.3, 0.0, 0.0, 0.0, 0.0, 0.0, 5000.0])
    phi_dot, theta_dot, psi_dot, north, east, climb = kinematics(x)
    assert (phi_dot, theta_dot, psi_dot) == pytest.approx((0.1, 0.2, 0.3))
    assert (north, east, climb) == pytest.approx((250.0, 3.0, -10.0))


def test_kinematic_rows_banked_and_pitched():
    phi, theta = math.radians(30.0), math.radians(10.0)
    x = np.array([250.0, 0.0, 0.0, 0.0, 0.0, 0.1, phi, theta, 0.0, 0.0, 0.0, 5000.0])
    phi_dot, theta_dot, psi_dot, north, east, climb = kinematics(x)
    assert psi_dot == pytest.approx(0.1 * math.cos(phi) / math.cos(theta))
    assert theta_dot == pytest.approx(-0.1 * math.sin(phi))
    assert climb == pytest.approx(250.0 * math.sin(theta))


def test_the_trim_holds_in_the_nonlinear_flight(linear):
    """The linearization's x0 is an equilibrium: the trim solver's residuals are below its
    tolerances, and JSBSim flown for 1 s from it, nothing touched, keeps the body velocities
    within 0.05 ft/s, the rates within 5e-4 rad/s and the attitude within 5e-4 rad: a seventh
    of what the smallest step above moves (an elevator trim off by 1e-3 rad fails it).
    Measured: W +0.009 ft/s, Q -1.0e-4 rad/s; the first steps accelerate W by about 4e-3
    ft/s^2, more than the trim's 1e-5, which the restart, not the trim, brings."""
    fdm, trim, model = linear
    assert trim.converged
    assert trim.linear_residual_ft_s2 < 1e-5 and trim.angular_residual_rad_s2 < 1e-6
    flown = _fly(fdm, trim, "elevator", 0.0, 1.0)
    for name, tolerance in (
        ("U", 0.05),
        ("V", 0.05),
        ("W", 0.05),
        ("P", 5e-4),
        ("Q", 5e-4),
        ("R", 5e-4),
        ("phi", 5e-4),
        ("theta", 5e-4),
    ):
        assert abs(flown[name] - model.x0[STATES.index(name)]) < tolerance, name


def _modes(model):
    """Each eigenvalue (upper half plane) with the amplitudes of its eigenvector as angles:
    velocities over U0 (alpha, beta, u/U0), rates over |lambda|, attitudes as they are."""
    u0 = model.x0[STATES.index("U")]
    values, vectors = np.linalg.eig(model.a)
    modes = []
    for value, vector in zip(values, vectors.T, strict=True):
        if abs(value) < 1e-3 or value.imag < 0:
            continue  # the neutral heading, position and altitude modes; conjugates
        size = abs(value)
        amp = {
            "u": abs(vector[STATES.index("U")]) / u0,
            "beta": abs(vector[STATES.index("V")]) / u0,
            "alpha": abs(vector[STATES.index("W")]) / u0,
            "p": abs(vector[STATES.index("P")]) / size,
            "q": abs(vector[STATES.index("Q")]) / size,
            "r": abs(vector[STATES.index("R")]) / size,
            "phi": abs(vector[STATES.index("phi")]),
            "theta": abs(vector[STATES.index("theta")]),
            "psi": abs(vector[STATES.index("psi")]),
        }
        top = max(amp.values())
        amp = {k: v / top for k, v in amp.items()}
        longitudinal = sum(amp[k] ** 2 for k in ("u", "alpha", "q", "theta"))
        share = longitudinal / sum(v**2 for v in amp.values())
        modes.append((complex(value), amp, share))
    return modes


def _approximations(d, u0_fps, ld):
    """Textbook mode approximations from the derivatives table (Nelson, Flight Stability and
    Automatic Control, 2nd ed., §4.4-4.5 and §5.4-5.5; Etkin & Reid §6.3, §7.3): the
    short-period pair, Lanchester's phugoid, the roll subsidence and the three-degree Dutch
    roll, each in its own axis."""
    g = 32.174
    mass, s, c, b, q = d["mass_lb"] / g, d["sref_ft2"], d["cref_ft"], d["bref_ft"], d["qbar_psf"]
    z_a = -(d["CLa"] + d["CL_ref"] / ld) * q * s / mass
    m_a = d["Cma"] * q * s * c / d["iyy_slugft2"]
    m_q = d["Cmq"] * c / (2 * u0_fps) * q * s * c / d["iyy_slugft2"]
    m_ad = d["Cmadot"] * c / (2 * u0_fps) * q * s * c / d["iyy_slugft2"]
    sp_wn = math.sqrt(z_a * m_q / u0_fps - m_a)
    sp_zeta = -(m_q + m_ad + z_a / u0_fps) / (2 * sp_wn)
    y_b = d["CYb"] * q * s / mass
    y_r = d["CYr"] * b / (2 * u0_fps) * q * s / mass
    n_b = d["Cnb"] * q * s * b / d["izz_slugft2"]
    n_r = d["Cnr"] * b / (2 * u0_fps) * q * s * b / d["izz_slugft2"]
    l_p = d["Clp"] * b / (2 * u0_fps) * q * s * b / d["ixx_slugft2"]
    dr_wn = math.sqrt((y_b * n_r - n_b * y_r + u0_fps * n_b) / u0_fps)
    return {
        "short_period": (sp_wn, sp_zeta),
        "phugoid_wn": math.sqrt(2.0) * g / u0_fps,
        "roll": l_p,
        "dutch_roll_wn": dr_wn,
    }


def test_the_eigenvalues_are_the_king_airs_five_modes(linear, baseline_model):
    """Identified by their eigenvectors, not by ranges: the short period (fastest pair,
    alpha and pitch rate, longitudinal), the roll subsidence (fastest real root, roll rate
    and bank), the Dutch roll (a lateral pair with sideslip in it), the phugoid (slowest
    pair, speed and pitch attitude) and the spiral (slowest real root, heading). Against the
    approximations: short period frequency and damping and the phugoid frequency within 5 %
    (measured 3.0 %, 3.3 %, 1.6 %); the roll root and the Dutch roll frequency, whose
    approximations drop the lateral coupling, Ixz and the 30 deg bank, within 15 %
    (measured 13.5 %, 6.2 %). The Dutch roll's damping (0.071) and the spiral (divergent,
    doubling in 17 s) are reported, not compared: the approximations are known to miss them
    (Nelson §5.5), and the spiral approximation is for wings-level flight."""
    _, trim, model = linear
    d = baseline_model.derivatives
    modes = _modes(model)
    pairs = sorted((m for m in modes if m[0].imag > 1e-6), key=lambda m: -abs(m[0]))
    reals = sorted((m for m in modes if m[0].imag <= 1e-6), key=lambda m: -abs(m[0]))
    assert len(pairs) == 3 and len(reals) == 2, [m[0] for m in modes]
    short_period, dutch_roll, phugoid = pairs
    roll, spiral = reals

    def biggest(mode, n=2):
        return sorted(mode[1], key=lambda k: -mode[1][k])[:n]

    assert short_period[2] > 0.8 and set(biggest(short_period)) == {"alpha", "q"}
    assert roll[2] < 0.05 and set(biggest(roll)) == {"p", "phi"}
    assert dutch_roll[2] < 0.05 and dutch_roll[1]["beta"] > 0.3
    assert phugoid[1]["u"] > 0.5 and phugoid[1]["theta"] > 0.5
    assert biggest(spiral, 1) == ["psi"]

    ld = d["CL_ref"] / (
        d["CD0"] + d["CL_ref"] ** 2 / (math.pi * d["bref_ft"] ** 2 / d["sref_ft2"] * d["e_oswald"])
    )
    approx = _approximations(d, trim.true_airspeed_fps, ld)
    sp_wn, sp_zeta = abs(short_period[0]), -short_period[0].real / abs(short_period[0])
    assert sp_wn == pytest.approx(approx["short_period"][0], rel=0.05)
    assert sp_zeta == pytest.approx(approx["short_period"][1], rel=0.05)
    assert abs(phugoid[0]) == pytest.approx(approx["phugoid_wn"], rel=0.05)
    assert roll[0].real == pytest.approx(approx["roll"], rel=0.15)
    assert abs(dutch_roll[0]) == pytest.approx(approx["dutch_roll_wn"], rel=0.15)
    # position does not enter the forces: N and E columns are zero
    np.testing.assert_array_equal(model.a[:, STATES.index("N")], 0.0)
    np.testing.assert_array_equal(model.a[:, STATES.index("E")], 0.0)
