# The small test study (snakemake-workflow-catalog convention: .test/config/config.yaml).
# Used by CI's `snakemake --lint` and by tests/test_robustness.py (kill -9 and resume,
# determinism, the HTML report); every stage runs on it in well under a minute:
#   snakemake -j2 --configfile .test/config/config.yaml
#
# A quarter-car case on the soft clay with a Keedwell rheology (so the non-linear stage
# runs) and a short time-domain passage (12 m at 5.56 m/s = 2.16 s, the ISO 2631-1
# minimum is 2 s), and a rigid-wheel case; 4000 frequency points each. Keys: config/README.md.
study: robust

cases:
  clay:
    soil: {water_content: 25, dry_unit_weight: 10, max_dry_unit_weight: 17, c_p: 300, c_s: 60}
    vehicle:
      model: quarter_car
      sprung_mass: 3600
      unsprung_mass: 400
      tire_stiffness: 8.0e5
      tire_loss_factor: 0.1
      suspension_frequency: 1.5
      suspension_damping_ratio: 0.15
    speed: 5.56
    contact_radius: 0.178
    roughness: {c_sp: 3.0e-4, n: 1.6}
    frequency: {min: 0.1, max: 200.0, points: 4000}
    rheology: {a: 1.716e-5, B: 1.716e-5, m: 0.5}
    passage: {length: 12.0, dx: 0.02, seed: 2008}

  wheel:
    soil: {water_content: 15, dry_unit_weight: 15, max_dry_unit_weight: 17, c_p: 400, c_s: 163}
    vehicle: {model: rigid_wheel, unsprung_mass: 400}
    speed: 3.0
    contact_radius: 0.1
    roughness: {c_sp: 3.0e-4, n: 1.6, contact_filter: none}
    frequency: {min: 0.1, max: 200.0, points: 4000}

# two figures instead of the default two per case: fewer jobs, one of them on both cases
figures:
  clay_displacements: {kind: displacements, cases: [clay], title: clay}
  stiffness: {kind: stiffness, cases: [clay, wheel], title: clay and rigid wheel}
