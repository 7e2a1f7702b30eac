"""Physical plausibility of a study config, at every geometry it builds, before any job runs.

Each `Rule` is one quantity of the config or of a built geometry (at the baseline and at
every design variable's low and high level) with two ranges:

- ``possible``: outside it msda cannot build or compute the aircraft, or the value has no
  physical meaning (a reversed interval, an engine beyond the wing tip, Mach 1 in a
  subsonic lattice). The config is refused (`msda.config.ConfigError`).
- ``usual``: outside it the value is legal but unusual for a light twin, or outside the range
  the methods were made for (Raymer's statistical weights, tail-volume and aspect-ratio
  practice). A warning, which ``acknowledged_unusual`` in the config silences rule by rule,
  so that another aircraft is not refused.

A ``possible`` range holds only what the schema (``config/schema.yaml``, which runs first)
does not already refuse: a rule on one config value whose whole possible range is the
schema's has none (``None``) and judges only the usual one. Ranges are written as intervals,
``(`` and ``)`` open, ``[`` and ``]`` closed, ``inf`` for no bound; a bound may be a config
path (``aircraft.mass.max_mach``). A NaN value lies in no range. config/README.md lists
every rule with its ranges (a test holds the two together).

Adding a rule is one line in `RULES`: an id, what the value is (with its unit), the config
fields that set it, the value as a function of a `Point`, and the two ranges.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from functools import cached_property

from msda.aircraft.airfoils import thickness_ratio
from msda.aircraft.atmosphere import isa, tas_from_cas_fps
from msda.aircraft.bodies import K_FUS_RANGE, k_fus_position
from msda.aircraft.geometry import AircraftGeometry, build
from msda.aircraft.mass import MassProperties, mass_properties
from msda.aircraft.propeller import BLADE_ANGLE_RANGE, blade_angle_for_power
from msda.aircraft.stall_blend import flat_plate_normal_force
from msda.flight.loops import LOOP_NAMES, authorities
from msda.units import FT_TO_IN


def lookup(config: dict, path: str):
    """The value at a dotted ``path`` of ``config``."""
    node = config
    for key in path.split("."):
        node = node[key]
    return node


@dataclass(frozen=True)
class Interval:
    """A range written as ``(lo, hi]`` etc.; a bound may be a config path."""

    text: str

    def _bounds(self, config: dict) -> tuple[float, float]:
        inner = self.text[1:-1].split(",")
        return tuple(self._bound(b.strip(), config) for b in inner)

    @staticmethod
    def _bound(token: str, config: dict) -> float:
        try:
            return float(token)
        except ValueError:
            return float(lookup(config, token))

    def contains(self, value: float, config: dict) -> bool:
        lo, hi = self._bounds(config)
        above = value > lo if self.text[0] == "(" else value >= lo
        below = value < hi if self.text[-1] == ")" else value <= hi
        return bool(above and below)

    def describe(self, config: dict) -> str:
        """The interval, with every config-path bound's value after it."""
        paths = [b.strip() for b in self.text[1:-1].split(",")]
        values = [f"{p} = {lookup(config, p):g}" for p in paths if not _is_number(p)]
        return self.text + (f" ({', '.join(values)})" if values else "")


def _is_number(token: str) -> bool:
    try:
        float(token)
    except ValueError:
        return False
    return True


@dataclass(frozen=True)
class Point:
    """One geometry of the study: its id, its design point and the config it comes from."""

    geometry_id: str
    design: dict[str, float]
    config: dict = field(repr=False)

    def cfg(self, path: str):
        return lookup(self.config, path)

    @cached_property
    def geometry(self) -> AircraftGeometry:
        return build(self.config["aircraft"], self.design)

    @cached_property
    def mass(self) -> MassProperties:
        return mass_properties(self.geometry, self.config["aircraft"])


@dataclass(frozen=True)
class Rule:
    """One plausibility check (see the module docstring).

    ``stage`` 0 rules judge the config itself, once; stage 1 the design variables, stage 2
    the layout of the aircraft built from them and stage 3 its mass and lift, at every
    geometry. A stage runs only if the ones before it found nothing impossible (a reversed
    interval would otherwise be reported again by everything built from it).
    """

    id: str
    what: str
    fields: tuple[str, ...]
    value: Callable[[Point], float]
    possible: str | None
    usual: str | None = None
    stage: int = 0

    @property
    def per_geometry(self) -> bool:
        return self.stage > 0

    @property
    def possible_range(self) -> Interval | None:
        return Interval(self.possible) if self.possible else None

    @property
    def usual_range(self) -> Interval | None:
        return Interval(self.usual) if self.usual else None


