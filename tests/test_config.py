"""Config validation: the study config is valid, and each kind of bad input is refused
with a message that names the field and the bad value: schema and structure, non-finite
numbers anywhere, keys written twice in any config file or overlay, and the plausibility
rules (impossible values refused, unusual ones warned about and acknowledgeable)."""

import json
import re

import pytest
import yaml
from conftest import CONFIG_DIR, write_config

from msda.config import ConfigError, load, read_config_file, with_overlay
from msda.plausibility import RULES


def test_study_config_is_valid():
    config, study = load(CONFIG_DIR / "config.yaml")
    assert study.geometry_ids[0] == "baseline"
    assert len(study.geometry_ids) == 23
    assert study.state_ids == ("N", "S1", "S2", "S3", "S4", "S5", "S6", "S7")
    assert study.component_ids == ("rudder", "aileron", "engine")
    # the schema fills in the optional repair rate
    assert config["components"]["rudder"]["repair_rate_per_h"] == 0.0


def test_design_points_move_one_variable(base_config):
    _, study = load(CONFIG_DIR / "config.yaml")
    base = study.design_point("baseline")
    low = study.design_point("wing_span_low")
    assert low["wing_span"] == 49.05
    assert {k: v for k, v in low.items() if k != "wing_span"} == {
        k: v for k, v in base.items() if k != "wing_span"
    }
    with pytest.raises(ConfigError, match="unknown geometry id 'wing_spam_low'"):
        study.design_point("wing_spam_low")


def _set(config, path, value):
    *head, last = path
    node = config
    for key in head:
        node = node[key]
    if value is _DELETE:
        del node[last]
    else:
        node[last] = value


_DELETE = object()

