"""The Snakemake frame: the DAG builds, lint is clean, bad configs stop before any job and
delete nothing, and the Markov rule writes the table the Python API computes."""

import json
import os
import re
import shutil
import subprocess
import sys

import pandas as pd
import pytest
import rule_stages as stages
import yaml
from conftest import ROOT, small_config
from slurm_check import job_counts
from workflow_copy import copy_workflow, snakemake

from msda.config import load
from msda.reliability.markov import probability_table

MARKOV_TABLE = "results/markov/state_probabilities.parquet"


def jobs_by_folder(dry_run: str) -> dict[str, dict[str, int]]:
    """Jobs per rule per model folder from a dry run's job list: a job's folder is its
    ``root`` wildcard (every model rule has one), else its first output's folder (the
    comparison's fan-in); ``all`` has neither. Every output of a job with a root lies in it."""
    folders: dict[str, dict[str, int]] = {}
    for block in re.split(r"^(?=(?:local)?rule \w+:$)", dry_run, flags=re.MULTILINE)[1:]:
        rule = re.match(r"(?:local)?rule (\w+):", block)[1]
        root = re.search(r"^\s+wildcards: (?:.*, )?root=([^,\n]+)", block, re.MULTILINE)
        output = re.search(r"^\s+output: (.+)$", block, re.MULTILINE)
        outputs = output[1].split(", ") if output else []
        if root:
            folder = root[1]
            assert all(o.startswith(folder + "/") for o in outputs), (rule, folder, outputs)
        else:
            folder = os.path.dirname(outputs[0]) if outputs else ""
        counts = folders.setdefault(folder, {})
        counts[rule] = counts.get(rule, 0) + 1
    return folders


def model_jobs(geometries: int, cases: int, rules) -> dict[str, int]:
    """The jobs of ``rules``, written out from workflow/rules/*.smk (not from msda.variants):
    per geometry the lattice, the aircraft and its linear-model and flying-qualities jobs; per
    case tuning and flight; one of every fan-in."""
    per = {"aero": geometries, "flight_model": geometries, "linear_error": geometries}
    per |= {"flying_qualities": geometries, "tune": cases, "fly": cases}
    return {rule: per.get(rule, 1) for rule in rules}


#: The rules of one model by stage (workflow/rules/*.smk), each with the folder's manifest.
AERO_STAGE = stages.AERO_STAGE
MARKOV_AND_DOWNSTREAM = (*stages.MARKOV_AND_DOWNSTREAM, "manifest")
FLIGHT_AND_DOWNSTREAM = (*stages.FLIGHT_AND_DOWNSTREAM, "manifest")
MAIN_MODEL = (
    *AERO_STAGE,
    *FLIGHT_AND_DOWNSTREAM,
    "markov",
    "state_probability_figure",
    "geometry_figure",
)
COMPARISON_FAN_IN = (
    "comparison",
    "attribution",
    "comparison_figure",
    "comparison_summary",
    "variants_manifest",
)


def test_dry_run_lists_the_jobs(tmp_path):
    """The study's config: the main model's jobs into results/ (as before the variants, and
    the table of the derivatives its aircraft are built from), the default variant
    paper_table2's into results/variants/paper_table2/: the aircraft and what reads it,
    never the lattice or the Markov model, which it reads from results/."""
    run = snakemake(copy_workflow(tmp_path), "-n")
    assert run.returncode == 0, run.stderr
    folders = jobs_by_folder(run.stdout)
    assert folders["results"] == model_jobs(23, 184, MAIN_MODEL)
    assert sum(folders["results"].values()) == 481  # 480 and `all` before; + derivatives
    assert folders["results/variants/paper_table2"] == model_jobs(23, 184, FLIGHT_AND_DOWNSTREAM)
    assert folders["results/variants"] == dict.fromkeys(COMPARISON_FAN_IN, 1)
    assert folders[""] == {"all": 1} and len(folders) == 4
    # `make test-slurm` reads the same table to count the jobs each rule ran under SLURM
    counts = job_counts(run.stdout)
    assert counts["tune"] == 2 * 184 and counts["manifest"] == 2 and sum(counts.values()) == 939


