"""The fin and its rudder at any sideslip: lift normal to the flow, induced and profile drag,
stall (docs/method.md#forces-at-large-sideslip).

The fin is a lifting surface in the body's x-y plane. In the flow's component in that plane
(the spanwise component is dropped, the independence principle) it meets the local angle

    theta_F = atan2((1 + sigma) sin(beta), cos(alpha) cos(beta)),  theta = theta_F + tau dr

where ``sigma`` is the sidewash gradient (`fuselage_sidewash`) and ``tau dr`` the rudder's
equivalent angle. Its lift is normal to the in-plane freestream and its drag along it,

    F_x = q_r (L sin(beta_g) - D cos(beta_g)),  F_y = -q_r (L cos(beta_g) + D sin(beta_g))

in body axes (x forward, y right), with ``beta_g = atan2(sin(beta), cos(alpha) cos(beta))``
the in-plane freestream angle and ``q_r = cos^2(alpha) cos^2(beta) + sin^2(beta)`` its share
of the dynamic pressure; so the lift gives no drag along the flight path, only the drag does.

- Lift ``L = k h(theta)``: ``h`` is the shape of the fin's lift curve, normalized to unit
  slope at zero, and ``k`` the lattice's strength, so that at small angles the side force is
  the lattice's fin side force exactly (``k`` from its slope in sideslip, ``tau`` from its
  rudder derivative, at every angle of attack). The shape is DATCOM's: Helmbold's slope
  (DATCOM §4.1.3.2) on the fin's effective aspect ratio with the T-tail's end plate
  (DATCOM §5.3.1.1), blended into the flat plate past stall (`msda.aircraft.stall_blend`) so that
  the peak has the value and the angle of DATCOM's low-aspect-ratio method (§4.1.3.4). The
  whole curve, stall and post-stall included, is scaled by the lattice's strength: the fin
  stalls at DATCOM's angle with the lattice's (and the paper's AVL's) lift.
- Drag ``D = (1 - s) K (k theta)^2 + k g(theta)``: the induced drag of the lattice's own fin
  (its drag along the flow in sideslip over its side force squared) plus Kroo's
  lift-dependent profile drag (`msda.aircraft.drag.KROO_VISCOUS_K`), faded out past stall by
  the blend ``s``, and the flat plate's ``s CN90 sin^2(theta)`` scaled as the lift is. The
  fin's zero-lift profile drag is the buildup's, in CD0.
- Moments: the fin's own part of the lift acts at the fin's centre of pressure, the rudder's
  part (the lift at ``theta`` less the lift at ``theta_F``) at the rudder's, both from the
  lattice's moments in sideslip and per rudder deflection (the T-tail's load induced by the
  fin is lumped into the fin's roll arm, so it stalls with the fin); the drag and the lift's
  forward part pitch about the fin's own centre of pressure.

Dropped: the fin's rate derivatives stay the linear ones (they do not stall); the centre of
pressure does not move aft past stall; the real King Air's dorsal fin, which delays the
stall, is not modelled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from msda.aircraft.drag import KROO_VISCOUS_K
from msda.aircraft.geometry import Body, Planform
from msda.aircraft.stall_blend import blend_for_peak, flat_plate_normal_force, sigmoid

# Stations over the fin's height for the sidewash average.
_SIDEWASH_STATIONS = 200
# Angle step (rad) of the central differences that give the lattice's slopes.
_SMALL_ANGLE_RAD = 1e-4


@dataclass(frozen=True)
class FinStall:
    """The fin's stall, the config's ``aero.fin`` (its comments give the sources).

    Attributes
    ----------
    effective_aspect_ratio_factor : float
        The effective over the geometric aspect ratio, end plate of the T-tail and body
        included (DATCOM §5.3.1.1).
    clmax : float
        Maximum lift coefficient on the fin's area (DATCOM §4.1.3.4, low aspect ratio).
    alpha_clmax_deg : float
        The local angle at which it is reached.
    """

    effective_aspect_ratio_factor: float
    clmax: float
    alpha_clmax_deg: float


def helmbold_lift_slope(
    aspect_ratio: float, half_chord_sweep_deg: float, mach: float, section_slope_factor: float
) -> float:
    """Lift-curve slope per rad (DATCOM §4.1.3.2, Helmbold-Diederich):
    ``2 pi A / (2 + sqrt(A^2 B^2 / kappa^2 (1 + tan^2(L_c/2) / B^2) + 4))``, ``B^2 = 1 - M^2``
    and ``kappa`` the section slope over 2 pi."""
    b2 = 1.0 - mach * mach
    tan2 = math.tan(math.radians(half_chord_sweep_deg)) ** 2
    root = math.sqrt(aspect_ratio**2 * b2 / section_slope_factor**2 * (1.0 + tan2 / b2) + 4.0)
    return 2.0 * math.pi * aspect_ratio / (2.0 + root)


def fuselage_sidewash(fin: Planform, fuselage: Body) -> float:
    """The sidewash gradient ``d sigma / d beta`` the fuselage's crossflow puts on the fin.

    Potential crossflow past the local fuselage section, a circle of radius ``r``, is
    ``V sin(beta) (1 + r^2/z^2)`` at height ``z`` above the body's axis (slender-body theory);
    averaged over the fin's height with the chord as weight, at the fin's quarter-chord line.
    DATCOM's empirical sidewash (§5.6.1.1) is fitted to conventional tails, whose fin sits on
    the fuselage; a T-tail's fin reaches far above the tail cone, where ``(r/z)^2`` is small.
    The wing's sidewash is the lattice's, already in its fin slope.
    """
    eta = (np.arange(_SIDEWASH_STATIONS) + 0.5) / _SIDEWASH_STATIONS
    chord = np.asarray(fin.chord_ft(eta))
    le = fin.leading_edge_ft(eta)
    x_quarter = le[:, 0] + 0.25 * chord
    radius = fuselage.radius_ft(x_quarter - fuselage.nose_ft[0])
    height = le[:, 2] - fuselage.nose_ft[2]
    ratio = np.clip(radius / height, 0.0, 1.0)
    return float(np.sum(chord * ratio**2) / np.sum(chord))


@dataclass(frozen=True)
class FinLiftCurve:
    """The shape of the fin's lift and post-stall drag against its local angle (rad).

    ``CL(theta) = (1 - s) a theta + s CN90 sin(theta) cos(theta)`` with the blend ``s`` of
    `msda.aircraft.stall_blend.sigmoid`, its centre and rate set so that the curve peaks at
    ``clmax`` at ``alpha_clmax``; ``a`` is Helmbold's slope and ``CN90`` the flat plate's
    normal force, both on the effective aspect ratio.
    """

    slope_per_rad: float
    cn90: float
    blend_centre_rad: float
    blend_rate_per_rad: float

    @classmethod
    def of(cls, fin: Planform, stall: FinStall, mach: float, section_slope_factor: float):
        aspect = stall.effective_aspect_ratio_factor * fin.aspect_ratio
        slope = helmbold_lift_slope(aspect, fin.sweep_deg(0.5), mach, section_slope_factor)
        cn90 = flat_plate_normal_force(aspect)
        centre, rate = blend_for_peak(slope, stall.clmax, stall.alpha_clmax_deg, cn90)
        return cls(slope, cn90, centre, rate)

    def blend(self, theta_rad):
        return sigmoid(theta_rad, self.blend_centre_rad, self.blend_rate_per_rad)

    def lift(self, theta_rad):
        s = self.blend(theta_rad)
        return (1 - s) * self.slope_per_rad * theta_rad + s * self.cn90 * np.sin(
            theta_rad
        ) * np.cos(theta_rad)

    def post_stall_drag(self, theta_rad):
        return self.blend(theta_rad) * self.cn90 * np.sin(theta_rad) ** 2

    @property
    def slope_at_zero(self) -> float:
        """The blended curve's own slope at zero (the blend is not exactly 0 there)."""
        return float(self.lift(np.array(_SMALL_ANGLE_RAD))) / _SMALL_ANGLE_RAD


