"""The rigid-body modes of the linearized aircraft, identified by their eigenvectors.

`identify` names the short period, phugoid, Dutch roll, roll and spiral modes of a 12-state
model x = [U, V, W, P, Q, R, phi, theta, psi, N, E, h] (`msda.linear.linearize`) by their
participation factors, not by the order of their eigenvalues (which changes with geometry and
trim). With A = X diag(lambda) X^-1, right eigenvectors x_i (columns of X) and left ones y_i
(rows of X^-1), the participation of state k in mode i is

    p_ki = |y_ik x_ki| / sum_k |y_ik x_ki|

(Perez-Arriaga, Verghese and Schweppe, "Selective modal analysis with applications to electric
power systems, Part I", IEEE Trans. PAS-101(9), 1982). It does not change under any diagonal
scaling of the states, so feet per second against radians per second does not bias it.

- The modes are those of the rigid body's eight states [U, V, W, P, Q, R, phi, theta]
  (`RIGID_BODY`): heading, north and east enter JSBSim's accelerations only through the
  Earth's rotation (the Coriolis terms, about 0.04 ft/s^2 per radian of heading) and altitude
  only through the density gradient. On a flat, non-rotating Earth at constant density, the
  setting of MIL-F-8785C's modes, their columns are zero and the other modes are those of the
  8-state block; with them, a nearly neutral spiral and the heading's 1e-4 1/s root can merge
  into one slow complex pair (measured at the King Air's wings-level climb).
- Each complex pair is one candidate, each real eigenvalue another. A candidate's
  score for a mode is the participation of the states that mode is made of (`SIGNATURE`:
  short period W and Q, phugoid U and theta, Dutch roll V and R, roll P, spiral phi); the
  oscillatory modes take complex candidates only, roll and spiral real ones.
- The names are assigned one to one, maximizing the total score (`scipy.optimize.
  linear_sum_assignment`). A mode whose winning score is below one half is flagged ``coupled``
  (its motion is shared with other states, as in a banked turn).
- If no two real lateral candidates are left for roll and spiral but a complex one made of P
  and phi is, the two have coupled into a roll-spiral oscillation (MIL-F-8785C 3.3.1.4),
  named ``roll_spiral``.

Each mode's quantities (`Mode`): natural frequency |lambda|, damping ratio -Re(lambda)/|lambda|,
time constant -1/lambda of a real mode, time to double (or to half) amplitude ln 2/|Re lambda|.
`phi_beta` is |phi/beta| of a mode's right eigenvector, beta from its sideslip change
(dbeta = (dv - sin(beta0) dV) / (V cos(beta0)), dV = (u0 du + v0 dv + w0 dw) / V).
`normal_acceleration_sensitivity` is n/alpha, the steady change of load factor per unit angle
of attack for an elevator change at constant speed, from the short-period states alone.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from msda.linear.linearize import INPUTS, STATES, LinearModel
from msda.units import G_FT_S2

#: The states each named mode is made of (its participation is its score).
SIGNATURE = {
    "short_period": ("W", "Q"),
    "phugoid": ("U", "theta"),
    "dutch_roll": ("V", "R"),
    "roll": ("P",),
    "spiral": ("phi",),
}
OSCILLATORY = ("short_period", "phugoid", "dutch_roll")
#: The rigid body's states, the leading block of `msda.linear.linearize.STATES`.
RIGID_BODY = STATES[:8]
#: Below this winning score a mode is flagged as coupled.
COUPLED_SCORE = 0.5
_LATERAL = ("V", "P", "R", "phi")
_NO_MATCH = 1e6


@dataclass(frozen=True)
class Mode:
    """One identified mode: its eigenvalue (upper half plane), right eigenvector over
    `RIGID_BODY`, the participation of each of those states and its winning score."""

    name: str
    eigenvalue: complex
    vector: np.ndarray
    participation: dict[str, float]
    score: float

    @property
    def coupled(self) -> bool:
        return self.score < COUPLED_SCORE

    @property
    def natural_frequency_rad_s(self) -> float:
        return abs(self.eigenvalue)

    @property
    def damping_ratio(self) -> float:
        return -self.eigenvalue.real / abs(self.eigenvalue)

    @property
    def time_constant_s(self) -> float:
        """-1/lambda of a real mode (negative if it diverges)."""
        return -1.0 / self.eigenvalue.real

    @property
    def time_to_double_s(self) -> float:
        """ln 2 / Re(lambda) if the mode diverges, else NaN."""
        return math.log(2.0) / self.eigenvalue.real if self.eigenvalue.real > 0 else math.nan

    @property
    def time_to_half_s(self) -> float:
        """ln 2 / -Re(lambda) if the mode converges, else NaN."""
        return -math.log(2.0) / self.eigenvalue.real if self.eigenvalue.real < 0 else math.nan

    def phi_beta(self, x0: np.ndarray) -> float:
        """|phi/beta| of the mode's eigenvector about the state ``x0`` (`STATES` order)."""
        i = {s: RIGID_BODY.index(s) for s in ("U", "V", "W", "phi")}
        u0, v0, w0 = (x0[STATES.index(s)] for s in ("U", "V", "W"))
        vt = math.sqrt(u0 * u0 + v0 * v0 + w0 * w0)
        du, dv, dw = (self.vector[i[s]] for s in ("U", "V", "W"))
        dvt = (u0 * du + v0 * dv + w0 * dw) / vt
        beta0 = math.asin(v0 / vt)
        dbeta = (dv - math.sin(beta0) * dvt) / (vt * math.cos(beta0))
        return abs(self.vector[i["phi"]]) / abs(dbeta)


