"""Putting a loaded aircraft into a state, and restarting it from a trim, repeatably.

Three jobs share these steps: the trim solver (`msda.flight.trim`) evaluates candidate
states, the linearization (`msda.linear.linearize`) perturbs a trim, and every flight
restarts from the trimmed start (`apply_trim`). The protocol, and why:

1. The initial condition goes in through a JSBSim reset file (`set_initial_state`): the
   ``ic/*`` property setters each start from the previous initial condition and leave
   round-off that depends on what was set before.
2. The actuator layer's trim inputs are set (`set_controls`): surface trims, throttles and
   the throttle lag's base, no autopilot, no surface failure.
3. The propellers are stopped at exactly 0 rpm (`stop_propellers`, the actuator layer's
   propeller brake), because JSBSim's propeller rpm cannot be written and survives resets:
   from rest, every restart is the same.
4. They are spun up again with the equations of motion frozen (`spin_up`), engines and FCS
   running; a dead engine's propeller, which cannot windmill up from rest in JSBSim,
   first spins up under power at the live one's blade angle and is then cut.
5. Each blade angle is balanced so that its propeller absorbs exactly its engine's power at
   the rpm reached (`balance_propellers`), alpha-dot is settled (`settle_alphadot`), and the
   propellers are handed to the governor holding that rpm.

The result is bitwise repeatable, whatever the FDM flew before.
"""

from __future__ import annotations

import contextlib
import math
import os
import tempfile
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from msda.aircraft import properties as prop
from msda.aircraft.interface import Governor
from msda.units import HP_TO_FTLB_S

if TYPE_CHECKING:
    from msda.flight.trim_result import Trim


@dataclass(frozen=True)
class RestartSettings:
    """Numerical settings of the propeller steps (these are their only home).

    Attributes
    ----------
    spin_up_max_s : float
        Longest frozen spin-up or stop before it counts as failed (sim seconds).
    spin_up_rpm_tolerance : float
        rpm within which a governed spin-up has reached the governed rpm; steady means a
        change of less than a hundredth of it per frame.
    power_tolerance_ftlb_s : float
        Power balance (ft lb/s) at which a blade angle absorbs its engine's power.
    """

    spin_up_max_s: float = 60.0
    spin_up_rpm_tolerance: float = 1e-4
    power_tolerance_ftlb_s: float = 1e-6


@contextlib.contextmanager
def frozen(fdm):
    """Freeze the equations of motion (engines and FCS keep running) inside the block."""
    saved = {p: fdm[p] for p in prop.INTEGRATORS}
    for p in prop.INTEGRATORS:
        fdm[p] = 0
    try:
        yield fdm
    finally:
        for p, v in saved.items():
            fdm[p] = v


def body_state(
    altitude_ft: float,
    true_airspeed_fps: float,
    alpha: float,
    beta: float,
    phi: float,
    theta: float,
    p: float,
    q: float,
    r: float,
    psi: float = 0.0,
) -> dict[str, float]:
    """The initial state `set_initial_state` takes, from airspeed and aerodynamic angles
    (rad; no wind: the body velocity is the airspeed's)."""
    ca, sa, cb, sb = math.cos(alpha), math.sin(alpha), math.cos(beta), math.sin(beta)
    return {
        "altitude_ft": altitude_ft,
        "phi": phi,
        "theta": theta,
        "psi": psi,
        "u": true_airspeed_fps * ca * cb,
        "v": true_airspeed_fps * sb,
        "w": true_airspeed_fps * sa * cb,
        "p": p,
        "q": q,
        "r": r,
    }


_IC_TEMPLATE = """<?xml version="1.0"?>
<initialize name="msda-trim" version="2.0">
  <position frame="ECEF">
    <latitude unit="RAD">0.0</latitude>
    <longitude unit="RAD">0.0</longitude>
    <altitudeMSL unit="FT">{altitude_ft!r}</altitudeMSL>
  </position>
  <orientation unit="RAD" frame="LOCAL">\
<roll>{phi!r}</roll><pitch>{theta!r}</pitch><yaw>{psi!r}</yaw></orientation>
  <velocity unit="FT/SEC" frame="BODY"><x>{u!r}</x><y>{v!r}</y><z>{w!r}</z></velocity>
  <attitude_rate unit="RAD/SEC" frame="BODY">\
<roll>{p!r}</roll><pitch>{q!r}</pitch><yaw>{r!r}</yaw></attitude_rate>
</initialize>
"""