_POS, _NONNEG, _FRACTION = "(0, inf)", "[0, inf)", "(0, 1)"
_W, _HT, _VT = "aircraft.wing", "aircraft.horizontal_tail", "aircraft.vertical_tail"
_FUS, _NAC, _MASS = "aircraft.fuselage", "aircraft.nacelles", "aircraft.mass"
_LIM, _PROP = "aircraft.jsbsim.control_limits", "aircraft.jsbsim.propulsion"
_ENG, _CLMAX = "aircraft.engines", "aero.section_clmax"
_SCENARIO = ("scenario.airspeed_kcas", "scenario.altitude_ft")
_LOAD = tuple(f"{_MASS}.loading.{k}" for k in ("crew_lb", "payload_lb", "fuel_lb"))


# ------------------------------------------------------------------ quantities


def _span(pair) -> float:
    """``high - low`` of a ``[low, high]`` pair."""
    return pair[1] - pair[0]


def _table_points(spec) -> float:
    """How many angles ``[start, stop, step]`` tabulates (0 if it runs backwards)."""
    start, stop, step = spec
    if not step > 0.0 or stop < start:
        return 0.0
    return math.floor((stop - start) / step + 0.5) + 1


def _travel(limits) -> float:
    """Travel on the smaller side of neutral of a ``[most negative, most positive]`` pair."""
    return min(-limits[0], limits[1])


def _mach(p: Point) -> float:
    s = p.cfg("scenario")
    return (
        tas_from_cas_fps(s["airspeed_kcas"], s["altitude_ft"])
        / isa(s["altitude_ft"]).speed_of_sound_fps
    )


def _turn_lift_ratio(p: Point) -> float:
    """The wing lift coefficient the scenario's banked turn needs, over Raymer's CLmax
    estimate for a clean high-aspect-ratio wing, 0.9 c_l,max cos(quarter-chord sweep)
    (Aircraft Design: A Conceptual Approach, ch. 12), with the smaller section c_l,max."""
    s = p.cfg("scenario")
    tas = tas_from_cas_fps(s["airspeed_kcas"], s["altitude_ft"])
    qbar = 0.5 * isa(s["altitude_ft"]).density_slug_ft3 * tas**2
    wing = p.geometry.wing
    cl = p.mass.weight_lb / math.cos(math.radians(s["bank_deg"])) / (qbar * wing.area_ft2)
    clmax = (
        0.9
        * min(p.cfg("aero.section_clmax").values())
        * math.cos(math.radians(wing.sweep_deg(0.25)))
    )
    return cl / clmax


def _stall_model_ratio(p: Point) -> float:
    """Peak of the flat-plate lift past stall, CD_max/2, over the smaller section c_l,max:
    the stall blend (`msda.aircraft.stall_blend.stall_curves`) needs it below 1."""
    cd_max = flat_plate_normal_force(p.geometry.wing.aspect_ratio)
    return 0.5 * cd_max / min(p.cfg("aero.section_clmax").values())


def _htail_arm_ft(p: Point) -> float:
    g = p.geometry
    return float(g.htail.mac_quarter_chord_ft[0] - g.wing.mac_quarter_chord_ft[0])


def _vtail_arm_ft(p: Point) -> float:
    g = p.geometry
    return float(g.vtail.mac_quarter_chord_ft[0] - g.wing.mac_quarter_chord_ft[0])


def _htail_volume(p: Point) -> float:
    w = p.geometry.wing
    return p.geometry.htail.area_ft2 * _htail_arm_ft(p) / (w.area_ft2 * w.mac_ft)


def _vtail_volume(p: Point) -> float:
    w = p.geometry.wing
    return p.geometry.vtail.area_ft2 * _vtail_arm_ft(p) / (w.area_ft2 * w.span_ft)


def _propeller_clearance_ft(p: Point) -> float:
    """Gap between a propeller disk and the fuselage side."""
    g = p.geometry
    return (
        g.propulsors[1].hub_ft[1]
        - 0.5 * g.propulsors[1].propeller_diameter_ft
        - 0.5 * g.fuselage.diameter_ft
    )


