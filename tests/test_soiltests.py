"""Rheology from the paper study's soil tests: recovery of the known synthetic models.

The oedometer and seismic files are made by config/paper/make_test_data.py from
stated parameters (a_F = 1e-3 1/N, B_F = 2.2e-6, m = 0.5; seismic m = 0.5).
"""

import numpy as np
import pytest

from tests.conftest import ROOT
from vsoil.io.readers import read_oedometer_csv
from vsoil.study.soiltests import run_soil_tests
from vsoil.study.stages import characterize_case


@pytest.fixture(scope="module")
def clay_tests(paper_study):
    case = dict(paper_study["cases"]["ref_clay"])
    case["rheology_tests"] = {k: v for k, v in case["rheology_tests"].items() if k != "proctor"}
    return run_soil_tests(case, characterize_case(case), base=ROOT / "config")


def test_oedometer_file_recovers_the_generating_model(clay_tests):
    fit = clay_tests.oedometer_fit
    assert fit.identifiable
    # 1 % noise: each parameter within 3 standard uncertainties of the truth
    for value, std, truth in ((fit.a, fit.a_std, 1.0e-3), (fit.B, fit.B_std, 2.2e-6), (fit.m, fit.m_std, 0.5)):
        assert abs(value - truth) < 3 * std, (value, std, truth)


def test_seismic_file_recovers_m(clay_tests):
    s = clay_tests.seismic
    assert not s.near_field
    assert abs(s.fit.m - 0.5) < 3 * s.fit.m_std and s.fit.m_std < 0.02


def test_oedometer_csv_errors_name_the_file(tmp_path):
    p = tmp_path / "o.csv"
    p.write_text("phi,t,x\n1,2,3\n")
    with pytest.raises(ValueError, match="o.csv: header must be phi_N_per_s,t_s,x_m"):
        read_oedometer_csv(p)
    p.write_text("phi_N_per_s,t_s,x_m\n1,0,nan\n")
    with pytest.raises(ValueError, match="NaN"):
        read_oedometer_csv(p)
    p.write_text("")
    with pytest.raises(ValueError, match="empty"):
        read_oedometer_csv(p)
    p.write_text("phi_N_per_s,t_s,x_m\n1,0,abc\n")
    with pytest.raises(ValueError, match="non-numeric"):
        read_oedometer_csv(p)
    curves = read_oedometer_csv(ROOT / "config/paper/oedometer_force.csv")
    assert [c["phi"] for c in curves] == [50.0, 100.0, 200.0]
    assert all(np.all(np.diff(c["t"]) > 0) for c in curves)
