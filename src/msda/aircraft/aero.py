"""Whole-aircraft aerodynamics of one geometry: lattice, bodies, alpha-dot, stall and polar.

Everything is about the CG from the mass model (docs/method.md#aerodynamic-reference-and-axes),
in stability axes, per radian, on the wing reference area, span and MAC, at the study's flight
condition (the scenario's altitude and calibrated airspeed, so the lattice runs at that Mach
number).

- Lifting surfaces: the vortex lattice (`msda.aircraft.vlm`, AVL's formulation and default
  vortex core), derivatives taken at ``alpha_ref``: the angle at which the untrimmed
  aircraft carries the lift of the scenario's steady turn, ``n W`` with ``n = 1/cos(bank)``.
- Bodies: Raymer/DATCOM increments for the fuselage and both nacelles
  (`msda.aircraft.bodies`) on Cm_alpha, Cn_beta, CY_beta and the low wing's Cl_beta.
- Alpha-dot: tail lag, ``CL_adot = 2 a_h (l_h/c) de/da`` and
  ``Cm_adot = -2 a_h (l_h/c)^2 de/da`` with ``a_h`` the isolated tail's lift slope on the
  wing reference area; both the tail slope and the downwash gradient come from the lattice
  (the tail with and without the wing), DATCOM's gradient is kept for comparison.
- Stall: the critical-section method on the lattice's span loading, sections reaching the
  configured ``c_l,max`` (root to tip); past stall the lift and drag blend into the flat
  plate (``CN = CD_max sin(alpha)``, Viterna's ``CD_max = 1.11 + 0.018 A``) with Beard and
  McLain's sigmoid, its centre set so that the blended peak is exactly CLmax.
- Drag: ``CD0`` from the component buildup (`msda.aircraft.drag`) plus
  ``CL^2/(pi A e)`` with the lattice's span efficiency corrected for viscous lift-dependent
  drag (Kroo).
- Sideslip: the static forces and moments to +-30 deg of sideslip as tables in (alpha,
  beta) and, for the fin with its rudder, (alpha, beta, rudder) (`msda.aircraft.sideslip`,
  `msda.aircraft.fin`, `msda.aircraft.crossflow`); at small angles their slopes are the
  linear derivatives here.
- Propellers: the normal force's increments on the derivatives at full power and with the
  left propeller windmilling (`msda.aircraft.propeller_normal_force`), reported beside the
  airframe's (``prop_*``); JSBSim applies the force per engine in flight.

Control-deflection signs are AVL's: elevator positive trailing edge down, aileron positive
right aileron trailing edge down (left up), rudder positive trailing edge to starboard (a
right-hand turn about the fin's upward hinge line, geometry axes x aft, y right, z up: the
fin is pushed to port), so Cm_de < 0, Cl_da < 0, Cn_dr > 0 and CY_dr < 0
(docs/method.md#sign-conventions).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from msda.aircraft import bodies, sideslip
from msda.aircraft.atmosphere import isa, tas_from_cas_fps
from msda.aircraft.crossflow import ViscousCrossflow
from msda.aircraft.drag import (
    DragBuildup,
    oswald_efficiency,
    parasite_drag,
    propeller_drag_area_ft2,
)
from msda.aircraft.fin import (
    FinLiftCurve,
    FinStall,
    fuselage_sidewash,
    lattice_lift_slope,
    stall_beta_deg,
)
from msda.aircraft.geometry import AircraftGeometry, build, lattice_configuration
from msda.aircraft.mass import MassProperties, mass_properties
from msda.aircraft.propeller import PropellerDesign
from msda.aircraft.propeller_normal_force import (
    OperatingPoint,
    PropellerIncrements,
    increments,
    operating_point,
    upwash_gradient,
)
from msda.aircraft.stall_blend import flat_plate_normal_force, stall_curves
from msda.aircraft.surfaces import Configuration
from msda.aircraft.vlm import Lattice, StabilityDerivatives
from msda.units import KT_TO_FPS

_TAIL = ("htail", "vtail")
_WITHOUT_FIN = ("wing", "htail")


@dataclass(frozen=True)
class AeroModel:
    """One geometry's mass properties and aerodynamics.

    Attributes
    ----------
    derivatives : dict
        Scalars: the whole-aircraft derivatives (per rad, stability axes, about the CG),
        mass properties and the reference quantities, flight condition and stall data.
    alpha_sweep : dict of numpy.ndarray
        Lattice-plus-body coefficients and derivatives tabulated versus ``alpha_deg``.
    polar : dict of numpy.ndarray
        ``alpha_deg, CL, CD`` through stall.
    alpha_beta, fin : dict of numpy.ndarray
        The static tables at large sideslip (`msda.aircraft.sideslip`): the airframe
        without the fin over (alpha, beta), the fin with its rudder over (alpha, beta,
        rudder), long form, the frame of each column in `msda.aircraft.sideslip`.
    configuration : Configuration
        The lifting surfaces as solved, with the CG as moment reference (for the .avl file).
    """

    geometry: AircraftGeometry
    mass: MassProperties
    drag: DragBuildup
    derivatives: dict[str, float]
    alpha_sweep: dict[str, np.ndarray]
    polar: dict[str, np.ndarray]
    alpha_beta: dict[str, np.ndarray]
    fin: dict[str, np.ndarray]
    configuration: Configuration


def _arange(spec) -> np.ndarray:
    start, stop, step = spec
    return np.arange(start, stop + 0.5 * step, step)


def _critical_section(
    sd_a: StabilityDerivatives,
    sd_b: StabilityDerivatives,
    wing_semispan_ft: float,
    clmax_root: float,
    clmax_tip: float,
) -> float:
    """Angle (deg) at which the first wing section reaches its c_l,max; section lift is
    linear in alpha in the lattice, so two solutions fix it everywhere."""
    alphas = []
    for name, strips_a in sd_a.strips.items():
        if not name.startswith("wing"):
            continue
        strips_b = sd_b.strips[name]
        eta = np.abs(strips_a.yle) / wing_semispan_ft
        clmax = clmax_root + (clmax_tip - clmax_root) * np.clip(eta, 0.0, 1.0)
        slope = (strips_b.cl - strips_a.cl) / (sd_b.alpha_deg - sd_a.alpha_deg)
        alphas.append(sd_a.alpha_deg + (clmax - strips_a.cl) / slope)
    return float(np.min(np.concatenate(alphas)))


@dataclass(frozen=True)
class FlightCondition:
    """The study's flight condition: the scenario's altitude and calibrated airspeed, in the
    standard atmosphere.

    Attributes
    ----------
    altitude_ft : float
    tas_fps : float
        True airspeed.
    mach : float
        The Mach number the lattice runs at.
    density_slug_ft3 : float
    qbar_psf : float
        Dynamic pressure.
    """

    altitude_ft: float
    tas_fps: float
    mach: float
    density_slug_ft3: float
    qbar_psf: float


def flight_condition(scenario: dict) -> FlightCondition:
    """The scenario's flight condition in the standard atmosphere."""
    altitude_ft = scenario["altitude_ft"]
    tas_fps = tas_from_cas_fps(scenario["airspeed_kcas"], altitude_ft)
    atm = isa(altitude_ft)
    return FlightCondition(
        altitude_ft,
        tas_fps,
        tas_fps / atm.speed_of_sound_fps,
        atm.density_slug_ft3,
        0.5 * atm.density_slug_ft3 * tas_fps**2,
    )


