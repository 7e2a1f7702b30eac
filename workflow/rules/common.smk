# Config checks a schema cannot express, the models (the main one and its variants), the
# study's ids, and the helpers every rule's params and inputs are made with.
#
# Every job writes into the folder of its model, its `root` wildcard: `results` for the main
# model, `results/variants/<name>` for a variant (msda.variants). A variant runs only the
# rules its overlay makes rerun (msda.variants.rerun_rules) and reads every other rule's
# outputs from results/. So that this decision rests on what the rules really read, a
# rule's params and inputs are made only by the helpers below, which record the config
# paths and the producing rules they read; the Snakefile compares that record with
# msda.variants' declaration before any job runs (msda.variants.check_declarations).
import itertools
import re
import sys
from types import SimpleNamespace

from snakemake.io import get_wildcard_names, strip_wildcard_constraints

import msda.config
import msda.variants as variants

#: The models by folder: results, then results/variants/<name> per variant (config
#: `variants`), each overlay validated as the main config is.
MODELS = variants.models(config, f"{workflow.basedir}/config/schema.yaml")
MAIN = MODELS[variants.MAIN_ROOT]
STUDY = MAIN.study
for _model in MODELS.values():
    for warning in _model.study.warnings:
        if _model is MAIN or warning not in STUDY.warnings:
            where = "" if _model is MAIN else f"variants.{_model.name}: "
            print(f"msda: unusual config value: {where}{warning}", file=sys.stderr)
VARIANTS = [m for m in MODELS.values() if m is not MAIN]
GEOMETRIES = STUDY.geometry_ids
STATES = STUDY.state_ids
BASELINE = msda.config.BASELINE
#: The design variables that have low and high geometries (config ``perturbed_variables``;
#: a variant cannot change them).
PERTURBED_VARIABLES = [v for v in config["design_variables"] if f"{v}_low" in GEOMETRIES]

#: The values each wildcard takes (the manifests expand every rule's outputs over them).
WILDCARD_VALUES = {"geometry": GEOMETRIES, "state": STATES}


wildcard_constraints:
    geometry="|".join(GEOMETRIES),
    state="|".join(STATES),


def roots(rule: str) -> str:
    """The `root` wildcard's constraint for ``rule``: the folders of the models it runs for
    (the main model's, and each variant's that reruns it)."""
    return "|".join(re.escape(m.root) for m in MODELS.values() if rule in m.rerun)


def model_label(wildcards) -> str:
    """The model a job belongs to, as the report's subcategory names it."""
    return MODELS[wildcards.root].name


# --- params: the config of the job's model -------------------------------------------------


def setting(path=variants.WHOLE, model=None):
    """A param: the value at the dotted config ``path`` of the job's model (of ``model``,
    a folder, for the variants' fan-in, whose jobs have no model)."""

    def value(wildcards):
        return variants.lookup(MODELS[model or wildcards.root].config, path)

    value.reads = (path,)
    return value


def computed(*paths):
    """Mark a param function of the wildcards with the config paths it reads."""

    def mark(function):
        function.reads = paths
        return function

    return mark


def constant(value):
    """A param that no config value sets (an id, the repository's folder)."""

    def same(wildcards):
        return value

    same.reads = ()
    return same


@computed("design_variables")
def design_point(wildcards):
    """Design-variable values of the job's geometry (config units)."""
    return MODELS[wildcards.root].study.design_point(wildcards.geometry)


@computed("states")
def state_spec(wildcards):
    """The job's state: its config entry and the failure sets it aggregates."""
    model = MODELS[wildcards.root]
    return model.study.state_entry(model.config, wildcards.state)


@computed("states")
def failure_sets(wildcards):
    """Each state's failure sets, as sorted lists of component ids."""
    model = MODELS[wildcards.root]
    return {s: model.study.state_entry(model.config, s)["failure_sets"] for s in STATES}


# --- inputs: the outputs of other rules, in the folder of the model that makes them ---------


