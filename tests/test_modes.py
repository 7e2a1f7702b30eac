"""Modes identified by their eigenvectors, on a synthetic system whose modes are known and
ordered to defeat any naming by eigenvalue size, and on the King Air at wings-level trim
against the textbook short-period and lateral approximations; the MIL-F-8785C levels at
their boundaries."""

import math

import numpy as np
import pytest
from conftest import governor, load_airframe
from conftest import scenario as typed_scenario

from msda.flight.trim import straight_climb, trim
from msda.linear.linearize import INPUTS, STATES, LinearModel, linearize
from msda.linear.modes import RIGID_BODY, identify, normal_acceleration_sensitivity
from msda.qualities import milf8785c as mil

#: Known modes: eigenvalue and the rigid-body states its eigenvector lives in (with weights).
#: The Dutch roll is faster than the short period and the roll slower than the spiral, so
#: naming by eigenvalue order would swap them.
KNOWN = {
    "short_period": (complex(-1.0, 3.0), {"W": 1.0, "Q": 0.3 + 0.4j, "U": 0.05}),
    "phugoid": (complex(-0.02, 0.2), {"U": 1.0, "theta": 0.2j, "W": 0.05}),
    "dutch_roll": (complex(-0.3, 6.0), {"V": 1.0, "R": 0.5 - 0.2j, "P": 0.1, "phi": 0.05}),
    "roll": (complex(-0.01, 0.0), {"P": 1.0, "phi": 0.1, "V": 0.05}),
    "spiral": (complex(-4.0, 0.0), {"phi": 1.0, "R": 0.1, "P": 0.05}),
}


def _synthetic(known) -> np.ndarray:
    """A 12-state A with the rigid-body block V diag(lambda) V^-1 of the ``known`` modes
    (complex pairs with their conjugates) and kinematic rows that feed nothing back."""
    columns, eigenvalues = [], []
    for lam, shape in known.values():
        v = np.zeros(len(RIGID_BODY), complex)
        for state, weight in shape.items():
            v[RIGID_BODY.index(state)] = weight
        columns.append(v)
        eigenvalues.append(lam)
        if lam.imag:
            columns.append(v.conj())
            eigenvalues.append(lam.conjugate())
    x = np.array(columns).T
    block = (x @ np.diag(eigenvalues) @ np.linalg.inv(x)).real
    a = np.zeros((12, 12))
    a[:8, :8] = block
    a[STATES.index("psi"), STATES.index("R")] = 1.0  # heading follows yaw rate, feeds nothing
    a[STATES.index("h"), STATES.index("theta")] = 250.0
    return a


def test_modes_are_named_by_their_eigenvectors_not_their_order():
    modes = identify(_synthetic(KNOWN))
    assert set(modes) == set(KNOWN)
    for name, (lam, _) in KNOWN.items():
        assert modes[name].eigenvalue == pytest.approx(lam, abs=1e-9), name
        assert not modes[name].coupled, (name, modes[name].score)
    dr = modes["dutch_roll"]
    assert dr.damping_ratio == pytest.approx(0.3 / abs(complex(-0.3, 6.0)))
    assert dr.natural_frequency_rad_s == pytest.approx(abs(complex(-0.3, 6.0)))
    assert modes["roll"].time_constant_s == pytest.approx(100.0)
    assert modes["spiral"].time_to_half_s == pytest.approx(math.log(2) / 4.0)


def test_a_roll_and_spiral_without_real_roots_are_a_coupled_oscillation():
    known = {k: v for k, v in KNOWN.items() if k not in ("roll", "spiral")}
    known["roll_spiral"] = (complex(-0.4, 0.5), {"P": 1.0, "phi": 0.8 - 0.5j, "V": 0.05})
    modes = identify(_synthetic(known))
    assert "roll" not in modes and "spiral" not in modes
    assert modes["roll_spiral"].eigenvalue == pytest.approx(complex(-0.4, 0.5), abs=1e-9)


def test_phi_beta_is_bank_over_sideslip_of_the_eigenvector():
    modes = identify(_synthetic(KNOWN))
    vt = 250.0
    x0 = np.zeros(12)
    x0[STATES.index("U")] = vt
    dr = modes["dutch_roll"]
    v = dr.vector
    expected = abs(v[RIGID_BODY.index("phi")]) / (abs(v[RIGID_BODY.index("V")]) / vt)
    assert dr.phi_beta(x0) == pytest.approx(expected)


def test_n_alpha_is_the_steady_pull_up_of_the_short_period_states():
    """A short-period pair with Z_w, Z_q, M_w, M_q and elevator terms: n/alpha from the
    steady state 0 = A [w, q] + b de against the closed form (V/g)(Z_w' ...) of the same
    equations solved by hand: dq/dw = -(Z_w - Z_de M_w/M_de) / (V + Z_q - Z_de M_q/M_de)."""
    vt = 250.0
    zw, zq, mw, mq, zde, mde = -1.2, -2.0, -0.05, -1.5, -20.0, -6.0
    a = np.zeros((12, 12))
    b = np.zeros((12, len(INPUTS)))
    w, q = STATES.index("W"), STATES.index("Q")
    a[w, w], a[w, q], a[q, w], a[q, q] = zw, vt + zq, mw, mq
    b[w, 0], b[q, 0] = zde, mde
    x0 = np.zeros(12)
    x0[STATES.index("U")] = vt
    model = LinearModel(a, b, x0, np.zeros(len(INPUTS)))
    dq_dw = -(zw - zde * mw / mde) / (vt + zq - zde * mq / mde)
    assert normal_acceleration_sensitivity(model) == pytest.approx(vt * vt * dq_dw / 32.174)


