"""How far a tuned loop is from departure: its gain margin, flown in JSBSim
(docs/method.md#gain-margin).

The loop's PID gains are multiplied by a factor ``k`` (the lead-lag filter unchanged, so
the loop gain changes by ``k`` at every frequency) and the case is flown at the study's
step. The margin up is the largest increase ``20 log10 k`` (dB), at most ``limit_db``, at
which the flight does not depart (the flight's own departure test, `msda.flight.simulate`),
and the margin down the largest decrease, likewise. A linear loop's classical gain margin
is the factor at which its closed loop becomes neutrally stable; this one is the factor at
which the aircraft departs, saturations, the engine cut and every nonlinearity of the
flight included, so it is the margin of the verdict the flight gives.

MIL-F-9490D (flight control systems, its stability-margin requirements) asks 6 dB of gain
margin, up and down, of a loop below the first aeroelastic mode: config ``tuning.margin``.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass

from msda.flight.case import Case
from msda.flight.gains import Gains


@dataclass(frozen=True)
class MarginSettings:
    """Config ``tuning.margin``: the largest factor tried (dB) and the bisection's
    resolution (dB)."""

    limit_db: float
    resolution_db: float

    @classmethod
    def from_config(cls, margin: Mapping) -> MarginSettings:
        return cls(float(margin["limit_db"]), float(margin["resolution_db"]))


@dataclass(frozen=True)
class GainMargin:
    """A loop's gain margin (dB) up and down, and the flights it took.

    ``up_db`` equal to the settings' ``limit_db`` means at least that much: the flight at
    the limit did not depart. NaN where the loop's own flight departs (nothing to keep).
    """

    up_db: float
    down_db: float
    flights: int

    @classmethod
    def undefined(cls) -> GainMargin:
        return cls(math.nan, math.nan, 0)


def factor(db: float) -> float:
    """The gain factor of ``db`` decibels."""
    return 10.0 ** (db / 20.0)


def gain_margin(departs: Callable[[float], bool], settings: MarginSettings) -> GainMargin:
    """The gain margin of a loop whose own flight (factor 1) does not depart.

    ``departs(k)`` flies the case with the loop's PID gains times ``k`` and says whether it
    departs. Each sense first flies the limit; if that departs, the transition between 0 dB
    (flown: no departure) and the limit is bisected until the bracket is no wider than
    ``resolution_db``, and the margin is its lower end (the largest factor flown that
    did not depart). Departure is taken to be monotonic in the factor between 1 and the
    limit; where it is not, the margin is that of one transition, not the smallest.
    """
    flights = 0
    margins = []
    for sense in (1.0, -1.0):
        flights += 1
        if not departs(factor(sense * settings.limit_db)):
            margins.append(settings.limit_db)
            continue
        safe, unsafe = 0.0, settings.limit_db
        while unsafe - safe > settings.resolution_db:
            middle = 0.5 * (safe + unsafe)
            flights += 1
            if departs(factor(sense * middle)):
                unsafe = middle
            else:
                safe = middle
        margins.append(safe)
    return GainMargin(margins[0], margins[1], flights)


def loop_margins(
    case: Case,
    gains: Mapping[str, Gains],
    loops: Iterable[str],
    departed: bool,
    settings: MarginSettings,
) -> dict[str, GainMargin]:
    """The gain margin of each of ``loops`` in ``case`` flown with ``gains`` (the other
    loops as they are); undefined for all where that flight ``departed``."""
    margins = {}
    for name in loops:
        if departed:
            margins[name] = GainMargin.undefined()
            continue

        def departs(k: float, name: str = name) -> bool:
            return case.fly({**gains, name: gains[name].scaled(k)}).departed

        margins[name] = gain_margin(departs, settings)
    return margins