def _formatted(pattern, root, wildcards, over, as_list=False):
    """``pattern`` in the folder ``root`` with the job's wildcards, expanded over ``over``
    (a list; one path if there is nothing to expand and not ``as_list``)."""
    names = get_wildcard_names(pattern) - {"root"} - set(over)
    fixed = {n: getattr(wildcards, n) for n in names}
    if not over and not as_list:
        return pattern.format(root=root, **fixed)
    return [
        pattern.format(root=root, **fixed, **dict(zip(over, values)))
        for values in itertools.product(*over.values())
    ]


def output_of(rule, pattern, when=None, model=None, **over):
    """An input: ``pattern``, an output of ``rule``, in the folder that holds it for the
    job's model (its own if ``rule`` reruns for it, else results/; for the variants' fan-in,
    whose jobs have no model, for ``model``, a folder), expanded over the wildcard values
    ``over`` gives; none unless the config path ``when`` is true."""

    def paths(wildcards):
        of = MODELS[model or wildcards.root]
        if when and not variants.lookup(of.config, when):
            return []
        return _formatted(pattern, of.source(rule), wildcards, over)

    paths.producers = (rule,)
    paths.reads = (when,) if when else ()
    return paths


def output_of_every_model(rule, pattern, unique=True, **over):
    """An input of the variants' fan-in: ``pattern`` (an output of ``rule``) for every
    model in `MODELS` order, each in the folder that holds it; with ``unique`` a file
    several models share is listed once, else once per model."""

    def paths(wildcards):
        found = []
        for model in MODELS.values():
            found += _formatted(pattern, model.source(rule), wildcards, over, as_list=True)
        return list(dict.fromkeys(found)) if unique else found

    paths.producers = (rule,)
    paths.reads = ()
    return paths


def _warm_start_gains(wildcards):
    """The baseline geometry's gains for the job's state, where the refinement starts from
    them too (``tuning.refine.warm_start``); none for the baseline itself."""
    model = MODELS[wildcards.root]
    if wildcards.geometry == BASELINE or not model.config["tuning"]["refine"]["warm_start"]:
        return {}
    return {"warm": f"{model.source('tune')}/gains/{BASELINE}/{wildcards.state}.parquet"}


_warm_start_gains.producers = ("tune",)
_warm_start_gains.reads = ("tuning.refine.warm_start",)
warm_start_gains = _warm_start_gains


# --- what each rule reads, for msda.variants.check_declarations and the manifests ---------


def _function(item):
    """The function behind a rule's param or input (an `unpack` wraps it), or None."""
    inner = getattr(item, "_file", item)
    function = getattr(inner, "callable", None)
    return function if function is not None else (item if callable(item) else None)


def rule_reads(rule) -> tuple[set, set]:
    """The config paths and the producing rules a rule's params and inputs read, as the
    helpers above recorded them; a param or input made otherwise is an error."""
    config_paths, producers = set(), set()
    for kind, items, mark in (("param", rule.params, "reads"), ("input", rule.input, "producers")):
        for item in items:
            function = _function(item)
            if function is None or not hasattr(function, mark):
                raise ValueError(
                    f"rule {rule.name}, {kind} {item!r}, is not made by a helper of "
                    "workflow/rules/common.smk, so what it reads is not recorded"
                )
            config_paths |= set(getattr(function, "reads", ()))
            producers |= set(getattr(function, "producers", ()))
    return config_paths, producers


def _wildcards_of(rule) -> list[str]:
    """The wildcards of a rule's outputs but the model's folder."""
    names = set()
    for output in rule.output:
        names |= get_wildcard_names(strip_wildcard_constraints(str(output)))
    return sorted(names - {"root"})


def _jobs(rule, root):
    """One wildcards object per job of ``rule`` in the folder ``root``."""
    names = _wildcards_of(rule)
    for values in itertools.product(*(WILDCARD_VALUES[n] for n in names)):
        yield SimpleNamespace(root=root, **dict(zip(names, values)))


def job_inputs(rule, wildcards) -> list[str]:
    """Every input path of one job."""
    found = []
    for item in rule.input:
        value = _function(item)(wildcards)
        values = value.values() if isinstance(value, dict) else [value]
        for v in values:
            found += [v] if isinstance(v, str) else list(v)
    return found


