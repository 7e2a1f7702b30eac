"""One geometry's flying qualities and checks: the row of ``results/flying_qualities.parquet``
(docs/method.md#flying-qualities).

- Modes (`msda.linear.modes`) of the aircraft linearized (`msda.linear.linearize`) about a
  **wings-level** trim at the scenario's speed, altitude and throttle (a straight climb at full
  throttle, climb angle solved): MIL-F-8785C assesses the modes of straight flight, not of the
  study's 30 deg turn, where the phugoid and the spiral mix with bank. Their MIL-F-8785C levels,
  Class II, Category B (`msda.qualities.milf8785c`).
- |Cn_beta / Cl_beta| of JSBSim's own aerodynamics at that trim (`msda.qualities.probes`).
- The 1-g stall (`msda.qualities.stall_speed`), the minimum control speed with either engine failed
  (`msda.qualities.vmca`; the critical engine's is ``vmca_kcas``) and the climb rates
  (`msda.qualities.steady`) at the conditions of config ``checks``.

Level columns hold 1-3, 4 for worse than Level 3, and 0 where the mode was not found (a roll
and spiral coupled into one oscillation have no separate levels; see `msda.linear.modes`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, replace

from msda.aircraft.geometry import AircraftGeometry
from msda.aircraft.interface import ControlLimits, Governor
from msda.flight.restart import apply_trim
from msda.flight.scenario import Scenario
from msda.flight.trim import straight_climb, trim
from msda.linear.linearize import linearize
from msda.linear.modes import Mode, identify, normal_acceleration_sensitivity
from msda.qualities import milf8785c as mil
from msda.qualities import probes
from msda.qualities.stall_speed import stall
from msda.qualities.steady import Engines, SteadyFlight
from msda.qualities.vmca import Vmca, VmcaCondition, VmcaSearch, vmca

#: Where a mode is missing, its level is this.
NOT_ASSESSED = 0


@dataclass(frozen=True)
class Checks:
    """The conditions of config ``checks`` (weights from ``aircraft``).

    Attributes
    ----------
    weight_lb : float
        The weight of the published figures (the maximum take-off weight).
    stall_altitude_ft, stall_throttle : float
    vmca : VmcaCondition
        Its ``cg_shift_ft`` is the geometry's (`cg_shift_ft`).
    vmca_cg_mac_fraction : float
        The CG of the VMCA, in fractions of the MAC aft of its leading edge.
    vmca_search : VmcaSearch
    climb_altitude_ft, climb_airspeed_kcas : float
    """

    weight_lb: float
    stall_altitude_ft: float
    stall_throttle: float
    vmca: VmcaCondition
    vmca_cg_mac_fraction: float
    vmca_search: VmcaSearch
    climb_altitude_ft: float
    climb_airspeed_kcas: float

    @classmethod
    def from_config(cls, checks: Mapping, aircraft: Mapping) -> Checks:
        weight = float(aircraft["max_takeoff_weight_lb"])
        s, v, c = checks["stall"], checks["vmca"], checks["climb"]
        return cls(
            weight_lb=weight,
            stall_altitude_ft=s["altitude_ft"],
            stall_throttle=s["throttle"],
            vmca=VmcaCondition(v["altitude_ft"], v["bank_deg"], v["throttle"], weight, 0.0),
            vmca_cg_mac_fraction=v["cg_mac_fraction"],
            vmca_search=VmcaSearch(**v["search"]),
            climb_altitude_ft=c["altitude_ft"],
            climb_airspeed_kcas=c["airspeed_kcas"],
        )


def cg_shift_ft(geometry: AircraftGeometry, cg_x_ft: float, mac_fraction: float) -> float:
    """How far aft of the model's CG (``cg_x_ft``) a CG at ``mac_fraction`` of the wing's
    MAC lies."""
    wing = geometry.wing
    leading_edge_x = wing.mac_quarter_chord_ft[0] - 0.25 * wing.mac_ft
    return leading_edge_x + mac_fraction * wing.mac_ft - cg_x_ft


def assess(
    fdm,
    governor: Governor,
    limits: ControlLimits,
    scenario: Scenario,
    checks: Checks,
    cg_shift: float,
) -> dict:
    """The flying-qualities row of the loaded aircraft (see the module docstring);
    ``cg_shift`` (ft) places the VMCA's CG (`cg_shift_ft`)."""
    level = trim(
        fdm,
        straight_climb(scenario.airspeed_kcas, scenario.altitude_ft, scenario.throttle, None),
        governor,
    )
    model = linearize(fdm, level)
    row = {
        "level_trim_converged": level.converged,
        "level_alpha_deg": level.alpha_deg,
        "level_climb_fpm": level.climb_rate_fpm,
        **_modes(identify(model.a), model),
    }
    apply_trim(fdm, level)
    d = probes.stability_derivatives(fdm, level)
    row.update(cnb=d["Cnb"], clb=d["Clb"], cnb_over_clb=abs(d["Cnb"] / d["Clb"]))

    s = stall(fdm, governor, checks.weight_lb, checks.stall_altitude_ft, checks.stall_throttle)
    row.update(vs_kcas=s.speed_kcas, stall_alpha_deg=s.alpha_deg, stall_cl=s.lift_coefficient)
    condition = replace(checks.vmca, cg_shift_ft=cg_shift)
    engines = {
        side: vmca(fdm, governor, limits, side, condition, checks.vmca_search, s)
        for side in ("left", "right")
    }
    row.update(_vmca_columns(engines, cg_shift))
    row.update(_climbs(fdm, governor, checks))
    return row


