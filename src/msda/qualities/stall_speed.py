"""The 1-g stall speed of the generated aircraft, flaps up (it has no flaps), at a weight and
power, and its stall angle.

The stall speed of 1-g flight is the lowest speed at which the aircraft, trimmed in pitch, can
carry its weight: V_S = sqrt(2 W / (rho S C_L,max)) with C_L,max the largest lift
coefficient of the pitch-trimmed aircraft (the elevator holding the angle of attack), the
lift being that of the aerodynamic and propulsive forces normal to the flight path
(`msda.qualities.steady`). Here it is found on the JSBSim model itself: for each angle of attack,
wings level, no sideslip, no rotation, the elevator trim that zeroes the pitch acceleration;
C_L,max is the maximum of the resulting lift coefficient over angle of attack (a 1 deg scan
from `SCAN_DEG`, refined by a bounded Brent search), and its angle is the stall angle. At idle
the propellers sit on their low-pitch stop, windmilling at zero power (the electric engine's
idle is zero shaft power), which is what the model does there (`msda.qualities.steady`). The
propellers' inflow changes with speed, so the lift curve is taken at the stall speed itself:
the search repeats at the speed it found until that moves by less than `SPEED_TOLERANCE_KT`.

It is a 1-g stall speed, not the minimum speed of a 1 kt/s deceleration (14 CFR 23.201), which
lies below it (docs/calibration.md#stall-speed).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from msda.aircraft import properties as prop
from msda.aircraft.atmosphere import isa, tas_from_cas_fps
from msda.aircraft.interface import Governor
from msda.qualities.steady import Engines, SteadyFlight, SteadySettings

#: Angle-of-attack scan (deg): start, stop, step. The stall lies inside it for any geometry
#: of the study (the lattice's critical-section stall is near 10.7 deg).
SCAN_DEG = (0.0, 20.0, 1.0)
#: The stall speed is converged when another pass moves it by less than this (kt).
SPEED_TOLERANCE_KT = 1e-3
#: Elevator trim: secant iterations and their tolerance on the pitch acceleration (rad/s^2).
_ELEVATOR_ITERATIONS = 8
_PITCH_TOLERANCE_RAD_S2 = 1e-8


@dataclass(frozen=True)
class Stall:
    """A 1-g stall: speed (KCAS), angle (deg), trimmed lift coefficient and elevator (deg)."""

    speed_kcas: float
    alpha_deg: float
    lift_coefficient: float
    elevator_deg: float
    weight_lb: float
    altitude_ft: float
    throttle: float
    passes: int


def trimmed_lift(flight: SteadyFlight, speed_kcas: float, alpha: float, elevator_guess: float):
    """The lift coefficient and the elevator (rad) of the pitch-trimmed aircraft at ``alpha``
    (rad), wings level and straight, at ``speed_kcas``: secant iterations on the elevator trim
    until the pitch acceleration vanishes."""
    v = {
        "airspeed_kcas": speed_kcas,
        "alpha": alpha,
        "beta": 0.0,
        "phi": 0.0,
        "gamma": 0.0,
        "elevator": elevator_guess,
        "aileron": 0.0,
        "rudder": 0.0,
    }
    e0, q0 = elevator_guess, flight.evaluate(v)["qdot"]
    e1 = e0 + 0.01
    for _ in range(_ELEVATOR_ITERATIONS):
        q1 = flight.evaluate({**v, "elevator": e1})["qdot"]
        if abs(q1) < _PITCH_TOLERANCE_RAD_S2 or q1 == q0:
            break
        e0, q0, e1 = e1, q1, e1 - q1 * (e1 - e0) / (q1 - q0)
    point = flight.point({**v, "elevator": e1})
    return point.lift_coefficient, e1


def _greatest_lift(flight: SteadyFlight, speed: float, elevator: float):
    """The angle of attack (rad), lift coefficient and elevator of the greatest trimmed lift
    at ``speed``, the propellers settled at 10 deg."""
    from scipy.optimize import minimize_scalar

    flight.settle(
        {
            "airspeed_kcas": speed,
            "alpha": math.radians(10.0),
            "beta": 0.0,
            "phi": 0.0,
            "gamma": 0.0,
            "elevator": elevator,
            "aileron": 0.0,
            "rudder": 0.0,
        }
    )
    alphas = np.radians(np.arange(SCAN_DEG[0], SCAN_DEG[1] + 0.5 * SCAN_DEG[2], SCAN_DEG[2]))
    scan = [trimmed_lift(flight, speed, a, elevator) for a in alphas]
    k = int(np.argmax([c for c, _ in scan]))
    elevator = scan[k][1]
    step = math.radians(SCAN_DEG[2])
    best = minimize_scalar(
        lambda a: -trimmed_lift(flight, speed, a, elevator)[0],
        bounds=(alphas[k] - step, alphas[k] + step),
        method="bounded",
        options={"xatol": 1e-6},
    )
    lift, elevator = trimmed_lift(flight, speed, best.x, elevator)
    return float(best.x), lift, elevator


def stall(
    fdm,
    governor: Governor,
    weight_lb: float,
    altitude_ft: float,
    throttle: float,
    settings: SteadySettings | None = None,
) -> Stall:
    """The 1-g stall of the loaded aircraft (see the module docstring).

    Parameters
    ----------
    weight_lb : float
        The weight the stall speed is for.
    altitude_ft : float
    throttle : float
        Both engines' throttle (0: idle).
    """
    from scipy.optimize import brentq

    rho = isa(altitude_ft).density_slug_ft3
    area = float(fdm[prop.WING_AREA_FT2])

    def speed_for(lift_coefficient: float) -> float:
        qbar = weight_lb / (area * lift_coefficient)
        return brentq(
            lambda v: 0.5 * rho * tas_from_cas_fps(v, altitude_ft) ** 2 - qbar, 10.0, 1000.0
        )

    speed = speed_for(1.0)  # the speed of a unit lift coefficient: only a start
    elevator, passes, done = 0.0, 0, False
    while not done and passes < 8:
        passes += 1
        with SteadyFlight(
            fdm, governor, altitude_ft, Engines((throttle, throttle)), weight_lb, 0.0, settings
        ) as flight:
            alpha, lift, elevator = _greatest_lift(flight, speed, elevator)
        new_speed = speed_for(lift)
        done = abs(new_speed - speed) < SPEED_TOLERANCE_KT
        speed = new_speed
    return Stall(
        speed_kcas=speed,
        alpha_deg=math.degrees(alpha),
        lift_coefficient=lift,
        elevator_deg=math.degrees(elevator),
        weight_lb=weight_lb,
        altitude_ft=altitude_ft,
        throttle=throttle,
        passes=passes,
    )
