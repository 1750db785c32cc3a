"""File I/O: netCDF datasets with their CF metadata tables, readers of field and lab files, rerun recordings."""
