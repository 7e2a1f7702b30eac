"""Compare two results folders by their manifests: the SHA-256 `files` map of each model
folder's ``manifest.json`` (the main model's, each variant's and the comparison's, as
`msda.report.manifest.study_folders` finds them on either side), with the before side's
paths renamed by a path map (CHANGELOG.md lists each change's).

Prints, per manifest, the file counts, the paths on one side only and the paths whose
checksum differs, and whether the recorded config and reads agree; the provenance fields and
``expected`` are left out. Exit status 1 if anything differs.

    .venv/bin/python benchmarks/compare_results.py BEFORE/results AFTER/results \\
        --rename derivatives/=model_derivatives/ \\
        --rename derivatives.parquet=model_derivatives.parquet
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from msda.report.manifest import read_manifest, study_folders

#: Fields compared besides `files` (the provenance fields and `expected` may differ).
COMPARED = ("config", "reads", "excluded", "unexpected")


def renamed(path: str, path_map: list[tuple[str, str]]) -> str:
    """``path`` with the first matching prefix of ``path_map`` replaced."""
    for old, new in path_map:
        if path.startswith(old):
            return new + path[len(old) :]
    return path


def compare(before: Path, after: Path, path_map: list[tuple[str, str]]) -> bool:
    """Print the differences of two folders' manifests; True if there are none."""
    a, b = (read_manifest(p) for p in (before, after))
    files_a = {renamed(k, path_map): v for k, v in a["files"].items()}
    files_b = b["files"]
    only_a, only_b = sorted(set(files_a) - set(files_b)), sorted(set(files_b) - set(files_a))
    differ = sorted(k for k in set(files_a) & set(files_b) if files_a[k] != files_b[k])
    fields = [f for f in COMPARED if a.get(f) != b.get(f)]
    print(
        f"{after}: {len(files_a)} / {len(files_b)} files, {len(differ)} differ, "
        f"{len(only_a)} before only, {len(only_b)} after only; fields differing: {fields or 'none'}"
    )
    for label, paths in (("differs", differ), ("before only", only_a), ("after only", only_b)):
        for path in paths:
            print(f"  {label}: {path}")
    return not (differ or only_a or only_b or fields)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("before", type=Path, help="the results folder before the change")
    parser.add_argument("after", type=Path, help="the results folder after it")
    parser.add_argument(
        "--rename", action="append", default=[], metavar="OLD=NEW", help="a path prefix renamed"
    )
    args = parser.parse_args()
    path_map = [tuple(r.split("=", 1)) for r in args.rename]
    folders = dict.fromkeys(study_folders(args.before) + study_folders(args.after))
    same = [compare(args.before / f, args.after / f, path_map) for f in folders]
    print("equal" if all(same) else "DIFFERENT")
    return 0 if all(same) else 1


if __name__ == "__main__":
    sys.exit(main())
