"""The default study with its model variant (config `variants`: paper_table2) from an empty
results/ with `snakemake -c2`, and where its time goes.

Runs in a copy of the repository's Snakefile, workflow/ and config/ (a scratch folder, or
``--dest``) and prints: the wall time (target 600 s), the job count, the job time summed
over Snakemake's `benchmark:` files per model folder (the main model's results/, each
variant's results/variants/<name>/ and the comparison's fan-in in results/variants/) and
per rule of the fan-in, with the attribution's measurements; then, from the comparison, the
safe cases per state of every model and the largest disagreements with their measured
cause (results/variants/summary.md).

    .venv/bin/python benchmarks/variants_study.py [--cores 2] [--dest DIR]
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests"))
from slurm_check import job_counts  # noqa: E402  (the tests' reading of the job table)
from workflow_copy import copy_workflow  # noqa: E402  (one copy routine for tests and benchmarks)

TARGET_S = 600.0


def _job_seconds(folder: Path, skip: Path | None = None) -> dict[str, float]:
    """Job time per rule from the `benchmark:` files under ``folder``/benchmarks."""
    import pandas as pd

    per_rule: dict[str, float] = {}
    bench = folder / "benchmarks"
    for tsv in bench.rglob("*.tsv"):
        rule = tsv.relative_to(bench).parts[0].removesuffix(".tsv")
        per_rule[rule] = per_rule.get(rule, 0.0) + float(pd.read_csv(tsv, sep="\t")["s"].iloc[0])
    return per_rule


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cores", type=int, default=2)
    parser.add_argument("--dest", type=Path, help="run here (kept); default a scratch folder")
    args = parser.parse_args()

    from msda.report.variant_comparison import label_agreement
    from msda.tables import read_table
    from msda.variants import MAIN

    if args.dest and args.dest.exists():
        sys.exit(f"{args.dest} exists; the benchmark starts from an empty results/")
    work = copy_workflow(args.dest or Path(tempfile.mkdtemp(prefix="msda-variants-")))
    started = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-m", "snakemake", f"-c{args.cores}"],
        cwd=work,
        capture_output=True,
        text=True,
    )
    wall = time.perf_counter() - started
    if done.returncode:
        sys.exit(f"snakemake failed in {work}:\n{done.stderr[-3000:]}")
    counts = job_counts(done.stdout + done.stderr)
    print(
        f"study with its variants, snakemake -c{args.cores}: {wall:.0f} s wall "
        f"(target {TARGET_S:.0f} s), {sum(counts.values())} jobs"
    )
    results = work / "results"
    variants = results / "variants"
    folders = {"results/ (main model)": _job_seconds(results)}
    for folder in sorted(p for p in variants.iterdir() if (p / "manifest.json").exists()):
        folders[f"results/variants/{folder.name}/"] = _job_seconds(folder)
    fan_in = _job_seconds(variants)
    for name in folders:  # the fan-in's benchmark folder is not a model's
        folders[name].pop("variants", None)
    folders["results/variants/ (comparison)"] = fan_in
    total = sum(sum(r.values()) for r in folders.values())
    print(f"job time summed over the benchmark files: {total:.0f} s ({total / wall:.2f} x wall)")
    for name, per_rule in folders.items():
        seconds = sum(per_rule.values())
        top = ", ".join(
            f"{r} {s:.0f} s" for r, s in sorted(per_rule.items(), key=lambda kv: -kv[1])[:4]
        )
        print(f"  {name:38s} {seconds:7.0f} s  {seconds / total:5.1%}  ({top})")
    attribution = read_table(variants / "attribution.parquet")
    measured = int(attribution["measured"].sum())
    print(
        f"attribution: {measured} of {len(attribution)} entries measured in "
        f"{fan_in.get('attribution', float('nan')):.0f} s"
    )
    table = read_table(variants / "comparison.parquet")
    for variant in [m for m in table["model"].unique() if m != MAIN]:
        print(f"\nsafe cases per state, {MAIN} / {variant} (of the cases per state):")
        for state, cases, main_safe, variant_safe, same, differ in label_agreement(table, variant):
            print(
                f"  {state:3s} {main_safe:3d} / {variant_safe:3d} of {cases}, "
                f"same label {same}; differ: {differ}"
            )
    summary = (variants / "summary.md").read_text()
    print("\n" + summary[summary.find("### The largest disagreements") :].strip())
    if args.dest is None:
        shutil.rmtree(work)
    else:
        print(f"\nkept: {work}")


if __name__ == "__main__":
    main()
