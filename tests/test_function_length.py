"""No function in src/msda longer than a reader can hold: 100 lines, but for a listed few.

A function's length is ``end_lineno - lineno + 1`` of its ``def`` (its docstring, comments
and nested functions included; the decorators not). A nested function is measured both as
its own entry and as part of its parent, so splitting a long function into closures does
not shorten it. Each allowed function says why it stays long; a measured hot loop names
the benchmark that measures it. The list must stay honest: an entry whose function is gone
or has come down to the limit fails too, so it is removed when its function is split.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = ROOT / "src" / "msda"

#: Lines a function may span.
MAX_LINES = 100

#: ``<path relative to src/msda>:<qualified name>`` to why the function stays over the limit.
ALLOWED = {
    "tuning/refinement.py:refine_loop": "only moves here; issue 27 replaces the search",
    "tuning/search.py:pattern_search": (
        "the refinement's pattern search (26 of its lines the docstring that cites its "
        "method): only moves here; issue 27 replaces the search"
    ),
    "tuning/surrogate.py:Surrogate._fly": (
        "hot loop: the surrogate's batched flight, every per-step array hoisted out of the "
        "time-step loop for speed; measured by benchmarks/tuning_speed.py (surrogate_s)"
    ),
}


def function_lengths(package: Path = PACKAGE) -> dict[str, int]:
    """Every function and method under ``package``, nested ones included, by
    ``<path relative to package>:<qualified name>`` (``Class.method``, ``outer.inner``), to
    its length in lines."""
    lengths: dict[str, int] = {}
    for path in sorted(package.rglob("*.py")):
        where = path.relative_to(package).as_posix()

        def visit(node: ast.AST, prefix: str, where: str = where) -> None:
            for child in ast.iter_child_nodes(node):
                if isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef):
                    name = prefix + child.name
                    lengths[f"{where}:{name}"] = child.end_lineno - child.lineno + 1
                    visit(child, name + ".")
                elif isinstance(child, ast.ClassDef):
                    visit(child, prefix + child.name + ".")
                else:  # a function under an if, a try or a with is still the module's
                    visit(child, prefix)

        visit(ast.parse(path.read_text(encoding="utf-8"), filename=str(path)), "")
    return lengths


def test_no_function_over_the_limit_but_the_listed():
    long = {k: n for k, n in function_lengths().items() if n > MAX_LINES and k not in ALLOWED}
    assert not long, (
        f"functions over {MAX_LINES} lines (split them, or list one in ALLOWED with its "
        f"reason): " + ", ".join(f"{k} ({n} lines)" for k, n in sorted(long.items()))
    )


def test_every_listed_function_is_still_over_the_limit():
    lengths = function_lengths()
    gone = [k for k in ALLOWED if k not in lengths]
    short = [
        f"{k} ({lengths[k]} lines)" for k in ALLOWED if k in lengths and lengths[k] <= MAX_LINES
    ]
    assert not gone, f"ALLOWED names functions that no longer exist: {', '.join(gone)}"
    assert not short, f"ALLOWED functions now within {MAX_LINES} lines: {', '.join(short)}"


def test_every_listed_reason_names_an_existing_benchmark():
    for key, reason in ALLOWED.items():
        assert reason.strip(), f"{key}: no reason given"
        if "hot loop" in reason:
            assert re.search(r"benchmarks/\w+\.py", reason), f"{key}: names no benchmark"
        for benchmark in re.findall(r"benchmarks/\w+\.py", reason):
            assert (ROOT / benchmark).is_file(), f"{key}: {benchmark} does not exist"


def test_lengths_count_nested_functions_in_their_parent(tmp_path):
    (tmp_path / "m.py").write_text(
        "class C:\n"
        "    def method(self):\n"
        "        def inner():\n"
        "            return 1\n"
        "\n"
        "        return inner()\n"
        "if True:\n"
        "    async def guarded():\n"
        "        pass\n"
    )
    assert function_lengths(tmp_path) == {
        "m.py:C.method": 5,
        "m.py:C.method.inner": 2,
        "m.py:guarded": 2,
    }
