"""Reachability of the linearized aircraft with the inputs a state leaves, judged at the
linear model's own accuracy (docs/method.md#reachability).

The pair (A, B) is scaled first, so that "rank" and "small" mean something physical:
``x = Tx x~``, ``u = Tu u~``, ``A~ = Tx^-1 A Tx``, ``B~ = Tx^-1 B Tu``, with ``Tx`` the
state scales and ``Tu`` each input's authority (config ``reachability``), time in seconds.

**The measure.** A pair is unreachable exactly when some s makes ``[s I - A~, B~]`` lose rank
(the PBH test). The distance of (A~, B~) to the nearest unreachable pair, in the 2-norm of
the perturbation ``[dA, dB]``, is

    mu = min over complex s of sigma_min([s I - A~, B~])

(Eising, "Between controllable and uncontrollable", Systems & Control Letters 4, 1984; Paige,
IEEE Trans. AC-26, 1981, who also shows why rank tests on ``[B, AB, ...]`` are unreliable).
`distance_to_uncontrollability` computes it by a scan of the real axis refined at its
local minima, then local minimizations in the plane (BFGS on the analytic gradient of the
smallest singular value);
the minimum can lie off the eigenvalues, inside a cluster of ill-conditioned slow ones (on
this aircraft: altitude-density, heading and the phugoid's energy exchange). Evaluated at the
eigenvalues alone (``pbh_margin``, kept for the record) it is only an upper bound. Every
``mu`` here is relative, divided by ``||[A~, B~]||``.

**The tolerance.** By Weyl's inequality sigma_min moves by at most the norm of a
perturbation, so ``mu`` of the true pair lies within the model's error of the computed one.
That error is measured per geometry (`linear_error_table`, rule ``linear_error``), in the
same scaled, relative norm restricted to the state's inputs:

- ``numerical_error``: the central differences' own error, from a step study: the model
  linearized at a tenth of the steps (``reachability.step_study_ratio``) differs from the
  study's by about the truncation error of the latter (its columns are O(h^2));
- ``linearization_error``: how far the nonlinear JSBSim model departs from the linear one
  over one significant change of each state and input (secant slopes over the state scales
  and ``reachability.secant_input_fraction`` of each input's authority, against A and B).

A case is ``reachable`` when ``mu`` exceeds its numerical error: a smaller distance cannot be
told from zero by this linear model. Its ``verdict``: ``robust`` when ``mu`` also exceeds the
linearization error (reachable for the nonlinear aircraft over a significant change of state),
``reachable for this linearization`` between the two, ``indistinguishable from unreachable``
below the numerical error. A verdict is ``robust`` to the tolerance unless ``mu`` lies between
the two errors, where which one is taken decides it. ``margin_numerical`` and
``margin_linearization`` are ``mu`` over each.

``rank`` is the dimension of the reachable subspace at the same numerical tolerance, built as
an orthonormal basis block by block (``B~``, then ``A~`` times the newest block, each
orthogonalized against the basis; a direction counts when its norm left after that exceeds
the tolerance times ``||[A~, B~]||``): the controllability staircase. The singular values of
``Q = [B~, A~B~, ..., A~^(n-1) B~]`` itself cannot decide it, their columns growing like
``|A~|^k`` over sixteen decades or more on this aircraft; ``q_sigma_ratio`` is that smallest
over largest singular value of ``ctrb``, for the record. ``decoupling_zeros`` are the
eigenvalues where the PBH margin falls below the numerical tolerance.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from msda.linear.linearize import INPUTS, LinearModel

#: Verdicts, from the strongest.
ROBUST = "robust"
LINEARIZATION_ONLY = "reachable for this linearization"
INDISTINGUISHABLE = "indistinguishable from unreachable"
#: BFGS iterations per start of the distance's minimization.
_MAX_ITERATIONS = 30


@dataclass(frozen=True)
class Reachability:
    """One scaled pair's reachability at a tolerance (relative to ``||[A~, B~]||``)."""

    n: int
    rank: int
    q_sigma_ratio: float
    pbh_margin: float
    distance: float
    distance_at: complex
    decoupling_zeros: tuple[complex, ...]
    tolerance: float

    @property
    def reachable(self) -> bool:
        return self.distance > self.tolerance