def _relay_amplitude_ratio(loop: str) -> Callable[[Point], float]:
    """The largest relay amplitude of ``loop`` over its effector's authority."""

    def ratio(p: Point) -> float:
        from msda.aircraft.interface import control_limits_from_config

        authority = authorities(control_limits_from_config(p.cfg("aircraft")))
        amplitudes = p.cfg(f"tuning.relay.{loop}.amplitude")
        return max(a / authority[e] for e, a in amplitudes.items())

    return ratio


def _cg_fraction(p: Point) -> float:
    return float(p.mass.cg_ft[0]) / p.geometry.fuselage.length_ft


def _cabin_inside(p: Point) -> float:
    start, end = p.cfg(_MASS + ".cabin_x_ft")
    return min(start, p.cfg(_FUS + ".length_ft") - end)


_ITEMS = (f"{_MASS}.avionics_x_ft", f"{_MASS}.nose_gear_x_ft", f"{_MASS}.loading.crew_x_ft")


def _items_inside(p: Point) -> float:
    xs = [p.cfg(path) for path in _ITEMS]
    return min(min(xs), p.cfg(_FUS + ".length_ft") - max(xs))


def _cylinder(p: Point, body: str) -> float:
    b = p.cfg(body)
    return b["length_ft"] - b["nose_length_ft"] - b["tail_length_ft"]


def _polar_margin(p: Point) -> float:
    start, stop, _ = p.cfg("aero.polar_alpha_deg")
    return min(-start, stop) - p.cfg("flight.departure.max_abs_alpha_deg")


def _tip_mach(p: Point) -> float:
    s = p.cfg("scenario")
    tas = tas_from_cas_fps(s["airspeed_kcas"], s["altitude_ft"])
    radius_ft = 0.5 * p.cfg("aircraft.engines.propeller_diameter_in") / FT_TO_IN
    tip = p.cfg("aircraft.engines.propeller_rpm") * 2.0 * math.pi / 60.0 * radius_ft
    return math.hypot(tas, tip) / isa(s["altitude_ft"]).speed_of_sound_fps


def _full_power_blade_angle(p: Point) -> float:
    """The blade angle at 0.75 R at which a propeller absorbs full power in the scenario;
    ValueError if its tables cannot (a propeller too small, or too much power for it)."""
    from msda.aircraft.jsbsim_model import full_power_point, propulsion_from_config

    params = propulsion_from_config(p.cfg("aircraft"), p.cfg("scenario"))
    return blade_angle_for_power(params.propeller, *full_power_point(params))


def _dv(*names: str) -> tuple[str, ...]:
    return tuple(f"design_variables.{n}" for n in names)


def _fixed_drag_area_ft2(p: Point) -> float:
    """The itemized drag areas given as areas (not fractions), summed."""
    items = p.cfg("aircraft.drag.excrescences").values()
    return float(sum(item.get("drag_area_ft2", 0.0) for item in items))


def _largest_drag_fraction(p: Point) -> float:
    """The largest item given as a fraction of its component's drag."""
    items = p.cfg("aircraft.drag.excrescences").values()
    return float(max((item.get("fraction_of_component", 0.0) for item in items), default=0.0))


def design(name: str, what: str, possible: str, usual: str | None = None) -> Rule:
    """A design variable's own value, at every geometry."""
    return Rule(name, what, _dv(name), lambda p: p.design[name], possible, usual, stage=1)


def geometric(rule_id, what, fields, value, possible, usual=None) -> Rule:
    """A quantity of the built aircraft's layout, at every geometry."""
    return Rule(rule_id, what, fields, value, possible, usual, stage=2)


def loaded(rule_id, what, fields, value, possible, usual=None) -> Rule:
    """A quantity of the loaded aircraft (mass model, lift), at every geometry."""
    return Rule(rule_id, what, fields, value, possible, usual, stage=3)


def _builds(p: Point) -> float:
    """1 once the geometry is built (`msda.aircraft.geometry.build` raises otherwise)."""
    return 1.0 if p.geometry is not None else 0.0


def setting(rule_id: str, what: str, path: str, possible: str | None, usual=None, of=None) -> Rule:
    """A config value (or ``of`` it), once."""
    return Rule(rule_id, what, (path,), lambda p: (of or float)(p.cfg(path)), possible, usual)


