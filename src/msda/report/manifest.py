"""The results folder's manifest: what made it, what it must hold, and a checksum of every
file in it and of every file it was made from in another folder.

Every folder the workflow writes has its own manifest: the main model's ``results/``, each
model variant's ``results/variants/<name>/`` and the variants' comparison,
``results/variants/`` (docs/method.md#model-variants). ``manifest.json`` holds

- ``expected``: every output the workflow makes in the folder for this config (each rule's
  outputs over its geometries and states; a folder output ends in ``/``), whether or not it
  is there;
- ``files``: the SHA-256 of every file under the folder except the run's diagnostics
  (``logs/``, ``benchmarks/``), the HTML report (written after the manifest, by
  ``snakemake --report``), the manifest itself and the folders written by other jobs at the
  same time (``excluded``: the main model's ``variants/``, the comparison's variant folders);
- ``reads``: the SHA-256 of every file the folder's jobs read from another folder (a
  variant's from ``results/``, by its path there), and ``reads_from``, where that folder is
  relative to this one (``../..`` for a variant);
- ``unexpected``: files listed that this config does not make (left from another config);
- ``config``, and the provenance ``git_revision`` and ``packages`` (the versions);
- ``seal``: the SHA-256 of all of the above, so that an edit to the manifest (its config,
  its revision, its file list) is found.

`verify` checks one folder against its manifest without following symbolic links: a file
that changed, an expected or listed file that is absent, a file not listed, a symbolic
link, a file read from another folder that changed or is absent, or a manifest whose seal
does not match are each a mismatch. `verify_study` checks the main model's folder and every
variant's and the comparison's folder its config names. A manifest that cannot be read as
one raises `ManifestError`.
"""

from __future__ import annotations

import hashlib
import json
import os
import posixpath
import stat
import subprocess
from pathlib import Path, PurePosixPath

MANIFEST = "manifest.json"
#: Top-level entries of the results folder the manifest does not cover (see module docstring).
EXCLUDED = ("logs", "benchmarks", MANIFEST, "report.html")
#: Fields that say who made the folder, not what it holds: they differ between machines
#: and checkouts for the same results (config/README.md, README "Handing the results").
PROVENANCE = ("git_revision", "packages")
#: The manifest's fields and their JSON types.
FIELDS = {
    "git_revision": str,
    "packages": dict,
    "config": dict,
    "expected": list,
    "files": dict,
    "unexpected": list,
    "seal": str,
}
#: Fields a manifest written before model variants lacks, and the value that means "none".
OPTIONAL_FIELDS = {"reads": {}, "reads_from": ".", "excluded": []}
#: The main model's folder of model variants (docs/method.md#model-variants), written while
#: the main model's manifest is: its own manifests cover it.
VARIANTS = "variants"
PACKAGES = (
    "msda",
    "jsbsim",
    "numpy",
    "scipy",
    "pandas",
    "pyarrow",
    "control",
    "matplotlib",
    "snakemake",
)


class ManifestError(ValueError):
    """A manifest that is not one: not JSON, not an object, a field missing or mistyped,
    or a path that leaves the folder."""