def rule_outputs(rule, root=None) -> list[str]:
    """A rule's outputs over the values of its wildcards, in the folder ``root`` (folders
    end in ``/``)."""
    paths = []
    for output in rule.output:
        pattern = strip_wildcard_constraints(str(output))
        names = sorted(get_wildcard_names(pattern) - {"root"})
        for values in itertools.product(*(WILDCARD_VALUES[n] for n in names)):
            path = pattern.format(**dict(zip(names, values)), **({"root": root} if root else {}))
            paths.append(f"{path}/" if output.is_directory else path)
    return paths


def reads_outside(rules, root, covered) -> list[str]:
    """Every file the jobs of ``rules`` (in the folder ``root``) read that is not among
    ``covered``: what a folder's manifest records the checksums of beside its own files."""
    covered = {p.rstrip("/") for p in covered}
    found = []
    for each in rules:
        for wildcards in _jobs(each, root):
            found += [p for p in job_inputs(each, wildcards) if p not in covered]
    return sorted(set(found))


#: Every (geometry, state) case, in the order of the fan-in's inputs.
CASES = [(g, s) for g in GEOMETRIES for s in STATES]
#: Each case's flight summary and time history, in the folder that holds them for the
#: job's model.
FLIGHT_SUMMARIES = output_of(
    "fly", "{root}/flights/{geometry}/{state}.summary.parquet", geometry=GEOMETRIES, state=STATES
)
FLIGHT_HISTORIES = output_of(
    "fly", "{root}/flights/{geometry}/{state}.parquet", geometry=GEOMETRIES, state=STATES
)

#: The expected values whose sensitivities are drawn, each with its durations (config
#: ``report``, which a variant cannot change).
SENSITIVITY_DURATIONS = config["report"]["sensitivity_durations_h"]
SENSITIVITY_METRICS = tuple(SENSITIVITY_DURATIONS)

#: The case whose whole flight is drawn (config ``report.time_history_case``), as the stem of
#: its history and summary files.
TIME_HISTORY_CASE = config["report"]["time_history_case"]
CASE_HISTORY = "{root}/flights/" + "{geometry}/{state}".format(**TIME_HISTORY_CASE)

#: The tables the report shows as HTML pages (<root>/tables/<name>.html, laid out by
#: msda.report.pages.TABLE_VIEWS), each with the table(s) it is made from.
TABLE_PAGE_SOURCES = {
    "performance": output_of("performance", "{root}/performance.parquet"),
    "expected": output_of("expected", "{root}/expected.parquet"),
    "sensitivities": output_of("sensitivities", "{root}/sensitivities.parquet"),
    "reachability": output_of("reachability", "{root}/reachability.parquet"),
    "derivatives": output_of("aero_table", "{root}/aero/derivatives.parquet"),
    "derivative_changes": output_of("derivative_changes", "{root}/aero/derivative_changes.parquet"),
    "probabilities": output_of("markov", "{root}/markov/state_probabilities.parquet"),
    "gains": output_of(
        "tune", "{root}/gains/{geometry}/{state}.parquet", geometry=GEOMETRIES, state=STATES
    ),
    "flying_qualities": output_of("flying_qualities_table", "{root}/flying_qualities.parquet"),
    "checks": output_of("checks", "{root}/checks.parquet"),
}


# --- the per-geometry and per-case rules' params and inputs (tune.smk, fly.smk, linear.smk) ---


@computed("states")
def first_failure_sets(wildcards):
    """Each state's (first) failure set, which its reachability is judged with."""
    return {s: sets[0] for s, sets in failure_sets(wildcards).items()}


# --- the reliability stage's params and inputs (workflow/rules/reliability.smk) -----------


@computed("design_variables")
def perturbed_design_variables(wildcards):
    """The levels of the design variables that have low and high geometries."""
    variables = MODELS[wildcards.root].config["design_variables"]
    return {v: variables[v] for v in PERTURBED_VARIABLES}


@computed("components")
def failure_rates(wildcards):
    """Each component's failure rate per flight hour."""
    components = MODELS[wildcards.root].config["components"]
    return {c: v["failure_rate_per_h"] for c, v in components.items()}


# --- the report's params and inputs (workflow/rules/report.smk) ---------------------------


