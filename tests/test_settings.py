"""One home per setting (config/README.md#validation): every default is config/config.yaml's,
the schema declares none, a document that cites one names its key and says it is the
default, and each settings class reads exactly the fields of its schema section."""

import ast
import dataclasses
import itertools
import math
import re
from collections.abc import Mapping

import pytest
import yaml
from conftest import CONFIG_DIR, ROOT

from msda.aircraft.fin import FinStall
from msda.aircraft.interface import control_limits_from_config
from msda.aircraft.jsbsim_model import propulsion_from_config
from msda.flight.scenario import Scenario
from msda.flight.simulate import FlightSettings
from msda.qualities.flying_qualities import Checks
from msda.tuning.margins import MarginSettings
from msda.tuning.refinement import RefineSettings
from msda.tuning.relay import RelaySettings

CONFIG = yaml.safe_load((CONFIG_DIR / "config.yaml").read_text())
SCHEMA = yaml.safe_load((CONFIG_DIR / "schema.yaml").read_text())
DOCUMENTS = (
    "README.md",
    "config/README.md",
    *(f"docs/{p.name}" for p in sorted((ROOT / "docs").glob("*.md"))),
)

NUMBER = r"-?(?:\d{1,3}(?:,\d{3})+|\d+)(?:\.\d+)?(?:e-?\d+)?(?:/\d+)?"
#: The one way a document cites a default: the backquoted dotted key, a comma, ``default``
#: and the value (a number, ``1/120`` or ``1,000`` included, a ``[list]``, a backquoted
#: string, ``true`` or ``false``), a unit or a remark after it:
#: "`tuning.refine.polish.step_min`, default 0.001".
CITATION = re.compile(
    r"`(?P<key>[a-z_][a-z0-9_]*(?:\.[a-z0-9_]+)+)`,\s+(?P<word>default)\s+"
    rf"(?P<value>{NUMBER}|\[[^\]]*\]|`[^`]+`|true|false)"
)
#: "default" or "defaults" before a number or a list: each must be a `CITATION`'s.
DEFAULT_BEFORE_VALUE = re.compile(rf"\bdefaults?\s+(?:{NUMBER}|\[)")


def _line(text: str, at: int) -> int:
    return text.count("\n", 0, at) + 1


def _cited(text: str):
    """The value a citation writes, as YAML would read it."""
    if text.startswith("`"):
        return text[1:-1]
    if text in ("true", "false"):
        return text == "true"
    if text.startswith("["):
        return yaml.safe_load(text)
    numerator, _, denominator = text.replace(",", "").partition("/")
    return float(numerator) / float(denominator) if denominator else float(numerator)


def _same(cited, value) -> bool:
    if isinstance(value, bool) or isinstance(cited, bool):
        return type(cited) is type(value) and cited == value
    if isinstance(value, list):
        return (
            isinstance(cited, list)
            and len(cited) == len(value)
            and all(_same(c, v) for c, v in zip(cited, value, strict=True))
        )
    if isinstance(value, (int, float)):
        return isinstance(cited, (int, float)) and math.isclose(cited, value, rel_tol=1e-12)
    return cited == value


def citation_problems(text: str, where: str, config: dict) -> list[str]:
    """Every citation in ``text`` whose key is not a value of ``config`` or whose value is
    not the config's, and every default written otherwise than as a citation."""
    problems = []
    cited_at = set()
    for m in CITATION.finditer(text):
        cited_at.add(m.start("word"))
        key, at = m["key"], f"{where}:{_line(text, m.start())}"
        node = config
        for part in key.split("."):
            if not isinstance(node, Mapping) or part not in node:
                problems.append(f"{at}: `{key}` is not a key of config/config.yaml")
                break
            node = node[part]
        else:
            if isinstance(node, Mapping):
                problems.append(f"{at}: `{key}` is a section; cite one of its values")
            elif not _same(_cited(m["value"]), node):
                problems.append(
                    f"{at}: `{key}`, default {m['value']}, but config.yaml has {node!r}"
                )
    for m in DEFAULT_BEFORE_VALUE.finditer(text):
        if m.start() not in cited_at:
            problems.append(
                f"{where}:{_line(text, m.start())}: {m[0]!r} is not a citation; write "
                '"`the.dotted.key`, default <value>", one key each'
            )
    return problems


def test_every_cited_default_is_the_configs():
    problems, count = [], 0
    for name in DOCUMENTS:
        text = (ROOT / name).read_text()
        count += len(CITATION.findall(text))
        problems += citation_problems(text, name, CONFIG)
    assert not problems, "\n".join(problems)
    assert count > 40, f"only {count} citations found: is the pattern still the documents'?"


