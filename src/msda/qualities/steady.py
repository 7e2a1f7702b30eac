"""Steady straight flight of the generated aircraft with the propellers where the governor
leaves them, and any subset of the equilibrium imposed.

The study's trim (`msda.flight.trim`) holds every propeller at the governed 2,000 rpm and
imposes all six body accelerations. The checks against published King Air figures need
more (`msda.qualities.stall_speed`, `msda.qualities.vmca`, the climb rates): near the stall speed a
propeller at zero power, or a dead one, cannot be held at 2,000 rpm (that would need a blade
angle below the 12 deg low-pitch stop: the trim raises there), the published one-engine climb
has the dead propeller feathered, and the minimum control speed imposes the lateral balance
but not the lift. So here:

- the propellers are first brought to the governor's own steady state at the point
  (`msda.flight.restart.settle_under_governor`, equations of motion frozen): a governed
  propeller then has its blade angle balanced at every evaluation (as in the trim), one on
  the low-pitch stop or feathered keeps its blade angle and the rpm it settled at. After a
  solve the propellers are settled again at the solution and the solve repeated until the
  settled rpm no longer moves (`SteadySettings.rpm_tolerance`);
- the state is straight flight (no rotation: p = q = r = 0) at the given airspeed (KCAS),
  altitude, angle of attack, sideslip, bank and flight-path angle (pitch from the
  rate-of-climb constraint, `msda.flight.trim.theta_from_flight_path`), with the surface
  trims of the actuator layer; JSBSim evaluates it at ``run_ic`` as in the trim;
- the alpha-dot derivatives are off while a `SteadyFlight` is open: a steady state has no
  alpha-dot, and JSBSim's comes from the accelerations of the previous evaluation, which are
  not zero where a balance is not imposed;
- the equations are any of the six accelerations and ``load_factor``, the lift of the
  aerodynamic and propulsive forces normal to the flight path over a given weight, minus 1;
- the aerodynamic reference point can be moved forward of the CG (``cg_shift_ft``): every
  aerodynamic moment is then taken about a CG that far aft, the mass and the thrust lines
  unchanged (thrust along body x at the hubs has the same yawing moment about any CG on the
  centre line).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from msda.aircraft import properties as prop
from msda.aircraft.atmosphere import tas_from_cas_fps
from msda.aircraft.interface import Governor
from msda.flight.restart import (
    RestartSettings,
    balance_propellers,
    body_state,
    set_controls,
    set_initial_state,
    settle_under_governor,
    spin_up,
)
from msda.flight.trim import TrimSettings, theta_from_flight_path
from msda.units import FT_TO_IN, G_FT_S2, S_PER_MIN

#: The variables of a steady point: airspeed (KCAS), angles and surface trims (rad).
VARIABLES = ("airspeed_kcas", "alpha", "beta", "phi", "gamma", "elevator", "aileron", "rudder")
#: The equations a solve may impose: JSBSim's body accelerations and the load factor.
EQUATIONS = ("udot", "vdot", "wdot", "pdot", "qdot", "rdot", "load_factor")
_ANGULAR = ("pdot", "qdot", "rdot")
_ALPHADOT_DERIVATIVES = ("CLadot", "Cmadot")


@dataclass(frozen=True)
class Engines:
    """The engines of a steady point: throttles (left, right), the failed engine (its
    throttle is then 0) and whether its propeller is feathered (else it windmills)."""

    throttle: tuple[float, float] = (1.0, 1.0)
    failed_engine: str | None = None
    feathered: bool = False


@dataclass(frozen=True)
class SteadySettings:
    """Numerical settings of the steady solves, not config settings: the tolerances, the
    angular weight, the evaluation budget and the finite-difference step are the trim's,
    read from `msda.flight.trim.TrimSettings` (their home), the rest have theirs here.

    ``rpm_tolerance`` (rpm) is how far a re-settled propeller may move for the solve to be
    consistent with it; ``max_settles`` bounds that repetition. ``restart`` settles the
    propellers to a change of a thousandth of an rpm per frame (a hundredth of its
    ``spin_up_rpm_tolerance``), coarser than a flight's restart: a windmilling propeller's
    rpm settles slowly (a time constant of about 2 s on the King Air), so that leaves it
    within about 0.3 rpm, and 1 rpm moves its drag by about 0.1 %.
    """

    accel_tolerance_ft_s2: float = TrimSettings.accel_tolerance_ft_s2
    angular_tolerance_rad_s2: float = TrimSettings.angular_tolerance_rad_s2
    angular_weight_ft: float = TrimSettings.angular_weight_ft
    rpm_tolerance: float = 1.0
    max_settles: int = 6
    max_evaluations: int = TrimSettings.max_evaluations
    finite_difference_step: float = TrimSettings.finite_difference_step
    restart: RestartSettings = field(
        default_factory=lambda: RestartSettings(spin_up_rpm_tolerance=0.1)
    )


@dataclass(frozen=True)
class SteadyPoint:
    """An evaluated steady point: every variable, every equation's value (imposed or not)
    and what JSBSim made of it."""

    values: dict[str, float]
    residuals: dict[str, float]
    imposed: tuple[str, ...]
    converged: bool
    lift_coefficient: float
    climb_rate_fpm: float
    true_airspeed_fps: float
    surface_positions_rad: tuple[float, float, float]
    thrust_lbs: tuple[float, float]
    propeller_rpm: tuple[float, float]
    blade_angle_deg: tuple[float, float]
    evaluations: int


class SteadyFlight:
    """Steady points of one loaded aircraft at one altitude and engine setting.

    Use as a context manager: the alpha-dot derivatives (and, with ``cg_shift_ft``, the
    aerodynamic reference point) are restored on leaving it. The FDM is left at the last
    point evaluated; restart it from a trim (`msda.flight.restart.apply_trim`) to fly it.

    Parameters
    ----------
    fdm : jsbsim.FGFDMExec
        A loaded aircraft.
    governor : Governor
        Its propellers' governor.
    altitude_ft : float
    engines : Engines
    weight_lb : float, optional
        The weight the load factor is taken on (default: the model's own).
    cg_shift_ft : float
        How far aft of the model's CG the aerodynamic moments are taken (see the module
        docstring).
    settings : SteadySettings, optional
    """

    def __init__(
        self,
        fdm,
        governor: Governor,
        altitude_ft: float,
        engines: Engines,
        weight_lb: float | None = None,
        cg_shift_ft: float = 0.0,
        settings: SteadySettings | None = None,
    ):
        self.fdm, self.governor, self.altitude_ft, self.engines = (
            fdm,
            governor,
            altitude_ft,
            engines,
        )
        self.settings = settings or SteadySettings()
        self.weight_lb = float(fdm[prop.WEIGHT_LB]) if weight_lb is None else weight_lb
        self.cg_shift_ft = cg_shift_ft
        self.evaluations = 0
        self.blade = [governor.low_pitch_stop_deg] * len(prop.ENGINES)
        self.governing: tuple[int, ...] = prop.ENGINES
        self._spinning = False

    def __enter__(self) -> SteadyFlight:
        f = self.fdm
        self._saved = {k: f[prop.derivative(k)] for k in _ALPHADOT_DERIVATIVES}
        for k in self._saved:
            f[prop.derivative(k)] = 0.0
        # the model's reference point is its CG (msda.aircraft.jsbsim_model)
        self._saved_reference_in = f[prop.AERO_REFERENCE_X_IN]
        f[prop.AERO_REFERENCE_X_IN] = self._saved_reference_in - self.cg_shift_ft * FT_TO_IN
        return self

    def __exit__(self, *exc) -> None:
        for k, v in self._saved.items():
            self.fdm[prop.derivative(k)] = v
        self.fdm[prop.AERO_REFERENCE_X_IN] = self._saved_reference_in

    # -- one point -------------------------------------------------------------------

    def _set(self, v: dict[str, float]) -> None:
        f, e = self.fdm, self.engines
        vt = tas_from_cas_fps(v["airspeed_kcas"], self.altitude_ft)
        theta = theta_from_flight_path(v["alpha"], v["beta"], v["phi"], v["gamma"])
        state = body_state(self.altitude_ft, vt, v["alpha"], v["beta"], v["phi"], theta, 0, 0, 0)
        set_initial_state(f, state)
        set_controls(f, (v["elevator"], v["aileron"], v["rudder"]), e.throttle, e.failed_engine)
        if e.feathered and e.failed_engine is not None:
            f[prop.feather_command(prop.engine_index(e.failed_engine))] = 1.0
        self._vt = vt

    def settle(self, v: dict[str, float], continuing: bool = False) -> None:
        """Settle the propellers under the governor at the point ``v`` (all `VARIABLES`).

        By default as a failure there leaves them (`msda.flight.restart.settle_under_governor`:
        from rest the first time, from where they turn after that; a windmilling rpm that has
        two steady values at a blade angle takes the higher). ``continuing`` goes on from
        where they turn instead: the governed ones balanced at their rpm (as the governor
        holds them), the others in manual pitch at their blade angle run to the nearest
        steady rpm (the one a slow change of state reaches: quicker, for a search that moves
        the state in small steps). If one of those would reach the governed rpm (the
        governor would take it over) the governor runs again.
        """
        self._set(v)
        self.fdm.run_ic()
        e, s = self.engines, self.settings.restart
        if continuing and self._spinning:
            self.blade = balance_propellers(
                self.fdm, self.blade, self.governor.pitch_range_deg, s, self.governing, True
            )
            spin_up(self.fdm, self.governor, s, blade_deg=self.blade)
        if not (continuing and self._spinning) or max(self._rpm()) > self.governor.rpm + 1.0:
            settle_under_governor(
                self.fdm,
                self.governor,
                s,
                e.throttle,
                e.failed_engine,
                e.feathered,
                from_rest=not self._spinning,
            )
        self._spinning = True
        self.blade = self._blades()
        dead = None if e.failed_engine is None else prop.engine_index(e.failed_engine)
        # governed: off the low-pitch stop (the governor clips the pitch there) and not feathered
        self.governing = tuple(
            i
            for i in prop.ENGINES
            if self.blade[i] > self.governor.low_pitch_stop_deg and not (e.feathered and i == dead)
        )

    def evaluate(self, v: dict[str, float]) -> dict[str, float]:
        """Every equation's value at the point ``v`` (ft/s^2, rad/s^2, load factor - 1)."""
        self.evaluations += 1
        f = self.fdm
        self._set(v)
        self.blade = balance_propellers(
            f,
            self.blade,
            self.governor.pitch_range_deg,
            self.settings.restart,
            self.governing,
            hold_at_limit=True,
        )
        out = {a.split("/")[1].split("-")[0]: float(f[a]) for a in prop.ACCELERATIONS}
        out["load_factor"] = self._lift_lb(v) / self.weight_lb - 1.0
        return out

    def _lift_lb(self, v: dict[str, float]) -> float:
        x, _, z = (float(self.fdm[p]) for p in prop.BODY_TOTAL_FORCES)
        a = v["alpha"]
        return x * math.sin(a) - z * math.cos(a)

    def _rpm(self) -> tuple[float, ...]:
        return tuple(
            float(self.fdm[prop.engine_property(i, "propeller-rpm")]) for i in prop.ENGINES
        )

    def _blades(self) -> list[float]:
        return [float(self.fdm[prop.engine_property(i, "blade-angle")]) for i in prop.ENGINES]

    def point(self, v: dict[str, float], imposed: tuple[str, ...] = ()) -> SteadyPoint:
        """Evaluate ``v`` and describe it; converged when every ``imposed`` equation is within
        the settings' tolerances."""
        r = self.evaluate(v)
        f = self.fdm
        return SteadyPoint(
            values=dict(v),
            residuals=r,
            imposed=tuple(imposed),
            converged=all(self._within(e, r[e]) for e in imposed),
            lift_coefficient=self._lift_lb(v) / (f[prop.QBAR_PSF] * f[prop.WING_AREA_FT2]),
            climb_rate_fpm=float(f[prop.CLIMB_RATE_FPS]) * S_PER_MIN,
            true_airspeed_fps=self._vt,
            surface_positions_rad=tuple(float(f[prop.surface_position(x)]) for x in prop.SURFACES),
            thrust_lbs=tuple(float(f[prop.engine_property(i, "thrust-lbs")]) for i in prop.ENGINES),
            propeller_rpm=self._rpm(),
            blade_angle_deg=tuple(self.blade),
            evaluations=self.evaluations,
        )

    def _within(self, equation: str, value: float) -> bool:
        s = self.settings
        if equation in _ANGULAR:
            return abs(value) < s.angular_tolerance_rad_s2
        if equation == "load_factor":
            return abs(value) * G_FT_S2 < s.accel_tolerance_ft_s2
        return abs(value) < s.accel_tolerance_ft_s2

    # -- a solve ---------------------------------------------------------------------

    def solve(
        self,
        fixed: dict[str, float],
        guess: dict[str, float],
        equations: tuple[str, ...],
        bounds: dict[str, tuple[float, float]] | None = None,
        resettle: bool = True,
        tolerance: float = 1e-14,
    ) -> SteadyPoint:
        """Solve the ``guess`` variables so that ``equations`` vanish, the others ``fixed``
        (together: all of `VARIABLES`), the propellers settled at the solution.

        Least squares (scipy) on the equations, angular accelerations weighted as in the trim
        and the load factor in g; at least as many equations as unknowns. ``bounds`` keeps
        some unknowns in a range (a surface within its travel: beyond it the actuator
        clips, and the equations would no longer depend on it); the solve is then a
        trust-region reflective one, and a point that needs more than a bound ends on it,
        not converged. The propellers are settled at the guess as a failure there leaves
        them, and after each solve again, continuing from there, until they no longer move.
        With ``resettle`` False they are settled once, at the guess and continuing from
        where they turn (`settle`), and the solve is not repeated (a quicker, slightly less
        consistent answer).
        ``tolerance`` is the least-squares step, cost and gradient tolerance.
        """
        from scipy.optimize import least_squares

        names = tuple(guess)
        if set(names) | set(fixed) != set(VARIABLES) or set(names) & set(fixed):
            raise ValueError(f"fixed {sorted(fixed)} and solved {names} must split {VARIABLES}")
        unknown = set(equations) - set(EQUATIONS)
        if unknown:
            raise ValueError(f"unknown equations {sorted(unknown)}; allowed {EQUATIONS}")
        s = self.settings
        weight = np.array(
            [
                s.angular_weight_ft if e in _ANGULAR else G_FT_S2 if e == "load_factor" else 1.0
                for e in equations
            ]
        )

        def values(x) -> dict[str, float]:
            return {**fixed, **dict(zip(names, map(float, x), strict=True))}

        def residual(x) -> np.ndarray:
            r = self.evaluate(values(x))
            return np.array([r[e] for e in equations]) * weight

        x = np.array([guess[n] for n in names], dtype=float)
        box = (
            {"method": "lm"}
            if not bounds
            else {
                "method": "trf",
                "bounds": (
                    [bounds.get(n, (-np.inf, np.inf))[0] for n in names],
                    [bounds.get(n, (-np.inf, np.inf))[1] for n in names],
                ),
            }
        )
        if bounds:
            lo, hi = box["bounds"]
            x = np.clip(x, lo, hi)

        def solved(start) -> np.ndarray:
            return least_squares(
                residual,
                start,
                **box,
                diff_step=s.finite_difference_step,
                x_scale=np.ones_like(start),
                xtol=tolerance,
                ftol=tolerance,
                gtol=tolerance,
                max_nfev=s.max_evaluations,
            ).x

        self.settle(values(x), continuing=not resettle)
        x = solved(x)
        for _ in range(s.max_settles if resettle else 0):
            before, governing = self._rpm(), self.governing
            # on from the state a failure at the guess left: the same steady rpm, sooner
            self.settle(values(x), continuing=True)
            moved = max(abs(a - b) for a, b in zip(self._rpm(), before, strict=True))
            x = solved(x)  # with the propellers settled where the last solve ended
            if moved < s.rpm_tolerance and self.governing == governing:
                break
        return self.point(values(x), equations)
