"""Rule tune: Ziegler-Nichols gains of every loop of one (geometry, state), refined to a
verified optimum where they miss their tolerance, and the refined loops' gain margins
(msda.tuning.tune)."""

import time

from msda import joblog
from msda.flight.gains import read_gains
from msda.tables import write_rows
from msda.timings import write_timings
from msda.tuning.tune import tune_gains

log = joblog.start(snakemake.log[0])
STARTED = time.perf_counter()  # after the imports: the benchmark counts those as start-up
p = snakemake.params
geometry, state = snakemake.wildcards.geometry, snakemake.wildcards.state
warm = None
if hasattr(snakemake.input, "warm"):
    warm = read_gains(snakemake.input.warm)
    log.info("warm start from %s: %s", snakemake.input.warm, warm)
result = tune_gains(
    snakemake.input.aircraft,
    snakemake.input.trim,
    snakemake.input.linear,
    p.state,
    {"aircraft": p.aircraft, "scenario": p.scenario, "flight": p.flight, "tuning": p.tuning},
    warm,
)
for loop, t in result.tuned.items():
    log.info("%s -> %s: %s %s", loop, t.effector, t.method, t.gains)
refinement = result.refinement
if refinement.note:
    log.info("%s", refinement.note)
for loop, account in refinement.loops.items():
    for line in account.log:
        log.info("%s", line)
    log.info("%s: %s", loop, account.note)
for loop, margin in result.margins.items():
    log.info(
        "%s: gain margin %.2f dB up, %.2f dB down (%d flights)",
        loop,
        margin.up_db,
        margin.down_db,
        margin.flights,
    )
log.info(
    "J (the mean squared bank error, deg^2): Ziegler-Nichols %.6g, final %.6g",
    refinement.j_zn,
    refinement.j_opt,
)
write_rows(
    result.rows,
    snakemake.output[0],
    {
        "geometry": geometry,
        "state": state,
        "note": refinement.note,
        "j_zn": refinement.j_zn,
        "j_opt": refinement.j_opt,
    },
)
write_timings(
    snakemake.log.timing,
    flights=result.case.simulator.flights,
    jsbsim_s=result.case.simulator.stepping_s,
    surrogate_s=result.surrogate.flying_s,
    script_s=time.perf_counter() - STARTED,
)
