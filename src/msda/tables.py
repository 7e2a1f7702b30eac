"""Results files written atomically and read with errors that name the file.

Every file a job writes is first written beside its target and then renamed onto it, so a
reader never sees a half-written file under the final name, whatever kills the writer.
Parquet tables carry key-value metadata under ``msda``: what the table is (geometry, state,
metrics, gains), never when, where or how fast it was made (timings and batch-job ids go to
the job's log, `msda.timings`), so that the same config gives byte-identical files.

A reader that cannot use an upstream file raises `TableError`, naming the file and what is
wrong with it: missing (deleted after the workflow planned the job, by hand or by another
run), unreadable (corrupt, truncated, not the file format), or not the file expected there
(columns missing, values not finite).
"""

from __future__ import annotations

import json
import math
import os
import re
from collections.abc import Sequence
from pathlib import Path


class TableError(ValueError):
    """An upstream results file that cannot be used; the message names the file, the cause
    and what to do."""


def missing(path: str | Path) -> TableError:
    """The error for an upstream file that is not there."""
    return TableError(
        f"{path}: missing: it was there when snakemake planned this job and has been deleted "
        "since (by hand, or by another run in this folder); rerun snakemake to rebuild it"
    )


def unusable(path: str | Path, problem: str) -> TableError:
    """The error for an upstream file that is there but cannot be used."""
    return TableError(f"{path}: {problem}; delete it and rerun snakemake to rebuild it")


def temporary_path(path: str | Path, pid: int | None = None) -> Path:
    """Where process ``pid`` (this one by default) writes ``path`` before renaming it onto
    ``path``: beside it, hidden, named by the writer, so two writers never share one."""
    path = Path(path)
    return path.with_name(f".{path.name}.{os.getpid() if pid is None else pid}.tmp")


#: `temporary_path`'s names, the writer's pid captured
_TEMPORARY = re.compile(r"\..+\.(\d+)\.tmp")


def temporary_files(folder: str | Path) -> dict[Path, int]:
    """Every temporary file (`temporary_path`) under ``folder``, with its writer's pid: a
    writer ended by a signal mid-write does not remove its own."""
    found = {}
    for path in sorted(Path(folder).rglob(".*.tmp")):
        match = _TEMPORARY.fullmatch(path.name)
        if match:
            found[path] = int(match.group(1))
    return found


def write_text(text: str, path: str | Path) -> Path:
    """Write ``text`` to ``path`` atomically (its folder created if missing); return it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = temporary_path(path)
    try:
        tmp.write_text(text)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)
    return path


def write_table(df, path: str | Path, metadata: dict | None = None) -> None:
    """Write a DataFrame to Parquet atomically.

    Parameters
    ----------
    df : pandas.DataFrame
    path : str or Path
        Target file; its folder is created if missing.
    metadata : dict, optional
        JSON-serialisable values stored under ``msda`` in the file's key-value metadata
        (keys sorted, so equal metadata gives equal bytes).
    """
    import pyarrow as pa

    _write(pa.Table.from_pandas(df, preserve_index=False), path, metadata)


def write_columns(columns, path: str | Path, metadata: dict | None = None) -> None:
    """`write_table` of a mapping of column name to values (arrays or lists, in order),
    without pandas: the tune and fly jobs, which write only such tables, then need not
    import it (half a second of each job's start)."""
    import pyarrow as pa

    arrays = {k: v if hasattr(v, "dtype") else list(v) for k, v in columns.items()}
    _write(pa.table(arrays), path, metadata)


def write_rows(rows: list[dict], path: str | Path, metadata: dict | None = None) -> None:
    """`write_columns` of records (dicts with the same keys, in column order)."""
    write_columns({name: [row[name] for row in rows] for name in rows[0]}, path, metadata)


def _write(table, path: str | Path, metadata: dict | None) -> None:
    import pyarrow.parquet as pq

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if metadata:
        merged = dict(table.schema.metadata or {})
        merged[b"msda"] = json.dumps(metadata, sort_keys=True).encode()
        table = table.replace_schema_metadata(merged)
    tmp = temporary_path(path)
    try:
        pq.write_table(table, tmp)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def read_table(path: str | Path, columns: Sequence[str] = (), finite: Sequence[str] = ()):
    """A Parquet table as a DataFrame.

    Parameters
    ----------
    path : str or Path
    columns : sequence of str
        Columns the caller needs; a table without one of them is not the table expected.
    finite : sequence of str
        Columns whose every value must be a finite number.

    Raises
    ------
    TableError
        Naming the file, if it is missing, truncated or not Parquet (pyarrow's own message
        names neither the file nor what to do), lacks a needed column or holds a non-finite
        value where a finite one is needed.
    """

    return _read(path, columns, finite).to_pandas()


def read_rows(path: str | Path, columns: Sequence[str] = (), finite: Sequence[str] = ()):
    """`read_table` as records (a list of dicts), without pandas: the tune and fly jobs, which
    read only such tables, then need not import it (half a second of each job's start)."""
    return _read(path, columns, finite).to_pylist()


def read_columns(path: str | Path, columns: Sequence[str] = (), finite: Sequence[str] = ()):
    """`read_table` as a mapping of column name to a list of values, without pandas."""
    return _read(path, columns, finite).to_pydict()


def _read(path: str | Path, columns: Sequence[str], finite: Sequence[str]):
    """The pyarrow table of ``path``, checked as `read_table` says."""
    import pyarrow.parquet as pq

    path = Path(path)
    if not path.exists():
        raise missing(path)
    try:
        table = pq.read_table(path)
    except Exception as e:  # pyarrow raises several types, none naming the file
        raise unusable(
            path, f"cannot read this table ({type(e).__name__}: {e}); it is corrupt or truncated"
        ) from None
    absent = [c for c in (*columns, *finite) if c not in table.column_names]
    if absent:
        raise unusable(
            path,
            f"not the table expected here: column(s) {', '.join(absent)} missing (it has "
            f"{', '.join(table.column_names) or 'none'})",
        )
    for column in finite:
        if not all(_is_finite(v) for v in table.column(column).to_pylist()):
            raise unusable(path, f"column {column} holds values that are not finite numbers")
    return table


def _is_finite(value) -> bool:
    try:
        return math.isfinite(float(value))
    except (TypeError, ValueError):
        return False


def read_metadata(path: str | Path) -> dict:
    """The ``msda`` metadata of a table written by `write_table` (empty if none).

    Raises
    ------
    TableError
        Naming the file, if it is missing or not Parquet.
    """
    import pyarrow.parquet as pq

    path = Path(path)
    if not path.exists():
        raise missing(path)
    try:
        raw = pq.read_schema(path).metadata or {}
        return json.loads(raw[b"msda"]) if b"msda" in raw else {}
    except Exception as e:  # pyarrow and json raise several types
        raise unusable(
            path, f"cannot read this table's metadata ({type(e).__name__}: {e})"
        ) from None