@dataclass(frozen=True)
class Loading:
    """The mass step: the mass model and the moment reference of every coefficient.

    Attributes
    ----------
    mass : MassProperties
    cg_ft : (float, float, float)
        The CG in geometry axes, its y set to zero.
    """

    mass: MassProperties
    cg_ft: tuple[float, float, float]


def _loading(geometry: AircraftGeometry, aircraft: dict) -> Loading:
    """The mass step: the mass model of the geometry and its CG."""
    mass = mass_properties(geometry, aircraft)
    # the aircraft is symmetric: the CG's y is zero up to rounding, and is taken as zero
    return Loading(mass, (float(mass.cg_ft[0]), 0.0, float(mass.cg_ft[2])))


@dataclass(frozen=True)
class Lattices:
    """The three vortex lattices of one geometry, all about the CG at the study's Mach.

    Attributes
    ----------
    configuration : Configuration
        All lifting surfaces (the .avl file's).
    whole, tail_alone, without_fin : Lattice
        All surfaces; the two tail surfaces alone (the isolated tail, for the downwash);
        wing and horizontal tail (the airframe without the fin, for the sideslip tables).
    """

    configuration: Configuration
    whole: Lattice
    tail_alone: Lattice
    without_fin: Lattice


def _lattices(
    geometry: AircraftGeometry,
    lattice: dict,
    claf: dict,
    cg_ft: tuple[float, float, float],
    mach: float,
) -> Lattices:
    """The lattices of all surfaces, of the tail alone and of the airframe without the fin."""
    config = lattice_configuration(geometry, lattice, claf, cg_ft, mach)

    def of(surfaces):
        return Lattice.from_configuration(
            lattice_configuration(geometry, lattice, claf, cg_ft, mach, surfaces=surfaces)
        )

    return Lattices(config, Lattice.from_configuration(config), of(_TAIL), of(_WITHOUT_FIN))