@pytest.mark.parametrize(
    "text, needle",
    [
        ("`tuning.refine.polish.step_min`, default 0.002", "config.yaml has 0.001"),
        ("`tuning.refine.polish.step_mini`, default 0.001", "not a key of config/config.yaml"),
        ("`tuning.refine.polish`, default 0.001", "is a section"),
        ("`tuning.zn_rule`, default `no_overshoot`", "config.yaml has 'classic'"),
        ("`tuning.refine.warm_start`, default false", "config.yaml has True"),
        ("`scenario.metric_window_s`, default [40, 50] s", "config.yaml has [40.0, 60.0]"),
        ("`flight.dt_s`, default 1/100 s", "config.yaml has 0.00833"),
        ("the polish's last step (default 0.001)", "is not a citation"),
        ("`tuning.refine.gain_range.min` and `.max` (defaults 0.01 and 100)", "not a citation"),
    ],
)
def test_the_citation_check_refuses_a_wrong_value_a_wrong_key_and_another_pattern(text, needle):
    problems = citation_problems(text, "doc.md", CONFIG)
    assert len(problems) == 1 and needle in problems[0], problems


def test_a_right_citation_passes():
    text = (
        "`tuning.refine.polish.step_min`, default 0.001: `flight.dt_s`, default 1/120 s, "
        "`tuning.refine.polish.max_flights`, default 1,000, `tuning.zn_rule`, default `classic`,"
        " `tuning.refine.warm_start`, default true, `scenario.metric_window_s`, default\n"
        "[40, 60] s and `tuning.refine.polish.decrease`, default 1e-4"
    )
    assert citation_problems(text, "doc.md", CONFIG) == []


def _schema_defaults(node, where=""):
    if isinstance(node, Mapping):
        if "default" in node:
            yield where
        for key, value in node.items():
            yield from _schema_defaults(value, f"{where}/{key}")
    elif isinstance(node, list):
        for k, value in enumerate(node):
            yield from _schema_defaults(value, f"{where}[{k}]")


def test_the_schema_declares_no_default():
    """A schema default would be a second home for a value config.yaml holds (or one that a
    reader of config.yaml cannot see)."""
    assert list(_schema_defaults(SCHEMA)) == []


# ------------------------------------------------------------ settings classes and schema


def _resolve(schema: dict, root: dict) -> dict:
    while "$ref" in schema:
        name = schema["$ref"].removeprefix("#/$defs/")
        schema = {**root["$defs"][name], **{k: v for k, v in schema.items() if k != "$ref"}}
    return schema


def _section_schema(path: str, root: dict) -> dict:
    schema = root
    for key in path.split("."):
        schema = _resolve(schema["properties"][key], root)
    return schema


def tagged(schema: dict, root: dict, tags) -> object:
    """An instance of ``schema`` with every leaf a number no other leaf holds: every property
    (required or not), every allowed name of a map, every item of an array."""
    schema = _resolve(schema, root)
    if "properties" in schema:
        return {k: tagged(v, root, tags) for k, v in schema["properties"].items()}
    if schema.get("type") == "object":
        names = _resolve(schema["propertyNames"], root)["enum"]
        return {n: tagged(schema["additionalProperties"], root, tags) for n in names}
    if schema.get("type") == "array":
        count = schema.get("maxItems", schema.get("minItems", 2))
        return [tagged(schema["items"], root, tags) for _ in range(count)]
    return float(next(tags))


def _leaves(node, where=""):
    if isinstance(node, Mapping):
        for key, value in node.items():
            yield from _leaves(value, f"{where}.{key}" if where else key)
    elif isinstance(node, list):
        for k, value in enumerate(node):
            yield from _leaves(value, f"{where}[{k}]")
    else:
        yield where, node


def _numbers(value):
    if dataclasses.is_dataclass(value):
        for f in dataclasses.fields(value):
            yield from _numbers(getattr(value, f.name))
    elif isinstance(value, Mapping):
        for v in value.values():
            yield from _numbers(v)
    elif isinstance(value, (list, tuple)):
        for v in value:
            yield from _numbers(v)
    elif isinstance(value, (int, float)) and not isinstance(value, bool):
        yield float(value)


def _fields(obj, where=""):
    """Each field of a settings object (nested settings objects, in mappings too, field by
    field), with its value."""
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        path = f"{where}.{f.name}" if where else f.name
        if dataclasses.is_dataclass(value):
            yield from _fields(value, path)
        elif (
            isinstance(value, Mapping)
            and value
            and all(dataclasses.is_dataclass(v) for v in value.values())
        ):
            for key, v in value.items():
                yield from _fields(v, f"{path}.{key}")
        else:
            yield path, value


def _covered(path: str, listed: Mapping) -> bool:
    return any(path == p or path.startswith(f"{p}.") or path.startswith(f"{p}[") for p in listed)


