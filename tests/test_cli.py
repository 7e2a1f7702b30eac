"""The ``msda`` command line: ``markov`` prints the configured state-probability table and
refuses a bad config; ``vlm`` refuses files and arguments it cannot solve as meant, naming
the file; ``verify`` tells a faithful copy from a changed, incomplete or foreign folder and a
manifest that is not one, each with its exit status; ``recover`` ends the jobs a killed
snakemake left, by the run id they carry."""

import copy
import json
import os
import signal
import socket
import subprocess
import sys

import pytest
from conftest import CONFIG_DIR, ROOT, write_config


def _msda(*args):
    return subprocess.run(
        [sys.executable, "-m", "msda.cli", *args], capture_output=True, text=True, timeout=120
    )


def test_markov_prints_every_state_and_duration():
    run = _msda("markov", "--config", str(CONFIG_DIR / "config.yaml"))
    assert run.returncode == 0, run.stderr
    lines = run.stdout.splitlines()
    assert lines[0].split() == ["state", "failed", "8", "h", "20000", "h", "43800", "h"]
    rows = {line.split()[0]: line.split() for line in lines[1:9]}
    assert list(rows) == ["N", "S1", "S2", "S3", "S4", "S5", "S6", "S7"]
    assert rows["N"][2:] == ["99.98%", "67.03%", "41.64%"]
    assert rows["S7"][1] == "aileron+engine+rudder"


def test_markov_reports_a_bad_config(base_config, tmp_path):
    base_config = {**base_config, "mission_durations_h": [-8.0]}
    run = _msda("markov", "--config", str(write_config(base_config, tmp_path)))
    assert run.returncode == 2
    assert "mission_durations_h" in run.stderr and "-8.0" in run.stderr


# ------------------------------------------------------------------ msda markov


def test_markov_refuses_a_rate_that_is_not_a_number(base_config, tmp_path):
    """NaN passes the schema's minimum; it used to print nan% under a 100 % footer."""
    config = copy.deepcopy(base_config)
    config["components"]["rudder"]["failure_rate_per_h"] = float("nan")
    run = _msda("markov", "--config", str(write_config(config, tmp_path)))
    assert run.returncode == 2 and "nan%" not in run.stdout
    assert "components.rudder.failure_rate_per_h: nan is not a finite number" in run.stderr


# ------------------------------------------------------------------ msda vlm

KING_AIR = ROOT / "tests" / "data" / "kingair" / "baseline.avl"
WING_TAIL = ROOT / "tests" / "data" / "avl" / "conv_wing_tail.avl"


def _cl(run) -> float:
    assert run.returncode == 0, run.stderr
    return json.loads(run.stdout)["CLtot"]


@pytest.mark.parametrize("fraction", [0.3, 0.55, 0.75, 0.97])
def test_vlm_refuses_a_file_cut_off_mid_line(tmp_path, fraction):
    """A byte cut leaves the last line without its line break (the whole file gives CL 0.644
    at alpha 4; files cut at 57 % to 94 % used to give 0.18 to 0.63 with rc 0, the tail and
    fin lost, and one cut inside a camber line CL -76.9)."""
    data = KING_AIR.read_bytes()
    cut = tmp_path / "cut.avl"
    cut.write_bytes(data[: int(fraction * len(data))].rstrip(b"\n") + b"5")
    run = _msda("vlm", str(cut), "--alpha", "4")
    assert run.returncode == 2 and "cut.avl, line" in run.stderr and "cut off" in run.stderr


def test_vlm_refuses_a_file_cut_at_a_line_break_inside_an_airfoil(tmp_path):
    """A file not written by msda (its first line, msda's mark, taken away) cut inside an
    AIRFOIL block: the coordinates no longer return to the trailing edge."""
    lines = KING_AIR.read_text().splitlines(keepends=True)[1:]
    airfoil = lines.index("AIRFOIL\n")
    cut = tmp_path / "cut.avl"
    cut.write_text("".join(lines[: airfoil + 40]))
    run = _msda("vlm", str(cut), "--alpha", "4")
    assert run.returncode == 2
    assert f"cut.avl, line {airfoil + 1}: AIRFOIL coordinates run from x 1 to x" in run.stderr


def test_vlm_refuses_a_file_msda_wrote_cut_after_a_whole_surface(tmp_path):
    from msda.aircraft.avlfile import END_LINE, read_avl, write_avl

    whole = tmp_path / "whole.avl"
    write_avl(read_avl(KING_AIR), whole)
    text = whole.read_text()
    assert text.endswith(END_LINE + "\n")
    cut = tmp_path / "cut.avl"
    cut.write_text(text[: text.index("SURFACE\nvtail")])  # wing and tail whole, fin gone
    run = _msda("vlm", str(cut), "--alpha", "4")
    assert run.returncode == 2 and "without its last line" in run.stderr
    # the whole file still solves (its camber resampled at AVL's 50 stations: 3e-9 apart)
    assert _cl(_msda("vlm", str(whole), "--alpha", "4")) == pytest.approx(
        _cl(_msda("vlm", str(KING_AIR), "--alpha", "4")), rel=1e-8
    )