@dataclass(frozen=True)
class ReferenceRuns:
    """The lattice runs at the reference angle of attack, ``alpha_ref``: the angle at which
    the untrimmed aircraft carries the lift of the scenario's steady turn.

    Attributes
    ----------
    at_zero : StabilityDerivatives
        The whole aircraft at zero angle of attack (``CL0``, ``Cm0``).
    at_ref : StabilityDerivatives
        The whole aircraft at ``alpha_ref``: the derivatives.
    tail_at_ref : StabilityDerivatives
        The isolated tail at ``alpha_ref``.
    """

    at_zero: StabilityDerivatives
    at_ref: StabilityDerivatives
    tail_at_ref: StabilityDerivatives

    @property
    def alpha_ref_deg(self) -> float:
        return self.at_ref.alpha_deg


def _reference_runs(
    lattices: Lattices, weight_lb: float, cg_ft, bank_deg: float, qbar_psf: float, sref_ft2: float
) -> ReferenceRuns:
    """Solve the whole aircraft at zero and (three Newton steps) at ``alpha_ref``, and
    the isolated tail at ``alpha_ref``."""
    # the lift of the scenario's steady turn, n W with n = 1/cos(bank), fixes the angle
    cl_required = weight_lb / math.cos(math.radians(bank_deg)) / (qbar_psf * sref_ft2)
    at0 = lattices.whole.solve(0.0, ref=cg_ft)
    ref = at0
    for _ in range(3):  # Newton on the lattice's (very nearly linear) lift curve
        ref = lattices.whole.solve(
            ref.alpha_deg + math.degrees((cl_required - ref.CLtot) / ref.CLa), ref=cg_ft
        )
    return ReferenceRuns(at0, ref, lattices.tail_alone.solve(ref.alpha_deg, ref=cg_ft))


@dataclass(frozen=True)
class BodyIncrements:
    """The fuselage's and nacelles' increments on the lattice's derivatives
    (`msda.aircraft.bodies`), per rad.

    Attributes
    ----------
    cm_alpha_per_rad, cn_beta_per_rad : float
        Fuselage and both nacelles.
    cy_beta_per_rad : float
        Fuselage.
    cl_beta_per_rad : float
        The low wing's on the fuselage.
    """

    cm_alpha_per_rad: float
    cn_beta_per_rad: float
    cy_beta_per_rad: float
    cl_beta_per_rad: float


def _body_increments(geometry: AircraftGeometry) -> BodyIncrements:
    """The bodies' increments (Raymer/DATCOM, `msda.aircraft.bodies`)."""
    wing = geometry.wing
    return BodyIncrements(
        bodies.body_cm_alpha(geometry.fuselage, wing)
        + sum(bodies.body_cm_alpha(n, wing) for n in geometry.nacelles),
        bodies.body_cn_beta(geometry.fuselage, wing)
        + sum(bodies.body_cn_beta(n, wing) for n in geometry.nacelles),
        bodies.body_cy_beta(geometry.fuselage, wing),
        bodies.wing_position_cl_beta(wing, geometry.fuselage),
    )


@dataclass(frozen=True)
class AlphaDot:
    """Tail lag: the alpha-dot derivatives from the lattice's own downwash.

    Attributes
    ----------
    deps_dalpha : float
        The downwash gradient at the tail: one less the ratio of the tail's lift slope in
        the aircraft to the isolated tail's.
    cl_adot_per_rad, cm_adot_per_rad : float
    """

    deps_dalpha: float
    cl_adot_per_rad: float
    cm_adot_per_rad: float


