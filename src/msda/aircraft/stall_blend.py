"""Lift and drag through stall: attached flow blended into flat-plate flow.

``CL = (1 - s) (CL0 + CLa a) + s CD_max sin(a) cos(a)`` and
``CD = (1 - s) (CD0 + k CL_lin^2) + s (CD0 + CD_max sin^2(a))``, with ``s`` Beard and McLain's
sigmoid (R. W. Beard, T. W. McLain, "Small Unmanned Aircraft", Princeton, 2012, §4.4), 0 in
the attached range and 1 past ``+-alpha0``; ``CD_max`` is the flat plate's normal-force
coefficient (Viterna and Corrigan's ``1.11 + 0.018 A``, `flat_plate_normal_force`). The
wing's polar (`msda.aircraft.aero`) fixes the sigmoid's centre so that the blended peak is
the wing's CLmax at a given sharpness; the fin's (`msda.aircraft.fin`) fixes centre and
sharpness together so that the peak has both its value and its angle.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.optimize import brentq

# Angles (deg) on which a blended peak is searched.
_FINE_DEG = np.linspace(0.0, 60.0, 6001)


def flat_plate_normal_force(aspect_ratio: float) -> float:
    """A flat plate's normal-force coefficient at 90 deg, ``1.11 + 0.018 A`` (Viterna and
    Corrigan, "Fixed pitch rotor performance of large horizontal axis wind turbines",
    NASA CP-2230, 1982)."""
    return 1.11 + 0.018 * aspect_ratio


def sigmoid(alpha_rad: np.ndarray, alpha0_rad: float, rate: float) -> np.ndarray:
    """Beard and McLain's blending function: 0 in the attached range, 1 past +-alpha0."""
    e1 = np.exp(np.clip(-rate * (alpha_rad - alpha0_rad), -50, 50))
    e2 = np.exp(np.clip(rate * (alpha_rad + alpha0_rad), -50, 50))
    return (1.0 + e1 + e2) / ((1.0 + e1) * (1.0 + e2))


def _curves(alpha_rad, cl0, cla, cd0, k_induced, cd_max, alpha0_rad, rate):
    s = sigmoid(alpha_rad, alpha0_rad, rate)
    lin = cl0 + cla * alpha_rad
    cl = (1 - s) * lin + s * cd_max * np.sin(alpha_rad) * np.cos(alpha_rad)
    cd = (1 - s) * (cd0 + k_induced * lin**2) + s * (cd0 + cd_max * np.sin(alpha_rad) ** 2)
    return cl, cd


def blend_centre_rad(cl0: float, cla: float, clmax: float, cd_max: float, rate: float) -> float:
    """The sigmoid centre at which the blended lift peaks at exactly ``clmax``.

    Raises
    ------
    ValueError
        If ``clmax`` lies at or below the flat plate's lift past stall (``CD_max / 2``):
        no blend then peaks there.
    """
    if not clmax > 0.5 * cd_max:
        raise ValueError(
            f"CLmax {clmax:.3f} lies below the flat-plate lift past stall, CD_max/2 = "
            f"{0.5 * cd_max:.3f}: the stall blend has no solution (look at aero.section_clmax, "
            "the lattice panelling and the wing's aspect ratio)"
        )
    fine = np.radians(_FINE_DEG)
    alpha_lin = (clmax - cl0) / cla
    return brentq(
        lambda a0: _curves(fine, cl0, cla, 0.0, 0.0, cd_max, a0, rate)[0].max() - clmax,
        0.5 * alpha_lin,
        alpha_lin + 0.5,
    )


def stall_curves(
    alpha_deg,
    cl0: float,
    cla: float,
    clmax: float,
    cd0: float,
    k_induced: float,
    cd_max: float,
    rate: float,
):
    """Lift and drag coefficients through stall, the sigmoid centred so that the blended
    maximum is ``clmax`` (see the module docstring).

    Returns
    -------
    cl, cd : numpy.ndarray
    alpha0_deg : float
    """
    a = np.radians(np.asarray(alpha_deg, dtype=float))
    alpha0 = blend_centre_rad(cl0, cla, clmax, cd_max, rate)
    cl, cd = _curves(a, cl0, cla, cd0, k_induced, cd_max, alpha0, rate)
    return cl, cd, math.degrees(alpha0)


def blend_for_peak(
    cla: float, clmax: float, alpha_clmax_deg: float, cd_max: float
) -> tuple[float, float]:
    """Centre (rad) and rate (1/rad) of the sigmoid that puts the peak of a symmetric
    section's blended lift (``CL0 = 0``) at ``clmax`` and at ``alpha_clmax_deg``.

    A sharper blend puts the peak nearer ``clmax / cla``, a gentler one later; the rate is
    the root of the peak angle's error between 5 and 500 per rad.
    """
    fine = np.radians(_FINE_DEG)

    def peak_deg(rate):
        a0 = blend_centre_rad(0.0, cla, clmax, cd_max, rate)
        return _FINE_DEG[np.argmax(_curves(fine, 0.0, cla, 0.0, 0.0, cd_max, a0, rate)[0])]

    if not math.degrees(clmax / cla) < alpha_clmax_deg < peak_deg(5.0):
        raise ValueError(
            f"a peak of {clmax} at {alpha_clmax_deg} deg cannot be reached by blending a slope "
            f"of {cla:.3f}/rad into a flat plate of {cd_max:.3f} (it must lie between "
            f"{math.degrees(clmax / cla):.1f} and {peak_deg(5.0):.1f} deg)"
        )
    rate = brentq(lambda r: peak_deg(r) - alpha_clmax_deg, 5.0, 500.0, xtol=1e-6)
    return blend_centre_rad(0.0, cla, clmax, cd_max, rate), rate
