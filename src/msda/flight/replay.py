"""A study case replayed in stock JSBSim: the geometry's initialize file and the case's script.

The aircraft folder (`msda.aircraft.jsbsim_model`) loads in any JSBSim, but a study flight is
more than the aircraft: the trimmed start, msda's restart from it (`msda.flight.restart`),
the state's failure flags and loop routes (`msda.flight.states`), the setpoints and the
tuned gains (`msda.flight.simulate.Simulator.prepare`). This module writes them as JSBSim's
own files, so that the stock command

    jsbsim --root=results --script=scripts/<geometry>/<state>.xml

flies the case as msda flies it (docs/method.md#replay-in-stock-jsbsim).

- **The initialize file** (`write_initialize`): the trimmed start, in JSBSim's version-2
  format, the very text msda's restart loads (`msda.flight.restart.initial_state_xml`),
  written in the aircraft folder as ``trim.xml``, where JSBSim looks for the file a script's
  ``<use initialize="trim"/>`` names. One per geometry: every state starts from the
  geometry's nominal trim (docs/method.md#flight-scenario).
- **The script** (`replay_script`) is not a second implementation of the restart but a record
  of it. msda prepares the case once through a stand-in FDM (`_Recorder`) that passes every
  call on and notes every property write, every step (``run``) and every evaluation at
  dt = 0 (``run_ic``); the script is that record, written as events:

  1. the writes before the first evaluation (the trimmed controls) are the script's initial
     property values, which JSBSim sets before its ``run_ic``;
  2. the propeller brake (the writes up to its release) is the first event; it ends, as in
     msda, when both propellers turn at exactly 0 rpm (a condition, so the frames it takes
     are JSBSim's: none on a freshly loaded FDM, whose propellers are at rest);
  3. each batch of writes between recorded frames (the spin-up) is an event, the next one
     firing after exactly as many frames as msda ran;
  4. msda's closing evaluations at dt = 0 (the blade-angle balance and the alpha-dot
     settling) have no script equivalent: a script acts only inside frames. The balanced
     blade angles msda found are set, and `settle_frames` frames with the equations of
     motion still frozen stand for the evaluations: alpha-dot (computed from the previous
     frame's accelerations) converges over them as it does over msda's repeated ``run_ic``,
     and the equations' integrator history fills with the settled derivatives;
  5. the writes after the last evaluation (the governor at the rpm reached, the state, the
     setpoints, the gains) and the release of the integrators are the scenario-start event.

Every value the script sets is the one msda set (written to 17 significant digits, which
JSBSim reads back exactly). The integrator switches (``simulation/integrator/*``) are
ordinary writable properties, set by an event like any other.

**Time.** ``simulation/sim-time-sec`` is read-only: a script cannot restart the clock at 0
after the restart as msda does. The script therefore starts at t = -S dt, S the restart's
frames (made a whole number of record intervals, so JSBSim's CSV rows fall on msda's 10 Hz
grid), and the scenario starts at t = 0 to within JSBSim's accumulated rounding (1e-15 s).
The one property that is a time, the engine failure time, is set to the middle of the
frame in which msda's failure happens, so that rounding cannot move it by a frame.

**What is not bitwise.** The stand-ins of step 4 leave alpha-dot and the propeller rpm
within rounding of msda's (the balanced propellers absorb their engine's power to 1e-6
ft lb/s, so their rpm hardly moves over the settling frames); tests/test_replay.py measures
the difference over a flight of every state.
"""

from __future__ import annotations

import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from msda.aircraft import properties as prop
from msda.flight.gains import Gains
from msda.flight.restart import initial_state_xml, trim_state
from msda.flight.simulate import RECORD, silent_fdm
from msda.tables import write_text

if TYPE_CHECKING:
    from msda.flight.case import Case

