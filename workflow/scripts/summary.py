"""Rule summary: results/summary.md, the headline numbers beside the published ones, and the
same as an HTML page for the report."""

from msda import joblog
from msda.report.pages import markdown_page
from msda.report.summary import SummaryTables, summary_markdown
from msda.tables import read_table, write_text

log = joblog.start(snakemake.log[0])
i = snakemake.input
tables = SummaryTables(
    performance=read_table(i.performance),
    probabilities=read_table(i.probabilities),
    expected=read_table(i.expected),
    sensitivities=read_table(i.sensitivities),
    reachability=read_table(i.reachability),
    flying_qualities=read_table(i.flying_qualities),
    checks=read_table(i.checks),
)
text = summary_markdown(
    tables,
    snakemake.params.published,
    snakemake.params.baseline,
    snakemake.params.safety,
    snakemake.params.margin_limit_db,
)
for path, content in (
    (snakemake.output.markdown, text),
    (snakemake.output.html, markdown_page(text)),
):
    write_text(content, path)
    log.info("wrote %s", path)
