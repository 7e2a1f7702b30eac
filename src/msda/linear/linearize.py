"""The aircraft linearized about its trimmed start: x' = A x + B u (docs/method.md#reachability).

State ``x = [U, V, W, P, Q, R, phi, theta, psi, N, E, h]`` (ft/s, rad/s, rad, ft; body
velocities and rates, Euler angles, north, east, altitude) and inputs ``u = [elevator,
aileron, rudder, differential throttle]`` (rad of deflection in AVL's sign conventions, and
the left engine's throttle taken off, a fraction), each column a central difference of
``f(x, u)``:

- the six dynamic rows are JSBSim's own body accelerations (``accelerations/udot`` ...
  ``rdot``) at the perturbed state, evaluated exactly as the trim evaluates them (initial
  condition, the actuator layer's trim inputs, propellers balanced at their rpm, alpha-dot
  settled, equations of motion frozen);
- the six kinematic rows are the Euler-angle rates and the flat-earth navigation equations,
  analytic.

Why not JSBSim's ``FGLinearization``: it perturbs JSBSim's stock ``fcs/*-cmd-norm`` inputs,
which msda's actuator layer does not read (its B would be zero for every surface), its
throttle input moves both engines, and its 14 states carry the two propeller rpm, which
the governor holds at its setting in every msda flight (so they are not flight states
here; `linearize` keeps each propeller at its trimmed rpm and balances its blade angle
there, as the governor does). Position (N, E) enters no force, so those columns are zero.
Heading enters only through JSBSim's rotating Earth (Coriolis terms of about 0.04 ft/s^2 per
radian), and altitude through density: both columns are small but not zero.

Differential throttle is one-sided at full throttle (power can only come off), so its
column is the backward difference on the left throttle.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from msda.aircraft.properties import ACCELERATIONS
from msda.flight.restart import (
    RestartSettings,
    apply_trim,
    balance_propellers,
    set_controls,
    set_initial_state,
    settle_alphadot,
    trim_state,
)
from msda.flight.trim_result import Trim

STATES = ("U", "V", "W", "P", "Q", "R", "phi", "theta", "psi", "N", "E", "h")
STATE_UNITS = (
    "ft/s",
    "ft/s",
    "ft/s",
    "rad/s",
    "rad/s",
    "rad/s",
    "rad",
    "rad",
    "rad",
    "ft",
    "ft",
    "ft",
)
INPUTS = ("elevator", "aileron", "rudder", "differential_thrust")
INPUT_UNITS = ("rad", "rad", "rad", "throttle fraction")
#: Central-difference steps: ft/s, rad/s, rad, ft; rad and throttle fraction for the inputs.
STATE_STEPS = (0.1, 0.1, 0.1, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 1e-3, 0.0, 0.0, 10.0)
INPUT_STEPS = (1e-3, 1e-3, 1e-3, 1e-3)


@dataclass(frozen=True)
class LinearModel:
    """``x' = A (x - x0) + B (u - u0)`` about the trim (units of `STATES`, `INPUTS`)."""

    a: np.ndarray
    b: np.ndarray
    x0: np.ndarray
    u0: np.ndarray


def kinematics(x: np.ndarray) -> np.ndarray:
    """Euler-angle rates and north, east, altitude rates of state ``x``."""
    u, v, w, p, q, r, phi, theta, psi = x[:9]
    sp, cp, st, ct, ss, cs = (
        math.sin(phi),
        math.cos(phi),
        math.sin(theta),
        math.cos(theta),
        math.sin(psi),
        math.cos(psi),
    )
    phi_dot = p + (q * sp + r * cp) * st / ct
    theta_dot = q * cp - r * sp
    psi_dot = (q * sp + r * cp) / ct
    # body to north-east-down: the transpose of the 3-2-1 rotation
    north = ct * cs * u + (sp * st * cs - cp * ss) * v + (cp * st * cs + sp * ss) * w
    east = ct * ss * u + (sp * st * ss + cp * cs) * v + (cp * st * ss - sp * cs) * w
    down = -st * u + sp * ct * v + cp * ct * w
    return np.array([phi_dot, theta_dot, psi_dot, north, east, -down])


