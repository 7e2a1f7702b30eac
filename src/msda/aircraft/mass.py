"""Mass properties: Raymer's general-aviation group weights, discretized into pieces.

Units: weights lb (mass in slug only inside the inertia sums), lengths ft, inertias
slug·ft². Positions are in the geometry axes of `msda.aircraft.geometry` (x aft from the
nose, y right, z up). Inertias are reported about the CG in body axes (x forward, y right,
z down); flipping x and z together leaves ``Ixx, Iyy, Izz`` and the product
``Ixz = +∫ x z dm`` unchanged, so they are the same numbers in either frame.

Group weights follow Raymer, "Aircraft Design: A Conceptual Approach" (4th ed., §15.3.3,
Eqs. 15.46-15.58, general aviation). The equations take the design gross weight
``W_dg`` for which the structure is sized; msda holds it at the maximum take-off weight,
so a perturbed geometry changes its empty weight and therefore its flying weight (empty
weight plus the fixed loading), not the design load it was sized for.

Each group is discretized into pieces (strips for lifting surfaces, rings for bodies,
cylinders for engines, points for concentrated items). A piece carries its mass, its
centroid and its second-moment tensor ``∫ r r^T dm`` about its own centroid, so the whole
aircraft's inertia about the CG follows from the parallel-axis theorem without
approximation beyond the discretization.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from msda.aircraft.atmosphere import isa
from msda.aircraft.geometry import AircraftGeometry, Body, Planform
from msda.units import FT_TO_IN, G_FT_S2, KT_TO_FPS

#: Standard gravity (ft/s²): weight in lb over this is mass in slug.


@dataclass(frozen=True)
class Pieces:
    """Discretized mass: ``weight_lb`` (n,), ``position_ft`` (n, 3) and ``second_moment``
    (n, 3, 3) of each piece about its own centroid, in lb·ft² (weight-based, as the
    weights are)."""

    weight_lb: np.ndarray
    position_ft: np.ndarray
    second_moment: np.ndarray

    @staticmethod
    def concat(parts: list[Pieces]) -> Pieces:
        return Pieces(
            np.concatenate([p.weight_lb for p in parts]),
            np.concatenate([p.position_ft for p in parts]),
            np.concatenate([p.second_moment for p in parts]),
        )

    @property
    def total_lb(self) -> float:
        return float(self.weight_lb.sum())

    @property
    def cg_ft(self) -> np.ndarray:
        return self.weight_lb @ self.position_ft / self.weight_lb.sum()

    def inertia_slugft2(self, about_ft: np.ndarray | None = None) -> np.ndarray:
        """The inertia tensor (slug·ft²) about ``about_ft`` (the CG by default), from
        ``I = tr(M2) 1 - M2`` with ``M2`` the total second moment (parallel-axis theorem)."""
        point = self.cg_ft if about_ft is None else np.asarray(about_ft, float)
        d = self.position_ft - point
        m2 = self.second_moment.sum(axis=0) + np.einsum("n,ni,nj->ij", self.weight_lb, d, d)
        return (np.trace(m2) * np.eye(3) - m2) / G_FT_S2


def _outer(v: np.ndarray) -> np.ndarray:
    return np.einsum("...i,...j->...ij", v, v)


def point(weight_lb: float, position_ft) -> Pieces:
    """A concentrated mass."""
    return Pieces(np.array([weight_lb]), np.array([position_ft], float), np.zeros((1, 3, 3)))


def rod(weight_lb: float, start_ft, end_ft, n: int) -> Pieces:
    """A uniform slender rod from ``start_ft`` to ``end_ft`` in ``n`` segments."""
    start, end = np.asarray(start_ft, float), np.asarray(end_ft, float)
    t = (np.arange(n) + 0.5) / n
    axis = end - start
    seg = _outer(axis / n)[None] * np.ones((n, 1, 1)) / 12.0
    w = np.full(n, weight_lb / n)
    return Pieces(w, start + t[:, None] * axis, w[:, None, None] * seg)


def cylinder(weight_lb: float, center_ft, length_ft: float, radius_ft: float) -> Pieces:
    """A solid cylinder along x (an engine)."""
    m2 = weight_lb * np.diag([length_ft**2 / 12.0, radius_ft**2 / 4.0, radius_ft**2 / 4.0])
    return Pieces(np.array([weight_lb]), np.array([center_ft], float), m2[None])


def planform_strips(
    planform: Planform,
    weight_lb: float,
    n_per_side: int,
    chord_fraction: float = 0.4,
    eta_range: tuple[float, float] = (0.0, 1.0),
) -> Pieces:
    """A lifting surface's weight spread over spanwise strips in proportion to strip area.

    Each strip is a thin plate (chord by strip width) centred at ``chord_fraction`` of its
    chord (Raymer puts a wing's or tail's CG near 40% chord). Symmetric surfaces get both
    halves; ``eta_range`` limits the strips to part of the semispan (wing fuel tanks).
    """
    edges = np.linspace(*eta_range, n_per_side + 1)
    eta = 0.5 * (edges[1:] + edges[:-1])
    chord = planform.chord_ft(eta)
    le = planform.leading_edge_ft(eta)
    centre = le + np.array([1.0, 0.0, 0.0]) * (chord_fraction * chord)[:, None]
    # strips are bounded by streamwise edges: their width runs along the dihedral line
    span_dir = planform.leading_edge_ft(1.0) - planform.leading_edge_ft(0.0)
    span_dir[0] = 0.0
    width = np.diff(edges) * np.linalg.norm(span_dir)
    span_dir /= np.linalg.norm(span_dir)
    area = chord * width
    x_dir = np.array([1.0, 0.0, 0.0])
    halves = [(centre, span_dir)]
    if not planform.vertical:
        mirror = np.array([1.0, -1.0, 1.0])
        halves.append((centre * mirror, span_dir * mirror))
    w_strip = weight_lb * area / (area.sum() * len(halves))
    parts = []
    for c, u in halves:
        m2 = w_strip[:, None, None] * (
            (chord**2 / 12.0)[:, None, None] * _outer(x_dir)
            + (width**2 / 12.0)[:, None, None] * _outer(u)
        )
        parts.append(Pieces(w_strip.copy(), c, m2))
    return Pieces.concat(parts)


def body_shell(
    body: Body, weight_lb: float, n: int, x_range_ft: tuple[float, float] | None = None
) -> Pieces:
    """A body's weight spread as thin rings in proportion to the local perimeter (a shell).

    ``x_range_ft`` (distance aft of the body nose) limits the rings, e.g. to the cabin for
    furnishings; then the weight is spread evenly along x at the local radius.
    """
    s, ds = body.stations(n) if x_range_ft is None else _stations(*x_range_ft, n)
    r = body.radius_ft(s)
    share = r * ds if x_range_ft is None else ds
    w = weight_lb * share / share.sum()
    pos = np.asarray(body.nose_ft, float) + np.outer(s, [1.0, 0.0, 0.0])
    m2 = w[:, None, None] * (
        (ds**2 / 12.0)[:, None, None] * _outer(np.array([1.0, 0.0, 0.0]))
        + (r**2 / 2.0)[:, None, None] * np.diag([0.0, 1.0, 1.0])
    )
    return Pieces(w, pos, m2)


def _stations(start: float, end: float, n: int):
    edges = np.linspace(start, end, n + 1)
    return 0.5 * (edges[1:] + edges[:-1]), np.diff(edges)


# ---------------------------------------------------------------------------------------
# Raymer's general-aviation group weights (lb). Symbols as Raymer's: Nz ultimate load factor,
# Wdg design gross weight (lb), q cruise dynamic pressure (psf), areas ft², lengths ft.


def _cos(deg: float) -> float:
    return math.cos(math.radians(deg))


def wing_weight_lb(p: Planform, wdg, nz, q_psf, fuel_in_wing_lb) -> float:
    """Raymer Eq. 15.46, with the quarter-chord sweep and the root-to-tip mean t/c."""
    c = _cos(p.sweep_deg(0.25))
    tc = float(p.thickness_ratio(0.5))
    return (
        0.036
        * p.area_ft2**0.758
        * fuel_in_wing_lb**0.0035
        * (p.aspect_ratio / c**2) ** 0.6
        * q_psf**0.006
        * p.taper_ratio**0.04
        * (100 * tc / c) ** -0.3
        * (nz * wdg) ** 0.49
    )


def htail_weight_lb(p: Planform, wdg, nz, q_psf) -> float:
    """Raymer Eq. 15.47."""
    c = _cos(p.sweep_deg(0.25))
    tc = float(p.thickness_ratio(0.5))
    return (
        0.016
        * (nz * wdg) ** 0.414
        * q_psf**0.168
        * p.area_ft2**0.896
        * (100 * tc / c) ** -0.12
        * (p.aspect_ratio / c**2) ** 0.043
        * p.taper_ratio**-0.02
    )


def vtail_weight_lb(p: Planform, wdg, nz, q_psf, ht_over_hv: float) -> float:
    """Raymer Eq. 15.48; ``ht_over_hv`` = 1 for a T-tail, 0 for a conventional tail."""
    c = _cos(p.sweep_deg(0.25))
    tc = float(p.thickness_ratio(0.5))
    return (
        0.073
        * (1 + 0.2 * ht_over_hv)
        * (nz * wdg) ** 0.376
        * q_psf**0.122
        * p.area_ft2**0.873
        * (100 * tc / c) ** -0.49
        * (p.aspect_ratio / c**2) ** 0.357
        * p.taper_ratio**0.039
    )


def fuselage_weight_lb(f: Body, wdg, nz, q_psf, tail_arm_ft, pressurized_ft3, delta_p_psi) -> float:
    """Raymer Eq. 15.49 plus the pressurization weight 11.9 (V_pr P_delta)^0.271."""
    w_press = 11.9 * (pressurized_ft3 * delta_p_psi) ** 0.271
    return (
        0.052
        * f.wetted_area_ft2**1.086
        * (nz * wdg) ** 0.177
        * tail_arm_ft**-0.051
        * f.fineness_ratio**-0.072
        * q_psf**0.241
        + w_press
    )


def main_gear_weight_lb(nl, wl, length_in) -> float:
    """Raymer Eq. 15.50 (both main legs)."""
    return 0.095 * (nl * wl) ** 0.768 * (length_in / FT_TO_IN) ** 0.409


def nose_gear_weight_lb(nl, wl, length_in) -> float:
    """Raymer Eq. 15.51."""
    return 0.125 * (nl * wl) ** 0.566 * (length_in / FT_TO_IN) ** 0.845


def installed_engines_weight_lb(engine_lb, n_engines) -> float:
    """Raymer Eq. 15.52 (engine, mounts, cowls, starter, controls)."""
    return 2.575 * engine_lb**0.922 * n_engines


def fuel_system_weight_lb(total_gal, integral_gal, n_tanks, n_engines) -> float:
    """Raymer Eq. 15.53."""
    return (
        2.49
        * total_gal**0.726
        * (1.0 / (1.0 + integral_gal / total_gal)) ** 0.363
        * n_tanks**0.242
        * n_engines**0.157
    )


def flight_controls_weight_lb(fuselage_length_ft, span_ft, wdg, nz) -> float:
    """Raymer Eq. 15.54."""
    return 0.053 * fuselage_length_ft**1.536 * span_ft**0.371 * (nz * wdg * 1e-4) ** 0.80


def hydraulics_weight_lb(wdg, max_mach, kh=0.05) -> float:
    """Raymer Eq. 15.55 (``kh`` 0.05 for low-subsonic with hydraulic brakes and retraction)."""
    return kh * wdg**0.8 * max_mach**0.5


def avionics_weight_lb(uninstalled_lb) -> float:
    """Raymer Eq. 15.57 (installed)."""
    return 2.117 * uninstalled_lb**0.933


def electrical_weight_lb(fuel_system_lb, avionics_lb) -> float:
    """Raymer Eq. 15.56."""
    return 12.57 * (fuel_system_lb + avionics_lb) ** 0.51


def air_conditioning_weight_lb(wdg, n_people, avionics_lb, max_mach) -> float:
    """Raymer Eq. 15.58 (air conditioning and anti-icing)."""
    return 0.265 * wdg**0.52 * n_people**0.68 * avionics_lb**0.17 * max_mach**0.08


def furnishings_weight_lb(wdg) -> float:
    """Raymer Eq. 15.59."""
    return 0.0582 * wdg - 65.0


# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class MassProperties:
    """Whole-aircraft mass properties at the study's loading.

    ``groups`` maps each group name to (weight lb, CG x, y, z ft in geometry axes);
    ``empty`` and ``loading`` are the discretized pieces of the empty aircraft and of the
    useful load (crew, payload, fuel), so the JSBSim stage can place them as it needs.
    """

    weight_lb: float
    cg_ft: np.ndarray
    ixx_slugft2: float
    iyy_slugft2: float
    izz_slugft2: float
    ixz_slugft2: float
    groups: dict[str, tuple[float, float, float, float]]
    empty: Pieces
    loading: Pieces

    @property
    def empty_weight_lb(self) -> float:
        return self.empty.total_lb


def _group_weights_lb(geometry: AircraftGeometry, aircraft: dict) -> dict[str, float]:
    """Each empty-weight group's weight (lb) from the sizing inputs, at the design cruise
    dynamic pressure."""
    m = aircraft["mass"]
    wdg = aircraft["max_takeoff_weight_lb"]
    nz = m["ultimate_load_factor"]
    rho = isa(m["design_cruise_altitude_ft"]).density_slug_ft3
    q = 0.5 * rho * (m["design_cruise_speed_ktas"] * KT_TO_FPS) ** 2
    wing, htail, vtail, fus = geometry.wing, geometry.htail, geometry.vtail, geometry.fuselage
    tail_arm = htail.mac_quarter_chord_ft[0] - wing.mac_quarter_chord_ft[0]
    n_engines = aircraft["engines"]["count"]
    fuel_gal = m["fuel_capacity_lb"] / m["fuel_density_lb_gal"]

    w_fuel_sys = fuel_system_weight_lb(
        fuel_gal, m["integral_fuel_fraction"] * fuel_gal, m["fuel_tanks"], n_engines
    )
    w_avionics = avionics_weight_lb(m["uninstalled_avionics_lb"])
    return {
        "wing": wing_weight_lb(wing, wdg, nz, q, m["fuel_capacity_lb"]),
        "htail": htail_weight_lb(htail, wdg, nz, q),
        "vtail": vtail_weight_lb(vtail, wdg, nz, q, ht_over_hv=1.0),
        "fuselage": fuselage_weight_lb(
            fus,
            wdg,
            nz,
            q,
            tail_arm,
            m["pressurized_volume_ft3"],
            m["cabin_pressure_differential_psi"],
        ),
        "main_gear": main_gear_weight_lb(m["landing_load_factor"], wdg, m["main_gear_length_in"]),
        "nose_gear": nose_gear_weight_lb(m["landing_load_factor"], wdg, m["nose_gear_length_in"]),
        "engines": installed_engines_weight_lb(m["engine_dry_weight_lb"], n_engines),
        "fuel_system": w_fuel_sys,
        "flight_controls": flight_controls_weight_lb(fus.length_ft, wing.span_ft, wdg, nz),
        "hydraulics": hydraulics_weight_lb(wdg, m["max_mach"]),
        "avionics": w_avionics,
        "electrical": electrical_weight_lb(w_fuel_sys, w_avionics),
        "air_conditioning": air_conditioning_weight_lb(
            wdg, m["loading"]["people"], w_avionics, m["max_mach"]
        ),
        "furnishings": furnishings_weight_lb(wdg),
    }


def _nacelle_pieces(geometry: AircraftGeometry, m: dict, weights_lb: dict) -> tuple[Pieces, Pieces]:
    """The engines (a cylinder each) and the main gear (a point each), half of each group
    in either nacelle."""
    nacelle_x = geometry.nacelles[0].nose_ft[0]
    engine_y = geometry.nacelles[1].nose_ft[1]
    nacelle_z = geometry.nacelles[0].nose_ft[2]
    engine_parts, gear_parts = [], []
    for sign in (-1.0, 1.0):
        engine_parts.append(
            cylinder(
                0.5 * weights_lb["engines"],
                (nacelle_x + m["engine_cg_aft_of_propeller_ft"], sign * engine_y, nacelle_z),
                m["engine_length_ft"],
                m["engine_radius_ft"],
            )
        )
        gear_parts.append(
            point(
                0.5 * weights_lb["main_gear"],
                (nacelle_x + m["main_gear_aft_of_propeller_ft"], sign * engine_y, nacelle_z),
            )
        )
    return Pieces.concat(engine_parts), Pieces.concat(gear_parts)


def _empty_pieces(geometry: AircraftGeometry, m: dict, weights_lb: dict) -> dict[str, Pieces]:
    """Where each empty-weight group's weight lies: strips, shells, rods and points."""
    wing, htail, vtail, fus = geometry.wing, geometry.htail, geometry.vtail, geometry.fuselage
    cabin = tuple(m["cabin_x_ft"])
    engines, main_gear = _nacelle_pieces(geometry, m, weights_lb)
    return {
        "wing": planform_strips(wing, weights_lb["wing"], 40),
        "htail": planform_strips(htail, weights_lb["htail"], 16),
        "vtail": planform_strips(vtail, weights_lb["vtail"], 16),
        "fuselage": body_shell(fus, weights_lb["fuselage"], 60),
        "main_gear": main_gear,
        "nose_gear": point(weights_lb["nose_gear"], (m["nose_gear_x_ft"], 0.0, -1.5)),
        "engines": engines,
        "fuel_system": planform_strips(
            wing, weights_lb["fuel_system"], 20, 0.35, tuple(m["wing_tank_span_fraction"])
        ),
        # flight controls run from the cockpit to the tail surfaces
        "flight_controls": rod(
            weights_lb["flight_controls"],
            (cabin[0], 0, 0),
            (vtail.root_le_ft[0], 0, vtail.root_le_ft[2]),
            20,
        ),
        "hydraulics": point(weights_lb["hydraulics"], (wing.mac_quarter_chord_ft[0], 0.0, -1.0)),
        "avionics": point(weights_lb["avionics"], (m["avionics_x_ft"], 0.0, 0.0)),
        "electrical": rod(
            weights_lb["electrical"], (m["avionics_x_ft"], 0, 0), (cabin[1], 0, 0), 20
        ),
        "air_conditioning": rod(
            weights_lb["air_conditioning"], (cabin[0], 0, -1.0), (cabin[1], 0, -1.0), 10
        ),
        "furnishings": body_shell(fus, weights_lb["furnishings"], 20, cabin),
    }


