# The variants' fan-in (docs/method.md#the-comparison): every model variant beside the main
# model, into results/variants/: the comparison table, which Table 2 entry causes the largest
# disagreements (measured), the figure and the summary. Run only when config `variants`
# names one.

#: The comparison's folder and the paths of its outputs.
COMPARISON = variants.VARIANTS_ROOT
MAIN_ONLY = variants.MAIN_ROOT


rule comparison:
    input:
        performance=output_of_every_model("performance", "{root}/performance.parquet", unique=False),
        sensitivities=output_of_every_model(
            "sensitivities", "{root}/sensitivities.parquet", unique=False
        ),
    output:
        f"{COMPARISON}/comparison.parquet",
    params:
        models=model_names,
    log:
        f"{COMPARISON}/logs/comparison.log",
    benchmark:
        f"{COMPARISON}/benchmarks/comparison.tsv"
    script:
        "../scripts/comparison.py"


#: The aero stage's tables the attribution builds a case's aircraft from, by name.
AERO_TABLES = ("derivatives", "alpha_sweep", "polar", "alpha_beta", "fin", "mass")


rule attribution:
    input:
        comparison=output_of("comparison", f"{COMPARISON}/comparison.parquet", model=MAIN_ONLY),
        aero=output_of_every_model(
            "aero", "{root}/aero/{geometry}/{table}.parquet", geometry=GEOMETRIES, table=AERO_TABLES
        ),
        warm=output_of(
            "tune",
            "{root}/gains/baseline/{state}.parquet",
            when="tuning.refine.warm_start",
            model=MAIN_ONLY,
            state=STATES,
        ),
    output:
        f"{COMPARISON}/attribution.parquet",
    params:
        config=setting(model=MAIN_ONLY),
        schema=constant(f"{workflow.basedir}/config/schema.yaml"),
        aero=aero_tables_by_model,
        warm=main_warm_starts,
    log:
        f"{COMPARISON}/logs/attribution.log",
        timing=f"{COMPARISON}/logs/attribution.timing.json",
    benchmark:
        f"{COMPARISON}/benchmarks/attribution.tsv"
    script:
        "../scripts/attribution.py"


rule comparison_figure:
    input:
        output_of("comparison", f"{COMPARISON}/comparison.parquet", model=MAIN_ONLY),
    output:
        report(f"{COMPARISON}/comparison.png", caption="../report/comparison.rst",
               category="Model variants"),
        f"{COMPARISON}/comparison.pdf",
    params:
        baseline=constant(BASELINE),
        models=model_thresholds,
        durations=setting("report.sensitivity_durations_h", model=MAIN_ONLY),
        top=setting("comparison.top_sensitivities", model=MAIN_ONLY),
    log:
        f"{COMPARISON}/logs/comparison_figure.log",
    benchmark:
        f"{COMPARISON}/benchmarks/comparison_figure.tsv"
    script:
        "../scripts/comparison_figure.py"


rule comparison_summary:
    input:
        comparison=output_of("comparison", f"{COMPARISON}/comparison.parquet", model=MAIN_ONLY),
        attribution=output_of("attribution", f"{COMPARISON}/attribution.parquet", model=MAIN_ONLY),
    output:
        markdown=f"{COMPARISON}/summary.md",
        html=report(f"{COMPARISON}/summary.html", caption="../report/comparison_summary.rst",
                    category="Model variants"),
    params:
        variants=variant_accounts,
        comparison=setting("comparison", model=MAIN_ONLY),
    log:
        f"{COMPARISON}/logs/comparison_summary.log",
    benchmark:
        f"{COMPARISON}/benchmarks/comparison_summary.tsv"
    script:
        "../scripts/comparison_summary.py"
