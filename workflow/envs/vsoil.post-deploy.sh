#!/usr/bin/env bash
# Runs once in the new conda environment of vsoil.yaml (snakemake --use-conda): installs vsoil
# from this workflow's repository, whose root common.smk exports as VSOIL_ROOT.
set -euo pipefail
python -m pip install --no-deps --no-build-isolation -e "${VSOIL_ROOT:?VSOIL_ROOT is set by workflow/rules/common.smk}"
