# msda: multistate design analysis of a twin-engine aircraft.
# A table of contents; the rules live in workflow/rules/, each file named for its rules, in
# the order the DAG runs them (docs/developing.md).
from snakemake.utils import min_version, validate

import msda.config
import msda.run
import msda.variants

min_version("9.0")


# The study's config, then the working directory's on top of it (the same file when run from
# here; `snakemake --directory .test` overlays the CI config, .test/config/config.yaml).
configfile: f"{workflow.basedir}/config/config.yaml"
configfile: "config/config.yaml"


# Snakemake keeps the last of two equal keys: refuse them in every file it loaded (this one
# and each --configfile) before the merged config is validated.
msda.config.check_config_files(workflow.configfiles)
validate(config, "config/schema.yaml")


report: "workflow/report/workflow.rst"


# The run record (msda.run): which jobs are this run's, so that `msda recover` can end them
# if this snakemake process is killed, and a new run never starts beside them.
onstart:
    msda.run.start()


onsuccess:
    msda.run.finish()


onerror:
    msda.run.finish()


include: "workflow/rules/common.smk"
include: "workflow/rules/aero.smk"
include: "workflow/rules/flight_model.smk"
include: "workflow/rules/tune.smk"
include: "workflow/rules/fly.smk"
include: "workflow/rules/linear.smk"
include: "workflow/rules/flying_qualities.smk"
include: "workflow/rules/reliability.smk"
include: "workflow/rules/report.smk"
include: "workflow/rules/comparison.smk"
include: "workflow/rules/manifests.smk"


# What each rule reads, as its params and inputs record it, against msda.variants' one
# declaration, which decides what a model variant reruns: they may not drift apart.
msda.variants.check_declarations(
    {r.name: rule_reads(r) for r in workflow.rules if r.name != "all"}
)


rule all:
    input:
        ALL_OUTPUTS,
    default_target: True
