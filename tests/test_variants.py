"""Model variants (msda.variants, docs/method.md#model-variants): an overlay reruns exactly
the rules that read what it changes and what reads their outputs, is validated as the main
config is, and may not change the study's dimensions; the workflow's rules read what the one
declaration says (their dry-run job counts are in tests/test_workflow.py)."""

import copy

import pytest
import rule_stages as stages

from msda import variants
from msda.config import ConfigError, check
from msda.variants import MANIFEST, Model, check_declarations, outermost, rerun_rules

SCHEMA = "config/schema.yaml"

#: Every rule the main model runs, by stage (tests/rule_stages.py), without the manifest.
AERO_STAGE = set(stages.AERO_STAGE)
MARKOV_AND_DOWNSTREAM = set(stages.MARKOV_AND_DOWNSTREAM)
FLIGHT_AND_DOWNSTREAM = set(stages.FLIGHT_AND_DOWNSTREAM)


def merged(base_config, overlay):
    from msda.config import merge

    return merge(base_config, overlay)


@pytest.fixture(scope="module")
def study_config():
    """The study config as the workflow holds it: validated (an overlay is merged into
    that)."""
    from msda.config import load

    return load("config/config.yaml")[0]


@pytest.fixture(scope="module")
def main(study_config):
    return Model("main", "results", study_config, check(study_config), frozenset(variants.RULES))


def test_anchoring_reruns_the_aircraft_and_what_reads_it_never_the_lattice_or_markov(
    base_config,
):
    rerun = rerun_rules(base_config, merged(base_config, {"anchoring": {"table2": True}}))
    assert rerun == FLIGHT_AND_DOWNSTREAM | {MANIFEST}


def test_a_failure_rate_reruns_markov_and_what_reads_it(base_config):
    overlay = {"components": {"engine": {"failure_rate_per_h": 3.2e-5}}}
    assert rerun_rules(base_config, merged(base_config, overlay)) == MARKOV_AND_DOWNSTREAM | {
        MANIFEST
    }


def test_an_aero_setting_reruns_the_lattice_and_everything_after_it(base_config):
    overlay = {"aero": {"crossflow_drag_coefficient": 0.5}}
    rerun = rerun_rules(base_config, merged(base_config, overlay))
    assert rerun == AERO_STAGE | FLIGHT_AND_DOWNSTREAM | {MANIFEST}
    # what reads neither the aerodynamics nor their outputs stays the main model's
    assert set(variants.RULES) - rerun == {"markov", "state_probability_figure", "geometry_figure"}


def test_a_leaf_deep_in_a_section_reruns_only_the_rules_that_read_that_section(base_config):
    """The bank setpoint: every rule that reads the scenario, and the figures that read the
    setpoint alone; a config path a rule does not read (the Table 5 it does not print)
    reruns nothing of it."""
    rerun = rerun_rules(base_config, merged(base_config, {"scenario": {"bank_deg": 25.0}}))
    assert {"aero", "bank_ps_figure", "worst_cases_figure"} <= rerun
    assert "markov" not in rerun
    table5 = copy.deepcopy(base_config["published"]["state_probabilities_percent"])
    table5["N"][0] = "99.8"
    overlay = {"published": {"state_probabilities_percent": table5}}
    assert rerun_rules(base_config, merged(base_config, overlay)) == {"summary", MANIFEST}


def test_the_default_variant_is_the_paper_table2(study_config):
    models = variants.models(study_config, SCHEMA)
    assert list(models) == ["results", "results/variants/paper_table2"]
    paper = models["results/variants/paper_table2"]
    assert paper.config["anchoring"]["table2"] and not study_config["anchoring"]["table2"]
    assert paper.source("aero") == "results" and paper.source("tune") == paper.root
    assert variants.anchors_table2(models["results"], paper)


