"""Model variants: overlays of the study config, each run as a model of its own beside the
main one (docs/method.md#model-variants).

Config ``variants`` names each variant's overlay (``paper_table2: {anchoring: {table2:
true}}``). The workflow runs the main model into ``results/`` and each variant into
``results/variants/<name>/``; a variant reruns only what its overlay changes and reads
everything else from ``results/``. Which rules rerun is decided here, without Snakemake,
from one declaration per rule (`RULES`): the config paths it reads and the rules whose
outputs it reads. A rule reruns for a variant if and only if the overlay changes a value at
one of its config paths, or it reads an output of a rule that reruns.

The declaration is the workflow's, not a copy of it: every param and input of every rule is
built by helpers that record what they read (``workflow/rules/common.smk``), and
`check_declarations` refuses a workflow whose rules read other than they declare, at
start-up, before any job.

An overlay is validated as the main config is (`msda.config.with_overlay`) and may not
change the study's dimensions: its geometry ids, its state ids, what the report draws
(``report``), the variants themselves or the comparison's settings (`FIXED`).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

from msda.config import ConfigError, Study, check, with_overlay

#: Where the main model's outputs go, and the variants' (one folder per variant below it).
MAIN_ROOT = "results"
VARIANTS_ROOT = f"{MAIN_ROOT}/variants"
#: The main model's name in the comparison's tables.
MAIN = "main"
#: Top-level config sections an overlay may not set: the study's dimensions besides its
#: ids, the variants themselves and the comparison across them.
FIXED = ("variants", "report", "comparison")
#: Names a variant may not take: the main model's, and the folders of the comparison's
#: own diagnostics beside the variant folders.
RESERVED = (MAIN, "logs", "benchmarks")
#: The config path that stands for the whole config (the manifest records all of it).
WHOLE = ""


@dataclass(frozen=True)
class Reads:
    """What one rule reads: config paths (dotted, ``"scenario.bank_deg"``; `WHOLE` for all
    of it) and the rules whose outputs it reads."""

    config: tuple[str, ...] = ()
    rules: tuple[str, ...] = ()


def _r(config=(), rules=()) -> Reads:
    return Reads(tuple(config), tuple(rules))


#: Every rule each model runs (its folder's outputs), by name: what it reads. The workflow
#: checks its rules against this at start-up (`check_declarations`).
RULES: dict[str, Reads] = {
    "aero": _r(["design_variables", "aircraft", "aero", "lattice", "scenario"]),
    "aero_table": _r(rules=["aero"]),
    "drag_polar_figure": _r(["aircraft.published.clean_cd0"], ["aero"]),
    "flight_model": _r(
        ["design_variables", "aircraft", "scenario", "flight", "anchoring", "published.table2"],
        ["aero"],
    ),
    "model_derivatives_table": _r(rules=["flight_model"]),
    "tune": _r(["states", "aircraft", "scenario", "flight", "tuning"], ["flight_model", "tune"]),
    "fly": _r(
        ["states", "scenario", "flight", "safety", "validity"], ["aero", "flight_model", "tune"]
    ),
    "linear_error": _r(["aircraft", "flight", "reachability"], ["flight_model"]),
    "flying_qualities": _r(
        ["design_variables", "aircraft", "scenario", "flight", "checks"], ["aero", "flight_model"]
    ),
    "flying_qualities_table": _r(rules=["flying_qualities"]),
    "reachability": _r(
        ["states", "effectors", "aircraft", "reachability"], ["flight_model", "linear_error"]
    ),
    "markov": _r(["components", "states", "mission_durations_h", "rate_perturbation_factors"]),
    "performance": _r(rules=["fly"]),
    "expected": _r(rules=["performance", "markov"]),
    "sensitivities": _r(["design_variables", "components"], ["expected"]),
    "bank_ps_figure": _r(["safety", "scenario.bank_deg"], ["performance"]),
    "sensitivity_figures": _r(["report.sensitivity_durations_h"], ["sensitivities"]),
    "worst_cases_figure": _r(
        ["scenario.bank_deg", "scenario.metric_window_s"], ["performance", "fly"]
    ),
    "case_history_figure": _r(
        ["report.time_history_case", "states", "scenario", "safety"], ["fly"]
    ),
    "state_probability_figure": _r(["components", "states"], ["markov"]),
    "checks": _r(["checks"], ["flying_qualities_table"]),
    "dutch_roll_figure": _r(rules=["flying_qualities_table"]),
    "geometry_figure": _r(["aircraft", "design_variables"]),
    "derivative_changes": _r(rules=["aero_table"]),
    "table_pages": _r(
        rules=[
            "performance",
            "expected",
            "sensitivities",
            "reachability",
            "aero_table",
            "derivative_changes",
            "markov",
            "tune",
            "flying_qualities_table",
            "checks",
        ]
    ),
    "summary": _r(
        ["published.state_probabilities_percent", "safety", "tuning.margin.limit_db"],
        [
            "performance",
            "markov",
            "expected",
            "sensitivities",
            "reachability",
            "flying_qualities_table",
            "checks",
        ],
    ),
}
#: The manifest: every model writes its own, of everything its folder holds and every file
#: it reads from ``results/``, with the whole config it was made with.
MANIFEST = "manifest"
RULES[MANIFEST] = _r([WHOLE], [r for r in RULES])

#: The variants' fan-in: rules run once, over every model, into ``results/variants/``.
COMPARISON_RULES: dict[str, Reads] = {
    "comparison": _r(["variants"], ["performance", "sensitivities"]),
    # it rebuilds the models (`models`) to fly their cases: all of the config
    "attribution": _r([WHOLE], ["comparison", "aero", "tune"]),
    "comparison_figure": _r(
        [
            "variants",
            "safety",
            "scenario.bank_deg",
            "report.sensitivity_durations_h",
            "comparison.top_sensitivities",
        ],
        ["comparison"],
    ),
    "comparison_summary": _r(["variants", "comparison"], ["comparison", "attribution"]),
}
#: The comparison's manifest: of its files and of every model's file they were made from.
COMPARISON_RULES["variants_manifest"] = _r(
    [WHOLE],
    [
        *COMPARISON_RULES,
        *sorted({r for d in COMPARISON_RULES.values() for r in d.rules} - set(COMPARISON_RULES)),
    ],
)
#: The config sections whose difference is Table 2 anchoring, which the attribution
#: measures entry by entry.
ANCHORING = ("anchoring", "published")


def lookup(config: Mapping, path: str):
    """The value at a dotted config path (`WHOLE`: the config itself).

    Raises
    ------
    KeyError
        Naming the path, if the config has no such value.
    """
    value = config
    for key in path.split(".") if path else ():
        if not isinstance(value, Mapping) or key not in value:
            raise KeyError(f"config has no {path!r}")
        value = value[key]
    return value


def _differs(main: Mapping, variant: Mapping, path: str) -> bool:
    missing = object()

    def get(config):
        try:
            return lookup(config, path)
        except KeyError:
            return missing

    return get(main) != get(variant)


def changed_sections(main: Mapping, variant: Mapping) -> tuple[str, ...]:
    """The top-level config sections whose values differ between the two configs."""
    return tuple(k for k in {**main, **variant} if _differs(main, variant, k))


def leaves(overlay: Mapping, where: str = "") -> tuple[str, ...]:
    """The dotted paths of an overlay's values (its leaves: a list or a scalar)."""
    out = []
    for key, value in overlay.items():
        path = f"{where}.{key}" if where else str(key)
        out.extend(leaves(value, path) if isinstance(value, Mapping) and value else [path])
    return tuple(out)