@dataclass(frozen=True)
class FinLattice:
    """What the lattice says of the fin at one angle of attack (body axes about the CG,
    coefficients on the wing's area, moments over span or chord, per rad).

    Attributes
    ----------
    side_slope, rudder_slope : float
        The fin's side force per rad of sideslip and per rad of rudder, at small angles.
    roll_arm_ft, yaw_arm_ft : float
        Where the fin's side force acts for the roll and yaw moments: body z (down) and x
        (forward) from the CG, the T-tail's fin-induced load included.
    rudder_roll_arm_ft, rudder_yaw_arm_ft : float
        The same for the rudder's side force.
    pitch_arm_ft : float
        Body z of the fin's own centre of pressure, for the pitching moment of its x force.
    induced_drag_factor : float
        The lattice fin's drag along the flow over its side force squared.
    """

    side_slope: float
    rudder_slope: float
    roll_arm_ft: float
    yaw_arm_ft: float
    rudder_roll_arm_ft: float
    rudder_yaw_arm_ft: float
    pitch_arm_ft: float
    induced_drag_factor: float


def lattice_lift_slope(lattice: FinLattice, sidewash: float, alpha_deg: float) -> float:
    """``k``: the fin's lift per rad of its local angle, on the wing's area, that makes its
    side force at small angles the lattice's (``CY = -k (1 + sigma) cos(alpha) beta``)."""
    return -lattice.side_slope / ((1.0 + sidewash) * math.cos(math.radians(alpha_deg)))