def _climbs(fdm, governor: Governor, checks: Checks) -> dict[str, float]:
    """Straight wings-level climbs at full throttle: both engines, the left one dead with its
    propeller feathered (the published one-engine figure's condition) and windmilling."""
    out = {}
    for name, engines in (
        ("climb_both_fpm", Engines((1.0, 1.0))),
        ("climb_one_fpm", Engines((1.0, 1.0), "left", feathered=True)),
        ("climb_one_windmilling_fpm", Engines((1.0, 1.0), "left")),
    ):
        with SteadyFlight(fdm, governor, checks.climb_altitude_ft, engines) as flight:
            point = flight.solve(
                {"airspeed_kcas": checks.climb_airspeed_kcas, "phi": 0.0},
                {
                    "alpha": math.radians(5.0),
                    "beta": 0.0,
                    "gamma": math.radians(5.0),
                    "elevator": 0.0,
                    "aileron": 0.0,
                    "rudder": 0.0,
                },
                ("udot", "vdot", "wdot", "pdot", "qdot", "rdot"),
            )
        out[name] = point.climb_rate_fpm if point.converged else math.nan
    return out


def _vmca_columns(engines: dict[str, Vmca], cg_shift: float) -> dict:
    def key(side):
        v = engines[side].speed_kcas
        return -math.inf if math.isnan(v) else v

    critical = max(engines, key=key)
    out = {
        "vmca_kcas": engines[critical].speed_kcas,
        "critical_engine": critical if not math.isnan(engines[critical].speed_kcas) else "none",
        "vmca_cg_shift_ft": cg_shift,
    }
    for side, v in engines.items():
        out |= {
            f"vmca_{side}_kcas": v.speed_kcas,
            f"vmca_{side}_limited_by": v.limited_by,
            f"vmca_{side}_beta_deg": v.beta_deg,
            f"vmca_{side}_aileron_deg": v.aileron_deg,
            f"vmca_{side}_alpha_capped": v.alpha_capped,
            f"vmca_{side}_load_factor": v.load_factor,
            f"vmca_{side}_converged": v.converged,
            f"vmca_{side}_peak_rudder_deg": v.peak_rudder_deg,
            f"vmca_{side}_peak_rudder_kcas": v.peak_rudder_kcas,
        }
    return out


