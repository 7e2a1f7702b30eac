"""The package's layout: its import graph, built from the source, has no cycle and points only
down the documented layer order (docs/developing.md#the-packages-and-their-layers), and no
two modules share a name.

Every import counts, those under ``TYPE_CHECKING`` and inside functions included: a cycle
hidden in a function is still a cycle a reader must hold.
"""

import ast
import re
from collections import defaultdict
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src"
PACKAGE = SRC / "msda"

#: The layers from the bottom up, as the DAG runs; a module may import its own layer or one
#: below. Each entry is a package (every module in it) or a single module.
LAYERS = (
    ("base", ("msda.units", "msda.tables", "msda.joblog", "msda.timings")),
    ("aircraft", ("msda.aircraft",)),
    ("flight", ("msda.flight",)),
    ("linear", ("msda.linear",)),
    ("tuning", ("msda.tuning",)),
    ("qualities", ("msda.qualities",)),
    ("comparison", ("msda.comparison",)),
    ("reliability", ("msda.reliability",)),
    ("settings", ("msda.plausibility", "msda.config", "msda.variants")),
    ("report", ("msda.report",)),
    ("front", ("msda.run", "msda.api", "msda.cli", "msda")),
)


def module_name(path: Path) -> str:
    parts = path.relative_to(SRC).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def modules() -> dict[str, Path]:
    return {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def imported(path: Path, name: str, known: set[str]) -> set[str]:
    """The msda modules ``path`` (module ``name``) imports, anywhere in its source."""
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*anchor, *([base] if base else [])])
            # `from pkg import mod` imports the module, `from mod import name` the module
            targets = [
                f"{base}.{a.name}" if f"{base}.{a.name}" in known else base for a in node.names
            ]
        else:
            continue
        found.update(t for t in targets if t in known)
    found.discard(name)
    return found


def import_graph() -> dict[str, set[str]]:
    mods = modules()
    return {name: imported(path, name, set(mods)) for name, path in mods.items()}


def layer_of(name: str) -> int:
    """The index in `LAYERS` of a module: its own entry, else its package's."""
    best = None
    for index, (_, entries) in enumerate(LAYERS):
        for entry in entries:
            within = name == entry or name.startswith(entry + ".")
            if within and (best is None or len(entry) > len(best[1])):
                best = (index, entry)
    if best is None:
        raise AssertionError(f"{name} is in no layer of LAYERS: add it where the data flow puts it")
    return best[0]


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """Every strongly connected component of more than one module (Tarjan)."""
    index, low, on_stack, stack, found = {}, {}, set(), [], []

    def visit(v):
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def test_the_import_graph_has_no_cycle():
    assert cycles(import_graph()) == []


def test_imports_point_down_the_layers():
    against = [
        f"{name} ({LAYERS[layer_of(name)][0]}) imports {dep} ({LAYERS[layer_of(dep)][0]})"
        for name, deps in import_graph().items()
        for dep in sorted(deps)
        if layer_of(dep) > layer_of(name)
    ]
    assert against == []


def test_no_two_modules_or_packages_share_a_name():
    by_name = defaultdict(list)
    for name in modules():
        by_name[name.rpartition(".")[2]].append(name)
    assert {k: v for k, v in by_name.items() if len(v) > 1 and k != "__init__"} == {}


def test_the_checks_find_what_they_look_for(tmp_path):
    """A cycle, an import up the layers and a module in no layer are each found."""
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}
    assert cycles(graph) == [["a", "b", "c"]]
    assert layer_of("msda.tuning.refinement") > layer_of("msda.flight.simulate")
    with pytest.raises(AssertionError, match="in no layer"):
        layer_of("elsewhere.module")
    source = tmp_path / "src" / "msda" / "flight" / "x.py"
    source.parent.mkdir(parents=True)
    source.write_text(
        "from typing import TYPE_CHECKING\n"
        "if TYPE_CHECKING:\n    from msda.tuning import refinement\n"
        "def f():\n    from . import y\n"
    )
    known = {"msda.tuning.refinement", "msda.flight.y", "msda.flight.x"}
    assert imported(source, "msda.flight.x", known) == {"msda.tuning.refinement", "msda.flight.y"}


def test_developing_lists_the_layers_in_this_order():
    """docs/developing.md's layer list is this test's, in the same order."""
    text = (ROOT / "docs" / "developing.md").read_text()
    section = text.split("## The packages and their layers", 1)[1].split("\n## ", 1)[0]
    listed = re.findall(r"^\d+\. \*\*(\w+)\*\*", section, re.M)
    assert listed == [name for name, _ in LAYERS]
