# The software every vsoil rule runs, for `snakemake --use-conda` (without it, the rules run in
# the Python environment snakemake runs in, where `pip install -e .` put vsoil).
# vsoil's dependencies from pyproject.toml; vsoil itself is pip-installed (editable, --no-deps)
# from the repository this workflow belongs to by vsoil.post-deploy.sh, so the code a job runs
# is the code its `code()` inputs track.
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python =3.11
  - pip
  - setuptools >=68
  - numpy >=1.26
  - scipy >=1.11
  - xarray >=2024.6
  - netcdf4 >=1.6
  - matplotlib-base >=3.8
  - pyyaml >=6
  - jsonschema >=4.18
  - pip:
      - rerun-sdk ==0.41.*
