"""Fly one (geometry, state) case in stock JSBSim, in batch.

A `Simulator` loads one generated aircraft once; every `Simulator.fly` restarts it from the
trimmed climbing turn, applies the state (failure flags, loop routes), the gains and the
setpoints as properties, and steps JSBSim for the scenario's duration, reading the recorded
properties at the record rate into a preallocated array. Nothing JSBSim does is redone
here: the aircraft, its actuators, failures and the controllers are JSBSim's own.

A flight that departs (a non-finite state, the ground, or angles and rates beyond the
model's validity, limits in config ``flight.departure``) stops there: that is a result,
returned with its reason, never an exception.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from msda.aircraft import properties as prop
from msda.aircraft.interface import jsbsim_root
from msda.flight.gains import UNITY_FILTER, Gains
from msda.flight.states import FlightState
from msda.units import KT_TO_FPS, RAD_TO_DEG

#: Recorded columns: (property, scale to the column's unit).
RECORD = {
    "t_s": (prop.SIM_TIME_S, 1.0),
    "h_ft": (prop.ALTITUDE_FT, 1.0),
    "vc_kts": (prop.CALIBRATED_AIRSPEED_KT, 1.0),
    "vt_kts": (prop.TRUE_AIRSPEED_FPS, 1.0 / KT_TO_FPS),
    "phi_deg": (prop.PHI_RAD, RAD_TO_DEG),
    "theta_deg": (prop.THETA_RAD, RAD_TO_DEG),
    "psi_deg": (prop.PSI_RAD, RAD_TO_DEG),
    "alpha_deg": (prop.ALPHA_RAD, RAD_TO_DEG),
    "beta_deg": (prop.BETA_RAD, RAD_TO_DEG),
    "p_deg_s": (prop.P_RAD_S, RAD_TO_DEG),
    "q_deg_s": (prop.Q_RAD_S, RAD_TO_DEG),
    "r_deg_s": (prop.R_RAD_S, RAD_TO_DEG),
    "elevator_deg": (prop.surface_position("elevator"), RAD_TO_DEG),
    "aileron_deg": (prop.surface_position("aileron"), RAD_TO_DEG),
    "rudder_deg": (prop.surface_position("rudder"), RAD_TO_DEG),
    "throttle_left": (prop.throttle_position(0), 1.0),
    "throttle_right": (prop.throttle_position(1), 1.0),
    "thrust_left_lbs": (prop.engine_property(0, "thrust-lbs"), 1.0),
    "thrust_right_lbs": (prop.engine_property(1, "thrust-lbs"), 1.0),
    "h_agl_ft": (prop.ALTITUDE_AGL_FT, 1.0),
}
#: Column of each recorded quantity in the rows a ``stop_when`` hook sees.
COLUMN_INDEX = {c: i for i, c in enumerate(RECORD)}


@dataclass(frozen=True)
class Departure:
    """Limits beyond which a flight has departed (config ``flight.departure``)."""

    max_abs_alpha_deg: float
    max_abs_beta_deg: float
    max_abs_rate_deg_s: float
    min_agl_ft: float

    def reason(self, row: np.ndarray) -> str:
        """Why the recorded ``row`` is a departure, or ``""``."""
        # scalar tests on a list: called at every record, numpy's per-call cost would
        # be a tenth of the flight
        v = row.tolist()
        if not math.isfinite(sum(v)):  # a NaN or an infinity anywhere makes the sum so
            return "non-finite state"
        if v[_AGL] < self.min_agl_ft:
            return "ground contact"
        if abs(v[_ALPHA]) > self.max_abs_alpha_deg:
            return f"angle of attack beyond {self.max_abs_alpha_deg:g} deg"
        if abs(v[_BETA]) > self.max_abs_beta_deg:
            return f"sideslip beyond {self.max_abs_beta_deg:g} deg"
        if max(abs(v[_P]), abs(v[_Q]), abs(v[_R])) > self.max_abs_rate_deg_s:
            return f"body rate beyond {self.max_abs_rate_deg_s:g} deg/s"
        return ""


_AGL, _ALPHA, _BETA, _P, _Q, _R = (
    COLUMN_INDEX[c] for c in ("h_agl_ft", "alpha_deg", "beta_deg", "p_deg_s", "q_deg_s", "r_deg_s")
)


@dataclass(frozen=True)
class Flight:
    """One flown case: the time history (columns of `RECORD`), its departure reason and
    time (the sim time of the first record past a limit, NaN if none; the history ends
    one record before it), and whether a ``stop_when`` hook ended it early (the history
    then holds what was flown)."""

    history: dict[str, np.ndarray]
    departure_reason: str
    stopped_early: bool = False
    departure_time_s: float = math.nan

    @property
    def departed(self) -> bool:
        return bool(self.departure_reason)


def silent_fdm(root: str | Path):
    """An FGFDMExec made without its start-up banner: JSBSim 1.3 sends its messages through
    a Python logger that prints to ``sys.stdout``, the banner at information level, once per
    process (368 times in a study, and into a library user's output). The logger is held at
    warnings while the FDM is made, then restored."""
    import jsbsim

    saved = jsbsim.get_logger()
    jsbsim.set_logger(jsbsim.DefaultLogger(jsbsim.LogLevel.WARN))
    try:
        return jsbsim.FGFDMExec(str(root))
    finally:
        jsbsim.set_logger(saved)


def load_fdm(folder: str | Path, dt_s: float):
    """A quiet FDM with the aircraft of ``folder`` loaded (a folder `write_aircraft` wrote,
    `msda.aircraft.interface.jsbsim_root` says where JSBSim's root is).

    The step is set before loading, so the FCS components cache the right one.
    """
    root, name = jsbsim_root(folder)
    model = Path(folder) / f"{name}.xml"
    if not model.is_file():
        raise FileNotFoundError(
            f"{model}: the aircraft file is missing; rerun the flight_model "
            f"rule for {name!r} (snakemake -f {folder})"
        )
    fdm = silent_fdm(root)
    fdm.set_debug_level(0)
    fdm.set_dt(dt_s)
    if not fdm.load_model(name):
        raise RuntimeError(
            f"{model}: JSBSim could not load this aircraft (a file it includes "
            f"is missing or not valid JSBSim XML)"
        )
    return fdm


@dataclass(frozen=True)
class FlightSettings:
    """How flights are integrated and recorded, and when they have departed (config
    ``flight``).

    Attributes
    ----------
    dt_s : float
        Integration step, set before loading so the controllers cache it.
    record_hz : float
        Record rate; ``1/dt_s`` must be a multiple of it.
    departure : Departure
    """

    dt_s: float
    record_hz: float
    departure: Departure

    @classmethod
    def from_config(cls, flight: dict) -> FlightSettings:
        return cls(flight["dt_s"], flight["record_hz"], Departure(**flight["departure"]))


class Simulator:
    """One loaded aircraft, flown again and again from the same trimmed start.

    Parameters
    ----------
    folder : path
        The aircraft folder (`msda.aircraft.jsbsim_model.write_aircraft`).
    restart : callable
        ``restart(fdm, held)`` puts the FDM into the trimmed start with the properties
        ``held`` (the setpoints) set before any of its frames runs
        (`msda.flight.restart.apply_trim`); gains and state properties are applied after
        it (a reset restores every XML property to its file value).
    settings : FlightSettings
    """

    def __init__(self, folder: str | Path, restart: Callable, settings: FlightSettings):
        dt_s, record_hz = settings.dt_s, settings.record_hz
        #: The aircraft folder flown.
        self.folder = Path(folder)
        self.fdm = load_fdm(folder, dt_s)
        # a whole number: msda.config's structure check refuses a step that does not divide
        # the record interval (config flight.dt_s and flight.record_hz)
        self.steps_per_record = int(round(1.0 / (dt_s * record_hz)))
        self.dt_s = dt_s
        self.record_hz = record_hz
        self.restart = restart
        self.departure = settings.departure
        #: Flights flown and seconds spent stepping JSBSim in them (benchmarks read these).
        self.flights = 0
        self.stepping_s = 0.0

    def prepare(
        self,
        state: FlightState,
        gains: dict[str, Gains],
        setpoints: dict[str, float],
        engine_failure_time_s: float,
        fdm=None,
    ) -> None:
        """Restart from trim with the setpoints in place (a bumpless start: see
        `msda.flight.restart.apply_trim`), then apply the state and the gains, on this
        simulator's FDM or on ``fdm``: a stand-in that passes every call on to it
        (`msda.flight.replay` records a case's preparation that way)."""
        fdm = self.fdm if fdm is None else fdm
        self.restart(
            fdm, {prop.loop_property(loop, "setpoint"): v for loop, v in setpoints.items()}
        )
        for name, value in state.properties().items():
            fdm[name] = value
        fdm[prop.ENGINE_FAILURE_TIME_S] = engine_failure_time_s
        for loop, g in gains.items():
            for name, value in g.as_dict().items():
                fdm[prop.loop_property(loop, name)] = value
            if g.uses_lead_lag:
                fdm[prop.loop_property(loop, "ll-on")] = 1.0
            else:  # a benign unity filter while bypassed (c3 = 0 would ring at Nyquist)
                for name, value in UNITY_FILTER.items():
                    fdm[prop.loop_property(loop, name)] = value

    def fly(
        self,
        state: FlightState,
        gains: dict[str, Gains],
        setpoints: dict[str, float],
        duration_s: float,
        engine_failure_time_s: float,
        step_hook: Callable | None = None,
        stop_when: Callable[[np.ndarray], bool] | None = None,
    ) -> Flight:
        """Fly one case from the trimmed start.

        ``step_hook(fdm)``, if given, runs before every step (the relay experiment uses it).
        ``stop_when(row)``, if given, sees every recorded row (columns in `COLUMN_INDEX`
        order, scaled) and ends the flight when it returns True: the gain optimizer stops a
        candidate that is already worse than the best one.
        """
        self.prepare(state, gains, setpoints, engine_failure_time_s)
        fdm = self.fdm
        props = [p for p, _ in RECORD.values()]
        scale = np.array([s for _, s in RECORD.values()])
        n_records = int(round(duration_s / (self.dt_s * self.steps_per_record))) + 1
        out = np.empty((n_records, len(props)))
        reason = ""
        stopped = False
        k = 0
        out[0] = [fdm[p] for p in props]
        out[0] *= scale
        self.flights += 1
        for k in range(1, n_records):
            started = time.perf_counter()
            for _ in range(self.steps_per_record):
                if step_hook is not None:
                    step_hook(fdm)
                fdm.run()
            self.stepping_s += time.perf_counter() - started
            out[k] = [fdm[p] for p in props]
            out[k] *= scale
            reason = self.departure.reason(out[k])
            if reason:
                break
            if stop_when is not None and stop_when(out[k]):
                stopped = True
                break
        # a departed row may hold NaNs: the history keeps only what was flown before it
        last = k if reason else k + 1
        history = {c: out[: max(last, 1), i].copy() for c, i in COLUMN_INDEX.items()}
        departed_at = float(out[k, COLUMN_INDEX["t_s"]]) if reason else math.nan
        return Flight(history, reason, stopped, departed_at)
