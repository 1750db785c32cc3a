# expect: not valid YAML: could not determine a constructor for the tag 'tag:yaml.org,2002:python/object:vsoil.study.config.ConfigError'
# class: yaml
study: hostile
cases:
  site:
    soil: {water_content: 25, dry_unit_weight: 10, max_dry_unit_weight: 17, c_p: 300, c_s: 60}
    vehicle: !!python/object:vsoil.study.config.ConfigError {args: [boom]}
    speed: 5.56
    contact_radius: 0.178
    roughness: {c_sp: 0.0003, n: 1.6}
    frequency: {min: 0.1, max: 200.0, points: 200}
    sinkage_band: [0.1, 150.0]
