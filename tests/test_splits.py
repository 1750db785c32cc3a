"""Modules split into parts by topic keep their names: the old module re-exports its parts.

``vsoil.study.config`` (parts ``config_yaml``, ``config_ranges``, ``case_checks``),
``vsoil.study.batch`` (``receptance_table``), ``vsoil.study.machine``
(``machine_response``, ``machine_sweep``), ``vsoil.vehicle.machine`` (``machine_roughness``,
``machine_solve``) and ``vsoil.assessment`` (one module per standard) were each one module. Every
public name a part defines at its top level (function, class or constant, read from its source)
must be reachable from the old module as the very same object, so that user code, the workflow
and the docs that name the old path keep working; and each part stays under the size that made
the split necessary.
"""

from __future__ import annotations

import ast
import importlib

import pytest

from tests.conftest import ROOT

#: Old module -> the parts its names moved to.
SPLITS = {
    "vsoil.study.config": ("vsoil.study.config_yaml", "vsoil.study.config_ranges", "vsoil.study.case_checks"),
    "vsoil.study.batch": ("vsoil.study.receptance_table",),
    "vsoil.study.machine": ("vsoil.study.machine_response", "vsoil.study.machine_sweep"),
    "vsoil.vehicle.machine": ("vsoil.vehicle.machine_roughness", "vsoil.vehicle.machine_solve"),
    "vsoil.assessment": ("vsoil.assessment.iso2631_1", "vsoil.assessment.iso2631_2",
                         "vsoil.assessment.din4150_3", "vsoil.assessment.din4150_2"),
}
#: Lines a module may have (issue 18 aims at ~700).
MAX_LINES = 700


def _source(module):
    path = ROOT.joinpath(*module.split("."))
    return (path / "__init__.py" if path.is_dir() else path.with_suffix(".py")).read_text()


def _defined_names(module):
    """Public names bound at the top level of ``module``'s source by def, class or assignment."""
    names = []
    for node in ast.parse(_source(module)).body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.append(node.name)
        elif isinstance(node, (ast.Assign, ast.AnnAssign)):
            targets = node.targets if isinstance(node, ast.Assign) else [node.target]
            names += [t.id for t in targets if isinstance(t, ast.Name)]
    return [n for n in names if not n.startswith("_")]


@pytest.mark.parametrize("old,part", [(old, part) for old, parts in SPLITS.items() for part in parts])
def test_the_old_module_re_exports_every_name_of_its_part(old, part):
    names = _defined_names(part)
    assert names, f"{part} defines no public name"
    facade, module = importlib.import_module(old), importlib.import_module(part)
    missing = [n for n in names if getattr(facade, n, None) is not getattr(module, n)]
    assert not missing, f"{old} does not re-export {missing} of {part}"


@pytest.mark.parametrize("module", sorted({m for old, parts in SPLITS.items() for m in (old, *parts)}))
def test_a_part_stays_short(module):
    assert len(_source(module).splitlines()) <= MAX_LINES


def test_the_finder_reads_definitions_only():
    """Imported names are not definitions: the facade ``vsoil.assessment`` defines none itself."""
    assert _defined_names("vsoil.assessment") == []
    assert {"wk_weighting", "RideAssessment", "WK_PARAMETERS"} <= set(_defined_names("vsoil.assessment.iso2631_1"))
