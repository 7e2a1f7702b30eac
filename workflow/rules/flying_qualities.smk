# Per geometry the modes, MIL-F-8785C levels, stall speed, VMCA and climbs; their fan-in.


rule flying_qualities:
    wildcard_constraints:
        root=roots("flying_qualities"),
    input:
        aircraft=output_of("flight_model", "{root}/aircraft/{geometry}"),
        derivatives=output_of("aero", "{root}/aero/{geometry}/derivatives.parquet"),
    output:
        "{root}/flying_qualities/{geometry}.parquet",
    params:
        design=design_point,
        aircraft=setting("aircraft"),
        scenario=setting("scenario"),
        flight=setting("flight"),
        checks=setting("checks"),
    log:
        "{root}/logs/flying_qualities/{geometry}.log",
    benchmark:
        "{root}/benchmarks/flying_qualities/{geometry}.tsv"
    script:
        "../scripts/flying_qualities.py"


rule flying_qualities_table:
    wildcard_constraints:
        root=roots("flying_qualities_table"),
    input:
        output_of("flying_qualities", "{root}/flying_qualities/{geometry}.parquet", geometry=GEOMETRIES),
    output:
        "{root}/flying_qualities.parquet",
    log:
        "{root}/logs/flying_qualities_table.log",
    benchmark:
        "{root}/benchmarks/flying_qualities_table.tsv"
    script:
        "../scripts/geometry_table.py"
