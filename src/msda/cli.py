"""The ``msda`` command line.

``msda --version`` prints the installed msda's version.

``msda markov [--config PATH]`` prints the state-probability table of the configured
components, states and mission durations.

``msda verify RESULTS`` checks a results folder (a copy, anywhere) against its
``manifest.json`` and names every file that changed, every expected or listed file that is
missing, every file not listed and every symbolic link (never followed); with model variants,
every variant's folder and the comparison's too, each against its own manifest, and every
file a variant read from the main model's folder; exit status 1 if it found any (or a
manifest's seal does not match), 2 if there is no folder or manifest, 3 if the manifest is
not one (not JSON, empty, not an object, a field missing).

``msda vlm FILE.avl --alpha DEG [--beta DEG] [--mach M] [--core K]`` solves an AVL geometry
file with the vortex lattice and prints one JSON object in AVL's names, axes and signs:
totals, stability derivatives per radian, neutral point, and under ``controls`` each
control's CL, CY, Cl, Cm, Cn (and CDff, e) per degree, as AVL prints them; moments about the
file's Xref, Yref, Zref (docs/vlm.md).

``msda recover [FOLDER]`` ends the job processes a snakemake killed in FOLDER left running,
found by the run id it recorded (`msda.run`), removes the temporary files of writers no
longer running (a job ended mid-write leaves one), and unlocks the folder.
"""

from __future__ import annotations

import argparse
import sys

import msda
from msda.config import ConfigError

#: Exit statuses: 0 all well; a mismatch (`msda verify`); a usage or input error (a bad
#: config, file or folder); a manifest that is not one (`msda verify`).
EXIT_MISMATCH, EXIT_USAGE, EXIT_BAD_MANIFEST = 1, 2, 3


def _markov(args: argparse.Namespace) -> int:
    from msda.config import load
    from msda.reliability.markov import state_probabilities

    config, study = load(args.config)
    durations = config["mission_durations_h"]
    probs = state_probabilities(config["components"], study.state_failure_sets, durations)
    header = ["state", "failed"] + [f"{t:g} h" for t in durations]
    rows = []
    for state in study.state_ids:
        failed = " | ".join("+".join(sorted(s)) or "-" for s in study.state_failure_sets[state])
        rows.append([state, failed] + [_percent(p) for p in probs[state]])
    widths = [max(len(r[i]) for r in [header, *rows]) for i in range(len(header))]
    for r in [header, *rows]:
        print(
            "  ".join(
                c.ljust(w) if i < 2 else c.rjust(w)
                for i, (c, w) in enumerate(zip(r, widths, strict=True))
            )
        )
    print("(probabilities in percent, p(0) = all components working; total per column = 100%)")
    return 0


def _vlm(args: argparse.Namespace) -> int:
    import json
    import warnings
    from pathlib import Path

    from msda.aircraft.avlfile import read_avl
    from msda.aircraft.vlm import Lattice

    try:
        with warnings.catch_warnings(record=True) as caught:
            warnings.simplefilter("always")
            configuration = read_avl(args.file)
        for w in caught:
            print(f"msda: warning: {w.message}", file=sys.stderr)
        lattice = Lattice.from_configuration(configuration, vortex_core=args.core, mach=args.mach)
        result = lattice.solve(args.alpha, args.beta, mach=args.mach)
    except OSError as e:
        print(f"msda: {args.file}: {e.strerror}", file=sys.stderr)
        return EXIT_USAGE
    except ValueError as e:
        message = str(e)
        source = str(Path(args.file))
        named = message if message.startswith(source) else f"{source}: {message}"
        print(f"msda: {named}", file=sys.stderr)
        return EXIT_USAGE
    print(json.dumps(result.to_avl_dict(), indent=1))
    return 0


