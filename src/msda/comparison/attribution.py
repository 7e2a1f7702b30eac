"""Which Table 2 entry makes a case of the paper's aircraft differ from msda's, found by
measurement (docs/method.md#the-comparison).

For a case on which a variant that anchors to the paper's Table 2 disagrees with the main
model, each entry is anchored alone (`msda.flight.flight_model.Anchor` with that entry;
everything else msda's own), and the case's aircraft is built, trimmed, tuned and flown as
the study does (`measure`). What the entry explains is where it moves the case between the
main model's result and the variant's (`fractions`).

The entries are measured in the order of how much anchoring changes them at the case's
geometry (`entry_order`), and the cases in turn, one entry of each before the next of any
(`plan`), within a budget of measurements that the config sets: a count, not seconds, so
that the same config gives the same table on any machine; every entry past the budget is
listed as not measured.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

from msda.aircraft.anchoring import REFERENCE, anchored_derivatives
from msda.aircraft.geometry import AircraftGeometry
from msda.aircraft.interface import aircraft_folder
from msda.aircraft.jsbsim_model import AeroTables
from msda.flight.flight_model import Anchor, build_flight_model
from msda.flight.gains import Gains
from msda.flight.metrics import case_metrics
from msda.flight.scenario import Scenario
from msda.flight.trim_result import write_trim
from msda.flight.validity import geometry_bounds, resolve
from msda.linear.linearize import linear_table, linearize
from msda.tables import write_table
from msda.tuning.tune import tune_gains

#: The attribution table's columns (results/variants/attribution.parquet): per variant, its
#: disagreement's rank, case and Table 2 entry, whether and in what order it was measured,
#: both models' results, the measured one and the fractions it explains (`fractions`).
COLUMNS = (
    "variant",
    "disagreement",
    "geometry",
    "state",
    "entry",
    "order",
    "measured",
    "note",
    "safe_main",
    "safe_variant",
    "safe",
    "departed",
    "ps_main_fpm",
    "ps_variant_fpm",
    "ps_fpm",
    "phi_dev_main_deg",
    "phi_dev_variant_deg",
    "phi_dev_deg",
    "fraction_ps_fpm",
    "fraction_phi_dev_deg",
    "fraction",
)


def entry_order(own: Mapping[str, float], anchored: Mapping[str, float]) -> list[str]:
    """The Table 2 entries, the one anchoring changes most first: by ``|anchored - own| /
    |own|`` at one geometry (Table 2's order among equals)."""

    def change(key):
        return abs(anchored[key] - own[key]) / abs(own[key]) if own[key] else math.inf

    return sorted(REFERENCE, key=lambda key: -change(key))


@dataclass(frozen=True)
class Planned:
    """One entry of one case, in the order measured; ``order`` is None past the budget."""

    case: int
    entry: str
    order: int | None


def attribution_table(rows: Sequence[Mapping]):
    """The attribution table of its rows (`COLUMNS`; a row not measured has no results)."""
    import pandas as pd

    table = pd.DataFrame(list(rows), columns=list(COLUMNS))
    table["order"] = table["order"].astype("Int64")
    table["disagreement"] = table["disagreement"].astype("Int64")
    for column in ("measured", "safe_main", "safe_variant", "safe", "departed"):
        table[column] = table[column].astype("boolean")
    for column in COLUMNS[12:]:
        table[column] = table[column].astype(float)
    table["note"] = table["note"].fillna("").astype(str)
    return table


def plan(entries_per_case: Sequence[Sequence[str]], budget: int) -> list[Planned]:
    """Every (case, entry), each case's entries in their given order, taken one entry of
    every case before the next entry of any (so a small budget still tries each case's most
    changed entries), the first ``budget`` of them numbered, the rest not."""
    out, taken = [], 0
    depth = max((len(e) for e in entries_per_case), default=0)
    for k in range(depth):
        for case, entries in enumerate(entries_per_case):
            if k < len(entries):
                order = taken if taken < budget else None
                taken += order is not None
                out.append(Planned(case, entries[k], order))
    return out


def fractions(
    main: Mapping[str, float],
    variant: Mapping[str, float],
    measured: Mapping[str, float],
    scales: Mapping[str, float],
) -> dict[str, float]:
    """How far one measurement moves the case from the main model's result towards the
    variant's, per metric (``ps_fpm``, ``phi_dev_deg``: ``(measured - main) / (variant -
    main)``, NaN where the two models agree) and together (``fraction``: the projection on
    the main-to-variant difference with each metric in units of ``scales``, the safety
    thresholds the verdict is decided on). 1 is the whole difference, 0 none."""
    out, dot, norm = {}, 0.0, 0.0
    for key, scale in scales.items():
        difference = variant[key] - main[key]
        moved = measured[key] - main[key]
        out[f"fraction_{key}"] = moved / difference if difference else math.nan
        dot += moved * difference / scale**2
        norm += difference**2 / scale**2
    out["fraction"] = dot / norm if norm else math.nan
    return out


@dataclass(frozen=True)
class CaseModel:
    """One geometry's aero stage as the flight_model rule reads it, and the baseline's
    derivatives its anchoring adds increments to."""

    tables: AeroTables
    geometry: AircraftGeometry
    mass_groups: Mapping[str, tuple[float, float, float, float]]
    baseline: Mapping[str, float]


def anchored_in(model: CaseModel, table2: Mapping[str, float]) -> dict[str, float]:
    """The geometry's derivatives with every entry of ``table2`` anchored (per rad)."""
    return anchored_derivatives(model.tables.derivatives, model.baseline, table2)


def measure(
    workdir: str | Path,
    geometry_id: str,
    model: CaseModel,
    entries: Mapping[str, float],
    state: dict,
    settings: Mapping[str, Mapping],
    warm: dict[str, Gains] | None,
) -> dict:
    """One case with the Table 2 ``entries`` anchored (per rad; the others msda's own),
    built, trimmed, tuned and flown as rules ``aircraft``, ``tune`` and ``fly`` do, under
    ``workdir``.

    Parameters
    ----------
    state : dict
        `msda.config.Study.state_entry`.
    settings : mapping
        The config sections ``aircraft``, ``scenario``, ``flight``, ``tuning``, ``safety``
        and ``validity`` of the model.
    warm : dict or None
        The warm start of the refinement (the main model's baseline gains for the state).

    Returns
    -------
    dict
        `msda.flight.metrics.case_metrics` of the flight.
    """
    # named by the geometry, as the study's: the refinement seeds its starts by the case
    folder = aircraft_folder(Path(workdir), geometry_id)
    fdm, start, _ = build_flight_model(
        folder,
        model.tables,
        model.geometry,
        model.mass_groups,
        settings["aircraft"],
        settings["scenario"],
        settings["flight"]["dt_s"],
        Anchor(model.baseline, dict(entries)),
    )
    trim = write_trim(start, Path(workdir) / f"{geometry_id}.trim.json")
    linear = Path(workdir) / f"{geometry_id}.linear.parquet"
    write_table(linear_table(linearize(fdm, start)), linear)
    tuned = tune_gains(folder, trim, linear, state, settings, warm)
    flight = tuned.case.fly(tuned.gains)
    bounds = geometry_bounds(model.tables.derivatives, model.tables.alpha_beta)
    return case_metrics(
        flight.history,
        Scenario.from_config(settings["scenario"]),
        settings["safety"],
        flight.departure_reason,
        resolve(settings["validity"], bounds),
    )
