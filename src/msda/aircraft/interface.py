"""What the flight stage reads of a written aircraft, besides its property names
(`msda.aircraft.properties`): where its folder and JSBSim root are, its surfaces' limits and
its propellers' governor.

`msda.aircraft.jsbsim_model` writes the aircraft with these; it is a separate module because
the writer imports the lattice and the large-sideslip model (and SciPy with them), which a
job that only flies the aircraft does not need: a fly job's imports took 0.55 s with them.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class Governor:
    """The constant-speed propellers' governor: its rpm range and its blade-angle range.

    Attributes
    ----------
    min_rpm, rpm : float
        Governor range: ``fcs/advance-cmd-norm`` 0 selects ``min_rpm``, 1 the governed rpm.
    low_pitch_stop_deg, feather_pitch_deg : float
        Blade-angle range at 0.75 R.
    """

    min_rpm: float
    rpm: float
    low_pitch_stop_deg: float
    feather_pitch_deg: float

    @property
    def pitch_range_deg(self) -> tuple[float, float]:
        return (self.low_pitch_stop_deg, self.feather_pitch_deg)


@dataclass(frozen=True)
class ControlLimits:
    """Deflection limits (deg, AVL signs) and rate limits (deg/s) of the three surfaces:
    config ``aircraft.jsbsim.control_limits``, whose comments give each value's source.

    The lattice deflects the two ailerons antisymmetrically by the same angle, so the aileron
    limit is the equivalent antisymmetric deflection, half the total travel.
    """

    elevator_deg: tuple[float, float]
    aileron_deg: tuple[float, float]
    rudder_deg: tuple[float, float]
    elevator_rate_deg_s: float
    aileron_rate_deg_s: float
    rudder_rate_deg_s: float


def control_limits_from_config(aircraft: Mapping) -> ControlLimits:
    """The surfaces' limits of the config's ``aircraft.jsbsim.control_limits``."""
    limits = aircraft["jsbsim"]["control_limits"]
    return ControlLimits(**{k: tuple(v) if isinstance(v, list) else v for k, v in limits.items()})


def aircraft_folder(root_dir: str | Path, name: str) -> Path:
    """The folder of aircraft ``name`` under the JSBSim root ``root_dir``."""
    return Path(root_dir) / "aircraft" / name


def jsbsim_root(folder: str | Path) -> tuple[Path, str]:
    """The JSBSim root and the aircraft name of an aircraft ``folder`` (the inverse of
    `aircraft_folder`): ``jsbsim.FGFDMExec(str(root)).load_model(name)`` loads it."""
    folder = Path(folder)
    return folder.parent.parent, folder.name