def _verify(args: argparse.Namespace) -> int:
    from msda.report.manifest import MISMATCHES, ManifestError, verify_study

    try:
        found = verify_study(args.results)
    except FileNotFoundError as e:
        print(f"msda: {e}", file=sys.stderr)
        return EXIT_USAGE
    except ManifestError as e:
        print(f"msda: {e}", file=sys.stderr)
        return EXIT_BAD_MANIFEST
    for kind in (*MISMATCHES, "unexpected"):
        for path in found[kind]:
            print(f"{kind}: {path}")
    bad = any(found[kind] for kind in MISMATCHES)
    print(f"{args.results}: " + ("does NOT match its manifest" if bad else "matches its manifest"))
    return EXIT_MISMATCH if bad else 0


def _recover(args: argparse.Namespace) -> int:
    import subprocess
    from pathlib import Path

    from msda.run import RECORD, RunError, recover

    folder = Path(args.folder)
    if not (folder / "Snakefile").is_file():
        print(f"msda: {folder}: not a study folder (no Snakefile)", file=sys.stderr)
        return EXIT_USAGE
    try:
        recovery = recover(folder / RECORD, grace_s=args.grace)
    except RunError as e:
        print(f"msda: {e}", file=sys.stderr)
        return EXIT_USAGE
    for process in recovery.ended:
        print(f"ended pid {process.pid}: {process.command}")
    for unfinished in recovery.removed:
        print(f"removed its unfinished write {unfinished}")
    print(
        f"{folder}: {len(recovery.ended)} process(es) the dead run left were ended, "
        f"{len(recovery.removed)} unfinished write(s) removed"
    )
    unlock = subprocess.run(
        [sys.executable, "-m", "snakemake", "--unlock"], cwd=folder, capture_output=True, text=True
    )
    if unlock.returncode:
        print(f"msda: snakemake --unlock failed:\n{unlock.stderr}", file=sys.stderr)
        return EXIT_USAGE
    print(f"{folder}: unlocked; run snakemake again to finish the study")
    return 0


def _finite(text: str) -> float:
    """An argument that must be a finite number."""
    import math

    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{text!r} is not a number") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"{text!r} is not a finite number")
    return value


def _percent(p: float) -> str:
    """A probability as a percentage with four significant figures."""
    return f"{100.0 * p:.4g}%"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="msda", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"msda {msda.__version__}")
    commands = parser.add_subparsers(dest="command", required=True)
    markov = commands.add_parser("markov", help="print the state-probability table")
    markov.add_argument("--config", default="config/config.yaml", help="study config (YAML)")
    markov.set_defaults(run=_markov)
    vlm = commands.add_parser("vlm", help="solve an AVL .avl file with the vortex lattice")
    vlm.add_argument("file", help="AVL geometry file (.avl)")
    vlm.add_argument("--alpha", type=_finite, required=True, help="angle of attack (deg)")
    vlm.add_argument("--beta", type=_finite, default=0.0, help="sideslip (deg, default 0)")
    vlm.add_argument(
        "--mach",
        type=_finite,
        default=None,
        help="Mach number (default: the file's; AVL itself starts its run cases at 0)",
    )
    vlm.add_argument(
        "--core",
        type=_finite,
        default=0.25,
        help="AVL's vortex core factor VRCORE between components (default 0.25, AVL's)",
    )
    vlm.set_defaults(run=_vlm)
    check = commands.add_parser("verify", help="check a results folder against its manifest")
    check.add_argument("results", help="results folder holding manifest.json")
    check.set_defaults(run=_verify)
    rescue = commands.add_parser(
        "recover",
        help="end the jobs a killed snakemake left running, remove their unfinished writes, "
        "and unlock the folder",
    )
    rescue.add_argument("folder", nargs="?", default=".", help="the study folder (default .)")
    rescue.add_argument(
        "--grace", type=_finite, default=10.0, help="seconds between SIGTERM and SIGKILL"
    )
    rescue.set_defaults(run=_recover)
    args = parser.parse_args(argv)
    try:
        return args.run(args)
    except ConfigError as e:
        print(f"msda: config error: {e}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
