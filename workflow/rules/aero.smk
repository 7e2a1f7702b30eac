# Per geometry, mass properties, vortex lattice, bodies and drag polar;
# then the fan-in derivative table and the baseline polar figure.


rule aero:
    wildcard_constraints:
        root=roots("aero"),
    output:
        derivatives="{root}/aero/{geometry}/derivatives.parquet",
        alpha_sweep="{root}/aero/{geometry}/alpha_sweep.parquet",
        polar="{root}/aero/{geometry}/polar.parquet",
        alpha_beta="{root}/aero/{geometry}/alpha_beta.parquet",
        fin="{root}/aero/{geometry}/fin.parquet",
        mass="{root}/aero/{geometry}/mass.parquet",
        avl="{root}/aero/{geometry}.avl",
    params:
        design=design_point,
        aircraft=setting("aircraft"),
        aero=setting("aero"),
        lattice=setting("lattice"),
        scenario=setting("scenario"),
    log:
        "{root}/logs/aero/{geometry}.log",
    benchmark:
        "{root}/benchmarks/aero/{geometry}.tsv"
    script:
        "../scripts/aero.py"


rule aero_table:
    wildcard_constraints:
        root=roots("aero_table"),
    input:
        output_of("aero", "{root}/aero/{geometry}/derivatives.parquet", geometry=GEOMETRIES),
    output:
        "{root}/aero/derivatives.parquet",
    log:
        "{root}/logs/aero_table.log",
    benchmark:
        "{root}/benchmarks/aero_table.tsv"
    script:
        "../scripts/geometry_table.py"


rule drag_polar_figure:
    wildcard_constraints:
        root=roots("drag_polar_figure"),
    input:
        polar=output_of("aero", "{root}/aero/baseline/polar.parquet"),
        derivatives=output_of("aero", "{root}/aero/baseline/derivatives.parquet"),
    output:
        report(
            "{root}/figures/drag_polar.png",
            caption="../report/drag_polar.rst",
            category="Aircraft model",
            subcategory=model_label,
        ),
    params:
        published_cd0=setting("aircraft.published.clean_cd0"),
    log:
        "{root}/logs/drag_polar_figure.log",
    benchmark:
        "{root}/benchmarks/drag_polar_figure.tsv"
    script:
        "../scripts/drag_polar_figure.py"
