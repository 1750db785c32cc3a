# Stage 4: the non-linear (equivalent-linear, Fig. 11) solve, eqs 36-46, for cases with rheology,
# with its figures: Fig. 12 and the grid (band-width) study. Three stage scripts (nonlinear.py,
# fig12.py, bin_width.py) of the case's job (linear.smk, stages.smk: case_stages).
