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


def test_string_coordinates_are_char_labels_on_disk_and_an_index_in_memory(tmp_path):
    import numpy as np
    import xarray as xr

    ds = xr.Dataset({"v": (("receiver", "t"), np.arange(6.0).reshape(3, 2), {"units": "m", "long_name": "v"})},
                    coords={"receiver": ("receiver", ["near", "mid", "fär"], {"long_name": "named receiver"}),
                            "t": ("t", [0.0, 1.0], {"units": "s", "long_name": "time"})})
    path = write_netcdf(ds, tmp_path / "labels.nc")
    with netCDF4.Dataset(path) as nc:
        assert "receiver" in nc.dimensions and "receiver" not in nc.variables
        label = nc["receiver_name"]
        assert label.dimensions == ("receiver", "receiver_strlen") and label.dtype == np.dtype("S1")
        assert label.label_of == "receiver" and nc["v"].coordinates == "receiver_name"
        assert list(label[:]) == ["near", "mid", "fär"]  # UTF-8 (_Encoding)
        assert "_FillValue" not in nc["t"].ncattrs()
    back = read_netcdf(path)
    assert list(back["receiver"].values) == ["near", "mid", "fär"] and "receiver_name" not in back
    assert back["receiver"].attrs == {"long_name": "named receiver"}
    assert_array_equal(back["v"].sel(receiver="mid").values, [2.0, 3.0])
