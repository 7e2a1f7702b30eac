"""One (geometry, state) case as the tune and fly jobs open it: the loaded aircraft restarting
from its trimmed start, the state, the scenario and the loops' setpoints."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from msda.flight.gains import Gains
from msda.flight.loops import setpoints
from msda.flight.restart import apply_trim
from msda.flight.scenario import Scenario
from msda.flight.simulate import Flight, FlightSettings, Simulator
from msda.flight.states import FlightState, flight_state
from msda.flight.trim_result import read_trim


@dataclass(frozen=True)
class Case:
    """A case ready to fly.

    Attributes
    ----------
    key : str
        ``<geometry>/<state>``: names the case in logs and seeds its refinement.
    simulator : Simulator
    state : FlightState
    scenario : Scenario
    setpoints : dict
        Each loop's setpoint (loop unit).
    """

    key: str
    simulator: Simulator
    state: FlightState
    scenario: Scenario
    setpoints: dict[str, float]

    def prepare(self, gains: dict[str, Gains], fdm=None) -> None:
        """Put the FDM (or ``fdm``, see `msda.flight.simulate.Simulator.prepare`) where a
        flight with ``gains`` starts: restarted from the trim, the state, gains and
        setpoints applied, the engine failure at the scenario's time."""
        self.simulator.prepare(
            self.state, gains, self.setpoints, self.scenario.engine_failure_time_s, fdm=fdm
        )

    def fly(
        self,
        gains: dict[str, Gains],
        duration_s: float | None = None,
        engine_failure_time_s: float | None = None,
        step_hook: Callable | None = None,
        stop_when: Callable[[np.ndarray], bool] | None = None,
    ) -> Flight:
        """Fly the scenario with ``gains`` (the loops without gains stay open).

        ``duration_s`` and ``engine_failure_time_s`` default to the scenario's; the hooks are
        `msda.flight.simulate.Simulator.fly`'s.
        """
        s = self.scenario
        return self.simulator.fly(
            self.state,
            gains,
            self.setpoints,
            s.duration_s if duration_s is None else duration_s,
            s.engine_failure_time_s if engine_failure_time_s is None else engine_failure_time_s,
            step_hook=step_hook,
            stop_when=stop_when,
        )


def open_case(
    aircraft_dir: str | Path,
    trim_path: str | Path,
    state: dict,
    scenario: Scenario,
    flight: FlightSettings,
) -> Case:
    """Load the aircraft in ``aircraft_dir`` (a folder `write_aircraft` wrote) and prepare
    the case.

    Parameters
    ----------
    state : dict
        ``name``, ``spec`` (the config's ``states[name]``) and ``failure_sets``
        (`msda.config.Study.state_entry`).
    scenario : Scenario
    flight : FlightSettings
        The step, record rate and departure limits to fly at.
    """
    folder = Path(aircraft_dir)
    trim = read_trim(trim_path)
    simulator = Simulator(folder, lambda fdm, held: apply_trim(fdm, trim, held=held), flight)
    return Case(
        key=f"{folder.name}/{state['name']}",
        simulator=simulator,
        state=flight_state(
            state["name"], state["spec"], state["failure_sets"], scenario.failed_engine
        ),
        scenario=scenario,
        setpoints=setpoints(scenario),
    )