def test_a_variant_reruns_only_what_its_overlay_changes(tmp_path):
    """On the CI config (3 geometries, 24 cases) beside paper_table2: a failure-rate overlay
    reruns the Markov model and what reads it, an aero overlay the lattice and everything
    after it; each into its own folder, the rest read from results/; the main model's jobs
    are those it runs alone (``results/manifest.json`` its last)."""
    work = copy_workflow(tmp_path)
    config = small_config(work)
    alone = snakemake(work, "-n", "results/manifest.json")
    assert alone.returncode == 0, alone.stderr
    main = model_jobs(3, 24, MAIN_MODEL)
    assert jobs_by_folder(alone.stdout) == {"results": main}
    config["variants"] |= {
        "rates": {"components": {"engine": {"failure_rate_per_h": 3.2e-5}}},
        "crossflow": {"aero": {"crossflow_drag_coefficient": 0.5}},
    }
    (work / "config" / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    run = snakemake(work, "-n")
    assert run.returncode == 0, run.stderr
    folders = jobs_by_folder(run.stdout)
    assert folders.pop("results") == main
    assert folders.pop("results/variants/paper_table2") == model_jobs(3, 24, FLIGHT_AND_DOWNSTREAM)
    assert folders.pop("results/variants/rates") == model_jobs(3, 24, MARKOV_AND_DOWNSTREAM)
    assert folders.pop("results/variants/crossflow") == model_jobs(
        3, 24, (*AERO_STAGE, *FLIGHT_AND_DOWNSTREAM)
    )
    assert folders == {"results/variants": dict.fromkeys(COMPARISON_FAN_IN, 1), "": {"all": 1}}


def test_slurm_check_counts_the_plugins_job_logs_by_rule(tmp_path):
    """The SLURM plugin keeps `rule_<name>/<wildcards joined by _>/<SLURM job id>.log`
    (snakemake-executor-plugin-slurm, run_job)."""
    from slurm_check import slurm_job_logs

    for path in (
        "rule_tune/baseline_N/101.log",
        "rule_tune/baseline_S1/102.log",
        "rule_markov/103.log",
        "rule_markov/notes.log",
    ):
        (tmp_path / path).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / path).write_text("")
    logs = slurm_job_logs(tmp_path)
    assert {rule: len(found) for rule, found in logs.items()} == {"tune": 2, "markov": 1}


def test_the_ci_config_runs_from_dot_test(tmp_path):
    """`snakemake --directory .test` lays .test/config/config.yaml over the study's config:
    one design variable, 3 geometries, 24 cases, results under .test/."""
    work = copy_workflow(tmp_path)
    run = snakemake(work, "--directory", ".test", "-n", "--quiet", "rules")
    assert run.returncode == 0, run.stderr
    counts = job_counts(run.stdout + run.stderr)
    # the main model's and the paper_table2 variant's: the lattice is the main model's alone
    assert (counts["aero"], counts["flight_model"], counts["tune"], counts["fly"]) == (3, 6, 48, 48)


def test_lint_asks_only_for_conda_or_container():
    run = snakemake(ROOT, "--lint")
    advice = [
        line.strip()
        for line in (run.stdout + run.stderr).splitlines()
        if line.strip().startswith("* ")
    ]
    assert advice, "lint printed no advice at all; has its output format changed?"
    assert all("conda environment or container" in a for a in advice), advice