#: The initialize file's name (without ``.xml``) in every aircraft folder: the trimmed start.
INITIALIZE_NAME = "trim"
#: The scripts' folder under the JSBSim root (JSBSim's own layout: ``aircraft/``, ``scripts/``).
SCRIPTS_FOLDER = "scripts"
#: Frames, at least, that stand for msda's closing evaluations at dt = 0: alpha-dot contracts
#: by a factor of about 250 per frame (`msda.flight.restart.settle_alphadot`), so after 8 it
#: is settled to machine precision.
MIN_SETTLE_FRAMES = 8


def initialize_path(aircraft_folder: str | Path) -> Path:
    """The initialize file of the aircraft in ``aircraft_folder``."""
    return Path(aircraft_folder) / f"{INITIALIZE_NAME}.xml"


def write_initialize(aircraft_folder: str | Path, trim_result) -> Path:
    """Write the trimmed start ``trim_result`` (`msda.flight.trim.Trim`) as the aircraft's
    JSBSim initialize file; return its path."""
    return write_text(initial_state_xml(trim_state(trim_result)), initialize_path(aircraft_folder))


def script_path(root: str | Path, geometry: str, state: str) -> Path:
    """Where the replay script of (``geometry``, ``state``) lives under the JSBSim root."""
    return Path(root) / SCRIPTS_FOLDER / geometry / f"{state}.xml"


class _Recorder:
    """Stands in for an FDM: passes every call on to it and notes what changes it."""

    def __init__(self, fdm):
        self._fdm = fdm
        self.ops: list[tuple] = []

    def __getitem__(self, name: str) -> float:
        return self._fdm[name]

    def __setitem__(self, name: str, value: float) -> None:
        self._fdm[name] = value
        self.ops.append(("set", name, float(value)))

    def run(self) -> bool:
        self.ops.append(("run",))
        return self._fdm.run()

    def run_ic(self) -> bool:
        self.ops.append(("run_ic",))
        return self._fdm.run_ic()

    def load_ic(self, path, use_aircraft_path: bool) -> bool:
        self.ops.append(("load_ic", Path(path).read_text()))
        return self._fdm.load_ic(path, use_aircraft_path)

    def reset_to_initial_conditions(self, mode: int) -> None:
        self.ops.append(("reset",))
        self._fdm.reset_to_initial_conditions(mode)

    def set_sim_time(self, t_s: float) -> None:
        self.ops.append(("sim_time", float(t_s)))
        self._fdm.set_sim_time(t_s)

    def get_delta_t(self) -> float:
        return self._fdm.get_delta_t()


