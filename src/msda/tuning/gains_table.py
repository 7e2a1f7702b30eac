"""The gains table the tune job writes: one row per loop (`msda.flight.loops.LOOPS` order)
with the final gains, the Ziegler-Nichols ones, the relay's result, the refinement's account
and the gain margin of the final gains. A flight reads it back with `msda.flight.gains`.
"""

from __future__ import annotations

from msda.flight.gains import MARGIN_COLUMNS, Gains
from msda.flight.loops import LOOP_NAMES, NO_EFFECTOR
from msda.tuning.margins import GainMargin
from msda.tuning.refinement import Refinement
from msda.tuning.relay import TunedLoop


def _flight_columns(flight, suffix: str) -> dict:
    """Whether, when (s) and why a flight departed, its columns named with ``suffix``."""
    return {
        f"departed{suffix}": flight.departed,
        f"departure_time{suffix}_s": flight.departure_time_s,
        f"departure_reason{suffix}": flight.departure_reason,
    }


def gains_table(
    tuned: dict[str, TunedLoop],
    refinement: Refinement,
    tolerance_rms: dict[str, float],
    margins: dict[str, GainMargin],
) -> list[dict]:
    """One row per loop for the gains table: the final and the Ziegler-Nichols gains, the
    relay's result, what refinement did and found, and the gain margin (dB, NaN where not
    measured: `msda.tuning.margins`) of the final gains."""
    rows = []
    for loop in LOOP_NAMES:
        t, r = tuned[loop], refinement.loops[loop]
        margin = margins.get(loop, GainMargin.undefined())
        relay = t.relay
        rows.append(
            {
                "loop": loop,
                "effector": t.effector or NO_EFFECTOR,
                **refinement.gains.get(loop, Gains()).as_dict(),
                **{f"{name}_zn": value for name, value in t.gains.as_dict().items()},
                "tuned": relay is not None and relay.oscillated,
                "method": t.method,
                "ultimate_gain": relay.ultimate_gain if relay else 0.0,
                "ultimate_period_s": relay.ultimate_period_s if relay else 0.0,
                "relay_sign": relay.sign if relay else 0.0,
                "limit_cycle_amplitude": relay.amplitude if relay else 0.0,
                "j_zn": refinement.j_zn,
                "j_opt": refinement.j_opt,
                **_flight_columns(refinement.zn_flight, "_zn"),
                **_flight_columns(refinement.final_flight, ""),
                "refined": r.refined,
                "refinement": r.note,
                "tolerance_rms": tolerance_rms[loop],
                "rms_zn": r.rms_zn,
                "rms_final": r.rms,
                "loop_j_before": r.loop_j_before,
                "loop_j_after": r.loop_j_after,
                "j_surrogate": r.j_surrogate,
                "evaluations": r.evaluations,
                "surrogate_evaluations": r.surrogate_evaluations,
                "starts": r.starts,
                "abandoned_starts": r.abandoned_starts,
                "unfinished_starts": r.unfinished_starts,
                "candidate_flights": r.candidate_flights,
                "first_start_flights": r.first_start_flights,
                "first_start_j": r.first_start_j,
                "result_start": r.result_start,
                "widenings": r.widenings,
                "converged": r.converged,
                "stop_reason": r.stop_reason,
                "poll_step": r.poll_step,
                "j_spread": r.j_spread,
                "gain_spread": r.gain_spread,
                "near_optimal_starts": r.near_optimal_starts,
                MARGIN_COLUMNS[0]: margin.up_db,
                MARGIN_COLUMNS[1]: margin.down_db,
                "margin_flights": margin.flights,
            }
        )
    return rows
