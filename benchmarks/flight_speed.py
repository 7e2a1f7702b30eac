"""One 60 s flight through msda's simulator against a bare JSBSim loop of the same model.

Both start from the same trimmed climbing turn of the baseline aircraft in `results/`
(run `snakemake -c2 results/gains/baseline/N.parquet` first, or the state's gains file).
The bare loop is 60 s of ``fdm.run()`` with nothing else; msda's flight flies the study's
own gains for the state (the tune job's gains file, closed loop, as the fly job does), runs
the same steps with its autopilot system, records 20 properties at 10 Hz and checks for
departure at each record. The flight is timed inside the flight itself, from the end of its
restart from trim to its last record, so the restart (timed and printed on its own) is
neither counted nor subtracted from a separate measurement. A flight that departs before
60 s would flatter the ratio: the benchmark says so and stops. Prints both times (best of
N), their ratio (the target is at most 1.5), and the job's import cost.

    .venv/bin/python benchmarks/flight_speed.py [--repeat N] [--state S1] [--results DIR]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--state", default="N")
    parser.add_argument("--results", type=Path, default=ROOT / "results", help="a results folder")
    args = parser.parse_args()

    start = time.perf_counter()
    import pandas  # noqa: F401  (timed: a fly job imports it)

    from msda.config import load
    from msda.flight.case import open_case
    from msda.flight.gains import read_gains
    from msda.flight.restart import apply_trim
    from msda.flight.scenario import Scenario
    from msda.flight.simulate import FlightSettings
    from msda.flight.trim_result import read_trim

    imports = time.perf_counter() - start
    config, study = load(ROOT / "config" / "config.yaml")
    results = args.results
    trim_path = results / "trim" / "baseline.json"
    if not trim_path.exists():
        sys.exit("run `snakemake -c2 results/gains/baseline/N.parquet` first")
    case = open_case(
        results / "aircraft" / "baseline",
        trim_path,
        study.state_entry(config, args.state),
        Scenario.from_config(config["scenario"]),
        FlightSettings.from_config(config["flight"]),
    )
    gains_file = results / "gains" / "baseline" / f"{args.state}.parquet"
    if not gains_file.exists():
        sys.exit(f"no {gains_file}: run `snakemake -c2` on results/gains/baseline/ first")
    gains = read_gains(gains_file)
    sim, fdm, trim = case.simulator, case.simulator.fdm, read_trim(trim_path)
    steps = int(round(case.scenario.duration_s / sim.dt_s))

    # time inside the flight: from the moment its own restart (prepare) returns
    prepare, marks = sim.prepare, {}

    def timed_prepare(*a, **k):
        started = time.perf_counter()
        prepare(*a, **k)
        marks["restart_s"] = time.perf_counter() - started
        marks["flying_from"] = time.perf_counter()

    sim.prepare = timed_prepare
    bare = msda = restart = float("inf")
    for _ in range(args.repeat):
        apply_trim(fdm, trim)
        t0 = time.perf_counter()
        for _ in range(steps):
            fdm.run()
        bare = min(bare, time.perf_counter() - t0)
        flight = case.fly(gains)
        msda = min(msda, time.perf_counter() - marks["flying_from"])
        restart = min(restart, marks["restart_s"])
        if flight.departure_reason or flight.history["t_s"][-1] < case.scenario.duration_s - 1e-6:
            sys.exit(
                f"the flight ended at {flight.history['t_s'][-1]:.1f} s "
                f"({flight.departure_reason or 'stopped'}): not a 60 s flight, no ratio"
            )
    print(f"bare JSBSim loop, {steps} steps: {bare:.3f} s")
    print(
        f"msda flight (state {args.state}, the study's gains, closed loop, 10 Hz record, "
        f"departure checks; all {case.scenario.duration_s:g} s flown): {msda:.3f} s"
    )
    print(f"ratio: {msda / bare:.2f} (target <= 1.5)")
    print(f"restart from trim inside the same flights (not in the ratio): {restart:.3f} s")
    t0 = time.perf_counter()
    subprocess.run(
        [sys.executable, "-c", "import msda.flight.case, msda.flight.gains, pandas, pyarrow"],
        check=True,
    )
    cold = time.perf_counter() - t0
    print(
        f"a fly job's imports: {imports:.2f} s in this process; a fresh interpreter importing "
        f"them: {cold:.2f} s"
    )


if __name__ == "__main__":
    main()
