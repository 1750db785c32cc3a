# One config, every answer: this machine, on this site, at this speed. It starts from the shipped
# sledgehammer survey records of config/sites/layered (five blows, Seismic Unix) and the two-axle tractor of
# config/sites/two_axle.yaml (tyre patches from the static wheel loads and the inflation pressures), and
# writes in one run
#   nice snakemake -j2 --configfile config/studies/surveyed_tractor.yaml
# - the site: dispersion curve and layered profile ensemble (results/.../survey.nc, dispersion.png,
#   profile_ensemble.png);
# - the ride and the rut-free frequency-domain answers on the homogeneous speeds of the survey (machine.nc:
#   z_rms per wheel, a_w at the seat, the coherent wayside PPV map with DIN 4150-3 screening, machine.png,
#   machine_wayside.png) and on 8 profiles drawn from the ensemble, with 5 / 50 / 95 % bands of z_rms per
#   wheel, a_w and PPV against distance (machine.nc *_band, machine_bands.png);
# - the inflation-pressure sweep (machine_pressure.png); a machine.sweep here would also run on the 8 profiles
#   with 5-95 % bands of PPV, a_w and z_rms per point (machine.nc *_sweep_band), but costs ~3.5 min more for
#   2 pressures x 2 speeds (docs/machine.md section 8), so this study keeps the inflation sweep;
# - the time-domain machine passage (rut per track, rear wheels on the front's rut) and its rerun recording
#   (machine_passage.nc, machine_passage.png, machine_passage.rrd), on the survey's homogeneous speeds, and
#   the same passage (same roughness) on the same 8 profiles, every contact fitted to the profile's layered
#   receptance: the rut band (machine_passage.nc rut_band along the path, rut_mean_band and rut_max_band per
#   track, a_w_band; shaded in machine_passage.png; each profile and its cost in machine_passage.log).
study: surveyed_tractor
description: >
  The two-axle tractor of config/sites/two_axle.yaml (about 6.4 t, 20 km/h) on the layered site surveyed
  with a sledgehammer (config/sites/layered: soft topsoil over stiffer clay over a half-space); wave speeds
  and the layered profile ensemble from the survey's records, the paper's pasture roughness.
cases:
  tractor_on_site:
    soil:
      water_content: 20          # %  (config/sites/layered.yaml)
      dry_unit_weight: 13        # kN/m^3
      max_dry_unit_weight: 17.5  # kN/m^3
      seismic_survey:
        file: ../sites/layered/records/blow*.su
        poisson_ratio: 0.35
        f_min: 8.0               # Hz
        f_max: 70.0              # Hz
        inversion: {n_layers: 3, seed: 1}
    layered: {profiles: 8, seed: 0}   # profiles drawn from the survey's ensemble for the bands and the rut band
    machine:
      body_mass: 5200            # kg, sprung
      pitch_inertia: 6300        # kg m^2 (radius of gyration 1.1 m)
      roll_inertia: 2500         # kg m^2 (0.7 m)
      body_extent: [-1.8, 2.6]   # m from the centre of mass: rear hitch to front weights
      track_width: 1.8           # m
      driver_seat: [-0.5, 0.0]   # m, over the rear axle, on the centre line
      inflation_sweep: [0.8e5, 1.2e5, 1.6e5]   # Pa, every tyre: machine_pressure.png
      axles:
        front:
          x: 1.5                 # m ahead of the centre of mass
          tracks: 2
          unsprung_mass: 200     # kg per wheel
          tire_stiffness: 4.0e5  # N/m
          tire_loss_factor: 0.1
          suspension_frequency: 1.5        # Hz
          suspension_damping_ratio: 0.2
          inflation_pressure: 1.2e5        # Pa (1.2 bar): the patch from the static load
        rear:
          x: -1.1
          tracks: 2
          unsprung_mass: 350
          tire_stiffness: 5.0e5
          tire_loss_factor: 0.1
          suspension_frequency: 3.0        # Hz
          suspension_damping_ratio: 0.1
          inflation_pressure: 1.0e5        # Pa (1.0 bar)
    speed: 5.56                  # m/s (20 km/h)
    roughness:                   # the paper's pasture
      c_sp: 3.0e-4               # m^2/(cycle/m)
      n: 1.6
      contact_filter: a
      n_filtered: 5.0
    frequency: {min: 0.1, max: 300.0, points: 600}
    sinkage_band: [0.1, 150.0]   # Hz
    wayside:                     # rows from 2 m: outside the tracks (y = +-0.9 m)
      y: {min: 2.0, max: 40.0, points: 12}   # m
      f_max: 100.0               # Hz
    rheology: {a: 1.716e-5, B: 1.716e-5, m: 0.5}   # the paper's clay (App. A): the machine passage compacts
    passage:                     # time-domain machine passage (docs/machine.md)
      length: 30.0               # m
      dx: 0.01                   # m
      seed: 2008
      static_load: hardening
      steps_per_patch: 40
