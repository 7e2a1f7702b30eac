"""The study configuration: loading, validation and the ids every stage shares.

`read_config_file` reads a YAML (or JSON) config file and refuses a key written twice in
one mapping (YAML would silently keep the last). Every setting and its default value live in
``config/config.yaml``; the schema declares no defaults and the settings classes that read
a section (``from_config``) have none, so a value has one home.

Validation runs in three stages, in this order, and each check is made in one of them only:

1. **Schema** (`validate`, ``config/schema.yaml`` through `snakemake.utils.validate`):
   structure, types and the range of each value on its own (required keys, no unknown
   ones, enums, minimum and maximum).
2. **Structure** (`check`'s ``_check_*`` functions): what a JSON schema cannot say, rules
   across fields or about the whole config: every number finite (a schema's minimum and
   maximum let NaN through), level order, coverage of every failure set by exactly one
   state, effectors that exist and still work, the relay amplitudes the states need, ranges
   whose ends are two fields (``min < max``, a last poll step within the first), the steps
   that divide the record interval, the tables' grids, the report's and the validity's
   references.
3. **Plausibility** (`msda.plausibility`, through ``_check_plausibility``): physics of
   every geometry built and of the scenario; impossible values refused, unusual ones warned
   about. It runs on a config the first two stages passed.

A check belongs to the first stage that can say it; a builder reading the config does not
repeat it. All of it runs before any job starts, so a bad config never reaches, and never
deletes, anything in ``results/``. `with_overlay` applies an overlay (a ``--configfile``
file, a model variant) and checks the result the same way.

Ids used in wildcards, file names and table columns:

- geometries: ``baseline``, ``<variable>_low``, ``<variable>_high``;
- states: the keys of ``states`` (``N``, ``S1`` ... ``S7`` in the study);
- components: the keys of ``components``.
"""

from __future__ import annotations

import copy
import itertools
import json
import math
from dataclasses import dataclass, field
from pathlib import Path

from msda.flight.loops import LOOPS, NO_EFFECTOR
from msda.flight.validity import ANGLES, GEOMETRY_BOUNDS, bound_name

#: Design variables the geometry stage knows how to perturb (docs/method.md#design-variables).
DESIGN_VARIABLES = (
    "wing_area",
    "wing_span",
    "htail_area",
    "htail_span",
    "vtail_area",
    "vtail_height",
    "engine_y",
    "aileron_chord",
    "elevator_chord",
    "rudder_chord",
    "wing_sweep",
)
#: The id of the unperturbed geometry.
BASELINE = "baseline"
#: The id of the state with no failed component, where every flight starts.
NOMINAL_STATE = "N"


class ConfigError(ValueError):
    """A configuration value the study cannot run with; the message names field and value."""


@dataclass(frozen=True)
class Study:
    """The ids and lookups derived from a checked config.

    Attributes
    ----------
    geometry_ids : tuple of str
        ``baseline`` first, then ``<variable>_low`` and ``<variable>_high`` per variable.
    state_ids : tuple of str
        States in config order.
    component_ids : tuple of str
        Components in config order.
    state_failure_sets : dict
        State id to the tuple of failure sets (frozensets of component ids) it aggregates.
    design_values : dict
        Geometry id to its design point.
    warnings : tuple of str
        The plausibility findings outside their usual range that the config has not
        acknowledged (``acknowledged_unusual``), one message each.
    """

    geometry_ids: tuple[str, ...]
    state_ids: tuple[str, ...]
    component_ids: tuple[str, ...]
    state_failure_sets: dict[str, tuple[frozenset[str], ...]]
    design_values: dict[str, dict[str, float]]
    warnings: tuple[str, ...] = field(default=())

    def state_entry(self, config: dict, state_id: str) -> dict:
        """What a flight needs of state ``state_id``: its ``name``, its config ``spec`` and
        its ``failure_sets`` (sorted lists of component ids)."""
        return {
            "name": state_id,
            "spec": config["states"][state_id],
            "failure_sets": [sorted(s) for s in self.state_failure_sets[state_id]],
        }

    def design_point(self, geometry_id: str) -> dict[str, float]:
        """Design-variable values (config units) of one geometry: all at baseline but one."""
        try:
            return dict(self.design_values[geometry_id])
        except KeyError:
            raise ConfigError(
                f"unknown geometry id {geometry_id!r}; known: {', '.join(self.geometry_ids)}"
            ) from None