@pytest.mark.parametrize(
    "edit, needles",
    [
        (lambda c: c["scenario"].update(altitude_ft="high"), ["altitude_ft", "'high'"]),
        (
            lambda c: c["design_variables"]["htail_area"].update(low=90.0),
            ["design_variables.htail_area", "low=90.0"],
        ),
        (
            lambda c: c["states"]["S6"].update(bank_effector="canard"),
            ["states.S6.bank_effector", "'canard'"],
        ),
        (
            lambda c: c["flight"].update(dt_s=float("nan")),
            ["flight.dt_s: nan is not a finite number"],
        ),
        (
            lambda c: c["design_variables"]["wing_span"].update(low=0.1),
            ["engine_on_wing", "design_variables.wing_span.low = 0.1", "possible range (0, 1)"],
        ),
    ],
    ids=["schema", "level order", "unknown effector", "not finite", "impossible"],
)
def test_bad_config_stops_before_any_job_and_keeps_results(tmp_path, edit, needles):
    """NaN and the impossible span used to run jobs, which deleted the outputs they were to
    replace (a baseline aircraft folder, five aero files) before failing."""
    work = copy_workflow(tmp_path)
    config_path = work / "config" / "config.yaml"
    config = yaml.safe_load(config_path.read_text())
    edit(config)
    config_path.write_text(yaml.safe_dump(config, sort_keys=False))
    _refused_before_any_job(work, needles)


def _refused_before_any_job(work, needles, *args):
    kept = work / MARKOV_TABLE
    kept.parent.mkdir(parents=True)
    kept.write_bytes(b"computed earlier")
    run = snakemake(work, "-c1", *args)
    assert run.returncode != 0
    for needle in needles:
        assert needle in run.stderr, run.stderr
    assert "rule markov" not in run.stdout + run.stderr
    assert kept.read_bytes() == b"computed earlier"


def test_a_key_written_twice_in_a_configfile_overlay_stops_before_any_job(tmp_path):
    """Snakemake merges a --configfile into the config and keeps the last of two equal keys;
    the workflow reads every file Snakemake loaded first."""
    work = copy_workflow(tmp_path)
    (work / "over.yaml").write_text("safety:\n  min_ps_fpm: 200.0\n  min_ps_fpm: -5000.0\n")
    needles = ["over.yaml, line 3: key safety.min_ps_fpm written twice (first on line 2)"]
    _refused_before_any_job(work, needles, "--configfile", "over.yaml")


def test_an_unusual_value_is_warned_about_at_start(tmp_path):
    work = copy_workflow(tmp_path)
    config_path = work / "config" / "config.yaml"
    config = yaml.safe_load(config_path.read_text())
    config["design_variables"]["wing_sweep"]["high"] = 40.0
    config_path.write_text(yaml.safe_dump(config, sort_keys=False))
    run = snakemake(work, "-n", "--quiet", "rules")
    assert run.returncode == 0, run.stderr
    assert "msda: unusual config value: wing_sweep: wing sweep, deg = 40" in run.stderr


def test_markov_rule_writes_the_table(tmp_path):
    work = copy_workflow(tmp_path)
    run = snakemake(work, "-c2", MARKOV_TABLE)
    assert run.returncode == 0, run.stderr
    written = pd.read_parquet(work / MARKOV_TABLE)
    config, study = load(work / "config" / "config.yaml")
    expected = probability_table(
        config["components"],
        study.state_failure_sets,
        config["mission_durations_h"],
        config["rate_perturbation_factors"],
    )
    pd.testing.assert_frame_equal(written, expected)
    assert (work / "results/logs/markov.log").exists()
    # nothing left half-written beside the table
    assert [p.name for p in (work / "results/markov").iterdir()] == ["state_probabilities.parquet"]


def test_aero_stage_writes_every_geometry(tmp_path):
    """The 23 aero jobs, the fan-in table and the polar figure, end to end."""
    work = copy_workflow(tmp_path)
    run = snakemake(
        work, "-c2", "results/aero/derivatives.parquet", "results/figures/drag_polar.png"
    )
    assert run.returncode == 0, run.stderr
    table = pd.read_parquet(work / "results/aero/derivatives.parquet")
    _, study = load(work / "config" / "config.yaml")
    assert list(table["geometry"]) == list(study.geometry_ids)
    required = [
        "geometry",
        "mass_lb",
        "cg_x_ft",
        "ixx_slugft2",
        "iyy_slugft2",
        "izz_slugft2",
        "ixz_slugft2",
        "CLa",
        "CL0",
        "Cma",
        "Cm0",
        "Cmq",
        "Cmde",
        "Cnb",
        "Clb",
        "Clp",
        "Clda",
        "Cnr",
        "Cndr",
        "cnb_over_clb",
    ]
    assert set(required) <= set(table.columns)
    assert table[required[1:]].notna().all().all()
    for gid in study.geometry_ids:
        for name in ("derivatives", "alpha_sweep", "polar", "mass"):
            assert (work / f"results/aero/{gid}/{name}.parquet").stat().st_size > 0
        avl = (work / f"results/aero/{gid}.avl").read_text().splitlines()
        assert avl[1] == "KingAir200" and avl[-1] == "# end of file"  # title after the header
    assert (work / "results/figures/drag_polar.png").stat().st_size > 10_000


