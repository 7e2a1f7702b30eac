"""The flight_model rule's work: one geometry's JSBSim aircraft with its controllers, and its
trimmed start.

`write_flight_model` writes the aircraft folder (`msda.aircraft.jsbsim_model`) with the
autopilot (`msda.flight.autopilot`) included; `solve_start` loads it and trims the study's
climbing turn (`msda.flight.trim`); `build_flight_model` does both and adds the start to the
folder as its JSBSim initialize file (`msda.flight.replay.write_initialize`). The workflow's
flight_model job, the library front end (`msda.api`) and the tests' fixtures call
`build_flight_model`, so the aircraft they fly is built one way.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from msda.aircraft.anchoring import anchored_tables
from msda.aircraft.geometry import AircraftGeometry
from msda.aircraft.interface import control_limits_from_config
from msda.aircraft.jsbsim_model import (
    AeroTables,
    PropulsionParams,
    positions,
    propulsion_from_config,
    write_aircraft,
)
from msda.flight.autopilot import SYSTEM_NAME, write_autopilot
from msda.flight.loops import authorities
from msda.flight.replay import write_initialize
from msda.flight.scenario import Scenario
from msda.flight.simulate import load_fdm
from msda.flight.trim import climbing_turn, trim
from msda.flight.trim_result import Trim


def write_flight_model(
    folder: str | Path,
    tables: AeroTables,
    geometry: AircraftGeometry,
    mass_groups: Mapping[str, tuple[float, float, float, float]],
    aircraft: Mapping,
    scenario: Mapping,
) -> PropulsionParams:
    """Write the JSBSim aircraft folder ``folder`` of one geometry, the autopilot included.

    Parameters
    ----------
    folder : path
        ``<root>/aircraft/<name>``: the aircraft's name is the folder's.
    tables : AeroTables
        The aero stage's tables (`msda.aircraft.aero.AeroModel`, or its Parquet files).
    geometry : AircraftGeometry
    mass_groups : mapping
        The mass model's groups (`msda.aircraft.mass.MassProperties.groups`).
    aircraft, scenario : mapping
        The config sections of those names.

    Returns
    -------
    PropulsionParams
        The engines and propellers written (their governor trims the start).
    """
    propulsion = propulsion_from_config(aircraft, scenario)
    limits = control_limits_from_config(aircraft)
    where = positions(geometry, mass_groups, aircraft["mass"]["loading"]["crew_x_ft"])
    folder = write_aircraft(
        folder,
        tables,
        where,
        propulsion,
        limits,
        extra_systems=(SYSTEM_NAME,),
    )
    write_autopilot(folder / "Systems", authorities(limits))
    return propulsion


def solve_start(
    folder: str | Path, scenario: Scenario, dt_s: float, propulsion: PropulsionParams
) -> tuple[object, Trim]:
    """Load the aircraft of ``folder`` at step ``dt_s`` and trim the scenario's climbing
    turn; returns the FDM (left at the trim) and the trim."""
    fdm = load_fdm(folder, dt_s)
    return fdm, trim(fdm, climbing_turn(scenario), propulsion.governor)


@dataclass(frozen=True)
class Anchor:
    """What anchoring to the paper's Table 2 needs (`msda.aircraft.anchoring`): the baseline
    geometry's derivatives and the Table 2 entries to anchor, per rad (all twelve for the
    paper's aircraft; one alone to measure what that entry does)."""

    baseline: Mapping[str, float]
    table2: Mapping[str, float]


def build_flight_model(
    folder: str | Path,
    tables: AeroTables,
    geometry: AircraftGeometry,
    mass_groups: Mapping[str, tuple[float, float, float, float]],
    aircraft: Mapping,
    scenario: Mapping,
    dt_s: float,
    anchor: Anchor | None = None,
) -> tuple[object, Trim, AeroTables]:
    """Everything the flight_model rule writes in one geometry's aircraft folder: the aircraft
    with its controllers (`write_flight_model`, whose parameters these are), and its trimmed
    start (`solve_start` at step ``dt_s``) as the folder's JSBSim initialize file.

    With ``anchor`` the aircraft's tables are anchored to Table 2 first, at the start's angle
    of attack: the anchored aircraft is trimmed once with the lift line's estimate of it,
    anchored again at the trim's alpha and trimmed again (the second trim moves alpha by a
    few thousandths of a degree: the anchoring moves the lateral tables, which a trim at zero
    sideslip barely feels).

    Returns
    -------
    fdm, start, tables
        The FDM, left at the trim; the trim; the tables the aircraft is built from.
    """
    own = tables
    if anchor is not None:
        tables = anchored_tables(own, anchor.baseline, anchor.table2)
        propulsion = write_flight_model(folder, tables, geometry, mass_groups, aircraft, scenario)
        _, first = solve_start(folder, Scenario.from_config(scenario), dt_s, propulsion)
        tables = anchored_tables(own, anchor.baseline, anchor.table2, first.alpha_deg)
    propulsion = write_flight_model(folder, tables, geometry, mass_groups, aircraft, scenario)
    fdm, start = solve_start(folder, Scenario.from_config(scenario), dt_s, propulsion)
    write_initialize(folder, start)
    return fdm, start, tables
