"""The static air minimum control speed (VMCA) of the generated aircraft, with either engine
failed (docs/calibration.md#minimum-control-speed).

VMCA here is the lowest calibrated airspeed down to which straight flight (no rotation) can
be held with one engine dead: side force, rolling and yawing moment balance with take-off power
on the operating engine, the rudder and the ailerons within their travel, the bank at its
limit toward the operating engine (14 CFR 23.149 allows at most 5 deg; more bank helps, so the
limit is the most favourable bank allowed), gear up (the model flies gear up), at the
condition's CG (`VmcaCondition.cg_shift_ft`: the aerodynamic moments taken about a CG that far
aft, `msda.qualities.steady`). It is a static balance of the JSBSim model itself, solved on its
own side-force, rolling and yawing accelerations:

- the lift balance is not imposed: 14 CFR 23.149 allows any weight up to the maximum, and the
  published VMCA (flaps in the take-off position) lies below this flaps-up model's stall
  speed. The angle of attack is that of 1-g flight at the condition's weight (the load factor
  of the aerodynamic and propulsive lift is 1, pitch trimmed by the elevator), capped at the
  stall angle (`msda.qualities.stall_speed`); below the stall speed the aircraft then flies at the
  stall angle with less lift than weight, pitch still trimmed;
- the flight path is level (the pitch attitude is that of zero climb angle: the attitude
  enters only through the weight's side component W sin(phi) cos(theta));
- the dead engine's propeller is as the model leaves it after a failure: windmilling under
  its governor, on the low-pitch stop with its rpm floating below the governed one at low
  speed (`msda.flight.restart.settle_under_governor`); the model has no autofeather, and the
  King Air 200's published VMCA is a windmilling figure (docs/calibration.md);
- the rudder and aileron a speed needs are found with both free; a speed is controllable
  when the balance exists with both within their travel. A balance can also cease to exist
  inside the travel, where more rudder no longer yields more yawing moment (a stalling fin);
  that speed is not controllable either. The search goes down in speed, as a VMCA
  demonstration decelerates, from ``VmcaSearch.start_stall_ratio`` times the stall speed in
  steps of ``VmcaSearch.step_kt``, to the first speed that is not controllable; VMCA is then
  found by bisection between it and the last controllable one, with quick balances (the
  propellers settled at each guess) down to an eighth of a step and exact ones (settled at
  each solution) to `SPEED_TOLERANCE_KT`. ``limited_by`` names the surfaces at their travel
  at the first uncontrollable speed, or ``balance`` if none is. The rudder needed need not
  rise monotonically as speed falls (on this model the live propeller's thrust falls below
  about 95 KCAS), which is why the search steps rather than solves for the rudder limit from
  one start; a dip in the needed deflection narrower than a step could be missed. If every
  speed down to ``VmcaSearch.floor_stall_ratio`` times the stall speed is controllable, VMCA
  lies below the search and is reported as NaN with that reason.

The critical engine is the one whose failure gives the higher VMCA.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from msda.aircraft.interface import ControlLimits, Governor
from msda.qualities.stall_speed import Stall
from msda.qualities.steady import Engines, SteadyFlight, SteadyPoint, SteadySettings

#: The equations of the lateral balance, of the pitch balance, and of 1-g lift.
LATERAL = ("vdot", "pdot", "rdot")
PITCH = ("qdot",)
LIFT = ("load_factor",)
#: VMCA is found to this (kt).
SPEED_TOLERANCE_KT = 1e-2
#: The bisection's balances are quick ones until the bracket is this fraction of a step.
QUICK_BRACKET_STEPS = 0.125
#: Least-squares tolerance of the balances at one speed (`msda.qualities.steady`).
QUICK_TOLERANCE = 1e-12


@dataclass(frozen=True)
class VmcaCondition:
    """What a VMCA is computed at (config ``checks.vmca``).

    Attributes
    ----------
    altitude_ft : float
    bank_deg : float
        The largest bank allowed, toward the operating engine.
    throttle : float
        The operating engine's throttle (take-off power: 1).
    weight_lb : float
        The weight of the 1-g angle of attack.
    cg_shift_ft : float
        How far aft of the model's CG the condition's CG lies.
    """

    altitude_ft: float
    bank_deg: float
    throttle: float
    weight_lb: float
    cg_shift_ft: float


@dataclass(frozen=True)
class VmcaSearch:
    """The downward speed search (config ``checks.vmca.search``): from ``start_stall_ratio``
    to ``floor_stall_ratio`` times the stall speed in steps of ``step_kt``."""

    start_stall_ratio: float
    floor_stall_ratio: float
    step_kt: float


@dataclass(frozen=True)
class Vmca:
    """One engine's VMCA and the balance there (deg, KCAS); NaN where none was found, with
    the reason in ``limited_by``. ``peak_rudder_deg`` is the largest rudder the search met at
    a controllable speed, and where: the margin that decides whether a nearly flat rudder
    curve reaches the travel (docs/calibration.md#minimum-control-speed)."""

    failed_engine: str
    speed_kcas: float
    limited_by: str
    alpha_deg: float
    alpha_capped: bool
    load_factor: float
    beta_deg: float
    bank_deg: float
    aileron_deg: float
    rudder_deg: float
    elevator_deg: float
    dead_propeller_rpm: float
    converged: bool
    peak_rudder_deg: float
    peak_rudder_kcas: float


def vmca(
    fdm,
    governor: Governor,
    limits: ControlLimits,
    failed_engine: str,
    condition: VmcaCondition,
    search: VmcaSearch,
    stall: Stall,
    settings: SteadySettings | None = None,
) -> Vmca:
    """The VMCA of the loaded aircraft with ``failed_engine`` dead (see the module docstring).

    Parameters
    ----------
    limits : ControlLimits
        The surfaces' travel.
    stall : Stall
        The aircraft's stall (`msda.qualities.stall_speed`): its angle caps the 1-g angle of attack,
        its speed scales the search.
    """
    live_right = failed_engine == "left"
    bank = math.radians(condition.bank_deg if live_right else -condition.bank_deg)
    travel = {
        "rudder": tuple(math.radians(x) for x in limits.rudder_deg),
        "aileron": tuple(math.radians(x) for x in limits.aileron_deg),
    }
    engines = Engines((condition.throttle, condition.throttle), failed_engine, False)
    alpha_cap = math.radians(stall.alpha_deg)
    with SteadyFlight(
        fdm,
        governor,
        condition.altitude_ft,
        engines,
        condition.weight_lb,
        condition.cg_shift_ft,
        settings,
    ) as flight:
        balance = _Balance(flight, bank, alpha_cap, stall.speed_kcas, travel)
        speed = search.start_stall_ratio * stall.speed_kcas
        floor = search.floor_stall_ratio * stall.speed_kcas
        last, peak = None, (math.nan, math.nan)
        while speed >= floor:
            point, _ = balance.at_speed(speed, last)
            out = _beyond_travel(point, travel)
            if out:
                break
            last = point
            if not abs(point.values["rudder"]) <= abs(peak[0]):  # NaN at first
                peak = (point.values["rudder"], speed)
            speed -= search.step_kt
        else:
            return _none(failed_engine, f"controllable down to {floor:.1f} KCAS", peak)
        if last is None:
            return _none(
                failed_engine, f"not controllable at {speed:.1f} KCAS, the search start", peak
            )
        low, high = speed, last.values["airspeed_kcas"]
        while high - low > SPEED_TOLERANCE_KT:
            middle = 0.5 * (low + high)
            quick = high - low > QUICK_BRACKET_STEPS * search.step_kt
            point, _ = balance.at_speed(middle, last, quick)
            beyond = _beyond_travel(point, travel)
            if beyond:
                low, out = middle, beyond
            else:
                high, last = middle, point
        point, capped = balance.at_speed(high, last, quick=False)  # the balance reported
        surface = ", ".join(out)
    v = point.values
    return Vmca(
        failed_engine=failed_engine,
        speed_kcas=v["airspeed_kcas"],
        limited_by=surface,
        alpha_deg=math.degrees(v["alpha"]),
        alpha_capped=capped,
        load_factor=1.0 + point.residuals["load_factor"],
        beta_deg=math.degrees(v["beta"]),
        bank_deg=math.degrees(v["phi"]),
        aileron_deg=math.degrees(v["aileron"]),
        rudder_deg=math.degrees(v["rudder"]),
        elevator_deg=math.degrees(v["elevator"]),
        dead_propeller_rpm=point.propeller_rpm[0 if failed_engine == "left" else 1],
        converged=point.converged,
        peak_rudder_deg=math.degrees(peak[0]),
        peak_rudder_kcas=peak[1],
    )


def _beyond_travel(point: SteadyPoint, travel: dict) -> list[str]:
    """Why the balance failed: the surfaces that ended on their travel (`_Balance` solves
    within it), or ``["balance"]`` if it failed with every surface inside (more deflection
    no longer helps); none if it converged."""
    if point.converged:
        return []
    out = [s for s, box in travel.items() if min(abs(point.values[s] - b) for b in box) < 1e-9]
    return out or ["balance"]


def _none(failed_engine: str, reason: str, peak: tuple[float, float]) -> Vmca:
    nan = float("nan")
    return Vmca(
        failed_engine,
        nan,
        reason,
        nan,
        False,
        nan,
        nan,
        nan,
        nan,
        nan,
        nan,
        nan,
        False,
        math.degrees(peak[0]),
        peak[1],
    )


class _Balance:
    """The lateral balance at a speed, at the 1-g angle of attack or the stall angle, every
    surface within its travel."""

    def __init__(self, flight, bank, alpha_cap, stall_kcas, travel):
        self.flight, self.bank, self.alpha_cap, self.stall_kcas = (
            flight,
            bank,
            alpha_cap,
            stall_kcas,
        )
        self.bounds = {**travel, "alpha": (-alpha_cap, alpha_cap)}

    def at_speed(
        self, speed: float, last: SteadyPoint | None, quick: bool = True
    ) -> tuple[SteadyPoint, bool]:
        """Rudder and aileron free, at ``speed``: from the last speed's balance, or from the
        1-g angle of a linear lift curve through the stall. ``quick``: see `_solve`."""
        if last is None:
            start = {"alpha": self.alpha_cap * min(1.0, (self.stall_kcas / speed) ** 2)}
        else:
            start = last.values
        guess = {k: start.get(k, 0.0) for k in ("alpha", "beta", "aileron", "rudder", "elevator")}
        fixed = {"airspeed_kcas": speed, "phi": self.bank, "gamma": 0.0}
        return self._solve(fixed, guess, first_capped=speed < self.stall_kcas, quick=quick)

    def _solve(
        self,
        fixed,
        guess,
        first_capped: bool,
        equations: tuple[str, ...] = LATERAL + PITCH,
        quick: bool = True,
    ) -> tuple[SteadyPoint, bool]:
        """At the 1-g angle of attack, or at the cap where 1-g flight needs more (the 1-g
        solve then ends on the cap, not converged); which is tried first follows
        ``first_capped``, the other only where the first does not hold. ``quick``: the
        propellers settled at the guess only (`msda.qualities.steady.SteadyFlight.solve`)."""
        f = self.flight
        at_cap = {k: v for k, v in guess.items() if k != "alpha"}
        quick = {
            "bounds": self.bounds,
            "resettle": not quick,
            "tolerance": QUICK_TOLERANCE if quick else 1e-14,
        }

        def capped():
            point = f.solve({**fixed, "alpha": self.alpha_cap}, at_cap, equations, **quick)
            return point, point.residuals["load_factor"] < 0.0

        def one_g():
            start = min(guess.get("alpha", self.alpha_cap), self.alpha_cap)
            point = f.solve(fixed, {**at_cap, "alpha": start}, equations + LIFT, **quick)
            return point, point.converged or point.values["alpha"] < self.alpha_cap - 1e-9

        tries = (capped, one_g) if first_capped else (one_g, capped)
        point, holds = tries[0]()
        if holds:
            return point, tries[0] is capped
        second, holds = tries[1]()
        return (second, tries[1] is capped) if holds else (point, tries[0] is capped)
