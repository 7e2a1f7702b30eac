"""Rule summary: results/summary.md, the headline numbers beside the published ones."""

import pandas as pd

from msda.report.summary import summary_markdown

i = snakemake.input
text = summary_markdown(pd.read_parquet(i.performance), pd.read_parquet(i.probabilities),
                        pd.read_parquet(i.expected), pd.read_parquet(i.sensitivities),
                        pd.read_parquet(i.reachability), snakemake.params.published,
                        snakemake.params.baseline)
with open(snakemake.output[0], "w") as f:
    f.write(text)
open(snakemake.log[0], "w").write(f"wrote {snakemake.output[0]}\n")