def fin_loads(
    curve: FinLiftCurve,
    lattice: FinLattice,
    sidewash: float,
    profile_drag: float,
    fin_area_ratio: float,
    span_ft: float,
    chord_ft: float,
    alpha_deg: float,
    beta_deg,
    rudder_rad,
) -> np.ndarray:
    """Body-axis force and moment coefficients ``(CX, CY, CZ, Cl, Cm, Cn)`` of the fin with its
    rudder at one angle of attack, over the broadcast ``beta_deg`` and ``rudder_rad``
    (the last axis of the result holds the six), about the CG, on the wing's area, span and
    chord, in the module docstring's law.

    Parameters
    ----------
    curve, lattice : FinLiftCurve, FinLattice
    sidewash : float
        ``d sigma / d beta``.
    profile_drag : float
        The fin's zero-lift drag coefficient on the wing's area (the buildup's), for Kroo's
        lift-dependent part.
    fin_area_ratio : float
        The fin's area over the wing's.
    """
    a = math.radians(alpha_deg)
    b = np.radians(np.asarray(beta_deg, float))
    b, dr = np.broadcast_arrays(b, np.asarray(rudder_rad, float))
    ca, sb = math.cos(a), np.sin(b)
    u = ca * np.cos(b)
    q_ratio = u * u + sb * sb
    beta_g = np.arctan2(sb, u)
    k = lattice_lift_slope(lattice, sidewash, alpha_deg)
    tau = -lattice.rudder_slope / (k * ca * ca)
    shape = 1.0 / curve.slope_at_zero
    theta_fin = np.arctan2((1.0 + sidewash) * sb, u)
    theta = theta_fin + tau * dr
    lift = k * shape * curve.lift(theta)
    lift_fin = k * shape * curve.lift(theta_fin)
    lift_rudder = lift - lift_fin
    # Kroo: the lift-dependent profile drag on the fin's own area, written on the wing's
    k_drag = lattice.induced_drag_factor + KROO_VISCOUS_K * profile_drag / fin_area_ratio**2
    drag = (1.0 - curve.blend(theta)) * k_drag * (k * theta) ** 2 + k * shape * (
        curve.post_stall_drag(theta)
    )
    sg, cg = np.sin(beta_g), np.cos(beta_g)
    fx_fin = q_ratio * (lift_fin * sg - drag * cg)
    fy_fin = -q_ratio * (lift_fin * cg + drag * sg)
    fx_rudder = q_ratio * lift_rudder * sg
    fy_rudder = -q_ratio * lift_rudder * cg
    roll = -(lattice.roll_arm_ft * fy_fin + lattice.rudder_roll_arm_ft * fy_rudder) / span_ft
    yaw = (lattice.yaw_arm_ft * fy_fin + lattice.rudder_yaw_arm_ft * fy_rudder) / span_ft
    pitch = lattice.pitch_arm_ft * (fx_fin + fx_rudder) / chord_ft
    return np.stack(
        [fx_fin + fx_rudder, fy_fin + fy_rudder, np.zeros_like(roll), roll, pitch, yaw], axis=-1
    )


def stall_beta_deg(curve: FinLiftCurve, sidewash: float, alpha_deg: float) -> float:
    """The sideslip (deg) at which the fin, rudder neutral, reaches its peak lift at
    ``alpha_deg``: where ``theta_F`` is the curve's peak angle."""
    theta = np.radians(np.linspace(0.0, 60.0, 6001))
    peak = float(theta[np.argmax(curve.lift(theta))])
    # tan(theta_F) = (1 + sigma) tan(beta) / cos(alpha)
    return math.degrees(
        math.atan(math.tan(peak) * math.cos(math.radians(alpha_deg)) / (1 + sidewash))
    )