def participation_factors(a: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Eigenvalues, right eigenvectors (columns) and participation factors ``p[k, i]`` of
    ``a`` (each column summing to 1)."""
    eigenvalues, right = np.linalg.eig(a)
    left = np.linalg.inv(right)
    p = np.abs(left.T * right)
    return eigenvalues, right, p / p.sum(axis=0, keepdims=True)


def identify(a: np.ndarray) -> dict[str, Mode]:
    """The named modes of the 12-state ``a`` (see the module docstring)."""
    from scipy.optimize import linear_sum_assignment

    n = len(RIGID_BODY)
    eigenvalues, right, p = participation_factors(np.asarray(a)[:n, :n])
    index = {s: RIGID_BODY.index(s) for s in RIGID_BODY}
    candidates = [i for i, lam in enumerate(eigenvalues) if lam.imag >= 0]  # pairs once
    real_lateral = [
        i
        for i in candidates
        if eigenvalues[i].imag == 0 and sum(p[index[s], i] for s in _LATERAL) > 0.5
    ]
    names = list(SIGNATURE)
    if len(real_lateral) < 2:
        names = [n for n in names if n not in ("roll", "spiral")] + ["roll_spiral"]
    signature = {**SIGNATURE, "roll_spiral": ("P", "phi")}
    cost = np.full((len(names), len(candidates)), _NO_MATCH)
    for r, name in enumerate(names):
        oscillatory = name in OSCILLATORY or name == "roll_spiral"
        for c, i in enumerate(candidates):
            if (eigenvalues[i].imag > 0) == oscillatory:
                cost[r, c] = -sum(p[index[s], i] for s in signature[name])
    rows, cols = linear_sum_assignment(cost)
    modes = {}
    for r, c in zip(rows, cols, strict=True):
        if cost[r, c] >= _NO_MATCH:
            continue  # no candidate of the right type left
        i = candidates[c]
        modes[names[r]] = Mode(
            names[r],
            complex(eigenvalues[i]),
            right[:, i],
            {s: float(p[index[s], i]) for s in RIGID_BODY},
            float(-cost[r, c]),
        )
    return modes


def normal_acceleration_sensitivity(model: LinearModel) -> float:
    """n/alpha (g per rad): the steady load factor and angle of attack that an elevator change
    gives with the speed and the attitude held (the short-period states W and Q alone:
    0 = A_sp [w, q] + b_sp de), n = V dq / g, alpha from dw about the trim."""
    sp = [STATES.index("W"), STATES.index("Q")]
    a_sp = model.a[np.ix_(sp, sp)]
    b_sp = model.b[sp, INPUTS.index("elevator")]
    dw, dq = -np.linalg.solve(a_sp, b_sp)
    u0, v0, w0 = (model.x0[STATES.index(s)] for s in ("U", "V", "W"))
    vt = math.sqrt(u0 * u0 + v0 * v0 + w0 * w0)
    dalpha = u0 * dw / (u0 * u0 + w0 * w0)
    return vt * dq / G_FT_S2 / dalpha