def read_config_file(path: str | Path) -> dict:
    """The mapping in a YAML or JSON config file (or overlay), read as Snakemake reads it.

    Raises
    ------
    ConfigError
        Naming the file if it cannot be read, is not UTF-8 text, not YAML or JSON, not a
        mapping, or writes a key twice in one mapping (naming the key's path and both lines).
    """
    import yaml

    path = Path(path)
    try:
        text = path.read_bytes().decode("utf-8")
    except OSError as e:
        raise ConfigError(f"cannot read config file {path}: {e.strerror}") from None
    except UnicodeDecodeError as e:
        raise ConfigError(
            f"config file {path} is not UTF-8 text (byte {e.start}); save it as UTF-8"
        ) from None
    try:  # Snakemake tries JSON first, then YAML
        config = json.loads(text, object_pairs_hook=_json_mapping(path))
    except json.JSONDecodeError:
        try:
            loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml, when built
            _refuse_duplicate_keys(yaml.compose(text, Loader=loader), path)
            config = yaml.load(text, Loader=loader)
        except yaml.YAMLError as e:
            raise ConfigError(f"config file {path} is not valid YAML: {e}") from None
    if not isinstance(config, dict):
        raise ConfigError(f"config file {path} must hold a mapping, got {_short(config)}")
    return config


def _json_mapping(path: Path):
    def mapping(pairs):
        keys = [k for k, _ in pairs]
        twice = sorted({k for k in keys if keys.count(k) > 1})
        if twice:
            raise ConfigError(
                f"config file {path}: key {twice[0]!r} written twice in one mapping; JSON "
                "keeps only the last one"
            )
        return dict(pairs)

    return mapping


def _refuse_duplicate_keys(node, path: Path, where: str = "") -> None:
    """Walk a composed YAML node tree; a mapping that holds one key twice is an error."""
    import yaml

    if isinstance(node, yaml.MappingNode):
        first_line: dict = {}
        for key_node, value_node in node.value:
            key = key_node.value if isinstance(key_node, yaml.ScalarNode) else None
            inner = f"{where}.{key}" if where else str(key)
            if key is not None and key != "<<":
                if key in first_line:
                    raise ConfigError(
                        f"config file {path}, line {key_node.start_mark.line + 1}: key "
                        f"{inner} written twice (first on line {first_line[key]}); YAML "
                        "would keep only the last one"
                    )
                first_line[key] = key_node.start_mark.line + 1
            _refuse_duplicate_keys(value_node, path, inner)
    elif isinstance(node, yaml.SequenceNode):
        for k, item in enumerate(node.value):
            _refuse_duplicate_keys(item, path, f"{where}[{k}]")


def check_config_files(paths) -> None:
    """`read_config_file` on every file Snakemake loaded (``workflow.configfiles``: the
    Snakefile's and every ``--configfile``), before their merged config is validated."""
    for path in paths:
        read_config_file(path)


def merge(base: dict, overlay: dict) -> dict:
    """A deep copy of ``base`` with ``overlay`` on top: mappings merge key by key, any other
    value replaces (as Snakemake merges a ``--configfile`` into the config)."""
    merged = copy.deepcopy(base)
    for key, value in overlay.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = merge(merged[key], value)
        else:
            merged[key] = copy.deepcopy(value)
    return merged


def validate(config: dict, schema_path: str | Path, source: str) -> None:
    """Validate against the JSON schema, as the workflow does (stage 1 of the module
    docstring's validation).

    Raises
    ------
    ConfigError
        Naming ``source`` and carrying jsonschema's message (field and value).
    """
    from snakemake.utils import validate as snakemake_validate

    try:
        snakemake_validate(config, str(Path(schema_path).resolve()))
    except Exception as e:  # snakemake's WorkflowError carries jsonschema's full message
        raise ConfigError(f"{source}: {e}") from None