def difference(rule_id: str, what: str, a: str, b: str, possible: str, usual=None) -> Rule:
    """``a - b`` of two config values, once."""
    return Rule(rule_id, what, (a, b), lambda p: p.cfg(a) - p.cfg(b), possible, usual)


# fmt: off
#: Every plausibility rule (see the module docstring; config/README.md lists them).
RULES: tuple[Rule, ...] = (
    # the design variables at every geometry (baseline, low and high levels)
    design("wing_area", "wing area, ft2", _POS),
    design("wing_span", "wing span, ft", _POS),
    design("wing_sweep", "wing sweep, deg", "(-90, 90)", "[-15, 35]"),
    design("htail_area", "horizontal tail area, ft2", _POS),
    design("htail_span", "horizontal tail span, ft", _POS),
    design("vtail_area", "vertical tail area, ft2", _POS),
    design("vtail_height", "vertical tail height, ft", _POS),
    design("engine_y", "engine spanwise position, ft", _POS),
    design("aileron_chord", "aileron chord fraction", _FRACTION, "[0.1, 0.45]"),
    design("elevator_chord", "elevator chord fraction", _FRACTION, "[0.1, 0.5]"),
    design("rudder_chord", "rudder chord fraction", _FRACTION, "[0.1, 0.5]"),
    # what they make of the aircraft, at every geometry: its layout, then its mass and lift
    geometric("buildable", "the geometry (msda.aircraft.geometry.build)", (), _builds, "[1, 1]"),
    geometric("wing_aspect_ratio", "wing aspect ratio b2/S", _dv("wing_span", "wing_area"),
              lambda p: p.geometry.wing.aspect_ratio, _POS, "[4, 14]"),
    loaded("stall_model", "flat-plate lift peak CD_max/2 past stall over the smaller "
              "section c_l,max", (*_dv("wing_span", "wing_area"), _CLMAX), _stall_model_ratio,
              _FRACTION),
    loaded("wing_loading", "wing loading W/S, lb/ft2", (*_dv("wing_area"), *_LOAD),
              lambda p: p.mass.weight_lb / p.geometry.wing.area_ft2, _POS, "[8, 130]"),
    loaded("loaded_weight", "loaded weight over the maximum take-off weight",
              ("aircraft.max_takeoff_weight_lb", *_LOAD),
              lambda p: p.mass.weight_lb / p.cfg("aircraft.max_takeoff_weight_lb"), _POS,
              "[0.5, 1.05]"),
    loaded("cg_in_fuselage", "loaded CG x over the fuselage length",
              (*_LOAD, _FUS + ".length_ft"), _cg_fraction, _FRACTION),
    loaded("turn_lift", "the turn's lift coefficient over the wing's CLmax estimate",
              (*_SCENARIO, "scenario.bank_deg", *_dv("wing_area"), _CLMAX), _turn_lift_ratio,
              "(0, 1.25)", "[0, 0.8]"),
    geometric("htail_arm", "tail MAC quarter chord aft of the wing's, ft",
              (*_dv("wing_sweep", "vtail_height"), _W + ".root_ref_x_ft"), _htail_arm_ft, _POS),
    geometric("vtail_arm", "fin MAC quarter chord aft of the wing's, ft",
              (*_dv("wing_sweep"), _VT + ".root_le_x_ft", _W + ".root_ref_x_ft"), _vtail_arm_ft,
              _POS),
    geometric("htail_volume", "horizontal tail volume coefficient",
              _dv("htail_area", "wing_area"), _htail_volume, _POS, "[0.3, 1.5]"),
    geometric("vtail_volume", "vertical tail volume coefficient (one-sided fin area)",
              _dv("vtail_area", "wing_span"), _vtail_volume, _POS, "[0.02, 0.15]"),
    geometric("htail_aspect_ratio", "horizontal tail aspect ratio", _dv("htail_span", "htail_area"),
              lambda p: p.geometry.htail.aspect_ratio, _POS, "[2, 8]"),
    geometric("vtail_aspect_ratio", "fin aspect ratio h2/S (one side)",
              _dv("vtail_height", "vtail_area"), lambda p: p.geometry.vtail.aspect_ratio, _POS,
              "[0.5, 3]"),
    geometric("engine_on_wing", "engine station over the wing semispan",
              _dv("engine_y", "wing_span"),
              lambda p: p.design["engine_y"] / p.geometry.wing.semispan_ft, _FRACTION, "[0, 0.6]"),
    geometric("propeller_clearance", "gap between propeller disk and fuselage, ft",
              (*_dv("engine_y"), _ENG + ".propeller_diameter_in", _FUS + ".diameter_ft"),
              _propeller_clearance_ft, _POS),
    geometric("wing_on_fuselage", "wing root quarter chord over the fuselage length",
              (_W + ".root_ref_x_ft", *_dv("wing_area"), _FUS + ".length_ft"),
              lambda p: k_fus_position(p.geometry.fuselage, p.geometry.wing), K_FUS_RANGE),
    geometric("wing_on_nacelle", "wing quarter chord at the engine over the nacelle length",
              (*_dv("engine_y", "wing_sweep"), _NAC + ".propeller_ahead_of_wing_le_ft",
               _NAC + ".length_ft"),
              lambda p: k_fus_position(p.geometry.nacelles[1], p.geometry.wing), K_FUS_RANGE),
    # the fixed aircraft, once
    *(setting(f"{k}_taper", f"{k} taper ratio", f"{path}.taper_ratio", None, "[0.2, 1]")
      for k, path in (("wing", _W), ("htail", _HT), ("vtail", _VT))),
    setting("aileron_span", "aileron span, fraction of the semispan",
            _W + ".aileron_span_fraction", "(0, 1]", of=_span),
    setting("wing_tank_span", "wing tank span, fraction of the semispan",
            _MASS + ".wing_tank_span_fraction", "(0, 1]", of=_span),
    setting("cabin_length", "cabin end minus start, ft", _MASS + ".cabin_x_ft", _POS, of=_span),
    Rule("cabin_in_fuselage", "smaller of the cabin start and the fuselage length minus the "
         "cabin end, ft", (_MASS + ".cabin_x_ft", _FUS + ".length_ft"), _cabin_inside, _NONNEG),
    Rule("items_in_fuselage", "smallest distance of the avionics, nose gear and crew inside "
         "the fuselage ends, ft", (*_ITEMS, _FUS + ".length_ft"), _items_inside, _NONNEG),
    Rule("fuselage_cylinder", "fuselage length minus nose and tail lengths, ft",
         (_FUS + ".length_ft", _FUS + ".nose_length_ft", _FUS + ".tail_length_ft"),
         lambda p: _cylinder(p, _FUS), _NONNEG),
    Rule("nacelle_cylinder", "nacelle length minus nose and tail lengths, ft",
         (_NAC + ".length_ft", _NAC + ".nose_length_ft", _NAC + ".tail_length_ft"),
         lambda p: _cylinder(p, _NAC), _NONNEG),
    Rule("fuselage_tail_radius", "fuselage tail radius over its radius",
         (_FUS + ".tail_radius_ft", _FUS + ".diameter_ft"),
         lambda p: 2.0 * p.cfg(_FUS + ".tail_radius_ft") / p.cfg(_FUS + ".diameter_ft"), "[0, 1]"),
    setting("wing_root_thickness", "wing root thickness ratio", _W + ".airfoil_root",
            "(0, 0.5)", "[0.06, 0.25]", of=thickness_ratio),
    setting("wing_tip_thickness", "wing tip thickness ratio", _W + ".airfoil_tip",
            "(0, 0.5)", "[0.06, 0.25]", of=thickness_ratio),
    setting("htail_thickness", "horizontal tail thickness ratio", _HT + ".airfoil",
            "(0, 0.5)", "[0.06, 0.25]", of=thickness_ratio),
    setting("vtail_thickness", "fin thickness ratio", _VT + ".airfoil",
            "(0, 0.5)", "[0.06, 0.25]", of=thickness_ratio),
    difference("fuel_load", "fuel capacity minus fuel loaded, lb",
               _MASS + ".fuel_capacity_lb", _MASS + ".loading.fuel_lb", _NONNEG),
    *(setting(f"{s}_travel", f"{s} travel on its smaller side of neutral, deg",
              f"{_LIM}.{s}_deg", _POS, of=_travel) for s in ("elevator", "aileron", "rudder")),
    difference("governor_range", "propeller rpm minus the governor's minimum rpm",
               _ENG + ".propeller_rpm", _PROP + ".governor_min_rpm", _POS),
    difference("blade_pitch_range", "feather pitch minus low-pitch stop, deg",
               _PROP + ".feather_pitch_deg", _PROP + ".low_pitch_stop_deg", _POS),
    Rule("propeller_full_power", "blade angle at 0.75 R absorbing full power in the "
         "scenario, deg", (_ENG + ".power_shp", _ENG + ".propeller_diameter_in",
         _ENG + ".propeller_rpm", *_SCENARIO), _full_power_blade_angle, BLADE_ANGLE_RANGE),
    Rule("propeller_tip_mach", "propeller helical tip Mach number in the scenario",
         (_ENG + ".propeller_diameter_in", _ENG + ".propeller_rpm", *_SCENARIO), _tip_mach,
         "(0, 1.5)", "[0, 0.95]"),
    # aerodynamic tables and the lattice
    *(setting(f"lattice_{s}_nchord", f"chordwise panels of the {s}", f"lattice.{s}.nchord",
              None, "[4, 60]") for s in ("wing", "htail", "vtail")),
    *(setting(f"lattice_{s}_nspan", f"spanwise panels of the {s}", f"lattice.{s}.nspan",
              None, "[8, 200]") for s in ("wing", "htail", "vtail")),
    setting("alpha_sweep_points", "angles tabulated, start up to stop by step",
            "aero.alpha_sweep_deg", "[2, 10000]", "[5, 100]", of=_table_points),
    setting("polar_points", "angles tabulated, start up to stop by step",
            "aero.polar_alpha_deg", "[2, 100000]", "[10, 1000]", of=_table_points),
    setting("fin_aspect_ratio_factor", "fin's effective over geometric aspect ratio (end plate, "
            "body)", "aero.fin.effective_aspect_ratio_factor", None, "[1, 3]"),
    setting("fin_clmax", "fin's CLmax on its own area", "aero.fin.clmax", None, "[0.5, 1.6]"),
    setting("fin_stall_angle", "fin's local stall incidence, deg", "aero.fin.alpha_clmax_deg",
            None, "[12, 35]"),
    setting("crossflow_drag", "bodies' crossflow drag coefficient",
            "aero.crossflow_drag_coefficient", None, "[0.3, 1.5]"),
    Rule("drag_items_area", "itemized missing drag, fixed drag areas summed, ft2",
         ("aircraft.drag.excrescences",), _fixed_drag_area_ft2, _NONNEG, "[0, 10]"),
    Rule("drag_items_fraction", "itemized missing drag, largest fraction of a component's drag",
         ("aircraft.drag.excrescences",), _largest_drag_fraction, _NONNEG, "[0, 0.3]"),
    setting("vmca_bank", "VMCA check's bank toward the operating engine, deg",
            "checks.vmca.bank_deg", None, "[0, 5]"),
    setting("vmca_cg", "VMCA check's CG, fraction of the MAC", "checks.vmca.cg_mac_fraction",
            None, "[0, 0.5]"),
    Rule("polar_covers_departure", "polar reach min(-start, stop) minus the departure alpha, "
         "deg", ("aero.polar_alpha_deg", "flight.departure.max_abs_alpha_deg"), _polar_margin,
         None, _NONNEG),
    # the scenario, the flight and the tuning
    setting("scenario_duration", "scenario length, s", "scenario.duration_s", None, "[10, 600]"),
    Rule("scenario_mach", "Mach number of the scenario", _SCENARIO, _mach, "[0, 1)",
         "[0, aircraft.mass.max_mach]"),
    Rule("engine_failure_before_window", "metric window start minus engine failure time, s",
         ("scenario.metric_window_s", "scenario.engine_failure_time_s"),
         lambda p: p.cfg("scenario.metric_window_s")[0] - p.cfg("scenario.engine_failure_time_s"),
         None, _NONNEG),
    setting("departure_alpha", "departure angle of attack, deg",
            "flight.departure.max_abs_alpha_deg", "(0, 90]"),
    setting("departure_beta", "departure sideslip, deg", "flight.departure.max_abs_beta_deg",
            "(0, 90]"),
    *(difference(f"relay_{loop}_window", f"{loop} relay run length minus its settling time, s",
                 f"tuning.relay.{loop}.duration_s", f"tuning.relay.{loop}.settle_s", _POS)
      for loop in LOOP_NAMES),
    *(Rule(f"relay_{loop}_amplitude", f"largest {loop} relay amplitude over its effector's "
           "authority", (f"tuning.relay.{loop}.amplitude", _LIM), _relay_amplitude_ratio(loop),
           _POS, "(0, 1]") for loop in LOOP_NAMES),
)
# fmt: on
RULE_IDS = tuple(r.id for r in RULES)


