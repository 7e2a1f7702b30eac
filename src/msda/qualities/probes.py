"""The flight model's own aerodynamics, probed in JSBSim: its coefficients in stability axes
and its derivatives about a trim, formed from JSBSim's body-axis forces and moments
independently of how the model declares its axes. They check the written aircraft against
the lattice it was built from (``tests/test_trim.py``)."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING

from msda.aircraft import properties as prop
from msda.flight.restart import body_state, set_initial_state, trim_state

if TYPE_CHECKING:
    from msda.flight.trim_result import Trim


def aero_coefficients(fdm) -> dict[str, float]:
    """JSBSim's aerodynamic force and moment coefficients in stability axes, formed here from
    its body-axis aero forces and moments (``forces/fb*-aero-lbs``, ``moments/*-aero-lbsft``,
    about the CG) and ``aero/alpha-rad``, independently of how the model declares its axes."""
    a = fdm[prop.ALPHA_RAD]
    ca, sa = math.cos(a), math.sin(a)
    qs = fdm[prop.QBAR_PSF] * fdm[prop.WING_AREA_FT2]
    b, c = fdm[prop.WING_SPAN_FT], fdm[prop.WING_CHORD_FT]
    x, y, z = (fdm[p] for p in prop.BODY_AERO_FORCES)
    roll, m, n = (fdm[p] for p in prop.AERO_MOMENTS)
    return {
        "CL": -(-x * sa + z * ca) / qs,
        "CD": -(x * ca + z * sa) / qs,
        "CY": y / qs,
        "Cl": (roll * ca + n * sa) / (qs * b),
        "Cm": m / (qs * c),
        "Cn": (-roll * sa + n * ca) / (qs * b),
    }


def stability_derivatives(
    fdm, trim_result: Trim, steps: dict[str, float] | None = None
) -> dict[str, float]:
    """The flight model's derivatives (per rad, stability axes) about a trim, by central
    differences on `aero_coefficients`, on an FDM put in that trim by
    `msda.flight.restart.apply_trim`.

    Perturbations: alpha and beta at constant airspeed; the stability-axis roll and yaw rates
    (body ``p, r`` rotated by alpha) and the pitch rate, made nondimensional with ``b/2V``
    and ``c/2V``; the three surface trims. The alpha-dot derivatives are set to zero while
    measuring (JSBSim's alpha-dot follows the accelerations each perturbation causes) and
    restored after; the FDM is put back to the trim's initial condition (run_ic).
    """
    h = {"alpha": 1e-3, "beta": 1e-3, "rate": 1e-3, "surface": 1e-3, **(steps or {})}
    f, t = fdm, trim_result
    saved_adot = {k: f[prop.derivative(k)] for k in ("CLadot", "Cmadot")}
    saved_trim = {s: f[prop.surface_trim(s)] for s in prop.SURFACES}
    for k in saved_adot:
        f[prop.derivative(k)] = 0.0
    vt = t.true_airspeed_fps
    alpha0, beta0 = math.radians(t.alpha_deg), math.radians(t.beta_deg)
    phi, theta = math.radians(t.phi_deg), math.radians(t.theta_deg)
    b, c = f[prop.WING_SPAN_FT], f[prop.WING_CHORD_FT]

    def at(alpha=alpha0, beta=beta0, dps=0.0, dq=0.0, drs=0.0, surface=None, dsurf=0.0):
        ca, sa = math.cos(alpha0), math.sin(alpha0)
        set_initial_state(
            f,
            body_state(
                t.condition.altitude_ft,
                vt,
                alpha,
                beta,
                phi,
                theta,
                t.p_rad_s + dps * ca - drs * sa,
                t.q_rad_s + dq,
                t.r_rad_s + dps * sa + drs * ca,
            ),
        )
        for s in prop.SURFACES:
            f[prop.surface_trim(s)] = saved_trim[s] + (dsurf if s == surface else 0.0)
        f.run_ic()
        return aero_coefficients(f)

    def central(lo, hi, step, keys, names):
        return {name: (hi[k] - lo[k]) / (2 * step) for k, name in zip(keys, names, strict=True)}

    out = {}
    ha = h["alpha"]
    out |= central(
        at(alpha=alpha0 - ha), at(alpha=alpha0 + ha), ha, ("CL", "CD", "Cm"), ("CLa", "CDa", "Cma")
    )
    hb = h["beta"]
    out |= central(
        at(beta=beta0 - hb), at(beta=beta0 + hb), hb, ("CY", "Cl", "Cn"), ("CYb", "Clb", "Cnb")
    )
    hr = h["rate"]
    p_hat, q_hat = hr * b / (2 * vt), hr * c / (2 * vt)
    out |= central(at(dps=-hr), at(dps=hr), p_hat, ("CY", "Cl", "Cn"), ("CYp", "Clp", "Cnp"))
    out |= central(at(drs=-hr), at(drs=hr), p_hat, ("CY", "Cl", "Cn"), ("CYr", "Clr", "Cnr"))
    out |= central(at(dq=-hr), at(dq=hr), q_hat, ("CL", "Cm"), ("CLq", "Cmq"))
    hs = h["surface"]
    out |= central(
        at(surface="elevator", dsurf=-hs),
        at(surface="elevator", dsurf=hs),
        hs,
        ("CL", "Cm"),
        ("CLde", "Cmde"),
    )
    out |= central(
        at(surface="aileron", dsurf=-hs),
        at(surface="aileron", dsurf=hs),
        hs,
        ("CY", "Cl", "Cn"),
        ("CYda", "Clda", "Cnda"),
    )
    out |= central(
        at(surface="rudder", dsurf=-hs),
        at(surface="rudder", dsurf=hs),
        hs,
        ("CY", "Cl", "Cn"),
        ("CYdr", "Cldr", "Cndr"),
    )
    out["alpha_deg"] = math.degrees(alpha0)
    for k, v in saved_adot.items():
        f[prop.derivative(k)] = v
    for s, v in saved_trim.items():
        f[prop.surface_trim(s)] = v
    set_initial_state(f, trim_state(t))
    f.run_ic()
    return out
