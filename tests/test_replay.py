"""The replay of a case in stock JSBSim (msda.flight.replay) against msda's own flight.

Reference: msda's flight of the same case (`msda.flight.case.Case.fly`), which the replay
script must reproduce without msda: the issue's tolerance is 0.1 deg of bank and 5 ft/min of
Ps over the metric window. msda's restart evaluates the FDM at dt = 0 where a script can
only run frames, so the replay is not bitwise; what is claimed
(docs/method.md#replay-in-stock-jsbsim) and tested here is that every recorded column stays
within 1e-6 of msda's, relative to its largest magnitude, over the whole flight: a frame's
shift of the engine failure or a missed property would show far above that.
"""

import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import open_study_case

from msda.aircraft import properties as prop
from msda.aircraft.interface import aircraft_folder, jsbsim_root
from msda.aircraft.jsbsim_model import propulsion_from_config
from msda.flight import replay
from msda.flight.case import open_case
from msda.flight.gains import Gains
from msda.flight.metrics import case_metrics
from msda.flight.restart import initial_state_xml, trim_state
from msda.flight.scenario import Scenario
from msda.flight.simulate import FlightSettings, load_fdm
from msda.flight.trim import trim
from msda.flight.trim_result import TrimCondition, read_trim, write_trim
from msda.tables import read_table
from msda.tuning.relay import RelaySettings, tune_case

STATES = ("N", "S1", "S2", "S3", "S4", "S5", "S6", "S7")
RELATIVE_TOLERANCE = 1e-6
BANK_TOLERANCE_DEG = 0.1
PS_TOLERANCE_FPM = 5.0

#: Controllers for the loops whose relay finds no ultimate point on the baseline (rudder to
#: bank in S3 and S4, differential thrust to bank in S6, the airspeed loop of S3, S4 and S7):
#: lead-lag controllers of the kind the refinement finds (rudder and airspeed rounded from a
#: study run's baseline S4 optimum) and a proportional-integral one for differential thrust.
#: Any gains would do, the replay must fly what msda flies whatever they are; these close the
#: loops with the lead-lag filter on, which Ziegler-Nichols gains never use.
STATED = {
    ("bank", "rudder"): Gains(0.027, 0.016, 0.037, 5.9, 0.26, 0.79, 13.8),
    ("airspeed", "elevator"): Gains(0.020, 0.014, 0.026, 9.3, 0.34, 0.32, 7.3),
    ("bank", "differential_thrust"): Gains(-0.05, -0.01),
}


def case_gains(case, config) -> dict[str, Gains]:
    """Ziegler-Nichols gains where the relay finds them, `STATED` elsewhere."""
    tuned = tune_case(case, RelaySettings.from_config(config["tuning"]))
    gains = {}
    for name, t in tuned.items():
        if t.effector is None:
            continue
        found = t.relay is not None and t.relay.oscillated
        gains[name] = t.gains if found else STATED[(name, t.effector)]
    return gains


def assert_replays(history: dict, flight, config) -> dict[str, float]:
    """``history`` (a replay's, from t = 0) matches msda's ``flight`` over what msda flew;
    returns the largest differences."""
    msda = flight.history
    n = len(msda["t_s"])
    assert len(history["t_s"]) >= n
    replayed = {c: v[:n] for c, v in history.items()}
    np.testing.assert_allclose(replayed["t_s"], msda["t_s"], rtol=0, atol=1e-9)
    worst = {}
    for column, values in msda.items():
        scale = 1.0 + np.max(np.abs(values))
        worst[column] = float(np.max(np.abs(replayed[column] - values)) / scale)
        assert worst[column] <= RELATIVE_TOLERANCE, (column, worst[column])
    scenario = Scenario.from_config(config["scenario"])
    reason = flight.departure_reason
    ps = [case_metrics(h, scenario, config["safety"], reason)["ps_fpm"] for h in (replayed, msda)]
    bank = float(np.max(np.abs(replayed["phi_deg"] - msda["phi_deg"])))
    assert bank < BANK_TOLERANCE_DEG
    assert abs(ps[0] - ps[1]) < PS_TOLERANCE_FPM
    return {"bank_deg": bank, "ps_fpm": abs(ps[0] - ps[1]), **worst}


@pytest.mark.parametrize("state", STATES)
def test_replay_flies_the_case_as_msda_does(config, baseline, state):
    case = open_study_case(config, baseline, state)
    gains = case_gains(case, config)
    flight = case.fly(gains)
    root, geometry = jsbsim_root(baseline[0])
    script = replay.write_replay(case, gains, replay.script_path(root, geometry, state))
    before = sorted(root.rglob("*"))
    history = replay.fly_script(script, root, case.simulator.record_hz)
    assert sorted(root.rglob("*")) == before  # flying a script writes nothing into its root
    found = assert_replays(history, flight, config)
    print(
        f"{state} ({flight.history['t_s'][-1]:.1f} s flown {flight.departure_reason}): "
        f"bank {found['bank_deg']:.1e} deg, Ps {found['ps_fpm']:.1e} ft/min, largest relative "
        f"difference {max(v for k, v in found.items() if k not in ('bank_deg', 'ps_fpm')):.1e}"
    )


