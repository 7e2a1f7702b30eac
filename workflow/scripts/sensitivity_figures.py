"""Rule sensitivity_figures: the normalized sensitivities of each expected value (the
paper's Figs. 11-13)."""

import pandas as pd

from msda.report.figures import save, sensitivity_figure

TITLES = {"eg_ps": "E_G(Ps)", "eg_phi_dev": "E_G(phi_dev)", "ea": "E_A"}
table = pd.read_parquet(snakemake.input[0])
for (metric, durations), png in zip(snakemake.params.durations.items(), snakemake.output):
    save(sensitivity_figure(table, metric, durations,
                            f"Normalized sensitivities of {TITLES[metric]}"), png)
open(snakemake.log[0], "w").write("wrote " + ", ".join(snakemake.output) + "\n")
