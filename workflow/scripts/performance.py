"""Rule performance: the 184 flight summaries as one table."""

from msda.reliability.expected import performance_table
from msda.tables import read_table, write_table

p = snakemake.params
table = performance_table([read_table(f) for f in snakemake.input], p.geometries, p.states)
write_table(table, snakemake.output[0])
with open(snakemake.log[0], "w") as log:
    log.write(f"{len(table)} cases, {int(table['safe'].sum())} safe\n")
