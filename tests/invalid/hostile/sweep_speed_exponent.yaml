# expect: is Mach 17493.87 of the Rayleigh speed
# class: crosskey
study: hostile
cases:
  site:
    soil: {water_content: 25, dry_unit_weight: 10, max_dry_unit_weight: 17, c_p: 300, c_s: 60}
    vehicle: {model: quarter_car, sprung_mass: 3600, unsprung_mass: 400, tire_stiffness: 800000.0, tire_loss_factor: 0.1,
      suspension_frequency: 1.5, suspension_damping_ratio: 0.15}
    speed: 5.56
    contact_radius: 0.178
    roughness: {c_sp: 0.0003, n: 1.6}
    frequency: {min: 0.1, max: 200.0, points: 200}
    sinkage_band: [0.1, 150.0]
sweep:
  sites: [site]
  vehicles:
    truck: {model: quarter_car, sprung_mass: 3600, unsprung_mass: 400, tire_stiffness: 800000.0, tire_loss_factor: 0.1,
      suspension_frequency: 1.5, suspension_damping_ratio: 0.15}
  loads:
    empty: {}
    loaded: {sprung_mass: 7200}
  speeds: [1000000.0, 1000000.1]