def scaled(
    a: np.ndarray, b: np.ndarray, state_scales, input_scales
) -> tuple[np.ndarray, np.ndarray]:
    """``A~ = Tx^-1 A Tx`` and ``B~ = Tx^-1 B Tu``."""
    tx = np.asarray(state_scales, float)
    tu = np.asarray(input_scales, float)
    return a * tx[None, :] / tx[:, None], b * tu[None, :] / tx[:, None]


def distance_to_uncontrollability(a: np.ndarray, b: np.ndarray) -> tuple[float, complex]:
    """Eising's distance ``min_s sigma_min([s I - a, b])`` (absolute) and the s attaining it
    (see the module docstring). With no input the pair is unreachable: 0 at an eigenvalue.

    The minimum lies in ``|s| <= ||a|| + ||b||`` (beyond, sigma_min exceeds
    ``|s| - ||a||``). For a real pair sigma_min is even in Im s, so the real axis is searched
    first: a scan over that range (evenly, at every eigenvalue's real part and midway between
    neighbouring ones, and geometrically close to each, to resolve clusters of slow modes),
    each local minimum of the scan refined by a bounded Brent search between its neighbours.
    Then local minimizations in the plane (BFGS on the analytic gradient of sigma_min, in
    coordinates scaled to the local gaps) from every complex eigenvalue and from the best
    real point. Found to a relative 1e-6 of the local scale; a global minimum is not
    guaranteed by any of this, only checked against a brute-force grid in the tests.
    """
    from scipy.optimize import minimize, minimize_scalar

    n = a.shape[0]
    eig = _sorted(np.linalg.eigvals(a))
    if b.shape[1] == 0:
        return 0.0, complex(eig[0])
    identity = np.eye(n)
    bc = b.astype(complex)

    def sigma(s: complex) -> tuple[float, complex]:
        u, sv, vh = np.linalg.svd(np.hstack([s * identity - a, bc]), full_matrices=False)
        # d sigma / d s: u^H dM v with dM = [I, 0] ds; real and imaginary parts of s
        return float(sv[-1]), complex(np.vdot(u[:, -1], vh[-1].conj()[:n]))

    radius = np.linalg.norm(a, 2) + np.linalg.norm(b, 2)
    floor = 1e-12 * radius
    reals = np.unique(np.round(eig.real, 15))
    near = [
        x + sign * floor * 2.0**k for x in reals for sign in (-1.0, 1.0) for k in range(0, 48, 2)
    ]
    scan = np.unique(
        np.concatenate(
            [np.linspace(-radius, radius, 201), reals, 0.5 * (reals[1:] + reals[:-1]), near]
        )
    )
    scan = scan[np.abs(scan) <= radius]
    values = np.array([sigma(complex(x, 0.0))[0] for x in scan])
    best = (np.inf, 0j)
    for k in range(len(scan)):
        if values[k] > values[max(k - 1, 0)] or values[k] > values[min(k + 1, len(scan) - 1)]:
            continue
        lo, hi = scan[max(k - 1, 0)], scan[min(k + 1, len(scan) - 1)]
        found = (values[k], complex(scan[k], 0.0))
        if hi > lo:
            line = minimize_scalar(
                lambda x: sigma(complex(x, 0.0))[0],
                bounds=(lo, hi),
                method="bounded",
                options={"xatol": 1e-6 * (hi - lo)},
            )
            found = min(found, (line.fun, complex(line.x, 0.0)), key=lambda t: t[0])
        best = min(best, found, key=lambda t: t[0])

    starts = [complex(lam) for lam in eig if lam.imag > 0] + [best[1]]
    for s0 in starts:
        gaps = [abs(u - s0) for u in eig if abs(u - s0) > floor]
        r = max(0.5 * min(gaps) if gaps else 1.0, abs(s0.imag), floor)

        def value(z, s0=s0, r=r):
            v, g = sigma(s0 + r * complex(z[0], z[1]))
            return v, np.array([g.real, -g.imag]) * r

        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # BFGS warns when it stops on precision loss
            res = minimize(
                value,
                np.zeros(2),
                jac=True,
                method="BFGS",
                options={"gtol": 0.0, "maxiter": _MAX_ITERATIONS},
            )
        s = s0 + r * complex(res.x[0], res.x[1])
        best = min(best, (sigma(s)[0], complex(s.real, abs(s.imag))), key=lambda t: t[0])
    return best