def _alpha_dot(runs: ReferenceRuns, geometry: AircraftGeometry, cg_ft, cref_ft: float) -> AlphaDot:
    """The alpha-dot derivatives: ``CL_adot = 2 a_h (l_h/c) de/da`` and
    ``Cm_adot = -2 a_h (l_h/c)^2 de/da``, ``a_h`` the isolated tail's lift slope."""

    def htail_slope(sd):
        return sum(s.CLa for name, s in sd.surfaces.items() if name.startswith("htail"))

    tail_isolated = htail_slope(runs.tail_at_ref)
    deps_dalpha = 1.0 - htail_slope(runs.at_ref) / tail_isolated
    tail_arm_ft = geometry.htail.mac_quarter_chord_ft[0] - cg_ft[0]
    return AlphaDot(
        deps_dalpha,
        2.0 * tail_isolated * (tail_arm_ft / cref_ft) * deps_dalpha,
        -2.0 * tail_isolated * (tail_arm_ft / cref_ft) ** 2 * deps_dalpha,
    )


@dataclass(frozen=True)
class Drag:
    """The drag step: the component buildup and the lift-dependent drag factor.

    Attributes
    ----------
    build_up : DragBuildup
        At the study's flight condition.
    cd0_cruise : float
        ``CD0`` at the config's comparison (cruise) condition.
    e_oswald : float
        The lattice's span efficiency corrected for viscous lift-dependent drag (Kroo).
    k_induced : float
        ``1/(pi A e_oswald)``.
    """

    build_up: DragBuildup
    cd0_cruise: float
    e_oswald: float
    k_induced: float


def _drag(
    geometry: AircraftGeometry, drag: dict, condition: FlightCondition, e_inviscid: float
) -> Drag:
    """The drag step at the study's flight condition (and ``CD0`` at the cruise condition)."""
    build_up = parasite_drag(geometry, drag, condition.altitude_ft, condition.tas_fps)
    cruise = drag["comparison_condition"]
    cd0_cruise = parasite_drag(
        geometry, drag, cruise["altitude_ft"], cruise["tas_kt"] * KT_TO_FPS
    ).cd0
    aspect_ratio = geometry.wing.aspect_ratio
    e_osw = oswald_efficiency(e_inviscid, build_up.cd0, aspect_ratio)
    return Drag(build_up, cd0_cruise, e_osw, 1.0 / (math.pi * aspect_ratio * e_osw))


@dataclass(frozen=True)
class Stall:
    """The stall step and the polar through it.

    Attributes
    ----------
    alpha_stall_deg : float
        The critical section's angle (`_critical_section`).
    cl_max : float
        The lattice's lift at ``alpha_stall_deg``.
    cd_max_flat_plate : float
        Viterna's flat plate, ``1.11 + 0.018 A``.
    blend_alpha0_deg : float
        The sigmoid's centre, set so that the blended peak is ``cl_max``.
    polar : dict of numpy.ndarray
        ``alpha_deg, CL, CD``.
    """

    alpha_stall_deg: float
    cl_max: float
    cd_max_flat_plate: float
    blend_alpha0_deg: float
    polar: dict[str, np.ndarray]


def _stall(whole: Lattice, runs: ReferenceRuns, wing, cg_ft, aero: dict, drag: Drag) -> Stall:
    """The critical section's stall and the polar blended into the flat plate past it."""
    ref = runs.at_ref
    high = whole.solve(ref.alpha_deg + 4.0, ref=cg_ft)
    alpha_crit = _critical_section(
        ref, high, wing.semispan_ft, **{f"clmax_{k}": v for k, v in aero["section_clmax"].items()}
    )
    cl0 = runs.at_zero.CLtot
    clmax = cl0 + ref.CLa * math.radians(alpha_crit)
    cd_max = flat_plate_normal_force(wing.aspect_ratio)
    polar_alpha = _arange(aero["polar_alpha_deg"])
    cl_polar, cd_polar, alpha0 = stall_curves(
        polar_alpha,
        cl0,
        ref.CLa,
        clmax,
        drag.build_up.cd0,
        drag.k_induced,
        cd_max,
        aero["stall_blend_rate_per_rad"],
    )
    return Stall(
        alpha_crit,
        clmax,
        cd_max,
        alpha0,
        {"alpha_deg": polar_alpha, "CL": cl_polar, "CD": cd_polar},
    )