@pytest.mark.parametrize(
    "old, new, needle",
    [
        ("10.0     1.013333  10.0", "0.0 1.013333 10.0", "line 7: Sref 0 is not positive"),
        ("10.0     1.013333  10.0", "10.0 -1.0 10.0", "line 7: Cref -1 is not positive"),
        ("8        1.0\n", "0        1.0\n", "line 19: Nchord must be at least 1"),
        ("10.0     1.013333  10.0", "10.0 1.013333 1e999", "line 7: a number that is not finite"),
    ],
    ids=["Sref 0", "Cref negative", "Nchord 0", "Bref infinite"],
)
def test_vlm_refuses_reference_quantities_and_panels_avl_would_replace(tmp_path, old, new, needle):
    text = WING_TAIL.read_text()
    assert old in text
    bad = tmp_path / "bad.avl"
    bad.write_text(text.replace(old, new, 1))
    run = _msda("vlm", str(bad), "--alpha", "4")
    assert run.returncode == 2 and "Traceback" not in run.stderr
    assert f"bad.avl, {needle}" in run.stderr, run.stderr


@pytest.mark.parametrize(
    "data, needle",
    [
        (WING_TAIL.read_text().encode("utf-16"), "UTF-16 text"),
        (bytes(range(256)) * 4, "not a text file (a NUL byte at offset 0)"),
    ],
    ids=["utf-16", "binary"],
)
def test_vlm_names_the_file_that_is_not_text(tmp_path, data, needle):
    bad = tmp_path / "bad.avl"
    bad.write_bytes(data)
    run = _msda("vlm", str(bad), "--alpha", "4")
    assert run.returncode == 2 and f"bad.avl: {needle}" in run.stderr


def test_vlm_accepts_a_utf8_byte_order_mark(tmp_path):
    marked = tmp_path / "marked.avl"
    marked.write_bytes(b"\xef\xbb\xbf" + WING_TAIL.read_bytes())
    assert _cl(_msda("vlm", str(marked), "--alpha", "4")) == _cl(
        _msda("vlm", str(WING_TAIL), "--alpha", "4")
    )


@pytest.mark.parametrize(
    "args, needle",
    [
        (["--alpha", "nan"], "argument --alpha: 'nan' is not a finite number"),
        (["--alpha", "4", "--beta", "inf"], "argument --beta: 'inf' is not a finite number"),
        (["--alpha", "4", "--mach", "1.5"], "Prandtl-Glauert needs 0 <= Mach < 1, got 1.5"),
    ],
)
def test_vlm_refuses_arguments_it_cannot_solve(args, needle):
    run = _msda("vlm", str(WING_TAIL), *args)
    assert run.returncode == 2 and needle in run.stderr, run.stderr


def test_vlm_names_a_missing_file_or_a_folder(tmp_path):
    for path, needle in ((tmp_path / "none.avl", "No such file"), (tmp_path, "Is a directory")):
        run = _msda("vlm", str(path), "--alpha", "4")
        assert run.returncode == 2 and str(path) in run.stderr and needle in run.stderr


# ------------------------------------------------------------------ msda verify


def _folder(tmp_path):
    from msda.report.manifest import write_manifest

    results = tmp_path / "results"
    (results / "trim").mkdir(parents=True)
    (results / "trim" / "baseline.json").write_text("{}\n")
    write_manifest(results, {"seed": 1}, tmp_path, ["trim/baseline.json"])
    return results


@pytest.mark.parametrize(
    "text, needle",
    [
        ("", "not JSON text"),
        ("{not json", "not JSON text"),
        ("{}", "field(s) git_revision, packages, config, expected, files, unexpected, seal"),
        ("[1, 2]", "a JSON list, not an object"),
        ('"files"', "a JSON str, not an object"),
    ],
    ids=["empty", "not JSON", "{}", "a list", "a string"],
)
def test_verify_names_a_manifest_that_is_not_one_with_its_own_exit_status(tmp_path, text, needle):
    results = _folder(tmp_path)
    (results / "manifest.json").write_text(text)
    run = _msda("verify", str(results))
    assert run.returncode == 3 and "Traceback" not in run.stderr
    assert "manifest.json: " in run.stderr and needle in run.stderr, run.stderr


def test_verify_refuses_a_manifest_listing_a_path_outside_the_folder(tmp_path):
    from msda.report.manifest import seal

    results = _folder(tmp_path)
    manifest = json.loads((results / "manifest.json").read_text())
    manifest["files"]["../../etc/passwd"] = "0" * 64
    manifest["seal"] = seal(manifest)
    (results / "manifest.json").write_text(json.dumps(manifest))
    run = _msda("verify", str(results))
    assert run.returncode == 3 and "not a path inside the folder" in run.stderr


