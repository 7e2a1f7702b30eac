"""Shared fixtures: the repository root and a fresh copy of the study config."""

import copy
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
CONFIG_DIR = ROOT / "config"


def read_study_config() -> dict:
    """config/config.yaml as read (not validated): a fresh copy each call, for the settings a
    test module needs before any fixture runs (their one home is that file)."""
    with (CONFIG_DIR / "config.yaml").open() as f:
        return yaml.safe_load(f)


@pytest.fixture(scope="session")
def base_config() -> dict:
    return read_study_config()


@pytest.fixture
def config(base_config) -> dict:
    """A deep copy of the study config that a test may change."""
    return copy.deepcopy(base_config)


def write_config(config: dict, folder: Path) -> Path:
    """Write ``config`` with the project's schema beside it; return the config path."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "schema.yaml").write_text((CONFIG_DIR / "schema.yaml").read_text())
    path = folder / "config.yaml"
    path.write_text(yaml.safe_dump(config, sort_keys=False))
    return path


AIRFRAME_NAME = "ka200"
AIRFRAME_DT_S = read_study_config()["flight"]["dt_s"]


def airframe_folder(root: Path) -> Path:
    """The folder of the airframe written under the JSBSim root ``root``."""
    from msda.aircraft.interface import aircraft_folder

    return aircraft_folder(root, AIRFRAME_NAME)


def load_airframe(root: Path):
    """A loaded FDM of the airframe written under ``root`` (step set before loading)."""
    from msda.flight.simulate import load_fdm

    return load_fdm(airframe_folder(root), AIRFRAME_DT_S)


@pytest.fixture(scope="session")
def baseline_model(base_config):
    """The baseline geometry's aero stage (`msda.aircraft.aero.analyse`), computed once."""
    from msda.aircraft import aero
    from msda.config import check

    c = base_config
    return aero.analyse(
        c["aircraft"], c["aero"], c["lattice"], c["scenario"], check(c).design_point("baseline")
    )


def propulsion(config: dict):
    """The engines and propellers of ``config``'s aircraft and scenario."""
    from msda.aircraft.jsbsim_model import propulsion_from_config

    return propulsion_from_config(config["aircraft"], config["scenario"])


def control_limits(config: dict):
    """The control limits of ``config``'s aircraft."""
    from msda.aircraft.interface import control_limits_from_config

    return control_limits_from_config(config["aircraft"])


def scenario(config: dict):
    """``config``'s scenario, typed."""
    from msda.flight.scenario import Scenario

    return Scenario.from_config(config["scenario"])


def governor(config: dict):
    """The propellers' governor of ``config``'s aircraft."""
    return propulsion(config).governor


def write_airframe(model, config: dict, root: Path, name: str = AIRFRAME_NAME, **options) -> Path:
    """Write the JSBSim aircraft of an aero model (no autopilot) under ``root``; return
    ``root``. ``options`` are `write_aircraft`'s."""
    from msda.aircraft import jsbsim_model as jm
    from msda.aircraft.interface import aircraft_folder

    pos = jm.positions(
        model.geometry, model.mass.groups, config["aircraft"]["mass"]["loading"]["crew_x_ft"]
    )
    jm.write_aircraft(
        aircraft_folder(root, name),
        jm.AeroTables.of(model),
        pos,
        **{"propulsion": propulsion(config), "limits": control_limits(config), **options},
    )
    return root


@pytest.fixture(scope="session")
def airframe_root(baseline_model, base_config, tmp_path_factory) -> Path:
    """A JSBSim root holding the baseline airframe (no autopilot) as ``aircraft/ka200``."""
    return write_airframe(baseline_model, base_config, tmp_path_factory.mktemp("airframe"))


@pytest.fixture(scope="session")
def baseline(base_config, baseline_model, tmp_path_factory):
    """The baseline aircraft folder, with the autopilot, and its trim, written as the
    flight_model rule writes them; and the checked study."""
    from msda.aircraft.interface import aircraft_folder
    from msda.aircraft.jsbsim_model import AeroTables
    from msda.config import check
    from msda.flight.flight_model import build_flight_model
    from msda.flight.trim_result import write_trim

    c, m = base_config, baseline_model
    root = tmp_path_factory.mktemp("jsbsim")
    folder = aircraft_folder(root, "baseline")
    _, start, _ = build_flight_model(
        folder,
        AeroTables.of(m),
        m.geometry,
        m.mass.groups,
        c["aircraft"],
        c["scenario"],
        c["flight"]["dt_s"],
    )
    trim_path = write_trim(start, root / "baseline.trim.json")
    return folder, trim_path, check(c)


