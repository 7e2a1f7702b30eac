"""Rule flight_model: the JSBSim aircraft folder of one geometry (with its trimmed start as the
folder's initialize file), the trim, the linearization there, and the derivatives the
aircraft is built from (anchored to the paper's Table 2 where config anchoring.table2 says
so: docs/method.md#table-2-anchoring)."""

import time

import pandas as pd

from msda import joblog
from msda.aircraft.anchoring import table2_per_rad
from msda.aircraft.geometry import build
from msda.aircraft.jsbsim_model import AeroTables
from msda.aircraft.mass import groups_from_table
from msda.flight.flight_model import Anchor, build_flight_model
from msda.flight.trim_result import write_trim
from msda.linear.linearize import linear_table, linearize
from msda.tables import read_table, write_table
from msda.timings import write_timings

log = joblog.start(snakemake.log[0])
p = snakemake.params
name = snakemake.wildcards.geometry
folder = snakemake.output.aircraft
tables = AeroTables(
    derivatives=read_table(snakemake.input.derivatives).iloc[0].to_dict(),
    alpha_sweep=read_table(snakemake.input.alpha_sweep),
    polar=read_table(snakemake.input.polar),
    alpha_beta=read_table(snakemake.input.alpha_beta),
    fin=read_table(snakemake.input.fin),
)
anchor = None
if p.anchoring["table2"]:
    baseline = read_table(snakemake.input.anchor).iloc[0].to_dict()
    anchor = Anchor(baseline, table2_per_rad(p.table2))
started = time.perf_counter()
fdm, start, built = build_flight_model(
    folder,
    tables,
    build(p.aircraft, p.design),
    groups_from_table(read_table(snakemake.input.mass)),
    p.aircraft,
    p.scenario,
    p.flight["dt_s"],
    anchor,
)
build_s = time.perf_counter() - started
write_trim(start, snakemake.output.trim)
write_timings(snakemake.log.timing, build_s=build_s)
log.info(
    "%s trim: converged %s, alpha %.3f deg, gamma %.3f deg, climb %.0f fpm, "
    "residuals %.2e ft/s2 %.2e rad/s2, %d evaluations; aircraft written and trimmed in %.2f s",
    name,
    start.converged,
    start.alpha_deg,
    start.gamma_deg,
    start.climb_rate_fpm,
    start.linear_residual_ft_s2,
    start.angular_residual_rad_s2,
    start.evaluations,
    build_s,
)
if not start.converged:
    log.warning(
        "%s: the climbing-turn trim did not converge; flights start from its best point", name
    )
write_table(
    linear_table(linearize(fdm, start)),
    snakemake.output.linear,
    {"geometry": name, "trim_converged": start.converged},
)
write_table(
    pd.DataFrame(
        [{"geometry": name, "anchoring": "table2" if anchor else "none", **built.derivatives}]
    ),
    snakemake.output.derivatives,
    {"geometry": name},
)