@dataclass(frozen=True)
class Finding:
    """One rule outside one of its ranges, at one geometry (``None``: the config itself)."""

    rule: Rule
    geometry_id: str | None
    value: float
    impossible: bool
    message: str
    error: str | None = None


def evaluate(config: dict, design_points: dict[str, dict[str, float]]) -> list[Finding]:
    """Every rule outside its ranges, stage by stage (see `Rule`); a rule outside a range
    at several geometries is one finding that names them all.

    A geometry that msda cannot even build (the builder or the mass model raises) is a
    finding of the first rule that needs it, with the builder's message.
    """
    points = [Point(g, design, config) for g, design in design_points.items()]
    findings: list[Finding] = []
    for stage in (0, 1, 2, 3):
        seen_errors: set[tuple[str, str]] = set()
        for rule in (r for r in RULES if r.stage == stage):
            found = []
            for point in points if rule.per_geometry else points[:1]:
                finding = _judge(rule, point)
                if finding is None:
                    continue
                if finding.error is not None:
                    if (point.geometry_id, finding.error) in seen_errors:
                        continue
                    seen_errors.add((point.geometry_id, finding.error))
                found.append(finding)
            findings.extend(_grouped(found, points))
        if any(f.impossible for f in findings):
            break
    return findings


def _grouped(found: list[Finding], points: list[Point]) -> list[Finding]:
    """One finding per rule and verdict, naming every other geometry it holds at."""
    out = []
    for impossible in (True, False):
        same = [f for f in found if f.impossible == impossible]
        if not same:
            continue
        first, others = same[0], [f.geometry_id for f in same[1:]]
        if others and len(same) == len(points):
            first = replace(first, message=f"{first.message} (and at every other geometry)")
        elif others:
            first = replace(first, message=f"{first.message} (also at: {', '.join(others)})")
        out.append(first)
    return out


