"""Roughness PSD and band amplitudes, eqs (22), (23), (34), (35); targets.md P38, P39."""

import numpy as np
import pytest
from numpy.testing import assert_allclose

from vsoil.roughness import (
    band_amplitude,
    critical_frequency,
    log_bin_widths,
    roughness_exponent,
    temporal_psd,
)

V, R = 5.56, 0.178


def test_f_crit_paper_value():
    # EQUATIONS.md 2.8: f_crit = V/(2r) = 15.62 Hz
    assert_allclose(critical_frequency(V, R), 15.62, atol=0.005)


def test_eq22_is_wongs_pasture_law_below_f_crit():
    # P39: Wong's pasture, S(Omega) = 3.0e-4 Omega^-1.6 [m^2/(cycle/m)], Omega = f/V
    f = np.array([0.1, 1.0, 10.0])
    S = temporal_psd(f, speed=V, c_sp=3e-4, n=1.6, radius=R, contact_filter="a")
    assert_allclose(S, 3e-4 * (f / V) ** -1.6 / V, rtol=1e-14)
    # the variance of a band is preserved by the change of variable Omega = f/V
    from scipy.integrate import quad
    spatial = quad(lambda om: 3e-4 * om**-1.6, 0.5 / V, 5 / V)[0]
    temporal = quad(lambda ff: temporal_psd(ff, speed=V, c_sp=3e-4, n=1.6, radius=R), 0.5, 5)[0]
    assert_allclose(temporal, spatial, rtol=1e-10)


@pytest.mark.parametrize("reading, f5", [("a", 11.0), ("b", 10.0), ("c", 10.0)])
def test_eq35_readings_reach_5_where_documented(reading, f5):
    fc = critical_frequency(V, R)
    b = roughness_exponent(np.array([0.5 * fc, f5 * fc]), n=1.6, f_crit=fc, contact_filter=reading)
    assert_allclose(b, [1.6, 5.0], rtol=1e-12)


def test_eq35_continuity_of_readings():
    fc = critical_frequency(V, R)
    f = fc * np.array([1 - 1e-12, 1.0])
    for reading in ("a", "c", "none"):
        b = roughness_exponent(f, n=1.6, f_crit=fc, contact_filter=reading)
        assert_allclose(b[0], b[1], atol=1e-9)
    b = roughness_exponent(f, n=1.6, f_crit=fc, contact_filter="b")
    assert_allclose(b[1] - b[0], 0.34, rtol=1e-9)  # reading (b) jumps by (5-1.6)/10


def test_log_bin_widths_tile_the_band_and_eq23_keeps_the_variance():
    f = np.geomspace(0.1, 1000, 4001)
    df = log_bin_widths(f)
    edges_lo = f[0] ** 2 / np.sqrt(f[0] * f[1])
    edges_hi = f[-1] ** 2 / np.sqrt(f[-1] * f[-2])
    assert_allclose(df.sum(), edges_hi - edges_lo, rtol=1e-12)
    S = temporal_psd(f, speed=V, c_sp=3e-4, n=1.6, radius=R, contact_filter="none")
    Y = band_amplitude(S, df)
    # sum of harmonic mean squares Y^2/2 equals the integral of the PSD (to the quadrature error)
    exact = 3e-4 * V**0.6 * (edges_lo**-0.6 - edges_hi**-0.6) / 0.6
    assert_allclose(np.sum(Y**2 / 2), exact, rtol=1e-5)


def test_bad_filter_and_grid_are_rejected():
    with pytest.raises(ValueError, match="contact_filter"):
        roughness_exponent(np.ones(3), n=1.6, f_crit=1.0, contact_filter="x")
    with pytest.raises(ValueError, match="increasing"):
        log_bin_widths(np.array([1.0, 0.5, 2.0]))