def _airframe_derivatives(
    geometry: AircraftGeometry,
    loading: Loading,
    condition: FlightCondition,
    runs: ReferenceRuns,
    body: BodyIncrements,
    adot: AlphaDot,
    drag: Drag,
    stall: Stall,
    aircraft: dict,
    aero: dict,
) -> dict[str, float]:
    """The airframe's scalars: mass properties, references, flight condition, the lattice's
    derivatives with the bodies' increments, drag and stall (the ``derivatives`` table's
    first columns, in its order)."""
    mass, cg = loading.mass, loading.cg_ft
    wing = geometry.wing
    ref, at0 = runs.at_ref, runs.at_zero
    # AVL's control roll and yaw moments are about body axes; the table is in stability axes
    ail, elev, rud = ref.controls["aileron"], ref.controls["elevator"], ref.controls["rudder"]

    def drag_area_ft2(feathered):
        return propeller_drag_area_ft2(
            geometry.propulsors[0].propeller_diameter_ft,
            aircraft["engines"]["propeller_blades"],
            feathered,
        )

    derivatives = {
        "mass_lb": mass.weight_lb,
        "empty_weight_lb": mass.empty_weight_lb,
        "cg_x_ft": cg[0],
        "cg_z_ft": cg[2],
        "ixx_slugft2": mass.ixx_slugft2,
        "iyy_slugft2": mass.iyy_slugft2,
        "izz_slugft2": mass.izz_slugft2,
        "ixz_slugft2": mass.ixz_slugft2,
        "sref_ft2": wing.area_ft2,
        "cref_ft": wing.mac_ft,
        "bref_ft": wing.span_ft,
        "mach": condition.mach,
        "qbar_psf": condition.qbar_psf,
        "alpha_ref_deg": runs.alpha_ref_deg,
        "CL_ref": ref.CLtot,
        "CLa": ref.CLa,
        "CL0": at0.CLtot,
        "Cma": ref.Cma + body.cm_alpha_per_rad,
        "Cm0": at0.Cmtot,
        "CLq": ref.CLq,
        "Cmq": ref.Cmq,
        "CLadot": adot.cl_adot_per_rad,
        "Cmadot": adot.cm_adot_per_rad,
        "CLde": elev.CL,
        "Cmde": elev.Cm,
        "CYb": ref.CYb + body.cy_beta_per_rad,
        "Clb": ref.Clb + body.cl_beta_per_rad,
        "Cnb": ref.Cnb + body.cn_beta_per_rad,
        "CYp": ref.CYp,
        "Clp": ref.Clp,
        "Cnp": ref.Cnp,
        "CYr": ref.CYr,
        "Clr": ref.Clr,
        "Cnr": ref.Cnr,
        "CYda": ail.CY,
        "Clda": ail.Cl_stability,
        "Cnda": ail.Cn_stability,
        "CYdr": rud.CY,
        "Cldr": rud.Cl_stability,
        "Cndr": rud.Cn_stability,
        "CD0": drag.build_up.cd0,
        "CD0_cruise": drag.cd0_cruise,
        "e_inviscid": ref.e,
        "e_oswald": drag.e_oswald,
        "CLmax": stall.cl_max,
        "alpha_stall_deg": stall.alpha_stall_deg,
        "stall_blend_alpha0_deg": stall.blend_alpha0_deg,
        "stall_blend_rate_per_rad": aero["stall_blend_rate_per_rad"],
        "CDmax_flat_plate": stall.cd_max_flat_plate,
        "deps_dalpha": adot.deps_dalpha,
        "deps_dalpha_datcom": bodies.downwash_gradient(wing, geometry.htail),
        "body_Cma": body.cm_alpha_per_rad,
        "body_Cnb": body.cn_beta_per_rad,
        "body_CYb": body.cy_beta_per_rad,
        "body_Clb": body.cl_beta_per_rad,
        "Xnp_ft": cg[0] - wing.mac_ft * (ref.Cma + body.cm_alpha_per_rad) / ref.CLa,
        "propeller_drag_area_feathered_ft2": drag_area_ft2(True),
        "propeller_drag_area_stopped_ft2": drag_area_ft2(False),
    }
    derivatives["cnb_over_clb"] = abs(derivatives["Cnb"] / derivatives["Clb"])
    return derivatives


@dataclass(frozen=True)
class LatticeSweep:
    """The whole aircraft's lattice solved over the config's ``alpha_sweep_deg``.

    Attributes
    ----------
    alpha_deg : numpy.ndarray
    solutions : tuple of StabilityDerivatives
        One per angle, about the CG.
    """

    alpha_deg: np.ndarray
    solutions: tuple[StabilityDerivatives, ...]


