"""The paper's aircraft beside msda's: derivatives anchored to its Table 2 by increments
(docs/method.md#table-2-anchoring).

With anchoring on (config ``anchoring.table2``), every geometry's derivative of the twelve
Table 2 entries is Table 2's value plus msda's own increment from the baseline geometry;
everything else is msda's own. The increment is taken in dimensional form, the derivative
times the reference quantities of its own geometry, so that a change of wing area, span or
chord is not counted as a change of aerodynamics: for a pitching-moment derivative
``M_x = Cm_x q S c``, so

    Cm_x'(g) S_g c_g = Cm_x^T2 S_0 c_0 + (Cm_x(g) S_g c_g - Cm_x(0) S_0 c_0),

with ``0`` the baseline (the dynamic pressure is the scenario's, the same for every
geometry, and cancels). Forces scale with ``S``, pitching moments with ``S c``, rolling and
yawing moments with ``S b``; rate derivatives carry the nondimensional rate's length too
(``Cm_q`` with ``S c^2``, ``Cl_p`` and ``Cn_r`` with ``S b^2``: ``q c / 2V``, ``p b / 2V``).
The baseline then equals Table 2 exactly, and every perturbed geometry's increment equals
msda's.

The JSBSim aircraft reads more than the derivatives: tables in alpha and beta. Anchoring
carries into each so that it passes through the anchored value and slope at the start's
angle of attack, which the anchored lift line moves (`start_alpha_deg`: where it carries the
turn's lift; the flight_model rule anchors again at the anchored aircraft's trim):

- the lift polar with its stall is rebuilt by the polar's own model (`msda.aircraft.stall_blend`)
  with the anchored CL0 and CL_alpha and the stall at the same angle (CLmax offset and
  scaled with the lift), so the drag follows the anchored lift through the polar's CD(CL)
  (the same CD0, induced-drag factor and flat plate);
- the pitching moment is ``Cm0 + Cm_alpha alpha`` (the derivatives themselves);
- the static rolling and yawing moments at large sideslip (``alpha_beta`` and ``fin``,
  `msda.aircraft.sideslip`) are scaled: their sideslip part by Cl_beta' / Cl_beta and
  Cn_beta' / Cn_beta at the start's alpha, the rudder's part of the yawing moment by
  Cn_dr' / Cn_dr (the fin's stall shape kept);
- the rate-derivative tables versus alpha are offset by the anchored increment at the
  start's alpha (Cl_p, Cn_r); the other lateral tables keep msda's values at every alpha,
  its reference-alpha point included (the derivatives row of the anchored tables holds
  every lateral derivative at the start's alpha, as `alpha_ref_deg`);
- the control and pitch-rate derivatives are scalars.

Any subset of the twelve entries may be anchored (the attribution of a model difference to
one entry anchors that entry alone); a table no anchored entry touches is msda's own, and
anchoring no entry gives msda's tables unchanged.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from msda.aircraft.jsbsim_model import LATERAL, AeroTables
from msda.aircraft.sideslip import STABILITY_COLUMNS
from msda.aircraft.stall_blend import stall_curves

#: Each Table 2 entry's reference product (the dimensional moment or force per unit of the
#: coefficient, ``q`` aside): ``S``, ``S c``, ``S b``, ``S c^2``, ``S b^2``.
REFERENCE = {
    "CLa": "S",
    "CL0": "S",
    "Cma": "Sc",
    "Cm0": "Sc",
    "Cmq": "Scc",
    "Cmde": "Sc",
    "Cnb": "Sb",
    "Clb": "Sb",
    "Clp": "Sbb",
    "Clda": "Sb",
    "Cnr": "Sbb",
    "Cndr": "Sb",
}
#: The units Table 2 prints: per radian, per degree (its control derivatives) or none.
UNIT_TO_PER_RAD = {"per_rad": 1.0, "per_deg": 180.0 / math.pi, "none": 1.0}


def table2_per_rad(table2: Mapping[str, Mapping]) -> dict[str, float]:
    """Config ``published.table2`` (each entry a value with its unit as printed) per radian
    (or dimensionless), in msda's sign conventions (AVL's, which the paper's tool printed)."""
    return {k: float(e["value"]) * UNIT_TO_PER_RAD[e["unit"]] for k, e in table2.items()}


def _reference(derivatives: Mapping[str, float], kind: str) -> float:
    s, c, b = (float(derivatives[k]) for k in ("sref_ft2", "cref_ft", "bref_ft"))
    return {"S": s, "Sc": s * c, "Sb": s * b, "Scc": s * c * c, "Sbb": s * b * b}[kind]