def load(config_path: str | Path, overlays=()) -> tuple[dict, Study]:
    """Read, schema-validate and check a config file, with optional overlay files on top.

    The schema is ``schema.yaml`` beside the config file; the three stages of the module
    docstring's validation run, exactly as the workflow runs them at start-up.

    Returns
    -------
    config : dict
        The validated config.
    study : Study
    """
    config_path = Path(config_path)
    config = read_config_file(config_path)
    schema = config_path.parent / "schema.yaml"
    if not overlays:
        validate(config, schema, str(config_path))
        return config, check(config)
    for overlay in overlays:
        config, study = with_overlay(config, overlay, schema)
    return config, study


def with_overlay(
    config: dict, overlay: dict | str | Path, schema_path: str | Path, source: str | None = None
) -> tuple[dict, Study]:
    """The config with an overlay on top, validated and checked as the main config is.

    The one entry point for every config overlay (a ``--configfile``, a model variant): an
    overlay file is read by `read_config_file` (so a key written twice is refused), merged by
    `merge`, validated against the schema and checked by `check`.

    Parameters
    ----------
    config : dict
        The base config (not changed).
    overlay : dict or path
        The overlay, or the file holding it.
    schema_path : path
        The JSON schema (``config/schema.yaml``).
    source : str, optional
        What to call the overlay in errors (default: its file name, or ``overlay``).

    Raises
    ------
    ConfigError
        Naming the overlay, the field and the value.
    """
    if not isinstance(overlay, dict):
        source = source or str(overlay)
        overlay = read_config_file(overlay)
    source = source or "overlay"
    merged = merge(config, overlay)
    validate(merged, schema_path, source)
    try:
        return merged, check(merged)
    except ConfigError as e:
        raise ConfigError(f"{source}: {e}") from None


def check(config: dict) -> Study:
    """The structure and plausibility stages (2 and 3 of the module docstring) and the
    study's ids.

    Expects a config already validated against ``config/schema.yaml`` (stage 1).

    Raises
    ------
    ConfigError
        Naming the offending field and value.
    """
    _check_finite(config)
    design_values = _check_design_variables(
        config["design_variables"], config["perturbed_variables"]
    )
    components = tuple(config["components"])
    _check_effectors(config["effectors"], components)
    state_failure_sets = _check_states(config["states"], config["effectors"], components)
    _check_scenario(config["scenario"])
    _check_rate_factors(config["rate_perturbation_factors"])
    _check_relays(config["states"], config["tuning"]["relay"])
    _check_refine(config["tuning"]["refine"], config["flight"]["record_hz"])
    _check_margin(config["tuning"]["margin"])
    _check_sideslip_grids(config["aero"], config["flight"], config["aircraft"]["jsbsim"])
    _check_vmca_search(config["checks"]["vmca"]["search"])
    _check_record_interval("flight.dt_s", config["flight"]["dt_s"], config["flight"]["record_hz"])
    _check_lattice(config["lattice"])
    _check_published(config["published"]["state_probabilities_percent"])
    _check_validity(config["validity"])
    study = Study(
        geometry_ids=tuple(design_values),
        state_ids=tuple(config["states"]),
        component_ids=components,
        state_failure_sets=state_failure_sets,
        design_values=design_values,
        warnings=_check_plausibility(config, design_values),
    )
    _check_report(config["report"], config["mission_durations_h"], study)
    return study


def _check_finite(node, where: str = "") -> None:
    """Every number anywhere in the config is finite (NaN passes a schema's minimum and
    maximum, and infinity passes a one-sided bound)."""
    if isinstance(node, dict):
        for key, value in node.items():
            _check_finite(value, f"{where}.{key}" if where else str(key))
    elif isinstance(node, list):
        for k, value in enumerate(node):
            _check_finite(value, f"{where}[{k}]")
    elif isinstance(node, float) and not math.isfinite(node):
        raise ConfigError(f"{where}: {node} is not a finite number")


