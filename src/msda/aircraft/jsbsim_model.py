"""JSBSim aircraft folder of one geometry, from its mass properties and aerodynamics.

`write_aircraft` writes ``<root>/aircraft/<name>/`` with ``<name>.xml``, ``Engines/`` (engine
and propeller) and ``Systems/`` (the actuator layer), JSBSim's default layout, so that::

    fdm = jsbsim.FGFDMExec(str(root)); fdm.set_dt(dt)   # dt before loading (FCS caches it)
    fdm.load_model(name)

loads it from that folder alone. The model:

Axes and units
    JSBSim's structural frame is x aft, y right, z up (inches), the same axes as msda's
    geometry (ft, origin at the fuselage nose), so locations are the geometry's times 12.
Metrics
    The wing's reference area, span and MAC; the aerodynamic reference point (AERORP) is the
    mass model's CG, about which every derivative is taken
    (docs/method.md#aerodynamic-reference-and-axes), so JSBSim transfers no moment (its lever
    arm is zero).
Mass
    The whole aircraft at the study's loading (empty + crew, payload, fuel) is the
    ``emptywt`` at the CG with the mass model's Ixx, Iyy, Izz and Ixz about that CG: there
    are no point masses and no tanks (fuel burn over a 60 s run is negligible and is
    dropped). ``negated_crossproduct_inertia="false"`` with ``ixz = +integral(x z dm)`` in
    body axes (as msda's tables give it; the product is the same in structural axes), so
    JSBSim's inertia matrix holds ``-Ixz`` off the diagonal, which is what the property
    ``inertia/ixz-slugs_ft2`` reports.
Ground reactions
    Three retractable BOGEY contacts (nose gear and the two mains under the nacelles) so the
    model loads; the FCS holds the gear retracted (the study flies gear up at 5,000 ft).
Aerodynamics
    Forces and moments in JSBSim's STABILITY frame (``<axis name="X|Y|Z|ROLL|PITCH|YAW"
    frame="STABILITY">``: x along the projection of the airspeed on the plane of symmetry,
    z down; X is drag positive aft and Z lift positive up, as FGAerodynamics flips them),
    which is the frame of the lattice's derivatives; the stability-axis rates are formed
    from the body rates, ``p_s = p cos(a) + r sin(a)``, ``r_s = r cos(a) - p sin(a)``, and
    made nondimensional with ``b/2V`` (``q`` with ``c/2V``), as the lattice defines them.

    - Drag: the polar's ``CD(alpha)`` (stall included) ``+ airframe(a, b) + fin(a, b, dr)``.
    - Side force: ``airframe(a, b) + fin(a, b, dr) + CY_p(a) p^ + CY_r(a) r^ + CY_da da``.
    - Lift: the polar's ``CL(alpha)`` (stall included) ``+ airframe(a, b) + fin(a, b, dr)
      + CL_q q^ + CL_adot adot^ + CL_de de``.
    - Roll, yaw: as the side force with the ``Cl_*``, ``Cn_*`` derivatives.
    - Pitch: ``Cm0 + Cm_alpha a`` (the lattice's linear moment, not extrapolated past stall:
      held at its values beyond the polar's stall-blend angle on either side)
      ``+ airframe(a, b) + fin(a, b, dr) + Cm_q q^ + Cm_adot adot^ + Cm_de de``.

    ``airframe(a, b)`` and ``fin(a, b, dr)`` are the large-sideslip tables of
    `msda.aircraft.sideslip` (its STABILITY-frame columns; zero at zero sideslip and rudder,
    so the polar and the pitch line stand in the plane of symmetry): JSBSim interpolates them
    linearly over alpha, beta (deg) and the rudder (rad). Each force in them was resolved in
    body axes where its physics puts it, which is why a STABILITY-frame side force can carry
    the fin's and the bodies' drag. The lateral rate derivatives are tables versus alpha (the
    lattice's sweep, with the derivatives at the reference alpha inserted so the table passes
    exactly through them); the scalar derivatives are properties ``aero/deriv/*`` that can be
    changed at run time. No beta-dot derivatives (the lattice gives none).
Propeller normal force
    Per engine, two ``<external_reactions>`` forces at the hub along body y and z,
    ``-q S_p slope sin(beta)`` and ``-q S_p slope sin(alpha + eps_u)``, the slope an
    aerodynamics function of that engine's ``thrust-lbs`` and ``blade-angle`` every frame
    (`msda.aircraft.propeller_normal_force`); JSBSim takes their moments about the CG from
    the hub's location. They are not in ``forces/*-aero-*``.
Propulsion
    Two ``<electric_engine>`` of 850 shp times throttle (see `PropulsionParams` for why not
    ``<turboprop_engine>``) at the propeller hubs, thrust along body x, each driving a
    constant-speed propeller (98 in, 3 blades, governed at 2000 rpm) with the blade-element
    tables of `msda.aircraft.propeller`. Both turn clockwise seen from behind (the King Air
    200's co-rotating props, JSBSim ``sense`` +1), with the propeller's torque reaction,
    gyroscopic moment (``version="1.1"``, the sign-corrected form) and p-factor.
Actuator layer (``Systems/actuators.xml``), the contract the simulator and autopilot use
    (every name is `msda.aircraft.properties`')
    Surfaces (AVL signs: elevator and right aileron trailing edge down positive, rudder
    trailing edge to starboard positive, giving positive Cn): ``fcs/<s>-trim-rad`` (set by
    the trim) + ``fcs/<s>-ap-rad`` (autopilot, 0 by default) -> deflection limits and a rate
    limit -> ``fcs/<s>-pos-rad`` for s in elevator, aileron, rudder. The rate limit acts on the
    autopilot part (the trims are set before a run and held), so a restart from trim begins
    exactly at the trimmed deflections. ``fcs/aileron-failed``/``fcs/rudder-failed`` = 1 hold
    that surface at 0 rad whatever its commands.
    Throttles: ``fcs/throttle-cmd-norm[0]`` (left, engine 0, y < 0) and ``[1]`` (right);
    ``fcs/throttle-diff-norm`` > 0 takes that much off the LEFT throttle, < 0 off the RIGHT
    (each side clipped to [0, 1]: one-sided authority at full throttle); then a first-order
    lag (`PropulsionParams.throttle_lag_s`) written as ``base + lag(demand - base)`` with
    ``fcs/throttle-lag-base-norm[i]`` the throttle the trim set, so a restart from trim is
    steady from its first frame; ``fcs/left-engine-failed`` (or ``fcs/right-engine-failed``)
    = 1 and sim time >= ``fcs/engine-failure-time-s`` put that throttle position to 0 at once
    (the engine then windmills), from the first frame whose start time (the FCS runs before
    time advances) is at or past the failure time. Results in ``fcs/throttle-pos-norm[0..1]``,
    which the engines read. If ``fcs/throttle-lag-base-norm[i]`` is left at 0 the lag starts from 0.
    ``fcs/propeller-brake`` = 1 (used only by `msda.flight.restart`, with the EOM
    frozen) sets both throttle positions to -1: the negative power stops the propellers at
    exactly 0 rpm, so every restart spins them up from the same state (JSBSim's propeller rpm
    cannot be written and survives resets), which makes restarts bitwise repeatable.
    All these inputs are XML properties, so ``reset_to_initial_conditions`` puts them back to
    their defaults (0): set trims, failures and the failure time after every reset.
"""