def rerun_rules(
    main: Mapping, variant: Mapping, rules: Mapping[str, Reads] = RULES
) -> frozenset[str]:
    """The rules that rerun for ``variant`` (a whole config, the overlay merged): those that
    read a config path whose value differs from ``main``'s, and, transitively, those that
    read an output of one that reruns."""
    rerun = {name for name, r in rules.items() if any(_differs(main, variant, p) for p in r.config)}
    while True:
        more = {n for n, r in rules.items() if n not in rerun and rerun.intersection(r.rules)}
        if not more:
            return frozenset(rerun)
        rerun |= more


@dataclass(frozen=True)
class Model:
    """One model of the study: the main one or a variant.

    Attributes
    ----------
    name : str
        `MAIN` or the variant's name.
    root : str
        Its folder (``results`` or ``results/variants/<name>``), relative to the study.
    config : dict
        Its whole config (the main one with the overlay merged, validated and checked).
    study : msda.config.Study
    rerun : frozenset of str
        The rules (`RULES`) whose outputs are in its folder; every other rule's it reads
        from the main model's.
    overlay : dict
        The overlay (empty for the main model).
    """

    name: str
    root: str
    config: dict
    study: Study
    rerun: frozenset[str]
    overlay: dict = field(default_factory=dict)

    def source(self, rule: str) -> str:
        """The folder that holds ``rule``'s outputs for this model: its own if the rule
        reruns for it, the main model's otherwise."""
        return self.root if rule in self.rerun else MAIN_ROOT