def test_one_case_flies_through_the_workflow(tmp_path):
    """aero -> flight_model -> tune -> fly for one (geometry, state), and the README's rerun
    command re-flies exactly that case."""
    work = copy_workflow(tmp_path)
    target = "results/flights/baseline/S1.parquet"
    run = snakemake(work, "-c2", target)
    assert run.returncode == 0, run.stderr
    summary = pd.read_parquet(work / "results/flights/baseline/S1.summary.parquet")
    assert list(summary["state"]) == ["S1"] and not summary["departed"].item()
    gains = pd.read_parquet(work / "results/gains/baseline/S1.parquet")
    assert list(gains["loop"]) == ["airspeed", "bank", "yaw"]
    assert (gains["j_opt"] == gains["j_zn"]).all()
    assert (work / "results/aircraft/baseline/baseline.xml").exists()
    written = {p: (work / p).read_bytes() for p in (target, target.replace(".par", ".summary.par"))}
    again = snakemake(work, "-c2", "-f", target)
    assert again.returncode == 0, again.stderr
    assert (
        "rule fly" in again.stdout + again.stderr and "rule tune" not in again.stdout + again.stderr
    )
    # re-flown from the same inputs: the same bytes (timings live in the job's timing record)
    assert {p: (work / p).read_bytes() for p in written} == written
    timing = json.loads((work / "results/logs/fly/baseline/S1.timing.json").read_text())
    assert timing["jsbsim_s"] > 0.0
    # the tune job's record splits its time: JSBSim's stepping, the surrogate, the script
    tune = json.loads((work / "results/logs/tune/baseline/S1.timing.json").read_text())
    assert tune["flights"] > 0 and 0.0 < tune["jsbsim_s"] < tune["script_s"]
    assert 0.0 <= tune["surrogate_s"] < tune["script_s"]