def _lattice_sweep(whole: Lattice, aero: dict, cg_ft) -> LatticeSweep:
    """The whole aircraft solved at every angle of the config's ``alpha_sweep_deg``."""
    alpha_deg = _arange(aero["alpha_sweep_deg"])
    return LatticeSweep(alpha_deg, tuple(whole.solve(float(a), ref=cg_ft) for a in alpha_deg))


@dataclass(frozen=True)
class Propellers:
    """The propellers' normal force (`msda.aircraft.propeller_normal_force`): both at full
    power, or the left one windmilling.

    Attributes
    ----------
    design : PropellerDesign
    full_power, windmilling : OperatingPoint
        One propeller at the study's flight condition, at full power and at zero power.
    hubs_ft : list of (float, float, float)
        Left and right hubs, geometry axes.
    cg_ft : (float, float, float)
    upwash_gradient : float
        The wing's upwash at the right hub, per unit angle of attack, at ``alpha_ref``.
    sref_ft2, bref_ft, cref_ft : float
        The wing's reference area, span and MAC.
    """

    design: PropellerDesign
    full_power: OperatingPoint
    windmilling: OperatingPoint
    hubs_ft: list
    cg_ft: tuple[float, float, float]
    upwash_gradient: float
    sref_ft2: float
    bref_ft: float
    cref_ft: float

    def increments(self, slopes: tuple[float, float], alpha_deg: float) -> PropellerIncrements:
        """The derivative increments of propellers with normal-force slopes ``slopes``
        (left, right) at ``alpha_deg``."""
        return increments(
            slopes,
            self.hubs_ft,
            self.cg_ft,
            self.upwash_gradient,
            self.design.diameter_ft,
            self.sref_ft2,
            self.bref_ft,
            self.cref_ft,
            alpha_deg,
        )

    def both_full_power(self, alpha_deg: float) -> PropellerIncrements:
        return self.increments((self.full_power.normal_force_slope,) * 2, alpha_deg)

    def left_windmilling(self, alpha_deg: float) -> PropellerIncrements:
        return self.increments(
            (self.windmilling.normal_force_slope, self.full_power.normal_force_slope), alpha_deg
        )


def _propellers(
    engines: dict,
    geometry: AircraftGeometry,
    whole: Lattice,
    condition: FlightCondition,
    cg_ft,
    alpha_ref_deg: float,
) -> Propellers:
    """Both propellers' operating points and the wing's upwash at the right hub."""
    design = PropellerDesign.from_engines(engines)
    rpm, rho = engines["propeller_rpm"], condition.density_slug_ft3
    full = operating_point(design, engines["power_shp"], rpm, rho, condition.tas_fps)
    windmilling = operating_point(design, 0.0, rpm, rho, condition.tas_fps)
    hubs_ft = [p.hub_ft for p in geometry.propulsors]  # left, right
    upwash = upwash_gradient(whole, hubs_ft[1], design.diameter_ft, alpha_ref_deg)
    wing = geometry.wing
    return Propellers(
        design, full, windmilling, hubs_ft, cg_ft, upwash, wing.area_ft2, wing.span_ft, wing.mac_ft
    )


def _propeller_derivatives(
    airframe: dict[str, float], propellers: Propellers, alpha_ref_deg: float
) -> dict[str, float]:
    """The propellers' increments at ``alpha_ref`` and their operating points, beside the
    airframe's derivatives (``prop_*``)."""
    both = propellers.both_full_power(alpha_ref_deg)
    one = propellers.left_windmilling(alpha_ref_deg)
    columns = {}
    for key in ("CYb", "Clb", "Cnb", "CLa", "Cma"):
        columns[f"prop_{key}"] = getattr(both, key)
        columns[f"prop_{key}_left_windmilling"] = getattr(one, key)
    full, windmilling = propellers.full_power, propellers.windmilling
    return columns | {
        "Cnb_with_propellers": airframe["Cnb"] + both.Cnb,
        "Cma_with_propellers": airframe["Cma"] + both.Cma,
        "propeller_upwash_gradient": propellers.upwash_gradient,
        "propeller_blade_angle_full_power_deg": full.blade_angle_deg,
        "propeller_thrust_full_power_lb": full.thrust_lb,
        "propeller_thrust_coefficient_full_power": full.thrust_coefficient,
        "propeller_normal_force_slope_full_power": full.normal_force_slope,
        "propeller_blade_angle_windmilling_deg": windmilling.blade_angle_deg,
        "propeller_thrust_windmilling_lb": windmilling.thrust_lb,
        "propeller_normal_force_slope_windmilling": windmilling.normal_force_slope,
    }