def sha256(path: Path) -> str:
    digest = hashlib.sha256()
    with path.open("rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            digest.update(block)
    return digest.hexdigest()


def scan(results: Path, excluded=()) -> tuple[list[str], list[str]]:
    """The covered regular files (sorted, relative, ``/``-separated) and the symbolic links
    found under ``results``, without following any link; the top-level entries of
    `EXCLUDED` and ``excluded`` are not covered."""
    results = Path(results)
    top = {*EXCLUDED, *excluded}
    files, links = [], []
    for folder, dirs, names in os.walk(results, followlinks=False):
        rel = Path(folder).relative_to(results)
        if rel == Path("."):
            dirs[:] = [d for d in dirs if d not in top]
            names = [n for n in names if n not in top]
        for name in [*dirs, *names]:
            path = Path(folder) / name
            mode = path.lstat().st_mode
            if stat.S_ISLNK(mode):
                links.append((rel / name).as_posix())
            elif stat.S_ISREG(mode):
                files.append((rel / name).as_posix())
        dirs[:] = [d for d in dirs if not (Path(folder) / d).is_symlink()]
    return sorted(files), sorted(links)


def covered_files(results: Path) -> list[Path]:
    """Every file under ``results`` the manifest covers, sorted, relative to it."""
    return [Path(p) for p in scan(results)[0]]


def git_revision(repository: Path) -> str:
    """``HEAD``'s commit, ``+dirty`` if tracked files differ from it; ``unknown`` outside git."""

    def git(*args):
        return subprocess.run(
            ["git", "-C", str(repository), *args], capture_output=True, text=True, check=True
        ).stdout.strip()

    try:
        revision = git("rev-parse", "HEAD")
        return revision + ("+dirty" if git("status", "--porcelain", "--untracked-files=no") else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def package_versions() -> dict[str, str]:
    from importlib.metadata import PackageNotFoundError, version

    versions = {}
    for name in PACKAGES:
        try:
            versions[name] = version(name)
        except PackageNotFoundError:
            versions[name] = "not installed"
    return versions


def seal(manifest: dict) -> str:
    """The SHA-256 of every field but the seal, as canonical JSON."""
    body = {k: v for k, v in manifest.items() if k != "seal"}
    return hashlib.sha256(json.dumps(body, sort_keys=True).encode()).hexdigest()


def _is_made_by(path: str, expected: list[str]) -> bool:
    return any(path == e or (e.endswith("/") and path.startswith(e)) for e in expected)


def _read_files(base: Path, reads) -> dict[str, str]:
    """The checksums of the files ``reads`` names under ``base`` (a folder: every file in
    it), by their paths relative to ``base``."""
    out = {}
    for entry in reads:
        path = base / entry
        if path.is_dir():
            for inner in scan(path)[0]:
                out[f"{entry.rstrip('/')}/{inner}"] = sha256(path / inner)
        else:
            out[entry] = sha256(path)
    return dict(sorted(out.items()))


def write_manifest(
    results: Path,
    config: dict,
    repository: Path,
    expected: list[str],
    reads=(),
    reads_root: Path | None = None,
    excluded=(),
) -> Path:
    """Write ``results/manifest.json``; returns its path.

    Parameters
    ----------
    expected : list of str
        Every output the workflow makes for ``config`` in ``results``, relative to it
        (folders end in ``/``).
    reads : list of str
        The files (or folders) the folder's jobs read from the folder ``reads_root``,
        relative to it (a variant's: from the main model's ``results/``).
    excluded : list of str
        Top-level entries of ``results`` that other jobs write (and manifests cover).

    Raises
    ------
    FileNotFoundError
        If an expected output or a file read is absent (the workflow makes the manifest
        last, so this is a bug in the rules, not a user error).
    """
    results = Path(results)
    files, links = scan(results, excluded)
    absent = [e for e in expected if not (results / e).exists()]
    base = Path(reads_root) if reads_root is not None else results
    absent += [f"{base}/{r}" for r in reads if not (base / r).exists()]
    if absent or links:
        raise FileNotFoundError(f"{results}: expected outputs absent {absent}, links {links}")
    manifest = {
        "git_revision": git_revision(repository),
        "packages": package_versions(),
        "config": config,
        "expected": sorted(expected),
        "files": {p: sha256(results / p) for p in files},
        "unexpected": [p for p in files if not _is_made_by(p, expected)],
        "reads": _read_files(base, reads),
        "reads_from": Path(os.path.relpath(base, results)).as_posix(),
        "excluded": sorted(excluded),
    }
    manifest["seal"] = seal(manifest)
    from msda.tables import write_text

    return write_text(json.dumps(manifest, indent=1, sort_keys=True) + "\n", results / MANIFEST)


def read_manifest(results: Path) -> dict:
    """The manifest of ``results``, checked to be one.

    Raises
    ------
    FileNotFoundError
        If the folder or its manifest does not exist.
    ManifestError
        If the manifest is not JSON, not an object, lacks a field or has one of the wrong
        type, or lists a path that is absolute or leaves the folder.
    """
    results = Path(results)
    path = results / MANIFEST
    if not results.is_dir():
        raise FileNotFoundError(f"{results}: not a folder")
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no manifest (is {results} a msda results folder?)")
    try:
        manifest = json.loads(path.read_bytes().decode("utf-8"))
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        raise ManifestError(f"{path}: not a manifest: not JSON text ({e})") from None
    if not isinstance(manifest, dict):
        raise ManifestError(
            f"{path}: not a manifest: a JSON {type(manifest).__name__}, not an object"
        )
    absent = [k for k in FIELDS if k not in manifest]
    if absent:
        raise ManifestError(f"{path}: not a manifest: field(s) {', '.join(absent)} missing")
    for key, kind in FIELDS.items():
        if not isinstance(manifest[key], kind):
            raise ManifestError(f"{path}: field {key} must be a JSON {kind.__name__}")
    for key, default in OPTIONAL_FIELDS.items():
        manifest.setdefault(key, default)
        if not isinstance(manifest[key], type(default)):
            raise ManifestError(f"{path}: field {key} must be a JSON {type(default).__name__}")
    up = PurePosixPath(manifest["reads_from"]).parts
    if any(part != ".." for part in up) and manifest["reads_from"] != ".":
        raise ManifestError(f"{path}: reads_from {manifest['reads_from']!r} must be . or ../..")
    listed = [*manifest["files"], *manifest["expected"], *manifest["reads"], *manifest["excluded"]]
    for entry in listed:
        parts = PurePosixPath(str(entry)).parts
        if not isinstance(entry, str) or not parts or parts[0] == "/" or ".." in parts:
            raise ManifestError(f"{path}: lists {entry!r}, which is not a path inside the folder")
    for key in ("files", "reads"):
        if not all(isinstance(v, str) for v in manifest[key].values()):
            raise ManifestError(f"{path}: every checksum in {key} must be a string")
    return manifest


def verify(results: Path) -> dict[str, list[str]]:
    """Compare one folder with its manifest.

    Returns
    -------
    dict
        Sorted lists of paths: ``changed`` (content differs, or the manifest's own seal),
        ``missing`` (expected or listed, and absent), ``unlisted`` (present, covered, not
        listed), ``symlinks`` (symbolic links, never followed), and ``unexpected`` (listed
        files this config does not make: a note, not a mismatch). A file read from another
        folder is named by its path from this one (``../../aero/...``) in ``changed``,
        ``missing`` or ``symlinks``. All but ``unexpected`` empty for a faithful copy.

    Raises
    ------
    FileNotFoundError
        If the folder has no manifest.
    ManifestError
        If the manifest is not one (`read_manifest`).
    """
    results = Path(results)
    manifest = read_manifest(results)
    listed = manifest["files"]
    present, links = scan(results, manifest["excluded"])
    present_set = set(present)
    changed = [p for p in listed if p in present_set and sha256(results / p) != listed[p]]
    if seal(manifest) != manifest["seal"]:
        changed.append(f"{MANIFEST} (its config, revision or file list was edited after the "
                       "workflow wrote it: the seal does not match)")  # fmt: skip
    missing = {p for p in listed if p not in present_set}
    for entry in manifest["expected"]:
        if entry.endswith("/"):
            if not any(p.startswith(entry) for p in present_set):
                missing.add(entry)
        elif entry not in present_set:
            missing.add(entry)
    base = manifest["reads_from"]
    for entry, digest in manifest["reads"].items():
        path, shown = results / base / entry, posixpath.join(base, entry)
        if any((results / base / p).is_symlink() for p in _prefixes(entry)):
            links.append(shown)
        elif not path.is_file():
            missing.add(shown)
        elif sha256(path) != digest:
            changed.append(shown)
    return {
        "changed": sorted(changed),
        "missing": sorted(missing),
        "unlisted": sorted(present_set - set(listed)),
        "symlinks": sorted(links),
        "unexpected": sorted(manifest["unexpected"]),
    }


def _prefixes(entry: str) -> list[str]:
    """``a``, ``a/b``, ``a/b/c`` of ``a/b/c``: where a link would redirect a read path."""
    parts = PurePosixPath(entry).parts
    return [posixpath.join(*parts[: k + 1]) for k in range(len(parts))]


def study_folders(results: Path) -> list[str]:
    """The folders of a study that have manifests of their own, relative to ``results``: the
    main model's (``.``) and, where its config names model variants, the comparison's
    (``variants``) and each variant's (``variants/<name>``).

    Raises
    ------
    FileNotFoundError, ManifestError
        As `read_manifest`, for ``results`` itself.
    """
    manifest = read_manifest(results)
    names = (
        list(manifest["config"].get("variants") or {}) if VARIANTS in manifest["excluded"] else []
    )
    return ["."] + ([VARIANTS] + [f"{VARIANTS}/{n}" for n in names] if names else [])


def verify_study(results: Path) -> dict[str, list[str]]:
    """`verify` of a results folder and, if it is a main model's, of every folder of the
    model variants its config names (each variant's, ``variants/<name>/``, and the
    comparison's, ``variants/``), every path relative to ``results``. A variant's folder
    without a manifest is ``missing``; a file a variant read from ``results/`` that changed
    says which folder read it.

    Raises
    ------
    FileNotFoundError, ManifestError
        As `verify`, for ``results`` itself.
    """
    results = Path(results)
    found = verify(results)
    for folder in study_folders(results)[1:]:
        if not (results / folder / MANIFEST).is_file():
            found["missing"].append(f"{folder}/{MANIFEST}")
            continue
        for kind, paths in verify(results / folder).items():
            for p in paths:
                inside = posixpath.normpath(posixpath.join(folder, p))
                read = p.startswith("..")  # a file read from another folder
                found[kind].append(f"{inside} (read by {folder}/)" if read else inside)
    return {kind: sorted(paths) for kind, paths in found.items()}


#: The kinds of `verify` finding that make a folder fail.
MISMATCHES = ("changed", "missing", "unlisted", "symlinks")