def test_stock_jsbsim_command_flies_the_case(config, baseline, tmp_path):
    """The ``jsbsim`` command the PyPI package installs (its Python console), as a user runs
    it, on the engine-out state: the CSV the script's output writes is msda's flight."""
    command = Path(sys.executable).with_name("jsbsim")
    assert command.is_file(), f"{command}: the jsbsim package installs this console command"
    case = open_study_case(config, baseline, "S1")
    gains = case_gains(case, config)
    flight = case.fly(gains)
    root, geometry = jsbsim_root(baseline[0])
    replay.write_replay(case, gains, replay.script_path(root, geometry, "S1"))
    out = tmp_path / "S1.csv"
    run = subprocess.run(
        [
            str(command),
            f"--root={root}",
            f"--script={replay.SCRIPTS_FOLDER}/{geometry}/S1.xml",
            f"--outputlogfile={out}",
            "--nohighlight",
        ],
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 0, run.stdout[-2000:] + run.stderr[-2000:]
    assert "scenario start (t = 0)" in run.stdout  # the events announce themselves
    assert_replays(replay.read_output(out), flight, config)


def test_replay_of_a_start_trimmed_with_a_dead_engine(config, baseline, tmp_path):
    """The restart's other branch (a dead engine's propeller spun up under power, then cut:
    two spin-ups) replays too. Not a study case: every study flight starts from the nominal
    trim."""
    folder = aircraft_folder(tmp_path, "baseline")
    shutil.copytree(baseline[0], folder)
    start = trim(
        load_fdm(folder, config["flight"]["dt_s"]),
        TrimCondition(5000.0, 140.0, throttle=1.0, beta_deg=None, failed_engine="left"),
        propulsion_from_config(config["aircraft"], config["scenario"]).governor,
    )
    assert start.converged
    trim_path = write_trim(start, tmp_path / "trim.json")
    replay.write_initialize(folder, start)
    case = open_case(
        folder,
        trim_path,
        baseline[2].state_entry(config, "S1"),
        Scenario.from_config(config["scenario"]),
        FlightSettings.from_config(config["flight"]),
    )
    flight = case.fly({})
    script = replay.write_replay(case, {}, replay.script_path(tmp_path, "baseline", "S1"))
    assert "restart: spin-up 2 of 2" in script.read_text()
    assert_replays(replay.fly_script(script, tmp_path, case.simulator.record_hz), flight, config)


def test_initialize_file_is_the_start_the_restart_loads(config, baseline, tmp_path):
    folder, trim_path, _ = baseline
    text = replay.initialize_path(folder).read_text()
    assert text == initial_state_xml(trim_state(read_trim(trim_path)))
    # JSBSim reads it back as the trimmed state
    start = read_trim(trim_path)
    fdm = load_fdm(folder, config["flight"]["dt_s"])
    assert fdm.load_ic(replay.INITIALIZE_NAME, True)
    fdm.run_ic()
    assert fdm[prop.PHI_DEG] == pytest.approx(start.phi_deg, abs=1e-9)
    assert fdm[prop.TRUE_AIRSPEED_FPS] == pytest.approx(start.true_airspeed_fps, rel=1e-12)
    assert fdm[prop.ALTITUDE_FT] == pytest.approx(start.altitude_ft, abs=1e-6)
    assert fdm[prop.ALPHA_DEG] == pytest.approx(start.alpha_deg, abs=1e-9)


def test_script_refuses_an_aircraft_without_its_start(config, baseline, tmp_path):
    folder = aircraft_folder(tmp_path, "baseline")
    shutil.copytree(baseline[0], folder)
    case = open_case(
        folder,
        baseline[1],
        baseline[2].state_entry(config, "N"),
        Scenario.from_config(config["scenario"]),
        FlightSettings.from_config(config["flight"]),
    )
    initialize = replay.initialize_path(folder)
    initialize.write_text(initialize.read_text().replace("5000.0", "6000.0"))
    with pytest.raises(ValueError, match="is not the trimmed start"):
        replay.replay_script(case, {})
    initialize.unlink()
    with pytest.raises(FileNotFoundError, match="initialize file is missing"):
        replay.replay_script(case, {})


def _refined_case_that_holds(results: Path) -> tuple[str, str]:
    """The first case of a study (by geometry, then state) with a refined loop whose final
    flight does not depart: a departing flight (bank past 120 deg, alpha past 30) amplifies
    the replay's differences in the last bits (1e-11 deg) beyond any fixed tolerance, and
    which cases of the CI config's short search depart is the optimizer's, not the replay's."""
    for path in sorted((results / "gains").glob("*/*.parquet")):
        rows = read_table(path)
        if rows["refined"].any() and not rows["departed"].any():
            return path.parent.name, path.stem
    raise AssertionError(f"no refined case in {results} holds its flight")


@pytest.mark.slow
def test_workflow_scripts_replay_the_stored_flights(small_study):
    """Rule fly's script of a case replays the flight it stored: Ziegler-Nichols gains, and
    a refined case's tuned gains."""
    results = small_study / "results"
    config = yaml.safe_load((small_study / "config" / "config.yaml").read_text())
    for geometry, state in (("baseline", "S1"), _refined_case_that_holds(results)):
        stored = read_table(results / "flights" / geometry / f"{state}.parquet")
        script = replay.script_path(results, geometry, state)
        history = replay.fly_script(script, results, config["flight"]["record_hz"])
        n = len(stored)
        for column in stored.columns:
            values = stored[column].to_numpy()
            difference = np.max(np.abs(history[column][:n] - values))
            assert difference <= RELATIVE_TOLERANCE * (1.0 + np.max(np.abs(values))), column