def initial_state_xml(state: dict[str, float]) -> str:
    """A JSBSim version-2 initialization file of ``state`` (see `body_state`)."""
    return _IC_TEMPLATE.format(**{k: float(v) for k, v in state.items()})


def set_initial_state(fdm, state: dict[str, float]) -> None:
    """Make ``state`` (see `body_state`) the FDM's initial condition (run_ic not called).

    Through a version-2 reset file (``load_ic``), which builds the orientation, the velocity
    and the rates at once: the ``ic/*`` property setters each start from the previous initial
    condition and leave round-off (down to a spurious wind of 1e-12 ft/s) that depends on
    what was set before, which would make restarts differ in the last bits.
    """
    path = Path(tempfile.gettempdir()) / f"msda-ic-{os.getpid()}-{id(fdm)}.xml"
    path.write_text(initial_state_xml(state))
    try:
        if not fdm.load_ic(str(path), False):
            raise RuntimeError(f"JSBSim refused the initial condition {state}")
    finally:
        path.unlink(missing_ok=True)


def set_controls(
    fdm,
    surfaces_rad: tuple[float, float, float],
    throttle: tuple[float, float],
    failed_engine: str | None,
) -> None:
    """The actuator layer's trim inputs: the elevator, aileron and rudder trims
    (`msda.aircraft.properties.SURFACES` order), throttles (with the lag's base at the same
    value, so no lag transient), no autopilot, no surface failure, and ``failed_engine``
    (``"left"``, ``"right"`` or None) failed from t = 0."""
    for s, value in zip(prop.SURFACES, surfaces_rad, strict=True):
        fdm[prop.surface_trim(s)] = value
        fdm[prop.surface_autopilot(s)] = 0.0
    for s in prop.FAILABLE_SURFACES:
        fdm[prop.surface_failed(s)] = 0.0
    fdm[prop.THROTTLE_DIFFERENTIAL] = 0.0
    for i in prop.ENGINES:
        fdm[prop.throttle_command(i)] = throttle[i]
        fdm[prop.throttle_lag_base(i)] = throttle[i]
        fdm[prop.feather_command(i)] = 0.0
    for side in prop.ENGINE_SIDES:
        fdm[prop.engine_failed(side)] = 1.0 if side == failed_engine else 0.0
    fdm[prop.ENGINE_FAILURE_TIME_S] = 0.0


def settle_alphadot(fdm, tolerance: float = 1e-13, max_calls: int = 8) -> None:
    """Repeat ``run_ic`` until alpha-dot is consistent with the accelerations it causes.

    JSBSim's alpha-dot (FGAuxiliary) comes from the previous frame's body accelerations, so
    one ``run_ic`` after a change of state leaves it partly stale; it is a contraction
    (the alpha-dot lift changes wdot by about 1 ft/s^2 per rad/s, i.e. alpha-dot by 0.4 %),
    so a few calls make the accelerations a function of the state alone.
    """
    last = fdm[prop.ALPHADOT_RAD_S]
    for _ in range(max_calls):
        fdm.run_ic()
        now = fdm[prop.ALPHADOT_RAD_S]
        if abs(now - last) < tolerance:
            return
        last = now


def _power_mismatch(fdm) -> np.ndarray:
    """Power the propeller absorbs minus the engine's (ft lb/s), per engine, at run_ic."""
    return np.array(
        [
            fdm[prop.engine_property(i, "propeller-power-ftlbps")]
            - HP_TO_FTLB_S * fdm[prop.engine_property(i, "power-hp")]
            for i in prop.ENGINES
        ]
    )


