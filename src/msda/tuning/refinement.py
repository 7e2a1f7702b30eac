"""Refine the Ziegler-Nichols gains to a verified local optimum of each loop's J
(docs/method.md#refinement).

For each loop, in `msda.flight.loops.TUNING_ORDER`, whose tracking error over the metric
window is beyond its tolerance (config ``tuning.refine.tolerance_rms``, physical units), the
loop's controller minimizes ``J = mean (y - y_set)^2`` over the flight, ``y`` the loop's
measured quantity (bank angle for the bank loop: the study's J). A loop within tolerance
keeps its gains, and the gains file says so. The seven gains ``r = [kp, ki, kd, c1, c2, c3,
c4]`` are searched through the five parameters that set the controller (`Box`): the PID
magnitudes with the filter's static gain folded in and the filter's zero and pole time
constants, each between ``gain_range.min`` and ``gain_range.max`` times its Ziegler-Nichols
magnitude (the plant's sign kept from the relay) or, for a loop the relay could not tune,
times the gain that commands the effector's whole authority at an error of
``fallback.full_authority_error``, and the time constants within ``time_constant_s``; in
logarithmic coordinates normalized to [0, 1] (`initial_box`). The gains files hold them as
``r`` with ``c2 = c4 = 1``.

Two stages (`msda.tuning.search`):

1. **Global, on the surrogate** (`msda.tuning.surrogate`: the linearized aircraft with the
   autopilot and actuator layer, hundreds of flights in one batched evaluation):
   ``surrogate.screen_points`` points drawn uniformly in the box (a generator seeded from
   the config's seed and the case's name) and the current gains and the warm start (the
   baseline geometry's optimum for the same state) are flown; the ``starts`` best distinct
   ones start pattern searches on the surrogate's J.
2. **Local, in JSBSim at the study's step** (the flight that decides): the
   ``surrogate.candidates`` best distinct surrogate optima and the warm start are flown,
   each flight stopped once it is ``abandon_factor`` times worse than the best (an
   abandoned start). The ``polish.starts`` best distinct points flown, the current gains
   among them, are polished best first, each to a local optimum at the first poll step
   ``polish.step``, and one lower than every optimum before it on down to ``polish.step_min``
   (`msda.tuning.search.pattern_search`: polls along the gains and along turned
   directions, the progress made first, each flight stopped once it cannot beat the
   incumbent, the step growing back up to ``polish.step`` while the descent outruns it).
   An optimum within ``bound_margin`` of an upper bound widens that bound by
   ``widen_factor`` and its polish goes on at the step it reached, at most
   ``max_widenings`` times per loop, before the last step; a lower bound stays (a gain of a
   hundredth of Ziegler-Nichols does nothing, a time constant of 0.01 s is beyond the
   actuators). The surrogate's J ranks JSBSim's poorly where the linear
   model is not the aircraft (measured on baseline S4, rudder for bank with one engine out:
   its three best optima depart in JSBSim within 4 s of the engine cut), so the JSBSim
   stage chooses among several basins itself.

**Convergence** is the result's: a poll at step ``polish.step_min`` along every gain and
one along as many turned orthogonal directions that both fail, i.e. every neighbour of the
result at that distance, inside the box, flown in JSBSim at the study's step and none lower
by more than ``polish.decrease`` (relative) or the J of an RMS error of
``polish.resolution`` times the loop's tolerance. Where ``polish.max_flights`` run out
before the result has passed it, or while a later start is lower than the certified
optimum (the result is then that lower point), the loop is not converged; where they run
out on a later start still above it, the certified optimum stands and the starts left
unfinished are counted (``unfinished_starts``). The gains file says which, and why. For
the yaw and airspeed loops a point counts only if it does not raise the bank J, so the
result is never worse than Ziegler-Nichols.
"""

from __future__ import annotations

import math
import zlib
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np