def _fin_model(
    geometry: AircraftGeometry,
    aero: dict,
    lattices: Lattices,
    runs: ReferenceRuns,
    sweep: LatticeSweep,
    condition: FlightCondition,
    loading: Loading,
    body: BodyIncrements,
    drag: Drag,
) -> sideslip.SideslipModel:
    """The fin with its rudder and the airframe without it, from which the large-sideslip
    tables are built (`msda.aircraft.sideslip`)."""
    rudder_at = {
        float(a): s.controls["rudder"]
        for a, s in zip(sweep.alpha_deg, sweep.solutions, strict=True)
    }
    rudder_at[float(runs.alpha_ref_deg)] = runs.at_ref.controls["rudder"]
    vtail = geometry.vtail
    sref_ft2 = geometry.wing.area_ft2
    curve = FinLiftCurve.of(
        vtail, FinStall(**aero["fin"]), condition.mach, aero["section_lift_slope_factor"]["vtail"]
    )
    return sideslip.SideslipModel(
        with_fin=lattices.whole,
        without_fin=lattices.without_fin,
        fin_surfaces=("vtail",),
        rudder=rudder_at,
        curve=curve,
        sidewash=fuselage_sidewash(vtail, geometry.fuselage),
        fin_profile_drag=drag.build_up.component("vtail").cd0,
        fin_area_ratio=vtail.area_ft2 / sref_ft2,
        bodies=sideslip.BodyTerms(
            cy_beta=body.cy_beta_per_rad,
            cl_beta=body.cl_beta_per_rad,
            cn_beta=body.cn_beta_per_rad,
            viscous=tuple(
                ViscousCrossflow.of(b, aero["crossflow_drag_coefficient"], sref_ft2, loading.cg_ft)
                for b in (geometry.fuselage, *geometry.nacelles)
            ),
        ),
        ref_ft=loading.cg_ft,
        span_ft=geometry.wing.span_ft,
        chord_ft=geometry.wing.mac_ft,
    )


@dataclass(frozen=True)
class SideslipTables:
    """The static tables at large sideslip (`msda.aircraft.sideslip`), long form.

    Attributes
    ----------
    alpha_beta : dict of numpy.ndarray
        The airframe without the fin over (alpha, beta).
    fin : dict of numpy.ndarray
        The fin with its rudder over (alpha, beta, rudder).
    """

    alpha_beta: dict[str, np.ndarray]
    fin: dict[str, np.ndarray]


def _sideslip_tables(
    side: sideslip.SideslipModel, sweep: LatticeSweep, alpha_ref_deg: float, aero: dict
) -> SideslipTables:
    """The airframe's and the fin's tables over the config's sideslip and rudder grids."""
    table_alpha = sideslip.table_alpha_deg(sweep.alpha_deg, alpha_ref_deg)
    beta = sideslip.symmetric_grid(aero["beta_deg"])
    return SideslipTables(
        sideslip.alpha_beta_table(side, table_alpha, beta),
        sideslip.fin_table(side, table_alpha, beta, sideslip.symmetric_grid(aero["rudder_deg"])),
    )


def _fin_derivatives(
    side: sideslip.SideslipModel, alpha_ref_deg: float, geometry: AircraftGeometry
) -> dict[str, float]:
    """The fin's scalars at ``alpha_ref``: its sidewash, stall sideslip, lift slope (DATCOM's
    and the lattice's, on the fin's own area) and blend."""
    fin_ref = side.fin_at(float(alpha_ref_deg))
    curve, sidewash = side.curve, side.sidewash
    return {
        "fin_sidewash": sidewash,
        "fin_stall_beta_deg": stall_beta_deg(curve, sidewash, alpha_ref_deg),
        "fin_lift_slope_datcom_per_rad": curve.slope_per_rad,
        "fin_lift_slope_lattice_per_rad": lattice_lift_slope(fin_ref, sidewash, alpha_ref_deg)
        * geometry.wing.area_ft2
        / geometry.vtail.area_ft2,
        "fin_induced_drag_factor": fin_ref.induced_drag_factor,
        "fin_blend_rate_per_rad": curve.blend_rate_per_rad,
    }