from __future__ import annotations

import functools
import math
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from msda.aircraft import propeller_normal_force as pnf
from msda.aircraft import properties as prop
from msda.aircraft.atmosphere import isa, tas_from_cas_fps
from msda.aircraft.geometry import AircraftGeometry
from msda.aircraft.interface import ControlLimits, Governor
from msda.aircraft.propeller import (
    PropellerDesign,
    PropellerTables,
    p_factor_in_per_rad,
    propeller_tables,
)
from msda.aircraft.sideslip import STABILITY_COLUMNS
from msda.units import FT_TO_IN, G_FT_S2, HP_TO_FTLB_S, HP_TO_WATTS

#: The engine and propeller files' names (``Engines/<name>.xml``).
ENGINE_NAME = "PT6A-41-electric"
PROPELLER_NAME = "HC-B3TN-3-bem"
#: The actuator layer's system file (``Systems/actuators.xml``).
ACTUATORS_NAME = "actuators"

#: The lateral derivatives tabulated versus alpha, from the lattice's sweep (JSBSim flies the
#: rate ones; the static ones are the large-sideslip tables' slopes at zero, for comparison).
LATERAL = ("CYb", "Clb", "Cnb", "CYp", "Clp", "Cnp", "CYr", "Clr", "Cnr")
#: The scalar derivatives written as ``aero/deriv/*`` properties.
SCALARS = (
    "Cm0",
    "Cma",
    "CLq",
    "Cmq",
    "CLadot",
    "Cmadot",
    "CLde",
    "Cmde",
    "CYda",
    "Clda",
    "Cnda",
)


@dataclass(frozen=True)
class AeroTables:
    """What the aero stage gives the flight model: the rows of `msda.aircraft.aero.AeroModel`
    (or of the rule's Parquet tables).

    Attributes
    ----------
    derivatives : mapping
        ``AeroModel.derivatives`` (or the row of ``derivatives.parquet``).
    alpha_sweep, polar, alpha_beta, fin : mapping or DataFrame
        The lattice's sweep, the polar, and the static tables at large sideslip.
    """

    derivatives: Mapping[str, float]
    alpha_sweep: object
    polar: object
    alpha_beta: object
    fin: object

    @classmethod
    def of(cls, model) -> AeroTables:
        """The tables of an `msda.aircraft.aero.AeroModel`."""
        return cls(model.derivatives, model.alpha_sweep, model.polar, model.alpha_beta, model.fin)


@dataclass(frozen=True)
class PropulsionParams:
    """Engines and propellers.

    Engine: ``<electric_engine>``, power = throttle x 850 shp, constant, no spool dynamics.
    The PT6A-41 is flat-rated to 850 shp well above 5,000 ft, so constant power is physical
    for this study; JSBSim's ``<turboprop_engine>`` would add altitude/speed lapse but has
    HP = 0 during trim (no prop torque trimmed), resets N1 to idle on the first step after
    any dt = 0 call and ignores ``set-running = 0`` (measured with JSBSim 1.3.3:
    docs/method.md#jsbsim-model), which break a steady restart from trim. Engine dynamics are
    replaced by a first-order throttle lag in the actuator layer, ``throttle_lag_s``: an
    assumed gas-generator time constant of a small free-turbine turboshaft near full power
    (about 0.5-1.5 s; FAR 33.73 asks for idle to 95 % in 5 s), so the commanded power
    responds in about a second.

    Modelled: thrust versus speed and altitude through the propeller tables (density, J,
    governed blade angle); constant-speed governor (JSBSim's integral law, rpm from
    ``governor_min_rpm`` to ``governed_rpm`` by ``fcs/advance-cmd-norm``, 1 = 2000 rpm);
    torque reaction; gyroscopic moments; p-factor (`msda.aircraft.propeller.p_factor_in_per_rad`
    at ``p_factor_condition``); the throttle lag; windmilling of a dead engine (the
    propeller at zero power under the governor, its drag is the negative thrust).
    The propellers' normal force is the aerodynamic model's (external forces per engine).
    Dropped: fuel burn (negligible in 60 s), engine lapse with altitude and ram (flat rated),
    slipstream effects on the wing and tail, compressibility of the blades,
    feathered-propeller drag (JSBSim gives none; the study windmills).

    Built from the config by `propulsion_from_config` (the config's ``aircraft.engines`` and
    ``aircraft.jsbsim.propulsion``, whose comments say why each value).

    Attributes
    ----------
    power_shp : float
        Each engine's power at full throttle.
    governed_rpm, governor_min_rpm : float
        The governor's rpm range.
    low_pitch_stop_deg, feather_pitch_deg : float
        The governor's blade-angle range at 0.75 R (flight low-pitch stop and feather).
    propeller_ixx_slugft2 : float
        Rotating inertia on the propeller shaft.
    throttle_lag_s : float
        The gas generator's time constant.
    p_factor : bool
        Whether p-factor is modelled.
    p_factor_condition : (float, float)
        Altitude (ft) and calibrated airspeed (kt) of the full-power operating point the
        p-factor is evaluated at: the scenario's.
    sense : (float, float)
        Left and right propeller: +1 clockwise seen from behind.
    propeller : PropellerDesign
    """

    power_shp: float
    governed_rpm: float
    governor_min_rpm: float
    low_pitch_stop_deg: float
    feather_pitch_deg: float
    propeller_ixx_slugft2: float
    throttle_lag_s: float
    p_factor: bool
    p_factor_condition: tuple[float, float]
    sense: tuple[float, float]
    propeller: PropellerDesign

    @property
    def governor(self) -> Governor:
        """The governor the trim and every restart use."""
        return Governor(
            min_rpm=self.governor_min_rpm,
            rpm=self.governed_rpm,
            low_pitch_stop_deg=self.low_pitch_stop_deg,
            feather_pitch_deg=self.feather_pitch_deg,
        )


