"""msda as a library: the study's stages in a few calls (docs/library.md).

A case of a new or changed geometry, from the config::

    import msda

    config = msda.load_config("config/config.yaml")
    aero = msda.analyse(config, "baseline")                    # the aero stage
    aircraft = msda.build_aircraft(config, "baseline", "work", aero)  # JSBSim aircraft, trim
    case = msda.open_case(config, aircraft, "S1")
    gains = msda.ziegler_nichols(config, case)                 # relay tuning
    history = msda.fly(case, gains)                            # a pandas DataFrame
    msda.metrics(config, history)                              # Ps, bank deviation, safe ...
    msda.write_replay(case, gains, "work")     # for jsbsim --root=work --script=scripts/...

A case the study stored, re-flown with its tuned gains::

    aircraft = msda.stored_aircraft("results", "wing_span_low")
    case = msda.open_case(config, aircraft, "S4")
    history = msda.fly(case, msda.stored_gains("results", "wing_span_low", "S4"))

A model variant's case: its config, and its folder where the variant reruns the stage::

    paper = msda.load_config("config/config.yaml", variant="paper_table2")
    aircraft = msda.stored_aircraft("results/variants/paper_table2", "baseline")

Each function is one step of the workflow's rules, calling the same msda code the rule's
script calls, so a flight flown here is the study's flight of that case, to the last bit.
The functions are also ``msda.<name>`` (imported on first use, so ``import msda`` stays
cheap). A folder ``build_aircraft`` writes is laid out as the study's ``results/``, so
`stored_aircraft` opens either.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from msda.config import BASELINE, ConfigError, Study, load

if TYPE_CHECKING:
    import pandas as pd

    from msda.aircraft.aero import AeroModel
    from msda.flight.case import Case
    from msda.flight.gains import Gains


@dataclass(frozen=True)
class Config:
    """A study config, validated against its schema and checked (`msda.config.load`).

    Attributes
    ----------
    path : Path
        The config file (its schema, ``schema.yaml``, beside it).
    values : dict
        The validated config, as the workflow sees it.
    study : msda.config.Study
        Its geometry, state and component ids.
    """

    path: Path
    values: dict
    study: Study


def load_config(path: str | Path = "config/config.yaml", variant: str | None = None) -> Config:
    """Read, validate and check a study config, as the workflow does before any job runs;
    with ``variant``, the config of that model variant (config ``variants``: the overlay
    merged in and checked as the workflow does, docs/method.md#model-variants).

    Raises
    ------
    msda.config.ConfigError
        Naming the field, the value and what is allowed, or the variant if the config has
        none of that name.
    """
    values, study = load(path)
    if variant is not None:
        from msda.variants import variant_model

        overlays = values["variants"]
        if variant not in overlays:
            raise ConfigError(
                f"variants: no variant {variant!r} in {path}; variants: "
                f"{', '.join(overlays) or 'none'}"
            )
        main = _main_model(values, study)
        model = variant_model(variant, overlays[variant], main, Path(path).parent / "schema.yaml")
        values, study = model.config, model.study
    return Config(Path(path), values, study)


def _main_model(values: dict, study: Study):
    from msda.variants import MAIN, MAIN_ROOT, RULES, Model

    return Model(MAIN, MAIN_ROOT, values, study, frozenset(RULES))


def analyse(config: Config, geometry: str = "baseline") -> AeroModel:
    """The aero stage of one geometry (rule ``aero``): its geometry, mass properties,
    vortex-lattice and body aerodynamics and drag polar (`msda.aircraft.aero.AeroModel`).

    ``geometry`` is an id of the study (``baseline``, ``<variable>_low``, ``<variable>_high``).
    """
    from msda.aircraft.aero import analyse as aero_stage

    c = config.values
    return aero_stage(
        c["aircraft"], c["aero"], c["lattice"], c["scenario"], config.study.design_point(geometry)
    )


@dataclass(frozen=True)
class Aircraft:
    """One geometry's JSBSim aircraft and its trimmed start, as rule ``aircraft`` writes
    them.

    Attributes
    ----------
    geometry : str
    folder : Path
        The JSBSim aircraft folder (``<results>/aircraft/<geometry>``), with the trimmed
        start as its initialize file (``trim.xml``).
    trim : Path
        The trimmed start as JSON (``<results>/trim/<geometry>.json``).
    """

    geometry: str
    folder: Path
    trim: Path


def _aircraft_at(results: str | Path, geometry: str) -> Aircraft:
    """Where rule ``aircraft`` writes ``geometry``'s aircraft in a results folder."""
    from msda.aircraft.interface import aircraft_folder

    results = Path(results)
    return Aircraft(
        geometry, aircraft_folder(results, geometry), results / "trim" / f"{geometry}.json"
    )


def build_aircraft(
    config: Config, geometry: str, results: str | Path, aero: AeroModel | None = None
) -> Aircraft:
    """The aircraft stage of one geometry (rule ``aircraft``, without the linearization):
    the JSBSim aircraft with its controllers and its trimmed start, written under
    ``results`` where the study writes them (``aircraft/<geometry>/``,
    ``trim/<geometry>.json``).

    ``aero`` is the geometry's `analyse` (computed if not given). Where the config anchors
    to the paper's Table 2 (``anchoring.table2``, a variant's), the aircraft is anchored as
    the workflow anchors it, to the increments from the baseline geometry's `analyse`.
    """
    from msda.aircraft.anchoring import table2_per_rad
    from msda.aircraft.jsbsim_model import AeroTables
    from msda.flight.flight_model import Anchor, build_flight_model
    from msda.flight.trim_result import write_trim

    aero = analyse(config, geometry) if aero is None else aero
    c = config.values
    anchor = None
    if c["anchoring"]["table2"]:
        baseline = aero if geometry == BASELINE else analyse(config, BASELINE)
        anchor = Anchor(baseline.derivatives, table2_per_rad(c["published"]["table2"]))
    aircraft = _aircraft_at(results, geometry)
    _, start, _ = build_flight_model(
        aircraft.folder,
        AeroTables.of(aero),
        aero.geometry,
        aero.mass.groups,
        c["aircraft"],
        c["scenario"],
        c["flight"]["dt_s"],
        anchor,
    )
    write_trim(start, aircraft.trim)
    return aircraft


def stored_aircraft(results: str | Path, geometry: str) -> Aircraft:
    """The aircraft and trimmed start of ``geometry`` in a results folder.

    Raises
    ------
    FileNotFoundError
        Naming the missing file and the command that writes it.
    """
    aircraft = _aircraft_at(results, geometry)
    for path in (aircraft.folder, aircraft.trim):
        if not path.exists():
            raise FileNotFoundError(
                f"{path}: not found; the study writes it with `snakemake -c2 "
                f"{Path(results).as_posix()}/trim/{geometry}.json` (or `make study`)"
            )
    return aircraft


def open_case(config: Config, aircraft: Aircraft, state: str) -> Case:
    """The case (``aircraft``, ``state``) ready to fly, as rules ``tune`` and ``fly`` open
    it: the aircraft loaded and restarting from its trim, the state's failures and loop
    routes, the scenario and the setpoints of ``config`` (`msda.flight.case.Case`).

    Raises
    ------
    msda.config.ConfigError
        If ``state`` is not a state of the config.
    """
    from msda.flight.case import open_case as open_flight_case
    from msda.flight.scenario import Scenario
    from msda.flight.simulate import FlightSettings

    study, c = config.study, config.values
    if state not in study.state_ids:
        raise ConfigError(f"unknown state {state!r}; states: {', '.join(study.state_ids)}")
    return open_flight_case(
        aircraft.folder,
        aircraft.trim,
        study.state_entry(c, state),
        Scenario.from_config(c["scenario"]),
        FlightSettings.from_config(c["flight"]),
    )


def stored_gains(results: str | Path, geometry: str, state: str) -> dict[str, Gains]:
    """The tuned gains of a case in a results folder (``gains/<geometry>/<state>.parquet``,
    rule ``tune``): every loop that has an effector in the state.

    Raises
    ------
    FileNotFoundError
        Naming the missing table and the command that writes it.
    """
    from msda.flight.gains import read_gains

    path = Path(results) / "gains" / geometry / f"{state}.parquet"
    if not path.is_file():
        raise FileNotFoundError(
            f"{path}: not found; the study writes it with "
            f"`snakemake -c2 results/gains/{geometry}/{state}.parquet` (or `make study`)"
        )
    return read_gains(path)


def ziegler_nichols(config: Config, case: Case) -> dict[str, Gains]:
    """The case's Ziegler-Nichols gains from the relay experiments (`msda.tuning.relay`),
    the first stage of rule ``tune``, without its refinement: every loop that has an
    effector in the state (zero gains where the relay found no ultimate point)."""
    from msda.tuning.relay import RelaySettings, tune_case

    tuned = tune_case(case, RelaySettings.from_config(config.values["tuning"]))
    return {name: t.gains for name, t in tuned.items() if t.effector is not None}


def fly(case: Case, gains: dict[str, Gains]) -> pd.DataFrame:
    """Fly the case's scenario with ``gains`` (loops without gains stay open), as rule
    ``fly`` does: the time history (the columns of `msda.flight.simulate.RECORD`, at the
    config's record rate), with ``attrs["case"]`` (``<geometry>/<state>``) and
    ``attrs["departure_reason"]`` (empty for a flight that ran its course)."""
    import pandas as pd

    flight = case.fly(gains)
    history = pd.DataFrame(flight.history)
    history.attrs["case"] = case.key
    history.attrs["departure_reason"] = flight.departure_reason
    return history


def write_replay(case: Case, gains: dict[str, Gains], results: str | Path) -> Path:
    """Write the case's replay script for stock JSBSim with ``gains`` where rule ``fly``
    writes it, ``<results>/scripts/<geometry>/<state>.xml`` (`msda.flight.replay`): then
    ``jsbsim --root=<results> --script=scripts/<geometry>/<state>.xml`` flies the case
    without msda. ``results`` must hold the case's aircraft (`build_aircraft`,
    `stored_aircraft`)."""
    from msda.flight.replay import script_path
    from msda.flight.replay import write_replay as write_script

    geometry = case.simulator.folder.name
    return write_script(case, gains, script_path(results, geometry, case.state.name))


def metrics(config: Config, history: pd.DataFrame) -> dict[str, float | bool | str]:
    """The metrics rule ``fly`` records of a flight `fly` returned: ``ps_fpm``,
    ``phi_dev_deg``, ``safe``, ``j`` and the rest (`msda.flight.metrics.case_metrics`)."""
    from msda.flight.metrics import case_metrics
    from msda.flight.scenario import Scenario

    c = config.values
    return case_metrics(
        {column: history[column].to_numpy() for column in history.columns},
        Scenario.from_config(c["scenario"]),
        c["safety"],
        history.attrs.get("departure_reason", ""),
    )