def _check_plausibility(config: dict, design_values: dict) -> tuple[str, ...]:
    """Refuse what `msda.plausibility` finds impossible; return the unusual findings the
    config has not acknowledged."""
    from msda.plausibility import RULE_IDS, evaluate

    acknowledged = config["acknowledged_unusual"]
    unknown = [a for a in acknowledged if a not in RULE_IDS]
    if unknown:
        raise ConfigError(
            f"acknowledged_unusual: {unknown} are not plausibility rules; rules: "
            f"{', '.join(RULE_IDS)} (config/README.md)"
        )
    findings = evaluate(config, design_values)
    impossible = [f.message for f in findings if f.impossible]
    if impossible:
        raise ConfigError(
            "impossible value(s), refused before any job:\n  " + "\n  ".join(impossible)
        )
    return tuple(
        f"{f.message} (acknowledged_unusual: [{f.rule.id}] silences this)"
        for f in findings
        if f.rule.id not in acknowledged
    )


def _check_published(table: dict) -> None:
    """Table 5 as printed: one value per published duration in every row."""
    durations = table["durations_h"]
    for state, row in table.items():
        if state != "durations_h" and len(row) != len(durations):
            raise ConfigError(
                f"published.state_probabilities_percent.{state}: {len(row)} values for "
                f"{len(durations)} durations_h {durations}"
            )


def _check_lattice(lattice: dict) -> None:
    """Every lifting surface in exactly one AVL COMPONENT group."""
    listed = [s for group in lattice["components"] for s in group]
    for surface in ("wing", "htail", "vtail"):
        if listed.count(surface) != 1:
            raise ConfigError(
                f"lattice.components: {surface} must be in exactly one group, got "
                f"{lattice['components']}"
            )


def _check_design_variables(variables: dict, perturbed: list | None) -> dict[str, dict[str, float]]:
    unknown = sorted(set(variables) - set(DESIGN_VARIABLES))
    if unknown:
        raise ConfigError(
            f"design_variables.{unknown[0]}: unknown design variable; "
            f"known: {', '.join(DESIGN_VARIABLES)}"
        )
    absent = [v for v in DESIGN_VARIABLES if v not in variables]
    if absent:
        raise ConfigError(
            f"design_variables: {', '.join(absent)} missing; the geometry needs every one of "
            f"{', '.join(DESIGN_VARIABLES)} (perturbed_variables chooses which are moved)"
        )
    missing = [v for v in (perturbed or []) if v not in variables]
    if missing:
        raise ConfigError(f"perturbed_variables: {missing} not in design_variables")
    for name, levels in variables.items():
        low, base, high = levels["low"], levels["baseline"], levels["high"]
        if not low < base < high:
            raise ConfigError(
                f"design_variables.{name}: levels must satisfy low < baseline < high, "
                f"got low={low}, baseline={base}, high={high}"
            )
    baseline = {name: float(levels["baseline"]) for name, levels in variables.items()}
    points = {BASELINE: baseline}
    for name, levels in variables.items():
        if perturbed is not None and name not in perturbed:
            continue
        for level in ("low", "high"):
            points[f"{name}_{level}"] = {**baseline, name: float(levels[level])}
    return points


def _check_effectors(effectors: dict, components: tuple[str, ...]) -> None:
    for name, needs in effectors.items():
        for component in needs:
            if component not in components:
                raise ConfigError(
                    f"effectors.{name}: needs unknown component {component!r}; "
                    f"components: {', '.join(components)}"
                )