def field_problems(schema: dict, root: dict, build, read_elsewhere=None, set_elsewhere=None):
    """Where a settings class built by ``build(section)`` and the schema ``schema`` of its
    section disagree: a schema key whose value no field holds (one ``read_elsewhere``, a
    mapping of key to its reader, excepted), and a field that holds no schema key's value
    (one ``set_elsewhere``, a mapping of field to where its value comes from, excepted)."""
    section = tagged(schema, root, itertools.count(10_000_001))
    try:
        obj = build(section)
    except TypeError as e:  # a field without its key, or a key without its field
        return [f"building it from its section fails: {e}"]
    held = set(_numbers(obj))
    problems = [
        f"schema key {path} is read by no field"
        for path, tag in _leaves(section)
        if tag not in held and not _covered(path, read_elsewhere or {})
    ]
    tags = {tag for _, tag in _leaves(section)}
    problems += [
        f"field {path} holds no schema key's value"
        for path, value in _fields(obj)
        if not tags & set(_numbers(value)) and not _covered(path, set_elsewhere or {})
    ]
    return problems


def _with(config: dict, path: str, value) -> dict:
    """``config`` with ``value`` at the dotted ``path`` (copied along the path only)."""
    head, _, rest = path.partition(".")
    return {**config, head: _with(config[head], rest, value) if rest else value}


#: Each settings class: its schema section, how it is built from that section (the rest
#: of the config the study's), the section's keys another reader takes, and the fields
#: whose values come from elsewhere.
SETTINGS = {
    "RefineSettings": ("tuning.refine", RefineSettings.from_config, {}, {}),
    "RelaySettings": (
        "tuning",
        RelaySettings.from_config,
        {"refine": "RefineSettings", "margin": "MarginSettings"},
        {},
    ),
    "MarginSettings": ("tuning.margin", MarginSettings.from_config, {}, {}),
    "FlightSettings": ("flight", FlightSettings.from_config, {}, {}),
    "Scenario": ("scenario", Scenario.from_config, {}, {}),
    "Checks": (
        "checks",
        lambda s: Checks.from_config(s, CONFIG["aircraft"]),
        {
            f"{check}.{key}": "msda.report.checks, the comparison with the published value"
            for check, key in itertools.product(
                ("stall", "vmca", "climb"), ("published_kcas", "published_fpm", "target_percent")
            )
        },
        {
            "weight_lb": "aircraft.max_takeoff_weight_lb",
            "vmca.weight_lb": "aircraft.max_takeoff_weight_lb",
            "vmca.cg_shift_ft": "each geometry's, from vmca_cg_mac_fraction",
        },
    ),
    "ControlLimits": (
        "aircraft.jsbsim.control_limits",
        lambda s: control_limits_from_config(_with(CONFIG["aircraft"], "jsbsim.control_limits", s)),
        {},
        {},
    ),
    "PropulsionParams": (
        "aircraft.jsbsim.propulsion",
        lambda s: propulsion_from_config(
            _with(CONFIG["aircraft"], "jsbsim.propulsion", s), CONFIG["scenario"]
        ),
        {},
        {
            "power_shp": "aircraft.engines",
            "governed_rpm": "aircraft.engines",
            "propeller": "aircraft.engines (PropellerDesign.from_engines)",
            "p_factor_condition": "the scenario's altitude and airspeed",
        },
    ),
    "FinStall": ("aero.fin", lambda s: FinStall(**s), {}, {}),
}


@pytest.mark.parametrize("name", SETTINGS)
def test_a_settings_class_and_its_schema_section_name_the_same_fields(name):
    path, build, read_elsewhere, set_elsewhere = SETTINGS[name]
    problems = field_problems(
        _section_schema(path, SCHEMA), SCHEMA, build, read_elsewhere, set_elsewhere
    )
    assert not problems, f"{name} against schema {path}:\n" + "\n".join(problems)


def test_every_class_with_from_config_is_checked_against_the_schema():
    found = set()
    for path in (ROOT / "src" / "msda").rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ClassDef) and any(
                isinstance(f, ast.FunctionDef) and f.name == "from_config" for f in node.body
            ):
                found.add(node.name)
    assert found - set(SETTINGS) == set(), "add them to SETTINGS"


@dataclasses.dataclass(frozen=True)
class _Toy:
    step: float
    step_min: float


_TOY = {
    "type": "object",
    "properties": {"step": {"type": "number"}, "step_min": {"type": "number"}},
}


def test_the_field_check_refuses_a_field_or_a_key_on_one_side_only():
    """A key the schema adds, a field the class adds, a key the builder leaves unread and
    a field it sets from a constant each fail."""
    assert field_problems(_TOY, {}, lambda s: _Toy(**s)) == []
    wider = {**_TOY, "properties": {**_TOY["properties"], "extra": {"type": "number"}}}
    (problem,) = field_problems(wider, {}, lambda s: _Toy(**s))
    assert "fails" in problem and "extra" in problem
    narrower = {**_TOY, "properties": {"step": {"type": "number"}}}
    (problem,) = field_problems(narrower, {}, lambda s: _Toy(**s))
    assert "fails" in problem and "step_min" in problem
    (problem,) = field_problems(wider, {}, lambda s: _Toy(s["step"], s["step_min"]))
    assert problem == "schema key extra is read by no field"
    (problem,) = field_problems(narrower, {}, lambda s: _Toy(s["step"], 0.001))
    assert problem == "field step_min holds no schema key's value"