from msda.flight.case import Case
from msda.flight.gains import Gains
from msda.flight.loops import BANK, TUNING_ORDER, loop
from msda.flight.metrics import tracking_cost, window_rms
from msda.flight.simulate import COLUMN_INDEX
from msda.tuning.relay import TunedLoop
from msda.tuning.search import PatternResult, distinct, multistart, pattern_search
from msda.tuning.surrogate import EngineCut


@dataclass(frozen=True)
class SurrogateSearch:
    """The global stage's settings (config ``tuning.refine.surrogate``)."""

    dt_s: float
    screen_points: int
    distinct: float
    step: float
    step_min: float
    max_passes: int
    candidates: int


@dataclass(frozen=True)
class Polish:
    """The JSBSim stage's settings (config ``tuning.refine.polish``)."""

    starts: int
    step: float
    step_min: float
    decrease: float
    resolution: float
    max_flights: int


@dataclass(frozen=True)
class RefineSettings:
    """The refinement's settings (config ``tuning.refine``; config/README.md says what each
    means): which loops are refined, the box, the two stages."""

    tolerance_rms: Mapping[str, float]
    starts: int
    seed: int
    warm_start: bool
    gain_range_min: float
    gain_range_max: float
    time_constant_min_s: float
    time_constant_max_s: float
    bound_margin: float
    widen_factor: float
    max_widenings: int
    full_authority_error: Mapping[str, float]
    integral_time_s: float
    derivative_time_s: float
    abandon_factor: float
    surrogate: SurrogateSearch
    polish: Polish

    @classmethod
    def from_config(cls, refine: Mapping) -> RefineSettings:
        """From the config's ``tuning.refine`` section (validated): its nested
        ``gain_range``, ``time_constant_s`` and ``fallback`` entries flattened into the
        fields of those names."""
        nested = ("gain_range", "time_constant_s", "fallback", "surrogate", "polish")
        flat = {k: v for k, v in refine.items() if k not in nested}
        fallback = refine["fallback"]
        return cls(
            **flat,
            gain_range_min=refine["gain_range"]["min"],
            gain_range_max=refine["gain_range"]["max"],
            time_constant_min_s=refine["time_constant_s"]["min"],
            time_constant_max_s=refine["time_constant_s"]["max"],
            full_authority_error=dict(fallback["full_authority_error"]),
            integral_time_s=fallback["integral_time_s"],
            derivative_time_s=fallback["derivative_time_s"],
            surrogate=SurrogateSearch(**refine["surrogate"]),
            polish=Polish(**refine["polish"]),
        )


