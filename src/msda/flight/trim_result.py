"""The record of a solved trim: what was given (`TrimCondition`), what was solved (`Trim`),
and its JSON file (`write_trim`, `read_trim`).

Its own module so that everything that starts from a trim (the restart, the linearization,
the probes, a case) reads the record without importing the solver (`msda.flight.trim`),
which itself restarts the aircraft (`msda.flight.restart`) while it solves.
"""

from __future__ import annotations

import json
import math
from dataclasses import asdict, dataclass, field
from pathlib import Path

from msda.aircraft.interface import Governor
from msda.tables import missing, unusable, write_text


@dataclass(frozen=True)
class TrimCondition:
    """What is given. ``None`` means solved for.

    Exactly two of ``throttle``, ``gamma_deg``, ``beta_deg`` and the turn rate are solved
    (with alpha and the three surface trims): the turn rate is solved when ``bank_deg`` is
    not zero (with ``beta_deg`` given), otherwise the flight is straight (no turn).
    ``failed_engine`` (``"left"``, ``"right"``) is dead, windmilling, from the start.
    """

    altitude_ft: float
    airspeed_kcas: float
    bank_deg: float = 0.0
    throttle: float | None = 1.0
    gamma_deg: float | None = None
    beta_deg: float | None = 0.0
    failed_engine: str | None = None

    @property
    def turning(self) -> bool:
        return self.bank_deg != 0.0

    def unknowns(self) -> tuple[str, ...]:
        names = ["alpha", "elevator", "aileron", "rudder"]
        if self.gamma_deg is None:
            names.append("gamma")
        if self.throttle is None:
            names.append("throttle")
        if self.beta_deg is None:
            names.append("beta")
        if self.turning:
            if self.beta_deg is None:
                raise ValueError("a turn is trimmed at given sideslip (the turn rate is solved)")
            names.append("turn_rate")
        if len(names) != 6:
            raise ValueError(f"the trim needs six unknowns, {self} gives {names}")
        return tuple(names)


@dataclass(frozen=True)
class Trim:
    """A solved trim: the state, the controls, the propellers and how well it converged.

    ``governor_rpm`` (minimum, governed) and ``pitch_range_deg`` (low-pitch stop, feather)
    are the governor the trim was solved with, which a restart from it uses.
    """

    condition: TrimCondition
    airspeed_kcas: float
    true_airspeed_fps: float
    altitude_ft: float
    alpha_deg: float
    beta_deg: float
    gamma_deg: float
    theta_deg: float
    phi_deg: float
    turn_rate_rad_s: float
    p_rad_s: float
    q_rad_s: float
    r_rad_s: float
    elevator_rad: float
    aileron_rad: float
    rudder_rad: float
    throttle: tuple[float, float]
    blade_angle_deg: tuple[float, float]
    propeller_rpm: tuple[float, float]
    thrust_lbs: tuple[float, float]
    climb_rate_fpm: float
    residuals: dict[str, float]
    linear_residual_ft_s2: float
    angular_residual_rad_s2: float
    converged: bool
    evaluations: int
    governor_rpm: tuple[float, float]
    pitch_range_deg: tuple[float, float]
    extra: dict[str, float] = field(default_factory=dict)

    @property
    def governor(self) -> Governor:
        return Governor(
            min_rpm=self.governor_rpm[0],
            rpm=self.governor_rpm[1],
            low_pitch_stop_deg=self.pitch_range_deg[0],
            feather_pitch_deg=self.pitch_range_deg[1],
        )

    def as_dict(self) -> dict:
        d = asdict(self)
        d["condition"] = asdict(self.condition)
        return d


def write_trim(trim_result: Trim, path) -> Path:
    """Write a trim as JSON (every field, for `read_trim` and for the record), atomically."""
    return write_text(json.dumps(trim_result.as_dict(), indent=2, sort_keys=True) + "\n", path)


#: The tuple-valued fields of a `Trim` (JSON stores them as lists).
_PAIRS = ("throttle", "blade_angle_deg", "propeller_rpm", "thrust_lbs", "governor_rpm",
          "pitch_range_deg")  # fmt: skip


def read_trim(path) -> Trim:
    """The `Trim` written by `write_trim`.

    Raises
    ------
    msda.tables.TableError
        Naming the file if it is missing, not JSON, not a trim or holds a value that is not
        a finite number.
    """
    path = Path(path)
    try:
        d = json.loads(path.read_text())
    except FileNotFoundError:
        raise missing(path) from None
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as e:
        raise unusable(path, f"not a trim file ({type(e).__name__}: {e})") from None
    try:
        bad = [k for k, v in _numbers(d) if not math.isfinite(v)]
        d["condition"] = TrimCondition(**d["condition"])
        for key in _PAIRS:
            d[key] = tuple(d[key])
        result = Trim(**d)
    except (AttributeError, KeyError, TypeError, ValueError) as e:
        raise unusable(path, f"not a trim written by msda ({type(e).__name__}: {e})") from None
    if bad:
        raise unusable(path, f"{', '.join(bad)} not finite")
    return result


def _numbers(d: dict, where: str = ""):
    """Every (path, number) in a trim's dict (booleans and strings skipped)."""
    for key, value in d.items():
        name = f"{where}{key}"
        if isinstance(value, dict):
            yield from _numbers(value, f"{name}.")
        elif isinstance(value, (tuple, list)):
            yield from ((f"{name}[{k}]", float(v)) for k, v in enumerate(value))
        elif isinstance(value, (int, float)) and not isinstance(value, bool):
            yield name, float(value)