def _check_states(
    states: dict, effectors: dict, components: tuple[str, ...]
) -> dict[str, tuple[frozenset[str], ...]]:
    owner: dict[frozenset[str], str] = {}
    sets_of: dict[str, tuple[frozenset[str], ...]] = {}
    for state, spec in states.items():
        failed = spec["failed"]
        # one set (a list of names) or several sets (a list of lists)
        groups = failed if failed and isinstance(failed[0], list) else [failed]
        sets = []
        for group in groups:
            for component in group:
                if component not in components:
                    raise ConfigError(
                        f"states.{state}.failed: unknown component {component!r}; "
                        f"components: {', '.join(components)}"
                    )
            key = frozenset(group)
            if key in owner:
                raise ConfigError(
                    f"states.{state}.failed: failure set {sorted(key)} already belongs to "
                    f"state {owner[key]}; each set must map to exactly one state"
                )
            owner[key] = state
            sets.append(key)
        sets_of[state] = tuple(sets)
        _check_loops(state, spec, effectors, sets)

    for size in range(len(components) + 1):
        for combo in itertools.combinations(components, size):
            if frozenset(combo) not in owner:
                raise ConfigError(
                    f"states: failure set {list(combo)} belongs to no state; "
                    "every subset of the components must map to exactly one state"
                )
    if owner.get(frozenset()) != NOMINAL_STATE:
        raise ConfigError(
            f"states.{NOMINAL_STATE}: must be the state with no failed component (failed: []), "
            f"found {owner.get(frozenset())!r}"
        )
    return sets_of


def _check_loops(state: str, spec: dict, effectors: dict, sets: list[frozenset[str]]) -> None:
    """Every loop the state routes (`msda.flight.loops.LOOPS`) names an effector that exists
    and works in the state, and no effector serves two loops."""
    chosen: dict[str, str] = {}
    for row in LOOPS:
        if row.state_key is None:
            continue
        key = row.state_key
        effector = spec[key]
        if effector == NO_EFFECTOR:
            continue
        if effector not in effectors:
            raise ConfigError(
                f"states.{state}.{key}: unknown effector {effector!r}; "
                f"effectors: {', '.join(effectors)}, or {NO_EFFECTOR!r}"
            )
        for failed in sets:
            broken = sorted(set(effectors[effector]) & failed)
            if broken:
                raise ConfigError(
                    f"states.{state}.{key}: effector {effector!r} needs failed "
                    f"component(s) {broken}"
                )
        if effector in chosen:
            raise ConfigError(
                f"states.{state}: {chosen[effector]} and {key} are both {effector!r}; "
                "one effector serves one loop"
            )
        chosen[effector] = key


def _check_scenario(scenario: dict) -> None:
    # the schema holds each end non-negative
    start, end = scenario["metric_window_s"]
    duration = scenario["duration_s"]
    if not start < end <= duration:
        raise ConfigError(
            f"scenario.metric_window_s: must satisfy start < end <= duration_s ({duration}), "
            f"got {[start, end]}"
        )
    if not scenario["engine_failure_time_s"] < duration:
        raise ConfigError(
            f"scenario.engine_failure_time_s: must be before duration_s ({duration}), "
            f"got {scenario['engine_failure_time_s']}"
        )


def _check_vmca_search(search: dict) -> None:
    start, floor = search["start_stall_ratio"], search["floor_stall_ratio"]
    if not floor < start:
        raise ConfigError(
            f"checks.vmca.search: floor_stall_ratio ({floor}) must be below "
            f"start_stall_ratio ({start})"
        )


def _check_rate_factors(factors: list) -> None:
    low, high = factors
    if not low < 1.0 < high:
        raise ConfigError(
            f"rate_perturbation_factors: must be [low, high] with low < 1 < high, got {factors}"
        )


def _check_relays(states: dict, relay: dict) -> None:
    """Every (loop, effector) a state closes needs a relay amplitude to be tuned with."""
    for state, spec in states.items():
        for row in LOOPS:
            effector = row.effector(spec)
            if effector is not None and effector not in relay[row.name]["amplitude"]:
                where = f"states.{state}.{row.state_key}" if row.state_key else "every state"
                raise ConfigError(
                    f"tuning.relay.{row.name}.amplitude: no amplitude for effector "
                    f"{effector!r}, which {where} uses"
                )


