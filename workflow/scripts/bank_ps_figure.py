"""Rule bank_ps_figure: mean bank against Ps, a panel per state (the paper's Fig. 10)."""

import pandas as pd

from msda.report.figures import bank_versus_ps_figure, save

p = snakemake.params
figure = bank_versus_ps_figure(pd.read_parquet(snakemake.input[0]), p.baseline,
                               p.safety["min_ps_fpm"], p.safety["max_phi_dev_deg"], p.bank_deg)
save(figure, snakemake.output[0])
open(snakemake.log[0], "w").write(f"wrote {snakemake.output[0]} and its PDF\n")