def reachability(a: np.ndarray, b: np.ndarray, tolerance: float) -> Reachability:
    """Rank, PBH margin, Eising distance and decoupling zeros of an (already scaled) pair
    (A, B) at ``tolerance`` (relative to ``||[A, B]||``)."""
    import control

    n = a.shape[0]
    eig = _sorted(np.linalg.eigvals(a))
    if b.shape[1] == 0:
        return Reachability(
            n, 0, 0.0, 0.0, 0.0, complex(eig[0]), tuple(complex(s) for s in eig), tolerance
        )
    sigma = np.linalg.svd(control.ctrb(a, b), compute_uv=False)
    norm = np.linalg.norm(np.hstack([a, b]), 2)
    rank = reachable_dimension(a, b, tolerance * norm)
    zeros, margin = [], np.inf
    for s in eig:
        m = np.linalg.svd(np.hstack([s * np.eye(n) - a, b]), compute_uv=False)[-1] / norm
        margin = min(margin, m)
        if m < tolerance:
            zeros.append(complex(s))
    distance, at = distance_to_uncontrollability(a, b)
    return Reachability(
        n,
        rank,
        float(sigma[-1] / sigma[0]),
        float(margin),
        min(float(distance / norm), float(margin)),
        at,
        tuple(zeros),
        tolerance,
    )


def reachable_dimension(a: np.ndarray, b: np.ndarray, tolerance: float) -> int:
    """Dimension of span{B, AB, A^2 B, ...}, by block orthogonalization (see module docstring)."""
    n = a.shape[0]

    def new_directions(block, basis):
        if basis.shape[1]:
            for _ in range(2):  # twice: classical Gram-Schmidt loses orthogonality once
                block = block - basis @ (basis.T @ block)
        u, s, _ = np.linalg.svd(block, full_matrices=False)
        return u[:, s > tolerance]

    basis = new_directions(b, np.zeros((n, 0)))
    newest = basis
    while newest.shape[1] and basis.shape[1] < n:
        newest = new_directions(a @ newest, basis)
        basis = np.hstack([basis, newest])
    return min(basis.shape[1], n)


def relative_difference(reference: tuple, other: tuple) -> float:
    """``||[A1 - A2, B1 - B2]|| / ||[A1, B1]||`` (2-norm) of two scaled pairs."""
    m1 = np.hstack(reference)
    return float(np.linalg.norm(m1 - np.hstack(other), 2) / np.linalg.norm(m1, 2))


def verdict(distance: float, numerical_error: float, linearization_error: float) -> str:
    """The reachability verdict of a case (see the module docstring)."""
    if distance <= numerical_error:
        return INDISTINGUISHABLE
    return ROBUST if distance > linearization_error else LINEARIZATION_ONLY


def _sorted(eigenvalues: np.ndarray) -> np.ndarray:
    # a fixed order, so equal inputs give equal rows
    return np.array(sorted(eigenvalues, key=lambda s: (round(s.real, 12), round(s.imag, 12))))


def format_zeros(zeros: tuple[complex, ...]) -> str:
    """``"-0.028+0.175j, 0"``-style text for a table cell (empty if none)."""

    def one(s: complex) -> str:
        if abs(s.imag) < 1e-12:
            return f"{s.real:.4g}"
        return f"{s.real:.4g}{s.imag:+.4g}j"

    return ", ".join(one(s) for s in zeros)


def state_scales(scales: dict) -> np.ndarray:
    """The 12 state scales (`msda.linear.linearize.STATES` order) from config
    ``reachability.state_scales``."""
    v, r, a, p = (scales[k] for k in ("velocity_fps", "rate_rad_s", "angle_rad", "position_ft"))
    return np.array([v, v, v, r, r, r, a, a, a, p, p, p])


def error_steps(settings: dict, input_scales: dict[str, float]) -> dict[str, tuple]:
    """The steps of the two models `linear_error_table` compares with the study's: a tenth
    (``step_study_ratio``) of `msda.linear.linearize`'s steps, and the significant changes
    (the state scales; ``secant_input_fraction`` of each input's authority). Position (N, E)
    enters no force and keeps its zero step."""
    from msda.linear.linearize import INPUT_STEPS, STATE_STEPS

    ratio = settings["step_study_ratio"]
    scales = state_scales(settings["state_scales"])
    fraction = settings["secant_input_fraction"]
    return {
        "step_study": (
            tuple(ratio * h for h in STATE_STEPS),
            tuple(ratio * h for h in INPUT_STEPS),
        ),
        "secant": (
            tuple(0.0 if h == 0.0 else float(x) for h, x in zip(STATE_STEPS, scales, strict=True)),
            tuple(fraction * input_scales[u] for u in INPUTS),
        ),
    }


