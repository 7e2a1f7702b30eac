"""A loop's controller gains, and how a flight reads them from a gains table.

`Gains` is what one loop's PID and lead-lag filter fly with; the gains table
(``results/gains/<geometry>/<state>.parquet``) is one row per loop (`msda.flight.loops.LOOPS`
order), written by the tune job (`msda.tuning.gains_table`). `read_gains_rows` reads its rows
back, checked, and `read_gains` and `gains_from_rows` the controllers for a flight.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from msda.flight.loops import LOOP_NAMES, NO_EFFECTOR

#: The controller's parameters r = [kp, ki, kd, c1, c2, c3, c4], in the gains table's order.
GAIN_NAMES = ("kp", "ki", "kd", "c1", "c2", "c3", "c4")
#: The lead-lag filter's coefficients of ``(c1 s + c2) / (c3 s + c4)``.
LEAD_LAG_NAMES = GAIN_NAMES[3:]
#: A gains row's gain margin of the final gains (dB; `msda.tuning.margins`).
MARGIN_COLUMNS = ("gain_margin_up_db", "gain_margin_down_db")
#: The unity filter a bypassed lead-lag holds (c3 = 0 would ring at the Nyquist frequency).
UNITY_FILTER = {"c1": 0.0, "c2": 1.0, "c3": 1.0, "c4": 1.0}


@dataclass(frozen=True)
class Gains:
    """One loop's controller: PID gains and lead-lag ``(c1 s + c2)/(c3 s + c4)``.

    Units: the loop's output unit (rad, or throttle fraction) per unit of its error (kt or
    deg), per second for ``ki``, times seconds for ``kd``. All four lead-lag coefficients
    zero means no lead-lag (the paper's convention).
    """

    kp: float = 0.0
    ki: float = 0.0
    kd: float = 0.0
    c1: float = 0.0
    c2: float = 0.0
    c3: float = 0.0
    c4: float = 0.0

    @property
    def uses_lead_lag(self) -> bool:
        return any((self.c1, self.c2, self.c3, self.c4))

    def as_dict(self) -> dict[str, float]:
        return {name: float(getattr(self, name)) for name in GAIN_NAMES}

    def as_array(self) -> np.ndarray:
        """``[kp, ki, kd, c1, c2, c3, c4]``, the order `msda.tuning.surrogate` flies."""
        return np.array([float(getattr(self, name)) for name in GAIN_NAMES])

    def scaled(self, factor: float) -> Gains:
        """These gains with the PID's three times ``factor`` and the filter unchanged: the
        loop gain times ``factor`` at every frequency."""
        return Gains(
            self.kp * factor, self.ki * factor, self.kd * factor, self.c1, self.c2, self.c3, self.c4
        )


def gains_from_rows(rows) -> dict[str, Gains]:
    """The controller of every loop that has an effector, from gains-table rows."""
    return {
        row["loop"]: Gains(**{c: float(row[c]) for c in GAIN_NAMES})
        for row in rows
        if row["effector"] != NO_EFFECTOR
    }


def read_gains_rows(path) -> list[dict]:
    """The rows of a gains table written by the tune rule.

    Raises
    ------
    msda.tables.TableError
        Naming the file if it is missing, unreadable, lacks the loop, effector or gain
        columns, holds a non-finite gain or names an unknown loop.
    """
    from msda.tables import read_rows, unusable

    rows = read_rows(path, columns=("loop", "effector"), finite=GAIN_NAMES)
    unknown = sorted({row["loop"] for row in rows} - set(LOOP_NAMES))
    if unknown:
        raise unusable(path, f"loop(s) {', '.join(map(str, unknown))} are not msda's loops")
    return rows


def read_gains(path) -> dict[str, Gains]:
    """The controllers of a gains table written by the tune rule (`read_gains_rows`)."""
    return gains_from_rows(read_gains_rows(path))


def margin_columns(rows, loop: str) -> dict[str, float]:
    """The gain margin (dB, NaN where not measured) of ``loop`` in gains-table rows, named
    for a flight summary: ``<loop>_gain_margin_up_db`` and ``<loop>_gain_margin_down_db``."""
    row = next(r for r in rows if r["loop"] == loop)
    return {f"{loop}_{name}": float(row[name]) for name in MARGIN_COLUMNS}
