"""Rule aero_table: one row per geometry, in geometry-id order."""

import logging

import pandas as pd

from msda.tables import read_table, write_table

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO, filemode="w")
table = pd.concat([read_table(path) for path in snakemake.input], ignore_index=True)
write_table(table, snakemake.output[0])
logging.info("%d geometries", len(table))
