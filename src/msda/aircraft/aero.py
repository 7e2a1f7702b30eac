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


def analyse(
    aircraft: dict, aero: dict, lattice: dict, scenario: dict, design: dict[str, float]
) -> AeroModel:
    """Mass properties and aerodynamics of the geometry at ``design``.

    Parameters
    ----------
    aircraft, aero, lattice, scenario : dict
        The config's sections of those names.
    design : dict
        Design-variable values in config units.
    """
    geometry = build(aircraft, design)
    mass = mass_properties(geometry, aircraft)
    # the aircraft is symmetric: the CG's y is zero up to rounding, and is taken as zero
    cg = (float(mass.cg_ft[0]), 0.0, float(mass.cg_ft[2]))
    altitude = scenario["altitude_ft"]
    tas = tas_from_cas_fps(scenario["airspeed_kcas"], altitude)
    atm = isa(altitude)
    mach = tas / atm.speed_of_sound_fps
    qbar = 0.5 * atm.density_slug_ft3 * tas**2
    wing = geometry.wing
    sref, cref, bref = wing.area_ft2, wing.mac_ft, wing.span_ft
    claf = aero["section_lift_slope_factor"]

    config = lattice_configuration(geometry, lattice, claf, cg, mach)
    whole = Lattice.from_configuration(config)
    tail_alone = Lattice.from_configuration(
        lattice_configuration(geometry, lattice, claf, cg, mach, surfaces=_TAIL)
    )
    without_fin = Lattice.from_configuration(
        lattice_configuration(geometry, lattice, claf, cg, mach, surfaces=_WITHOUT_FIN)
    )

    # the lift of the scenario's steady turn fixes the reference angle of attack
    cl_required = mass.weight_lb / math.cos(math.radians(scenario["bank_deg"])) / (qbar * sref)
    at0 = whole.solve(0.0, ref=cg)
    ref = at0
    for _ in range(3):  # Newton on the lattice's (very nearly linear) lift curve
        ref = whole.solve(ref.alpha_deg + math.degrees((cl_required - ref.CLtot) / ref.CLa), ref=cg)
    alpha_ref = ref.alpha_deg
    tail_ref = tail_alone.solve(alpha_ref, ref=cg)

    body_cma = bodies.body_cm_alpha(geometry.fuselage, wing) + sum(
        bodies.body_cm_alpha(n, wing) for n in geometry.nacelles
    )
    body_cnb = bodies.body_cn_beta(geometry.fuselage, wing) + sum(
        bodies.body_cn_beta(n, wing) for n in geometry.nacelles
    )
    body_cyb = bodies.body_cy_beta(geometry.fuselage, wing)
    body_clb = bodies.wing_position_cl_beta(wing, geometry.fuselage)

    # alpha-dot from the lattice's own downwash: the tail's lift slope with and without the wing
    tail_in_aircraft = sum(s.CLa for name, s in ref.surfaces.items() if name.startswith("htail"))
    tail_isolated = sum(s.CLa for name, s in tail_ref.surfaces.items() if name.startswith("htail"))
    deps_dalpha = 1.0 - tail_in_aircraft / tail_isolated
    tail_arm = geometry.htail.mac_quarter_chord_ft[0] - cg[0]
    cl_adot = 2.0 * tail_isolated * (tail_arm / cref) * deps_dalpha
    cm_adot = -2.0 * tail_isolated * (tail_arm / cref) ** 2 * deps_dalpha

    # AVL's control roll and yaw moments are about body axes; the table is in stability axes
    ail, elev, rud = ref.controls["aileron"], ref.controls["elevator"], ref.controls["rudder"]

    build_up = parasite_drag(geometry, aircraft["drag"], altitude, tas)
    cruise = aircraft["drag"]["comparison_condition"]
    cd0_cruise = parasite_drag(
        geometry, aircraft["drag"], cruise["altitude_ft"], cruise["tas_kt"] * KT_TO_FPS
    ).cd0
    e_osw = oswald_efficiency(ref.e, build_up.cd0, wing.aspect_ratio)
    k_induced = 1.0 / (math.pi * wing.aspect_ratio * e_osw)

    high = whole.solve(alpha_ref + 4.0, ref=cg)
    alpha_crit = _critical_section(
        ref, high, wing.semispan_ft, **{f"clmax_{k}": v for k, v in aero["section_clmax"].items()}
    )
    cl0 = at0.CLtot
    clmax = cl0 + ref.CLa * math.radians(alpha_crit)
    cd_max = flat_plate_normal_force(wing.aspect_ratio)
    polar_alpha = _arange(aero["polar_alpha_deg"])
    cl_polar, cd_polar, alpha0 = stall_curves(
        polar_alpha,
        cl0,
        ref.CLa,
        clmax,
        build_up.cd0,
        k_induced,
        cd_max,
        aero["stall_blend_rate_per_rad"],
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
        "sref_ft2": sref,
        "cref_ft": cref,
        "bref_ft": bref,
        "mach": mach,
        "qbar_psf": qbar,
        "alpha_ref_deg": alpha_ref,
        "CL_ref": ref.CLtot,
        "CLa": ref.CLa,
        "CL0": cl0,
        "Cma": ref.Cma + body_cma,
        "Cm0": at0.Cmtot,
        "CLq": ref.CLq,
        "Cmq": ref.Cmq,
        "CLadot": cl_adot,
        "Cmadot": cm_adot,
        "CLde": elev.CL,
        "Cmde": elev.Cm,
        "CYb": ref.CYb + body_cyb,
        "Clb": ref.Clb + body_clb,
        "Cnb": ref.Cnb + body_cnb,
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
        "CD0": build_up.cd0,
        "CD0_cruise": cd0_cruise,
        "e_inviscid": ref.e,
        "e_oswald": e_osw,
        "CLmax": clmax,
        "alpha_stall_deg": alpha_crit,
        "stall_blend_alpha0_deg": alpha0,
        "stall_blend_rate_per_rad": aero["stall_blend_rate_per_rad"],
        "CDmax_flat_plate": cd_max,
        "deps_dalpha": deps_dalpha,
        "deps_dalpha_datcom": bodies.downwash_gradient(wing, geometry.htail),
        "body_Cma": body_cma,
        "body_Cnb": body_cnb,
        "body_CYb": body_cyb,
        "body_Clb": body_clb,
        "Xnp_ft": cg[0] - cref * (ref.Cma + body_cma) / ref.CLa,
        "propeller_drag_area_feathered_ft2": propeller_drag_area_ft2(
            geometry.propulsors[0].propeller_diameter_ft,
            aircraft["engines"]["propeller_blades"],
            True,
        ),
        "propeller_drag_area_stopped_ft2": propeller_drag_area_ft2(
            geometry.propulsors[0].propeller_diameter_ft,
            aircraft["engines"]["propeller_blades"],
            False,
        ),
    }
    derivatives["cnb_over_clb"] = abs(derivatives["Cnb"] / derivatives["Clb"])

    sweep_alpha = _arange(aero["alpha_sweep_deg"])
    sweep = [whole.solve(float(a), ref=cg) for a in sweep_alpha]

    # the propellers' normal force at full power, and with the left one windmilling
    design = PropellerDesign.from_engines(aircraft["engines"])
    rpm, rho = aircraft["engines"]["propeller_rpm"], atm.density_slug_ft3
    full = operating_point(design, aircraft["engines"]["power_shp"], rpm, rho, tas)
    windmilling = operating_point(design, 0.0, rpm, rho, tas)
    hubs = [p.hub_ft for p in geometry.propulsors]  # left, right
    upwash = upwash_gradient(whole, hubs[1], design.diameter_ft, alpha_ref)

    def propellers(slopes, alpha_deg):
        return increments(slopes, hubs, cg, upwash, design.diameter_ft, sref, bref, cref, alpha_deg)

    both = propellers((full.normal_force_slope,) * 2, alpha_ref)
    one = propellers((windmilling.normal_force_slope, full.normal_force_slope), alpha_ref)
    for key in ("CYb", "Clb", "Cnb", "CLa", "Cma"):
        derivatives[f"prop_{key}"] = getattr(both, key)
        derivatives[f"prop_{key}_left_windmilling"] = getattr(one, key)
    derivatives |= {
        "Cnb_with_propellers": derivatives["Cnb"] + both.Cnb,
        "Cma_with_propellers": derivatives["Cma"] + both.Cma,
        "propeller_upwash_gradient": upwash,
        "propeller_blade_angle_full_power_deg": full.blade_angle_deg,
        "propeller_thrust_full_power_lb": full.thrust_lb,
        "propeller_thrust_coefficient_full_power": full.thrust_coefficient,
        "propeller_normal_force_slope_full_power": full.normal_force_slope,
        "propeller_blade_angle_windmilling_deg": windmilling.blade_angle_deg,
        "propeller_thrust_windmilling_lb": windmilling.thrust_lb,
        "propeller_normal_force_slope_windmilling": windmilling.normal_force_slope,
    }

    # the static tables at large sideslip
    table_alpha = sideslip.table_alpha_deg(sweep_alpha, alpha_ref)
    rudder_at = {float(a): s.controls["rudder"] for a, s in zip(sweep_alpha, sweep, strict=True)}
    rudder_at[float(alpha_ref)] = rud
    curve = FinLiftCurve.of(geometry.vtail, FinStall(**aero["fin"]), mach, claf["vtail"])
    sidewash = fuselage_sidewash(geometry.vtail, geometry.fuselage)
    side = sideslip.SideslipModel(
        with_fin=whole,
        without_fin=without_fin,
        fin_surfaces=("vtail",),
        rudder=rudder_at,
        curve=curve,
        sidewash=sidewash,
        fin_profile_drag=build_up.component("vtail").cd0,
        fin_area_ratio=geometry.vtail.area_ft2 / sref,
        bodies=sideslip.BodyTerms(
            cy_beta=body_cyb,
            cl_beta=body_clb,
            cn_beta=body_cnb,
            viscous=tuple(
                ViscousCrossflow.of(b, aero["crossflow_drag_coefficient"], sref, cg)
                for b in (geometry.fuselage, *geometry.nacelles)
            ),
        ),
        ref_ft=cg,
        span_ft=bref,
        chord_ft=cref,
    )
    alpha_beta = sideslip.alpha_beta_table(
        side, table_alpha, sideslip.symmetric_grid(aero["beta_deg"])
    )
    fin = sideslip.fin_table(
        side,
        table_alpha,
        sideslip.symmetric_grid(aero["beta_deg"]),
        sideslip.symmetric_grid(aero["rudder_deg"]),
    )
    fin_ref = side.fin_at(float(alpha_ref))
    derivatives |= {
        "fin_sidewash": sidewash,
        "fin_stall_beta_deg": stall_beta_deg(curve, sidewash, alpha_ref),
        "fin_lift_slope_datcom_per_rad": curve.slope_per_rad,
        "fin_lift_slope_lattice_per_rad": lattice_lift_slope(fin_ref, sidewash, alpha_ref)
        * sref
        / geometry.vtail.area_ft2,
        "fin_induced_drag_factor": fin_ref.induced_drag_factor,
        "fin_blend_rate_per_rad": curve.blend_rate_per_rad,
    }
    alpha_sweep = {
        "alpha_deg": sweep_alpha,
        "CL": np.array([s.CLtot for s in sweep]),
        "CDi": np.array([s.CDff for s in sweep]),
        "Cm": np.array([s.Cmtot for s in sweep]) + body_cma * np.radians(sweep_alpha),
        **{
            name: np.array([getattr(s, name) for s in sweep]) + extra
            for name, extra in (
                ("CYb", body_cyb),
                ("Clb", body_clb),
                ("Cnb", body_cnb),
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
        alpha_sweep[key] = np.array([getattr(s.controls["rudder"], name) for s in sweep])
    sweep_propellers = [propellers((full.normal_force_slope,) * 2, a) for a in sweep_alpha]
    for key in ("CYb", "Clb", "Cnb"):
        alpha_sweep[f"prop_{key}"] = np.array([getattr(i, key) for i in sweep_propellers])
    polar = {"alpha_deg": polar_alpha, "CL": cl_polar, "CD": cd_polar}
    return AeroModel(
        geometry, mass, build_up, derivatives, alpha_sweep, polar, alpha_beta, fin, config
    )
