"""netCDF round trip with complex values stored as _real/_imag pairs."""

import netCDF4
from numpy.testing import assert_array_equal

from vsoil.io.datasets import read_netcdf, write_netcdf
from vsoil.study.stages import linear_stage


def test_linear_dataset_round_trip_and_plain_netcdf_readability(tmp_path, ref_case):
    ref_case["frequency"]["points"] = 64
    ds = linear_stage(ref_case)
    path = write_netcdf(ds, tmp_path / "linear.nc")
    back = read_netcdf(path)
    for name in ds.data_vars:
        assert_array_equal(back[name].values, ds[name].values, err_msg=name)
        assert back[name].attrs["units"] == ds[name].attrs["units"]
    # a reader that knows nothing of xarray sees two real variables per complex one
    with netCDF4.Dataset(path) as nc:
        re, im = nc["K_soil_real"][:], nc["K_soil_imag"][:]
        assert nc["K_soil_real"].complex_of == "K_soil"
        assert nc["K_soil_real"].units == "N m-1"
    assert_array_equal(re + 1j * im, ds["K_soil"].values)
    assert not list(tmp_path.glob(".*.tmp"))  # the atomic write left no temporary file
