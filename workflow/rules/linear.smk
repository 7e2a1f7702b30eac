# Per geometry the models that measure the linearization's error; over all geometries the
# reachability of every (geometry, state) from the linear models.


rule linear_error:
    wildcard_constraints:
        root=roots("linear_error"),
    input:
        aircraft=output_of("flight_model", "{root}/aircraft/{geometry}"),
        trim=output_of("flight_model", "{root}/trim/{geometry}.json"),
    output:
        "{root}/linear/{geometry}.error.parquet",
    params:
        aircraft=setting("aircraft"),
        flight=setting("flight"),
        reachability=setting("reachability"),
    log:
        "{root}/logs/linear_error/{geometry}.log",
    benchmark:
        "{root}/benchmarks/linear_error/{geometry}.tsv"
    script:
        "../scripts/linear_error.py"


rule reachability:
    wildcard_constraints:
        root=roots("reachability"),
    input:
        linear=output_of("flight_model", "{root}/linear/{geometry}.parquet", geometry=GEOMETRIES),
        errors=output_of("linear_error", "{root}/linear/{geometry}.error.parquet", geometry=GEOMETRIES),
        trims=output_of("flight_model", "{root}/trim/{geometry}.json", geometry=GEOMETRIES),
    output:
        "{root}/reachability.parquet",
    params:
        geometries=constant(GEOMETRIES),
        states=first_failure_sets,
        effectors=setting("effectors"),
        aircraft=setting("aircraft"),
        reachability=setting("reachability"),
    log:
        "{root}/logs/reachability.log",
    benchmark:
        "{root}/benchmarks/reachability.tsv"
    script:
        "../scripts/reachability.py"
