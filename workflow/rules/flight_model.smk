# Per geometry: the JSBSim aircraft with its autopilot, its trimmed start, the linear model
# about that start and the derivatives it is built from; then their fan-in table.


rule flight_model:
    wildcard_constraints:
        root=roots("flight_model"),
    input:
        derivatives=output_of("aero", "{root}/aero/{geometry}/derivatives.parquet"),
        alpha_sweep=output_of("aero", "{root}/aero/{geometry}/alpha_sweep.parquet"),
        polar=output_of("aero", "{root}/aero/{geometry}/polar.parquet"),
        alpha_beta=output_of("aero", "{root}/aero/{geometry}/alpha_beta.parquet"),
        fin=output_of("aero", "{root}/aero/{geometry}/fin.parquet"),
        mass=output_of("aero", "{root}/aero/{geometry}/mass.parquet"),
        # Table 2 anchoring adds msda's increments from the baseline geometry
        anchor=output_of(
            "aero", f"{{root}}/aero/{BASELINE}/derivatives.parquet", when="anchoring.table2"
        ),
    output:
        aircraft=directory("{root}/aircraft/{geometry}"),
        trim="{root}/trim/{geometry}.json",
        linear="{root}/linear/{geometry}.parquet",
        derivatives="{root}/model_derivatives/{geometry}.parquet",
    params:
        design=design_point,
        aircraft=setting("aircraft"),
        scenario=setting("scenario"),
        flight=setting("flight"),
        anchoring=setting("anchoring"),
        table2=setting("published.table2"),
    log:
        "{root}/logs/flight_model/{geometry}.log",
        timing="{root}/logs/flight_model/{geometry}.timing.json",
    benchmark:
        "{root}/benchmarks/flight_model/{geometry}.tsv"
    script:
        "../scripts/flight_model.py"


rule model_derivatives_table:
    wildcard_constraints:
        root=roots("model_derivatives_table"),
    input:
        output_of(
            "flight_model", "{root}/model_derivatives/{geometry}.parquet", geometry=GEOMETRIES
        ),
    output:
        "{root}/model_derivatives.parquet",
    log:
        "{root}/logs/model_derivatives_table.log",
    benchmark:
        "{root}/benchmarks/model_derivatives_table.tsv"
    script:
        "../scripts/geometry_table.py"
