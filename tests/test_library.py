"""The library front end (msda.api) and its worked example in docs/library.md.

References: the example must print what docs/library.md shows below it (a doctest), and a
flight flown through the front end must be the workflow's flight of the same case, bit for
bit: the baseline fixture builds the aircraft as rule flight_model does and opens the case as
rule fly does; the stored-case block is checked against the flight rule fly stored.
"""

import importlib.metadata
import re
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
from conftest import ROOT, open_study_case, write_config

import msda
from msda.config import ConfigError

LIBRARY = ROOT / "docs" / "library.md"


def example(first_line: str) -> tuple[str, str | None]:
    """The ``python`` block of docs/library.md that starts with ``first_line``, and the
    ``text`` block right after it (what it prints), if any."""
    blocks = re.findall(r"```(python|text)\n(.*?)```", LIBRARY.read_text(), flags=re.S)
    for i, (kind, code) in enumerate(blocks):
        if kind == "python" and code.startswith(first_line):
            after = blocks[i + 1] if i + 1 < len(blocks) else None
            return code, after[1] if after and after[0] == "text" else None
    raise AssertionError(f"docs/library.md has no python block starting {first_line!r}")


def test_version_is_the_installed_package_metadata():
    assert msda.__version__ == importlib.metadata.version("msda")
    run = subprocess.run(
        [sys.executable, "-m", "msda.cli", "--version"], capture_output=True, text=True
    )
    assert run.returncode == 0
    assert run.stdout.strip() == f"msda {msda.__version__}"


def test_import_msda_is_cheap():
    """``import msda`` loads none of the heavy dependencies; the front end does, on use."""
    heavy = ("numpy", "pandas", "scipy", "jsbsim", "snakemake", "yaml", "msda.api")
    code = (
        "import sys, msda; print(sorted(m for m in sys.modules if m.split('.')[0] in "
        f"{heavy!r} or m in {heavy!r}))"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.stdout.strip() == "[]", run.stdout + run.stderr
    assert callable(msda.fly) and "fly" in dir(msda)
    with pytest.raises(AttributeError, match="no attribute 'flies'"):
        msda.flies  # noqa: B018 (the attribute access is the test)


def test_a_fly_job_imports_neither_scipy_nor_the_aircraft_writer():
    """The fly job's own imports (read from its script) leave out SciPy and the modules
    that write the aircraft (lattice, sideslip model): a fly job is one 0.12 s flight, and
    with them its imports took 0.55 s, without them 0.11 s (the same lines, timed in a fresh
    interpreter)."""
    script = (ROOT / "workflow" / "scripts" / "fly.py").read_text()
    imports = [line for line in script.splitlines() if line.startswith(("from msda", "import "))]
    assert any("msda.flight.case" in line for line in imports)
    heavy = ("scipy", "msda.aircraft.jsbsim_model", "msda.aircraft.vlm", "msda.aircraft.sideslip")
    code = "\n".join(
        [*imports, "import sys", f"print(sorted(m for m in {heavy!r} if m in sys.modules))"]
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert run.stdout.strip() == "[]", run.stdout


def test_example_from_the_config(config, baseline, tmp_path, monkeypatch, capsys):
    code, printed = example("# from the config")
    write_config(config, tmp_path / "config")
    monkeypatch.chdir(tmp_path)
    namespace: dict = {}
    exec(compile(code, str(LIBRARY), "exec"), namespace)
    assert capsys.readouterr().out == printed
    # the front end's flight is the workflow's flight of the case, to the last bit
    case = open_study_case(config, baseline, "S1")
    assert namespace["history"].equals(pd.DataFrame(case.fly(namespace["gains"]).history))
    assert (tmp_path / "work" / "aircraft" / "baseline" / "trim.xml").is_file()


@pytest.mark.slow
def test_example_of_a_stored_case(small_study, monkeypatch, capsys):
    code, _ = example("# a stored case")
    monkeypatch.chdir(small_study)
    namespace: dict = {}
    exec(compile(code, str(LIBRARY), "exec"), namespace)  # asserts equality with the store
    summary = pd.read_parquet(small_study / "results/flights/wing_span_low/S4.summary.parquet")
    assert float(capsys.readouterr().out) == pytest.approx(summary["ps_fpm"].iloc[0], abs=1e-9)


def test_errors_name_what_is_missing(base_config, tmp_path):
    config = msda.load_config(write_config(base_config, tmp_path / "config"))
    with pytest.raises(ConfigError, match="unknown state 'S9'; states: N, S1"):
        msda.open_case(config, msda.api.Aircraft("baseline", tmp_path, tmp_path), "S9")
    with pytest.raises(ConfigError, match="unknown geometry id 'wing_spam_low'"):
        msda.analyse(config, "wing_spam_low")
    with pytest.raises(FileNotFoundError, match=r"aircraft/baseline: not found"):
        msda.stored_aircraft(tmp_path / "results", "baseline")
    with pytest.raises(FileNotFoundError, match=r"gains/baseline/S4\.parquet: not found"):
        msda.stored_gains(tmp_path / "results", "baseline", "S4")
    with pytest.raises(ConfigError, match="cannot read config file"):
        msda.load_config(Path(tmp_path / "nowhere.yaml"))
