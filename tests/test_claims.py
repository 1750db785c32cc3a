"""The claims table: one row per id of targets.md, with the strict verdict rules by construction.

The full table is built from freshly solved paper cases (linear, rheology, non-linear, wayside
stages, ~15 s). targets.md is read from ``../shared/paper/`` beside the clone (the paper folder
CI mounts read-only) or, when that is absent, from the copy committed in ``tests/data/``.
"""

import math
import re
from pathlib import Path

import pytest

from tests.conftest import ROOT
from vsoil.io.datasets import rheology_dataset, wayside_dataset
from vsoil.paper import claims as cl
from vsoil.study.soiltests import run_soil_tests
from vsoil.study.stages import (
    bin_width_rows,
    bin_width_study,
    characterize_case,
    linear_stage,
    nonlinear_stage,
)
from vsoil.study.wayside import wayside_case

ROLES = {"REF-CLAY": "ref_clay", "LOAM": "loam", "CLAY-2MS-i": "clay_2ms_i", "CLAY-2MS-ii": "clay_2ms_ii"}
SHARED_TARGETS = ROOT.parent / "shared" / "paper" / "targets.md"
COPY_TARGETS = ROOT / "tests" / "data" / "targets.md"
TAG = re.compile(r"\[(holds|fails|depends on the reading|not testable)\]")


def targets_path():
    return SHARED_TARGETS if SHARED_TARGETS.is_file() else COPY_TARGETS


def target_ids(path=None):
    """Every claim id of targets.md (first column of its tables), in order."""
    ids = []
    for line in Path(path or targets_path()).read_text().splitlines():
        m = re.match(r"^\|\s*((?:P|X)\d+|F[A-Z]?\d+)\s*\|", line)
        if m and m.group(1) not in ids:
            ids.append(m.group(1))
    return ids


# --------------------------------------------------------------------------- the ids


def test_targets_are_parsed():
    ids = target_ids()
    assert len(ids) == 72 + 7 + 12
    assert ids[0] == "P1" and ids[71] == "P72" and "FA3" in ids and ids[-1] == "X12"


def test_claim_ids_are_exactly_the_targets_ids():
    assert list(cl.CLAIM_IDS) == target_ids()


@pytest.mark.skipif(not SHARED_TARGETS.is_file(), reason="no ../shared/paper/targets.md beside the clone")
def test_committed_targets_copy_is_current():
    assert target_ids(COPY_TARGETS) == target_ids(SHARED_TARGETS)


# --------------------------------------------------------------------------- the rules


def test_combine_is_strict():
    h, f, r, u = cl.HOLDS, cl.FAILS, cl.READING, cl.UNTESTED
    cases = {(h, h): cl.REPRODUCED, (h, r): cl.AMBIGUOUS, (r, r): cl.AMBIGUOUS, (h, f): cl.PARTLY,
             (h, u): cl.PARTLY, (r, f): cl.PARTLY, (f, f): cl.NOT, (f, u): cl.NOT, (u,): cl.NOT, (h,): cl.REPRODUCED}
    for verdicts, status in cases.items():
        parts = [cl.part(str(i), v, "") for i, v in enumerate(verdicts)]
        assert cl.combine(parts) == status, verdicts
    with pytest.raises(ValueError):
        cl.part("x", "maybe", "")


def test_absent_premise_overrides_the_parts():
    parts = [cl.part("a", True, "1"), cl.part("b", True, "2")]
    row = cl.parts_row("P0", "c", "p", parts, "d", premise=("the soil is softer", False, "never"))
    assert row["status"] == cl.PREMISE_ABSENT and cl.base_status(row["status"]) == cl.NOT
    assert row["diagnosis"].startswith("premise absent")
    assert cl.parts_row("P0", "c", "p", parts, premise=("x", True, "always"))["status"] == cl.REPRODUCED


def test_readings_are_combined():
    R, N, P, A = cl.REPRODUCED, cl.NOT, cl.PARTLY, cl.PREMISE_ABSENT
    assert cl.combine_readings([N, N]) == N
    assert cl.combine_readings([R, N]) == cl.AMBIGUOUS
    assert cl.combine_readings([P, N]) == P
    assert cl.combine_readings([A, A]) == A
    assert cl.combine_readings([A, N]) == N


def test_x_rows_carry_a_finite_residual():
    row = cl.x_row("X0", "c", "check", 1.5e-16, "<= 1e-12", True, "detail", "diag")
    assert row["ours"].startswith("residual 1.5e-16") and cl.residual_of(row) == 1.5e-16
    with pytest.raises(ValueError):
        cl.x_row("X0", "c", "check", float("nan"), "", True, "", "")
    with pytest.raises(ValueError):
        cl.check_rows([{"id": "X1", "claim": "", "paper": "", "ours": "fine", "status": cl.REPRODUCED,
                        "diagnosis": ""}])
    with pytest.raises(ValueError):
        cl.check_rows([row, dict(row)])
    with pytest.raises(ValueError):
        cl.check_rows([dict(row, status="sort of")])


# --------------------------------------------------------------------------- the table


