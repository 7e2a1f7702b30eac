"""A pipeline that holds up. Fast: an upstream file that is missing, garbage or not the file
expected stops its reader with a message naming the file and the fault. On the CI config
(slow): two runs from an empty results/ give the same bytes in every file, the second one
killed -9 at random moments and finished by the documented recovery (`msda recover`, then a
rerun), which ends the dead run's jobs and leaves nothing half-written; a corrupt or foreign
upstream file ends only its own job, naming the file; a folder with intermediates missing is
reported incomplete and rebuilt."""

import json
import random
import shutil
import signal
import subprocess
import sys
import time

import pandas as pd
import pytest
from conftest import small_config
from slurm_check import job_counts
from workflow_copy import (
    SNAKEMAKE,
    assert_same_files,
    copy_workflow,
    result_files,
    snakemake,
)

from msda.flight.gains import read_gains
from msda.flight.trim_result import read_trim
from msda.tables import TableError, read_metadata, read_table, write_table

# ------------------------------------------------------------------ readers (fast)


@pytest.mark.parametrize(
    "text, needle",
    [
        ("garbage \x00 not json", "not a trim file (JSONDecodeError"),
        ("", "not a trim file (JSONDecodeError"),
        ("[1, 2, 3]", "not a trim written by msda"),
        ('{"alpha_deg": 4.5}', "not a trim written by msda (KeyError: 'condition')"),
    ],
    ids=["garbage", "empty", "a list", "fields missing"],
)
def test_a_bad_trim_file_is_named_with_what_is_wrong(tmp_path, text, needle):
    path = tmp_path / "results" / "trim" / "wing_span_high.json"
    path.parent.mkdir(parents=True)
    path.write_text(text)
    with pytest.raises(TableError) as err:
        read_trim(path)
    message = str(err.value)
    assert message.startswith(str(path)) and needle in message, message
    assert "delete it and rerun snakemake" in message


def test_a_trim_with_a_value_that_is_not_finite_is_refused(baseline, tmp_path):
    _, trim_path, _ = baseline
    trim = json.loads(trim_path.read_text())
    trim["alpha_deg"] = float("nan")
    trim["throttle"][1] = float("inf")
    path = tmp_path / "baseline.json"
    path.write_text(json.dumps(trim))
    with pytest.raises(TableError, match=r"baseline.json: alpha_deg, throttle\[1\] not finite"):
        read_trim(path)
    assert read_trim(trim_path).alpha_deg == pytest.approx(
        json.loads(trim_path.read_text())["alpha_deg"]
    )


def test_a_vanished_file_is_called_missing_not_corrupt(tmp_path):
    path = tmp_path / "results" / "gains" / "baseline" / "N.parquet"
    for read in (read_table, read_gains, read_metadata, read_trim):
        with pytest.raises(TableError, match=r"N.parquet: missing: .* deleted since"):
            read(path)


def test_a_parquet_table_with_the_wrong_columns_as_a_gains_file(tmp_path):
    """A valid Parquet file that is not a gains table (it used to give KeyError: 'effector')."""
    path = tmp_path / "S1.parquet"
    write_table(pd.DataFrame({"t_s": [0.0, 0.1], "phi_deg": [30.0, 30.1]}), path)
    with pytest.raises(TableError) as err:
        read_gains(path)
    message = str(err.value)
    assert message.startswith(f"{path}: not the table expected here: column(s) loop, effector")
    assert "(it has t_s, phi_deg)" in message


def test_a_gains_table_with_a_gain_that_is_not_finite(tmp_path):
    row = {
        "loop": "bank",
        "effector": "aileron",
        "kp": 1.0,
        "ki": float("nan"),
        "kd": 0.0,
        "c1": 0.0,
        "c2": 0.0,
        "c3": 0.0,
        "c4": 0.0,
    }
    path = tmp_path / "N.parquet"
    write_table(pd.DataFrame([row]), path)
    with pytest.raises(TableError, match=r"N.parquet: column ki holds values that are not"):
        read_gains(path)
    write_table(pd.DataFrame([{**row, "ki": 0.1, "loop": "pitch"}]), path)
    with pytest.raises(TableError, match=r"N.parquet: loop\(s\) pitch are not msda's loops"):
        read_gains(path)
    write_table(pd.DataFrame([{**row, "ki": 0.1}]), path)
    assert read_gains(path)["bank"].ki == 0.1


def test_a_truncated_table_is_called_corrupt(tmp_path):
    path = tmp_path / "t.parquet"
    write_table(pd.DataFrame({"a": [1.0, 2.0]}), path, {"geometry": "baseline"})
    assert read_metadata(path) == {"geometry": "baseline"}
    path.write_bytes(path.read_bytes()[:40])
    for read in (read_table, read_metadata):
        with pytest.raises(TableError, match=r"t.parquet: cannot read this table"):
            read(path)


# ------------------------------------------------------------------ the workflow (slow)