def _modes(modes: dict[str, Mode], model) -> dict:
    nan = math.nan
    out: dict = {}
    sp = modes.get("short_period")
    if sp is not None:
        n_alpha = normal_acceleration_sensitivity(model)
        cap = sp.natural_frequency_rad_s**2 / n_alpha
        zeta_level = mil.short_period_zeta_level(sp.damping_ratio)
        cap_level = mil.short_period_cap_level(cap)
        out |= {
            "sp_zeta": sp.damping_ratio,
            "sp_wn_rad_s": sp.natural_frequency_rad_s,
            "sp_n_alpha_g_per_rad": n_alpha,
            "sp_cap": cap,
            "sp_zeta_level": zeta_level,
            "sp_cap_level": cap_level,
            "sp_level": max(zeta_level, cap_level),
        }
    else:
        out |= dict.fromkeys(("sp_zeta", "sp_wn_rad_s", "sp_n_alpha_g_per_rad", "sp_cap"), nan)
        out |= dict.fromkeys(("sp_zeta_level", "sp_cap_level", "sp_level"), NOT_ASSESSED)
    ph = modes.get("phugoid")
    out |= {
        "phugoid_zeta": ph.damping_ratio if ph else nan,
        "phugoid_wn_rad_s": ph.natural_frequency_rad_s if ph else nan,
        "phugoid_period_s": 2 * math.pi / ph.eigenvalue.imag if ph else nan,
        "phugoid_level": (
            mil.phugoid_level(ph.damping_ratio, ph.natural_frequency_rad_s) if ph else NOT_ASSESSED
        ),
    }
    dr = modes.get("dutch_roll")
    if dr is not None:
        phi_beta = dr.phi_beta(model.x0)
        levels = mil.dutch_roll_levels(dr.damping_ratio, dr.natural_frequency_rad_s, phi_beta)
        out |= {
            "dr_zeta": dr.damping_ratio,
            "dr_wn_rad_s": dr.natural_frequency_rad_s,
            "dr_zeta_wn_rad_s": dr.damping_ratio * dr.natural_frequency_rad_s,
            "dr_phi_beta": phi_beta,
            "dr_wn2_phi_beta": dr.natural_frequency_rad_s**2 * phi_beta,
            "dr_zeta_level": levels["zeta"],
            "dr_zeta_wn_level": levels["zeta_wn"],
            "dr_wn_level": levels["wn"],
            "dr_level": max(levels.values()),
        }
    else:
        out |= dict.fromkeys(
            ("dr_zeta", "dr_wn_rad_s", "dr_zeta_wn_rad_s", "dr_phi_beta", "dr_wn2_phi_beta"), nan
        )
        out |= dict.fromkeys(
            ("dr_zeta_level", "dr_zeta_wn_level", "dr_wn_level", "dr_level"), NOT_ASSESSED
        )
    roll, spiral, coupled = modes.get("roll"), modes.get("spiral"), modes.get("roll_spiral")
    out |= {
        "roll_tau_s": roll.time_constant_s if roll else nan,
        "roll_level": mil.roll_level(roll.time_constant_s) if roll else NOT_ASSESSED,
        "spiral_eigenvalue_1_s": spiral.eigenvalue.real if spiral else nan,
        "spiral_time_to_double_s": spiral.time_to_double_s if spiral else nan,
        "spiral_time_to_half_s": spiral.time_to_half_s if spiral else nan,
        "spiral_level": mil.spiral_level(spiral.eigenvalue.real) if spiral else NOT_ASSESSED,
        "roll_spiral_coupled": coupled is not None,
        "roll_spiral_level": (
            mil.roll_spiral_level(coupled.damping_ratio, coupled.natural_frequency_rad_s)
            if coupled
            else NOT_ASSESSED
        ),
        "coupled_modes": ", ".join(sorted(n for n, m in modes.items() if m.coupled)),
    }
    return out
