"""The public API keeps strict numpydoc docstrings, with units on the physics modules.

What is checked
---------------
Every module of the package is found by walking ``vsoil``, so a module added later is
covered without editing this file; only ``vsoil.__main__``, which runs the command line
when imported, is left out. In each module the *public callables* are

- the functions and classes named in ``__all__`` where the module has one, else every
  function or class defined in the module whose name has no leading underscore;
- for each such class, the public methods, class/static methods and properties defined
  in its own body.

Each public callable must pass ``numpydoc.validate`` for the codes in :data:`ENFORCED`:

- GL02, GL03, GL05, GL06, GL07, GL10: layout (closing quotes, no double blank lines, no
  tabs, known sections in numpydoc order, directives with ``::``);
- GL08: a docstring exists; SS01-SS04, SS06: a one-line summary, capitalised, ending with
  a period;
- PR01, PR02, PR03: the Parameters section lists exactly the signature's parameters, in
  order; PR04, PR05, PR06, PR10: each has a ``name : type`` line with a clean type;
  PR07, PR08, PR09: each has a description, a sentence starting with a capital letter
  and ending with a period;
- RT01-RT05: a function or method that returns something has a Returns section, each
  value with a type and a one-sentence description; YD01: a generator has Yields.

Not enforced: GL01 (this project opens the summary on the line of the quotes), SS05 (a
heuristic on the first word's trailing "s" that flags noun phrases such as "Poisson's
ratio ..."), ES01, SA01 and EX01 (extended summaries, See Also and Examples are welcome
but not required).

On top of numpydoc:

- *one entry per parameter*: numpydoc accepts ``a, b : float``; here every parameter and
  every returned value has its own entry;
- *units* (physics modules only: those of the rooms ``vsoil.ground``, ``vsoil.vehicle``,
  ``vsoil.interaction``, ``vsoil.survey``, of the standards ``vsoil.assessment`` and the top-level
  ``vsoil.<name>`` modules other than ``vsoil.cli``): a parameter or returned value whose type is numeric (the type mentions
  ``float``, ``complex``, ``ndarray``, ``array``, ``array_like``, ``scalar`` or
  ``number``) must state its unit in square brackets somewhere in its description:
  ``[m]``, ``[Hz]``, ``[N/m]``, ``[-]`` for a dimensionless quantity, or a bracketed
  explanation where the unit depends on the input (``[same unit as x]``). A value whose
  type is not numeric needs no unit: ``bool``, ``str``, ``int`` (counts and indices),
  arrays of these (``numpy.ndarray of bool``), option sets (a type starting with ``{``),
  callables,
  mappings, dataclasses, xarray datasets, figures;
- *pending*: the callables in :data:`PENDING` (empty now: the docstrings left over from
  the split of ``vsoil.timedomain`` have been converted) are checked too, but their
  problems make their module's test an expected failure instead of a failure; a pending
  callable that passes must leave the set;
- *no work-tracker words* in docstrings or comments: "issue 4", "part 2", "task",
  "session" and the like say where a change came from, not what the code does.
"""

from __future__ import annotations

import ast
import importlib
import inspect
import io
import pkgutil
import re
import tokenize
from pathlib import Path

import pytest

numpydoc_validate = pytest.importorskip("numpydoc.validate")

import vsoil  # noqa: E402

#: Modules left out: ``python -m vsoil`` runs the command line when imported.
EXCLUDED = {"vsoil.__main__"}

#: Callables whose docstrings are known not to pass yet. They are checked like the rest;
#: while a module's only problems are in this set its test is an expected failure that
#: lists them, and a name that passes must be removed from the set (the test fails until
#: it is), so the set can only shrink. Empty: every public docstring passes.
PENDING = frozenset()

#: numpydoc codes that fail the test (see the module docstring).
ENFORCED = {
    "GL02", "GL03", "GL05", "GL06", "GL07", "GL08", "GL10",
    "SS01", "SS02", "SS03", "SS04", "SS06",
    "PR01", "PR02", "PR03", "PR04", "PR05", "PR06", "PR07", "PR08", "PR09", "PR10",
    "RT01", "RT02", "RT03", "RT04", "RT05",
    "YD01",
}

#: A type that mentions one of these words is numeric and needs a unit.
NUMERIC_TYPE = re.compile(r"\b(float|complex|ndarray|array|array_like|scalar|number)\b")
#: ... unless it is an array of booleans, integers or strings.
NON_PHYSICAL_TYPE = re.compile(r"\b(bool|int|str)\b")
#: A unit (or the reason for none) in square brackets.
UNIT = re.compile(r"\[[^\]\n]+\]")
#: Words that name a work tracker's bookkeeping rather than the code.
TRACKER = re.compile(
    r"\b(issue|ticket)\s*#?\d+\b|\bpart\s+\d+\b(?!\s*:)|\btasks?\b|\bsessions?\b",
    re.IGNORECASE,
)

PACKAGE_DIR = Path(vsoil.__file__).parent


def _module_names():
    names = ["vsoil"]
    for info in pkgutil.walk_packages(vsoil.__path__, "vsoil."):
        if info.name not in EXCLUDED:
            names.append(info.name)
    return sorted(names)


MODULES = _module_names()


#: The physics rooms (subpackages of numpy/scipy-only modules, docs/design.md), and the standards.
PHYSICS_ROOMS = ("ground", "vehicle", "interaction", "survey", "assessment")


