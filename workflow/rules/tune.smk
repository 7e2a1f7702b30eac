# Per (geometry, state): the gains of every loop (Ziegler-Nichols from a relay experiment,
# refined where they miss their tolerance) and their gain margins.


rule tune:
    wildcard_constraints:
        root=roots("tune"),
    input:
        unpack(warm_start_gains),
        aircraft=output_of("flight_model", "{root}/aircraft/{geometry}"),
        trim=output_of("flight_model", "{root}/trim/{geometry}.json"),
        linear=output_of("flight_model", "{root}/linear/{geometry}.parquet"),
    output:
        "{root}/gains/{geometry}/{state}.parquet",
    params:
        state=state_spec,
        aircraft=setting("aircraft"),
        scenario=setting("scenario"),
        flight=setting("flight"),
        tuning=setting("tuning"),
    log:
        "{root}/logs/tune/{geometry}/{state}.log",
        timing="{root}/logs/tune/{geometry}/{state}.timing.json",
    benchmark:
        "{root}/benchmarks/tune/{geometry}/{state}.tsv"
    script:
        "../scripts/tune.py"
