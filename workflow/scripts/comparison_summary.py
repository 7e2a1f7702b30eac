"""Rule comparison_summary: results/variants/summary.md, every variant beside the main model
(msda.report.variant_comparison), and the same as an HTML page for the report."""

from msda import joblog
from msda.report.pages import markdown_page
from msda.report.variant_comparison import comparison_markdown
from msda.tables import read_table, write_text

log = joblog.start(snakemake.log[0])
p = snakemake.params
text = comparison_markdown(
    read_table(snakemake.input.comparison),
    read_table(snakemake.input.attribution),
    p.variants,
    p.comparison["attribution"]["disagreements"],
)
for path, content in (
    (snakemake.output.markdown, text),
    (snakemake.output.html, markdown_page(text)),
):
    write_text(content, path)
    log.info("wrote %s", path)
