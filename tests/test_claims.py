"""The claims table of Section 2 (targets.md A-F) built from freshly solved paper cases."""

import pytest

from vsoil.paper.claims import linear_claims, write_claims
from vsoil.study.stages import linear_stage

STATUSES = {"reproduced", "not reproduced", "ambiguous", "partly reproduced"}
ROLES = {"REF-CLAY": "ref_clay", "LOAM": "loam", "CLAY-2MS-i": "clay_2ms_i", "CLAY-2MS-ii": "clay_2ms_ii"}


@pytest.fixture(scope="module")
def rows(paper_study):
    cases = {role: paper_study["cases"][name] for role, name in ROLES.items()}
    return {r["id"]: r for r in linear_claims({k: linear_stage(c) for k, c in cases.items()}, cases)}


def test_every_section2_claim_has_a_row(rows):
    expected = {f"P{i}" for i in range(1, 40)} - {"P6", "P34"}  # P6, P34 need the non-linear model
    expected -= {f"P{i}" for i in range(27, 31)}
    expected |= {f"P{i}-{r}" for i in range(27, 31) for r in ("i", "ii")}
    assert expected <= rows.keys()
    assert all(r["status"] in STATUSES and r["ours"] for r in rows.values())


def test_loss_factors_reproduce_and_stiffness_claims_do_not(rows):
    assert rows["P1"]["status"] == rows["P3"]["status"] == "reproduced"
    # the soil is an order of magnitude stiffer than the vehicle at the hop (docs/claims.md)
    assert rows["P13"]["status"] == "not reproduced"
    assert "min |K_soil|/|K_veh| near hop" in rows["P13"]["ours"]


def test_sinkage_ratio_is_convention_free_and_far_from_the_paper(rows):
    assert rows["P9"]["status"] == "not reproduced"
    assert "soil-vibration ratio" in rows["P9"]["diagnosis"]


def test_claims_files(rows, tmp_path):
    write_claims(list(rows.values()), md=tmp_path / "c.md", csv=tmp_path / "c.csv")
    text = (tmp_path / "c.md").read_text()
    assert text.count("\n| P") == len(rows)
    assert (tmp_path / "c.csv").read_text().splitlines()[0] == "id,claim,paper,ours,status,diagnosis"
