"""Sphinx configuration of the vsoil documentation (API reference from the docstrings).

Build: ``sphinx-build -W --keep-going -b html docs docs/_build/html`` (needs the ``docs``
extra: ``pip install -e '.[docs]'``).

The API pages list the modules of each layer with the ``vsoil-modules`` directive defined
here, which finds them by walking the package, so a module added to a layer appears
without editing ``api.rst``.
"""

from __future__ import annotations

import importlib
import pkgutil
import re
import sys
from pathlib import Path

from docutils import nodes
from docutils.parsers.rst import Directive
from docutils.statemachine import StringList
from sphinx.util.nodes import nested_parse_with_titles

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import vsoil  # noqa: E402

project = "vsoil"
author = "vsoil contributors"
copyright = "2026, vsoil contributors"
release = vsoil.__version__
version = release

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "numpydoc",
    "myst_parser",
]

source_suffix = {".rst": "restructuredtext", ".md": "markdown"}
root_doc = "index"
exclude_patterns = ["_build", "img"]
templates_path = []
html_theme = "alabaster"
html_static_path = []

# autodoc / numpydoc
autodoc_default_options = {"members": True, "show-inheritance": True}
autodoc_member_order = "bysource"
autodoc_typehints = "none"
autosummary_generate = False
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
numpydoc_validation_checks = set()  # enforced by tests/test_docstrings.py instead

# The Markdown notes are written for GitHub: relative links to files outside docs/ (the
# config README, the paper transcription) and H1-less fragments are fine there.
myst_heading_anchors = 3
suppress_warnings = ["myst.xref_missing", "myst.header", "ref.citation"]

#: Modules left out of the API pages: ``python -m vsoil`` runs the command line.
EXCLUDED = {"vsoil.__main__"}

#: Layer -> predicate on the dotted module name.
LAYERS = {
    "physics": lambda name: name.count(".") == 1 and name not in ("vsoil.cli",)
    and not hasattr(importlib.import_module(name), "__path__")
    or name == "vsoil.assessment" or name.startswith("vsoil.assessment."),
    "ground": lambda name: name.startswith("vsoil.ground."),
    "vehicle": lambda name: name.startswith("vsoil.vehicle."),
    "interaction": lambda name: name.startswith("vsoil.interaction."),
    "survey": lambda name: name.startswith("vsoil.survey."),
    "io": lambda name: name.startswith("vsoil.io."),
    "study": lambda name: name.startswith("vsoil.study."),
    "paper": lambda name: name.startswith("vsoil.paper."),
    "plots": lambda name: name.startswith("vsoil.plots."),
    "cli": lambda name: name == "vsoil.cli",
}


def layer_modules(layer):
    """Dotted names of the modules of one layer, sorted."""
    names = [info.name for info in pkgutil.walk_packages(vsoil.__path__, "vsoil.")]
    return sorted(n for n in names if n not in EXCLUDED and LAYERS[layer](n))


class VsoilModules(Directive):
    """``.. vsoil-modules:: LAYER``: a summary table and one section per module of a layer."""

    required_arguments = 1

    def run(self):
        layer = self.arguments[0]
        if layer not in LAYERS:
            raise self.error(f"unknown layer {layer!r}; choose from {sorted(LAYERS)}")
        mods = layer_modules(layer)
        lines = [".. autosummary::", ""]
        lines += [f"   {m}" for m in mods]
        lines.append("")
        for m in mods:
            lines += [m, "-" * len(m), "", f".. automodule:: {m}", ""]
        node = nodes.section()
        node.document = self.state.document
        nested_parse_with_titles(self.state, StringList(lines, source=f"<vsoil-modules {layer}>"), node)
        return node.children


#: Inline roles and literals whose text is left alone by :func:`escape_bars`.
_KEEP = re.compile(r"(:\w+:`[^`]*`|``[^`]*``|`[^`]*`_?)")


def escape_bars(app, what, name, obj, options, lines):
    """Escape ``|`` in docstring prose, so that ``|F|`` (a modulus) is not a substitution.

    The docstrings are written to be read as plain text too, where ``|F|`` is the natural
    notation; reST would take it for a substitution reference. Math, literals and literal
    blocks (after a line ending in ``::``, and ``.. math::`` blocks) are left alone.
    """
    block_indent = None
    for i, line in enumerate(lines):
        stripped = line.lstrip()
        indent = len(line) - len(stripped)
        if block_indent is not None:
            if not stripped or indent > block_indent:
                continue
            block_indent = None
        if stripped.endswith("::") or stripped.startswith(".. math::"):
            block_indent = indent
        if "|" not in line or stripped.startswith(".."):
            continue
        parts = _KEEP.split(line)
        lines[i] = "".join(p if k % 2 else p.replace("|", "\\|") for k, p in enumerate(parts))


def setup(app):
    app.add_directive("vsoil-modules", VsoilModules)
    # before numpydoc (priority 500) turns the sections into reST
    app.connect("autodoc-process-docstring", escape_bars, priority=400)
    return {"parallel_read_safe": True}
