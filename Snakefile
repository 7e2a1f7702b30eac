# msda: multistate design analysis of a twin-engine aircraft.
# A table of contents; the rules live in workflow/rules/, one file per stage.
from snakemake.utils import min_version, validate

min_version("9.0")


configfile: "config/config.yaml"


validate(config, "config/schema.yaml")


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/aircraft.smk"
include: "workflow/rules/flight.smk"
include: "workflow/rules/reliability.smk"
include: "workflow/rules/report.smk"


rule all:
    input:
        FINAL_OUTPUTS,
        "results/manifest.json",
    default_target: True
