"""Rule expected: E_G(Ps), E_G(phi_dev) and E_A per geometry and mission duration."""

import pandas as pd

from msda.reliability.expected import expected_table
from msda.tables import write_table

table = expected_table(pd.read_parquet(snakemake.input.performance),
                       pd.read_parquet(snakemake.input.probabilities), snakemake.params.baseline)
write_table(table, snakemake.output[0])
with open(snakemake.log[0], "w") as log:
    log.write(table[table["perturbed"] == "none"].to_string() + "\n")