@dataclass(frozen=True)
class Box:
    """Bounds of one loop's controller in its five effective parameters, searched in
    logarithm.

    The seven gains ``[kp, ki, kd, c1, c2, c3, c4]`` hold two directions that change nothing:
    the filter ``(c1 s + c2)/(c3 s + c4)`` is the same with all four scaled alike, and its
    static gain ``c2/c4`` trades one for one against the PID's. The controller itself is
    ``K_p + K_i/s + K_d s`` times ``(tau_z s + 1)/(tau_p s + 1)``: ``lower`` and ``upper``
    hold the magnitudes ``[K_p, K_i, K_d, tau_z, tau_p]`` (the PID's units,
    `msda.flight.gains.Gains`; seconds), and the PID terms are ``sign * K``. A normalized
    coordinate is the logarithm of its parameter from ``lower`` (0) to ``upper`` (1): a step
    is a ratio, so a valley toward larger gains is a straight line, and the identity filter
    (``tau_z = tau_p``) sits on the diagonal of the last two.
    """

    lower: np.ndarray
    upper: np.ndarray
    sign: float

    #: The searched parameters, in the order of ``lower``, ``upper`` and a point's axis.
    NAMES = ("kp", "ki", "kd", "tau_zero_s", "tau_pole_s")

    def __post_init__(self):
        if not (np.all(self.lower > 0.0) and np.all(self.upper > self.lower)):
            raise ValueError(f"a box needs 0 < lower < upper, got {self.lower}, {self.upper}")

    @property
    def dimension(self) -> int:
        return len(self.NAMES)

    def values(self, z: np.ndarray) -> np.ndarray:
        """The magnitudes at normalized points ``z`` (the last axis is the parameter)."""
        return self.lower * (self.upper / self.lower) ** np.asarray(z, float)

    def signed(self, z: np.ndarray) -> np.ndarray:
        """The gains ``[kp, ki, kd, c1, c2, c3, c4]`` at normalized points ``z``: the
        plant's sign on the PID terms, the filter as ``(tau_z s + 1)/(tau_p s + 1)``."""
        v = self.values(z)
        one = np.ones(v.shape[:-1] + (1,))
        return np.concatenate([self.sign * v[..., :3], v[..., 3:4], one, v[..., 4:5], one], -1)

    def gains(self, z: np.ndarray) -> Gains:
        """The controller at normalized point ``z``."""
        return Gains(*(float(v) for v in self.signed(z)))

    def magnitudes(self, gains: Gains) -> np.ndarray:
        """``[K_p, K_i, K_d, tau_z, tau_p]`` of ``gains``; an unused filter is the identity,
        at the middle of the time constants' range."""
        pid = np.abs([gains.kp, gains.ki, gains.kd])
        if not gains.uses_lead_lag:
            tau = math.sqrt(self.lower[3] * self.upper[3])
            return np.array([*pid, tau, tau])
        return np.array([*(pid * gains.c2 / gains.c4), gains.c1 / gains.c2, gains.c3 / gains.c4])

    def point(self, gains: Gains) -> np.ndarray:
        """The normalized point of ``gains``; a zero magnitude maps to 0, the lower bound."""
        x = self.magnitudes(gains)
        with np.errstate(divide="ignore"):
            z = np.log(x / self.lower) / np.log(self.upper / self.lower)
        return np.where(x > 0.0, z, 0.0)

    def widened(self, at_upper: np.ndarray, factor: float) -> Box:
        """This box with the flagged upper bounds multiplied by ``factor``."""
        return Box(self.lower, np.where(at_upper, factor * self.upper, self.upper), self.sign)

    def holding(self, gains: Gains, factor: float) -> Box:
        """This box, its bounds moved out by ``factor`` beyond ``gains`` where needed to hold
        them inside."""
        x = self.magnitudes(gains)
        lower = np.where((x > 0.0) & (x < self.lower), x / factor, self.lower)
        return Box(lower, np.where(x > self.upper, factor * x, self.upper), self.sign)


def initial_box(tuned: TunedLoop, authority: dict[str, float], settings: RefineSettings) -> Box:
    """The search box of one loop, from its Ziegler-Nichols result or, where the relay found
    no ultimate point, from the effector's authority (see the module docstring)."""
    if tuned.relay is not None and tuned.relay.oscillated:
        g = tuned.gains
        reference = np.abs([g.kp, g.ki, g.kd])
        sign = tuned.relay.sign
    else:
        kp = authority[tuned.effector] / settings.full_authority_error[tuned.loop]
        reference = np.array([kp, kp / settings.integral_time_s, kp * settings.derivative_time_s])
        sign = loop(tuned.loop).expected_sign[tuned.effector]
    if not np.all(reference > 0.0):
        raise ValueError(f"{tuned.loop}: a box needs nonzero reference gains, got {reference}")
    tau = [settings.time_constant_min_s, settings.time_constant_max_s]
    lower = np.array([*(settings.gain_range_min * reference), tau[0], tau[0]])
    upper = np.array([*(settings.gain_range_max * reference), tau[1], tau[1]])
    return Box(lower, upper, sign)


@dataclass(frozen=True)
class FlightRecord:
    """What a gains row says of one flight: its J and whether and when it departed."""

    j: float
    departed: bool
    departure_time_s: float
    departure_reason: str