@pytest.fixture(scope="module")
def inputs(paper_study):
    cases = {role: paper_study["cases"][name] for role, name in ROLES.items()}
    datasets = {k: linear_stage(c) for k, c in cases.items()}
    ref = cases["REF-CLAY"]
    soil = characterize_case(ref)
    rheo = rheology_dataset(run_soil_tests(ref, soil, base=ROOT / "config"), ref)
    nl = nonlinear_stage(ref)
    grid = bin_width_rows(bin_width_study(ref, points=(nl.sizes["frequency"],)))
    lin = datasets["REF-CLAY"]
    way = wayside_dataset(wayside_case(ref, lin["frequency"].values, lin["S_FF"].values, soil), ref)
    return dict(datasets=datasets, cases=cases, rheo=rheo, nl=nl, bin_rows=grid, way=way)


@pytest.fixture(scope="module")
def table(inputs):
    return cl.build_claims(inputs["datasets"], inputs["cases"], rheo=inputs["rheo"], nl=inputs["nl"],
                           bin_rows=inputs["bin_rows"], way=inputs["way"])


@pytest.fixture(scope="module")
def rows(table):
    return {r["id"]: r for r in table}


def test_the_table_holds_exactly_the_targets_ids_in_order(table):
    assert [r["id"] for r in table] == target_ids()
    cl.check_rows(table, complete=True)
    assert all(r["status"] in cl.STATUSES and r["ours"] and r["claim"] for r in table)


def test_every_x_row_has_a_numeric_residual(rows):
    for i in range(1, 13):
        value = cl.residual_of(rows[f"X{i}"])
        assert value is not None and math.isfinite(value), rows[f"X{i}"]["ours"]


def test_multi_part_statuses_follow_from_their_part_verdicts(table):
    checked = 0
    for r in table:
        if r["status"] == cl.PREMISE_ABSENT or " | reading (" in r["ours"]:
            continue
        tags = TAG.findall(r["ours"])
        if tags:
            assert cl.combine([("", t, "") for t in tags]) == r["status"], r["id"]
            checked += 1
    assert checked > 30


def test_claims_about_a_softer_soil_have_an_absent_premise(rows):
    # the soil is an order of magnitude stiffer than the vehicle at the hop (docs/claims.md §1)
    assert rows["P13"]["status"] == rows["P14"]["status"] == cl.NOT
    assert rows["P27"]["status"] == rows["P28"]["status"] == cl.NOT
    for id_ in ("P16", "P30", "P69"):
        assert rows[id_]["status"] == cl.PREMISE_ABSENT, id_
    assert "min |K_soil|/|K_veh| near hop" in rows["P13"]["ours"]


def test_loss_factors_reproduce_and_the_sinkage_ratio_does_not(rows):
    assert rows["P1"]["status"] == rows["P3"]["status"] == cl.REPRODUCED
    assert rows["P9"]["status"] == cl.NOT
    assert "soil-vibration ratio" in rows["P9"]["diagnosis"]


def test_the_2ms_readings_are_one_row_each(rows):
    assert not any("-i" in k or "-ii" in k for k in rows)
    assert "reading (i)" in rows["P29"]["ours"] and "reading (ii)" in rows["P29"]["ours"]
    assert rows["P29"]["status"] == cl.PARTLY  # each reading gets one of the two resonances


def test_printed_forms_are_named_with_what_they_would_give(rows):
    assert "printed prefactor" in rows["X2"]["diagnosis"] and "z_rms" in rows["X2"]["diagnosis"]
    assert "+C as printed" in rows["X4"]["diagnosis"]
    assert "phi = exact" in rows["P48"]["diagnosis"]
    assert "printed" in rows["X11"]["diagnosis"] and "U-b" in rows["X8"]["diagnosis"]


def test_eq14_is_not_passive_for_the_soft_clay(rows, inputs):
    # (1 + i eta) rotates the mass-like Re(1/alpha) < 0 into Im K_soil < 0 (X4)
    K = inputs["datasets"]["REF-CLAY"]["K_soil"].values
    assert (K.imag < 0).any() and rows["X4"]["status"] == cl.NOT
    assert cl.residual_of(rows["X4"]) < 0 and "admissible alternative" in rows["X4"]["diagnosis"]
    assert rows["P35"]["status"] == cl.REPRODUCED  # the elastic part alone is passive


def test_figure_rows_check_our_files(inputs, table, tmp_path):
    png = tmp_path / "fig5.png"
    png.write_bytes(b"")
    figs = {"F5": {"file": str(png), "xlim": (0.1, 1000.0), "ylim": (1e3, 1e9)},
            "F8": {"file": str(tmp_path / "missing.png"), "xlim": (0.1, 1000.0), "ylim": (1e3, 1e11)}}
    out = {r["id"]: r for r in cl.figure_claims(table, inputs["datasets"], nl=inputs["nl"],
                                                rheo=inputs["rheo"], figures=figs)}
    assert list(out) == list(cl.FIGURE_IDS)
    assert "fig5.png" in out["F5"]["ours"] and "[holds]" in out["F5"]["ours"].split(";")[0]
    assert "no file [fails]" in out["F8"]["ours"]
    assert "not checked" in out["F4"]["ours"]


def test_claims_files(table, tmp_path):
    cl.write_claims(table, md=tmp_path / "c.md", csv=tmp_path / "c.csv")
    text = (tmp_path / "c.md").read_text()
    assert sum(line.startswith(("| P", "| F", "| X")) for line in text.splitlines()) == len(table)
    assert f"{len(table)} rows: " in text
    assert (tmp_path / "c.csv").read_text().splitlines()[0] == "id,claim,paper,ours,status,diagnosis"