def balance_propellers(
    fdm,
    blade_guess,
    pitch_range: tuple[float, float],
    settings: RestartSettings,
    engines: tuple[int, ...] = prop.ENGINES,
    hold_at_limit: bool = False,
) -> list[float]:
    """Manual pitch: solve each blade angle so the propeller absorbs the engine's power at its
    present rpm (secant on JSBSim's own tables and local advance ratio), leaving the FDM
    evaluated there (run_ic). Power rises with the blade angle, so a positive mismatch
    means too much pitch. Raises if the balance needs a pitch outside ``pitch_range`` (the
    governor could not hold the rpm there).

    Only the propellers of ``engines`` are balanced; the others keep their ``blade_guess``
    (a propeller on its low-pitch stop or feathered, whose rpm the governor no longer holds:
    `settle_under_governor`). With ``hold_at_limit`` a propeller whose balance needs a blade
    angle outside ``pitch_range`` is held at the limit instead (the governor would leave it
    there, its rpm drifting: `msda.qualities.steady` settles it again after a solve)."""
    lo, hi = pitch_range
    for i in prop.ENGINES:
        fdm[prop.engine_property(i, "constant-speed-mode")] = 0
    held = np.array([i not in engines for i in prop.ENGINES])

    def mismatch(blades):
        for i in prop.ENGINES:
            fdm[prop.engine_property(i, "blade-angle")] = blades[i]
        fdm.run_ic()
        return np.where(held, 0.0, _power_mismatch(fdm))

    b_old = np.where(held, blade_guess, np.clip(np.array(blade_guess, dtype=float), lo, hi))
    f_old = mismatch(b_old)
    b = np.where(held, b_old, np.clip(b_old - np.sign(f_old) * 0.5, lo, hi))
    for _ in range(50):
        f = mismatch(b)
        done = np.abs(f) < settings.power_tolerance_ftlb_s
        if done.all():
            return [float(x) for x in b]
        db = b - b_old
        with np.errstate(divide="ignore", invalid="ignore"):
            slope = (f - f_old) / db
        secant = (db != 0) & np.isfinite(slope) & (slope > 0)
        step = np.where(secant, -f / np.where(secant, slope, 1.0), -np.sign(f) * 1.0)
        b_new = np.where(done, b, np.clip(b + np.clip(step, -5.0, 5.0), lo, hi))
        stuck = ~done & (b_new == b) & ((b == lo) | (b == hi))
        if stuck.any() and hold_at_limit:
            held |= stuck
        elif stuck.any():
            raise ValueError(
                f"propeller power balance needs a blade angle outside {pitch_range}: "
                f"blade {b}, mismatch {f} ft lb/s"
            )
        b_old, f_old, b = b, f, b_new
    raise RuntimeError(f"propeller power balance failed: blade {b}, mismatch {f} ft lb/s")


def _max_frames(fdm, settings: RestartSettings) -> int:
    return int(settings.spin_up_max_s / fdm.get_delta_t())


def stop_propellers(fdm, governor: Governor, settings: RestartSettings) -> None:
    """Stop both propellers at exactly 0 rpm, EOM frozen, so what follows starts from the
    same propeller state whatever the FDM flew before: the actuator layer's propeller brake
    (negative power) with the blades at the feather angle, where the air brakes them too
    (JSBSim cuts a negative engine power below 0.1 rpm; a windmilling blade would keep
    them turning there)."""
    for i in prop.ENGINES:
        fdm[prop.engine_property(i, "constant-speed-mode")] = 0
        fdm[prop.engine_property(i, "blade-angle")] = governor.feather_pitch_deg
    fdm[prop.PROPELLER_BRAKE] = 1.0
    with frozen(fdm):
        for _ in range(_max_frames(fdm, settings)):
            if all(fdm[prop.engine_property(i, "propeller-rpm")] == 0.0 for i in prop.ENGINES):
                break
            fdm.run()
        else:
            raise RuntimeError("the propeller brake did not stop the propellers")
    fdm[prop.PROPELLER_BRAKE] = 0.0