# (what is wrong, path into the config, new value, text the message must contain)
BAD = [
    ("wrong type", ("scenario", "altitude_ft"), "high", ["altitude_ft", "'high'"]),
    ("missing key", ("scenario", "metric_window_s"), _DELETE, ["metric_window_s"]),
    (
        "negative rate",
        ("components", "rudder", "failure_rate_per_h"),
        -2e-6,
        ["failure_rate_per_h", "-2e-06"],
    ),
    (
        "negative repair rate",
        ("components", "engine", "repair_rate_per_h"),
        -0.1,
        ["repair_rate_per_h", "-0.1"],
    ),
    (
        "levels out of order",
        ("design_variables", "wing_span", "low"),
        60.0,
        ["design_variables.wing_span", "low=60.0"],
    ),
    (
        "chord fraction above one",
        ("design_variables", "rudder_chord", "high"),
        1.2,
        ["design_variables.rudder_chord.high = 1.2", "possible range (0, 1)"],
    ),
    (
        "unknown effector",
        ("states", "S3", "bank_effector"),
        "spoiler",
        ["states.S3.bank_effector", "'spoiler'"],
    ),
    (
        "effector of a failed component",
        ("states", "S2", "yaw_effector"),
        "rudder",
        ["states.S2.yaw_effector", "'rudder'", "rudder"],
    ),
    (
        "one effector on both loops",
        ("states", "N", "yaw_effector"),
        "aileron",
        ["states.N", "'aileron'"],
    ),
    (
        "failure set in two states",
        ("states", "S7", "failed"),
        ["rudder", "aileron"],
        ["states.S7.failed", "['aileron', 'rudder']", "S6"],
    ),
    (
        "unknown component in a state",
        ("states", "S1", "failed"),
        ["engin"],
        ["states.S1.failed", "'engin'"],
    ),
    (
        "metric window past the run",
        ("scenario", "metric_window_s"),
        [40.0, 70.0],
        ["scenario.metric_window_s", "70.0"],
    ),
    (
        "unknown design variable",
        ("design_variables", "flap_chord"),
        {"low": 0.2, "baseline": 0.25, "high": 0.3, "unit": "chord fraction"},
        ["design_variables.flap_chord"],
    ),
    ("unknown top-level key", ("tuning_seed",), 3, ["tuning_seed"]),
    (
        "rate factors not around one",
        ("rate_perturbation_factors",),
        [1.1, 1.2],
        ["rate_perturbation_factors", "[1.1, 1.2]"],
    ),
    (
        "bad failed-engine side",
        ("scenario", "failed_engine"),
        "middle",
        ["failed_engine", "'middle'"],
    ),
    (
        "Ziegler-Nichols gains outside the gain range",
        ("tuning", "refine", "gain_range"),
        {"min": 1.5, "max": 10.0},
        ["tuning.refine.gain_range", "1.5"],
    ),
    (
        "an empty range of time constants",
        ("tuning", "refine", "time_constant_s"),
        {"min": 10.0, "max": 10.0},
        ["tuning.refine.time_constant_s", "10.0"],
    ),
    (
        "surrogate step not dividing the record interval",
        ("tuning", "refine", "surrogate", "dt_s"),
        0.03,
        ["tuning.refine.surrogate.dt_s", "0.03"],
    ),
    (
        "polish ending on a coarser step than it starts",
        ("tuning", "refine", "polish", "step_min"),
        0.02,
        ["tuning.refine.polish.step_min", "0.02"],
    ),
    (
        "negative tolerance",
        ("tuning", "refine", "tolerance_rms", "bank"),
        -1.0,
        ["tolerance_rms", "-1.0"],
    ),
    (
        "sideslip tables short of the departure sideslip",
        ("aero", "beta_deg"),
        [0.0, 1.0, 10.0, 20.0],
        ["aero.beta_deg", "30.0", "max_abs_beta_deg", "20.0"],
    ),
    (
        "rudder table short of the rudder's travel",
        ("aero", "rudder_deg"),
        [0.0, 5.0, 20.0],
        ["aero.rudder_deg", "25.0", "control_limits.rudder_deg"],
    ),
    (
        "sideslip grid not from zero",
        ("aero", "beta_deg"),
        [1.0, 10.0, 30.0],
        ["aero.beta_deg", "[1.0, 10.0, 30.0]"],
    ),
    (
        "excrescence with both an area and a fraction",
        ("aircraft", "drag", "excrescences", "cabin_air"),
        {"component": "fuselage", "drag_area_ft2": 0.04, "fraction_of_component": 0.1},
        ["cabin_air"],
    ),
    (
        "excrescence on an unknown component",
        ("aircraft", "drag", "excrescences", "cabin_air"),
        {"component": "cabin", "drag_area_ft2": 0.04},
        ["cabin_air", "'cabin'"],
    ),
    (
        "VMCA search floor above its start",
        ("checks", "vmca", "search", "floor_stall_ratio"),
        1.5,
        ["checks.vmca.search", "1.5"],
    ),
    (
        "bank beyond what 23.149 could allow",
        ("checks", "vmca", "bank_deg"),
        30.0,
        ["bank_deg", "30.0"],
    ),
    (
        "step study ratio of one",
        ("reachability", "step_study_ratio"),
        1.0,
        ["step_study_ratio", "1.0"],
    ),
    (
        "unknown per-geometry bound of a range of validity",
        ("validity", "lattice", "alpha_deg"),
        [None, "alpha_stal_deg"],
        ["validity.lattice.alpha_deg", "'alpha_stal_deg'", "alpha_stall_deg", "-name"],
    ),
    (
        "range of validity upside down",
        ("validity", "crossflow", "beta_deg"),
        [60.0, -60.0],
        ["validity.crossflow.beta_deg", "[60.0, -60.0]"],
    ),
    (
        "range of validity with one bound",
        ("validity", "crossflow", "beta_deg"),
        [60.0],
        ["beta_deg", "[60.0]"],
    ),
    (
        "time history of a geometry the study does not fly",
        ("report", "time_history_case", "geometry"),
        "flap_chord_low",
        ["report.time_history_case.geometry", "'flap_chord_low'"],
    ),
    (
        "time history of an unknown state",
        ("report", "time_history_case", "state"),
        "S9",
        ["report.time_history_case.state", "'S9'"],
    ),
]