def _judge(rule: Rule, point: Point) -> Finding | None:
    config = point.config
    try:
        value = float(rule.value(point))
    except (ValueError, ArithmeticError) as e:
        where = f" at geometry {point.geometry_id}" if rule.per_geometry else ""
        fields = f" ({_fields(rule, point)})" if rule.fields else ""
        message = f"{rule.id}: cannot compute {rule.what}{where}: {e}{fields}"
        return Finding(rule, point.geometry_id, math.nan, True, message, str(e))
    if not math.isfinite(value) or (
        rule.possible_range is not None and not rule.possible_range.contains(value, config)
    ):
        bound, word = rule.possible_range or Interval("(-inf, inf)"), "possible"
    elif rule.usual_range is not None and not rule.usual_range.contains(value, config):
        bound, word = rule.usual_range, "usual"
    else:
        return None
    where = f" at geometry {point.geometry_id}" if rule.per_geometry else ""
    message = (
        f"{rule.id}: {rule.what} = {value:.4g}{where} ({_fields(rule, point)}); "
        f"{word} range {bound.describe(config)}"
    )
    return Finding(rule, point.geometry_id, value, word == "possible", message)


def _fields(rule: Rule, point: Point) -> str:
    """The rule's config fields with their values at the point's geometry."""
    shown = []
    for path in rule.fields:
        if path.startswith("design_variables."):
            name = path.split(".", 1)[1]
            level = _level(point.geometry_id, name)
            shown.append(f"{path}.{level} = {point.design[name]:g}")
        else:
            shown.append(f"{path} = {_short(lookup(point.config, path))}")
    return ", ".join(shown)


def _level(geometry_id: str, variable: str) -> str:
    for level in ("low", "high"):
        if geometry_id == f"{variable}_{level}":
            return level
    return "baseline"


def _short(value) -> str:
    text = repr(value)
    return text if len(text) <= 80 else text[:77] + "..."