@pytest.mark.slow
def test_the_whole_study_on_a_small_config_and_its_report(small_study, tmp_path):
    """Every rule from an empty results/ to the manifest, then the HTML report, on the CI
    config; the copied folder verifies against its manifest."""
    import time

    work = small_study
    results = work / "results"
    performance = pd.read_parquet(results / "performance.parquet")
    assert len(performance) == 24 and performance[["ps_fpm", "phi_dev_deg"]].notna().all().all()
    # every unsafe case says why; every case says whether it stayed inside the model's ranges
    assert (performance["safe"] == (performance["reason"] == "")).all()
    assert performance["valid"].dtype == bool
    flew = ~performance["departed"]
    assert (performance.loc[flew, "samples"] == 601).all()  # 60 s at 10 Hz, both ends
    assert (performance["samples_inside"] <= performance["samples"]).all()
    expected = pd.read_parquet(results / "expected.parquet")
    assert set(expected["geometry"]) == {"baseline", "wing_span_low", "wing_span_high"}
    sensitivities = pd.read_parquet(results / "sensitivities.parquet")
    assert set(sensitivities["variable"]) == {
        "wing_span",
        "rudder_rate",
        "aileron_rate",
        "engine_rate",
    }
    reach = pd.read_parquet(results / "reachability.parquet")
    assert len(reach) == 24 and (reach["n"] == 12).all()
    assert (reach["reachable"] == (reach["distance"] > reach["numerical_error"])).all()
    assert (reach["numerical_error"] < reach["linearization_error"]).all()
    fq = pd.read_parquet(results / "flying_qualities.parquet")
    assert list(fq["geometry"]) == ["baseline", "wing_span_low", "wing_span_high"]
    assert fq[["dr_zeta", "dr_wn_rad_s", "vs_kcas", "vmca_kcas"]].notna().all().all()
    checks = pd.read_parquet(results / "checks.parquet")
    assert len(checks) == 4 and set(checks["unit"]) == {"KCAS", "ft/min"}
    changes = pd.read_parquet(results / "aero/derivative_changes.parquet")
    assert set(changes["geometry"]) == {"wing_span_low", "wing_span_high"}
    for name in (
        "dutch_roll",
        "bank_vs_ps",
        "bank_vs_ps_by_state",
        "sensitivity_eg_ps",
        "sensitivity_eg_phi_dev",
        "sensitivity_ea",
        "worst_cases",
        "case_history",
        "state_probabilities",
        "geometries",
    ):
        for suffix in (".png", ".pdf"):
            assert (results / "figures" / f"{name}{suffix}").stat().st_size > 5_000, name
    for page in (results / "tables").iterdir():
        assert page.read_text().count("<table") >= 1, page.name
    assert len(list((results / "tables").iterdir())) == 10
    summary = (results / "summary.md").read_text()
    assert "## Safe cases per state" in summary and "Table 5" in summary
    assert "## Checks against public King Air 200 figures" in summary
    assert "## Flying qualities at wings-level trim" in summary and "robust verdicts" in summary
    assert "## Inside the model's ranges of validity" in summary
    assert "<h2>Safe cases per state</h2>" in (results / "summary.html").read_text()
    # every gains row says whether and when each flight departed; every searched loop, how
    # its search ended (on the CI config's budget of 20 flights most stop unconverged)
    gains = pd.concat([pd.read_parquet(p) for p in (results / "gains").glob("*/*.parquet")])
    for suffix in ("_zn", ""):
        departed = gains[f"departed{suffix}"]
        assert departed.dtype == bool
        assert gains.loc[departed, f"departure_time{suffix}_s"].gt(0).all()
        assert gains.loc[~departed, f"departure_time{suffix}_s"].isna().all()
        assert (gains.loc[departed, f"departure_reason{suffix}"] != "").all()
    searched = gains[gains["starts"] > 0]
    assert len(searched) and searched["converged"].dtype == bool
    assert searched["stop_reason"].str.match("converged|flight budget").all()
    assert (searched.loc[searched["converged"], "poll_step"] > 0).all()
    # a converged result stopped on its own test; starts left unfinished are counted
    converged = searched[searched["converged"]]
    assert converged["stop_reason"].str.startswith("converged").all()
    config, _ = load(results.parent / "config" / "config.yaml")
    polish_starts = config["tuning"]["refine"]["polish"]["starts"]
    assert searched["unfinished_starts"].between(0, polish_starts).all()
    assert (gains.loc[gains["starts"] == 0, "unfinished_starts"] == 0).all()
    # where the flights went: candidates, the first start, the later ones; the result is
    # the first start's optimum or one lower
    polished = searched["candidate_flights"] + searched["first_start_flights"]
    assert (polished <= searched["evaluations"]).all()
    assert searched["result_start"].between(1, polish_starts).all()
    assert (searched["first_start_j"] >= searched["loop_j_after"]).all()
    refined = searched[searched["refined"]]  # their J is the search's result
    first = refined["result_start"] == 1
    assert (first == (refined["first_start_j"] == refined["loop_j_after"])).all()
    assert (gains.loc[gains["starts"] == 0, "result_start"] == 0).all()
    # a refined loop whose final flight holds has its gain margin, within the limit
    margined = gains["refined"] & ~gains["departed"]
    for column in ("gain_margin_up_db", "gain_margin_down_db"):
        assert gains.loc[margined, column].between(0.0, 6.0).all()
        assert gains.loc[~gains["refined"], column].isna().all()
    assert (gains.loc[margined, "margin_flights"] >= 2).all()
    copy = tmp_path / "colleague" / "results"
    shutil.copytree(results, copy)
    verified = subprocess.run(
        [sys.executable, "-m", "msda.cli", "verify", str(copy)], capture_output=True, text=True
    )
    assert verified.returncode == 0 and "matches its manifest" in verified.stdout, verified.stdout
    started = time.perf_counter()
    report = snakemake(work, "--report", "results/report.html", timeout=600)
    assert report.returncode == 0, report.stderr[-3000:]
    print(f"report built in {time.perf_counter() - started:.1f} s")
    html = (results / "report.html").read_text()
    # every item a browser shows: figures as PNG, tables and the summary as HTML pages (no
    # Parquet or Markdown offered as text/plain downloads)
    assert set(re.findall(r'"mime_type":\s*"([^"]+)"', html)) == {"image/png", "text/html"}
    for name in ("performance", "derivatives", "probabilities", "gains"):
        assert f"results/tables/{name}.html" in html, name
    # and the comparison of the models
    assert "results/variants/comparison.png" in html and "results/variants/summary.html" in html


