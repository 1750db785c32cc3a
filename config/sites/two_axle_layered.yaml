# The two-axle tractor of two_axle.yaml on a layered site: 1.5 m of the paper's soft clay
# (c_S 60 m/s) over stiffer ground (c_S 150 m/s). The frequency-domain machine solve uses the
# layered ground coupling (vsoil.ground.coupling.layered_ground_coupling, docs/machine.md "On layered
# ground"): the disk receptance of each patch and the layered point load between the patches.
#   snakemake -j1 --configfile config/sites/two_axle_layered.yaml
# The machine's wayside field and the operator's sweep (machine.sweep) use the layered point load on
# soil.layers; machine.inflation_sweep is layered-aware (machine_pressure.png). A passage block would run
# the time-domain machine passage with each contact fitted to the layered receptance
# (vsoil.ground.rational.fit_layered) and its wayside field as moving loads on the layers
# (vsoil.ground.moving_load).
study: two_axle_layered
description: >
  The tractor of two_axle.yaml (about 6.4 t, 20 km/h, the paper's pasture roughness) on 1.5 m of
  the paper's very soft Ledsgard clay over a stiffer half-space (c_S 150 m/s, c_P 750 m/s, the
  clay's Poisson ratio). Illustrative profile, not a surveyed site.
cases:
  tractor_layered:
    soil:                        # = ref_clay of config/config.yaml (eq 2 density, eq 9 loss factor)
      water_content: 25          # %
      dry_unit_weight: 10        # kN/m^3
      max_dry_unit_weight: 17    # kN/m^3
      c_p: 300                   # m/s (the top layer's)
      c_s: 60                    # m/s
      density_reading: wet
      layers:                    # top to bottom; the last entry is the half-space
        - {thickness: 1.5, c_p: 300, c_s: 60}
        - {c_p: 750, c_s: 150}
    machine:
      body_mass: 5200            # kg, sprung
      pitch_inertia: 6300        # kg m^2 (radius of gyration 1.1 m)
      roll_inertia: 2500         # kg m^2 (0.7 m)
      body_extent: [-1.8, 2.6]   # m from the centre of mass: rear hitch to front weights
      track_width: 1.8           # m
      driver_seat: [-0.5, 0.0]   # m, over the rear axle, on the centre line
      inflation_sweep: [0.8e5, 1.2e5, 1.6e5]   # Pa, every tyre: machine_pressure.png (layered-aware)
      axles:
        front:
          x: 1.5                 # m ahead of the centre of mass
          tracks: 2
          unsprung_mass: 200     # kg per wheel
          tire_stiffness: 4.0e5  # N/m
          tire_loss_factor: 0.1
          suspension_frequency: 1.5        # Hz
          suspension_damping_ratio: 0.2
          inflation_pressure: 1.2e5        # Pa (1.2 bar)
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
    roughness:                   # = ref_clay's pasture
      c_sp: 3.0e-4               # m^2/(cycle/m)
      n: 1.6
      contact_filter: a
      n_filtered: 5.0
    frequency: {min: 0.1, max: 1000.0, points: 2000}
    sinkage_band: [0.1, 150.0]   # Hz
    wayside:                     # rows every 1 m from 2 m: outside the outer wheel tracks (|y| <= 1.14 m)
      y: {min: 2.0, max: 40.0, points: 39}   # m
