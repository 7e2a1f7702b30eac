"""Rule comparison: every model's cases and ranked sensitivities in one table
(msda.report.variant_comparison)."""

from msda import joblog
from msda.report.variant_comparison import comparison_table
from msda.tables import read_table, write_table

log = joblog.start(snakemake.log[0])
i = snakemake.input
models = {
    name: (read_table(performance), read_table(sensitivities))
    for name, performance, sensitivities in zip(
        snakemake.params.models, i.performance, i.sensitivities, strict=True
    )
}
table = comparison_table(models)
write_table(table, snakemake.output[0])
log.info("%d rows, models %s", len(table), ", ".join(models))
