"""The metrics of one flight, exactly as docs/method.md#metrics defines them.

Over the metric window (config ``scenario.metric_window_s``):

- ``ps_fpm``: specific excess power ``dh/dt + (V/g) dV/dt`` with V the true airspeed, in
  ft/min, averaged over the window. The average of a derivative is its difference over the
  window, so ``Ps = [h + V^2/(2 g)]`` (the energy height) differenced over the window and
  divided by its length: exact, with no numerical differentiation of a sampled signal.
- ``phi_dev_deg``: mean of ``|phi - phi_set|``; also ``phi_dev_max_deg`` (max) and
  ``bank_mean_deg`` (mean signed bank).
- ``safe``: ``ps_fpm >= min_ps_fpm`` and ``phi_dev_deg <= max_phi_dev_deg``, and not departed;
  ``reason`` says, for an unsafe flight, every criterion it failed and by how much
  (``"Ps -206 < 200 ft/min"``, ``"departed at 15.3 s (ground contact)"``).

A flight that departs ends there; its metrics use the last window-length flown before the
end (all of it if it flew less), it is unsafe and marked ``departed`` with its reason, and
every metric stays finite (the history holds only the finite samples before departure).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING

import numpy as np

from msda.flight.loops import BANK, loop
from msda.flight.validity import Range, validity_metrics
from msda.units import G_FT_S2, KT_TO_FPS, S_PER_MIN

if TYPE_CHECKING:
    from msda.flight.scenario import Scenario


def energy_height_ft(h_ft: np.ndarray, vt_kts: np.ndarray) -> np.ndarray:
    """The energy height ``h + V^2 / (2 g)`` (ft) of altitudes and true airspeeds (kt): Ps
    is its rate of change."""
    v = np.asarray(vt_kts, float) * KT_TO_FPS
    return np.asarray(h_ft, float) + v**2 / (2.0 * G_FT_S2)


def _window(t_s: np.ndarray, start_s: float, end_s: float, departed: bool) -> np.ndarray:
    """Boolean mask of the samples the metrics use."""
    if departed:
        length = end_s - start_s
        return t_s >= max(t_s[-1] - length, t_s[0]) - 1e-9
    return (t_s >= start_s - 1e-9) & (t_s <= end_s + 1e-9)


def _beyond(value: float, limit: float, decimals: int) -> str:
    """``value`` to ``decimals`` decimals, or to more where that rounding prints ``limit``
    itself (a value just past its threshold must not read as equal to it)."""
    for places in range(decimals, decimals + 7):
        text = f"{value:.{places}f}"
        if float(text) != limit:
            return text
    return repr(value)


def unsafe_reason(metrics: dict, min_ps_fpm: float, max_phi_dev_deg: float) -> str:
    """Every safety criterion ``metrics`` fail and by how much, joined by ``"; "``; empty for
    a safe flight. Ps is printed to the ft/min, the bank deviation to 0.1 deg."""
    failed = []
    if metrics["departed"]:
        failed.append(f"departed at {metrics['flown_s']:.1f} s ({metrics['departure_reason']})")
    if not metrics["ps_fpm"] >= min_ps_fpm:
        failed.append(f"Ps {_beyond(metrics['ps_fpm'], min_ps_fpm, 0)} < {min_ps_fpm:g} ft/min")
    if not metrics["phi_dev_deg"] <= max_phi_dev_deg:
        deviation = _beyond(metrics["phi_dev_deg"], max_phi_dev_deg, 1)
        failed.append(f"phi_dev {deviation} > {max_phi_dev_deg:g} deg")
    return "; ".join(failed)


def flight_metrics(
    history: dict[str, np.ndarray],
    window_s: tuple[float, float],
    bank_set_deg: float,
    min_ps_fpm: float,
    max_phi_dev_deg: float,
    departure_reason: str = "",
    ranges: list[Range] | None = None,
) -> dict[str, float | bool | str]:
    """Metrics of one time history.

    Parameters
    ----------
    history : dict of numpy.ndarray
        At least ``t_s, h_ft, vt_kts, phi_deg``; ``alpha_deg, beta_deg`` and the deflection
        columns, where present, give the ranges flown.
    window_s : (float, float)
        Metric window.
    bank_set_deg : float
        Commanded bank.
    departure_reason : str
        Empty for a flight that ran its course.
    ranges : list of msda.flight.validity.Range, optional
        The model's ranges of validity for the flight's geometry: when given, the metrics
        add `msda.flight.validity.validity_metrics`' columns (``valid`` and the angles).
    """
    t = np.asarray(history["t_s"], float)
    departed = bool(departure_reason)
    mask = _window(t, *window_s, departed)
    tw = t[mask]
    h = np.asarray(history["h_ft"], float)[mask]
    phi = np.asarray(history["phi_deg"], float)[mask]
    span = tw[-1] - tw[0]
    if span > 0.0:
        energy = energy_height_ft(h, np.asarray(history["vt_kts"], float)[mask])
        ps = (energy[-1] - energy[0]) / span * S_PER_MIN
    else:
        ps = 0.0
    deviation = np.abs(phi - bank_set_deg)
    metrics: dict[str, float | bool | str] = {
        "ps_fpm": float(ps),
        "climb_fpm": float((h[-1] - h[0]) / span * S_PER_MIN) if span > 0.0 else 0.0,
        "phi_dev_deg": float(deviation.mean()),
        "phi_dev_max_deg": float(deviation.max()),
        "bank_mean_deg": float(phi.mean()),
        "window_start_s": float(tw[0]),
        "window_end_s": float(tw[-1]),
        "departed": departed,
        "departure_reason": departure_reason,
        "flown_s": float(t[-1]),
    }
    for column in ("alpha_deg", "beta_deg", "elevator_deg", "aileron_deg", "rudder_deg"):
        if column in history:
            values = np.asarray(history[column], float)
            metrics[f"{column[:-4]}_min_deg"] = float(values.min())
            metrics[f"{column[:-4]}_max_deg"] = float(values.max())
    metrics["reason"] = unsafe_reason(metrics, min_ps_fpm, max_phi_dev_deg)
    metrics["safe"] = not metrics["reason"]
    if ranges is not None:
        metrics.update(validity_metrics(history, mask, ranges))
    return metrics


def tracking_cost(
    history: dict[str, np.ndarray],
    column: str,
    setpoint: float,
    duration_s: float,
    worst_error: float,
) -> float:
    """Mean squared error of ``column`` about ``setpoint`` over the run, ``sum e^2 / (t/dt)``.

    A run that ended before ``duration_s`` (departed, or stopped early) is charged
    ``worst_error`` for every sample it did not fly, so ending early never looks cheaper
    than flying.
    """
    t = np.asarray(history["t_s"], float)
    squared = (np.asarray(history[column], float) - setpoint) ** 2
    dt = t[1] - t[0]
    missing = max(0, int(round((duration_s - t[-1]) / dt)))
    return float((squared.sum() + missing * worst_error**2) / (squared.size + missing))


def bank_cost(history: dict[str, np.ndarray], bank_set_deg: float, duration_s: float) -> float:
    """The study's J (docs/method.md#the-cost-j): the mean squared bank error over the run (deg²), a
    run that ended early charged the bank loop's worst error (half a turn) for every sample
    it did not fly (`tracking_cost`)."""
    row = loop(BANK)
    return tracking_cost(history, row.column, bank_set_deg, duration_s, row.worst(bank_set_deg))


def window_rms(
    history: dict[str, np.ndarray], column: str, setpoint: float, window_s: tuple[float, float]
) -> float:
    """RMS error of ``column`` about ``setpoint`` over the metric window, in the column's
    unit; a run that ended before the window is charged over its last window-length, as
    `flight_metrics` does."""
    t = np.asarray(history["t_s"], float)
    departed = t[-1] < window_s[1] - 1e-9
    mask = _window(t, *window_s, departed)
    error = np.asarray(history[column], float)[mask] - setpoint
    return float(np.sqrt(np.mean(error**2)))


def case_metrics(
    history: dict[str, np.ndarray],
    scenario: Scenario,
    safety: Mapping[str, float],
    departure_reason: str = "",
    ranges: list[Range] | None = None,
) -> dict[str, float | bool | str]:
    """What the study records of a case's flight: `flight_metrics` over the scenario's
    window about its bank, judged by the config's ``safety`` thresholds (with the reason of
    an unsafe verdict), against the model's ``ranges`` of validity where given, and the
    study's J (``j``, `bank_cost`)."""
    metrics = flight_metrics(
        history,
        scenario.metric_window_s,
        scenario.bank_deg,
        safety["min_ps_fpm"],
        safety["max_phi_dev_deg"],
        departure_reason,
        ranges,
    )
    metrics["j"] = bank_cost(history, scenario.bank_deg, scenario.duration_s)
    return metrics