@dataclass
class LoopRefinement:
    """What refining one loop did (J in the loop's unit squared, at the study's step).

    ``j_spread``, ``gain_spread`` and ``near_optimal_starts`` describe the surrogate's
    starts: the relative excess of their median optimum over the best, the largest
    standard deviation (normalized) of the gains among those within 10 % of the best,
    and their number.

    Where the JSBSim flights went: ``candidate_flights`` to the surrogate's optima and the
    warm start, ``first_start_flights`` to polishing the first (best) start (on to the last
    step, unless the budget ran out first), the rest of ``evaluations`` to the later
    starts. ``first_start_j`` is where the first start's polish ended: the result
    ``polish.starts: 1`` gives, at ``candidate_flights + first_start_flights``, given the
    same warm start and the same gains on the loops searched before this one (a study run
    with one start changes them where they, or the baseline geometry's loops that give the
    warm start, ended at a later start). ``result_start`` numbers the start the search's
    result came from (1 for the first; 0 for a loop not searched); a loop that keeps its
    gains because that result is not lower still names it.
    """

    loop: str
    gains: Gains
    refined: bool
    note: str
    rms: float
    rms_zn: float
    loop_j_before: float = math.nan
    loop_j_after: float = math.nan
    j_surrogate: float = math.nan
    evaluations: int = 0
    surrogate_evaluations: int = 0
    starts: int = 0
    abandoned_starts: int = 0
    unfinished_starts: int = 0
    candidate_flights: int = 0
    first_start_flights: int = 0
    first_start_j: float = math.nan
    result_start: int = 0
    widenings: int = 0
    converged: bool = False
    stop_reason: str = ""
    poll_step: float = math.nan
    j_spread: float = math.nan
    gain_spread: float = math.nan
    near_optimal_starts: int = 0
    log: list[str] = field(default_factory=list)


@dataclass(frozen=True)
class Refinement:
    """The case's final gains, the study's J before and after, the two flights' records,
    and each loop's account."""

    gains: dict[str, Gains]
    j_zn: float
    j_opt: float
    zn_flight: FlightRecord
    final_flight: FlightRecord
    loops: dict[str, LoopRefinement]
    note: str


class _Flights:
    """One case's flights at the study's step, with the costs the refinement reads."""

    def __init__(self, case: Case):
        self.case = case
        self.duration_s = case.scenario.duration_s
        self.records = int(round(self.duration_s * case.simulator.record_hz)) + 1
        self.count = 0

    def cost(self, history, name: str) -> float:
        row, setpoint = loop(name), self.case.setpoints[name]
        return tracking_cost(history, row.column, setpoint, self.duration_s, row.worst(setpoint))

    def fly(
        self,
        gains: dict[str, Gains],
        name: str | None = None,
        above: float = math.inf,
        step_hook=None,
    ):
        """Fly ``gains``; with ``name``, stop once that loop's J is proven above ``above``."""
        stop = None
        if name is not None and math.isfinite(above):
            index, setpoint = COLUMN_INDEX[loop(name).column], self.case.setpoints[name]
            limit, total = above * self.records, [0.0]

            def stop(row: np.ndarray) -> bool:
                total[0] += (row[index] - setpoint) ** 2
                return total[0] > limit

        self.count += 1
        return self.case.fly(gains, step_hook=step_hook, stop_when=stop)

    def record(self, flight) -> FlightRecord:
        return FlightRecord(
            self.cost(flight.history, BANK),
            flight.departed,
            flight.departure_time_s,
            flight.departure_reason,
        )


def _seed(settings: RefineSettings, case: Case, name: str) -> np.random.Generator:
    key = zlib.crc32(f"{case.key}/{name}".encode())
    return np.random.default_rng(np.random.SeedSequence([settings.seed, key]))


