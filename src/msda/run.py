"""The record of a running workflow, and the recovery after its snakemake process died.

When snakemake starts running jobs (the Snakefile's ``onstart``), `start` writes the run
record ``results/logs/run.json``: the snakemake process's id and start time (so that a pid
the system has since reused is not taken for it), the host, the boot and a fresh run id, and
puts the run id into the environment (``MSDA_RUN_ID``), which every job process it starts
inherits. `finish` removes the record when the run ends.

If the snakemake process itself is killed (``kill -9``, the out-of-memory killer, a lost
session), the jobs it was running live on as orphans. `recover` finds them by the recorded
run id in their environment, never by their names (another study may run on the same machine
under another run id), ends them (SIGTERM, then SIGKILL after a grace period), removes the
temporary files that writers no longer running left beside their targets (named by the
writer's pid: `msda.tables.temporary_path`; a job ended mid-write leaves one) and the
record; ``msda recover`` then unlocks the folder for the next run. `start` makes the same
check, so a new run never starts beside the orphans of a dead one. Linux only
(``/proc``); on a cluster the jobs are batch jobs of their own (docs/operations.md). Process
groups are not used: snakemake started by ``make`` or a script shares its parent's group,
which ending the group would end too.
"""

from __future__ import annotations

import contextlib
import json
import os
import signal
import socket
import time
import uuid
from dataclasses import dataclass
from pathlib import Path

from msda.tables import temporary_files, write_text

#: The environment variable that carries the run id into every job process.
RUN_ID_VARIABLE = "MSDA_RUN_ID"
#: The results folder, relative to the folder snakemake runs in.
RESULTS = Path("results")
#: The run record, in it.
RECORD = RESULTS / "logs" / "run.json"


class RunError(RuntimeError):
    """A run that cannot start or be recovered as asked; the message says why and what to do."""


@dataclass(frozen=True)
class Process:
    pid: int
    command: str


@dataclass(frozen=True)
class Recovery:
    """What `recover` did.

    Attributes
    ----------
    ended : list of Process
        The dead run's job processes it ended.
    removed : list of Path
        The temporary files of writers no longer running that it removed from the results
        folder (a job ended mid-write leaves its own; the file it was writing is untouched,
        so nothing finished is lost).
    """

    ended: list[Process]
    removed: list[Path]


def _proc_start_ticks(pid: int) -> int | None:
    """The process's start time (clock ticks since boot), None if it does not exist."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return None
    # the command name (field 2) is in parentheses and may hold spaces
    return int(stat.rsplit(")", 1)[1].split()[19])


def _boot_id() -> str:
    try:
        return Path("/proc/sys/kernel/random/boot_id").read_text().strip()
    except OSError:
        return "unknown"


def _command(pid: int) -> str:
    try:
        raw = Path(f"/proc/{pid}/cmdline").read_bytes()
    except OSError:
        return "?"
    return raw.replace(b"\0", b" ").decode(errors="replace").strip()


def processes_of(run_id: str) -> list[Process]:
    """Every process of this user on this host whose environment carries ``run_id``."""
    needle = f"{RUN_ID_VARIABLE}={run_id}".encode()
    found = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit() or int(entry.name) == os.getpid():
            continue
        try:
            environment = (entry / "environ").read_bytes().split(b"\0")
        except OSError:  # gone, or another user's
            continue
        if needle in environment:
            found.append(Process(int(entry.name), _command(int(entry.name))))
    return found


def read_record(path: Path) -> dict | None:
    """The run record, None if there is none."""
    try:
        return json.loads(Path(path).read_text())
    except FileNotFoundError:
        return None
    except (OSError, ValueError) as e:
        raise RunError(f"{path}: not a run record ({e}); delete it if no run is going") from None


def _alive(record: dict) -> bool:
    """Whether the recorded snakemake process still runs (same pid, same start time)."""
    return _proc_start_ticks(record["pid"]) == record["start_ticks"]


def _same_boot(record: dict) -> bool:
    return record.get("host") == socket.gethostname() and record.get("boot_id") == _boot_id()


def start(path: Path = RECORD) -> dict:
    """Record this snakemake process as the folder's run and mark its jobs with a run id.

    Raises
    ------
    RunError
        If the folder's recorded run still runs, or a dead one left jobs running (`recover`
        ends them first).
    """
    path = Path(path)
    previous = read_record(path)
    if previous is not None and _same_boot(previous):
        if _alive(previous) and previous["pid"] != os.getpid():
            raise RunError(
                f"snakemake pid {previous['pid']} is running in this folder ({path}); "
                "wait for it, or stop it with kill -INT and its jobs stop with it"
            )
        left = processes_of(previous["run_id"])
        if left:
            raise RunError(
                f"the run recorded in {path} died and left {len(left)} job process(es) "
                f"running (pids {', '.join(str(p.pid) for p in left)}); "
                "`msda recover` ends them, then run snakemake again"
            )
    record = {
        "run_id": uuid.uuid4().hex,
        "pid": os.getpid(),
        "start_ticks": _proc_start_ticks(os.getpid()),
        "host": socket.gethostname(),
        "boot_id": _boot_id(),
        "workdir": os.getcwd(),
        "started": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
    }
    os.environ[RUN_ID_VARIABLE] = record["run_id"]
    write_text(json.dumps(record, indent=1, sort_keys=True) + "\n", path)
    return record


def finish(path: Path = RECORD) -> None:
    """Remove the run record, if it is this process's."""
    record = read_record(Path(path))
    if record is not None and record.get("pid") == os.getpid():
        Path(path).unlink(missing_ok=True)


def recover(path: Path = RECORD, grace_s: float = 10.0) -> Recovery:
    """End the job processes a dead run left, remove the unfinished writes of every writer
    no longer running from the results folder the record lies in (`RECORD`), and remove
    the record.

    Returns
    -------
    Recovery
        The processes ended (none if the run left none, or there is no record) and the
        temporary files removed.

    Raises
    ------
    RunError
        If the recorded snakemake process still runs (it is not dead: stop it instead), or
        the record comes from another host or boot (nothing of it can run here).
    """
    path = Path(path)
    record = read_record(path)
    if record is None:
        return Recovery([], [])
    if not _same_boot(record):
        path.unlink()
        return Recovery([], [])
    if _alive(record):
        raise RunError(
            f"snakemake pid {record['pid']} (run {record['run_id']}) is still running: it is "
            "not dead; stop it with kill -INT (its jobs stop with it) or wait for it"
        )
    left = processes_of(record["run_id"])
    for p in left:
        _signal(p.pid, signal.SIGTERM)
    deadline = time.monotonic() + grace_s
    while time.monotonic() < deadline and any(_exists(p.pid) for p in left):
        time.sleep(0.1)
    for p in left:
        if _exists(p.pid) and p in processes_of(record["run_id"]):
            _signal(p.pid, signal.SIGKILL)
    # a writer still running may yet rename its file into place; any other never will
    results = path.parents[len(RECORD.relative_to(RESULTS).parts) - 1]  # RECORD's RESULTS
    removed = [t for t, pid in temporary_files(results).items() if not _exists(pid)]
    for t in removed:
        t.unlink(missing_ok=True)
    path.unlink(missing_ok=True)
    return Recovery(left, removed)


def _exists(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return _state(pid) != "Z"


def _state(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except OSError:
        return "?"


def _signal(pid: int, sig: int) -> None:
    with contextlib.suppress(ProcessLookupError):
        os.kill(pid, sig)