def _kill_snakemake_at(work, seconds: float) -> str | None:
    """Start ``snakemake -c2``, kill -9 the snakemake process alone after ``seconds``; the
    run id it recorded (None if it had not yet started its jobs)."""
    process = subprocess.Popen(
        [*SNAKEMAKE, "-c2"],
        cwd=work,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    time.sleep(seconds)
    process.send_signal(signal.SIGKILL)
    process.wait()
    record = work / "results" / "logs" / "run.json"
    return json.loads(record.read_text())["run_id"] if record.exists() else None


@pytest.mark.slow
def test_a_second_run_from_empty_killed_and_recovered_gives_identical_files(request, tmp_path):
    """Two runs from an empty results/ give the same bytes in every file: the small study,
    and a second run that kill -9 stops at three random moments, each followed by the
    documented recovery (`msda recover`, then a rerun), which ends the dead run's jobs and
    leaves nothing half-written. Every job of the second run runs again, in a process of its
    own, so a job whose output is not determined by its inputs shows here. The small study
    is asked for only to compare: this run goes on while it is computed."""
    from msda.run import processes_of

    work = copy_workflow(tmp_path)
    small_config(work)
    moments = random.Random(20121).sample(range(4, 40), 3)
    for seconds in sorted(moments):
        run_id = _kill_snakemake_at(work, seconds)
        # the recovery docs/operations.md documents: msda recover (ends the orphaned jobs by the
        # run id they carry, and unlocks), then run again
        recover = subprocess.run(
            [sys.executable, "-m", "msda.cli", "recover", str(work)], capture_output=True, text=True
        )
        assert recover.returncode == 0, recover.stderr
        if run_id is not None:
            assert processes_of(run_id) == []
    run = snakemake(work, "-c2", timeout=1200)
    assert run.returncode == 0, run.stderr[-3000:]
    leftovers = [p for p in (work / "results").rglob("*") if p.name.endswith(".tmp")]
    assert not leftovers, leftovers
    assert not (work / "results" / "logs" / "run.json").exists()
    small_study = request.getfixturevalue("small_study")
    assert_same_files(result_files(small_study), result_files(work))


@pytest.mark.slow
def test_a_corrupt_or_foreign_file_ends_only_its_job(small_study, tmp_path):
    work = copy_workflow(tmp_path)
    small_config(work)
    shutil.copytree(small_study / "results", work / "results")
    gains = work / "results/gains/baseline/N.parquet"
    gains.write_bytes(gains.read_bytes()[:200])  # truncated
    write_table(pd.DataFrame({"t_s": [0.0]}), work / "results/gains/baseline/S2.parquet")
    (work / "results/trim/wing_span_high.json").write_text("garbage")
    (work / "results/aircraft/wing_span_low/wing_span_low.xml").unlink()
    targets = [
        "results/flights/baseline/N.parquet",
        "results/flights/baseline/S2.parquet",
        "results/flights/wing_span_high/S1.parquet",
        "results/flights/wing_span_low/S1.parquet",
        "results/flights/baseline/S1.parquet",
    ]
    run = snakemake(work, "-c2", "--forcerun", "fly", "--", *targets, timeout=900)
    assert run.returncode != 0
    err = run.stderr
    assert "results/gains/baseline/N.parquet: cannot read this table" in err
    assert "results/gains/baseline/S2.parquet: not the table expected here: column(s) loop" in err
    assert "results/trim/wing_span_high.json: not a trim file (JSONDecodeError" in err
    # the aircraft folder changed, so its tune job reruns first and stops there
    assert "wing_span_low.xml: the aircraft file is missing" in err
    # the healthy case still flew (keep-going, from the workflow profile)
    assert "Finished jobid" in err and (work / targets[-1]).exists()
    summary = pd.read_parquet(work / "results/flights/baseline/S1.summary.parquet")
    assert summary["state"].item() == "S1"


@pytest.mark.slow
def test_missing_intermediates_are_reported_and_rebuilt(small_study, tmp_path):
    """As after a keep-going run whose tune jobs failed, and a trim deleted: the folder is
    not certified, and the next run rebuilds what is missing (the manifest waits for every
    output of every rule), to the same bytes."""
    work = copy_workflow(tmp_path)
    small_config(work)
    shutil.copytree(small_study / "results", work / "results")
    (work / "results/trim/wing_span_high.json").unlink()
    gains = sorted((work / "results/gains/wing_span_high").glob("*.parquet"))
    for path in gains:
        path.unlink()
    verify = subprocess.run(
        [sys.executable, "-m", "msda.cli", "verify", str(work / "results")],
        capture_output=True,
        text=True,
    )
    assert verify.returncode == 1
    missing = {
        line.split(": ", 1)[1] for line in verify.stdout.splitlines() if line.startswith("missing")
    }
    assert missing == {
        "trim/wing_span_high.json",
        *(f"gains/wing_span_high/{p.name}" for p in gains),
    }
    # it used to say "Nothing to be done": Snakemake does not rebuild an intermediate whose
    # consumers are present; `rule all` asks for every output of every rule
    plan = snakemake(work, "-n", "--rerun-triggers", "mtime", "--quiet", "rules")
    assert plan.returncode == 0, plan.stderr
    counts = job_counts(plan.stdout + plan.stderr)
    assert (counts["flight_model"], counts["tune"], counts["manifest"]) == (1, len(gains), 1)
    run = snakemake(work, "-c2", "--rerun-triggers", "mtime", timeout=1200)
    assert run.returncode == 0, run.stderr[-3000:]
    assert_same_files(result_files(small_study), result_files(work))