@pytest.fixture(scope="module")
def level(airframe_root, base_config):
    fdm = load_airframe(airframe_root)
    s = typed_scenario(base_config)
    start = trim(
        fdm, straight_climb(s.airspeed_kcas, s.altitude_ft, s.throttle, None), governor(base_config)
    )
    assert start.converged
    return start, linearize(fdm, start)


def _block_eigenvalues(model, states):
    index = [STATES.index(s) for s in states]
    return np.linalg.eigvals(model.a[np.ix_(index, index)])


def test_king_air_modes_against_the_textbook_approximations(level, baseline_model):
    """The short period against the eigenvalues of the [W, Q] block alone (constant speed),
    the Dutch roll, roll and spiral against the lateral [V, P, R, phi] block alone (no
    coupling with the longitudinal motion); n/alpha against q S CL_alpha / W, which leaves out
    the elevator's own lift (Etkin and Reid, Dynamics of Flight, 3rd ed., 6.4; MIL-F-8785C
    6.2.5 defines n/alpha)."""
    start, model = level
    modes = identify(model.a)
    assert {"short_period", "phugoid", "dutch_roll", "roll", "spiral"} <= set(modes)
    sp_block = max(_block_eigenvalues(model, ("W", "Q")), key=lambda s: s.imag)
    assert modes["short_period"].eigenvalue == pytest.approx(sp_block, rel=0.03)
    lateral = _block_eigenvalues(model, ("V", "P", "R", "phi"))
    dr_block = max(lateral, key=lambda s: s.imag)
    real = sorted((s.real for s in lateral if abs(s.imag) < 1e-9), key=abs)
    assert modes["dutch_roll"].eigenvalue == pytest.approx(dr_block, rel=0.03)
    assert modes["roll"].eigenvalue.real == pytest.approx(real[-1], rel=0.03)
    assert modes["spiral"].eigenvalue.real == pytest.approx(real[0], rel=0.5)
    # the roll mode is nearly all bank, the Dutch roll mostly sideslip
    assert modes["roll"].phi_beta(model.x0) > 3 * modes["dutch_roll"].phi_beta(model.x0)
    d = baseline_model.derivatives
    qbar_s = 0.5 * 0.0020482 * start.true_airspeed_fps**2 * d["sref_ft2"]  # 5,000 ft ISA
    approximate = qbar_s * d["CLa"] / d["mass_lb"]
    assert normal_acceleration_sensitivity(model) == pytest.approx(approximate, rel=0.15)


def test_levels_at_the_boundaries():
    assert mil.dutch_roll_levels(0.08, 2.0, 1.0) == {"zeta": 1, "zeta_wn": 1, "wn": 1}
    assert mil.dutch_roll_levels(0.0799, 2.0, 1.0)["zeta"] == 2
    assert mil.dutch_roll_levels(0.06, 1.25, 1.7) == {"zeta": 2, "zeta_wn": 2, "wn": 1}
    assert mil.dutch_roll_levels(0.01, 1.0, 1.0)["zeta"] == 3
    assert mil.dutch_roll_levels(-0.01, 1.0, 1.0)["zeta"] == mil.WORSE
    assert mil.dutch_roll_levels(0.5, 0.39, 1.0)["wn"] == mil.WORSE
    # omega_n^2 |phi/beta| = 4 * 10 = 40 > 20: Level 1 zeta wn minimum 0.15 + 0.014 * 20
    assert mil.dutch_roll_zeta_wn_minimum(1, 2.0, 10.0) == pytest.approx(0.15 + 0.28)
    assert mil.dutch_roll_levels(0.2, 2.0, 10.0)["zeta_wn"] == 2  # 0.4 < 0.43, >= 0.05 + 0.18
    assert [mil.spiral_level(math.log(2) / t) for t in (20.0, 19.9, 8.0, 4.0, 3.9)] == [
        1,
        2,
        2,
        3,
        mil.WORSE,
    ]
    assert mil.spiral_level(-0.01) == 1
    assert [mil.roll_level(t) for t in (1.4, 1.41, 3.0, 10.0, 10.1, -1.0)] == [1, 2, 2, 3, 4, 4]
    assert [mil.short_period_zeta_level(z) for z in (0.3, 0.29, 0.19, 0.15, 0.14, 2.1)] == [
        1,
        2,
        3,
        3,
        4,
        3,
    ]
    assert [mil.short_period_cap_level(c) for c in (0.085, 3.6, 3.7, 0.03)] == [1, 1, 2, 4]
    assert mil.phugoid_level(0.04, 0.15) == 1 and mil.phugoid_level(0.0, 0.15) == 2
    # unstable phugoid: T2 = ln 2 / (zeta wn) = 0.693 / 0.0075 = 92 s >= 55 s
    assert mil.phugoid_level(-0.05, 0.15) == 3 and mil.phugoid_level(-0.2, 0.15) == mil.WORSE