def propulsion_from_config(aircraft: Mapping, scenario: Mapping) -> PropulsionParams:
    """The engines and propellers of the config's ``aircraft`` section (its ``engines`` and
    ``jsbsim.propulsion``), the p-factor at the ``scenario``'s altitude and airspeed."""
    engines = aircraft["engines"]
    propulsion = dict(aircraft["jsbsim"]["propulsion"])
    propulsion["sense"] = tuple(float(v) for v in propulsion["sense"])
    design = PropellerDesign.from_engines(engines)
    return PropulsionParams(
        power_shp=engines["power_shp"],
        governed_rpm=engines["propeller_rpm"],
        p_factor_condition=(scenario["altitude_ft"], scenario["airspeed_kcas"]),
        propeller=design,
        **propulsion,
    )


@dataclass(frozen=True)
class Positions:
    """The geometry points the JSBSim model needs (ft, msda geometry axes).

    Attributes
    ----------
    propeller_hubs_ft : ((x, y, z), (x, y, z))
        Left (y < 0, engine 0) and right propeller hubs.
    nose_gear_x_ft, main_gear_x_ft : float
        Gear stations; the mains sit under the nacelles (at the hubs' y).
    ground_z_ft : float
        z of the gear contact points (gear down, static): the propeller tips' z minus a
        ground clearance.
    eyepoint_ft : (x, y, z)
    htail_area_ft2, htail_arm_ft, vtail_area_ft2, vtail_arm_ft : float
        For JSBSim's metrics only (informational; the aerodynamics do not use them).
    """

    propeller_hubs_ft: tuple[tuple[float, float, float], tuple[float, float, float]]
    nose_gear_x_ft: float
    main_gear_x_ft: float
    ground_z_ft: float
    eyepoint_ft: tuple[float, float, float]
    htail_area_ft2: float = 0.0
    htail_arm_ft: float = 0.0
    vtail_area_ft2: float = 0.0
    vtail_arm_ft: float = 0.0


def positions(
    geometry: AircraftGeometry,
    mass_groups: Mapping[str, Sequence[float]],
    crew_x_ft: float,
    propeller_ground_clearance_ft: float = 1.0,
    eye_height_ft: float = 1.0,
) -> Positions:
    """`Positions` from the geometry and the mass model's groups.

    Parameters
    ----------
    geometry : AircraftGeometry
    mass_groups : mapping
        ``name -> (weight lb, x, y, z ft)`` as ``MassProperties.groups`` (or the rule's
        ``mass.parquet``); the nose and main gear groups give the gear stations.
    crew_x_ft : float
        The pilots' station (config ``aircraft.mass.loading.crew_x_ft``), for the eyepoint.
    """
    left, right = sorted(geometry.propulsors, key=lambda p: p.hub_ft[1])
    tip_z = min(p.hub_ft[2] - 0.5 * p.propeller_diameter_ft for p in geometry.propulsors)
    main_x = float(mass_groups["main_gear"][1])
    wing_qc = float(geometry.wing.mac_quarter_chord_ft[0])
    return Positions(
        propeller_hubs_ft=(tuple(map(float, left.hub_ft)), tuple(map(float, right.hub_ft))),
        nose_gear_x_ft=float(mass_groups["nose_gear"][1]),
        main_gear_x_ft=main_x,
        ground_z_ft=tip_z - propeller_ground_clearance_ft,
        eyepoint_ft=(crew_x_ft, -1.25, eye_height_ft),
        htail_area_ft2=geometry.htail.area_ft2,
        htail_arm_ft=float(geometry.htail.mac_quarter_chord_ft[0]) - wing_qc,
        vtail_area_ft2=geometry.vtail.area_ft2,
        vtail_arm_ft=float(geometry.vtail.mac_quarter_chord_ft[0]) - wing_qc,
    )


@functools.lru_cache(maxsize=8)
def _tables(design: PropellerDesign) -> PropellerTables:
    return propeller_tables(design)


def tables_for(params: PropulsionParams) -> PropellerTables:
    """The propeller tables the model is written with (cached per design)."""
    return _tables(params.propeller)


def p_factor_value(params: PropulsionParams) -> float:
    """The ``<p_factor>`` (in/rad) at the full-power governed operating point of
    ``params.p_factor_condition``, or 0 when p-factor is off."""
    if not params.p_factor:
        return 0.0
    j, cp = full_power_point(params)
    beta = tables_for(params).blade_angle_for_power(j, cp)
    return p_factor_in_per_rad(params.propeller, j, beta)


def full_power_point(params: PropulsionParams) -> tuple[float, float]:
    """Advance ratio and power coefficient ``C_P = P/(rho n^3 D^5)`` of one propeller
    absorbing full power at the governed rpm, at ``params.p_factor_condition``."""
    altitude, kcas = params.p_factor_condition
    tas = tas_from_cas_fps(kcas, altitude)
    rho = isa(altitude).density_slug_ft3
    n = params.governed_rpm / 60.0
    d = params.propeller.diameter_ft
    return tas / (n * d), params.power_shp * HP_TO_FTLB_S / (rho * n**3 * d**5)


# --------------------------------------------------------------------------------------
# XML helpers


def _el(parent, tag, text=None, **attrib):
    e = ET.SubElement(parent, tag, {k: str(v) for k, v in attrib.items()})
    if text is not None:
        e.text = f" {text} " if not isinstance(text, str) else text
    return e


def _num(v: float) -> str:
    return f"{float(v):.10g}"


def _location(parent, name, xyz_ft, tag="location"):
    loc = _el(parent, tag, unit="IN", **({"name": name} if name else {}))
    for axis, v in zip("xyz", xyz_ft, strict=True):
        _el(loc, axis, _num(v * FT_TO_IN))
    return loc


def _table_1d(parent, var, xs, ys):
    t = _el(parent, "table")
    _el(t, "independentVar", var, lookup="row")
    rows = "\n".join(
        f"            {_num(x):>14} {_num(y):>16}" for x, y in zip(xs, ys, strict=True)
    )
    _el(t, "tableData", "\n" + rows + "\n          ")
    return t


def _table_2d(parent, name, rows, cols, data):
    """An 'internal' table: FGPropeller looks it up with (J, blade angle) itself."""
    t = _el(parent, "table", name=name, type="internal")
    head = "            " + " " * 8 + "".join(f"{_num(c):>10}" for c in cols)
    body = "\n".join(
        f"            {_num(r):>8}" + "".join(f"{v:10.5f}" for v in row)
        for r, row in zip(rows, data, strict=True)
    )
    _el(t, "tableData", "\n" + head + "\n" + body + "\n        ")
    return t