@dataclass(frozen=True)
class _Event:
    """One script event: its writes, made ``after_frames`` frames after the previous event's
    (0: in the same frame), once its further ``tests`` hold; ``notes`` comment a write."""

    name: str
    description: str
    writes: dict[str, float]
    after_frames: int
    tests: tuple[str, ...] = ()
    notes: dict[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class _Restart:
    """msda's recorded preparation of a case, in the script's terms."""

    initialize_xml: str
    initial: dict[str, float]
    brake: dict[str, float]
    spin_ups: list[tuple[dict[str, float], int]]  # writes, frames flown with them
    balance: dict[str, float]
    start: dict[str, float]  # in msda's scenario time (the failure time not yet moved)


class RecordError(RuntimeError):
    """msda's restart no longer has the shape a replay script is written from."""


def _put(writes: dict[str, float], name: str, value: float) -> None:
    writes.pop(name, None)  # the last write decides; keep the order of last writes
    writes[name] = value


def _parse(ops: list[tuple]) -> _Restart:
    """Sort the recorded operations into the restart's steps (see the module docstring)."""
    integrators = dict.fromkeys(prop.INTEGRATORS, None)
    ic_text = None
    initial: dict[str, float] = {}
    brake: dict[str, float] = {}
    spin_ups: list[tuple[dict[str, float], int]] = []
    final: list[tuple] = []  # the operations after the last recorded frame
    step = "initial"
    writes: dict[str, float] = {}
    frames = 0
    for op in ops:
        kind = op[0]
        if kind == "load_ic":
            ic_text = op[1]
            continue
        if kind == "reset":
            if step != "initial":
                raise RecordError("the FDM was reset in the middle of the restart")
            continue
        if kind == "set" and op[1] in integrators:
            integrators[op[1]] = op[2]
            if step == "brake" and op[2] == 0.0:
                _put(brake, op[1], 0.0)  # the equations freeze with the brake
            continue
        if kind == "run" and any(v != 0.0 for v in integrators.values()):
            raise RecordError("a recorded frame integrated the equations of motion")
        if step == "initial":
            if kind == "set":
                _put(initial, op[1], op[2])
            elif kind == "run_ic":
                step = "brake"
            else:
                raise RecordError(f"{kind} before the restart's first evaluation")
        elif step == "brake":
            if kind == "set" and op[1] == prop.PROPELLER_BRAKE and op[2] == 0.0:
                step, writes = "spin-up", {op[1]: op[2]}
            elif kind == "set":
                _put(brake, op[1], op[2])
            elif kind != "run":  # the brake's frames end on the rpm condition, not counted
                raise RecordError(f"{kind} while the propeller brake is on")
        elif step == "spin-up":
            if kind == "run":
                frames += 1
                continue
            if frames:  # the first operation after a run of frames: a spin-up done
                spin_ups.append((writes, frames))
                writes, frames = {}, 0
            if kind == "set":
                _put(writes, op[1], op[2])
            elif spin_ups:  # the closing evaluations, with the writes made before them
                step = "final"
                final = [("set", n, v) for n, v in writes.items()] + [op]
            else:
                raise RecordError(f"{kind} before the propellers spun up")
        elif kind == "run":
            raise RecordError("a frame after the restart's closing evaluations")
        else:
            final.append(op)
    if step != "final" or ic_text is None:
        raise RecordError(f"the recorded restart ended in its {step} step")
    last_ic = max(i for i, op in enumerate(final) if op[0] == "run_ic")
    zero = [i for i, op in enumerate(final) if op[0] == "sim_time"]
    if len(zero) != 1 or zero[0] < last_ic or final[zero[0]][1] != 0.0:
        raise RecordError("the scenario clock was not started once, at 0, after the restart")
    balance: dict[str, float] = {}
    start: dict[str, float] = {}
    for i, op in enumerate(final):
        if op[0] == "set":
            _put(balance if i < last_ic else start, op[1], op[2])
    for name, value in integrators.items():
        _put(start, name, value)  # the values msda's restart left: the aircraft's own
    return _Restart(ic_text, initial, brake, spin_ups, balance, start)


def _accumulated_times(start_s: float, dt_s: float, frames: int) -> list[float]:
    """JSBSim's clock over ``frames`` frames from ``start_s``: it adds dt once per frame."""
    times = [start_s]
    for _ in range(frames):
        times.append(times[-1] + dt_s)
    return times


def _failure_frame(t_s: float, dt_s: float) -> int:
    """The first frame of msda's flight whose clock (from 0) has reached ``t_s``."""
    clock, k = 0.0, 0
    while clock < t_s:
        clock += dt_s
        k += 1
    return k


def _element(parent, tag: str, text: str | None = None, **attributes) -> ET.Element:
    e = ET.SubElement(parent, tag, {k: str(v) for k, v in attributes.items()})
    if text is not None:
        e.text = text
    return e


def _number(value: float) -> str:
    if not np.isfinite(value):
        raise ValueError(f"a replay script cannot set the non-finite value {value}")
    return repr(float(value))


def replay_script(case: Case, gains: dict[str, Gains]) -> str:
    """The replay script (XML text) of ``case`` flown with ``gains``.

    Prepares the case once on its simulator's FDM through a recorder and writes what msda
    did (module docstring). The aircraft folder must hold the initialize file
    (`write_initialize`) of the trim the case starts from.

    Raises
    ------
    FileNotFoundError, ValueError
        If the aircraft folder's initialize file is missing or is not this case's start.
    RecordError
        If msda's restart no longer has the shape the script is written from.
    """
    restart = _recorded_restart(case, gains)
    clock = _ScriptClock.of(restart, case.simulator.dt_s, case.simulator.steps_per_record)
    events = _restart_events(restart, clock) + [_scenario_event(restart, clock)]
    return _script_xml(case, clock.moved(restart.initial), events, clock.start_s, clock.dt_s)


def _recorded_restart(case: Case, gains: dict[str, Gains]) -> _Restart:
    """What msda writes to the FDM to prepare ``case`` with ``gains``, checked against the
    aircraft folder's initialize file."""
    simulator = case.simulator
    initialize = initialize_path(simulator.folder)
    rerun = f"rerun the flight_model rule for {simulator.folder.name!r}"
    if not initialize.is_file():
        raise FileNotFoundError(f"{initialize}: the aircraft's initialize file is missing; {rerun}")
    recorder = _Recorder(simulator.fdm)
    case.prepare(gains, fdm=recorder)
    restart = _parse(recorder.ops)
    if initialize.read_text() != restart.initialize_xml:
        raise ValueError(
            f"{initialize} is not the trimmed start case {case.key} flies from; {rerun}"
        )
    return restart


@dataclass(frozen=True)
class _ScriptClock:
    """The script's clock: the restart's frames before msda's t = 0 (``start_s`` < 0, s),
    the spin-ups' and the settling frames (a whole number of records in all)."""

    dt_s: float
    start_s: float
    restart_frames: int
    settle_frames: int

    @classmethod
    def of(cls, restart: _Restart, dt_s: float, steps_per_record: int) -> _ScriptClock:
        spun = sum(frames for _, frames in restart.spin_ups)
        settle = MIN_SETTLE_FRAMES + (-(spun + MIN_SETTLE_FRAMES)) % steps_per_record
        return cls(dt_s, -(spun + settle) * dt_s, spun + settle, settle)

    def script_time(self, name: str, value: float, in_scenario: bool) -> float:
        """The script's value of a write: the failure time moved to the script's clock."""
        if name != prop.ENGINE_FAILURE_TIME_S:
            return value
        if value <= 0.0:  # failed from the start: from the script's first frame on
            return self.start_s
        if not in_scenario:
            raise RecordError(f"{name} = {value} s set during the restart")
        frames = self.restart_frames + _failure_frame(value, self.dt_s)
        clock = _accumulated_times(self.start_s, self.dt_s, frames)
        return 0.5 * (clock[-2] + clock[-1])

    def moved(self, writes: dict[str, float], in_scenario: bool = False) -> dict[str, float]:
        return {n: self.script_time(n, v, in_scenario) for n, v in writes.items()}


def _restart_events(restart: _Restart, clock: _ScriptClock) -> list[_Event]:
    """The restart's events: the propeller brake, each spin-up and the balance."""
    stopped = tuple(f"{prop.engine_property(i, 'propeller-rpm')} eq 0" for i in prop.ENGINES)
    events = [
        _Event(
            "restart: propeller brake",
            "Equations of motion frozen (simulation/integrator/* = 0; engines and flight "
            "control system run), both propellers in manual pitch at the feather angle and the "
            "actuator layer's propeller brake on, until both turn at exactly 0 rpm "
            "(msda.flight.restart.stop_propellers).",
            restart.brake,
            0,
        )
    ]
    count = len(restart.spin_ups)
    for k, (writes, frames) in enumerate(restart.spin_ups):
        events.append(
            _Event(
                "restart: spin-up" + (f" {k + 1} of {count}" if count > 1 else ""),
                (
                    "Brake off; the propellers spin up"
                    if k == 0
                    else "A further spin-up (a dead engine's propeller spins up under power "
                    "and is then cut: msda.flight.restart.spin_up_with_dead_engine)"
                )
                + f" with the equations still frozen, {frames} frames as in msda "
                "(msda.flight.restart.spin_up).",
                clock.moved(writes),
                0 if k == 0 else restart.spin_ups[k - 1][1],
                stopped if k == 0 else (),
            )
        )
    events.append(
        _Event(
            "restart: balance",
            f"Each blade angle absorbs its engine's power at the rpm reached "
            f"(msda.flight.restart.balance_propellers); {clock.settle_frames} frames, equations "
            f"still frozen, stand for msda's evaluations at dt = 0 (alpha-dot settles).",
            clock.moved(restart.balance),
            restart.spin_ups[-1][1],
        )
    )
    return events


def _scenario_event(restart: _Restart, clock: _ScriptClock) -> _Event:
    """The scenario's start at msda's t = 0, with a note on where the failure falls."""
    failure = restart.start.get(prop.ENGINE_FAILURE_TIME_S, 0.0)
    notes = (
        {
            prop.ENGINE_FAILURE_TIME_S: f" msda's t = {failure:g} s, which its clock reaches in "
            f"frame {_failure_frame(failure, clock.dt_s)}: set between the script's clocks of "
            f"that frame and the one before, so rounding cannot move the failure by a frame "
        }
        if failure > 0.0
        else {}
    )
    return _Event(
        "scenario start (t = 0)",
        "Propellers governed at the rpm reached (msda.flight.restart.hand_to_governor), "
        "equations of motion free; the state's failure flags and loop routes, the engine "
        "failure time, the setpoints and the gains "
        "(msda.flight.simulate.Simulator.prepare).",
        clock.moved(restart.start, in_scenario=True),
        clock.settle_frames,
        notes=notes,
    )


def _output_properties() -> list[str]:
    """The properties a script writes to its CSV: `RECORD`'s after the time, which JSBSim
    writes as the first column by itself."""
    time, *rest = (name for name, _ in RECORD.values())
    if time != prop.SIM_TIME_S:
        raise RuntimeError("msda.flight.simulate.RECORD must begin with the sim time")
    return rest


def _script_xml(
    case: Case, initial: dict[str, float], events: list[_Event], start_s: float, dt: float
) -> str:
    simulator, scenario = case.simulator, case.scenario
    geometry, state = simulator.folder.name, case.state.name
    root = ET.Element("runscript", name=f"msda replay {geometry}/{state}")
    _element(
        root,
        "description",
        f"msda's case {geometry}/{state}: the study's climbing turn from the geometry's "
        f"trimmed start ({INITIALIZE_NAME}.xml in the aircraft folder), with the state's "
        f"failures and the case's gains, after msda's restart from the trim. Times are "
        f"msda's: the restart runs before t = 0, the scenario from 0 to "
        f"{scenario.duration_s:g} s. Written by msda.flight.replay; flown by "
        f"jsbsim --root=<results> --script={SCRIPTS_FOLDER}/{geometry}/{state}.xml",
    )
    _element(root, "use", aircraft=geometry, initialize=INITIALIZE_NAME)
    run = _element(
        root,
        "run",
        start=_number(start_s),
        end=_number(scenario.duration_s),
        dt=_number(dt),
    )
    run.append(
        ET.Comment(" the trimmed controls, set before run_ic (msda.flight.restart.set_controls) ")
    )
    for name, value in initial.items():
        _element(run, "property", name, value=_number(value))
    _element(run, "property", prop.REPLAY_STEP, value="0")
    for k, event in enumerate(events):
        e = _element(run, "event", name=event.name)
        tests = (f"{prop.REPLAY_STEP} eq {k}", *event.tests)
        _element(e, "condition", "\n" + "\n".join(f"        {t}" for t in tests) + "\n      ")
        if event.after_frames:
            # half a frame short of the frames to wait: the clock's rounding cannot add one
            _element(e, "delay", _number((event.after_frames - 0.5) * dt))
        for name, value in event.writes.items():
            if name in event.notes:
                e.append(ET.Comment(event.notes[name]))
            _element(e, "set", name=name, value=_number(value))
        _element(e, "set", name=prop.REPLAY_STEP, value=str(k + 1))
        notify = _element(e, "notify")
        _element(notify, "description", event.description)
    output = _element(
        root,
        "output",
        name=f"{geometry}_{state}.csv",
        type="CSV",
        rate=_number(simulator.record_hz),
    )
    output.append(ET.Comment(" msda's recorded columns (msda.flight.simulate.RECORD) "))
    for name in _output_properties():
        _element(output, "property", name)
    tree = ET.ElementTree(root)
    ET.indent(tree, space="  ")
    return '<?xml version="1.0"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def write_replay(case: Case, gains: dict[str, Gains], path: str | Path) -> Path:
    """Write the replay script of ``case`` with ``gains`` (`replay_script`) to ``path``,
    normally `script_path` under the JSBSim root that holds the aircraft."""
    return write_text(replay_script(case, gains), path)


def fly_script(script: str | Path, root: str | Path, record_hz: float) -> dict[str, np.ndarray]:
    """Fly a replay script in stock JSBSim, as the ``jsbsim`` command does
    (``FGFDMExec.load_script``, ``run_ic``, then ``run`` until the script ends), and record
    msda's columns (`msda.flight.simulate.RECORD`) at ``record_hz`` from t = 0 on. The
    events' notices (JSBSim's information messages) are not printed, and the script's CSV
    output is not written.

    Raises
    ------
    RuntimeError
        If JSBSim cannot load the script, or its restart did not end at t = 0 (the
        propellers were not at rest when it was loaded).
    """
    import jsbsim

    saved = jsbsim.get_logger()
    jsbsim.set_logger(jsbsim.DefaultLogger(jsbsim.LogLevel.WARN))
    try:
        with tempfile.TemporaryDirectory() as scratch:
            fdm = silent_fdm(root)
            fdm.set_debug_level(0)
            # the script's CSV output is for the jsbsim command; here the history is returned, and
            # a results folder read for a replay must not gain files its manifest does not list
            fdm.set_output_path(str(scratch))
            if not fdm.load_script(str(script)):
                raise RuntimeError(f"{script}: JSBSim could not load this script")
            fdm.run_ic()
            dt = fdm.get_delta_t()
            per_record = int(round(1.0 / (dt * record_hz)))
            while fdm.get_sim_time() < -0.5 * dt:
                fdm.run()
            events = len(ET.parse(script).getroot().findall("run/event"))
            props = [p for p, _ in RECORD.values()]
            rows, k, running = [], 0, True
            while running:
                if k % per_record == 0:
                    rows.append([fdm[p] for p in props])
                running = fdm.run()
                if k == 0 and fdm[prop.REPLAY_STEP] != events:
                    raise RuntimeError(f"{script}: the scenario did not start at t = 0")
                k += 1
    finally:
        jsbsim.set_logger(saved)
    out = np.array(rows) * np.array([s for _, s in RECORD.values()])
    return {c: out[:, i] for i, c in enumerate(RECORD)}


def read_output(csv_path: str | Path) -> dict[str, np.ndarray]:
    """The CSV a replay script's ``<output>`` wrote, as msda's columns from t = 0 on.

    JSBSim writes the time first and then the script's output properties in order, which
    are `msda.flight.simulate.RECORD`'s (its first column is the time); JSBSim's own
    headers drop an index 0 (``fcs/throttle-pos-norm`` for ``[0]``), so the columns are
    taken by position.
    """
    import pandas as pd

    table = pd.read_csv(csv_path)
    if table.shape[1] != 1 + len(_output_properties()):
        raise ValueError(f"{csv_path}: not the output of a replay script of this msda")
    table = table[table.iloc[:, 0] > -1e-6]  # the restart runs before t = 0
    return {c: table.iloc[:, i].to_numpy(float) * RECORD[c][1] for i, c in enumerate(RECORD)}
