"""Steady flight trims of the generated JSBSim model, solved on JSBSim's own accelerations.

JSBSim's ``do_trim`` cannot trim a climbing turn at full throttle (and with the governor on
its steady-state search diverges), so the trims are solved here: Newton-type least squares
(scipy) on the six body-axis accelerations ``udot, vdot, wdot, pdot, qdot, rdot`` that
JSBSim evaluates at ``run_ic`` (dt = 0: the state is set, every model runs, nothing
integrates; checked against a frozen-EOM step in the tests).

State of a trim (`TrimCondition` says which quantities are given and which are solved):

- airspeed (KCAS, converted by JSBSim), altitude, bank ``phi`` (Euler), heading 0;
- angle of attack ``alpha``, sideslip ``beta``, flight-path angle ``gamma``;
- pitch attitude from the rate-of-climb constraint
  ``sin(gamma) = a sin(theta) - b cos(theta)``, ``a = cos(alpha) cos(beta)``,
  ``b = sin(phi) sin(beta) + cos(phi) sin(alpha) cos(beta)`` (Stevens & Lewis);
- a steady turn at rate ``omega`` about the vertical: body rates
  ``p = -omega sin(theta)``, ``q = omega sin(phi) cos(theta)``, ``r = omega cos(phi) cos(theta)``.
  The turn is coordinated in the sense the study's yaw loop uses: zero sideslip
  (``beta = 0`` given, ``omega`` solved), so the turn rate comes out of the force balance
  (close to ``g tan(phi) / V``, which is only the starting guess);
- elevator, aileron, rudder trims (the actuator layer's ``fcs/*-trim-rad``), throttles.

Propellers: their steady state is part of every residual evaluation. Once per FDM the
propellers are stopped and spun up to the governed rpm with the equations of motion frozen
(`msda.flight.restart`). Each evaluation then holds the propellers in manual pitch at that
rpm and solves each blade angle so that the propeller absorbs exactly the engine's power
(zero excess torque: the rpm is steady); a dead engine windmills at the same rpm with zero
power. `msda.flight.restart.apply_trim` hands the propellers back to the governor holding
that rpm, so the trimmed thrust is the governed one and a run starts steady.

API: `trim` (solve; its record and JSON file are `msda.flight.trim_result`'s),
and the conditions `climbing_turn`
(the study's start), `level_cruise` and `straight_climb`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from msda.aircraft import properties as prop
from msda.aircraft.interface import Governor
from msda.flight.restart import (
    RestartSettings,
    balance_propellers,
    body_state,
    set_controls,
    set_initial_state,
    settle_alphadot,
    spin_up,
    spin_up_with_dead_engine,
    stop_propellers,
)
from msda.flight.scenario import Scenario
from msda.flight.trim_result import Trim, TrimCondition
from msda.units import G_FT_S2, S_PER_MIN


@dataclass(frozen=True)
class TrimSettings:
    """Numerical settings of the trim (these are their only home).

    ``angular_weight_ft`` turns the angular accelerations into linear ones in the
    residual vector (rad/s^2 times a length, here about half the span).
    """

    accel_tolerance_ft_s2: float = 1e-5
    angular_tolerance_rad_s2: float = 1e-6
    angular_weight_ft: float = 25.0
    max_evaluations: int = 400
    finite_difference_step: float = 1e-6
    restart: RestartSettings = field(default_factory=RestartSettings)


def theta_from_flight_path(alpha: float, beta: float, phi: float, gamma: float) -> float:
    """Pitch attitude (rad) of a given flight-path angle (the rate-of-climb constraint)."""
    a = math.cos(alpha) * math.cos(beta)
    b = math.sin(phi) * math.sin(beta) + math.cos(phi) * math.sin(alpha) * math.cos(beta)
    r = math.hypot(a, b)
    return math.atan2(b, a) + math.asin(max(-1.0, min(1.0, math.sin(gamma) / r)))


def turn_body_rates(theta: float, phi: float, omega: float) -> tuple[float, float, float]:
    """Body rates of a steady turn at ``omega`` about the vertical."""
    return (
        -omega * math.sin(theta),
        omega * math.sin(phi) * math.cos(theta),
        omega * math.cos(phi) * math.cos(theta),
    )


class _Evaluator:
    """Sets a candidate trim state on the FDM and returns its accelerations."""

    def __init__(self, fdm, condition: TrimCondition, settings: TrimSettings, governor: Governor):
        self.fdm, self.c, self.s, self.governor = fdm, condition, settings, governor
        self.names = condition.unknowns()
        self.evaluations = 0
        fdm[prop.IC_ALTITUDE_FT] = condition.altitude_ft
        fdm[prop.IC_CALIBRATED_AIRSPEED_KT] = condition.airspeed_kcas
        self.vt = float(fdm[prop.IC_TRUE_AIRSPEED_FPS])
        self.blade = self.blade_angles()

    def blade_angles(self) -> list[float]:
        return [float(self.fdm[prop.engine_property(i, "blade-angle")]) for i in prop.ENGINES]

    def values(self, x) -> dict[str, float]:
        c = self.c
        v = dict(zip(self.names, map(float, x), strict=True))
        v.setdefault("gamma", math.radians(c.gamma_deg or 0.0))
        v.setdefault("beta", math.radians(c.beta_deg or 0.0))
        v.setdefault("throttle", c.throttle if c.throttle is not None else 0.0)
        v.setdefault("turn_rate", 0.0)
        v["phi"] = math.radians(c.bank_deg)
        v["theta"] = theta_from_flight_path(v["alpha"], v["beta"], v["phi"], v["gamma"])
        v["p"], v["q"], v["r"] = turn_body_rates(v["theta"], v["phi"], v["turn_rate"])
        return v

    def set_state(self, v: dict[str, float]) -> None:
        c = self.c
        set_initial_state(
            self.fdm,
            body_state(
                c.altitude_ft,
                self.vt,
                v["alpha"],
                v["beta"],
                v["phi"],
                v["theta"],
                v["p"],
                v["q"],
                v["r"],
            ),
        )
        set_controls(
            self.fdm,
            (v["elevator"], v["aileron"], v["rudder"]),
            (v["throttle"], v["throttle"]),
            c.failed_engine,
        )

    def __call__(self, x) -> np.ndarray:
        self.evaluations += 1
        v = self.values(x)
        self.set_state(v)
        self.blade = balance_propellers(
            self.fdm, self.blade, self.governor.pitch_range_deg, self.s.restart
        )
        settle_alphadot(self.fdm)
        acc = np.array([self.fdm[a] for a in prop.ACCELERATIONS])
        acc[3:] *= self.s.angular_weight_ft
        return acc


def _initial_guess(fdm, ev: _Evaluator, condition: TrimCondition) -> np.ndarray:
    mass = fdm[prop.WEIGHT_LB]
    qbar_s = 0.5 * fdm[prop.DENSITY_SLUG_FT3] * ev.vt**2 * fdm[prop.WING_AREA_FT2]
    phi = math.radians(condition.bank_deg)
    cl = mass / math.cos(phi) / qbar_s
    guess = {
        "alpha": math.radians(4.0) + (cl - 0.7) / 5.5,
        "elevator": 0.0,
        "aileron": 0.0,
        "rudder": 0.0,
        "gamma": math.radians(5.0),
        "throttle": 0.5,
        "beta": 0.0,
        "turn_rate": G_FT_S2 * math.tan(phi) / ev.vt,
    }
    return np.array([guess[n] for n in ev.names])


def trim(
    fdm,
    condition: TrimCondition,
    governor: Governor,
    settings: TrimSettings | None = None,
    guess: dict[str, float] | None = None,
) -> Trim:
    """Solve the trim of ``condition`` on a loaded FDM (its dt set before loading).

    Parameters
    ----------
    governor : Governor
        The propellers' governor (`msda.aircraft.jsbsim_model.PropulsionParams.governor`),
        recorded in the trim for every restart from it.
    settings : TrimSettings, optional
        Numerical settings (tolerances); the defaults are the study's.
    guess : dict, optional
        Starting values of some unknowns (rad, throttle fraction, rad/s).

    The FDM is left in the trimmed state with the propellers in manual pitch; use
    `msda.flight.restart.apply_trim` to put it (or another FDM of the same model) into
    flight from the trim.
    """
    settings = settings or TrimSettings()
    ev = _Evaluator(fdm, condition, settings, governor)
    x0 = _initial_guess(fdm, ev, condition)
    if guess:
        x0 = np.array([guess.get(n, x) for n, x in zip(ev.names, x0, strict=True)])
    # the propellers first: spin up at the starting guess
    ev.set_state(ev.values(x0))
    fdm.run_ic()
    stop_propellers(fdm, governor, settings.restart)
    if condition.failed_engine is None:
        spin_up(fdm, governor, settings.restart)
    else:
        spin_up_with_dead_engine(fdm, governor, settings.restart, condition.failed_engine)
    ev.blade = ev.blade_angles()
    # imported here: the tune and fly jobs only restart from a stored trim, and scipy.optimize
    # alone would add 0.4 s to each of their start-ups
    from scipy.optimize import least_squares

    sol = least_squares(
        ev,
        x0,
        method="lm",
        diff_step=settings.finite_difference_step,
        x_scale=np.ones_like(x0),
        xtol=1e-14,
        ftol=1e-14,
        gtol=1e-14,
        max_nfev=settings.max_evaluations,
    )
    res = ev(sol.x)  # leaves the FDM at the solution
    v = ev.values(sol.x)
    acc = {a.split("/")[1]: float(fdm[a]) for a in prop.ACCELERATIONS}
    lin = float(np.max(np.abs(res[:3])))
    ang = float(np.max(np.abs(res[3:]))) / settings.angular_weight_ft
    return Trim(
        condition=condition,
        airspeed_kcas=float(fdm[prop.CALIBRATED_AIRSPEED_KT]),
        true_airspeed_fps=ev.vt,
        altitude_ft=float(fdm[prop.ALTITUDE_FT]),
        alpha_deg=math.degrees(v["alpha"]),
        beta_deg=math.degrees(v["beta"]),
        gamma_deg=math.degrees(v["gamma"]),
        theta_deg=math.degrees(v["theta"]),
        phi_deg=math.degrees(v["phi"]),
        turn_rate_rad_s=v["turn_rate"],
        p_rad_s=v["p"],
        q_rad_s=v["q"],
        r_rad_s=v["r"],
        elevator_rad=v["elevator"],
        aileron_rad=v["aileron"],
        rudder_rad=v["rudder"],
        throttle=tuple(float(fdm[prop.throttle_command(i)]) for i in prop.ENGINES),
        blade_angle_deg=tuple(float(b) for b in ev.blade),
        propeller_rpm=tuple(
            float(fdm[prop.engine_property(i, "propeller-rpm")]) for i in prop.ENGINES
        ),
        thrust_lbs=tuple(float(fdm[prop.engine_property(i, "thrust-lbs")]) for i in prop.ENGINES),
        climb_rate_fpm=float(fdm[prop.CLIMB_RATE_FPS]) * S_PER_MIN,
        residuals=acc,
        linear_residual_ft_s2=lin,
        angular_residual_rad_s2=ang,
        converged=bool(
            lin < settings.accel_tolerance_ft_s2 and ang < settings.angular_tolerance_rad_s2
        ),
        evaluations=ev.evaluations,
        governor_rpm=(governor.min_rpm, governor.rpm),
        pitch_range_deg=governor.pitch_range_deg,
        extra={
            "jsbsim_alpha_deg": float(fdm[prop.ALPHA_DEG]),
            "jsbsim_beta_deg": float(fdm[prop.BETA_DEG]),
            "jsbsim_gamma_deg": float(fdm[prop.GAMMA_DEG]),
            "jsbsim_theta_deg": float(fdm[prop.THETA_DEG]),
            "jsbsim_phi_deg": float(fdm[prop.PHI_DEG]),
        },
    )


# --------------------------------------------------------------------------------------
# the conditions trimmed


def climbing_turn(scenario: Scenario) -> TrimCondition:
    """The study's start (docs/method.md#flight-scenario): the scenario's full-throttle climbing
    turn at zero sideslip, climb angle and turn rate solved, both engines running."""
    return TrimCondition(
        scenario.altitude_ft,
        scenario.airspeed_kcas,
        bank_deg=scenario.bank_deg,
        throttle=scenario.throttle,
        gamma_deg=None,
        beta_deg=0.0,
    )


def level_cruise(altitude_ft: float, airspeed_kcas: float) -> TrimCondition:
    """Wings-level, level flight, throttle and sideslip solved."""
    return TrimCondition(
        altitude_ft, airspeed_kcas, bank_deg=0.0, throttle=None, gamma_deg=0.0, beta_deg=None
    )


def straight_climb(
    airspeed_kcas: float, altitude_ft: float, throttle: float, failed_engine: str | None
) -> TrimCondition:
    """Wings-level straight climb at ``throttle``: climb angle and sideslip solved (with one
    engine inoperative the rudder and aileron trims hold the asymmetric thrust, wings level)."""
    return TrimCondition(
        altitude_ft,
        airspeed_kcas,
        bank_deg=0.0,
        throttle=throttle,
        gamma_deg=None,
        beta_deg=None,
        failed_engine=failed_engine,
    )
