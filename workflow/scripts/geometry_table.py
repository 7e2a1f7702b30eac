"""Rules aero_table, model_derivatives_table and flying_qualities_table: the per-geometry
one-row tables of their inputs in one table, one row per geometry in the inputs' order
(geometry-id order)."""

import pandas as pd

from msda import joblog
from msda.tables import read_table, write_table

log = joblog.start(snakemake.log[0])
table = pd.concat([read_table(path) for path in snakemake.input], ignore_index=True)
write_table(table, snakemake.output[0])
log.info("%d geometries", len(table))
