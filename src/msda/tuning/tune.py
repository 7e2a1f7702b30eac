"""A case's gains as rule ``tune`` makes them (docs/method.md#gain-tuning): Ziegler-Nichols by
relay experiments (`msda.tuning.relay`), refined to a verified optimum where they miss their
tolerance (`msda.tuning.refinement`, its global search on the case's linear surrogate,
`msda.tuning.surrogate`). The tune job and the attribution of a model difference to one
Table 2 entry (`msda.comparison.attribution`) both call `tune_gains`, so a case is tuned one way.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

from msda.aircraft.interface import control_limits_from_config
from msda.flight.case import Case, open_case
from msda.flight.gains import Gains, gains_from_rows
from msda.flight.loops import authorities
from msda.flight.scenario import Scenario
from msda.flight.simulate import FlightSettings
from msda.flight.trim_result import read_trim
from msda.linear.linearize import read_linear_model
from msda.tuning.gains_table import gains_table
from msda.tuning.margins import GainMargin, MarginSettings, loop_margins
from msda.tuning.refinement import Refinement, RefineSettings, refine_case
from msda.tuning.relay import RelaySettings, TunedLoop, tune_case
from msda.tuning.surrogate import Surrogate, case_surrogate


@dataclass(frozen=True)
class TunedCase:
    """What tuning one case gave.

    Attributes
    ----------
    case : Case
        The case at the study's step (its simulator counts the JSBSim flights tuning made).
    surrogate : Surrogate
        The case's linear surrogate (it counts the seconds its batched flights took).
    tuned : dict
        Each loop's Ziegler-Nichols result.
    refinement : Refinement
    margins : dict
        The gain margin of each refined loop's final gains (`msda.tuning.margins`).
    rows : list of dict
        The gains table (`msda.flight.gains.gains_table`), as the tune rule writes it.
    gains : dict
        The final controllers, as the fly rule reads them from that table.
    """

    case: Case
    surrogate: Surrogate
    tuned: dict[str, TunedLoop]
    refinement: Refinement
    margins: dict[str, GainMargin]
    rows: list[dict]
    gains: dict[str, Gains]


def tune_gains(
    aircraft_dir: str | Path,
    trim_path: str | Path,
    linear_path: str | Path,
    state: dict,
    settings: Mapping[str, Mapping],
    warm: dict[str, Gains] | None = None,
) -> TunedCase:
    """Tune one case: its loops by relay, then the refinement of those that miss their
    tolerance, from the warm start ``warm`` too (the baseline geometry's gains for the same
    state, where config ``tuning.refine.warm_start`` asks for them), and the gain margin of
    each refined loop.

    Parameters
    ----------
    aircraft_dir, trim_path, linear_path : path
        The aircraft folder (named by its geometry: the refinement's starts are seeded from
        the case's name), its trim and its linear model about the trim (the tables the
        flight_model rule writes).
    state : dict
        `msda.config.Study.state_entry`.
    settings : mapping
        The config sections ``aircraft``, ``scenario``, ``flight`` and ``tuning``.
    """
    refine = RefineSettings.from_config(settings["tuning"]["refine"])
    scenario = Scenario.from_config(settings["scenario"])
    case = open_case(
        aircraft_dir, trim_path, state, scenario, FlightSettings.from_config(settings["flight"])
    )
    tuned = tune_case(case, RelaySettings.from_config(settings["tuning"]))
    limits = control_limits_from_config(settings["aircraft"])
    surrogate = case_surrogate(
        case,
        read_linear_model(linear_path),
        read_trim(trim_path),
        limits,
        settings["aircraft"]["jsbsim"]["propulsion"]["throttle_lag_s"],
        refine.surrogate.dt_s,
    )
    refinement = refine_case(case, surrogate, tuned, authorities(limits), refine, warm)
    margins = loop_margins(
        case,
        refinement.gains,
        [name for name, account in refinement.loops.items() if account.refined],
        refinement.final_flight.departed,
        MarginSettings.from_config(settings["tuning"]["margin"]),
    )
    rows = gains_table(tuned, refinement, refine.tolerance_rms, margins)
    return TunedCase(case, surrogate, tuned, refinement, margins, rows, gains_from_rows(rows))
