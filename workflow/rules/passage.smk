# Stage 6: the time-domain passage (rut, ride) with its rerun recording and a headless screenshot,
# and the multi-pass rut curve: stages of the case's job (linear.smk, stages.smk: case_stages;
# run_passage needs only the validated case, the multi-pass curve the case's rheology.nc, fitted
# earlier in the same job). Their figures are drawn by rule `figure` (report.smk).
