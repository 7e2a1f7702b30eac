"""Ziegler-Nichols gains for every loop of a (geometry, state), from relay experiments.

The ultimate gain and period come from an Åström-Hägglund relay experiment in the
simulator, not from a linearization: the loop's output is replaced by a relay of amplitude
``d`` (with a small hysteresis) and the loop settles into its limit cycle, whose amplitude
``a`` and period give ``Ku = 4 d / (pi a)`` and ``Tu``. Why the relay: it measures the
ultimate point of the loop as it is flown, with the actuator rate limits, the throttle
lag, the stuck surfaces and the state's routing, in one short experiment per loop (about
0.1 s of computing), where a linear model would have to model all of that again; JSBSim's
FGLinearization also perturbs its own stock command properties, which msda's actuator layer
does not read. The linearization is left to the reachability stage.

Every loop is tuned at the trimmed climbing turn with both engines running, engine-out
states included: cut the engine and leave the lateral loops open and the aircraft yaws
into a spiral long before a relay settles into its limit cycle (measured on the
baseline with the engine cut: the bank relays of S1 and S4 departed or drifted off). The
integral terms then carry the engine-out trim in flight, and the optimization stage refines
the gains on the real engine-out flight.

Loops are tuned one after another (`TUNING_ORDER`): bank first, as it matters most and
holds the aircraft's attitude for the others, then sideslip, then airspeed, each with the
loops before it closed at their new gains and the rest open. The relay's sign is the
physical sign of the effector (AVL's deflection conventions, `Loop.expected_sign`); if the
loop does not oscillate, the other sign is tried, and a loop that oscillates with neither is
left open and the file says so.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from msda.aircraft.properties import loop_property
from msda.flight.case import Case
from msda.flight.gains import Gains
from msda.flight.loops import TUNING_ORDER, loop

#: Ziegler-Nichols ultimate-point rules: (Kp/Ku, Ti/Tu, Td/Tu).
ZN_RULES = {
    "classic": (0.6, 0.5, 0.125),
    "some_overshoot": (0.33, 0.5, 0.33),
    "no_overshoot": (0.2, 0.5, 0.33),
}


@dataclass(frozen=True)
class LoopRelay:
    """The relay experiment of one loop (config ``tuning.relay.<loop>``).

    Attributes
    ----------
    hysteresis : float
        Of the relay, in the loop's error unit.
    duration_s, settle_s : float
        Run length, and the time after which the limit cycle is measured.
    amplitude : mapping
        Effector to relay amplitude (rad, or throttle fraction).
    """

    hysteresis: float
    duration_s: float
    settle_s: float
    amplitude: Mapping[str, float]


@dataclass(frozen=True)
class RelaySettings:
    """The Ziegler-Nichols tuning (config ``tuning``): the rule, the cycles a limit cycle
    needs, and each loop's relay experiment."""

    zn_rule: str
    min_cycles: int
    relays: Mapping[str, LoopRelay]

    @classmethod
    def from_config(cls, tuning: Mapping) -> RelaySettings:
        return cls(
            zn_rule=tuning["zn_rule"],
            min_cycles=tuning["relay_min_cycles"],
            relays={name: LoopRelay(**spec) for name, spec in tuning["relay"].items()},
        )


@dataclass(frozen=True)
class RelayResult:
    """What one relay experiment found."""

    oscillated: bool
    sign: float
    ultimate_gain: float
    ultimate_period_s: float
    amplitude: float
    note: str


@dataclass(frozen=True)
class TunedLoop:
    """One loop's Ziegler-Nichols result."""

    loop: str
    effector: str | None
    gains: Gains
    relay: RelayResult | None
    method: str


class _Relay:
    """``relay-out = sign * d * sign(error)`` with hysteresis, updated before every step."""

    def __init__(self, loop_name: str, amplitude: float, hysteresis: float, sign: float):
        self.setpoint = loop_property(loop_name, "setpoint")
        self.measured = loop(loop_name).measured
        self.out = loop_property(loop_name, "relay-out")
        self.amplitude, self.hysteresis, self.sign = amplitude, hysteresis, sign
        # start deflected: from an exact trim the error never leaves the hysteresis band
        self.u = sign * amplitude

    def __call__(self, fdm) -> None:
        error = fdm[self.setpoint] - fdm[self.measured]
        if error > self.hysteresis:
            self.u = self.sign * self.amplitude
        elif error < -self.hysteresis:
            self.u = -self.sign * self.amplitude
        fdm[self.out] = self.u


