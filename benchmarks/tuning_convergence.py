"""Budget independence of the refinement: every refined case tuned again with twice the
effort, and whether its J and its label move.

"Twice the effort" for msda's refinement (docs/method.md#refinement): twice the surrogate's
starts, screening points, passes and JSBSim candidates, twice the starts the polish
screens, a fresh seed, the polish's convergence test ten times tighter (its last poll
step, its relative decrease and its resolution floor each divided by 10) and four times its
flight budget, so that no budget binds first. Everything else is the study's config.

From a finished study's results folder (``--results``, default ``results``) it copies the
workflow into a scratch folder, links the aircraft, trims and linear models there, re-tunes
and re-flies every case whose gains file has a searched loop (with the baseline geometry's
cases of the same states, the warm starts) and writes
``<results>/benchmarks/tuning_convergence.parquet``: one row per refined case, ``geometry,
state, j_opt, j_opt_double, safe, safe_double`` and the relative change. It prints the
label changes, the median and worst relative change of j_opt (targets 0, 2 %, 10 %), the
converged share of both runs and the wall time. ``--geometries`` restricts it to those
geometries' cases (their table is ``tuning_convergence_<geometries>.parquet``).

    .venv/bin/python benchmarks/tuning_convergence.py [--results results] [--cores 2]
        [--geometries baseline ...]
"""

from __future__ import annotations

import argparse
import copy
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
from workflow_copy import copy_workflow  # noqa: E402  (one copy routine for tests and benchmarks)

#: The upstream outputs the re-tune reads, linked from the study's results.
UPSTREAM = ("aero", "aircraft", "trim", "linear")


def doubled(refine: dict) -> dict:
    """The refinement's config with twice the effort (see the module docstring)."""
    out = copy.deepcopy(refine)
    out["starts"] *= 2
    out["seed"] += 1
    s, p = out["surrogate"], out["polish"]
    s["screen_points"] *= 2
    s["max_passes"] *= 2
    s["candidates"] *= 2
    p["starts"] *= 2
    for key in ("step_min", "decrease", "resolution"):
        p[key] /= 10.0
    p["max_flights"] *= 4
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, default=ROOT / "results")
    parser.add_argument("--cores", type=int, default=2)
    parser.add_argument(
        "--geometries",
        nargs="+",
        help="only these geometries' cases (written to tuning_convergence_<geometries>.parquet)",
    )
    args = parser.parse_args()

    import pandas as pd

    results = args.results.resolve()
    refined = []
    for path in sorted((results / "gains").glob("*/*.parquet")):
        table = pd.read_parquet(path)
        if args.geometries and path.parent.name not in args.geometries:
            continue
        if (table["starts"] > 0).any():
            refined.append((path.parent.name, path.stem, table))
    if not refined:
        sys.exit(f"{results}: no gains file with a searched loop")
    work = copy_workflow(Path(tempfile.mkdtemp(prefix="msda-convergence-")))
    config_path = work / "config" / "config.yaml"
    config = yaml.safe_load(config_path.read_text())
    config["tuning"]["refine"] = doubled(config["tuning"]["refine"])
    config_path.write_text(yaml.safe_dump(config, sort_keys=False))
    (work / "results").mkdir()
    for name in UPSTREAM:
        (work / "results" / name).symlink_to(results / name)
    targets = [f"results/flights/{g}/{s}.summary.parquet" for g, s, _ in refined]
    started = time.perf_counter()
    with (work / "snakemake.out").open("w") as out:
        done = subprocess.run(
            [
                sys.executable,
                "-m",
                "snakemake",
                f"-c{args.cores}",
                "--rerun-triggers=mtime",  # one value: the option takes several otherwise
                *targets,
            ],
            cwd=work,
            stdout=out,
            stderr=subprocess.STDOUT,
        )
    wall = time.perf_counter() - started
    if done.returncode:
        sys.exit(f"snakemake failed in {work}; see snakemake.out there")

    rows, converged = [], {"normal": [], "double": []}
    for geometry, state, table in refined:
        again = pd.read_parquet(work / f"results/gains/{geometry}/{state}.parquet")
        safe = pd.read_parquet(results / f"flights/{geometry}/{state}.summary.parquet")
        safe_double = pd.read_parquet(work / f"results/flights/{geometry}/{state}.summary.parquet")
        j, j_double = float(table["j_opt"].iloc[0]), float(again["j_opt"].iloc[0])
        rows.append(
            {
                "geometry": geometry,
                "state": state,
                "j_opt": j,
                "j_opt_double": j_double,
                "relative_change": (j_double - j) / j if j > 0 else 0.0,
                "safe": bool(safe["safe"].iloc[0]),
                "safe_double": bool(safe_double["safe"].iloc[0]),
            }
        )
        converged["normal"] += list(table.loc[table["starts"] > 0, "converged"])
        converged["double"] += list(again.loc[again["starts"] > 0, "converged"])
    frame = pd.DataFrame(rows)
    from msda.tables import write_table

    name = "tuning_convergence" + ("_" + "_".join(args.geometries) if args.geometries else "")
    write_table(frame, results / "benchmarks" / f"{name}.parquet")
    change = frame["relative_change"].abs()
    flips = frame[frame["safe"] != frame["safe_double"]]
    subset = f" of {', '.join(args.geometries)}" if args.geometries else ""
    print(f"refined cases{subset} re-tuned with twice the effort: {len(frame)} ({wall:.0f} s wall)")
    print(f"label changes: {len(flips)} (target 0)")
    for _, row in flips.iterrows():
        print(f"  {row.geometry}/{row.state}: safe {row.safe} -> {row.safe_double}")
    print(
        f"|relative change of j_opt|: median {change.median():.2%} (target 2 %), worst "
        f"{change.max():.2%} (target 10 %) at "
        f"{frame.loc[change.idxmax(), 'geometry']}/{frame.loc[change.idxmax(), 'state']}"
    )
    print(
        f"  doubled effort lower in {int((frame.j_opt_double < frame.j_opt).sum())} cases, "
        f"higher in {int((frame.j_opt_double > frame.j_opt).sum())}"
    )
    for run, flags in converged.items():
        print(f"converged searched loops, {run} effort: {sum(flags)} of {len(flags)}")
    print(frame.assign(relative_change=frame.relative_change.map("{:+.2%}".format)).to_string())
    print(f"scratch copy: {work}")


if __name__ == "__main__":
    main()
