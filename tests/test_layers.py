"""The layers of vsoil and the one direction of their imports (docs/design.md).

physics (flat modules, numpy/scipy only) <- io <- study <- paper <- plots, cli

* every physics module imports, in a fresh interpreter, without pulling in yaml, xarray,
  netCDF4, matplotlib, rerun, snakemake, jsonschema or any vsoil sub-package;
* no module imports a layer above its own (checked on the source, lazy imports included);
* the import graph of all of ``vsoil`` has no cycle (issue 18): an edge for every import in a
  module's source, lazy ones inside functions included, relative imports resolved and
  ``from pkg import sub`` taken as the submodule ``pkg.sub``.
"""

from __future__ import annotations

import ast
import json
import subprocess
import sys

import pytest

from tests.conftest import ROOT

PACKAGE = ROOT / "vsoil"
#: Rank of each layer; a module may import only its own rank or lower.
LAYERS = {"physics": 0, "io": 1, "study": 2, "paper": 3, "plots": 4, "cli": 4, "__main__": 4}
FORBIDDEN_IN_PHYSICS = ("yaml", "xarray", "netCDF4", "matplotlib", "rerun", "snakemake", "jsonschema",
                        "vsoil.io", "vsoil.study", "vsoil.paper", "vsoil.plots", "vsoil.cli")


def _module_name(path):
    rel = path.relative_to(ROOT).with_suffix("")
    parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
    return ".".join(parts)


def _layer(module):
    parts = module.split(".")
    if len(parts) == 1:
        return "physics"  # the package itself: __version__ only
    return parts[1] if parts[1] in LAYERS else "physics"


MODULES = sorted(_module_name(p) for p in PACKAGE.rglob("*.py"))
PHYSICS = [m for m in MODULES if _layer(m) == "physics" and m != "vsoil"]


def _import_statements(module):
    """``(imported module, imported names)`` of every import statement of ``module``'s source
    (lazy imports included; relative imports resolved; ``import a.b`` as ``("a.b", [])``)."""
    path = ROOT.joinpath(*module.split("."))
    path = path / "__init__.py" if path.is_dir() else path.with_suffix(".py")
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield a.name, []
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = ".".join(base[: len(base) - node.level + 1])
                mod = f"{base}.{node.module}" if node.module else base
            else:
                mod = node.module
            yield mod, [a.name for a in node.names]


def _imports(module):
    """Every dotted name ``module`` imports: the modules and ``module.name`` of each imported name."""
    out = set()
    for mod, names in _import_statements(module):
        out.add(mod)
        out.update(f"{mod}.{n}" for n in names)
    return out


def test_there_are_physics_modules():
    assert {"vsoil.ground.soil", "vsoil.ground.halfspace", "vsoil.interaction.linear", "vsoil.interaction.nonlinear",
            "vsoil.ground.farfield", "vsoil.checks"} <= set(PHYSICS)


@pytest.mark.parametrize("module", MODULES)
def test_imports_point_down(module):
    rank = LAYERS[_layer(module)]
    upward = sorted(name for name in _imports(module)
                    if name.startswith("vsoil.") and name in MODULES and LAYERS[_layer(name)] > rank)
    assert not upward, f"{module} ({_layer(module)}) imports a layer above it: {upward}"


def test_physics_modules_import_pure_in_a_fresh_interpreter():
    code = (
        "import importlib, json, sys\n"
        f"bad = {list(FORBIDDEN_IN_PHYSICS)!r}\n"
        "out = {}\n"
        f"for m in {PHYSICS!r}:\n"
        "    importlib.import_module(m)\n"
        "    new = [b for b in bad if any(k == b or k.startswith(b + '.') for k in sys.modules)]\n"
        "    fresh = [b for b in new if b not in sum(out.values(), [])]\n"
        "    if fresh:\n"
        "        out[m] = fresh\n"
        "print(json.dumps(out))\n"
    )
    run = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT)
    assert run.returncode == 0, run.stderr
    assert json.loads(run.stdout) == {}, f"physics modules (first to load them) pulled in {run.stdout}"


def _edges(module):
    """The vsoil modules ``module`` imports (its source, lazy imports included).

    ``from pkg import name`` is an edge to ``pkg.name`` when that is a module, else to
    ``pkg`` (a name defined in its ``__init__``); ``import a.b`` is an edge to ``a.b``.
    """
    out = set()
    for mod, names in _import_statements(module):
        subs = {f"{mod}.{n}" for n in names} & set(MODULES)
        out |= subs
        if len(subs) < len(names) or not names:
            out.add(mod)
    return {name for name in out if name in MODULES and name != module}


def _cycle(graph):
    """One cycle of ``graph`` (a list of nodes, first repeated last), or None."""
    state, stack = {}, []

    def visit(node):
        state[node] = "open"
        stack.append(node)
        for nxt in sorted(graph[node]):
            if state.get(nxt) == "open":
                return stack[stack.index(nxt):] + [nxt]
            if nxt not in state:
                found = visit(nxt)
                if found:
                    return found
        stack.pop()
        state[node] = "done"
        return None

    for node in sorted(graph):
        if node not in state:
            found = visit(node)
            if found:
                return found
    return None


def test_cycle_finder_finds_a_cycle():
    """The finder itself: a planted three-module circle is reported, a chain is not."""
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}}) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": set()}) is None


def test_edges_resolve_relative_and_submodule_imports():
    """A relative ``from . import x``, a lazy import and ``from pkg import submodule`` are edges."""
    assert {"vsoil.study.machine_passage", "vsoil.study.bands"} <= _edges("vsoil.study.machine_sweep")  # lazy, relative
    assert {"vsoil.study.layered", "vsoil.ground.coupling", "vsoil.vehicle.machine",
            "vsoil.assessment"} <= _edges("vsoil.study.machine_response")
    assert "vsoil.study.machine_passage" not in _edges("vsoil.study.machine_case")


@pytest.mark.parametrize("layer", ["all", "physics", "study"])
def test_import_graph_has_no_cycle(layer):
    """No module of vsoil (of the physics subpackages; of the study) reaches itself through imports."""
    graph = {m: _edges(m) for m in MODULES}
    if layer != "all":
        keep = {m for m in MODULES if _layer(m) == layer}
        graph = {m: graph[m] & keep for m in keep}
    cycle = _cycle(graph)
    assert cycle is None, "import cycle: " + " -> ".join(cycle)