def _dimensional(row, key: str, kind: str) -> float:
    """A derivative times q S and the lengths of its kind (msda.aircraft.anchoring.REFERENCE),
    q left out: the scenario's for every geometry."""
    s, c, b = row["sref_ft2"], row["cref_ft"], row["bref_ft"]
    return row[key] * s * {"S": 1.0, "Sc": c, "Sb": b, "Scc": c * c, "Sbb": b * b}[kind]


@pytest.mark.slow
def test_the_variant_and_the_comparison_on_a_small_config(small_study, tmp_path):
    """The CI config's paper_table2 variant: its folder holds what it reran, not the lattice
    or the Markov model it read from results/ (nothing copied or linked), with the
    derivatives its aircraft are built from (the baseline's Table 2 exactly); the comparison
    table, figure, summary and attribution in results/variants/; `msda verify` names a file
    of results/ a variant read that changed."""
    from test_anchoring import PRINTED

    from msda.aircraft.anchoring import REFERENCE
    from msda.report.variant_comparison import magnitude_ranks

    results = small_study / "results"
    variant = results / "variants" / "paper_table2"
    held = {p.name for p in variant.iterdir()}
    assert {"aircraft", "gains", "flights", "model_derivatives.parquet", "manifest.json"} <= held
    assert not held & {"aero", "markov", "figures/geometries.png"}
    assert not any(p.is_symlink() for p in variant.rglob("*"))
    built = pd.read_parquet(variant / "model_derivatives.parquet").set_index("geometry")
    assert list(built.index) == ["baseline", "wing_span_low", "wing_span_high"]
    assert (built["anchoring"] == "table2").all()
    for key, printed in PRINTED.items():
        assert built.loc["baseline", key] == pytest.approx(printed, rel=1e-12), key
    # the main model's aircraft are built from msda's own derivatives, the lattice's
    own = pd.read_parquet(results / "model_derivatives.parquet").set_index("geometry")
    lattice = pd.read_parquet(results / "aero/derivatives.parquet").set_index("geometry")
    assert (own["anchoring"] == "none").all()
    assert own.loc["baseline", "Cma"] == lattice.loc["baseline", "Cma"] != PRINTED["Cma"]
    # each perturbed geometry's dimensional increment from the baseline is msda's own
    for geometry in ("wing_span_low", "wing_span_high"):
        for key, kind in REFERENCE.items():
            increment = [_dimensional(t.loc[geometry], key, kind) for t in (built, own)]
            increment = [i - _dimensional(t.loc["baseline"], key, kind) for i, t in
                         zip(increment, (built, own), strict=True)]  # fmt: skip
            assert increment[0] == pytest.approx(increment[1], rel=1e-12), (geometry, key)
    comparison = pd.read_parquet(results / "variants/comparison.parquet")
    cases = comparison[comparison["table"] == "case"]
    assert cases.groupby("model").size().to_dict() == {"main": 24, "paper_table2": 24}
    assert cases[["ps_fpm", "phi_dev_deg"]].notna().all().all()
    ranked = comparison[comparison["table"] == "sensitivity"]
    for _, group in ranked.groupby(["model", "metric", "duration_h"]):
        values = group["sensitivity_normalized"].to_numpy(float)
        assert list(group["rank"]) == pytest.approx(magnitude_ranks(values), nan_ok=True)
        zeros = group.loc[values == 0.0, "rank"]
        assert zeros.nunique() <= 1 and (zeros >= group["rank"].max()).all()
    attribution = pd.read_parquet(results / "variants/attribution.parquet")
    assert sorted(attribution["disagreement"].unique()) == [1, 2, 3]
    measured = attribution[attribution["measured"]]
    assert len(measured) == 6 and measured["fraction"].notna().all()
    assert (attribution.loc[~attribution["measured"], "note"].str.contains("budget")).all()
    assert (results / "variants/comparison.png").stat().st_size > 5_000
    summary = (results / "variants/summary.md").read_text()
    assert "### The largest disagreements and their cause" in summary
    reads = json.loads((variant / "manifest.json").read_text())["reads"]
    assert "aero/baseline/polar.parquet" in reads
    copy = tmp_path / "colleague" / "results"
    shutil.copytree(results, copy)
    (copy / "aero/baseline/polar.parquet").write_bytes(b"changed")
    verified = subprocess.run(
        [sys.executable, "-m", "msda.cli", "verify", str(copy)], capture_output=True, text=True
    )
    assert verified.returncode == 1, verified.stdout
    assert "aero/baseline/polar.parquet (read by variants/paper_table2/)" in verified.stdout