def _check_refine(refine: dict, record_hz: float) -> None:
    """The Ziegler-Nichols gains must lie inside the gain range (they are a start), each
    range must be one, the surrogate's step must divide the record interval as the study's
    does, and each pattern search's last poll step may not exceed its first."""
    gain_range, tau = refine["gain_range"], refine["time_constant_s"]
    if not gain_range["min"] < 1.0 < gain_range["max"]:
        raise ConfigError(
            "tuning.refine.gain_range: must satisfy min < 1 < max (1 x the Ziegler-Nichols "
            f"gains is a start), got {gain_range}"
        )
    if not tau["min"] < tau["max"]:
        raise ConfigError(f"tuning.refine.time_constant_s: must satisfy min < max, got {tau}")
    _check_record_interval("tuning.refine.surrogate.dt_s", refine["surrogate"]["dt_s"], record_hz)
    for stage in ("surrogate", "polish"):
        spec = refine[stage]
        if spec["step_min"] > spec["step"]:
            raise ConfigError(
                f"tuning.refine.{stage}.step_min: must not exceed tuning.refine.{stage}.step "
                f"({spec['step']}), got {spec['step_min']}"
            )


def _check_margin(margin: dict) -> None:
    """The bisection's resolution must fit inside the range it bisects."""
    if margin["resolution_db"] > margin["limit_db"]:
        raise ConfigError(
            "tuning.margin.resolution_db: must not exceed tuning.margin.limit_db "
            f"({margin['limit_db']}), got {margin['resolution_db']}"
        )


def _check_record_interval(where: str, dt_s: float, record_hz: float) -> None:
    """A flight records every whole number of steps (`msda.flight.simulate.Simulator`)."""
    steps = 1.0 / (dt_s * record_hz)
    if abs(steps - round(steps)) > 1e-6:
        raise ConfigError(
            f"{where}: must divide the record interval 1/flight.record_hz "
            f"({1.0 / record_hz:g} s) into whole steps, got {dt_s}"
        )


def _check_sideslip_grids(aero: dict, flight: dict, jsbsim: dict) -> None:
    """The large-sideslip tables start at zero, rise, and reach where a flight may go: the
    departure sideslip and the rudder's travel."""
    limits = {
        "beta_deg": (flight["departure"]["max_abs_beta_deg"], "flight.departure.max_abs_beta_deg"),
        "rudder_deg": (
            max(abs(v) for v in jsbsim["control_limits"]["rudder_deg"]),
            "aircraft.jsbsim.control_limits.rudder_deg",
        ),
    }
    for key, (reach, source) in limits.items():
        grid = aero[key]
        if grid[0] != 0.0 or any(b <= a for a, b in zip(grid, grid[1:], strict=False)):
            raise ConfigError(f"aero.{key}: must start at 0 and rise, got {grid}")
        if grid[-1] < reach:
            raise ConfigError(f"aero.{key}: must reach {reach} ({source}), ends at {grid[-1]}")


def _check_report(report: dict, durations_h: list, study: Study) -> None:
    for metric, drawn in report["sensitivity_durations_h"].items():
        unknown = [t for t in drawn if t not in durations_h]
        if unknown:
            raise ConfigError(
                f"report.sensitivity_durations_h.{metric}: {unknown} not in mission_durations_h "
                f"{durations_h}"
            )
    case = report["time_history_case"]
    for key, known in (("geometry", study.geometry_ids), ("state", study.state_ids)):
        if case[key] not in known:
            raise ConfigError(
                f"report.time_history_case.{key}: {case[key]!r} is not one of the study's: "
                f"{', '.join(known)}"
            )


def _check_validity(validity: dict) -> None:
    """Every named bound is a per-geometry quantity msda reads, and every range has
    low < high where both are numbers."""
    for method, spec in validity.items():
        for key in ANGLES:
            bounds = spec.get(key, [None, None])
            for bound in bounds:
                if isinstance(bound, str) and bound_name(bound) not in GEOMETRY_BOUNDS:
                    raise ConfigError(
                        f"validity.{method}.{key}: unknown bound {bound!r}; a bound is a number, "
                        f"null or one of {', '.join(GEOMETRY_BOUNDS)} (-name: its negative)"
                    )
            low, high = bounds
            numbers = all(isinstance(b, (int, float)) for b in bounds)
            if numbers and not low < high:
                raise ConfigError(f"validity.{method}.{key}: must be [low, high], got {bounds}")


def _short(value) -> str:
    text = repr(value)
    return text if len(text) <= 60 else text[:57] + "..."