def anchors_table2(main: Model, variant: Model) -> bool:
    """Whether ``variant`` differs from the main model by Table 2 anchoring alone (the
    anchoring on where the main model's is off, perhaps another Table 2): the difference
    the attribution measures entry by entry (`msda.comparison.attribution`)."""
    main_c, other = main.config, variant.config
    published = {k for k in {**main_c["published"], **other["published"]}
                 if _differs(main_c["published"], other["published"], k)}  # fmt: skip
    return (
        other["anchoring"]["table2"]
        and not main_c["anchoring"]["table2"]
        and set(changed_sections(main_c, other)) <= set(ANCHORING)
        and published <= {"table2"}
    )


def variant_root(name: str) -> str:
    return f"{VARIANTS_ROOT}/{name}"


def variant_model(name: str, overlay, main: Model, schema_path: str | Path) -> Model:
    """A variant of the main model, its overlay validated as the main config is.

    Raises
    ------
    ConfigError
        Naming the variant and the field: an overlay that is not a mapping, sets a section
        of `FIXED`, is invalid for the schema or the checks (`msda.config.with_overlay`),
        changes the geometry or state ids, or changes nothing any rule reads; a name that is
        `RESERVED` (the schema holds the names to lower-case identifiers).
    """
    where = f"variants.{name}"
    if name in RESERVED:
        raise ConfigError(
            f"{where}: a variant may not be called {name} ({', '.join(RESERVED)} are taken)"
        )
    if not isinstance(overlay, Mapping):
        raise ConfigError(f"{where}: an overlay must be a mapping of config sections")
    fixed = [k for k in overlay if k in FIXED]
    if fixed:
        raise ConfigError(
            f"{where}.{fixed[0]}: a variant may not set {fixed[0]} (the study's dimensions, "
            f"the variants and their comparison are the main config's: {', '.join(FIXED)})"
        )
    config, study = with_overlay(main.config, dict(overlay), schema_path, source=where)
    for what, mine, theirs in (
        ("geometry ids (design_variables, perturbed_variables)", main.study.geometry_ids,
         study.geometry_ids),
        ("state ids (states)", main.study.state_ids, study.state_ids),
    ):  # fmt: skip
        if mine != theirs:
            raise ConfigError(
                f"{where}: changes the study's {what}: {list(theirs)} instead of {list(mine)}; "
                "a variant is the same study with another model"
            )
    rerun = rerun_rules(main.config, config)
    if not rerun - {MANIFEST}:
        raise ConfigError(
            f"{where}: the overlay {sorted(leaves(overlay))} changes nothing any rule reads"
        )
    return Model(name, variant_root(name), config, study, rerun, dict(overlay))


def models(config: dict, schema_path: str | Path) -> dict[str, Model]:
    """The main model and every variant of config ``variants``, by folder: what the
    workflow runs. ``config`` is the main config, validated against the schema."""
    main = Model(MAIN, MAIN_ROOT, config, check(config), frozenset(RULES))
    out = {main.root: main}
    for name, overlay in config["variants"].items():
        model = variant_model(name, overlay, main, schema_path)
        out[model.root] = model
    return out


def outermost(paths) -> set[str]:
    """The config paths not inside another of them (``tuning`` covers
    ``tuning.refine.warm_start``; `WHOLE` covers every path)."""
    paths = set(paths)
    if WHOLE in paths:
        return {WHOLE}
    return {p for p in paths if not any(p.startswith(f"{q}.") for q in paths)}


def check_declarations(found: Mapping[str, tuple[set[str], set[str]]]) -> None:
    """Refuse a workflow whose rules read other than `RULES` and `COMPARISON_RULES` say.

    Parameters
    ----------
    found : mapping
        Every rule of the workflow (``all`` aside) by name: the config paths its params and
        inputs read and the rules whose outputs its inputs name, as the workflow's helpers
        recorded them. Config paths compare by `outermost`.

    Raises
    ------
    ValueError
        Naming every rule that is not declared, is declared and absent, or reads other
        config paths or rules than it declares.
    """
    declared = {**RULES, **COMPARISON_RULES}
    problems = [f"rule {n} is not declared in msda.variants" for n in found if n not in declared]
    problems += [
        f"rule {n} is declared but not in the workflow" for n in declared if n not in found
    ]
    for name, (config, rules) in found.items():
        if name not in declared:
            continue
        d = declared[name]
        pairs = (("config", outermost(d.config), outermost(config)), ("rules", set(d.rules), rules))
        for what, mine, theirs in pairs:
            if mine != theirs:
                problems.append(
                    f"rule {name} reads {what} {sorted(theirs)} but msda.variants declares "
                    f"{sorted(mine)}"
                )
    if problems:
        raise ValueError(
            "the workflow and msda.variants.RULES disagree:\n  " + "\n  ".join(problems)
        )
