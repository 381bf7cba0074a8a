"""No import cycle between the modules of src/gaitforge: every import is parsed, lazy ones inside functions
included, and each is resolved to the module it loads (``from pkg import mod`` to ``pkg.mod``; a name from a
package to its ``__init__``).  A cycle inside one room is one too: its two modules are one idea split in two."""

import ast
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src" / "gaitforge"


def _module_name(path: Path) -> str:
    """src/gaitforge/sim/batch.py -> 'gaitforge.sim.batch'; src/gaitforge/sim/__init__.py -> 'gaitforge.sim'."""
    parts = list(path.relative_to(SRC.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _is_module(name: str) -> bool:
    path = SRC.parent.joinpath(*name.split("."))
    return path.with_suffix(".py").is_file() or (path / "__init__.py").is_file()


def module_imports(path: Path) -> set[str]:
    """The gaitforge modules that the file at ``path`` imports, wherever in it (lazy imports too)."""
    package = _module_name(path).split(".")
    if path.name != "__init__.py":
        package = package[:-1]
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.split(".")[0] == "gaitforge"}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = ".".join(package[:len(package) - (node.level - 1)] + ([node.module] if node.module else []))
            else:
                base = node.module or ""
            if base.split(".")[0] != "gaitforge":
                continue
            for a in node.names:  # `from base import a`: the submodule base.a where there is one, else base
                out.add(f"{base}.{a.name}" if _is_module(f"{base}.{a.name}") else base)
    return out


def import_graph() -> dict[str, set[str]]:
    """Module -> the gaitforge modules it imports (itself left out)."""
    graph = {_module_name(p): module_imports(p) for p in SRC.rglob("*.py")}
    return {m: {d for d in deps if d != m and d in graph} for m, deps in graph.items()}


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The graph's strongly connected components of more than one module, each sorted, in sorted order."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found = []

    def connect(v: str) -> None:  # Tarjan's algorithm
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                connect(w)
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
            connect(v)
    return sorted(found)


def test_no_import_cycle_between_modules():
    found = cycles(import_graph())
    assert not found, "import cycles: " + "; ".join(" <-> ".join(c) for c in found)


def test_the_resolver_sees_submodules_packages_and_lazy_imports(tmp_path):
    graph = import_graph()
    assert "gaitforge.numerics" in graph["gaitforge"]  # from . import numerics as _numerics
    assert "gaitforge.report.plots" in graph["gaitforge.report.build"]  # from . import plots
    assert "gaitforge.sim.backend" in graph["gaitforge.sim.gym_env"]  # lazy, inside a function
    assert "gaitforge" in graph["gaitforge.cli"]  # from . import __version__: a name of the package


def test_cycles_finds_each_circle_once_and_only_circles():
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a", "e"}, "e": {"d"}, "f": {"a"}, "g": set()}
    assert cycles(graph) == [["a", "b", "c"], ["d", "e"]]
    assert cycles({"a": {"b"}, "b": set()}) == []
