"""The rules of one model of the workflow by stage, written out here from
workflow/rules/*.smk (not from msda.variants, whose declarations the tests hold to them),
without the folder's manifest rule, which every stage feeds."""

AERO_STAGE = (
    "aero",
    "aero_table",
    "drag_polar_figure",
    "derivative_changes",
)
MARKOV_AND_DOWNSTREAM = (
    "markov",
    "state_probability_figure",
    "expected",
    "sensitivities",
    "sensitivity_figures",
    "table_pages",
    "summary",
)
FLIGHT_AND_DOWNSTREAM = (
    "flight_model",
    "model_derivatives_table",
    "tune",
    "fly",
    "linear_error",
    "flying_qualities",
    "flying_qualities_table",
    "checks",
    "dutch_roll_figure",
    "reachability",
    "performance",
    "expected",
    "sensitivities",
    "bank_ps_figure",
    "sensitivity_figures",
    "worst_cases_figure",
    "case_history_figure",
    "table_pages",
    "summary",
)
