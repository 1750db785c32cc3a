"""Shared fixtures: the paper's cases as validated config dicts."""

import copy
from pathlib import Path

import pytest

from vsoil.study.config import load_study

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def paper_study():
    return load_study(ROOT / "config" / "config.yaml")


@pytest.fixture
def ref_case(paper_study):
    return copy.deepcopy(paper_study["cases"]["ref_clay"])
