"""Rule reachability: every (geometry, state)'s distance to the nearest unreachable pair,
judged against its linear model's own error (msda.linear.reachability)."""

from msda import joblog
from msda.aircraft.interface import control_limits_from_config
from msda.flight.loops import authorities
from msda.linear.linearize import model_from_table
from msda.linear.reachability import error_models_from_table, reachability_table
from msda.tables import read_metadata, read_table, write_table

log = joblog.start(snakemake.log[0])
p = snakemake.params
limits = control_limits_from_config(p.aircraft)
models = {
    geometry: (
        model_from_table(read_table(path)),
        bool(read_metadata(path)["trim_converged"]),
        error_models_from_table(read_table(errors)),
    )
    for geometry, path, errors in zip(
        p.geometries, snakemake.input.linear, snakemake.input.errors, strict=True
    )
}
table = reachability_table(models, p.states, p.effectors, authorities(limits), p.reachability)
for row in table.itertuples():
    log.info(
        "%s %s [%s]: distance %.3g (numerical error %.3g, linearization error %.3g): %s",
        row.geometry,
        row.state,
        row.inputs,
        row.distance,
        row.numerical_error,
        row.linearization_error,
        row.verdict or row.note,
    )
write_table(table, snakemake.output[0], {"settings": p.reachability})
