"""Aircraft geometry: the King Air baseline and the study's perturbed geometries.

Units: lengths ft, areas ft², angles deg. Axes: x aft from the fuselage nose, y right,
z up, origin on the fuselage centre line at the nose (AVL's geometry axes, so the lattice
and the ``.avl`` file use these coordinates directly).

What each design variable moves, and what it holds fixed (docs/method.md#design-variables):

``wing_area``
    Wing reference area at fixed span and taper: both chords scale, the root quarter-chord
    point stays where the wing is attached.
``wing_span``
    Span at fixed area and taper: the chords scale by the inverse of the span change.
``wing_sweep``
    Quarter-chord sweep (the chord fraction is ``wing.sweep_chord_fraction``) at fixed area,
    span and taper, rotating about the root quarter-chord point.
``htail_area``, ``htail_span``
    As for the wing: area at fixed span and taper, span at fixed area and taper.
``vtail_area``
    The fin's one-sided planform area is ``vertical_tail.planform_area_per_design_area``
    times the design variable (the paper's 116.8 ft² is read as both sides, see
    docs/calibration.md), at fixed height and taper; the fin root leading edge stays put.
``vtail_height``
    Fin height at fixed planform area and taper. The horizontal tail sits on the fin tip
    (T-tail), so it rises and moves aft with the fin's swept leading edge.
``engine_y``
    Spanwise position of both engines, nacelles and propellers (symmetric).
``aileron_chord``, ``elevator_chord``, ``rudder_chord``
    Control-surface chord fraction: the hinge line moves, the surface planform does not.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from msda.aircraft.airfoils import naca5_camber, thickness_ratio
from msda.aircraft.surfaces import Camber, Configuration, Control, Section, Surface
from msda.units import FT_TO_IN


@dataclass(frozen=True)
class ControlSurface:
    """A control surface on a planform: spanwise extent and chord fraction.

    ``eta`` is the spanwise fraction of the planform's semispan (or the fin's height).
    ``sign_duplicate`` is AVL's SgnDup: -1 deflects the mirrored side the opposite way.
    """

    name: str
    eta_start: float
    eta_end: float
    chord_fraction: float
    sign_duplicate: float = 1.0


@dataclass(frozen=True)
class Planform:
    """A straight-tapered lifting surface.

    For a symmetric surface ``span_ft`` is tip to tip and the geometry describes the right
    half from the centre line; for the fin (``vertical``) it is the height from the root.

    Attributes
    ----------
    root_le_ft : tuple of float
        Leading edge of the root chord (x, y, z).
    le_sweep_deg, dihedral_deg : float
        Leading-edge sweep and dihedral (for the fin, dihedral is ignored).
    root_incidence_deg, tip_incidence_deg : float
        Section incidence, linear in span (twist = tip - root).
    root_airfoil, tip_airfoil : str
        NACA designations; thickness and camber interpolate between them.
    """

    name: str
    span_ft: float
    root_chord_ft: float
    tip_chord_ft: float
    root_le_ft: tuple[float, float, float]
    le_sweep_deg: float
    dihedral_deg: float
    root_incidence_deg: float
    tip_incidence_deg: float
    root_airfoil: str
    tip_airfoil: str
    vertical: bool = False
    controls: tuple[ControlSurface, ...] = ()

    @property
    def semispan_ft(self) -> float:
        """Root-to-tip length: half the span, or the fin height."""
        return self.span_ft if self.vertical else 0.5 * self.span_ft

    @property
    def taper_ratio(self) -> float:
        return self.tip_chord_ft / self.root_chord_ft

    @property
    def area_ft2(self) -> float:
        """Planform area (both halves of a symmetric surface; one side of the fin)."""
        area = self.semispan_ft * 0.5 * (self.root_chord_ft + self.tip_chord_ft)
        return area if self.vertical else 2.0 * area

    @property
    def aspect_ratio(self) -> float:
        """``b^2/S``; for the fin, ``h^2/S`` (geometric, without end-plate effect)."""
        return self.span_ft**2 / self.area_ft2

    @property
    def mac_ft(self) -> float:
        """Mean aerodynamic chord of the trapezoid."""
        lam = self.taper_ratio
        return 2.0 / 3.0 * self.root_chord_ft * (1 + lam + lam**2) / (1 + lam)

    @property
    def mac_eta(self) -> float:
        """Spanwise fraction of the semispan at which the MAC lies."""
        lam = self.taper_ratio
        return (1 + 2 * lam) / (3 * (1 + lam))

    def chord_ft(self, eta: np.ndarray | float) -> np.ndarray | float:
        """Chord at spanwise fraction ``eta``."""
        return self.root_chord_ft + (self.tip_chord_ft - self.root_chord_ft) * np.asarray(eta)

    def leading_edge_ft(self, eta: np.ndarray | float) -> np.ndarray:
        """Leading-edge point(s) (x, y, z) at spanwise fraction ``eta``, shape (..., 3)."""
        s = np.asarray(eta, dtype=float)[..., None] * self.semispan_ft
        x0, y0, z0 = self.root_le_ft
        sweep = math.tan(math.radians(self.le_sweep_deg))
        if self.vertical:
            return np.concatenate([x0 + s * sweep, np.full_like(s, y0), z0 + s], axis=-1)
        # span and sweep are projected on the x-y plane, as AVL's Bref and section y
        dihedral = math.tan(math.radians(self.dihedral_deg))
        return np.concatenate([x0 + s * sweep, y0 + s, z0 + s * dihedral], axis=-1)

    def incidence_deg(self, eta: float) -> float:
        return self.root_incidence_deg + (self.tip_incidence_deg - self.root_incidence_deg) * eta

    def thickness_ratio(self, eta: np.ndarray | float) -> np.ndarray | float:
        """Thickness over chord, linear from the root to the tip section."""
        t_root, t_tip = thickness_ratio(self.root_airfoil), thickness_ratio(self.tip_airfoil)
        return t_root + (t_tip - t_root) * np.asarray(eta)

    def sweep_deg(self, chord_fraction: float) -> float:
        """Sweep of the line at ``chord_fraction`` of the local chord."""
        dx = (self.root_chord_ft - self.tip_chord_ft) * chord_fraction
        return math.degrees(
            math.atan(math.tan(math.radians(self.le_sweep_deg)) - dx / self.semispan_ft)
        )

    @property
    def mac_quarter_chord_ft(self) -> np.ndarray:
        """The quarter-chord point of the MAC (x, y, z)."""
        point = self.leading_edge_ft(self.mac_eta)
        point[0] += 0.25 * self.mac_ft
        return point


@dataclass(frozen=True)
class Body:
    """An axisymmetric body: fuselage or nacelle, with ogive-like nose and tail cone.

    Radius grows as ``sqrt`` of the distance over the nose, stays constant, then tapers
    linearly to ``tail_radius_ft`` over the tail cone.
    """

    name: str
    nose_ft: tuple[float, float, float]
    length_ft: float
    diameter_ft: float
    nose_length_ft: float
    tail_length_ft: float
    tail_radius_ft: float = 0.0

    def radius_ft(self, s_ft: np.ndarray) -> np.ndarray:
        """Radius at distance ``s_ft`` aft of the nose."""
        s = np.asarray(s_ft, dtype=float)
        r_max = 0.5 * self.diameter_ft
        nose = r_max * np.sqrt(np.clip(s / self.nose_length_ft, 0.0, 1.0))
        tail_start = self.length_ft - self.tail_length_ft
        frac = np.clip((s - tail_start) / self.tail_length_ft, 0.0, 1.0)
        tail = r_max + (self.tail_radius_ft - r_max) * frac
        return np.where(s < self.nose_length_ft, nose, np.where(s > tail_start, tail, r_max))

    def stations(self, n: int) -> tuple[np.ndarray, np.ndarray]:
        """Midpoints ``s`` (ft aft of the nose) and lengths ``ds`` of ``n`` equal slices."""
        edges = np.linspace(0.0, self.length_ft, n + 1)
        return 0.5 * (edges[1:] + edges[:-1]), np.diff(edges)

    @property
    def volume_ft3(self) -> float:
        s, ds = self.stations(400)
        return float(np.sum(np.pi * self.radius_ft(s) ** 2 * ds))

    @property
    def wetted_area_ft2(self) -> float:
        s, ds = self.stations(400)
        r = self.radius_ft(s)
        slope = np.gradient(r, s)
        return float(np.sum(2 * np.pi * r * np.sqrt(1 + slope**2) * ds))

    @property
    def fineness_ratio(self) -> float:
        return self.length_ft / self.diameter_ft


@dataclass(frozen=True)
class Propulsor:
    """One engine with its propeller: hub position and propeller disk."""

    name: str
    hub_ft: tuple[float, float, float]
    propeller_diameter_ft: float
    side: str  # "left" or "right"


@dataclass(frozen=True)
class AircraftGeometry:
    """The whole aircraft's external geometry, in the units and axes of this module."""

    name: str
    wing: Planform
    htail: Planform
    vtail: Planform
    fuselage: Body
    nacelles: tuple[Body, Body]
    propulsors: tuple[Propulsor, Propulsor]

    @property
    def reference(self) -> dict[str, float]:
        """Reference area, chord and span for every coefficient: the wing's."""
        return {
            "sref_ft2": self.wing.area_ft2,
            "cref_ft": self.wing.mac_ft,
            "bref_ft": self.wing.span_ft,
        }