class _Dynamics:
    """``f(x, u)`` on a loaded FDM, about one trim."""

    def __init__(
        self, fdm, trim_result: Trim, settings: RestartSettings, pitch_range: tuple[float, float]
    ):
        self.fdm, self.trim, self.settings, self.pitch_range = (
            fdm,
            trim_result,
            settings,
            pitch_range,
        )
        self.blade = list(trim_result.blade_angle_deg)

    def __call__(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        fdm = self.fdm
        state = {
            "altitude_ft": x[11],
            "phi": x[6],
            "theta": x[7],
            "psi": x[8],
            "u": x[0],
            "v": x[1],
            "w": x[2],
            "p": x[3],
            "q": x[4],
            "r": x[5],
        }
        set_initial_state(fdm, state)
        base = self.trim.throttle
        set_controls(fdm, (u[0], u[1], u[2]), (base[0] - u[3], base[1]), None)
        # run_ic does not move the propellers: they stay at the trimmed rpm `linearize`
        # started from, as the governor holds them, and the blades absorb the power there
        balance_propellers(fdm, self.blade, self.pitch_range, self.settings)
        settle_alphadot(fdm)
        return np.concatenate([[fdm[a] for a in ACCELERATIONS], kinematics(x)])


def trim_point(trim_result: Trim) -> tuple[np.ndarray, np.ndarray]:
    """``x0`` and ``u0`` of a trim (heading 0, at the origin)."""
    s = trim_state(trim_result)
    x0 = np.array(
        [
            s["u"],
            s["v"],
            s["w"],
            s["p"],
            s["q"],
            s["r"],
            s["phi"],
            s["theta"],
            s["psi"],
            0.0,
            0.0,
            s["altitude_ft"],
        ]
    )
    t = trim_result
    return x0, np.array([t.elevator_rad, t.aileron_rad, t.rudder_rad, 0.0])


def linearize(
    fdm,
    trim_result: Trim,
    settings: RestartSettings | None = None,
    state_steps=STATE_STEPS,
    input_steps=INPUT_STEPS,
) -> LinearModel:
    """A and B of the aircraft loaded in ``fdm`` about ``trim_result`` (see module docstring).

    ``state_steps`` and ``input_steps`` are the differences' steps (`STATES` and `INPUTS`
    units; 0 leaves a column zero): `STATE_STEPS` and `INPUT_STEPS` give the derivatives; a
    tenth of them, the step study of their error; steps of the size of a significant change,
    the secant slopes of the nonlinear model over it (`msda.linear.reachability`).

    Starts with `msda.flight.restart.apply_trim`; the FDM is left wherever the last evaluation
    put it: apply the trim again before flying it.
    """
    settings = settings or RestartSettings()
    t = trim_result
    apply_trim(fdm, t, settings)  # the propellers at the trimmed rpm
    f = _Dynamics(fdm, t, settings, t.pitch_range_deg)
    x0, u0 = trim_point(t)
    n, m = len(STATES), len(INPUTS)
    a = np.zeros((n, n))
    for j, h in enumerate(state_steps):
        if h == 0.0:
            continue
        dx = np.zeros(n)
        dx[j] = h
        a[:, j] = (f(x0 + dx, u0) - f(x0 - dx, u0)) / (2.0 * h)
    b = np.zeros((n, m))
    f0 = f(x0, u0)
    for j, h in enumerate(input_steps):
        du = np.zeros(m)
        du[j] = h
        if INPUTS[j] == "differential_thrust":
            b[:, j] = (f(x0, u0 + du) - f0) / h  # one-sided: the throttle is at its stop
        else:
            b[:, j] = (f(x0, u0 + du) - f(x0, u0 - du)) / (2.0 * h)
    return LinearModel(a, b, x0, u0)


def linear_table(model: LinearModel):
    """A and B as one table: a row per state (``row``), a column per state and input."""
    import pandas as pd

    table = pd.DataFrame(np.hstack([model.a, model.b]), columns=[*STATES, *INPUTS])
    table.insert(0, "row", STATES)
    table["x0"] = model.x0
    return table


def read_linear_model(path) -> LinearModel:
    """The model of a table `linear_table` wrote (``u0`` is not stored: zeros), read without
    pandas."""
    from msda.tables import read_columns

    columns = read_columns(path)
    return LinearModel(
        np.column_stack([columns[s] for s in STATES]),
        np.column_stack([columns[i] for i in INPUTS]),
        np.asarray(columns["x0"], float),
        np.zeros(len(INPUTS)),
    )


def model_from_table(table) -> LinearModel:
    """The inverse of `linear_table` (``u0`` is not stored: zeros)."""
    return LinearModel(
        table[list(STATES)].to_numpy(),
        table[list(INPUTS)].to_numpy(),
        table["x0"].to_numpy(),
        np.zeros(len(INPUTS)),
    )