def _lookup_table(parent, variables: Sequence[str], axes: Sequence[np.ndarray], data):
    """A 2-D (row, column) or 3-D (row, column, table) lookup ``<table>`` over properties."""
    t = _el(parent, "table")
    for var, lookup in zip(variables, ("row", "column", "table"), strict=False):
        _el(t, "independentVar", var, lookup=lookup)

    def block(parent_el, rows, cols, values, **attrib):
        head = "            " + " " * 11 + "".join(f" {_num(c):>17}" for c in cols)
        body = "\n".join(
            f"            {_num(r):>11}" + "".join(f" {_num(v):>17}" for v in row)
            for r, row in zip(rows, values, strict=True)
        )
        _el(parent_el, "tableData", "\n" + head + "\n" + body + "\n          ", **attrib)

    if len(variables) == 2:
        block(t, axes[0], axes[1], data)
    else:
        for k, point in enumerate(axes[2]):
            block(t, axes[0], axes[1], data[:, :, k], breakPoint=_num(point))
    return t


def _product(parent, *props, value=None):
    p = _el(parent, "product")
    for name in props:
        _el(p, "property", name)
    if value is not None:
        _el(p, "value", _num(value))
    return p


def _column(table, key) -> np.ndarray:
    return np.asarray(table[key], dtype=float)


