"""The controller loops and the effectors they drive: one table that every stage reads.

A loop measures one quantity, holds it at a setpoint with a PID and lead-lag controller
(`msda.flight.autopilot`) and drives one effector, which the state chooses
(docs/method.md#loops-per-state). Everything msda knows about a loop is a field of its
`Loop` row: the JSBSim property it measures, the recorded column and unit, where its
setpoint comes from, which config key of a state names its effector, the sign of each
effector's action on it, the error a run that ended early is charged with, and when it is
tuned. The config supplies the rest per loop: the relay experiment
(``tuning.relay.<loop>``), the refinement tolerance (``tuning.refine.tolerance_rms``) and the
fallback bounds (``tuning.refine.fallback.full_authority_error``).

Adding a loop is a row here, its entries in ``config/schema.yaml`` and in the config
(docs/recipes.md#a-new-controller-loop).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

from msda.aircraft import properties as prop

if TYPE_CHECKING:
    from msda.flight.scenario import Scenario

#: The config value of a state's effector that leaves the loop open.
NO_EFFECTOR = "none"


@dataclass(frozen=True)
class Effector:
    """Something a loop can move.

    Attributes
    ----------
    name : str
        The id used in config (``effectors``, ``states``) and in route properties.
    autopilot_input : str
        The actuator-layer property the autopilot's command for it is written to.
    surface : str or None
        The control surface it deflects (its authority is the larger deflection limit),
        or None for differential thrust (authority: the whole throttle range, 1).
    """

    name: str
    autopilot_input: str
    surface: str | None

    def authority(self, limits) -> float:
        """Largest command (rad, or throttle fraction) from the aircraft's control limits
        (`msda.aircraft.interface.ControlLimits`)."""
        if self.surface is None:
            return 1.0
        return math.radians(max(abs(v) for v in getattr(limits, f"{self.surface}_deg")))


#: The effectors, in the order the autopilot sums their commands.
EFFECTORS = (
    Effector("elevator", prop.surface_autopilot("elevator"), "elevator"),
    Effector("aileron", prop.surface_autopilot("aileron"), "aileron"),
    Effector("rudder", prop.surface_autopilot("rudder"), "rudder"),
    Effector("differential_thrust", prop.THROTTLE_DIFFERENTIAL, None),
)
EFFECTOR_NAMES = tuple(e.name for e in EFFECTORS)


@dataclass(frozen=True)
class Loop:
    """One controller loop.

    Attributes
    ----------
    name : str
        The id used in config, property names and tables.
    measured : str
        The JSBSim property the loop holds; ``error = setpoint - measured``.
    column : str
        The recorded column of the same quantity (`msda.flight.simulate.RECORD`).
    unit : str
        Unit of the measured quantity, its setpoint and error.
    setpoint_key : str or None
        The scenario's entry (config ``scenario``, `msda.flight.scenario.Scenario`) that
        gives the setpoint, or None for `setpoint_value`.
    setpoint_value : float
        The setpoint where no scenario entry gives it.
    state_key : str or None
        The key of a ``states`` entry that names the loop's effector (``none`` leaves it
        open), or None where the loop always drives `fixed_effector`.
    fixed_effector : str or None
    expected_sign : mapping
        Effector to ``d(error)/d(output)``'s sign in AVL's deflection conventions: a positive
        output must reduce a positive error. The relay tries this sign first and the
        refinement keeps a loop the relay could not tune to it.
    worst_error : float or None
        The error (loop unit) charged for every sample a run did not fly, so a run ending
        early never looks cheaper than flying; None charges the setpoint's magnitude.
    tuning_rank : int
        Loops are tuned in increasing rank, each with the ones before it closed.
    """

    name: str
    measured: str
    column: str
    unit: str
    setpoint_key: str | None
    setpoint_value: float
    state_key: str | None
    fixed_effector: str | None
    expected_sign: Mapping[str, float]
    worst_error: float | None
    tuning_rank: int

    def setpoint(self, scenario: Scenario) -> float:
        """The setpoint the scenario gives the loop."""
        return getattr(scenario, self.setpoint_key) if self.setpoint_key else self.setpoint_value

    def effector(self, state_spec: Mapping) -> str | None:
        """The effector a state's config entry gives the loop, or None where it is open."""
        if self.state_key is None:
            return self.fixed_effector
        name = state_spec[self.state_key]
        return None if name == NO_EFFECTOR else name

    def worst(self, setpoint: float) -> float:
        """The error charged for every sample a run did not fly (see `worst_error`)."""
        return abs(setpoint) if self.worst_error is None else self.worst_error


#: Half a turn: the worst bank or sideslip error there is (deg).
HALF_TURN_DEG = 180.0

#: Elevator trailing edge down pitches down and speeds up; a right-aileron-down deflection
#: rolls left; rudder trailing edge to starboard yaws right, which rolls right through
#: dihedral and drives sideslip negative; positive differential thrust takes power off the
#: left engine, yawing and rolling left.
LOOPS = (
    Loop(
        name="airspeed",
        measured=prop.CALIBRATED_AIRSPEED_KT,
        column="vc_kts",
        unit="kt",
        setpoint_key="airspeed_kcas",
        setpoint_value=0.0,
        state_key=None,
        fixed_effector="elevator",
        expected_sign={"elevator": 1.0},
        worst_error=None,
        tuning_rank=2,
    ),
    Loop(
        name="bank",
        measured=prop.PHI_DEG,
        column="phi_deg",
        unit="deg",
        setpoint_key="bank_deg",
        setpoint_value=0.0,
        state_key="bank_effector",
        fixed_effector=None,
        expected_sign={"aileron": -1.0, "rudder": 1.0, "differential_thrust": -1.0},
        worst_error=HALF_TURN_DEG,
        tuning_rank=0,
    ),
    Loop(
        name="yaw",
        measured=prop.BETA_DEG,
        column="beta_deg",
        unit="deg",
        setpoint_key=None,
        setpoint_value=0.0,  # the yaw loop holds zero sideslip
        state_key="yaw_effector",
        fixed_effector=None,
        expected_sign={"rudder": -1.0, "differential_thrust": 1.0},
        worst_error=HALF_TURN_DEG,
        tuning_rank=1,
    ),
)
"""The loops, in the order the autopilot computes them and the gains table lists them."""

LOOP_NAMES = tuple(loop.name for loop in LOOPS)
#: Loop names in tuning order: bank first (it holds the attitude the others are tuned in).
TUNING_ORDER = tuple(loop.name for loop in sorted(LOOPS, key=lambda loop: loop.tuning_rank))
#: The loops whose effector a state chooses, by the state's config key.
STATE_KEYS = {loop.state_key: loop.name for loop in LOOPS if loop.state_key}
#: The loop whose mean squared error over the flight is the study's J (docs/method.md#the-cost-j).
BANK = "bank"


def loop(name: str) -> Loop:
    """The table row of loop ``name``."""
    for row in LOOPS:
        if row.name == name:
            return row
    raise KeyError(f"unknown loop {name!r}; loops: {', '.join(LOOP_NAMES)}")


def setpoints(scenario: Scenario) -> dict[str, float]:
    """Every loop's setpoint in the scenario."""
    return {row.name: row.setpoint(scenario) for row in LOOPS}


def authorities(limits) -> dict[str, float]:
    """Each effector's authority (rad, or throttle fraction) from the control limits."""
    return {e.name: e.authority(limits) for e in EFFECTORS}