def spin_up(
    fdm, governor: Governor, settings: RestartSettings, blade_deg=None, resting: int | None = None
) -> None:
    """Spin both propellers up, EOM frozen (run_ic state), until their rpm is steady: under the
    governor at the governed rpm, or, with ``blade_deg``, in manual pitch at those blade
    angles (converging on the rpm at which they absorb the engines' power). The propeller of
    engine ``resting``, if given, stays where it is (feathered at rest)."""
    manual = blade_deg is not None
    spun = [i for i in prop.ENGINES if i != resting]
    for i in spun:
        fdm[prop.advance_command(i)] = 1.0
        fdm[prop.engine_property(i, "constant-speed-mode")] = 0 if manual else 1
        # the governor holds the pitch below 200 rpm: start it from the low-pitch stop, where
        # a dead engine's propeller windmills up too
        fdm[prop.engine_property(i, "blade-angle")] = (
            blade_deg[i] if manual else governor.low_pitch_stop_deg
        )
    tol = settings.spin_up_rpm_tolerance
    _run_until_steady(
        fdm,
        settings,
        lambda rpm: manual or all(abs(rpm[i] - governor.rpm) < tol for i in spun),
    )


def _run_until_steady(fdm, settings: RestartSettings, arrived) -> None:
    """Run frames with the EOM frozen until ``arrived(rpm)`` holds and no rpm changes by more
    than a hundredth of the rpm tolerance per frame (after a second at least)."""
    tol = settings.spin_up_rpm_tolerance
    with frozen(fdm):
        last = None
        # plain floats: this loop runs at every restart, hundreds of times per tune job
        rpm_props = [prop.engine_property(i, "propeller-rpm") for i in prop.ENGINES]
        for k in range(_max_frames(fdm, settings)):
            fdm.run()
            rpm = [fdm[p] for p in rpm_props]
            if (
                k > 120
                and last is not None
                and all(abs(r - q) < 1e-2 * tol for r, q in zip(rpm, last, strict=True))
                and arrived(rpm)
            ):
                break
            last = rpm
        else:
            raise RuntimeError(f"propellers did not settle: {rpm} rpm")


def spin_up_with_dead_engine(
    fdm, governor: Governor, settings: RestartSettings, failed_engine: str, blade_deg=None
) -> None:
    """`spin_up` with ``failed_engine`` dead: a propeller cannot windmill up from rest in
    JSBSim (its torque scales with rpm squared), so the dead one first spins up under power
    (at the live one's blade angle, in manual pitch) and is cut after."""
    flag = prop.engine_failed(failed_engine)
    fdm[flag] = 0.0
    if blade_deg is None:
        spin_up(fdm, governor, settings)
    else:
        live = blade_deg[1 - prop.engine_index(failed_engine)]
        spin_up(fdm, governor, settings, blade_deg=(live, live))
    fdm[flag] = 1.0


def settle_under_governor(
    fdm,
    governor: Governor,
    settings: RestartSettings,
    throttle: tuple[float, float],
    failed_engine: str | None,
    feathered: bool = False,
    from_rest: bool = True,
) -> None:
    """Bring the propellers to the steady state the governor reaches at the state set
    (`set_initial_state`), with the equations of motion frozen, and leave them in governed
    mode there.

    Where the governor cannot hold its rpm (a dead engine at low speed, or zero power:
    holding 2,000 rpm would need a blade angle below the low-pitch stop), the propeller
    ends on the stop, windmilling at the lower rpm at which it absorbs no power, which is
    what the model does in flight. With ``feathered`` the dead engine's propeller is
    feathered instead: stopped, at the feather angle (JSBSim's thrust is zero at rest).
    The others first spin up at full power (one at rest cannot windmill up in JSBSim),
    then the engines are set as asked: ``throttle`` (left, right) and ``failed_engine``.
    The surface trims are those the caller set (`set_controls`).

    The end state is the one a failure at this state leads to: a windmilling propeller's rpm
    can have more than one steady value at a blade angle, and it runs down from the governed
    rpm to the highest. With ``from_rest`` False the propellers are not stopped first: they
    spin up to the governed rpm from the rpm they turn at, which is faster and as repeatable
    as the sequence of calls.
    """
    if from_rest:
        stop_propellers(fdm, governor, settings)  # at rest, blades at the feather angle
    dead = None if failed_engine is None else prop.engine_index(failed_engine)
    for i, side in enumerate(prop.ENGINE_SIDES):
        fdm[prop.engine_failed(side)] = 1.0 if feathered and i == dead else 0.0
        fdm[prop.feather_command(i)] = 1.0 if feathered and i == dead else 0.0
        fdm[prop.throttle_command(i)] = 1.0
        fdm[prop.throttle_lag_base(i)] = 1.0
    spin_up(fdm, governor, settings, resting=dead if feathered else None)
    for i in prop.ENGINES:
        fdm[prop.throttle_command(i)] = throttle[i]
        fdm[prop.throttle_lag_base(i)] = throttle[i]
    if failed_engine is not None:
        fdm[prop.engine_failed(failed_engine)] = 1.0
    blades = [prop.engine_property(i, "blade-angle") for i in prop.ENGINES]
    tol = settings.spin_up_rpm_tolerance

    def arrived(rpm) -> bool:
        # governed at its rpm, or on the low-pitch stop (or feathered) where it is not held
        return all(
            abs(r - governor.rpm) < tol
            or fdm[b] <= governor.low_pitch_stop_deg
            or i == dead
            and feathered
            for i, (r, b) in enumerate(zip(rpm, blades, strict=True))
        )

    _run_until_steady(fdm, settings, arrived)