def _trapezoid_chords(area_ft2: float, span_ft: float, taper: float, both_sides: bool):
    """Root and tip chords of a trapezoid with the given area, span (or height) and taper."""
    semi = 0.5 * span_ft if both_sides else span_ft
    one_side = 0.5 * area_ft2 if both_sides else area_ft2
    root = 2.0 * one_side / (semi * (1.0 + taper))
    return root, root * taper


def _le_sweep_deg(quarter_sweep_deg, chord_fraction, root, tip, semi):
    """Leading-edge sweep that gives ``quarter_sweep_deg`` at ``chord_fraction``."""
    return math.degrees(
        math.atan(math.tan(math.radians(quarter_sweep_deg)) + chord_fraction * (root - tip) / semi)
    )


def _wing(w: dict, design: dict[str, float]) -> Planform:
    """The wing at ``design``: area, span and sweep, with its aileron."""
    if w["airfoil_root"][:3] != w["airfoil_tip"][:3]:
        raise ValueError(
            f"aircraft.wing: root {w['airfoil_root']} and tip {w['airfoil_tip']} sections must "
            "share a mean line (the first three digits); only thickness may vary"
        )
    root, tip = _trapezoid_chords(design["wing_area"], design["wing_span"], w["taper_ratio"], True)
    semi = 0.5 * design["wing_span"]
    frac = w["sweep_chord_fraction"]
    le_sweep = _le_sweep_deg(design["wing_sweep"], frac, root, tip, semi)
    # the wing turns and scales about its root point at the sweep chord fraction
    x_root_le = w["root_ref_x_ft"] - frac * root
    aileron = ControlSurface(
        "aileron", *w["aileron_span_fraction"], design["aileron_chord"], sign_duplicate=-1.0
    )
    return Planform(
        "wing",
        design["wing_span"],
        root,
        tip,
        (x_root_le, 0.0, w["root_z_ft"]),
        le_sweep,
        w["dihedral_deg"],
        w["root_incidence_deg"],
        w["tip_incidence_deg"],
        w["airfoil_root"],
        w["airfoil_tip"],
        controls=(aileron,),
    )