def anchored_derivatives(
    derivatives: Mapping[str, float], baseline: Mapping[str, float], table2: Mapping[str, float]
) -> dict[str, float]:
    """``derivatives`` with each entry of ``table2`` anchored by the dimensional increment
    from ``baseline`` (both `msda.aircraft.aero.AeroModel.derivatives` rows; ``table2`` per
    rad, `table2_per_rad`, any subset of the twelve entries of `REFERENCE`)."""
    unknown = sorted(set(table2) - set(REFERENCE))
    if unknown:
        raise ValueError(f"not Table 2 entries: {unknown}; entries: {', '.join(REFERENCE)}")
    out = dict(derivatives)
    for key, value in table2.items():
        own, base = _reference(derivatives, REFERENCE[key]), _reference(baseline, REFERENCE[key])
        dimensional = value * base + (derivatives[key] * own - baseline[key] * base)
        out[key] = dimensional / own
    out["cnb_over_clb"] = abs(out["Cnb"] / out["Clb"])
    return out


def start_alpha_deg(derivatives: Mapping[str, float], anchored: Mapping[str, float]) -> float:
    """An estimate of the start's angle of attack with the anchored lift line: where it
    carries the lift of the scenario's turn (``CL_ref``, the lift msda's own aircraft
    carries at ``alpha_ref``); the trim's differs by its pitch balance and thrust."""
    line = anchored["CL0"] + anchored["CLa"] * math.radians(derivatives["alpha_ref_deg"])
    return derivatives["alpha_ref_deg"] + math.degrees(
        (derivatives["CL_ref"] - line) / anchored["CLa"]
    )


def _lateral_sweep(tables: AeroTables) -> dict[str, np.ndarray]:
    """msda's lateral derivatives versus alpha as the flight model's tables hold them: the
    lattice's sweep with the reference-alpha derivatives inserted
    (`msda.aircraft.jsbsim_model.lateral_tables`), and the rudder's yawing moment beside."""
    d = tables.derivatives
    keys = (*LATERAL, "Cndr")
    sweep = {k: np.asarray(tables.alpha_sweep[k], float) for k in ("alpha_deg", *keys)}
    keep = np.abs(sweep["alpha_deg"] - d["alpha_ref_deg"]) > 1e-6
    alpha = np.append(sweep["alpha_deg"][keep], d["alpha_ref_deg"])
    order = np.argsort(alpha)
    out = {"alpha_deg": alpha[order]}
    for key in keys:
        out[key] = np.append(sweep[key][keep], d[key])[order]
    return out


def _at(sweep: Mapping[str, np.ndarray], key: str, alpha_deg: float) -> float:
    """``key`` of a lateral sweep at ``alpha_deg``, interpolated as JSBSim interpolates."""
    return float(np.interp(alpha_deg, sweep["alpha_deg"], sweep[key]))


@dataclass(frozen=True)
class _Scales:
    """What anchoring does to the tables: the lift's new line, the moments' scale factors
    and the rate derivatives' offsets (1 and 0 for an entry not anchored)."""

    roll_beta: float
    yaw_beta: float
    yaw_rudder: float
    clp_offset: float
    cnr_offset: float

    @classmethod
    def of(
        cls, sweep: Mapping[str, np.ndarray], anchored: Mapping[str, float], entries, alpha: float
    ) -> _Scales:
        """The scales and offsets that make msda's tables (``sweep``, `_lateral_sweep`) pass
        through the anchored values of ``entries`` at the start's alpha ``alpha``."""

        def ratio(key):
            return anchored[key] / _at(sweep, key, alpha) if key in entries else 1.0

        def offset(key):
            return anchored[key] - _at(sweep, key, alpha) if key in entries else 0.0

        return cls(
            roll_beta=ratio("Clb"),
            yaw_beta=ratio("Cnb"),
            yaw_rudder=ratio("Cndr"),
            clp_offset=offset("Clp"),
            cnr_offset=offset("Cnr"),
        )


def _columns(table) -> dict[str, np.ndarray]:
    return {k: np.asarray(table[k], float) for k in table}