def hand_to_governor(fdm, governor: Governor) -> None:
    """Governed mode from now on, each propeller held at the rpm it turns at."""
    span = governor.rpm - governor.min_rpm
    for i in prop.ENGINES:
        rpm = fdm[prop.engine_property(i, "propeller-rpm")]
        fdm[prop.advance_command(i)] = (rpm - governor.min_rpm) / span
        fdm[prop.engine_property(i, "constant-speed-mode")] = 1


def trim_state(trim_result: Trim) -> dict[str, float]:
    """The trim's initial state for `set_initial_state`."""
    t = trim_result
    return body_state(
        t.condition.altitude_ft,
        t.true_airspeed_fps,
        math.radians(t.alpha_deg),
        math.radians(t.beta_deg),
        math.radians(t.phi_deg),
        math.radians(t.theta_deg),
        t.p_rad_s,
        t.q_rad_s,
        t.r_rad_s,
    )


def apply_trim(
    fdm,
    trim_result: Trim,
    settings: RestartSettings | None = None,
    held: Mapping[str, float] | None = None,
) -> None:
    """Put a loaded FDM into the trimmed state, ready to ``run()`` from sim time 0.

    Resets the FDM (``reset_to_initial_conditions``: FCS states and XML properties back to
    their defaults), then the protocol of the module docstring with the trim's controls,
    its failed engine (if it was trimmed with one) and its governor. The FCS (and any
    autopilot system in the model) runs during the frozen frames. Set failures, the
    failure time and autopilot inputs after this call.

    ``held`` are properties set right after the reset, before any frame runs: the
    autopilot's setpoints. Its controllers then run the frozen frames on the error they
    will see when the flight starts; set after the restart instead, a setpoint steps the
    error from ``0 - measured`` to zero on the flight's first frame, and JSBSim's PID,
    whose derivative is the frame's difference of its input, turns that step into an
    impulse of ``kd x setpoint / dt`` (140 kt at 1/120 s: 16,800 kt/s) into the loop.
    """
    settings = settings or RestartSettings()
    t = trim_result
    failed_engine = t.condition.failed_engine
    governor = t.governor
    set_initial_state(fdm, trim_state(t))
    fdm.reset_to_initial_conditions(0)
    for name, value in (held or {}).items():
        fdm[name] = value
    set_controls(fdm, (t.elevator_rad, t.aileron_rad, t.rudder_rad), t.throttle, failed_engine)
    fdm.run_ic()
    stop_propellers(fdm, governor, settings)
    if failed_engine is not None:
        spin_up_with_dead_engine(fdm, governor, settings, failed_engine, t.blade_angle_deg)
    spin_up(fdm, governor, settings, blade_deg=t.blade_angle_deg)
    balance_propellers(fdm, t.blade_angle_deg, governor.pitch_range_deg, settings)
    settle_alphadot(fdm)
    hand_to_governor(fdm, governor)
    fdm.set_sim_time(0.0)
