# Per (geometry, state): the scenario flight with the tuned gains, its summary (metrics,
# verdict, validity) and its replay script.


rule fly:
    wildcard_constraints:
        root=roots("fly"),
    input:
        aircraft=output_of("flight_model", "{root}/aircraft/{geometry}"),
        trim=output_of("flight_model", "{root}/trim/{geometry}.json"),
        gains=output_of("tune", "{root}/gains/{geometry}/{state}.parquet"),
        # the stall angle and the tables' extent bound the model's ranges of validity
        derivatives=output_of("aero", "{root}/aero/{geometry}/derivatives.parquet"),
        alpha_beta=output_of("aero", "{root}/aero/{geometry}/alpha_beta.parquet"),
    output:
        history="{root}/flights/{geometry}/{state}.parquet",
        summary="{root}/flights/{geometry}/{state}.summary.parquet",
        script="{root}/scripts/{geometry}/{state}.xml",
    params:
        state=state_spec,
        scenario=setting("scenario"),
        flight=setting("flight"),
        safety=setting("safety"),
        validity=setting("validity"),
    log:
        "{root}/logs/fly/{geometry}/{state}.log",
        timing="{root}/logs/fly/{geometry}/{state}.timing.json",
    benchmark:
        "{root}/benchmarks/fly/{geometry}/{state}.tsv"
    script:
        "../scripts/fly.py"
