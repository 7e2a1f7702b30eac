"""Run the Snakemake workflow in a scratch copy of the repository's workflow files."""

import io
import json
import os
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pandas as pd
from conftest import ROOT

#: ``profiles`` is the top-level link to ``workflow/profiles`` through which Snakemake finds
#: the workflow profile (it looks in ``profiles/default`` beside the Snakefile); ``.test``
#: holds the CI config.
WORKFLOW_FILES = ("Snakefile", "workflow", "config", "profiles", ".test")
#: The venv's snakemake, as every run of a workflow copy starts it.
SNAKEMAKE = (sys.executable, "-m", "snakemake")


def copy_workflow(dest: Path) -> Path:
    """Copy the Snakefile, workflow/, config/ and the profiles into ``dest``; return ``dest``."""
    dest.mkdir(parents=True, exist_ok=True)
    for name in WORKFLOW_FILES:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(
                src, dest / name, symlinks=True, ignore=shutil.ignore_patterns("__pycache__")
            )
        else:
            shutil.copy2(src, dest / name)
    return dest


def snakemake(workdir: Path, *args: str, timeout: float = 600) -> subprocess.CompletedProcess:
    """Run the venv's snakemake in ``workdir``; output is captured as text."""
    return subprocess.run(
        [*SNAKEMAKE, *args],
        cwd=workdir,
        capture_output=True,
        text=True,
        timeout=timeout,
    )


def result_files(work: Path) -> dict[str, bytes]:
    """Every file of a run's results folder, by path, as bytes, model folder by model folder
    (the main model's, each variant's ``variants/<name>/`` and the comparison's
    ``variants/``): all but the diagnostics each folder's manifest leaves out (``logs/``,
    ``benchmarks/``, ``report.html``), and each manifest without its provenance fields (and
    its seal, which covers them)."""
    from msda.report.manifest import MANIFEST, PROVENANCE, scan

    results = work / "results"
    found: dict[str, bytes] = {}
    folders = [results]
    while folders:
        folder = folders.pop()
        manifest = json.loads((folder / MANIFEST).read_text())
        excluded = manifest["excluded"]
        prefix = folder.relative_to(results)
        for p in scan(folder, excluded)[0]:
            found[(prefix / p).as_posix()] = (folder / p).read_bytes()
        for field in (*PROVENANCE, "seal"):
            manifest.pop(field)
        found[(prefix / MANIFEST).as_posix()] = json.dumps(manifest, sort_keys=True).encode()
        folders += [folder / e for e in excluded if (folder / e / MANIFEST).is_file()]
    return found


def assert_same_files(first: dict[str, bytes], second: dict[str, bytes]) -> None:
    """The same files with the same bytes; a differing table is shown by its data."""
    assert sorted(first) == sorted(second)
    differ = [name for name in first if first[name] != second[name]]
    for name in differ:
        if name.endswith(".parquet"):
            a, b = (pd.read_parquet(io.BytesIO(f[name])) for f in (first, second))
            pd.testing.assert_frame_equal(a, b, check_exact=True, obj=name)
    assert not differ, f"{len(differ)} files differ: {differ[:10]}"


class BackgroundRun:
    """A snakemake run in ``workdir`` started now, in its own session, its output written to
    files beside the folder; `wait` returns it finished, `stop` ends it and its jobs."""

    def __init__(self, workdir: Path, *args: str):
        self.workdir = workdir
        self.out = workdir.with_name(workdir.name + ".stdout")
        self.err = workdir.with_name(workdir.name + ".stderr")
        with self.out.open("w") as out, self.err.open("w") as err:
            self.process = subprocess.Popen(
                [*SNAKEMAKE, *args],
                cwd=workdir,
                stdout=out,
                stderr=err,
                start_new_session=True,
            )

    def wait(self, timeout: float) -> subprocess.CompletedProcess:
        try:
            self.process.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.stop()
            raise
        return subprocess.CompletedProcess(
            self.process.args, self.process.returncode, self.out.read_text(), self.err.read_text()
        )

    def stop(self) -> None:
        """SIGTERM to the run's process group (snakemake and its jobs), SIGKILL if it lingers."""
        if self.process.poll() is not None:
            return
        for sig, grace in ((signal.SIGTERM, 10), (signal.SIGKILL, 10)):
            try:
                os.killpg(self.process.pid, sig)
                self.process.wait(timeout=grace)
                return
            except ProcessLookupError:
                return
            except subprocess.TimeoutExpired:
                continue