def _alpha_sweep_table(
    sweep: LatticeSweep, body: BodyIncrements, propellers: Propellers
) -> dict[str, np.ndarray]:
    """Lattice-plus-body coefficients and derivatives versus ``alpha_deg``, with the
    rudder's derivatives and both propellers' increments at full power."""
    alpha_deg, solutions = sweep.alpha_deg, sweep.solutions
    table = {
        "alpha_deg": alpha_deg,
        "CL": np.array([s.CLtot for s in solutions]),
        "CDi": np.array([s.CDff for s in solutions]),
        "Cm": np.array([s.Cmtot for s in solutions])
        + body.cm_alpha_per_rad * np.radians(alpha_deg),
        **{
            name: np.array([getattr(s, name) for s in solutions]) + extra
            for name, extra in (
                ("CYb", body.cy_beta_per_rad),
                ("Clb", body.cl_beta_per_rad),
                ("Cnb", body.cn_beta_per_rad),
                ("Clp", 0.0),
                ("Cnp", 0.0),
                ("Clr", 0.0),
                ("Cnr", 0.0),
                ("CYp", 0.0),
                ("CYr", 0.0),
                ("Cmq", 0.0),
                ("CLq", 0.0),
            )
        },
    }
    # the rudder's derivatives at every alpha: the fin's table carries them (stability axes)
    for key, name in (("CYdr", "CY"), ("Cldr", "Cl_stability"), ("Cndr", "Cn_stability")):
        table[key] = np.array([getattr(s.controls["rudder"], name) for s in solutions])
    at_alpha = [propellers.both_full_power(a) for a in alpha_deg]
    for key in ("CYb", "Clb", "Cnb"):
        table[f"prop_{key}"] = np.array([getattr(i, key) for i in at_alpha])
    return table


def analyse(
    aircraft: dict, aero: dict, lattice: dict, scenario: dict, design: dict[str, float]
) -> AeroModel:
    """Mass properties and aerodynamics of the geometry at ``design``.

    The steps, each returning its record: the mass (`Loading`), the flight condition, the
    lattices and their runs at ``alpha_ref`` (`ReferenceRuns`), the bodies' increments,
    alpha-dot, drag, stall and the polar, the sweep over alpha, the propellers, the fin
    model (`msda.aircraft.sideslip.SideslipModel`) and the sideslip tables.

    Parameters
    ----------
    aircraft, aero, lattice, scenario : dict
        The config's sections of those names.
    design : dict
        Design-variable values in config units.
    """
    geometry = build(aircraft, design)
    loading = _loading(geometry, aircraft)
    cg_ft = loading.cg_ft
    condition = flight_condition(scenario)
    lattices = _lattices(
        geometry, lattice, aero["section_lift_slope_factor"], cg_ft, condition.mach
    )
    runs = _reference_runs(
        lattices,
        loading.mass.weight_lb,
        cg_ft,
        scenario["bank_deg"],
        condition.qbar_psf,
        geometry.wing.area_ft2,
    )
    body = _body_increments(geometry)
    adot = _alpha_dot(runs, geometry, cg_ft, geometry.wing.mac_ft)
    drag = _drag(geometry, aircraft["drag"], condition, runs.at_ref.e)
    stall = _stall(lattices.whole, runs, geometry.wing, cg_ft, aero, drag)
    derivatives = _airframe_derivatives(
        geometry, loading, condition, runs, body, adot, drag, stall, aircraft, aero
    )
    sweep = _lattice_sweep(lattices.whole, aero, cg_ft)
    propellers = _propellers(
        aircraft["engines"], geometry, lattices.whole, condition, cg_ft, runs.alpha_ref_deg
    )
    derivatives |= _propeller_derivatives(derivatives, propellers, runs.alpha_ref_deg)
    side = _fin_model(geometry, aero, lattices, runs, sweep, condition, loading, body, drag)
    tables = _sideslip_tables(side, sweep, runs.alpha_ref_deg, aero)
    derivatives |= _fin_derivatives(side, runs.alpha_ref_deg, geometry)
    return AeroModel(
        geometry,
        loading.mass,
        drag.build_up,
        derivatives,
        _alpha_sweep_table(sweep, body, propellers),
        stall.polar,
        tables.alpha_beta,
        tables.fin,
        lattices.configuration,
    )