@pytest.mark.slow
def test_rerunning_one_case_in_a_fresh_clone_and_bringing_the_fan_in_up_to_date(
    small_study, tmp_path
):
    """The README's recipe on a clone that has the results but none of Snakemake's records
    (a fresh clone, the folder copied in with its times): one case re-flown is one job, and
    the fan-in brought up to date is the fan-in, nothing upstream."""
    work = copy_workflow(tmp_path)
    small_config(work)
    shutil.copytree(small_study / "results", work / "results")  # copy2: times kept
    for path in [
        work / "Snakefile",
        *(work / "workflow").rglob("*"),
        *(work / "config").rglob("*"),
    ]:
        os.utime(path)  # the clone's files are newer than the copied results, as after git clone
    target = "results/flights/wing_span_low/S4.parquet"
    # without the flag, the missing records make Snakemake redo the case's whole chain
    plain = snakemake(work, "-n", "-f", target)
    assert job_counts(plain.stdout) == {"aero": 2, "flight_model": 2, "tune": 2, "fly": 1}
    recipe = ("-f", target, "--rerun-triggers", "mtime")
    assert job_counts(snakemake(work, "-n", *recipe).stdout) == {"fly": 1}
    run = snakemake(work, "-c2", *recipe)
    assert run.returncode == 0, run.stderr[-3000:]
    fan_in = snakemake(work, "-n", "--rerun-triggers", "mtime")
    assert job_counts(fan_in.stdout) == {rule: 1 for rule in FAN_IN_OF_ONE_FLIGHT}
    assert snakemake(work, "-c2", "--rerun-triggers", "mtime").returncode == 0
    assert "Nothing to be done" in snakemake(work, "-n", "--rerun-triggers", "mtime").stdout
    verified = subprocess.run(
        [sys.executable, "-m", "msda.cli", "verify", str(work / "results")],
        capture_output=True,
        text=True,
    )
    assert verified.returncode == 0, verified.stdout


#: What one re-flown case of the main model (not the one drawn in full) makes out of date:
#: its fan-in, and the comparison with the model variants, which reads the main performance.
FAN_IN_OF_ONE_FLIGHT = (
    "performance",
    "expected",
    "sensitivities",
    "bank_ps_figure",
    "sensitivity_figures",
    "worst_cases_figure",
    "table_pages",
    "summary",
    "manifest",
    "comparison",
    "comparison_figure",
    "comparison_summary",
    "attribution",
    "variants_manifest",
    "all",
)
