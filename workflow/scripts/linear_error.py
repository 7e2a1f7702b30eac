"""Rule linear_error: the two models one geometry's linearization error is measured with
(msda.linear.reachability): at a tenth of the steps, and secant slopes over a significant
change of each state and input."""

from msda import joblog
from msda.aircraft.interface import control_limits_from_config
from msda.flight.loops import authorities
from msda.flight.simulate import load_fdm
from msda.flight.trim_result import read_trim
from msda.linear.linearize import linearize
from msda.linear.reachability import error_steps, linear_error_table
from msda.tables import write_table

log = joblog.start(snakemake.log[0])
p = snakemake.params
fdm = load_fdm(snakemake.input.aircraft, p.flight["dt_s"])
start = read_trim(snakemake.input.trim)
steps = error_steps(p.reachability, authorities(control_limits_from_config(p.aircraft)))
models = {
    name: linearize(fdm, start, state_steps=states, input_steps=inputs)
    for name, (states, inputs) in steps.items()
}
write_table(
    linear_error_table(models),
    snakemake.output[0],
    {"geometry": snakemake.wildcards.geometry, "steps": {k: list(v) for k, v in steps.items()}},
)
log.info("%s: %s", snakemake.wildcards.geometry, ", ".join(models))