def open_study_case(config: dict, baseline, state_name: str):
    """One baseline case opened as the tune and fly jobs open it, with ``config``'s
    scenario and flight sections."""
    from msda.flight.case import open_case
    from msda.flight.simulate import FlightSettings

    folder, trim_path, study = baseline
    return open_case(
        folder,
        trim_path,
        study.state_entry(config, state_name),
        scenario(config),
        FlightSettings.from_config(config["flight"]),
    )


#: The CI config: an overlay of the study's config (one design variable perturbed, 3
#: geometries and 24 cases, a short refinement search), which `snakemake --directory .test`
#: runs; the tests lay it over a workflow copy's config the same way.
CI_CONFIG = ROOT / ".test" / "config" / "config.yaml"


@pytest.fixture(scope="session")
def linear_model(base_config, baseline):
    """The baseline's linear model as the flight_model job writes and the tune job reads it."""
    from msda.flight.simulate import load_fdm
    from msda.flight.trim_result import read_trim
    from msda.linear.linearize import linear_table, linearize, read_linear_model
    from msda.tables import write_table

    folder, trim_path, _ = baseline
    fdm = load_fdm(folder, base_config["flight"]["dt_s"])
    path = trim_path.parent / "baseline.linear.parquet"
    write_table(linear_table(linearize(fdm, read_trim(trim_path))), path)
    return read_linear_model(path)


def study_surrogate(config: dict, baseline, model, state_name: str, dt_s: float | None = None):
    """One baseline case (`open_study_case`) and its surrogate, as the tune job builds it,
    at ``dt_s`` (the study's step by default)."""
    from msda.flight.trim_result import read_trim
    from msda.tuning.surrogate import case_surrogate

    case = open_study_case(config, baseline, state_name)
    surrogate = case_surrogate(
        case,
        model,
        read_trim(baseline[1]),
        control_limits(config),
        config["aircraft"]["jsbsim"]["propulsion"]["throttle_lag_s"],
        dt_s or config["flight"]["dt_s"],
    )
    return case, surrogate


def small_config(work: Path) -> dict:
    """Make ``work``'s config the CI config: the study's config with ``.test``'s overlay
    merged in as Snakemake merges a second configfile (`msda.config.merge`)."""
    from msda.config import merge, read_config_file

    path = work / "config" / "config.yaml"
    config = merge(read_config_file(path), read_config_file(CI_CONFIG))
    path.write_text(yaml.safe_dump(config, sort_keys=False))
    return config


#: The small study's run: started in the background once the session's tests are collected,
#: if any of them reads it (`small_study`), so that the tests that do not read it run while it
#: is computed.
_SMALL_STUDY: dict = {}


def _start_small_study(tmp_path_factory):
    from workflow_copy import BackgroundRun, copy_workflow

    work = copy_workflow(tmp_path_factory.mktemp("small-study"))
    small_config(work)
    _SMALL_STUDY["run"] = BackgroundRun(work, "-c2")
    return _SMALL_STUDY["run"]


def _reads_small_study(item) -> bool:
    return "small_study" in getattr(item, "fixturenames", ())


def pytest_collection_modifyitems(items):
    """The tests that read the small study last, in their own order."""
    items.sort(key=_reads_small_study)


def pytest_collection_finish(session):
    if not session.config.option.collectonly and any(map(_reads_small_study, session.items)):
        _start_small_study(session.config._tmp_path_factory)


def pytest_sessionfinish(session):
    run = _SMALL_STUDY.pop("run", None)
    if run is not None:
        run.stop()  # a session ended before the study (interrupted, -x): no job left running


@pytest.fixture(scope="session")
def small_study(tmp_path_factory) -> Path:
    """A workflow copy with the CI config, run once from an empty results/ (``-c2``)."""
    run = _SMALL_STUDY.get("run") or _start_small_study(tmp_path_factory)
    done = run.wait(timeout=1200)
    assert done.returncode == 0, done.stderr[-3000:]
    return run.workdir