def limit_cycle(t_s: np.ndarray, error: np.ndarray, min_cycles: int) -> tuple[float, float] | None:
    """Period and amplitude of a sustained oscillation of ``error``, or None.

    Uses upward zero crossings of the error about its mean; a limit cycle needs
    ``min_cycles`` full periods of near-constant length.
    """
    e = error - error.mean()
    up = np.flatnonzero((e[:-1] < 0.0) & (e[1:] >= 0.0))
    if up.size < min_cycles + 1:
        return None
    # interpolate the crossing times between samples
    times = t_s[up] - e[up] * (t_s[up + 1] - t_s[up]) / (e[up + 1] - e[up])
    periods = np.diff(times)[-min_cycles:]
    if periods.std() > 0.25 * periods.mean():
        return None
    start = np.searchsorted(t_s, times[-min_cycles - 1])
    span = e[start:]
    return float(periods.mean()), float(0.5 * (span.max() - span.min()))


def relay_experiment(
    case: Case, loop_name: str, closed: dict[str, Gains], settings: RelaySettings
) -> RelayResult:
    """Relay-feedback test of ``loop_name`` with the ``closed`` loops at their gains."""
    row = loop(loop_name)
    effector = case.state.effectors[loop_name]
    relay_cfg = settings.relays[loop_name]
    amplitude = relay_cfg.amplitude[effector]
    duration = relay_cfg.duration_s
    never = duration + 1.0  # the engine runs through the tuning runs (see the module docstring)
    first = row.expected_sign[effector]
    notes = []
    for sign in (first, -first):
        relay = _Relay(loop_name, amplitude, relay_cfg.hysteresis, sign)
        flight = case.fly(
            closed, duration, engine_failure_time_s=never, step_hook=_RelayOn(loop_name, relay)
        )
        h = flight.history
        if flight.departure_reason:
            notes.append(f"sign {sign:+.0f}: departed ({flight.departure_reason})")
            continue
        settle = h["t_s"] >= relay_cfg.settle_s
        error = case.setpoints[loop_name] - h[row.column][settle]
        cycle = limit_cycle(h["t_s"][settle], error, settings.min_cycles)
        if cycle is None:
            notes.append(f"sign {sign:+.0f}: no sustained oscillation")
            continue
        period, a = cycle
        return RelayResult(
            True,
            sign,
            4.0 * amplitude / (math.pi * a),
            period,
            a,
            "; ".join(notes + [f"sign {sign:+.0f}: limit cycle"]),
        )
    return RelayResult(False, first, 0.0, 0.0, 0.0, "; ".join(notes))


class _RelayOn:
    """Step hook that keeps the loop's relay switched on (a restart resets it) and runs it."""

    def __init__(self, loop_name: str, relay: _Relay):
        self.flag = loop_property(loop_name, "relay-on")
        self.relay = relay

    def __call__(self, fdm) -> None:
        fdm[self.flag] = 1.0
        self.relay(fdm)


def ziegler_nichols(result: RelayResult, rule: str) -> Gains:
    """PID gains from the ultimate point by the named rule; the plant's sign is absorbed."""
    kp_ku, ti_tu, td_tu = ZN_RULES[rule]
    kp = kp_ku * result.ultimate_gain
    ti, td = ti_tu * result.ultimate_period_s, td_tu * result.ultimate_period_s
    s = result.sign
    return Gains(kp=s * kp, ki=s * kp / ti, kd=s * kp * td)


def tune_case(case: Case, settings: RelaySettings) -> dict[str, TunedLoop]:
    """Ziegler-Nichols gains of every loop of one case, tuned in `TUNING_ORDER`."""
    tuned: dict[str, TunedLoop] = {}
    closed: dict[str, Gains] = {}
    for name in TUNING_ORDER:
        effector = case.state.effectors[name]
        if effector is None:
            tuned[name] = TunedLoop(name, None, Gains(), None, "open: no effector left")
            continue
        result = relay_experiment(case, name, closed, settings)
        if not result.oscillated:
            tuned[name] = TunedLoop(
                name,
                effector,
                Gains(),
                result,
                f"open: relay found no ultimate point ({result.note})",
            )
            continue
        gains = ziegler_nichols(result, settings.zn_rule)
        closed[name] = gains
        tuned[name] = TunedLoop(
            name, effector, gains, result, f"Ziegler-Nichols ({settings.zn_rule}), relay"
        )
    return tuned