def _spread(z: np.ndarray, j: np.ndarray) -> tuple[float, float, int]:
    best = float(j[0])
    near = z[j <= 1.1 * best] if best > 0 else z[j <= best]
    j_spread = float((np.median(j) - best) / best) if best > 0 else 0.0
    gain_spread = float(np.max(np.std(near, axis=0))) if len(near) > 1 else 0.0
    return j_spread, gain_spread, len(near)


def refine_loop(
    flights: _Flights,
    surrogate,
    gains: dict[str, Gains],
    name: str,
    box: Box,
    settings: RefineSettings,
    bank_limit: float,
    current_j: float,
    warm: Gains | None,
    account: LoopRefinement,
) -> tuple[dict[str, Gains], float]:
    """Search one loop (see the module docstring); returns the best gains found and their J
    (the current ones if nothing flies better), and fills ``account``."""
    s, p = settings.surrogate, settings.polish
    rng = _seed(settings, flights.case, name)
    fixed = {k: g.as_array() for k, g in gains.items()}
    sur_bank_limit = math.inf
    if name != BANK:
        sur_bank_limit = float(surrogate.costs(fixed)[BANK][0])
    log = account.log

    def sur_cost_of_gains(r: np.ndarray) -> np.ndarray:
        costs = surrogate.costs({**fixed, name: r})
        j = costs[name]
        if name != BANK:
            j = np.where(costs[BANK] <= sur_bank_limit * (1.0 + 1e-9), j, np.inf)
        account.surrogate_evaluations += len(r)
        return j

    def sur_cost(z: np.ndarray) -> np.ndarray:
        return sur_cost_of_gains(box.signed(z))

    extra = [box.point(gains[name])]
    if warm is not None:
        if warm.kp * box.sign < 0.0:
            log.append(f"{name}: warm start skipped: its plant sign differs from this geometry's")
            warm = None
        else:
            box = box.holding(warm, settings.widen_factor)
            extra = [box.point(gains[name]), box.point(warm)]
    screen = np.vstack([rng.uniform(size=(s.screen_points, box.dimension)), *extra])
    screen = np.clip(screen, 0.0, 1.0)
    j_screen = sur_cost(screen)
    chosen = distinct(
        screen[: s.screen_points], j_screen[: s.screen_points], settings.starts, s.distinct
    )
    starts = np.vstack([screen[chosen], screen[s.screen_points :]])
    account.starts = len(starts)
    search = multistart(
        sur_cost,
        starts,
        s.step,
        s.step_min,
        s.max_passes,
        p.decrease,
        prune=settings.abandon_factor,
        duplicate=s.distinct / 2.0,
    )
    account.j_spread, account.gain_spread, account.near_optimal_starts = _spread(search.z, search.j)
    log.append(
        f"{name}: surrogate: {account.surrogate_evaluations} flights, {len(starts)} starts, "
        f"best J {search.j[0]:.6g}"
    )

    # JSBSim: the best distinct surrogate optima, the current gains and the warm start
    def trial(z: np.ndarray) -> dict[str, Gains]:
        return {**gains, name: box.gains(z)}

    def feasible(flight) -> bool:
        return name == BANK or flights.cost(flight.history, BANK) <= bank_limit

    flown_z, flown_j = [box.point(gains[name])], [current_j]
    picks = distinct(search.z, search.j, s.candidates, s.distinct)
    candidates = [("surrogate", search.z[i]) for i in picks]
    if warm is not None:
        candidates.append(("warm", box.point(warm)))
    for label, z in candidates:
        flight = flights.fly(trial(z), name, settings.abandon_factor * min(flown_j))
        account.evaluations += 1
        j = flights.cost(flight.history, name)
        if flight.stopped_early:
            account.abandoned_starts += 1
            log.append(f"{name}: {label} candidate abandoned ({settings.abandon_factor:g} x best)")
            continue
        log.append(
            f"{name}: {label} candidate J {j:.6g}"
            + ("" if feasible(flight) else ", raises the bank J")
            + f" at {box.gains(z)}"
        )
        if feasible(flight):
            flown_z.append(np.clip(z, 0.0, 1.0))
            flown_j.append(j)
    flown_z, flown_j = np.array(flown_z), np.array(flown_j)

    def jsbsim_cost(z: np.ndarray, above: float) -> float:
        flight = flights.fly(trial(z), name, above)
        if flight.stopped_early or not feasible(flight):
            return math.inf
        return flights.cost(flight.history, name)

    # the convergence test's tolerance: relative, with a floor at the J of an RMS error of
    # resolution x the loop's tolerance
    floor = (p.resolution * settings.tolerance_rms[name]) ** 2

    def lower(j: float) -> float:
        return max(p.decrease * j, floor)

    def polish(z: np.ndarray, j: float, step: float, step_min: float, label: str):
        result = pattern_search(
            jsbsim_cost,
            z,
            j,
            step,
            step_min,
            lower,
            p.max_flights - account.evaluations,
            seed=int(rng.integers(2**32)),
            step_max=p.step,
        )
        account.evaluations += result.evaluations
        log.append(
            f"{name}: {label}: J {j:.6g} -> {result.j:.6g} after {result.evaluations} flights, "
            f"{result.polls} polls; {result.stop_reason}"
        )
        return result

    def finish(result: PatternResult) -> PatternResult:
        """An optimum at the first step polished on to the last. One on an upper bound
        widens it first, at the step it was reached at, so the last step is spent once,
        where the optimum ends."""
        nonlocal box
        finished = False
        while result.converged:
            at_upper = result.z > 1.0 - settings.bound_margin
            if at_upper.any() and account.widenings < settings.max_widenings:
                account.widenings += 1
                wider = box.widened(at_upper, settings.widen_factor)
                bounds = [Box.NAMES[i] for i in np.flatnonzero(at_upper)]
                log.append(
                    f"{name}: optimum on upper bound(s) {bounds}, widened "
                    f"x{settings.widen_factor:g} ({account.widenings}/{settings.max_widenings})"
                )
                z, box = wider.point(box.gains(result.z)), wider
                # certified at its step along every other direction: polish on from there
                step = p.step_min if finished else p.step
                result = polish(z, result.j, step, step, "polish in the widened box")
            elif finished:
                break
            else:
                result = polish(result.z, result.j, p.step / 2.0, p.step_min, "polish")
                finished = True
        return result

    # the best distinct points flown, the current gains among them, best first: each polished
    # to a local optimum at the first step, and one lower than every optimum before it
    # polished on to the last step, so the lowest optimum reached is certified first and a
    # budget spent on a later start leaves it standing
    chosen = distinct(flown_z, flown_j, p.starts, s.distinct)
    start_box = box

    def lower_than(j: float, best) -> bool:
        # lower by what the convergence test counts, as a poll point must be
        return best is None or j < best[0].j - lower(best[0].j)

    account.candidate_flights = account.evaluations
    # (search result, its gains, its start's number): a widening between two results
    # changes the coordinates
    best = cut = None
    for k, i in enumerate(chosen):
        z = flown_z[i] if box is start_box else box.point(start_box.gains(flown_z[i]))
        result = polish(z, float(flown_j[i]), p.step, p.step, f"start {k + 1}/{len(chosen)}")
        if result.converged and lower_than(result.j, best):
            result = finish(result)
        if k == 0:  # what polishing one start would have given, at what cost
            account.first_start_j = result.j
            account.first_start_flights = account.evaluations - account.candidate_flights
        if not result.converged:
            cut = (result, box.gains(result.z), k + 1)
            account.unfinished_starts = len(chosen) - k
            break
        if lower_than(result.j, best):
            best = (result, box.gains(result.z), k + 1)
    # the budget spent while already lower than the certified optimum: that point, unconverged
    result, final, account.result_start = (
        cut if best is None or (cut and lower_than(cut[0].j, best)) else best
    )
    account.stop_reason = result.stop_reason
    if cut is not None:
        unfinished = (
            f"{account.unfinished_starts} of {len(chosen)} starts not finished (flight budget "
            f"spent)"
        )
        if result.converged:  # an unconverged reason says the budget ran out already
            account.stop_reason += f"; {unfinished}"
        log.append(
            f"{name}: {unfinished}; the result is the lowest "
            + ("certified optimum" if result.converged else "point flown")
        )
    account.j_surrogate = float(sur_cost_of_gains(final.as_array()[None])[0])
    account.converged = result.converged
    account.poll_step = result.step
    return {**gains, name: final}, result.j