def _loading_pieces(geometry: AircraftGeometry, m: dict) -> dict[str, Pieces]:
    """The configured loading: crew, payload along the cabin and fuel in the wing tanks."""
    load, cabin = m["loading"], tuple(m["cabin_x_ft"])
    return {
        "crew": point(load["crew_lb"], (load["crew_x_ft"], 0.0, 0.0)),
        "payload": rod(load["payload_lb"], (cabin[0] + 2.0, 0, 0), (cabin[1], 0, 0), 10),
        "fuel": planform_strips(
            geometry.wing, load["fuel_lb"], 20, 0.35, tuple(m["wing_tank_span_fraction"])
        ),
    }


def mass_properties(geometry: AircraftGeometry, aircraft: dict) -> MassProperties:
    """Group weights, CG and inertias of one geometry at the configured loading.

    Parameters
    ----------
    geometry : AircraftGeometry
    aircraft : dict
        The config's ``aircraft`` section; its ``mass`` subsection holds the sizing
        inputs, item positions and the loading.
    """
    m = aircraft["mass"]
    pieces = _empty_pieces(geometry, m, _group_weights_lb(geometry, aircraft))
    empty = Pieces.concat(list(pieces.values()))
    loading_parts = _loading_pieces(geometry, m)
    loading = Pieces.concat(list(loading_parts.values()))
    whole = Pieces.concat([empty, loading])
    cg = whole.cg_ft
    inertia = whole.inertia_slugft2(cg)
    groups = {
        name: (p.total_lb, *map(float, p.cg_ft)) for name, p in {**pieces, **loading_parts}.items()
    }
    return MassProperties(
        weight_lb=whole.total_lb,
        cg_ft=cg,
        ixx_slugft2=float(inertia[0, 0]),
        iyy_slugft2=float(inertia[1, 1]),
        izz_slugft2=float(inertia[2, 2]),
        # the tensor's off-diagonal is -∫xz dm; report the product +∫xz dm
        ixz_slugft2=float(-inertia[0, 2]),
        groups=groups,
        empty=empty,
        loading=loading,
    )


#: Columns of the mass-groups table (``results/aero/<geometry>/mass.parquet``).
GROUP_COLUMNS = ("group", "weight_lb", "x_ft", "y_ft", "z_ft")


def groups_table(groups: dict[str, tuple[float, float, float, float]]):
    """`MassProperties.groups` as the mass-groups table, a row per group."""
    import pandas as pd

    return pd.DataFrame(
        [(name, *values) for name, values in groups.items()], columns=list(GROUP_COLUMNS)
    )


def groups_from_table(table) -> dict[str, tuple[float, float, float, float]]:
    """The inverse of `groups_table`."""
    return {row.group: (row.weight_lb, row.x_ft, row.y_ft, row.z_ft) for row in table.itertuples()}
