"""The physics rooms (docs/design.md): a reader finds the module of an equation in one guess.

Each room's ``__init__`` docstring is a table of its modules with the paper's equations they hold.
The checks: every equation (1)-(47) of Hildebrand et al. (2008) is named in some room's table, every
module the table names for an equation cites that equation in its own source, every module of a
room is in its table, and the flat names of before the move import as the very same modules.
"""

from __future__ import annotations

import importlib
import re

import pytest

from tests.conftest import ROOT

ROOMS = ("ground", "vehicle", "interaction", "survey")
#: Packages whose ``__init__`` table must list every module: the rooms and the standards.
TABLED = ROOMS + ("assessment",)
PAPER_EQUATIONS = range(1, 48)
_EQ = re.compile(r"\b[Ee]qs?\.?\s*\(?(\d+)[a-z]?\)?((?:\s*(?:[-–,/]|and)\s*\(?\d+[a-z]?\)?)*)")


def cited_equations(text):
    """Equation numbers cited in ``text`` as ``eq (5)``, ``eqs (10)-(14)``, ``eqs 22-23, 34``, ..."""
    out = set()
    for match in _EQ.finditer(text):
        prev = int(match.group(1))
        out.add(prev)
        rest = match.group(2)
        for sep, num in zip(re.findall(r"[-–,/]|and", rest), re.findall(r"\d+", rest)):
            num = int(num)
            out.update(range(prev, num + 1) if sep in "-–" else (num,))
            prev = num
    return out


def room_table(room):
    """``{module: text of its row}`` from the room's docstring table."""
    doc = importlib.import_module(f"vsoil.{room}").__doc__
    rows, current = {}, None
    for line in doc.splitlines():
        match = re.match(r"``(\w+)``\s+(.*)", line)
        if match:
            current = match.group(1)
            rows[current] = match.group(2)
        elif current and line.startswith(" " * 8) and line.strip():
            rows[current] += " " + line.strip()
        elif line.startswith("==="):
            current = None
    return rows


TABLES = {room: room_table(room) for room in TABLED}


@pytest.mark.parametrize("room", TABLED)
def test_the_table_lists_every_module_of_the_room(room):
    files = {p.stem for p in (ROOT / "vsoil" / room).glob("*.py") if p.stem != "__init__"}
    assert files and set(TABLES[room]) == files


def test_every_paper_equation_has_a_room():
    named = set().union(*(cited_equations(row) for room in ROOMS for row in TABLES[room].values()))
    assert set(PAPER_EQUATIONS) - named == set()


@pytest.mark.parametrize("room,module", [(r, m) for r in ROOMS for m in TABLES[r]])
def test_a_module_cites_the_equations_its_row_names(room, module):
    named = cited_equations(TABLES[room][module]) & set(PAPER_EQUATIONS)
    source = (ROOT / "vsoil" / room / f"{module}.py").read_text()
    assert named - cited_equations(source) == set()


def test_no_physics_module_is_left_flat():
    flat = {p.stem for p in (ROOT / "vsoil").glob("*.py")}
    assert flat == {"__init__", "__main__", "_aliases", "_docstrings", "checks", "cli"}


def test_the_names_of_before_import_as_the_same_modules():
    from vsoil._aliases import MOVED

    assert len(MOVED) == 22  # the 23 flat physics modules but vehicle, now the package
    for old, new in MOVED.items():
        assert importlib.import_module(old) is importlib.import_module(new), old
    from vsoil import vehicle
    from vsoil.vehicle import quarter_car

    assert vehicle.Vehicle is quarter_car.Vehicle and set(quarter_car.__all__) <= set(dir(vehicle))


def test_the_citation_parser():
    assert cited_equations("eqs (10)-(14) and eq 47; eqs 22-23, 34") == {10, 11, 12, 13, 14, 47, 22, 23, 34}