def test_verify_exit_statuses(tmp_path):
    results = _folder(tmp_path)
    assert _msda("verify", str(results)).returncode == 0
    (results / "notes.txt").write_text("mine")
    unlisted = _msda("verify", str(results))
    assert unlisted.returncode == 1 and "unlisted: notes.txt" in unlisted.stdout
    (results / "notes.txt").unlink()
    (results / "trim" / "baseline.json").unlink()
    missing = _msda("verify", str(results))
    assert missing.returncode == 1 and "missing: trim/baseline.json" in missing.stdout
    (results / "manifest.json").unlink()
    none = _msda("verify", str(results))
    assert none.returncode == 2 and "no manifest" in none.stderr
    assert _msda("verify", str(tmp_path / "nowhere")).returncode == 2


# ------------------------------------------------------------------ msda recover


def _orphan(run_id: str) -> subprocess.Popen:
    """A process as a dead run's job leaves it: carrying the run id, in its own session."""
    return subprocess.Popen(
        ["sleep", "60"], env={**os.environ, "MSDA_RUN_ID": run_id}, start_new_session=True
    )


def _dead_record(folder, run_id: str):
    """The record of a snakemake that has died: a process that has already exited."""
    from msda.run import RECORD, _boot_id, _proc_start_ticks

    gone = subprocess.Popen(["true"])
    ticks = _proc_start_ticks(gone.pid)
    gone.wait()
    record = {
        "run_id": run_id,
        "pid": gone.pid,
        "start_ticks": ticks,
        "host": socket.gethostname(),
        "boot_id": _boot_id(),
        "workdir": str(folder),
    }
    (folder / RECORD).parent.mkdir(parents=True, exist_ok=True)
    (folder / RECORD).write_text(json.dumps(record))
    return folder / RECORD


def test_recover_ends_the_dead_runs_jobs_by_its_run_id_and_nothing_else(tmp_path):
    from msda.run import RunError, processes_of, recover, start
    from msda.tables import temporary_path

    record = _dead_record(tmp_path, "dead-run")
    orphan, bystander = _orphan("dead-run"), _orphan("another-study")
    # what a job ended mid-write leaves: its temporary file beside the finished target; and
    # one of a writer that had died before (a lost session), one of a writer still running
    target = tmp_path / "results" / "aero" / "baseline" / "derivatives.parquet"
    target.parent.mkdir(parents=True)
    target.write_bytes(b"finished")
    died = subprocess.Popen(["true"])
    died.wait()
    unfinished = [temporary_path(target, orphan.pid), temporary_path(target, died.pid)]
    others = temporary_path(target, bystander.pid)
    for t in (*unfinished, others):
        t.write_bytes(b"half")
    try:
        assert [p.pid for p in processes_of("dead-run")] == [orphan.pid]
        with pytest.raises(
            RunError, match=rf"left 1 job process\(es\) running \(pids {orphan.pid}\)"
        ):
            start(record)  # a new run refuses to start beside them
        recovery = recover(record, grace_s=5.0)
        ended = recovery.ended
        assert [p.pid for p in ended] == [orphan.pid] and "sleep 60" in ended[0].command
        assert orphan.wait(timeout=10) == -signal.SIGTERM
        assert bystander.poll() is None  # another study's job is untouched
        assert not record.exists()
        # the ended job's and the dead writer's unfinished writes are gone; the finished
        # file and the write of a process still running stay
        assert sorted(recovery.removed) == sorted(unfinished)
        assert not any(t.exists() for t in unfinished)
        assert target.read_bytes() == b"finished" and others.exists()
    finally:
        for p in (orphan, bystander):
            p.kill()
            p.wait()


def test_recover_refuses_while_the_recorded_snakemake_lives(tmp_path):
    from msda.run import RECORD, RunError, recover, start

    record = start(tmp_path / RECORD)  # this test process stands for a running snakemake
    try:
        with pytest.raises(RunError, match=rf"snakemake pid {os.getpid()} .* is still running"):
            recover(tmp_path / RECORD)
        assert record["run_id"] == os.environ["MSDA_RUN_ID"]
    finally:
        del os.environ["MSDA_RUN_ID"]


def test_msda_recover_ends_orphans_and_unlocks_the_study_folder(tmp_path):
    from workflow_copy import copy_workflow

    work = copy_workflow(tmp_path / "study")
    locks = work / ".snakemake" / "locks"
    locks.mkdir(parents=True)
    (locks / "0.input.lock").write_text("left by the killed run\n")
    _dead_record(work, "killed")
    orphan = _orphan("killed")
    try:
        run = _msda("recover", str(work), "--grace", "5")
        assert run.returncode == 0, run.stderr
        assert f"ended pid {orphan.pid}: sleep 60" in run.stdout and "unlocked" in run.stdout
        assert orphan.wait(timeout=10) == -signal.SIGTERM
        assert not locks.exists() or not any(locks.iterdir())
    finally:
        orphan.kill()
        orphan.wait()


def test_msda_recover_names_a_folder_that_is_not_a_study(tmp_path):
    run = _msda("recover", str(tmp_path / "nowhere"))
    assert run.returncode == 2 and "not a study folder (no Snakefile)" in run.stderr
