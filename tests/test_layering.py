"""The packages' import layering: every import of every module under src/gaitforge, parsed (lazy ones inside
functions too), points down the layers or sideways into the neutral modules, never back up; no cycles."""

import ast
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src" / "gaitforge"

#: What each room may import from gaitforge (besides itself and the neutral modules).  DESIGN.md's rooms.
ALLOWED = {
    "body": set(),
    "evolve": set(),
    "world": {"body"},
    "task": {"body"},
    "sim": {"body", "task", "world", "render"},  # sim.episodes: the one episode loop, below the trainer and analysis
    "learn": set(),
    "render": {"body", "world"},
    # what draws or takes a creature out: stills, video, the episode's poses as glTF, the policy as ONNX, the replay
    "media": {"body", "learn", "render", "sim", "task", "world"},
    "run": {"body", "evolve", "learn", "sim", "task", "world"},
    # what a trained policy does: eval, gait, many bodies, a MAP-Elites archive; runs read with run.store.RunData
    "analysis": {"body", "run", "sim", "task", "world"},
    "report": {"analysis", "body", "media", "render", "run", "sweep"},  # report DIR of a sweep: its summary
    "studies": {"analysis", "body", "learn", "media", "render", "report", "run"},
    # many runs on Ray: each an ordinary gaitforge train of a resolved run config
    "sweep": {"run"},
    # the command line: it composes everything
    "bench": {"body", "run", "sim", "task", "world"},
    "commands": {"analysis", "bench", "report", "run", "studies", "sweep"},
    "cli": {"body", "commands", "export_cli", "world"},
    "export_cli": {"analysis", "body", "media", "run", "task", "world"},  # gaitforge export
    # gym.make's factory: an env from a preset or a run directory
    "envs": {"body", "run", "sim"},
}
#: Imported by anyone, importing no other part of gaitforge but errors and numerics (the standard library's only;
#: mutation: numpy too, the log-normal mutation that body's genomes and evolve's GA share).
NEUTRAL = {"errors", "config", "numerics", "mutation", "__init__"}


def _room(module: str) -> str:
    """'gaitforge.body.genome' -> 'body'; 'gaitforge.errors' -> 'errors'; 'gaitforge' -> '__init__'."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def _imports(path: Path) -> set[str]:
    """gaitforge modules that ``path`` imports, as absolute names."""
    here = list(path.relative_to(SRC.parent).parts[:-1])  # the module's package, e.g. ['gaitforge', 'sim']
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.split(".")[0] == "gaitforge"}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = here[:len(here) - (node.level - 1)]
                name = ".".join(base + ([node.module] if node.module else []))
                if not node.module:  # from . import x: x is a module of the package, or a name in its __init__
                    pkg = SRC.parent.joinpath(*name.split("."))
                    out |= {f"{name}.{a.name}" if (pkg / f"{a.name}.py").exists() or (pkg / a.name).is_dir()
                            else name for a in node.names}
                    continue
            else:
                name = node.module or ""
            if name.split(".")[0] == "gaitforge":
                out.add(name)
    return out


def _graph() -> dict[str, set[str]]:
    rooms: dict[str, set[str]] = {}
    for path in SRC.rglob("*.py"):
        room = _room(".".join(path.relative_to(SRC.parent).with_suffix("").parts))
        rooms.setdefault(room, set()).update(_room(m) for m in _imports(path))
    return {r: deps - {r} for r, deps in rooms.items()}


def test_every_room_imports_only_what_it_may():
    graph = _graph()
    assert set(graph) == set(ALLOWED) | NEUTRAL, sorted(set(graph) ^ (set(ALLOWED) | NEUTRAL))
    for room in NEUTRAL:
        assert graph[room] <= {"errors", "numerics"}, (room, graph[room])
    assert graph["numerics"] == set()
    bad = {r: sorted(deps - ALLOWED[r] - NEUTRAL) for r, deps in graph.items() if r in ALLOWED}
    assert not any(bad.values()), {r: d for r, d in bad.items() if d}


def test_no_cycle_between_rooms():
    graph = _graph()
    state: dict[str, int] = {}

    def visit(r: str, path: list[str]) -> None:
        state[r] = 1
        for d in graph.get(r, ()):
            assert state.get(d) != 1, " -> ".join(path + [d])
            if d not in state:
                visit(d, path + [d])
        state[r] = 2

    for r in graph:
        if r not in state:
            visit(r, [r])


def test_the_parser_sees_relative_and_lazy_imports():
    deps = _imports(SRC / "sim" / "gym_env.py")
    assert {"gaitforge.render", "gaitforge.task.base", "gaitforge.sim.backend"} <= deps  # lazy, ..pkg, .
    assert "gaitforge.report.plots" in _imports(SRC / "report" / "build.py")  # from . import plots
    assert "gaitforge" in _imports(SRC / "cli.py")  # from . import __version__
