"""A cheap closed-loop stand-in for one case: the linearized aircraft flown with msda's
autopilot and actuator layer, hundreds of gain sets at once (docs/method.md#refinement).

The refinement's global search runs here; JSBSim then polishes and decides. The airframe is
the linear model the flight_model job writes about the trimmed climbing turn
(`msda.linear.linearize`: ``x' = A (x - x0) + B (u - u0)``, inputs elevator, aileron, rudder
and the left engine's throttle taken off), with the steady climb's altitude rate as a
constant forcing (the climb moves density and so calibrated airspeed), integrated as JSBSim
integrates its own state (JSBSim 1.3's ``FGPropagate`` defaults: translational rates by
Adams-Bashforth 2, rotational rates and attitude by rectangular Euler, position by
Adams-Bashforth 3). Everything between the state and the airframe's inputs is msda's own
JSBSim layer, step for step as JSBSim computes it (``FGPID``, ``FGFilter``, ``FGActuator``;
every component has run the restart's frozen frames at rest, `msda.flight.restart`):

- each loop: ``error = setpoint - measured``, sideslip and airspeed a frame old (JSBSim's
  autopilot runs before its auxiliary model updates them), the bank current; a PID with
  the trapezoidal integrator frozen while the previous frame's output exceeded the
  effector's authority and the derivative a backward difference, then the lead-lag filter
  by Tustin's rule (bypassed when its four coefficients are zero);
- each surface: the autopilot's part clipped to the travel left by the trim, rate-limited,
  added to the trim and clipped to the travel (which binds only where the trim lies
  outside the travel); a failed surface at 0 rad from t = 0 (a step
  from its trimmed deflection);
- throttles: the one-sided differential command (positive takes power off the left engine,
  negative off the right), a first-order lag by Tustin's rule. Taking power off the right
  engine moves the aircraft as the mirror image of taking it off the left;
- the engine cut: as a JSBSim flight of the case recorded it (`use_engine_cut`), or else
  the throttle column's step at the failure time.

Measured quantities (bank, sideslip, calibrated airspeed) and the departure quantities
(alpha, sideslip, body rates) are the linear model's outputs about the trim; the cost is
`msda.flight.metrics.tracking_cost`'s on the 10 Hz record, each error at most the loop's
worst; a flight whose alpha, sideslip or body rate passes its departure limit (config
``flight.departure``) ends there and is charged the worst error for the rest.

What it leaves out makes the polish in JSBSim necessary: aerodynamics beyond the linear
(large sideslip and alpha, the stall, large bank), the propellers' and governors' own
dynamics, and the drift of the trim point over the climb. How well its J ranks JSBSim's is
measured by ``benchmarks/tuning_convergence.py`` (docs/measurements.md).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from msda.aircraft import properties as prop
from msda.aircraft.atmosphere import tas_from_cas_fps
from msda.flight.loops import BANK, EFFECTOR_NAMES, LOOP_NAMES, loop
from msda.linear.linearize import STATES, LinearModel, kinematics
from msda.units import G_FT_S2, RAD_TO_DEG

#: The airframe states kept: N, E and psi enter no force (flat earth), so they are dropped.
KEPT = tuple(STATES.index(s) for s in ("U", "V", "W", "P", "Q", "R", "phi", "theta", "h"))
_NAMES = tuple(STATES[i] for i in KEPT)
#: States whose sign flips in the mirror image (body y velocity, roll and yaw rate, bank).
_LATERAL = ("V", "P", "R", "phi")
#: The surfaces, in `EFFECTOR_NAMES` order (the last effector is differential thrust).
SURFACES = EFFECTOR_NAMES[:3]
#: JSBSim's integrators (``FGPropagate`` defaults) as weights of f[k], f[k-1], f[k-2]:
#: Adams-Bashforth 2 for the body velocities, 3 for the position, Euler for the rest.
_WEIGHTS = {
    "U": (1.5, -0.5, 0.0),
    "V": (1.5, -0.5, 0.0),
    "W": (1.5, -0.5, 0.0),
    "h": (23.0 / 12.0, -16.0 / 12.0, 5.0 / 12.0),
}
#: Output rows of `_outputs`: bank, sideslip, calibrated airspeed, alpha, then p, q, r.
_MEASURED = {"bank": 0, "yaw": 1, "airspeed": 2}
_DEPARTURE_ROWS = [3, 1, 4, 5, 6]


class Integration:
    """``z[k+1] = M z[k] + N u[k]``: ``x' = A x + B u`` integrated as JSBSim integrates,
    ``z = [x, f[k-1] of the multistep rows, f[k-2] of the position]``, ``f = A x + B u``."""

    def __init__(self, a: np.ndarray, dt_s: float):
        n = a.shape[0]
        w = np.array([_WEIGHTS.get(s, (1.0, 0.0, 0.0)) for s in _NAMES])
        self.once = [i for i in range(n) if w[i, 1] != 0.0]
        self.twice = [i for i in range(n) if w[i, 2] != 0.0]
        size = n + len(self.once) + len(self.twice)
        m = np.zeros((size, size))
        m[:n, :n] = np.eye(n) + dt_s * w[:, 0, None] * a
        for j, i in enumerate(self.once):
            m[i, n + j] = dt_s * w[i, 1]
            m[n + j, :n] = a[i]
        for j, i in enumerate(self.twice):
            m[i, n + len(self.once) + j] = dt_s * w[i, 2]
            m[n + len(self.once) + j, n + self.once.index(i)] = 1.0
        self.m, self.n, self.size, self.w0, self.dt_s = m, n, size, w[:, 0], dt_s

    def inputs(self, b: np.ndarray) -> np.ndarray:
        """``N`` of the input columns ``b`` (rows: the kept states)."""
        b = np.atleast_2d(np.asarray(b, float).T).T
        out = np.zeros((self.size, b.shape[1]))
        out[: self.n] = self.dt_s * self.w0[:, None] * b
        out[self.n : self.n + len(self.once)] = b[self.once]
        return out

    def start(self, f0: np.ndarray) -> np.ndarray:
        """The extended state at a steady start whose derivative is ``f0``."""
        z = np.zeros(self.size)
        z[self.n : self.n + len(self.once)] = f0[self.once]
        z[self.n + len(self.once) :] = f0[self.twice]
        return z


@dataclass(frozen=True)
class Actuators:
    """The actuator layer's numbers for one case (`msda.aircraft.jsbsim_model`).

    Attributes
    ----------
    trim_rad, lower_rad, upper_rad : (3,) arrays
        Trimmed elevator, aileron and rudder, and their travel (rad).
    rate_rad_s : (3,) array
        Rate limits.
    failed : (3,) bool array
        Surfaces held at 0 rad.
    throttle_lag_s : float
    engine_failed : (bool, bool)
        Left, right: cut from ``engine_failure_time_s``.
    engine_failure_time_s : float
    """

    trim_rad: np.ndarray
    lower_rad: np.ndarray
    upper_rad: np.ndarray
    rate_rad_s: np.ndarray
    failed: np.ndarray
    throttle_lag_s: float
    engine_failed: tuple[bool, bool]
    engine_failure_time_s: float


class EngineCut:
    """A JSBSim step hook recording what the failed engine does after every frame (the hook
    runs before each frame, so it reads the one before): its thrust and its propeller's
    torque reaction on the airframe; at the first frame, the trimmed values of both
    engines, the mass and the inertia."""

    def __init__(self, failed_engine: str):
        self.engine = prop.engine_index(failed_engine)
        self.thrust_lbs: list[float] = []
        self.torque_ftlb: list[float] = []
        self.frame_dt_s = math.nan

    def _properties(self, engine: int) -> tuple[str, str]:
        return (
            prop.engine_property(engine, "thrust-lbs"),
            prop.engine_property(engine, "propeller-torque-ftlb"),
        )

    def __call__(self, fdm) -> None:
        thrust, torque = self._properties(self.engine)
        if math.isnan(self.frame_dt_s):
            self.frame_dt_s = fdm.get_delta_t()
            self.trim_thrust_lbs = fdm[thrust]
            self.trim_torque_ftlb = [fdm[self._properties(i)[1]] for i in prop.ENGINES]
            self.mass_slugs = fdm[prop.WEIGHT_LB] / G_FT_S2
            self.inertia_slugft2 = tuple(
                fdm[prop.INERTIA_SLUGFT2[k]] for k in ("ixx", "izz", "ixz")
            )
            return
        self.thrust_lbs.append(fdm[thrust])
        self.torque_ftlb.append(fdm[torque])


class Surrogate:
    """The linear closed loop of one case, flown for a batch of gain sets.

    Parameters
    ----------
    model : LinearModel
        About the trimmed start (`msda.linear.linearize.model_from_table`).
    trim_vc_kts : float
        Calibrated airspeed at the trim (the airspeed loop's measured value there).
    actuators : Actuators
    effectors : dict
        Loop to effector (or None), the state's routing.
    authority : dict
        Effector to authority (rad, or throttle fraction): the anti-windup threshold.
    setpoints : dict
        Loop to setpoint (loop unit).
    duration_s, dt_s, record_hz : float
        Flight length, step, record rate (the cost is taken on the record).
    departure : msda.flight.simulate.Departure
    """

    def __init__(
        self,
        model: LinearModel,
        trim_vc_kts: float,
        actuators: Actuators,
        effectors: dict[str, str | None],
        authority: dict[str, float],
        setpoints: dict[str, float],
        duration_s: float,
        dt_s: float,
        record_hz: float,
        departure,
    ):
        keep = list(KEPT)
        a = model.a[np.ix_(keep, keep)]
        self.integration = Integration(a, dt_s)
        left = model.b[keep, EFFECTOR_NAMES.index("differential_thrust")]
        self.mirror = np.array([-1.0 if s in _LATERAL else 1.0 for s in _NAMES])
        self.engine_columns = (left, self.mirror * left)  # throttle off the left, the right
        drift = np.zeros(len(STATES))
        drift[6:] = kinematics(model.x0)
        self.surface_columns = model.b[keep, :3]
        self.drift = drift[keep]
        self.z0 = self.integration.start(self.drift)
        rows, y0 = _outputs(model.x0, trim_vc_kts, keep)
        self.output_rows = np.zeros((rows.shape[0], self.integration.size))
        self.output_rows[:, : len(keep)] = rows
        self.output_y0 = y0
        self.actuators = actuators
        self.loops = tuple(name for name in LOOP_NAMES if effectors.get(name) is not None)
        self.effector_index = [EFFECTOR_NAMES.index(effectors[name]) for name in self.loops]
        self.authority = np.array([authority[effectors[name]] for name in self.loops])
        self.setpoint = np.array([setpoints[name] for name in self.loops])
        self.worst = np.array([loop(name).worst(setpoints[name]) for name in self.loops])
        self.dt_s = dt_s
        self.steps_per_record = int(round(1.0 / (dt_s * record_hz)))
        self.records = int(round(duration_s * record_hz)) + 1
        self.steps = (self.records - 1) * self.steps_per_record
        self.departure = departure
        #: Seconds spent flying batches (the tuning benchmark reads it; never in the data).
        self.flying_s = 0.0
        self.fail_step = math.ceil(actuators.engine_failure_time_s / dt_s - 1e-9)
        failed = np.array(actuators.engine_failed, float)
        #: After the failure time, each step's input to the airframe from the engine cut
        #: (continuous-time, the kept states' rows): the throttle column's step, or the cut
        #: as flown (`use_engine_cut`).
        self.engine_cut = np.tile(
            failed[0] * self.engine_columns[0] + failed[1] * self.engine_columns[1],
            (self.steps + 1, 1),
        )

    def use_engine_cut(self, recorder: EngineCut) -> None:
        """Cut the failed engine as a JSBSim flight of the case cut it.

        The linear model's throttle column is the derivative at full power, where thrust and
        the propeller's torque reaction both scale with power. At the cut they part: the
        torque reaction goes at once with the power, while the windmilling propeller, its
        governor hunting at high blade angle, swings from +1,480 to -850 lb before it settles
        at about -50 lb (measured on the baseline), 1.2 to 1.8 times the thrust the column
        extrapolates. Both are set by the propeller rather than by the gains, so the column
        is split into its torque part (the trimmed torque reaction through the inertia) and
        its thrust part, and each step after the failure time is driven by the thrust and the
        torque reaction the flight recorded (means over the JSBSim frames in the step). A
        flight that ended after the cut holds its last values; one that ended before it
        leaves the column's step.
        """
        thrust = np.asarray(recorder.thrust_lbs, float)
        torque = np.asarray(recorder.torque_ftlb, float)
        if not thrust.size * recorder.frame_dt_s > self.actuators.engine_failure_time_s:
            return
        frames = int(round(self.dt_s / recorder.frame_dt_s))
        wanted = (self.steps + 1) * frames

        def per_step(values: np.ndarray) -> np.ndarray:
            padded = np.concatenate([values, np.full(max(0, wanted - values.size), values[-1])])
            return padded[:wanted].reshape(self.steps + 1, frames).mean(axis=1)

        ixx, izz, ixz = recorder.inertia_slugft2
        # roll and yaw accelerations of a unit rolling moment (JSBSim: L = Ixx p' - Ixz r',
        # N = -Ixz p' + Izz r')
        roll = np.zeros(len(_NAMES))
        roll[[_NAMES.index("P"), _NAMES.index("R")]] = np.linalg.solve(
            np.array([[ixx, -ixz], [-ixz, izz]]), [1.0, 0.0]
        )
        # the left column's thrust part: less its torque reaction, which taking the power
        # off removes
        left_thrust = self.engine_columns[0] + recorder.trim_torque_ftlb[0] * roll
        thrust_column = left_thrust if recorder.engine == 0 else self.mirror * left_thrust
        thrust_per_throttle = -recorder.mass_slugs * thrust_column[_NAMES.index("U")]
        lost = (recorder.trim_thrust_lbs - per_step(thrust)) / thrust_per_throttle
        torque_change = per_step(torque) - recorder.trim_torque_ftlb[recorder.engine]
        self.engine_cut = lost[:, None] * thrust_column + torque_change[:, None] * roll

    def costs(self, gains: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        """Each closed loop's J (loop unit squared, `msda.flight.metrics.tracking_cost`) for a
        batch of gain sets.

        Parameters
        ----------
        gains : dict
            Loop to an ``(n, 7)`` or ``(7,)`` array of ``[kp, ki, kd, c1, c2, c3, c4]``; every
            loop the state closes must be given (all-zero for an open loop). Arrays of one
            row are shared by the batch.
        """
        rows = [np.atleast_2d(np.asarray(gains[name], float)) for name in self.loops]
        n = max(g.shape[0] for g in rows)
        r = np.stack([np.broadcast_to(g, (n, 7)) for g in rows], axis=1)  # (n, loops, 7)
        return dict(zip(self.loops, self._fly(r).T, strict=True))

    def history(self, gains: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        """One gain set's 10 Hz record: ``t_s``, the measured quantities (``phi_deg``,
        ``beta_deg``, ``vc_kts``), ``alpha_deg`` and the body rates, as
        `msda.flight.simulate.RECORD` names them (a departed flight's record ends before
        the departed row)."""
        rows = [np.atleast_2d(np.asarray(gains[name], float)) for name in self.loops]
        trace: list[np.ndarray] = []
        self._fly(np.stack(rows, axis=1), trace)
        y = np.array(trace)[:, 0, :]
        columns = ("phi_deg", "beta_deg", "vc_kts", "alpha_deg", "p_deg_s", "q_deg_s", "r_deg_s")
        history = {c: y[:, i] for i, c in enumerate(columns)}
        history["t_s"] = np.arange(len(y)) * self.steps_per_record * self.dt_s
        return history

    def _fly(self, r: np.ndarray, trace: list | None = None) -> np.ndarray:
        started = time.perf_counter()
        n, n_loops = r.shape[0], r.shape[1]
        dt = self.dt_s
        act = self.actuators
        integration = self.integration
        kp, ki, kd = r[..., 0], r[..., 1], r[..., 2]
        c1, c2, c3, c4 = (r[..., i] for i in range(3, 7))
        ll_on = (c1 != 0) | (c2 != 0) | (c3 != 0) | (c4 != 0)
        with np.errstate(divide="ignore", invalid="ignore"):
            denom = 2.0 * c3 + dt * c4
            # a bypassed filter as the identity: the PID's output passes unchanged
            ca = np.where(ll_on, (2.0 * c1 + dt * c2) / denom, 1.0)
            cb = np.where(ll_on, (dt * c2 - 2.0 * c1) / denom, 0.0)
            cc = np.where(ll_on, (2.0 * c3 - dt * c4) / denom, 0.0)
        ki_half = 0.5 * ki * dt
        kd_dt = kd / dt
        measured = [_MEASURED[name] for name in self.loops]
        stale = np.array([name != BANK for name in self.loops])
        rows_t = np.ascontiguousarray(self.output_rows[measured].T)  # (size, loops)
        any_stale = bool(stale.any())
        error0 = self.setpoint - self.output_y0[measured]
        dep_rows_t = np.ascontiguousarray(self.output_rows[_DEPARTURE_ROWS].T)
        dep_y0 = self.output_y0[_DEPARTURE_ROWS]
        d = self.departure
        dep_limit = np.array([d.max_abs_alpha_deg, d.max_abs_beta_deg, *3 * [d.max_abs_rate_deg_s]])
        m_t = np.ascontiguousarray(integration.m.T)
        # each loop drives one effector; a surface's numbers in the loop's column
        on_surface = np.array([e < len(SURFACES) for e in self.effector_index])
        s_idx = np.minimum(self.effector_index, len(SURFACES) - 1)
        trim = np.where(on_surface, act.trim_rad[s_idx], 0.0)
        ap_lo = np.where(on_surface, act.lower_rad[s_idx] - trim, -np.inf)
        ap_hi = np.where(on_surface, act.upper_rad[s_idx] - trim, np.inf)
        step_rate = np.where(on_surface, act.rate_rad_s[s_idx] * dt, np.inf)
        # a rate-limited move from the trim toward a point within the travel stays within
        # it, so the clip of trim plus the autopilot's part to the travel binds only where
        # the trim itself lies outside the travel
        pos_lo = np.where(on_surface, act.lower_rad[s_idx], -np.inf)
        pos_hi = np.where(on_surface, act.upper_rad[s_idx], np.inf)
        trim_outside_travel = bool(np.any((ap_lo > 0.0) | (ap_hi < 0.0)))
        loop_columns = np.zeros((len(_NAMES), n_loops))
        for i, e in enumerate(self.effector_index):
            if on_surface[i] and not act.failed[e]:
                loop_columns[:, i] = self.surface_columns[:, e]
        loop_inputs_t = integration.inputs(loop_columns).T  # (loops, size)
        # a failed surface sits at 0 rad, a step of minus its trim from t = 0; one the state
        # does not route stays at its trim
        fixed = self.surface_columns @ np.where(act.failed, -act.trim_rad, 0.0) + self.drift
        base_drive = integration.inputs(fixed)[:, 0]
        cut_drive = integration.inputs(self.engine_cut.T).T  # (steps + 1, size)
        thrust_loop = [i for i, e in enumerate(self.effector_index) if e == len(SURFACES)]
        engine_inputs_t = integration.inputs(np.column_stack(self.engine_columns)).T
        lag = dt / act.throttle_lag_s
        lag_a, lag_b = lag / (2.0 + lag), (2.0 - lag) / (2.0 + lag)
        engine_failed = np.array(act.engine_failed)

        x = np.tile(self.z0, (n, 1))
        # the restart's frozen frames ran every component on the trim's error with no gains
        # (`msda.flight.restart.apply_trim`): filters, rate limits and lags start from rest
        e_prev = np.tile(error0, (n, 1))
        integral = np.zeros((n, n_loops))
        ll_in_prev = np.zeros((n, n_loops))
        ll_out_prev = np.zeros((n, n_loops))
        free = np.ones((n, n_loops), bool)
        surface_ap = np.zeros((n, n_loops))
        lag_in_prev = np.zeros((n, 2))
        lag_out_prev = np.zeros((n, 2))
        sums = np.zeros((n, n_loops))
        alive = np.ones(n, bool)
        departed_at = np.full(n, self.records)
        spr = self.steps_per_record
        worst2 = self.worst**2
        # each step's input after the failure time, summed once, not at every step
        drives = base_drive + cut_drive
        # the PID as (kp + kd/dt) e - (kd/dt) e_prev: one addition fewer a step
        kp_plus_kd_dt = kp + kd_dt
        step_down = -step_rate
        sides = np.array([1.0, -1.0])  # the differential command's part for each throttle
        y_prev = x @ rows_t
        with np.errstate(over="ignore", invalid="ignore"):
            for k in range(self.steps + 1):
                y = x @ rows_t
                # sideslip and airspeed as the auxiliary model left them, a frame old
                error = error0 - (np.where(stale, y_prev, y) if any_stale else y)
                y_prev = y
                if k % spr == 0:
                    record = k // spr
                    if trace is not None:
                        trace.append(x @ self.output_rows.T + self.output_y0)
                    squared = (error0 - y) ** 2
                    np.fmin(squared, worst2, out=squared)  # a non-finite error is the worst
                    sums += squared * alive[:, None]
                    dep = np.abs(x @ dep_rows_t + dep_y0)
                    gone = alive & ~(dep <= dep_limit).all(axis=1)
                    if gone.any():
                        # the departed row itself is not flown (`Simulator.fly`)
                        sums[gone] -= squared[gone]
                        departed_at[gone] = record
                        alive &= ~gone
                        x[gone] = self.z0
                        if trace is not None:
                            trace.pop()
                            break
                    if k == self.steps:
                        break
                step = error + e_prev
                step *= ki_half
                np.add(integral, step, out=integral, where=free)
                pid = kp_plus_kd_dt * error
                pid -= kd_dt * e_prev
                pid += integral
                out = pid * ca
                out += ll_in_prev * cb
                out += ll_out_prev * cc
                ll_in_prev, ll_out_prev, e_prev = pid, out, error
                np.less_equal(np.abs(out), self.authority, out=free)
                move = np.maximum(out, ap_lo)
                np.minimum(move, ap_hi, out=move)
                move -= surface_ap
                np.maximum(move, step_down, out=move)
                np.minimum(move, step_rate, out=move)
                surface_ap += move
                du = surface_ap
                if trim_outside_travel:
                    du = np.minimum(np.maximum(surface_ap + trim, pos_lo), pos_hi) - trim
                x = x @ m_t
                x += du @ loop_inputs_t
                x += drives[k] if k >= self.fail_step else base_drive
                if thrust_loop:
                    # each throttle's deviation from full (the one-sided differential
                    # command), lagged; the failed one's is in the cut
                    demand = np.maximum(out[:, thrust_loop[0], None] * sides, 0.0)
                    np.minimum(demand, 1.0, out=demand)
                    lagged = (demand + lag_in_prev) * lag_a + lag_out_prev * lag_b
                    lag_in_prev, lag_out_prev = demand, lagged
                    off = np.minimum(lagged, 1.0)
                    if k >= self.fail_step:
                        off[:, engine_failed] = 0.0
                    x += off @ engine_inputs_t
        missing = self.records - departed_at
        self.flying_s += time.perf_counter() - started
        return (sums + missing[:, None] * worst2) / self.records


def _outputs(x0: np.ndarray, vc_kts: float, keep: list[int]) -> tuple[np.ndarray, np.ndarray]:
    """Rows ``C`` and values ``y0`` of the outputs ``y = y0 + C dx`` about the trim state
    ``x0`` (full 12-state vector; ``dx`` over the kept states): bank, sideslip and alpha
    (deg, JSBSim's ``atan2`` definitions), calibrated airspeed (kt, from true airspeed and
    altitude through the ISA, differentiated numerically), body rates (deg/s)."""
    u, v, w = x0[:3]
    h = x0[STATES.index("h")]
    uw2 = u * u + w * w
    vt2 = uw2 + v * v
    vt = math.sqrt(vt2)
    root = math.sqrt(uw2)
    rows = np.zeros((7, len(STATES)))
    rows[0, STATES.index("phi")] = RAD_TO_DEG
    rows[1, :3] = RAD_TO_DEG * np.array([-v * u / root, root, -v * w / root]) / vt2
    # calibrated airspeed from true airspeed and altitude: tas_from_cas inverted by its
    # central differences (1e-3 kt, 1 ft)
    dvc, dh = 1e-3, 1.0
    dvt_dvc = (tas_from_cas_fps(vc_kts + dvc, h) - tas_from_cas_fps(vc_kts - dvc, h)) / (2 * dvc)
    dvt_dh = (tas_from_cas_fps(vc_kts, h + dh) - tas_from_cas_fps(vc_kts, h - dh)) / (2 * dh)
    rows[2, :3] = np.array([u, v, w]) / vt / dvt_dvc
    rows[2, STATES.index("h")] = -dvt_dh / dvt_dvc
    rows[3, [0, 2]] = RAD_TO_DEG * np.array([-w, u]) / uw2
    for i, s in enumerate(("P", "Q", "R")):
        rows[4 + i, STATES.index(s)] = RAD_TO_DEG
    y0 = np.array(
        [
            RAD_TO_DEG * x0[STATES.index("phi")],
            RAD_TO_DEG * math.atan2(v, root),
            vc_kts,
            RAD_TO_DEG * math.atan2(w, u),
            *(RAD_TO_DEG * x0[STATES.index(s)] for s in ("P", "Q", "R")),
        ]
    )
    return rows[:, keep], y0


def case_surrogate(case, model: LinearModel, trim, limits, throttle_lag_s: float, dt_s: float):
    """The surrogate of one `msda.flight.case.Case`, at step ``dt_s``.

    Parameters
    ----------
    case : Case
        Its state (failures, routing), setpoints, scenario and departure limits.
    model : LinearModel
        The geometry's linear model about the trimmed start (the flight_model job's table).
    trim : msda.flight.trim.Trim
        The trimmed start: surface trims and calibrated airspeed.
    limits : msda.aircraft.interface.ControlLimits
    throttle_lag_s : float
        The actuator layer's throttle lag (config ``aircraft.jsbsim.propulsion``).
    """
    from msda.flight.loops import authorities

    state = case.state
    travel = np.radians([getattr(limits, f"{s}_deg") for s in SURFACES])
    side = state.failed_engine
    actuators = Actuators(
        trim_rad=np.array([trim.elevator_rad, trim.aileron_rad, trim.rudder_rad]),
        lower_rad=travel[:, 0],
        upper_rad=travel[:, 1],
        rate_rad_s=np.radians([getattr(limits, f"{s}_rate_deg_s") for s in SURFACES]),
        failed=np.array([s in state.failed for s in SURFACES]),
        throttle_lag_s=throttle_lag_s,
        engine_failed=tuple(state.engine_failed and side == s for s in prop.ENGINE_SIDES),
        engine_failure_time_s=case.scenario.engine_failure_time_s,
    )
    return Surrogate(
        model,
        trim.airspeed_kcas,
        actuators,
        state.effectors,
        authorities(limits),
        case.setpoints,
        case.scenario.duration_s,
        dt_s,
        case.simulator.record_hz,
        case.simulator.departure,
    )
