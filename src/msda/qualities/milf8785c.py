"""MIL-F-8785C flying-qualities levels of the bare airframe's modes, for a Class II airplane
(medium weight, low-to-medium manoeuvrability: a light or medium transport such as the
King Air 200, 1.3) in Flight Phase Category B (climb and cruise: gradual manoeuvres without
precision tracking, 1.5).

Source: MIL-F-8785C, "Military Specification: Flying Qualities of Piloted Airplanes",
5 November 1980 (page numbers are the PDF pages of the everyspec.com scan). Level 1 is best;
a value worse than Level 3 is returned as 4.

- Short-period damping, 3.2.2.1.2, Table IV (p. 13), Category B: Level 1 0.30-2.00, Level 2
  0.20-2.00, Level 3 at least 0.15.
- Short-period frequency, 3.2.2.1.1, Figure 2 (p. 15), Category B: its boundaries are lines of
  constant CAP = omega_sp^2 / (n/alpha) ((rad/s)^2 per g/rad): Level 1 0.085-3.6, Level 2
  0.038-10; the Level 3 boundary is the Level 2 lower line extended.
- Phugoid, 3.2.1.2: Level 1 zeta at least 0.04, Level 2 at least 0, Level 3 a time to
  double of at least 55 s.
- Dutch roll, 3.3.1.1, Table VI (p. 22), Category B, all classes: minimum zeta 0.08 / 0.02 / 0,
  minimum zeta omega_n 0.15 / 0.05 / none (rad/s), minimum omega_n 0.4 rad/s at every level.
  Where omega_n^2 |phi/beta| exceeds 20 (rad/s)^2 the zeta omega_n minima rise by
  0.014 / 0.009 / 0.005 times (omega_n^2 |phi/beta| - 20).
- Roll mode, 3.3.1.2, Table VII (p. 23), Category B: time constant at most 1.4 / 3.0 / 10 s.
- Spiral, 3.3.1.3, Table VIII (p. 23), Category B: a divergent spiral's time to double at
  least 20 / 8 / 4 s; a convergent one is Level 1.
- Coupled roll-spiral oscillation, 3.3.1.4 (p. 23): zeta omega_n at least 0.5 / 0.3 / 0.15.

Two of these are printed differently in secondary copies (a textbook table gives 12 s for the
Level 2 spiral, another 0.02 for the Level 3 Dutch-roll zeta); the values above are the
specification's own Tables VI and VIII (docs/method.md#flying-qualities).
"""

from __future__ import annotations

import math

#: Worse than Level 3.
WORSE = 4
#: Short period, Table IV, Category B: (min, max) zeta per level.
SHORT_PERIOD_ZETA = ((0.30, 2.00), (0.20, 2.00), (0.15, math.inf))
#: Short period, Figure 2, Category B: (min, max) CAP per level, (rad/s)^2 / (g/rad).
SHORT_PERIOD_CAP = ((0.085, 3.6), (0.038, 10.0), (0.038, math.inf))
#: Phugoid, 3.2.1.2: minimum zeta at Levels 1 and 2; minimum time to double at Level 3 (s).
PHUGOID_ZETA = (0.04, 0.0)
PHUGOID_LEVEL3_DOUBLE_S = 55.0
#: Dutch roll, Table VI, Category B: minimum zeta, zeta omega_n (rad/s), omega_n (rad/s).
DUTCH_ROLL_ZETA = (0.08, 0.02, 0.0)
DUTCH_ROLL_ZETA_WN = (0.15, 0.05, 0.0)
DUTCH_ROLL_WN = (0.4, 0.4, 0.4)
#: Dutch roll, 3.3.1.1: the zeta omega_n minima rise by these times (omega_n^2 |phi/beta| - 20).
DUTCH_ROLL_PHI_BETA_SLOPE = (0.014, 0.009, 0.005)
DUTCH_ROLL_PHI_BETA_THRESHOLD = 20.0
#: Roll mode, Table VII, Category B: maximum time constant (s).
ROLL_TAU_S = (1.4, 3.0, 10.0)
#: Spiral, Table VIII, Category B: minimum time to double (s).
SPIRAL_DOUBLE_S = (20.0, 8.0, 4.0)
#: Coupled roll-spiral, 3.3.1.4: minimum zeta omega_n (rad/s).
ROLL_SPIRAL_ZETA_WN = (0.5, 0.3, 0.15)


def _first(passes) -> int:
    """The best level (1, 2, 3) whose test passes, else `WORSE`."""
    for level, ok in enumerate(passes, start=1):
        if ok:
            return level
    return WORSE


def _within(value: float, bands) -> int:
    return _first(lo <= value <= hi for lo, hi in bands)


def short_period_zeta_level(zeta: float) -> int:
    return _within(zeta, SHORT_PERIOD_ZETA)


def short_period_cap_level(cap: float) -> int:
    return _within(cap, SHORT_PERIOD_CAP)


def phugoid_level(zeta: float, wn_rad_s: float) -> int:
    """Levels 1-2 by damping; Level 3 by the time to double of an unstable phugoid."""
    level = _first(zeta >= z for z in PHUGOID_ZETA)
    if level != WORSE:
        return level
    sigma = -zeta * wn_rad_s
    return 3 if math.log(2.0) / sigma >= PHUGOID_LEVEL3_DOUBLE_S else WORSE


def dutch_roll_zeta_wn_minimum(level: int, wn_rad_s: float, phi_beta: float) -> float:
    """The zeta omega_n minimum of ``level``, raised where omega_n^2 |phi/beta| > 20."""
    x = wn_rad_s**2 * phi_beta
    raise_by = DUTCH_ROLL_PHI_BETA_SLOPE[level - 1] * max(0.0, x - DUTCH_ROLL_PHI_BETA_THRESHOLD)
    return DUTCH_ROLL_ZETA_WN[level - 1] + raise_by


def dutch_roll_levels(zeta: float, wn_rad_s: float, phi_beta: float) -> dict[str, int]:
    """The Dutch roll's level by each of its three requirements."""
    return {
        "zeta": _first(zeta >= z for z in DUTCH_ROLL_ZETA),
        "zeta_wn": _first(
            zeta * wn_rad_s >= dutch_roll_zeta_wn_minimum(level, wn_rad_s, phi_beta)
            for level in (1, 2, 3)
        ),
        "wn": _first(wn_rad_s >= w for w in DUTCH_ROLL_WN),
    }


def roll_level(tau_s: float) -> int:
    """A divergent roll mode (negative time constant) is worse than Level 3."""
    return _first(0.0 < tau_s <= t for t in ROLL_TAU_S)


def spiral_level(eigenvalue_real: float) -> int:
    if eigenvalue_real <= 0.0:
        return 1
    return _first(math.log(2.0) / eigenvalue_real >= t for t in SPIRAL_DOUBLE_S)


def roll_spiral_level(zeta: float, wn_rad_s: float) -> int:
    return _first(zeta * wn_rad_s >= z for z in ROLL_SPIRAL_ZETA_WN)