def _vertical_tail(v: dict, design: dict[str, float]) -> Planform:
    """The fin at ``design``: area and height, with its rudder."""
    v_area = v["planform_area_per_design_area"] * design["vtail_area"]
    v_root, v_tip = _trapezoid_chords(v_area, design["vtail_height"], v["taper_ratio"], False)
    rudder = ControlSurface("rudder", 0.0, 1.0, design["rudder_chord"])
    return Planform(
        "vtail",
        design["vtail_height"],
        v_root,
        v_tip,
        (v["root_le_x_ft"], 0.0, v["root_z_ft"]),
        v["le_sweep_deg"],
        0.0,
        0.0,
        0.0,
        v["airfoil"],
        v["airfoil"],
        vertical=True,
        controls=(rudder,),
    )


def _horizontal_tail(h: dict, design: dict[str, float], vtail: Planform) -> Planform:
    """The T-tail at ``design``: area and span, with its elevator, on top of ``vtail``."""
    h_root, h_tip = _trapezoid_chords(
        design["htail_area"], design["htail_span"], h["taper_ratio"], True
    )
    fin_tip = vtail.leading_edge_ft(1.0)
    elevator = ControlSurface("elevator", 0.0, 1.0, design["elevator_chord"])
    return Planform(
        "htail",
        design["htail_span"],
        h_root,
        h_tip,
        (fin_tip[0] + h["root_le_offset_x_ft"], 0.0, fin_tip[2]),
        h["le_sweep_deg"],
        h["dihedral_deg"],
        h["incidence_deg"],
        h["incidence_deg"],
        h["airfoil"],
        h["airfoil"],
        controls=(elevator,),
    )


def _fuselage(f: dict) -> Body:
    return Body(
        "fuselage",
        (0.0, 0.0, 0.0),
        f["length_ft"],
        f["diameter_ft"],
        f["nose_length_ft"],
        f["tail_length_ft"],
        f["tail_radius_ft"],
    )


