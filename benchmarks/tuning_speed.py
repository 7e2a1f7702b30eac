"""Tuning speed: all 184 tune jobs under `snakemake -c2`, and where their time goes.

By default runs the workflow in a scratch copy of the repository's Snakefile, workflow/ and
config/: first everything the tune jobs need (every trim, not timed), then every gains file
(timed: the tuning wall time, target 240 s). With ``--results DIR`` it
only reads a finished study's results folder (its wall time is then not known).

From each tune job's timing record beside its log (``results/logs/tune/<geometry>/<state>
.timing.json``: flights flown, seconds stepping JSBSim, seconds in the surrogate's batched
flights, seconds inside the script; timings stay out of the gains tables, which are the
same bytes for the same config), each gains table's rows (searched loops, converged ones,
surrogate flights) and Snakemake's `benchmark:` files (each job's wall and CPU time) it
prints evaluations per second, evaluations per case, the share of time inside JSBSim, the
rest by cause, the share of searched loops that converged (target 95 %) and the sums per
state (target: 480 s of job time), then where the searched loops' JSBSim flights went
(the surrogate's optima, the first polished start, the later ones) and what the later
starts bought (the first start's optimum against the result). Every figure of
docs/measurements.md's "Tuning speed" section is one of these lines, but those of its
re-tune with one polished start, which says how it was made.

    .venv/bin/python benchmarks/tuning_speed.py [--results results] [--cores 2]
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
from workflow_copy import copy_workflow  # noqa: E402  (one copy routine for tests and benchmarks)


def _snakemake(workdir: Path, *args: str) -> float:
    """Run snakemake in ``workdir``, its output to ``snakemake.out`` there; wall seconds."""
    started = time.perf_counter()
    with (workdir / "snakemake.out").open("a") as out:
        done = subprocess.run(
            [sys.executable, "-m", "snakemake", *args],
            cwd=workdir,
            stdout=out,
            stderr=subprocess.STDOUT,
        )
    if done.returncode:
        sys.exit(f"snakemake {' '.join(args)} failed in {workdir}; see snakemake.out there")
    return time.perf_counter() - started


def run_scratch(cores: int) -> tuple[Path, float]:
    """Tune every case in a scratch copy; returns its results folder and the tuning wall time."""
    work = copy_workflow(Path(tempfile.mkdtemp(prefix="msda-tuning-")))
    from msda.config import load

    _, study = load(work / "config" / "config.yaml")
    geometries, states = study.geometry_ids, study.state_ids
    setup = _snakemake(work, f"-c{cores}", *(f"results/trim/{g}.json" for g in geometries))
    print(f"setup (lattice, aircraft, trims; not timed below): {setup:.0f} s")
    # the gains files as targets: `--until tune` trips Snakemake's "out of jobs ready"
    # bug (snakemake#823) on the tune jobs that wait for the baseline's warm start
    gains = [f"results/gains/{g}/{s}.parquet" for g in geometries for s in states]
    return work / "results", _snakemake(work, f"-c{cores}", *gains)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, help="read this finished results folder instead")
    parser.add_argument("--cores", type=int, default=2)
    args = parser.parse_args()

    import pandas as pd

    from msda.timings import read_timings

    results, wall = (args.results, None) if args.results else run_scratch(args.cores)
    rows, searched_rows = [], []
    for path in sorted((results / "gains").glob("*/*.parquet")):
        case = f"{path.parent.name}/{path.stem}"
        timing = read_timings(results / "logs" / "tune" / f"{case}.timing.json")
        table = pd.read_parquet(path)
        bench = pd.read_csv(results / "benchmarks" / "tune" / f"{case}.tsv", sep="\t")
        searched = table[table["starts"] > 0]
        searched_rows.append(searched.assign(state=path.stem))
        rows.append(
            {
                "state": path.stem,
                "flights": timing["flights"],
                "jsbsim_s": timing["jsbsim_s"],
                # not in the records of a study run before the surrogate timed itself
                "surrogate_s": timing.get("surrogate_s", math.nan),
                "script_s": timing["script_s"],
                "job_s": float(bench["s"].iloc[0]),
                "cpu_s": float(bench["cpu_time"].iloc[0]),
                "refined_loops": int(table["refined"].sum()),
                "searched": bool(len(searched)),
                "searched_loops": len(searched),
                "converged_loops": int(searched["converged"].sum()),
                # converged with every JSBSim start finished (a study before the column: NaN)
                "finished_loops": (
                    int((searched["converged"] & (searched["unfinished_starts"] == 0)).sum())
                    if "unfinished_starts" in table
                    else math.nan
                ),
                "surrogate_flights": int(table["surrogate_evaluations"].sum()),
            }
        )
    jobs = pd.DataFrame(rows)
    total = jobs.sum(numeric_only=True)
    print(
        f"tune jobs: {len(jobs)}, of which {int(jobs['searched'].sum())} searched and "
        f"{int((jobs['refined_loops'] > 0).sum())} kept a refined loop"
    )
    if wall is not None:
        print(f"tuning wall time, snakemake -c{args.cores}: {wall:.0f} s (target 240 s)")
    print(
        f"job time summed: {total['job_s']:.0f} s (target 480 s); CPU time summed "
        f"{total['cpu_s']:.0f} s"
    )
    share = total["converged_loops"] / total["searched_loops"]
    print(
        f"searched loops converged: {int(total['converged_loops'])} of "
        f"{int(total['searched_loops'])} ({share:.0%}, target 95 %)"
    )
    if jobs["finished_loops"].notna().all():
        print(
            f"  of which with every JSBSim start finished: {int(total['finished_loops'])}; "
            f"the others' budget ran out on a later start above the certified optimum"
        )
    print(f"surrogate flights: {int(total['surrogate_flights'])}")
    print(
        f"evaluations (flights, relay runs included): {int(total['flights'])}; per case "
        f"mean {jobs['flights'].mean():.0f}, median {jobs['flights'].median():.0f}, "
        f"max {jobs['flights'].max():.0f}"
    )
    print(f"evaluations per second of job time: {total['flights'] / total['job_s']:.1f}")
    print(f"share of job time inside JSBSim (stepping): {total['jsbsim_s'] / total['job_s']:.0%}")
    outside = total["script_s"] - total["jsbsim_s"]
    print(f"  in the script outside JSBSim's stepping: {outside / total['job_s']:.0%}")
    if jobs["surrogate_s"].notna().all():
        print(
            f"    of which the surrogate's batched flights: "
            f"{total['surrogate_s'] / total['job_s']:.0%}; the rest (restarts, recording, "
            f"optimizer, tables): {(outside - total['surrogate_s']) / total['job_s']:.0%}"
        )
    print(
        f"  job start-up and imports before the script's first line: "
        f"{(total['job_s'] - total['script_s']) / total['job_s']:.0%}"
    )
    by_state = jobs.groupby("state").agg(
        cases=("flights", "size"),
        searched=("searched", "sum"),
        flights=("flights", "mean"),
        job_s=("job_s", "mean"),
        total_s=("job_s", "sum"),
        cpu_s=("cpu_s", "sum"),
        converged=("converged_loops", "sum"),
        searched_loops=("searched_loops", "sum"),
    )
    print("\nper state (means per case; total_s summed):")
    print(by_state.round(1).to_string())
    stages(pd.concat(searched_rows))


def stages(loops) -> None:
    """Where the searched loops' JSBSim flights went, and what the later polished starts
    bought: the first start's optimum (what ``polish.starts: 1`` gives, for a case's first
    searched loop) against the result. A study before the gains tables recorded the split
    prints nothing here."""
    recorded = "first_start_flights" in loops and loops["first_start_flights"].notna().all()
    if loops.empty or not recorded:
        return
    later = loops["evaluations"] - loops["candidate_flights"] - loops["first_start_flights"]
    total = loops["evaluations"].sum()
    print(f"\nJSBSim flights of the {len(loops)} searched loops: {total}")
    for label, flights in (
        ("the surrogate's optima and the warm start", loops["candidate_flights"]),
        ("polishing the first start to the last step", loops["first_start_flights"]),
        ("the later starts", later),
    ):
        print(f"  {label}: {flights.sum()} ({flights.sum() / total:.0%})")
    excess = loops["first_start_j"] / loops["loop_j_after"] - 1.0
    from_later = loops["result_start"] > 1
    print(
        f"result from a later start in {int(from_later.sum())} of {len(loops)} loops; the "
        f"first start's optimum above the result by a median {excess.median():.1%}, at most "
        f"{excess.max():.0%}, more than 2 % in {int((excess > 0.02).sum())}"
    )
    per_state = loops.assign(excess=excess, from_later=from_later, later_flights=later)
    print(
        per_state.groupby("state")
        .agg(
            loops=("excess", "size"),
            later_start_results=("from_later", "sum"),
            later_flights=("later_flights", "sum"),
            all_flights=("evaluations", "sum"),
            median_excess=("excess", "median"),
            max_excess=("excess", "max"),
        )
        .round(3)
        .to_string()
    )


if __name__ == "__main__":
    main()