def _polar(polar, d: Mapping[str, float], anchored: Mapping[str, float]):
    """The polar rebuilt by its own model with the anchored lift line; the stall at the same
    angle of attack, its CLmax offset and scaled with the lift. Returns the polar and the
    anchored CLmax."""
    alpha = np.asarray(polar["alpha_deg"], float)
    aspect = d["bref_ft"] ** 2 / d["sref_ft2"]
    k_induced = 1.0 / (math.pi * aspect * d["e_oswald"])
    cl0, cla = anchored["CL0"], anchored["CLa"]
    clmax = cl0 + cla / d["CLa"] * (d["CLmax"] - d["CL0"])
    cl, cd, _ = stall_curves(
        alpha,
        cl0,
        cla,
        clmax,
        d["CD0"],
        k_induced,
        d["CDmax_flat_plate"],
        d["stall_blend_rate_per_rad"],
    )
    return {"alpha_deg": alpha, "CL": cl, "CD": cd}, clmax


def _sideslip(table, keys: tuple[str, ...], scales: _Scales, rudder: bool):
    """The table's grid and its STABILITY-frame sums, the moments anchored (see the module
    docstring); the component columns, which JSBSim does not read, are left out."""
    columns = _columns(table)
    out = {k: columns[k] for k in keys}
    out |= {k: columns[k].copy() for k in STABILITY_COLUMNS}
    moments = {"Cl_s": (scales.roll_beta, 1.0), "Cn_s": (scales.yaw_beta, scales.yaw_rudder)}
    if not rudder:
        for column, (beta_scale, _) in moments.items():
            out[column] = beta_scale * columns[column]
        return out
    # a fin's moment: its part at zero rudder by the sideslip's scale, what the rudder adds
    # (with the fin's stall) by the rudder's: Table 2's Cn_dr, msda's own Cl_dr
    index = tuple(np.unique(columns[k], return_inverse=True)[1] for k in keys)
    shape = tuple(int(i.max()) + 1 for i in index)
    zero = int(np.argmin(np.abs(np.unique(columns["rudder_deg"]))))
    for column, (beta_scale, rudder_scale) in moments.items():
        if beta_scale == rudder_scale == 1.0:
            continue  # not anchored: msda's own, to the bit
        grid = np.full(shape, np.nan)
        grid[index] = columns[column]
        at_zero = grid[..., zero : zero + 1]
        out[column] = (beta_scale * at_zero + rudder_scale * (grid - at_zero))[index]
    return out


def anchored_tables(
    tables: AeroTables,
    baseline: Mapping[str, float],
    table2: Mapping[str, float],
    alpha_deg: float | None = None,
) -> AeroTables:
    """The flight model's tables of one geometry anchored to Table 2 (see the module
    docstring); ``baseline`` is the baseline geometry's derivatives row, ``table2`` per rad,
    the entries to anchor (all twelve, or any subset; none returns ``tables``).

    ``alpha_deg`` is the start's angle of attack, at which the tables pass through the
    anchored values: the anchored aircraft's trim, which only a trim of it gives
    (`msda.flight.flight_model.build_flight_model` trims, anchors again at the trim's alpha and
    trims once more); without it, `start_alpha_deg`'s estimate from the lift line.

    The returned derivatives are the anchored ones, with every lateral derivative (those
    the flight model tabulates versus alpha) at the start's alpha, which is their
    ``alpha_ref_deg``.
    """
    if not table2:
        return tables
    own = tables.derivatives
    anchored = anchored_derivatives(own, baseline, table2)
    alpha = start_alpha_deg(own, anchored) if alpha_deg is None else float(alpha_deg)
    sweep = _lateral_sweep(tables)
    scales = _Scales.of(sweep, anchored, set(table2), alpha)
    sweep["Clp"] = sweep["Clp"] + scales.clp_offset
    sweep["Cnr"] = sweep["Cnr"] + scales.cnr_offset
    sweep["Clb"] = scales.roll_beta * sweep["Clb"]
    sweep["Cnb"] = scales.yaw_beta * sweep["Cnb"]
    sweep["Cndr"] = scales.yaw_rudder * sweep["Cndr"]
    # the row at the start's alpha: inserted there, each table keeps its shape
    anchored["alpha_ref_deg"] = alpha
    for key in LATERAL:
        anchored[key] = _at(sweep, key, alpha)
    anchored["cnb_over_clb"] = abs(anchored["Cnb"] / anchored["Clb"])
    polar = tables.polar
    if {"CL0", "CLa"} & set(table2):
        polar, anchored["CLmax"] = _polar(tables.polar, own, anchored)
    return AeroTables(
        derivatives=anchored,
        alpha_sweep=sweep,
        polar=polar,
        alpha_beta=_sideslip(tables.alpha_beta, ("alpha_deg", "beta_deg"), scales, False),
        fin=_sideslip(tables.fin, ("alpha_deg", "beta_deg", "rudder_deg"), scales, True),
    )