def available_inputs(failed: frozenset[str], effectors: dict[str, list[str]]) -> list[str]:
    """The inputs (`msda.linear.linearize.INPUTS`) a failure set leaves: the elevator always,
    and every effector whose components (config ``effectors``) all work."""
    return ["elevator"] + [e for e, needs in effectors.items() if not set(needs) & set(failed)]


def reachability_table(
    models: dict[str, tuple[LinearModel, bool, dict[str, LinearModel]]],
    states: dict[str, list[str]],
    effectors: dict[str, list[str]],
    input_scales: dict[str, float],
    settings: dict,
):
    """Every (geometry, state)'s reachability, a row each.

    Parameters
    ----------
    models : dict
        Geometry id to its linear model (`msda.linear.linearize`), whether its trim
        converged, and its error models by name (``step_study``, ``secant``: `error_steps`),
        in table order.
    states : dict
        State id to its failed components.
    effectors : dict
        Config ``effectors``: the components each effector needs.
    input_scales : dict
        Each input's authority (`msda.flight.loops.authorities`).
    settings : dict
        Config ``reachability``.
    """
    import pandas as pd

    x_scale = state_scales(settings["state_scales"])
    floor = 10.0 * np.finfo(float).eps  # round-off of the scaled matrices themselves
    rows = []
    for geometry, (model, converged, errors) in models.items():
        finite = all(
            np.all(np.isfinite(m.a)) and np.all(np.isfinite(m.b)) for m in (model, *errors.values())
        )
        for state, failed in states.items():
            available = available_inputs(frozenset(failed), effectors)
            inputs = [u for u in INPUTS if u in available]
            row = {
                "geometry": geometry,
                "state": state,
                "inputs": ", ".join(inputs),
                "trim_converged": converged,
                "n": len(model.x0),
            }
            if not (converged and finite):
                note = "no trim: the climbing-turn trim did not converge"
                rows.append({**row, **_unjudged(note)})
                continue
            columns = [INPUTS.index(u) for u in inputs]
            tu = [input_scales[u] for u in inputs]

            def pair(m, columns=columns, tu=tu):
                return scaled(m.a, m.b[:, columns], x_scale, tu)

            reference = pair(model)
            numerical = max(relative_difference(reference, pair(errors["step_study"])), floor)
            linear = relative_difference(reference, pair(errors["secant"]))
            r = reachability(*reference, numerical)
            v = verdict(r.distance, numerical, linear)
            rows.append(
                {
                    **row,
                    "rank": r.rank,
                    "reachable": r.reachable,
                    "verdict": v,
                    "robust": not (numerical < r.distance <= linear),
                    "distance": r.distance,
                    "distance_at": format_zeros((r.distance_at,)),
                    "numerical_error": numerical,
                    "linearization_error": linear,
                    "margin_numerical": r.distance / numerical,
                    "margin_linearization": r.distance / linear,
                    "pbh_margin": r.pbh_margin,
                    "q_sigma_ratio": r.q_sigma_ratio,
                    "decoupling_zeros": format_zeros(r.decoupling_zeros),
                    "n_decoupling_zeros": len(r.decoupling_zeros),
                    "note": "",
                }
            )
    return pd.DataFrame(rows)


def _unjudged(note: str) -> dict:
    nan = float("nan")
    return {
        "rank": -1,
        "reachable": False,
        "verdict": "",
        "robust": False,
        "distance": nan,
        "distance_at": "",
        "numerical_error": nan,
        "linearization_error": nan,
        "margin_numerical": nan,
        "margin_linearization": nan,
        "pbh_margin": nan,
        "q_sigma_ratio": nan,
        "decoupling_zeros": "",
        "n_decoupling_zeros": -1,
        "note": note,
    }


def linear_error_table(models: dict[str, LinearModel]):
    """The error models of one geometry as one table: `msda.linear.linearize.linear_table`'s
    rows for each, with a ``model`` column naming it."""
    import pandas as pd

    from msda.linear.linearize import linear_table

    return pd.concat(
        [linear_table(m).assign(model=name) for name, m in models.items()], ignore_index=True
    )


def error_models_from_table(table) -> dict[str, LinearModel]:
    """The inverse of `linear_error_table`."""
    from msda.linear.linearize import model_from_table

    return {
        name: model_from_table(group.reset_index(drop=True))
        for name, group in table.groupby("model", sort=False)
    }