@computed("states")
def drawn_case_failure_sets(wildcards):
    """The failure sets of the state whose case is drawn in full."""
    return failure_sets(wildcards)[TIME_HISTORY_CASE["state"]]


@computed("design_variables")
def geometry_designs(wildcards):
    """Every geometry's design point."""
    return {g: MODELS[wildcards.root].study.design_point(g) for g in GEOMETRIES}


@computed("published.state_probabilities_percent")
def published_table5(wildcards):
    """The paper's Table 5 as printed, which the summary compares with."""
    published = MODELS[wildcards.root].config["published"]
    return {"state_probabilities_percent": published["state_probabilities_percent"]}


# --- the variants' fan-in's params and inputs (workflow/rules/comparison.smk) ---------------


@computed("variants")
def model_names(wildcards):
    """Every model's name, the main one first, in the order of the inputs."""
    return [m.name for m in MODELS.values()]


@computed("variants")
def aero_tables_by_model(wildcards):
    """Each model's aero tables of every geometry: ``{model: {geometry: {table: path}}}``."""
    return {
        m.name: {
            g: {t: f"{m.source('aero')}/aero/{g}/{t}.parquet" for t in AERO_TABLES}
            for g in GEOMETRIES
        }
        for m in MODELS.values()
    }


@computed("tuning.refine.warm_start")
def main_warm_starts(wildcards):
    """The main model's baseline gains per state, the refinement's warm start."""
    if not config["tuning"]["refine"]["warm_start"]:
        return {}
    return {s: f"{MAIN_ONLY}/gains/{BASELINE}/{s}.parquet" for s in STATES}


@computed("variants", "safety", "scenario.bank_deg")
def model_thresholds(wildcards):
    """Each model's safety thresholds and bank setpoint, by name."""
    return {
        m.name: {"safety": m.config["safety"], "bank_deg": m.config["scenario"]["bank_deg"]}
        for m in MODELS.values()
    }


@computed("variants")
def variant_accounts(wildcards):
    """What each variant is: its overlay's leaves, the sections it changes, the rules it
    reruns, and whether its difference is Table 2 anchoring alone (the attribution's)."""
    return {
        m.name: {
            "overlay": list(variants.leaves(m.overlay)),
            "sections": list(variants.changed_sections(MAIN.config, m.config)),
            "rerun": sorted(m.rerun),
            "anchors_table2": variants.anchors_table2(MAIN, m),
        }
        for m in VARIANTS
    }


# --- the manifests' params and inputs (workflow/rules/manifests.smk) ----------------------


def _model_files(wildcards):
    """Everything a model's manifest waits for: its outputs and what they were made from
    in another folder. Asked for by `rule all` (a rule without outputs) too, a missing
    intermediate is rebuilt: Snakemake does not rebuild one whose consumers are present,
    however their rule's inputs name it."""
    root = wildcards.root
    return [p.rstrip("/") for p in MODEL_OUTPUTS[root]] + MODEL_READS[root]

_model_files.producers = variants.RULES[variants.MANIFEST].rules


@computed()
def model_expected(wildcards):
    """What the model's folder must hold, relative to it."""
    return [p.removeprefix(f"{wildcards.root}/") for p in MODEL_OUTPUTS[wildcards.root]]


@computed()
def model_reads(wildcards):
    """What the model's jobs read from another folder, relative to results/."""
    return [p.removeprefix(f"{variants.MAIN_ROOT}/") for p in MODEL_READS[wildcards.root]]


@computed()
def model_excluded(wildcards):
    """What the model's folder holds that its manifest does not cover: the main model's
    variants, written beside it, each with its own manifest."""
    return [VARIANTS_FOLDER] if wildcards.root == variants.MAIN_ROOT else []


def _comparison_files(wildcards):
    """Everything the variants' manifest waits for."""
    return [p.rstrip("/") for p in COMPARISON_OUTPUTS] + COMPARISON_READS


@computed("variants")
def variant_folders(wildcards):
    """The variants' own folders inside the comparison's, each with its manifest."""
    return [m.root.removeprefix(f"{COMPARISON}/") for m in VARIANTS]