def refine_case(
    case: Case,
    surrogate,
    tuned: dict[str, TunedLoop],
    authority: dict[str, float],
    settings: RefineSettings,
    warm: dict[str, Gains] | None = None,
) -> Refinement:
    """Refine every loop of one case that misses its tolerance (see the module docstring).

    Parameters
    ----------
    case : Case
        At the study's step: every flight of the refinement, and the one that decides.
    surrogate : msda.tuning.surrogate.Surrogate
        The same case's surrogate (``settings.surrogate.dt_s``).
    tuned : dict
        `msda.tuning.relay.tune_case`'s result.
    authority : dict
        Effector authority (`msda.flight.loops.authorities`): rad, or throttle fraction.
    warm : dict, optional
        The baseline geometry's final gains for the same state, one more candidate start.
    """
    state = case.state
    gains = {name: t.gains for name, t in tuned.items() if t.effector is not None}
    tolerance = settings.tolerance_rms
    window_s = case.scenario.metric_window_s
    flights = _Flights(case)

    def rms(history, name):
        return window_rms(history, loop(name).column, case.setpoints[name], window_s)

    recorder = EngineCut(state.failed_engine) if state.engine_failed else None
    flight = flights.fly(gains, step_hook=recorder)
    if recorder is not None:
        surrogate.use_engine_cut(recorder)
    zn_flight = flights.record(flight)
    history = flight.history
    rms_zn = {name: rms(history, name) for name in TUNING_ORDER}
    loops: dict[str, LoopRefinement] = {}
    note = ""
    if state.effectors[BANK] is None:
        note = "bank loop has no effector left: no gains can hold the bank, nothing refined"
    for name in TUNING_ORDER:
        current = rms(history, name)
        account = LoopRefinement(name, gains.get(name, Gains()), False, "", current, rms_zn[name])
        loops[name] = account
        if state.effectors[name] is None:
            account.note = "open: no effector left"
            continue
        if note:
            account.note = "kept: " + note
            continue
        if current <= tolerance[name] and not flight.departed:
            account.note = f"kept: RMS error {current:.3g} <= {tolerance[name]:g} over the window"
            continue
        account.loop_j_before = flights.cost(history, name)
        box = initial_box(tuned[name], authority, settings)
        trial, j = refine_loop(
            flights,
            surrogate,
            gains,
            name,
            box,
            settings,
            flights.cost(history, BANK),
            account.loop_j_before,
            (warm or {}).get(name),
            account,
        )
        account.loop_j_after = min(j, account.loop_j_before)
        if j < account.loop_j_before:
            flight = flights.fly(trial)
            gains, history = trial, flight.history
            account.gains, account.refined = trial[name], True
            account.note = (
                f"optimized: loop J {account.loop_j_before:.4g} -> {j:.4g}, "
                f"RMS error {current:.3g} -> {rms(history, name):.3g}"
            )
        else:
            account.note = "kept: no point flies better without raising the bank J"
        account.rms = rms(history, name)
    return Refinement(
        gains,
        zn_flight.j,
        flights.cost(history, BANK),
        zn_flight,
        flights.record(flight),
        loops,
        note,
    )
