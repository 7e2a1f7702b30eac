"""benchmarks/compare_results.py: two results folders compared by their manifests under a
path map, as a change that renames results files is measured (CHANGELOG.md)."""

import importlib.util
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _script():
    spec = importlib.util.spec_from_file_location(
        "compare_results", ROOT / "benchmarks" / "compare_results.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _manifest(folder: Path, files: dict, config=None) -> Path:
    """A folder with a manifest of ``files`` made with ``config``, its provenance its own."""
    folder.mkdir(parents=True)
    body = {
        "files": files,
        "config": config or {},
        "git_revision": str(folder),
        "packages": {"msda": str(folder)},
        "expected": [],
        "unexpected": [],
        "seal": "",
    }
    (folder / "manifest.json").write_text(json.dumps(body))
    return folder


def test_a_renamed_file_with_its_checksum_is_equal_and_any_other_change_is_not(
    tmp_path, monkeypatch, capsys
):
    cr = _script()
    before = _manifest(tmp_path / "a", {"derivatives/x.parquet": "1", "flights/y": "2"})
    after = _manifest(tmp_path / "b", {"model_derivatives/x.parquet": "1", "flights/y": "2"})
    path_map = [("derivatives/", "model_derivatives/")]
    assert cr.compare(before, after, path_map)
    assert not cr.compare(before, after, [])
    changed = _manifest(tmp_path / "c", {"model_derivatives/x.parquet": "1", "flights/y": "3"})
    assert not cr.compare(before, changed, path_map)
    other_config = _manifest(
        tmp_path / "d", {"model_derivatives/x.parquet": "1", "flights/y": "2"}, {"k": 1}
    )
    assert not cr.compare(before, other_config, path_map)
    out = capsys.readouterr().out
    assert "differs: flights/y" in out and "fields differing: ['config']" in out
    argv = [
        "compare_results.py",
        str(before),
        str(changed),
        "--rename",
        "derivatives/=model_derivatives/",
    ]
    monkeypatch.setattr(sys, "argv", argv)
    assert cr.main() == 1