@pytest.mark.parametrize(
    "name, overlay, needles",
    [
        ("again", {"report": {"time_history_case": {"geometry": "baseline", "state": "S4"}}},
         ["variants.again.report", "may not set report"]),
        ("nested", {"variants": {"x": {}}}, ["variants.nested.variants", "may not set"]),
        ("judge", {"comparison": {"top_sensitivities": 3}}, ["variants.judge.comparison"]),
        ("smaller", {"perturbed_variables": ["wing_span"]},
         ["variants.smaller", "geometry ids", "a variant is the same study"]),
        ("bad", {"scenario": {"altitude_ft": "high"}}, ["variants.bad", "'high'"]),
        ("impossible", {"design_variables": {"wing_span": {"low": 0.1}}},
         ["variants.impossible", "engine_on_wing", "design_variables.wing_span.low = 0.1"]),
        ("main", {"anchoring": {"table2": True}}, ["variants.main", "may not be called main"]),
        ("idle", {"acknowledged_unusual": []}, ["variants.idle", "changes nothing any rule reads"]),
        ("extra", {"nonsense": 1}, ["variants.extra", "nonsense"]),
    ],
    ids=lambda v: v if isinstance(v, str) else "",
)  # fmt: skip
def test_a_bad_overlay_is_refused_naming_the_variant_and_the_field(
    base_config, main, name, overlay, needles
):
    with pytest.raises(ConfigError) as refused:
        variants.variant_model(name, overlay, main, SCHEMA)
    for needle in needles:
        assert needle in str(refused.value), str(refused.value)


def test_a_variant_name_is_an_identifier(base_config):
    """The schema holds a variant's name to a lower-case identifier: it names a folder, a
    wildcard value and a table entry."""
    from msda.config import validate

    config = copy.deepcopy(base_config)
    config["variants"] = {"Paper-T2": {"anchoring": {"table2": True}}}
    with pytest.raises(ConfigError, match="Paper-T2"):
        validate(config, SCHEMA, "config")


def test_outermost_keeps_the_paths_no_other_contains():
    assert outermost(["tuning", "tuning.refine.warm_start", "scenario.bank_deg"]) == {
        "tuning",
        "scenario.bank_deg",
    }
    assert outermost(["", "aero"]) == {""}
    assert outermost(["scenario.bank", "scenario.bank_deg"]) == {
        "scenario.bank",
        "scenario.bank_deg",
    }


def test_a_rule_that_reads_other_than_it_declares_is_refused():
    """The workflow calls this at start-up with what its rules' params and inputs record."""
    found = {
        name: (set(d.config), set(d.rules))
        for name, d in {**variants.RULES, **variants.COMPARISON_RULES}.items()
    }
    check_declarations(found)  # the declaration against itself
    drifted = dict(found)
    drifted["fly"] = (found["fly"][0] | {"aero"}, found["fly"][1])
    drifted["markov"] = (found["markov"][0], found["markov"][1] | {"aero"})
    drifted["new_rule"] = (set(), set())
    del drifted["checks"]
    with pytest.raises(ValueError) as refused:
        check_declarations(drifted)
    text = str(refused.value)
    assert (
        "rule fly reads config ['aero', 'flight', 'safety', 'scenario', 'states', 'validity']"
        in text
    )
    assert "rule markov reads rules ['aero'] but msda.variants declares []" in text
    assert "rule new_rule is not declared" in text and "rule checks is declared but not" in text


def test_every_declared_upstream_rule_is_a_rule():
    known = set(variants.RULES) | set(variants.COMPARISON_RULES)
    for name, d in {**variants.RULES, **variants.COMPARISON_RULES}.items():
        assert set(d.rules) <= known, name


def test_leaves_and_changed_sections(base_config):
    overlay = {"anchoring": {"table2": True}, "aero": {"fin": {"clmax": 0.8}, "beta_deg": [0, 30]}}
    assert variants.leaves(overlay) == ("anchoring.table2", "aero.fin.clmax", "aero.beta_deg")
    other = merged(base_config, {"anchoring": {"table2": True}})
    assert variants.changed_sections(base_config, other) == ("anchoring",)


def test_the_slurm_profile_sizes_only_rules_the_workflow_has():
    """The SLURM profile's per-rule resources name declared rules: a renamed rule would
    otherwise fall back to the default request without a word."""
    from pathlib import Path

    from msda.config import read_config_file

    profile = Path(__file__).resolve().parents[1] / "workflow/profiles/slurm/profile.yaml"
    named = set(read_config_file(profile)["set-resources"])
    assert named and named <= set(variants.RULES) | set(variants.COMPARISON_RULES)