def lateral_tables(
    derivatives: Mapping[str, float], alpha_sweep
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Alpha (deg) and values of each lateral derivative: the lattice's sweep with the
    reference-alpha derivatives of ``derivatives`` inserted (or replacing a coincident row)."""
    alpha = _column(alpha_sweep, "alpha_deg")
    ref = float(derivatives["alpha_ref_deg"])
    out = {}
    for key in LATERAL:
        values = _column(alpha_sweep, key)
        keep = np.abs(alpha - ref) > 1e-6
        a = np.append(alpha[keep], ref)
        v = np.append(values[keep], float(derivatives[key]))
        order = np.argsort(a)
        out[key] = (a[order], v[order])
    return out


def pitch_static_table(derivatives: Mapping[str, float]) -> tuple[np.ndarray, np.ndarray]:
    """``Cm0 + Cm_alpha alpha`` between minus and plus the stall-blend angle, held beyond."""
    a_lim = float(derivatives["stall_blend_alpha0_deg"])
    alpha = np.array([-a_lim, a_lim])
    return alpha, derivatives["Cm0"] + derivatives["Cma"] * np.radians(alpha)


# --------------------------------------------------------------------------------------
# the aircraft file


def grid_table(table, column: str, keys: Sequence[str]) -> tuple[list[np.ndarray], np.ndarray]:
    """A long-form table's ``column`` on its grid: the sorted unique values of each of
    ``keys`` (e.g. ``alpha_deg, beta_deg``) and the values shaped over them."""
    axes = [np.unique(_column(table, k)) for k in keys]
    index = tuple(np.searchsorted(ax, _column(table, k)) for ax, k in zip(axes, keys, strict=True))
    data = np.full([len(ax) for ax in axes], np.nan)
    data[index] = _column(table, column)
    if np.isnan(data).any():
        raise ValueError(f"table column {column!r} does not fill its {keys} grid")
    return axes, data


def _rate_function(aero, name: str, body_terms, length: str) -> None:
    """``name = (sum of rate * trig(alpha)) * length / (2 max(V, 1))``: a nondimensional
    stability-axis rate from ``body_terms``, each ``(rate property, "cos" | "sin" | None,
    sign)``."""
    f = _el(aero, "function", name=name)
    q = _el(f, "quotient")
    top = _el(q, "product")
    s = _el(top, "sum") if len(body_terms) > 1 else top
    for rate_name, trig, sign in body_terms:
        if trig is None:
            _el(s, "property", rate_name)
            continue
        p = _el(s, "product")
        _el(p, "property", rate_name)
        _el(_el(p, trig), "property", prop.ALPHA_RAD)
        if sign < 0:
            _el(p, "value", "-1")
    _el(top, "property", length)
    bottom = _el(q, "product")
    _el(bottom, "value", "2")
    mx = _el(bottom, "max")
    _el(mx, "property", prop.TRUE_AIRSPEED_FPS)
    _el(mx, "value", "1")


def _rate_functions(aero) -> None:
    """The nondimensional stability-axis rates and alpha-dot (functions outside the axes, so
    JSBSim evaluates them before the axes that read them)."""
    # JSBSim's body rates relative to the air
    p_aero, q_aero, r_aero = (f"velocities/{r}-aero-rad_sec" for r in "pqr")
    _rate_function(aero, prop.PS_HAT, [(p_aero, "cos", 1), (r_aero, "sin", 1)], prop.WING_SPAN_FT)
    _rate_function(aero, prop.RS_HAT, [(r_aero, "cos", 1), (p_aero, "sin", -1)], prop.WING_SPAN_FT)
    _rate_function(aero, prop.Q_HAT, [(q_aero, None, 1)], prop.WING_CHORD_FT)
    _rate_function(aero, prop.ALPHADOT_HAT, [(prop.ALPHADOT_RAD_S, None, 1)], prop.WING_CHORD_FT)


@dataclass(frozen=True)
class _Factors:
    """The last factors of the axes' terms, each a writer of them into the term's
    ``<product>`` (after ``qbar S`` and the reference length).

    Attributes
    ----------
    tables : AeroTables
    lateral : dict
        `lateral_tables` of ``tables``.
    """

    tables: AeroTables
    lateral: dict[str, tuple[np.ndarray, np.ndarray]]

    def derivative(self, key: str, var: str):
        """A scalar derivative times ``var`` (a rate or a surface)."""

        def add(p):
            _el(p, "property", prop.derivative(key))
            _el(p, "property", var)

        return add

    def lateral_table(self, key: str, var: str):
        """A lateral derivative's table in alpha times ``var``."""

        def add(p):
            _table_1d(p, prop.ALPHA_DEG, *self.lateral[key])
            _el(p, "property", var)

        return add

    def polar(self, key: str):
        """The polar's ``CL`` or ``CD`` in alpha."""
        polar = self.tables.polar

        def add(p):
            _table_1d(p, prop.ALPHA_DEG, _column(polar, "alpha_deg"), _column(polar, key))

        return add

    def pitch_static(self, p) -> None:
        """``Cm0 + Cma alpha``, held past the stall blend (`pitch_static_table`)."""
        _table_1d(p, prop.ALPHA_DEG, *pitch_static_table(self.tables.derivatives))

    def airframe(self, column: str):
        """The airframe's (alpha, beta) table of ``column`` (STABILITY frame)."""

        def add(p):
            (alpha, beta), data = grid_table(
                self.tables.alpha_beta, column, ("alpha_deg", "beta_deg")
            )
            _lookup_table(p, (prop.ALPHA_DEG, prop.BETA_DEG), (alpha, beta), data)

        return add

    def fin(self, column: str):
        """The fin's (alpha, beta, rudder) table of ``column`` (STABILITY frame), the rudder
        in rad."""

        def add(p):
            (alpha, beta, dr), data = grid_table(
                self.tables.fin, column, ("alpha_deg", "beta_deg", "rudder_deg")
            )
            rudder = prop.surface_position("rudder")
            _lookup_table(
                p, (prop.ALPHA_DEG, prop.BETA_DEG, rudder), (alpha, beta, np.radians(dr)), data
            )

        return add


def _axis(aero, name: str, terms) -> None:
    """A STABILITY-frame ``<axis>``: each term ``(function name, description, reference
    length or None, factor)`` is ``qbar S [length] factor``."""
    ax = _el(aero, "axis", name=name, frame="STABILITY")
    for fname, desc, ref_len, factor in terms:
        f = _el(ax, "function", name=fname)
        _el(f, "description", desc)
        p = _el(f, "product")
        for prop_name in (prop.QBAR_PSF, prop.WING_AREA_FT2) + ((ref_len,) if ref_len else ()):
            _el(p, "property", prop_name)
        factor(p)


# the STABILITY_COLUMNS of the large-sideslip tables, one per axis
_CD_S, _CY, _CL_S, _ROLL_S, _PITCH_S, _YAW_S = STABILITY_COLUMNS
#: Per lateral-directional coefficient: its functions' prefix, its label and its table column.
_LATERAL = {
    "CY": ("side", "Side force", _CY),
    "Cl": ("roll", "Roll", _ROLL_S),
    "Cn": ("yaw", "Yaw", _YAW_S),
}


def _drag_axis(aero, f: _Factors) -> None:
    force = prop.force_term
    _axis(
        aero,
        "X",
        [
            (force("drag_alpha"), "Drag: polar CD(alpha)", None, f.polar("CD")),
            (force("drag_beta"), "Drag: airframe(alpha, beta)", None, f.airframe(_CD_S)),
            (force("drag_fin"), "Drag: fin(alpha, beta, dr)", None, f.fin(_CD_S)),
        ],
    )


def _lateral_axis(aero, f: _Factors, axis: str, c: str, term, length: str | None) -> None:
    """One lateral-directional axis (side force, roll or yaw): the airframe's and the fin's
    (alpha, beta) tables, the rate derivatives' alpha tables and the aileron's derivative.

    ``c`` is the coefficient (``CY``, ``Cl``, ``Cn``; `_LATERAL` its names and table
    column), ``term`` the kind of function (`msda.aircraft.properties.force_term` or
    ``moment_term``) and ``length`` the reference length (None for a force).
    """
    prefix, label, column = _LATERAL[c]
    ps, rs, da = prop.PS_HAT, prop.RS_HAT, prop.surface_position("aileron")
    tables = [
        ("beta", "airframe(alpha, beta)", f.airframe(column)),
        ("fin", "fin(alpha, beta, dr)", f.fin(column)),
        ("p", f"{c}p(alpha) ps^", f.lateral_table(f"{c}p", ps)),
        ("r", f"{c}r(alpha) rs^", f.lateral_table(f"{c}r", rs)),
        ("da", f"{c}da da", f.derivative(f"{c}da", da)),
    ]
    _axis(aero, axis, [(term(f"{prefix}_{k}"), f"{label}: {d}", length, x) for k, d, x in tables])


def _lift_axis(aero, f: _Factors) -> None:
    force = prop.force_term
    q, adot, de = prop.Q_HAT, prop.ALPHADOT_HAT, prop.surface_position("elevator")
    _axis(
        aero,
        "Z",
        [
            (force("lift_alpha"), "Lift: polar CL(alpha)", None, f.polar("CL")),
            (force("lift_beta"), "Lift: airframe(alpha, beta)", None, f.airframe(_CL_S)),
            (force("lift_fin"), "Lift: fin(alpha, beta, dr)", None, f.fin(_CL_S)),
            (force("lift_q"), "Lift: CLq q^", None, f.derivative("CLq", q)),
            (force("lift_alphadot"), "Lift: CLadot adot^", None, f.derivative("CLadot", adot)),
            (force("lift_de"), "Lift: CLde de", None, f.derivative("CLde", de)),
        ],
    )


def _pitch_axis(aero, f: _Factors) -> None:
    moment, c = prop.moment_term, prop.WING_CHORD_FT
    q, adot, de = prop.Q_HAT, prop.ALPHADOT_HAT, prop.surface_position("elevator")
    _axis(
        aero,
        "PITCH",
        [
            (
                moment("pitch_alpha"),
                "Pitch: Cm0 + Cma alpha, held past stall",
                c,
                f.pitch_static,
            ),
            (moment("pitch_beta"), "Pitch: airframe(alpha, beta)", c, f.airframe(_PITCH_S)),
            (moment("pitch_fin"), "Pitch: fin(alpha, beta, dr)", c, f.fin(_PITCH_S)),
            (moment("pitch_q"), "Pitch: Cmq q^", c, f.derivative("Cmq", q)),
            (moment("pitch_alphadot"), "Pitch: Cmadot adot^", c, f.derivative("Cmadot", adot)),
            (moment("pitch_de"), "Pitch: Cmde de", c, f.derivative("Cmde", de)),
        ],
    )


def _aerodynamics(root, tables: AeroTables, propulsion: PropulsionParams):
    """The ``<aerodynamics>`` element: the derivatives as properties, the rates, the
    propellers' functions, then the six axes (`msda.aircraft.aero` for the model)."""
    derivatives = tables.derivatives
    aero = _el(root, "aerodynamics")
    aero.append(
        ET.Comment(" derivatives per rad, stability axes, about the CG (msda.aircraft.aero) ")
    )
    for key in SCALARS:
        _el(aero, "property", prop.derivative(key), value=_num(derivatives[key]))
    _rate_functions(aero)
    _propeller_functions(aero, propulsion)
    factors = _Factors(tables, lateral_tables(derivatives, tables.alpha_sweep))
    aero.append(
        ET.Comment(
            " large-sideslip tables (msda.aircraft.sideslip): STABILITY-frame coefficients, drag "
            "positive aft, side force along body y, lift up, stability-axis moments, of forces "
            "resolved in body axes; alpha and beta in deg, the rudder in rad "
        )
    )
    _drag_axis(aero, factors)
    _lateral_axis(aero, factors, "Y", "CY", prop.force_term, None)
    _lift_axis(aero, factors)
    _lateral_axis(aero, factors, "ROLL", "Cl", prop.moment_term, prop.WING_SPAN_FT)
    _pitch_axis(aero, factors)
    _lateral_axis(aero, factors, "YAW", "Cn", prop.moment_term, prop.WING_SPAN_FT)
    return aero


def _propeller_functions(aero, propulsion: PropulsionParams) -> None:
    """Each propeller's thrust coefficient and normal-force slope from its engine's thrust
    and blade angle, every frame (`msda.aircraft.propeller_normal_force`): a windmilling or
    feathered propeller follows its own state."""
    design = propulsion.propeller
    d = design.diameter_ft
    for i, side in zip(prop.ENGINES, prop.ENGINE_SIDES, strict=True):
        f = _el(aero, "function", name=prop.propeller_thrust_coefficient(side))
        q = _el(f, "quotient")
        _el(q, "property", prop.engine_property(i, "thrust-lbs"))
        bottom = _el(q, "product")
        _el(bottom, "property", prop.DENSITY_SLUG_FT3)
        for _ in range(2):
            mx = _el(bottom, "max")
            _el(mx, "property", prop.TRUE_AIRSPEED_FPS)
            _el(mx, "value", "1")
        _el(bottom, "value", _num(d * d))
        f = _el(aero, "function", name=prop.propeller_normal_force_slope(side))
        p = _el(f, "product")
        _table_1d(
            p, prop.propeller_thrust_coefficient(side), pnf.INFLOW_FACTOR_TC, pnf.INFLOW_FACTOR
        )
        _table_1d(
            p,
            prop.engine_property(i, "blade-angle"),
            pnf.NORMAL_FORCE_BLADE_ANGLE_DEG,
            pnf.chart_slope(design.blades),
        )
        _el(p, "value", _num(pnf.slope_correction(design)))


def _propeller_normal_forces(root, pos: Positions, propulsion: PropulsionParams, tables):
    """Each propeller's normal force as two body-axis external forces at its hub:
    ``-q S_p slope sin(beta)`` along y, ``-q S_p slope sin(alpha + eps_u)`` along z."""
    d = propulsion.propeller.diameter_ft
    disk = math.pi / 4.0 * d * d
    polar = tables.polar
    alpha = _column(polar, "alpha_deg")
    inflow = pnf.pitch_inflow_deg(
        alpha,
        _column(polar, "CL"),
        float(tables.derivatives["CLa"]),
        float(tables.derivatives["propeller_upwash_gradient"]),
    )
    external = _el(root, "external_reactions")
    external.append(ET.Comment(" propeller normal force (msda.aircraft.propeller_normal_force) "))
    for side, hub in zip(prop.ENGINE_SIDES, pos.propeller_hubs_ft, strict=True):
        for axis, direction in (("y", (0, 1, 0)), ("z", (0, 0, 1))):
            force = _el(
                external, "force", name=prop.propeller_normal_force(side, axis), frame="BODY"
            )
            fn = _el(force, "function")
            p = _el(fn, "product")
            _el(p, "value", _num(-disk))
            _el(p, "property", prop.QBAR_PSF)
            _el(p, "property", prop.propeller_normal_force_slope(side))
            if axis == "y":
                _el(_el(p, "sin"), "property", prop.BETA_RAD)
            else:
                _table_1d(p, prop.ALPHA_DEG, alpha, np.sin(np.radians(inflow)))
            _location(force, None, hub)
            dir_el = _el(force, "direction")
            for name, v in zip("xyz", direction, strict=True):
                _el(dir_el, name, str(v))


def _aircraft_xml(
    name,
    tables: AeroTables,
    pos: Positions,
    propulsion: PropulsionParams,
    extra_systems: Sequence[str],
) -> ET.ElementTree:
    derivatives = tables.derivatives
    root = ET.Element("fdm_config", name=name, version="2.0", release="ALPHA")
    header = _el(root, "fileheader")
    _el(header, "author", "msda (generated by msda.aircraft.jsbsim_model)")
    _el(header, "description", f"Beechcraft King Air 200 study geometry '{name}'")
    _el(header, "note", "Generated; see the module docstring of msda.aircraft.jsbsim_model.")

    cg = (float(derivatives["cg_x_ft"]), 0.0, float(derivatives["cg_z_ft"]))
    metrics = _el(root, "metrics")
    _el(metrics, "wingarea", _num(derivatives["sref_ft2"]), unit="FT2")
    _el(metrics, "wingspan", _num(derivatives["bref_ft"]), unit="FT")
    _el(metrics, "chord", _num(derivatives["cref_ft"]), unit="FT")
    _el(metrics, "htailarea", _num(pos.htail_area_ft2), unit="FT2")
    _el(metrics, "htailarm", _num(pos.htail_arm_ft), unit="FT")
    _el(metrics, "vtailarea", _num(pos.vtail_area_ft2), unit="FT2")
    _el(metrics, "vtailarm", _num(pos.vtail_arm_ft), unit="FT")
    _location(metrics, "AERORP", cg)
    _location(metrics, "EYEPOINT", pos.eyepoint_ft)
    _location(metrics, "VRP", (0.0, 0.0, 0.0))

    mass = _el(root, "mass_balance", negated_crossproduct_inertia="false")
    mass.append(
        ET.Comment(
            " the whole aircraft at the study's loading, inertias about its CG; "
            "ixz = +integral(x z dm), no point masses "
        )
    )
    for key in ("ixx", "iyy", "izz"):
        _el(mass, key, _num(derivatives[f"{key}_slugft2"]), unit="SLUG*FT2")
    _el(mass, "ixy", "0", unit="SLUG*FT2")
    _el(mass, "ixz", _num(derivatives["ixz_slugft2"]), unit="SLUG*FT2")
    _el(mass, "iyz", "0", unit="SLUG*FT2")
    _el(mass, "emptywt", _num(derivatives["mass_lb"]), unit="LBS")
    _location(mass, "CG", cg)

    weight = float(derivatives["mass_lb"])
    ground = _el(root, "ground_reactions")
    left, right = pos.propeller_hubs_ft
    gear = [
        ("NOSE", (pos.nose_gear_x_ft, 0.0, pos.ground_z_ft), 0.15, 1),
        ("LEFT_MAIN", (pos.main_gear_x_ft, left[1], pos.ground_z_ft), 0.425, 0),
        ("RIGHT_MAIN", (pos.main_gear_x_ft, right[1], pos.ground_z_ft), 0.425, 0),
    ]
    for gear_name, xyz, share, steer in gear:
        c = _el(ground, "contact", type="BOGEY", name=gear_name)
        _location(c, None, xyz)
        _el(c, "static_friction", "0.8")
        _el(c, "dynamic_friction", "0.5")
        _el(c, "rolling_friction", "0.02")
        # about 3 in of static deflection, a third of critical damping
        k = share * weight / 0.25
        _el(c, "spring_coeff", _num(k), unit="LBS/FT")
        _el(
            c,
            "damping_coeff",
            _num(0.6 * math.sqrt(k * share * weight / G_FT_S2)),
            unit="LBS/FT/SEC",
        )
        _el(c, "max_steer", "45" if steer else "0", unit="DEG")
        _el(c, "brake_group", "NONE" if steer else ("LEFT" if "LEFT" in gear_name else "RIGHT"))
        _el(c, "retractable", "1")

    engines = _el(root, "propulsion")
    p_factor = p_factor_value(propulsion)
    for i, hub in enumerate(pos.propeller_hubs_ft):
        # JSBSim takes the thruster's location and orientation (the engine's are ignored)
        eng = _el(engines, "engine", file=ENGINE_NAME)
        thr = _el(eng, "thruster", file=PROPELLER_NAME)
        _location(thr, None, hub)
        o = _el(thr, "orient", unit="DEG")
        for axis in ("roll", "pitch", "yaw"):
            _el(o, axis, "0")
        _el(thr, "sense", _num(propulsion.sense[i]))
        if p_factor > 0:
            _el(thr, "p_factor", _num(p_factor))

    for system in extra_systems:
        _el(root, "system", file=system)
    _el(root, "system", file=ACTUATORS_NAME)
    _aerodynamics(root, tables, propulsion)
    _propeller_normal_forces(root, pos, propulsion, tables)
    return ET.ElementTree(root)


def _engine_xml(params: PropulsionParams) -> ET.ElementTree:
    root = ET.Element("electric_engine", name=ENGINE_NAME)
    root.append(
        ET.Comment(f" {params.power_shp} shp x throttle, constant with altitude and speed ")
    )
    _el(root, "power", _num(params.power_shp * HP_TO_WATTS), unit="WATTS")
    return ET.ElementTree(root)


def _propeller_xml(params: PropulsionParams) -> ET.ElementTree:
    d = params.propeller
    tables = tables_for(params)
    # version 1.1: the gyroscopic moment with the corrected sign (FGPropeller Sense_multiplier)
    root = ET.Element("propeller", name=PROPELLER_NAME, version="1.1")
    root.append(
        ET.Comment(
            f" blade-element momentum tables (msda.aircraft.propeller), activity factor "
            f"{d.activity_factor:.0f}, blade angle at 0.75 R "
        )
    )
    _el(root, "ixx", _num(params.propeller_ixx_slugft2), unit="SLUG*FT2")
    _el(root, "diameter", _num(d.diameter_ft * FT_TO_IN), unit="IN")
    _el(root, "numblades", str(d.blades))
    _el(root, "gearratio", "1")
    _el(root, "minpitch", _num(params.low_pitch_stop_deg))
    _el(root, "maxpitch", _num(params.feather_pitch_deg))
    _el(root, "minrpm", _num(params.governor_min_rpm))
    _el(root, "maxrpm", _num(params.governed_rpm))
    _table_2d(root, "C_THRUST", tables.advance_ratio, tables.blade_angle_deg, tables.ct)
    _table_2d(root, "C_POWER", tables.advance_ratio, tables.blade_angle_deg, tables.cp)
    return ET.ElementTree(root)


def _actuator_properties(root, autopilot_writes_inputs: bool) -> None:
    """The layer's inputs, declared at zero: the trims, the autopilot's commands (unless an
    autopilot loaded before the layer creates them), the failures and the brake."""
    # an autopilot system loaded before this layer creates the autopilot inputs itself;
    # declaring them again here would only make JSBSim warn that they exist
    autopilot_inputs = (
        []
        if autopilot_writes_inputs
        else [*(prop.surface_autopilot(s) for s in prop.SURFACES), prop.THROTTLE_DIFFERENTIAL]
    )
    for s in prop.SURFACES:
        _el(root, "property", prop.surface_trim(s), value="0")
    for name in (
        *autopilot_inputs,
        *(prop.surface_failed(s) for s in prop.FAILABLE_SURFACES),
        *(prop.engine_failed(side) for side in prop.ENGINE_SIDES),
        prop.ENGINE_FAILURE_TIME_S,
        *(prop.throttle_lag_base(i) for i in prop.ENGINES),
        prop.PROPELLER_BRAKE,
    ):
        _el(root, "property", name, value="0")


def _surface_channel(root, surface: str, limits_deg: tuple[float, float], rate_deg_s: float):
    """One surface's channel: the autopilot's command clipped to what the trim leaves of the
    travel ``limits_deg``, rate limited to ``rate_deg_s``, added to the trim and clipped to
    the travel; a failable surface's position is held at zero once it fails."""
    lo, hi = math.radians(limits_deg[0]), math.radians(limits_deg[1])

    def stage(name):
        return prop.surface_stage(surface, name)

    ch = _el(root, "channel", name=surface.capitalize())
    for bound, value in (("min", lo), ("max", hi)):
        sm = _el(ch, "summer", name=stage(f"ap-{bound}-rad"))
        _el(sm, "input", f"-{prop.surface_trim(surface)}")
        _el(sm, "bias", _num(value))
    g = _el(ch, "pure_gain", name=stage("ap-limited-rad"))
    _el(g, "input", prop.surface_autopilot(surface))
    _el(g, "gain", "1")
    clip = _el(g, "clipto")
    _el(clip, "min", stage("ap-min-rad"))
    _el(clip, "max", stage("ap-max-rad"))
    act = _el(ch, "actuator", name=stage("ap-actuator-rad"))
    _el(act, "input", stage("ap-limited-rad"))
    _el(act, "rate_limit", _num(math.radians(rate_deg_s)))
    cmd = _el(ch, "summer", name=stage("cmd-rad"))
    _el(cmd, "input", prop.surface_trim(surface))
    _el(cmd, "input", stage("ap-actuator-rad"))
    clip = _el(cmd, "clipto")
    _el(clip, "min", _num(lo))
    _el(clip, "max", _num(hi))
    if surface in prop.FAILABLE_SURFACES:
        sw = _el(ch, "switch", name=stage("pos-switch"))
        _el(sw, "default", value=stage("cmd-rad"))
        _el(sw, "test", f"{prop.surface_failed(surface)} == 1", value="0")
        _el(sw, "output", prop.surface_position(surface))
    else:
        g = _el(ch, "pure_gain", name=stage("pos-gain"))
        _el(g, "input", stage("cmd-rad"))
        _el(g, "gain", "1")
        _el(g, "output", prop.surface_position(surface))


def _throttle_stages(ch, engine: int, side: str, sign: float, throttle_lag_s: float) -> None:
    """One engine's throttle: its demand less its share of the differential (``sign`` +1
    left, -1 right), a first-order lag from the lag base, then the brake and the failure."""

    def stage(name):
        return prop.throttle_stage(side, name)

    f = _el(ch, "fcs_function", name=stage("demand-norm"))
    fn = _el(f, "function")
    diff = _el(fn, "difference")
    _el(diff, "property", prop.throttle_command(engine))
    mx = _el(diff, "max")
    p = _el(mx, "product")
    _el(p, "property", prop.THROTTLE_DIFFERENTIAL)
    _el(p, "value", _num(sign))
    _el(mx, "value", "0")
    clip = _el(f, "clipto")
    _el(clip, "min", "0")
    _el(clip, "max", "1")
    dev = _el(ch, "summer", name=stage("deviation-norm"))
    _el(dev, "input", stage("demand-norm"))
    _el(dev, "input", f"-{prop.throttle_lag_base(engine)}")
    lag = _el(ch, "lag_filter", name=stage("lagged-deviation-norm"))
    _el(lag, "input", stage("deviation-norm"))
    _el(lag, "c1", _num(1.0 / throttle_lag_s))
    lagged = _el(ch, "summer", name=stage("lagged-norm"))
    _el(lagged, "input", prop.throttle_lag_base(engine))
    _el(lagged, "input", stage("lagged-deviation-norm"))
    clip = _el(lagged, "clipto")
    _el(clip, "min", "0")
    _el(clip, "max", "1")
    # the propeller brake (negative power) comes first: it stops both propellers to
    # exactly 0 rpm, so that every restart from trim spins up from the same state
    sw = _el(ch, "switch", name=stage("pos-switch"))
    _el(sw, "default", value=stage("lagged-norm"))
    _el(sw, "test", f"{prop.PROPELLER_BRAKE} == 1", value="-1")
    _el(
        sw,
        "test",
        f"{prop.engine_failed(side)} == 1\n{prop.SIM_TIME_S} GE {prop.ENGINE_FAILURE_TIME_S}",
        logic="AND",
        value="0",
    )
    _el(sw, "output", prop.throttle_position(engine))


def _actuators_xml(
    propulsion: PropulsionParams, limits: ControlLimits, autopilot_writes_inputs: bool
) -> ET.ElementTree:
    """The actuator layer's system: its inputs, a channel per surface, the throttles and
    the gear (held retracted)."""
    root = ET.Element("system", name="msda-actuators")
    root.append(ET.Comment(" the actuator layer: property contract in msda.aircraft.jsbsim_model "))
    _actuator_properties(root, autopilot_writes_inputs)
    surface_limits = {
        "elevator": (limits.elevator_deg, limits.elevator_rate_deg_s),
        "aileron": (limits.aileron_deg, limits.aileron_rate_deg_s),
        "rudder": (limits.rudder_deg, limits.rudder_rate_deg_s),
    }
    for s in prop.SURFACES:
        _surface_channel(root, s, *surface_limits[s])
    ch = _el(root, "channel", name="Throttles")
    # positive differential thrust takes power off the left engine, negative off the right
    for i, side, sign in zip(prop.ENGINES, prop.ENGINE_SIDES, (1.0, -1.0), strict=True):
        _throttle_stages(ch, i, side, sign, propulsion.throttle_lag_s)
    ch = _el(root, "channel", name="Gear")
    sw = _el(ch, "switch", name=prop.GEAR_RETRACTED)
    _el(sw, "default", value="0")
    _el(sw, "output", prop.GEAR_POSITION)
    return ET.ElementTree(root)


def _write(tree: ET.ElementTree, path: Path) -> None:
    ET.indent(tree, space="  ")
    path.parent.mkdir(parents=True, exist_ok=True)
    with path.open("wb") as f:
        f.write(b'<?xml version="1.0"?>\n')
        tree.write(f, encoding="utf-8")
        f.write(b"\n")


def write_aircraft(
    folder: str | Path,
    tables: AeroTables,
    positions: Positions,
    propulsion: PropulsionParams,
    limits: ControlLimits,
    extra_systems: Sequence[str] = (),
) -> Path:
    """Write the JSBSim aircraft folder ``folder`` (``<root>/aircraft/<name>/``, see
    `msda.aircraft.interface.aircraft_folder`); return it.

    Parameters
    ----------
    folder : path
        The aircraft folder; its name is the aircraft's (folder and file name), and
        `msda.aircraft.interface.jsbsim_root` gives the JSBSim root to load it from.
    tables : AeroTables
        The aero stage's derivatives, sweep, polar and large-sideslip tables.
    positions : Positions
        See `positions`.
    propulsion, limits : PropulsionParams, ControlLimits
        From `propulsion_from_config` and `msda.aircraft.interface.control_limits_from_config`.
    extra_systems : sequence of str
        Names of further ``Systems/<name>.xml`` files (e.g. an autopilot writing
        ``fcs/*-ap-rad``) that the caller places in the folder; they are included before the
        actuator layer, so they run first in each frame, and they must create the autopilot
        inputs (``fcs/*-ap-rad``, ``fcs/throttle-diff-norm``), which the layer then does not
        declare.
    """
    folder = Path(folder)
    name = folder.name
    _write(
        _aircraft_xml(name, tables, positions, propulsion, extra_systems),
        folder / f"{name}.xml",
    )
    _write(_engine_xml(propulsion), folder / "Engines" / f"{ENGINE_NAME}.xml")
    _write(_propeller_xml(propulsion), folder / "Engines" / f"{PROPELLER_NAME}.xml")
    _write(
        _actuators_xml(propulsion, limits, autopilot_writes_inputs=bool(extra_systems)),
        folder / "Systems" / f"{ACTUATORS_NAME}.xml",
    )
    return folder