def _is_physics(module_name):
    parts = module_name.split(".")
    if len(parts) == 3 and parts[1] in PHYSICS_ROOMS:
        return True
    return len(parts) == 2 and parts[1] != "cli" and not (PACKAGE_DIR / parts[1]).is_dir()


def _public_callables(module):
    """``(dotted name, object)`` of the module's public functions, classes and members."""
    names = getattr(module, "__all__", None)
    if names is None:
        names = [
            n for n, obj in vars(module).items()
            if not n.startswith("_")
            and (inspect.isfunction(obj) or inspect.isclass(obj))
            and getattr(obj, "__module__", None) == module.__name__
        ]
    out = []
    for name in names:
        obj = getattr(module, name)
        if not (inspect.isfunction(obj) or inspect.isclass(obj)):
            continue  # constants in __all__
        out.append((f"{module.__name__}.{name}", obj))
        if inspect.isclass(obj):
            for member, value in vars(obj).items():
                if member.startswith("_"):
                    continue
                if inspect.isfunction(value) or isinstance(
                    value, (classmethod, staticmethod, property)
                ):
                    out.append((f"{module.__name__}.{name}.{member}", value))
    return out


def _entries(obj):
    """Parameters and Returns entries of the parsed docstring of ``obj``."""
    doc = numpydoc_validate.get_doc_object(obj)
    return [("parameter", p) for p in doc["Parameters"]] + [
        ("returned value", r) for r in doc["Returns"]
    ]


def _problems(name, obj, physics):
    target = obj.fget if isinstance(obj, property) else obj
    result = numpydoc_validate.validate(name)
    problems = [f"{code} {msg}" for code, msg in result["errors"] if code in ENFORCED]
    if not inspect.getdoc(target):
        return problems
    for kind, entry in _entries(target):
        label = entry.name or entry.type
        if kind == "parameter" and re.search(r",\s", entry.name):
            problems.append(f"one entry per parameter: {entry.name!r} merges several")
        desc = " ".join(entry.desc)
        numeric = (NUMERIC_TYPE.search(entry.type) and not NON_PHYSICAL_TYPE.search(entry.type)
                   and not entry.type.lstrip().startswith("{"))
        if physics and numeric and not UNIT.search(desc):
            problems.append(
                f"{kind} {label!r} of type {entry.type!r} states no unit in brackets "
                "([m], [Hz], [-], ...)"
            )
    return problems


@pytest.mark.parametrize("module_name", MODULES)
def test_public_docstrings(module_name):
    module = importlib.import_module(module_name)
    physics = _is_physics(module_name)
    failures, pending, fixed = [], [], []
    for name, obj in _public_callables(module):
        problems = [f"{name}: {p}" for p in _problems(name, obj, physics)]
        if name in PENDING:
            pending += problems
            if not problems:
                fixed.append(name)
        else:
            failures += problems
    assert not failures, f"{len(failures)} docstring problems:\n" + "\n".join(failures)
    assert not fixed, f"now clean, remove from PENDING: {fixed}"
    if pending:
        pytest.xfail(f"{len(pending)} pending docstring problems:\n"
                     + "\n".join(pending))


def test_pending_names_exist():
    """Every name in :data:`PENDING` is a public callable, so the set cannot go stale."""
    names = {n for m in MODULES for n, _ in _public_callables(importlib.import_module(m))}
    assert not PENDING - names, sorted(PENDING - names)


def test_discovery_finds_the_api():
    """The walk finds every layer, and enough callables that a broken walk is noticed."""
    total = sum(len(_public_callables(importlib.import_module(m))) for m in MODULES)
    for layer in ("vsoil.io.", "vsoil.study.", "vsoil.paper.", "vsoil.plots."):
        assert any(m.startswith(layer) for m in MODULES), layer
    assert "vsoil.cli" in MODULES and "vsoil.interaction.linear" in MODULES
    assert all(_is_physics(f"vsoil.{room}.x") for room in PHYSICS_ROOMS) and _is_physics("vsoil.checks")
    assert not _is_physics("vsoil.cli") and not _is_physics("vsoil.io.datasets")
    assert total > 200


def _docstrings_and_comments(path):
    """``(line, text)`` of every comment and docstring of a source file."""
    src = path.read_text()
    out = []
    for tok in tokenize.generate_tokens(io.StringIO(src).readline):
        if tok.type == tokenize.COMMENT:
            out.append((tok.start[0], tok.string))
    for node in ast.walk(ast.parse(src)):
        if isinstance(node, (ast.Module, ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            body = node.body
            if (body and isinstance(body[0], ast.Expr)
                    and isinstance(body[0].value, ast.Constant)
                    and isinstance(body[0].value.value, str)):
                out.append((body[0].lineno, body[0].value.value))
    return out


def test_no_tracker_words():
    failures = []
    for path in sorted(PACKAGE_DIR.rglob("*.py")):
        module = "vsoil." + ".".join(path.relative_to(PACKAGE_DIR).with_suffix("").parts)
        if module in EXCLUDED:
            continue
        for line, text in _docstrings_and_comments(path):
            for match in TRACKER.finditer(text):
                failures.append(f"{path.relative_to(PACKAGE_DIR.parent)}:{line}: {match.group(0)!r}")
    assert not failures, "work-tracker words in docstrings or comments:\n" + "\n".join(failures)