def _engines(
    aircraft: dict, design: dict[str, float], wing: Planform
) -> tuple[tuple[Body, ...], tuple[Propulsor, ...]]:
    """The nacelles and propulsors, left then right, at ``design``'s spanwise station."""
    n = aircraft["nacelles"]
    e = aircraft["engines"]
    y = design["engine_y"]
    # the engines hang on the wing: the propeller plane keeps its distance ahead of the LE
    x_prop = (
        float(wing.leading_edge_ft(y / wing.semispan_ft)[0]) - n["propeller_ahead_of_wing_le_ft"]
    )
    nacelles = tuple(
        Body(
            f"nacelle_{side}",
            (x_prop, sign * y, n["z_ft"]),
            n["length_ft"],
            n["diameter_ft"],
            n["nose_length_ft"],
            n["tail_length_ft"],
        )
        for side, sign in (("left", -1.0), ("right", 1.0))
    )
    propulsors = tuple(
        Propulsor(
            f"engine_{side}",
            (x_prop, sign * y, n["z_ft"]),
            e["propeller_diameter_in"] / FT_TO_IN,
            side,
        )
        for side, sign in (("left", -1.0), ("right", 1.0))
    )
    return nacelles, propulsors


def build(aircraft: dict, design: dict[str, float]) -> AircraftGeometry:
    """The aircraft at one design point.

    Parameters
    ----------
    aircraft : dict
        The config's ``aircraft`` section (fixed geometry).
    design : dict
        Design-variable values in config units (`msda.config.Study.design_point`).
    """
    wing = _wing(aircraft["wing"], design)
    vtail = _vertical_tail(aircraft["vertical_tail"], design)
    htail = _horizontal_tail(aircraft["horizontal_tail"], design, vtail)
    nacelles, propulsors = _engines(aircraft, design, wing)
    return AircraftGeometry(
        aircraft["name"], wing, htail, vtail, _fuselage(aircraft["fuselage"]), nacelles, propulsors
    )


def lattice_configuration(
    geometry: AircraftGeometry,
    lattice: dict,
    lift_slope_factor: dict[str, float],
    ref_ft: tuple[float, float, float],
    mach: float = 0.0,
    surfaces: tuple[str, ...] = ("wing", "htail", "vtail"),
) -> Configuration:
    """The lifting surfaces as an AVL configuration (no bodies: those are added by
    `msda.aircraft.aero`).

    Parameters
    ----------
    geometry : AircraftGeometry
    lattice : dict
        The config's ``lattice`` section: per surface ``nchord``, ``nspan`` and ``sspace``,
        and the ``components`` grouping (surfaces in one group share an AVL COMPONENT).
    lift_slope_factor : dict
        Section lift slope over 2 pi per surface (AVL's CLAF).
    ref_ft : tuple of float
        Moment reference point (the CG from the mass model).
    surfaces : tuple of str
        Which planforms to include (the aero stage also solves the tail alone).
    """
    component_of = {name: i + 1 for i, group in enumerate(lattice["components"]) for name in group}
    planforms = {p.name: p for p in (geometry.wing, geometry.htail, geometry.vtail)}
    surfaces = tuple(
        _surface(planforms[name], lattice[name], component_of[name], lift_slope_factor[name])
        for name in surfaces
    )
    return Configuration(
        title=geometry.name,
        mach=mach,
        sref=geometry.wing.area_ft2,
        cref=geometry.wing.mac_ft,
        bref=geometry.wing.span_ft,
        xref=ref_ft[0],
        yref=ref_ft[1],
        zref=ref_ft[2],
        surfaces=surfaces,
    )


def _camber(designation: str) -> Camber | None:
    """Camber line for the lattice: five-digit sections cambered, symmetric ones none.

    Root and tip sections share one mean line (checked in `build`); only thickness varies.
    """
    if len(designation) == 5:
        return naca5_camber(designation)
    if designation[:2] == "00":
        return None
    raise ValueError(f"airfoil {designation!r}: only NACA 00xx and five-digit sections are built")


def _surface(p: Planform, spacing: dict, component: int, claf: float) -> Surface:
    """One planform as an AVL surface, with sections at the control-surface edges."""
    etas = sorted({0.0, 1.0, *(e for c in p.controls for e in (c.eta_start, c.eta_end))})
    camber = _camber(p.root_airfoil)
    sections = []
    for eta in etas:
        controls = tuple(
            Control(c.name, 1.0, 1.0 - c.chord_fraction, (0.0, 0.0, 0.0), c.sign_duplicate)
            for c in p.controls
            if c.eta_start <= eta <= c.eta_end
        )
        le = p.leading_edge_ft(eta)
        sections.append(
            Section(
                xle=float(le[0]),
                yle=float(le[1]),
                zle=float(le[2]),
                chord=float(p.chord_ft(eta)),
                incidence_deg=p.incidence_deg(eta),
                camber=camber,
                claf=claf,
                controls=controls,
            )
        )
    return Surface(
        name=p.name,
        sections=tuple(sections),
        nchord=spacing["nchord"],
        cspace=1.0,
        nspan=spacing["nspan"],
        sspace=spacing["sspace"],
        component=component,
        yduplicate=None if p.vertical else 0.0,
    )