@pytest.mark.parametrize("what, path, value, needles", BAD, ids=[b[0] for b in BAD])
def test_bad_config_is_refused_with_field_and_value(config, tmp_path, what, path, value, needles):
    _set(config, path, value)
    with pytest.raises(ConfigError) as err:
        load(write_config(config, tmp_path))
    message = str(err.value)
    for needle in needles:
        assert needle in message, f"{what}: {needle!r} not in {message!r}"


def test_state_left_out_is_refused(config, tmp_path):
    del config["states"]["S5"]
    with pytest.raises(
        ConfigError, match=r"failure set \['rudder', 'engine'\] belongs to no state"
    ):
        load(write_config(config, tmp_path))


def test_unreadable_and_non_yaml_files(tmp_path):
    with pytest.raises(ConfigError, match="cannot read config file"):
        load(tmp_path / "nothing.yaml")
    bad = tmp_path / "config.yaml"
    bad.write_text("states: [unclosed\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load(bad)


# ------------------------------------------------------------------ finiteness

NON_FINITE = [
    (("components", "rudder", "failure_rate_per_h"), float("nan")),
    (("safety", "min_ps_fpm"), float("nan")),
    (("flight", "departure", "max_abs_alpha_deg"), float("nan")),
    (("flight", "dt_s"), float("nan")),
    (("design_variables", "wing_span", "low"), float("nan")),
    (("scenario", "airspeed_kcas"), float("inf")),
    (("tuning", "refine", "gain_range", "max"), float("inf")),
    (("mission_durations_h",), [8.0, float("nan")]),
]


@pytest.mark.parametrize("path, value", NON_FINITE, ids=[".".join(p) for p, _ in NON_FINITE])
def test_a_number_that_is_not_finite_is_refused_anywhere(config, tmp_path, path, value):
    """JSON Schema's minimum and maximum let NaN through (every comparison with NaN is
    false); `check` tests every number of the config tree."""
    _set(config, path, value)
    with pytest.raises(ConfigError, match=r"is not a finite number") as err:
        load(write_config(config, tmp_path))
    assert ".".join(path) in str(err.value)


def test_finiteness_covers_keys_added_later(config):
    """The check walks the whole tree, so a key another stage adds is covered unlisted."""
    from msda.config import check

    config["aero"]["section_clmax"]["fin"] = float("nan")  # not (yet) a schema key
    with pytest.raises(ConfigError, match=r"aero.section_clmax.fin: nan is not a finite"):
        check(config)


# ------------------------------------------------------------------ duplicate keys


def test_a_key_written_twice_is_refused_naming_both_lines(tmp_path):
    text = (CONFIG_DIR / "config.yaml").read_text()
    state = "  S1: {failed: [engine],"
    assert state in text
    text = text.replace(
        state,
        "  S1: {failed: [rudder], bank_effector: aileron, "
        "yaw_effector: differential_thrust}\n" + state,
        1,
    )
    path = tmp_path / "config.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError) as err:
        read_config_file(path)
    message = str(err.value)
    assert "key states.S1 written twice" in message and str(path) in message
    second, first = (int(n) for n in re.findall(r"line (\d+)", message))
    assert text.splitlines()[first - 1].startswith("  S1:")
    assert text.splitlines()[second - 1].startswith("  S1:") and second == first + 1


def test_a_top_level_section_written_twice_is_refused(tmp_path):
    path = tmp_path / "config.yaml"
    path.write_text((CONFIG_DIR / "config.yaml").read_text() + "safety:\n  min_ps_fpm: 0.0\n")
    with pytest.raises(ConfigError, match=r"key safety written twice"):
        load(path)


def test_json_config_with_a_key_twice_is_refused(tmp_path):
    path = tmp_path / "over.json"
    path.write_text('{"safety": {"min_ps_fpm": 200.0, "min_ps_fpm": 100.0}}')
    with pytest.raises(ConfigError, match=r"'min_ps_fpm' written twice"):
        read_config_file(path)


def test_overlays_are_read_merged_validated_and_checked(config, tmp_path):
    """The one entry point every overlay (a --configfile, a model variant) goes through."""
    base = load(write_config(config, tmp_path / "base"))[0]
    schema = CONFIG_DIR / "schema.yaml"
    merged, study = with_overlay(base, {"safety": {"min_ps_fpm": 150.0}}, schema, "variant x")
    assert merged["safety"] == {"min_ps_fpm": 150.0, "max_phi_dev_deg": 5.0}
    assert base["safety"]["min_ps_fpm"] == 200.0 and study.state_ids[0] == "N"
    twice = tmp_path / "twice.yaml"
    twice.write_text("safety:\n  min_ps_fpm: 150.0\n  min_ps_fpm: 100.0\n")
    with pytest.raises(ConfigError, match=r"twice.yaml, line 3: key safety.min_ps_fpm"):
        with_overlay(base, twice, schema)
    for overlay, needles in (
        ({"safety": {"min_ps_fpm": float("nan")}}, ["variant x", "safety.min_ps_fpm", "nan"]),
        ({"scenario": {"altitude_ft": "high"}}, ["variant x", "'high'"]),
        ({"design_variables": {"engine_y": {"high": 40.0}}}, ["variant x", "engine_on_wing"]),
    ):
        with pytest.raises(ConfigError) as err:
            with_overlay(base, overlay, schema, "variant x")
        assert all(n in str(err.value) for n in needles), err.value
    # an overlay file through load()
    over = tmp_path / "over.yaml"
    over.write_text("safety: {min_ps_fpm: 100.0, max_phi_dev_deg: 4.0}\n")
    merged, _ = load(write_config(config, tmp_path / "base2"), overlays=[over])
    assert merged["safety"] == {"min_ps_fpm": 100.0, "max_phi_dev_deg": 4.0}


def test_a_config_file_that_is_not_text_or_not_a_mapping(tmp_path):
    binary = tmp_path / "binary.yaml"
    binary.write_bytes(b"\xff\xfe\x00s\x00a")
    with pytest.raises(ConfigError, match=r"binary.yaml is not UTF-8 text"):
        read_config_file(binary)
    listing = tmp_path / "list.yaml"
    listing.write_text("- 1\n- 2\n")
    with pytest.raises(ConfigError, match=r"list.yaml must hold a mapping"):
        read_config_file(listing)


# ------------------------------------------------------------------ plausibility

# (what is wrong, edit, texts the message must contain: the rule, the field = value, range)
IMPOSSIBLE = [
    (
        "alpha sweep reversed",
        ("aero", "alpha_sweep_deg"),
        [14.0, -6.0, 2.0],
        ["alpha_sweep_points", "aero.alpha_sweep_deg = [14.0, -6.0, 2.0]", "[2, 10000]"],
    ),
    (
        "alpha sweep step zero",
        ("aero", "alpha_sweep_deg"),
        [-6.0, 14.0, 0.0],
        ["alpha_sweep_points", "[2, 10000]"],
    ),
    (
        "engine beyond the wing tip",
        ("design_variables", "engine_y", "high"),
        40.0,
        ["engine_on_wing", "design_variables.engine_y.high = 40", "engine_y_high", "(0, 1)"],
    ),
    (
        "propeller through the fuselage",
        ("design_variables", "engine_y", "low"),
        3.0,
        ["propeller_clearance", "design_variables.engine_y.low = 3", "(0, inf)"],
    ),
    (
        "cabin reversed",
        ("aircraft", "mass", "cabin_x_ft"),
        [27.0, 7.0],
        ["cabin_length", "aircraft.mass.cabin_x_ft = [27.0, 7.0]", "(0, inf)"],
    ),
    (
        "rudder limits reversed",
        ("aircraft", "jsbsim", "control_limits", "rudder_deg"),
        [25.0, -25.0],
        ["rudder_travel", "rudder_deg = [25.0, -25.0]", "(0, inf)"],
    ),
    (
        "relay settles after it ends",
        ("tuning", "relay", "bank", "settle_s"),
        40.0,
        ["relay_bank_window", "tuning.relay.bank.settle_s = 40.0", "(0, inf)"],
    ),
    (
        "aileron span reversed",
        ("aircraft", "wing", "aileron_span_fraction"),
        [0.97, 0.6],
        ["aileron_span", "[0.97, 0.6]", "(0, 1]"],
    ),
    (
        "5,000 KCAS",
        ("scenario", "airspeed_kcas"),
        5000.0,
        ["scenario_mach", "scenario.airspeed_kcas = 5000.0", "[0, 1)"],
    ),
    (
        "a turn the wing cannot lift",
        ("scenario", "airspeed_kcas"),
        30.0,
        ["turn_lift", "scenario.airspeed_kcas = 30.0", "(0, 1.25)"],
    ),
    (
        "zero span",
        ("design_variables", "wing_span", "low"),
        0.0,
        ["wing_span", "design_variables.wing_span.low = 0", "(0, inf)"],
    ),
    (
        "tiny span",
        ("design_variables", "wing_span", "low"),
        0.1,
        ["engine_on_wing", "design_variables.wing_span.low = 0.1"],
    ),
    (
        "89 degree sweep",
        ("design_variables", "wing_sweep", "high"),
        89.0,
        ["htail_arm", "design_variables.wing_sweep.high = 89", "(0, inf)"],
    ),
    (
        "negative fin height",
        ("design_variables", "vtail_height", "low"),
        -1.0,
        ["vtail_height", "design_variables.vtail_height.low = -1", "(0, inf)"],
    ),
    (
        "wing behind the tail",
        ("aircraft", "wing", "root_ref_x_ft"),
        200.0,
        ["htail_arm", "aircraft.wing.root_ref_x_ft = 200.0", "wing_on_fuselage", "[0.12, 0.62]"],
    ),
    (
        "nacelle shorter than its nose and tail",
        ("aircraft", "nacelles", "nose_length_ft"),
        20.0,
        ["nacelle_cylinder", "aircraft.nacelles.nose_length_ft = 20.0", "[0, inf)"],
    ),
    (
        "more fuel than the tanks hold",
        ("aircraft", "mass", "loading", "fuel_lb"),
        9000.0,
        ["fuel_load", "aircraft.mass.loading.fuel_lb = 9000.0", "[0, inf)"],
    ),
    (
        "zero-thickness section",
        ("aircraft", "horizontal_tail", "airfoil"),
        "0000",
        ["htail_thickness", "'0000'", "(0, 0.5)"],
    ),
    (
        "section maximum lift below the post-stall peak",
        ("aero", "section_clmax", "root"),
        0.3,
        ["stall_model", "aero.section_clmax"],
    ),
    (
        "a propeller too small for the power",
        ("aircraft", "engines", "propeller_diameter_in"),
        40.0,
        ["propeller_full_power", "C_P 14.9755", "propeller_diameter_in = 40.0"],
    ),
    (
        "more power than the propeller absorbs",
        ("aircraft", "engines", "power_shp"),
        5000.0,
        ["propeller_full_power", "C_P 0.9979", "power_shp = 5000.0"],
    ),
    (
        "governor above the propeller rpm",
        ("aircraft", "jsbsim", "propulsion", "governor_min_rpm"),
        2500.0,
        ["governor_range", "governor_min_rpm = 2500.0", "(0, inf)"],
    ),
]


@pytest.mark.parametrize("what, path, value, needles", IMPOSSIBLE, ids=[i[0] for i in IMPOSSIBLE])
def test_impossible_values_are_refused_naming_field_value_and_range(
    config, tmp_path, what, path, value, needles
):
    _set(config, path, value)
    with pytest.raises(ConfigError) as err:
        load(write_config(config, tmp_path))
    message = str(err.value)
    assert "refused before any job" in message
    for needle in needles:
        assert needle in message, f"{what}: {needle!r} not in {message!r}"


@pytest.mark.parametrize(
    "what, edit, needles",
    [
        (
            "a missing design variable",
            lambda c: c["design_variables"].pop("wing_sweep"),
            ["design_variables: wing_sweep missing"],
        ),
        (
            "a surface in no lattice component",
            lambda c: c["lattice"].update(components=[["wing"], ["htail"]]),
            ["lattice.components: vtail"],
        ),
        (
            "a flight step that does not divide the record interval",
            lambda c: c["flight"].update(dt_s=0.03),
            ["flight.dt_s", "0.03"],
        ),
        (
            "an unknown acknowledgement",
            lambda c: c.update(acknowledged_unusual=["wing_swep"]),
            ["acknowledged_unusual", "wing_swep"],
        ),
    ],
)
def test_structural_mistakes_are_refused(config, tmp_path, what, edit, needles):
    edit(config)
    with pytest.raises(ConfigError) as err:
        load(write_config(config, tmp_path))
    assert all(n in str(err.value) for n in needles), err.value


def test_every_design_variable_has_its_rule():
    from msda.config import DESIGN_VARIABLES

    assert {r.id for r in RULES if r.stage == 1} == set(DESIGN_VARIABLES)


def test_the_study_config_is_usual_everywhere():
    _, study = load(CONFIG_DIR / "config.yaml")
    assert study.warnings == ()


def test_an_unusual_value_warns_and_can_be_acknowledged(config, tmp_path):
    """A jet-like sweep at the high level: legal, warned about, silenced by acknowledging."""
    config["design_variables"]["wing_sweep"]["high"] = 40.0
    _, study = load(write_config(config, tmp_path / "a"))
    (warning,) = study.warnings
    for needle in (
        "wing_sweep",
        "design_variables.wing_sweep.high = 40",
        "[-15, 35]",
        "acknowledged_unusual: [wing_sweep]",
    ):
        assert needle in warning, warning
    config["acknowledged_unusual"] = ["wing_sweep"]
    assert load(write_config(config, tmp_path / "b"))[1].warnings == ()


def test_an_impossible_value_cannot_be_acknowledged(config, tmp_path):
    config["design_variables"]["engine_y"]["high"] = 40.0
    config["acknowledged_unusual"] = ["engine_on_wing"]
    with pytest.raises(ConfigError, match="engine_on_wing"):
        load(write_config(config, tmp_path))


def test_one_cause_is_reported_once(config, tmp_path):
    """A reversed interval stops the later stages: no cascade of findings built on it."""
    config["aircraft"]["fuselage"]["nose_length_ft"] = 30.0
    with pytest.raises(ConfigError) as err:
        load(write_config(config, tmp_path))
    (finding,) = str(err.value).splitlines()[1:]
    assert finding.strip().startswith("fuselage_cylinder:")


def test_the_readme_lists_every_rule_with_its_ranges():
    """config/README.md#plausibility is the documented claim: one row per rule, its ranges
    as the code has them."""
    text = (CONFIG_DIR / "README.md").read_text()
    for rule in RULES:
        row = next(
            (line for line in text.splitlines() if line.startswith(f"| `{rule.id}` |")), None
        )
        assert row is not None, f"{rule.id} has no row in config/README.md"
        cells = [c.strip() for c in row.strip("|").split("|")]
        assert cells[3] == (rule.possible or "any") and cells[4] == (rule.usual or "any"), row


def test_a_rule_judges_the_value_at_each_level(config):
    """The tail volume coefficient, checked by hand at the htail_area levels: S_h l_h/(S c)
    with the arm between the MAC quarter chords (Raymer, Aircraft Design, eq. 6.28)."""
    from msda.aircraft.geometry import build
    from msda.config import check
    from msda.plausibility import Point

    rule = next(r for r in RULES if r.id == "htail_volume")
    study = check(config)
    for geometry_id in ("baseline", "htail_area_low", "htail_area_high"):
        design = study.design_point(geometry_id)
        g = build(config["aircraft"], design)
        arm = g.htail.mac_quarter_chord_ft[0] - g.wing.mac_quarter_chord_ft[0]
        by_hand = design["htail_area"] * arm / (g.wing.area_ft2 * g.wing.mac_ft)
        assert rule.value(Point(geometry_id, design, config)) == pytest.approx(by_hand)
    assert 0.8 < by_hand < 1.2  # Raymer's Table 6.4: 0.80 (twin piston), 0.90 (twin turboprop)


def test_the_json_written_by_snakemake_loads_too(tmp_path, config):
    path = tmp_path / "config.json"
    path.write_text(json.dumps(config))
    assert read_config_file(path) == yaml.safe_load(yaml.safe_dump(config))
