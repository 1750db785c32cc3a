$schema: "https://json-schema.org/draft/2020-12/schema"
title: vsoil study configuration
description: >
  A study: a name and named cases. Each case is one vehicle on one soil with one
  roughness. SI units unless stated (water content in %, specific weights in kN/m^3,
  as they are conventionally reported). Physical cross-checks (gamma_d <= gamma_d,max,
  c_S < c_P, ...) are done in vsoil.config after this schema.
type: object
additionalProperties: false
required: [study, cases]
properties:
  study:
    type: string
    pattern: "^[A-Za-z0-9_.-]+$"
    description: Study name; results go to results/<study>/, figures to reports/<study>/.
  description:
    type: string
    description: Free text describing the study.
  cases:
    type: object
    minProperties: 1
    description: Mapping of case name -> case.
    propertyNames: {pattern: "^[A-Za-z0-9_.-]+$"}
    additionalProperties: {$ref: "#/$defs/case"}
  figures:
    type: object
    description: >
      Optional paper-style figures: name -> {kind, cases, title}. kind is
      'displacements' (Figs 4, 7) or 'stiffness' (Figs 5, 6, 8).
    additionalProperties:
      type: object
      additionalProperties: false
      required: [kind, cases]
      properties:
        kind: {enum: [displacements, stiffness]}
        cases: {type: array, minItems: 1, items: {type: string}}
        title: {type: string}
        ylim: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}}
  sweep:
    type: object
    additionalProperties: false
    required: [sites, vehicles, speeds]
    description: >
      Optional parameter sweep: every combination of sites (base cases), vehicles,
      loads and speeds is solved (linear model) and summarized in results/<study>/sweep.nc.
    properties:
      sites: {type: array, minItems: 1, uniqueItems: true, items: {type: string}, description: "Base case names whose soil, contact and roughness are used."}
      vehicles:
        type: object
        minProperties: 1
        description: "name -> vehicle block (as a case's vehicle)."
        additionalProperties: {type: object}
      loads:
        type: object
        default: {base: {}}
        description: "name -> overrides of vehicle keys (e.g. {sprung_mass: 7200}); {} keeps the vehicle."
        additionalProperties: {type: object}
      speeds: {type: array, minItems: 1, uniqueItems: true, items: {$ref: "#/$defs/positive"}, description: "Vehicle speeds [m/s]."}
      distances: {type: array, minItems: 1, items: {$ref: "#/$defs/positive"}, default: [5.0, 10.0, 25.0], description: "Distances from the path of the PPV receivers [m]."}
  budget:
    type: object
    additionalProperties: false
    description: "Limits checked before any job against the estimated demand of each job (vsoil.study.budget)."
    properties:
      memory_gib: {$ref: "#/$defs/positive", description: "Peak memory one job may need [GiB] (default 8)."}
      job_minutes: {$ref: "#/$defs/positive", description: "Wall time one job may take [min] (default 60)."}
      jobs: {type: integer, minimum: 1, description: "Number of jobs a study may have (default 20000)."}
  claims:
    type: object
    description: >
      Optional: which case plays each input case of the paper's claims (targets.md),
      e.g. {REF-CLAY: ref_clay, LOAM: loam, CLAY-2MS-i: ..., CLAY-2MS-ii: ...}.
      Without it no claims table is built; with it, all four roles are needed.
    additionalProperties: false
    required: [REF-CLAY, CLAY-2MS-i, CLAY-2MS-ii, LOAM]
    properties:
      REF-CLAY: {type: string}
      CLAY-2MS-i: {type: string}
      CLAY-2MS-ii: {type: string}
      LOAM: {type: string}
$defs:
  positive: {type: number, exclusiveMinimum: 0}
  map_axis:
    type: object
    additionalProperties: false
    required: [min, max, spacing]
    properties:
      min: {type: number, description: "First receiver [m]."}
      max: {type: number, description: "Last receiver (the axis ends at the last node <= max) [m]."}
      spacing: {$ref: "#/$defs/positive", description: "Receiver spacing [m]."}
  seismic_survey:
    type: object
    additionalProperties: false
    required: [file]
    description: "soil.seismic_survey: a geophone survey replacing c_p and c_s (vsoil.study.site); resolved before the case is validated."
    properties:
      file:
        description: "Geophone CSV time_s,offset_<x>m,... [s, m/s], or field records of one source position (SEG-2 .dat/.sg2, SEG-Y .sgy/.segy, SU .su; a list or a glob pattern, one file per blow, stacked and quality-checked), relative to the config's directory."
        anyOf:
          - {type: string}
          - {type: array, minItems: 1, items: {type: string}}
      c_p: {$ref: "#/$defs/positive", description: "Measured P-wave speed [m/s] (refraction); instead of poisson_ratio."}
      poisson_ratio: {type: number, exclusiveMinimum: -1, exclusiveMaximum: 0.5, description: "Assumed Poisson's ratio [-]; instead of c_p."}
      f_min: {$ref: "#/$defs/positive", default: 5.0, description: "Lowest frequency of the SASW median [Hz]."}
      f_max: {$ref: "#/$defs/positive", default: 60.0, description: "Highest frequency of the SASW median [Hz]."}
      noise_window: {type: array, minItems: 2, maxItems: 2, items: {type: number}, description: "Pre-trigger window [t_a, t_b] [s] (default: the first tenth of the record)."}
      geometry: {enum: [sidecar, headers], description: "Which geometry wins where a record's headers and its <record>.geometry.csv sidecar both give one and their source-receiver offsets differ by more than 1 cm (vsoil.io.survey.GEOMETRY_TOLERANCE); without it such a record is refused, naming both."}
      inversion:
        type: object
        additionalProperties: false
        required: [n_layers]
        description: "Invert the multichannel dispersion curve of the field records (between f_min and f_max) to an ensemble of layered profiles (vsoil.study.survey, vsoil.survey.inversion; docs/inversion.md): survey.nc and the dispersion and profile figures."
        properties:
          n_layers: {type: integer, minimum: 1, maximum: 6, description: "Layers of the profile, the half-space included [-]."}
          layer_count: {enum: [fixed, data], default: fixed, description: "fixed: n_layers layers; data: the data choose the count from 1 to n_layers (vsoil.survey.inversion.invert_dispersion, n_layers='auto')."}
          velocity: {enum: [increasing, free], default: increasing, description: "Prior on c_S with depth: non-decreasing, or free (low-velocity layers allowed; see docs/inversion.md for its limits)."}
          c_s_bounds: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/positive"}, description: "Search range of c_S of every layer [lo, hi] [m/s] (default: half the slowest to twice the fastest picked velocity)."}
          thickness_bounds: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/positive"}, description: "Search range of each layer's thickness [lo, hi] [m] (default: a third of the shortest to half the longest wavelength)."}
          seed: {type: integer, minimum: 0, maximum: 4294967295, default: 0, description: "Seed of the search (same seed, same ensemble)."}
          popsize: {type: integer, minimum: 5, maximum: 100, default: 15, description: "Population per parameter of the differential evolution [-]."}
          maxiter: {type: integer, minimum: 10, maximum: 2000, default: 100, description: "Generations of the differential evolution [-]."}
          n_walk: {type: integer, minimum: 0, maximum: 100000, default: 1000, description: "Models of the uniform walk over the acceptable region that the bands are taken from [-]."}
          poor_fit: {enum: [refuse, widen], default: refuse, description: "When the best profile fails the chi-square fit test (N m^2 > chi2_{N-p}(0.95): no layered model of the search explains the picks within their uncertainty) and a later stage of the case draws profiles from the ensemble: refuse (the survey job stops, naming the numbers) or widen (go on, the picks' sd scaled by the Birge ratio, error_scale in survey.nc)."}
  roughness_profile:
    type: object
    additionalProperties: false
    required: [file]
    description: "roughness.profile: a measured surface profile replacing c_sp and n (vsoil.study.site)."
    properties:
      file: {type: string, description: "Profile CSV distance_m,elevation_m [m], uniform spacing, relative to the config's directory."}
      omega_min: {$ref: "#/$defs/positive", default: 0.15, description: "Lowest wavenumber of the C_sp Omega^-N fit [cycle/m]."}
      omega_max: {$ref: "#/$defs/positive", default: 5.0, description: "Highest wavenumber of the fit [cycle/m]."}
  case:
    type: object
    additionalProperties: false
    required: [soil, speed, roughness]
    if: {required: [machine]}
    then: {}
    else: {required: [vehicle, contact_radius]}
    properties:
      soil:
        type: object
        additionalProperties: false
        required: [water_content, dry_unit_weight, max_dry_unit_weight, c_p, c_s]
        properties:
          water_content: {type: number, minimum: 0, maximum: 1000, description: "Water content w [%]."}
          dry_unit_weight: {$ref: "#/$defs/positive", description: "Dry specific weight gamma_d [kN/m^3]."}
          max_dry_unit_weight: {$ref: "#/$defs/positive", description: "Maximum dry specific weight (modified Proctor) gamma_d,max [kN/m^3]."}
          c_p: {$ref: "#/$defs/positive", description: "P-wave speed [m/s]."}
          c_s: {$ref: "#/$defs/positive", description: "S-wave speed [m/s]."}
          density_reading: {enum: [wet, dry], default: wet, description: "gamma in eq (2): wet gamma_d (1 + w/100) or dry gamma_d."}
          specific_energy: {$ref: "#/$defs/positive", default: 22000.0, description: "Proctor specific energy per blow [J/m^3] (0.022 J/cm^3)."}
          allow_negative_poisson: {type: boolean, default: false, description: "Accept c_P/c_S < sqrt(2) (negative Poisson's ratio)."}
          loss_factor_form: {enum: [paper, passive], default: paper, description: "Eq (14) as printed, (1 + i eta)/alpha (active, Im K_soil < 0, where Re(1/alpha) < 0), or passive: (1 + i eta sgn Re(1/alpha))/alpha (vsoil.ground.halfspace.soil_stiffness)."}
          layers:
            type: array
            minItems: 2
            maxItems: 10
            description: "A layered ground under the site, top to bottom, the last entry the half-space (vsoil.study.layered): the layered stage gives z_rms, a_w and the wayside PPV on it; the homogeneous stages keep c_p, c_s."
            items:
              type: object
              additionalProperties: false
              required: [c_p, c_s]
              properties:
                thickness: {$ref: "#/$defs/positive", description: "Layer thickness [m] (every entry but the last)."}
                c_p: {$ref: "#/$defs/positive", description: "P-wave speed of the layer [m/s]."}
                c_s: {$ref: "#/$defs/positive", description: "S-wave speed of the layer [m/s]."}
                rho: {$ref: "#/$defs/positive", description: "Density of the layer [kg/m^3] (default: the soil tests' eq 2 density)."}
                q_s: {$ref: "#/$defs/positive", description: "S-wave quality factor of the layer, eta_S = 1/Q_S in the wayside's wave path (default: 1/wayside.loss_factor) [-]."}
                q_p: {$ref: "#/$defs/positive", description: "P-wave quality factor of the layer, eta_P = 1/Q_P (default: the layer's eta_S) [-]."}
      vehicle:
        type: object
        additionalProperties: false
        required: [model]
        properties:
          model: {enum: [rigid_wheel, unsuspended_rigid, unsuspended_tire, quarter_car], description: "Vehicle model 1-4 (eqs 15, 16, 17, 19)."}
          unsprung_mass: {$ref: "#/$defs/positive", description: "M_U [kg] (rigid_wheel, quarter_car)."}
          vehicle_mass: {$ref: "#/$defs/positive", description: "M_veh [kg] (unsuspended_rigid, unsuspended_tire)."}
          sprung_mass: {$ref: "#/$defs/positive", description: "M_S [kg] (quarter_car)."}
          tire_stiffness: {$ref: "#/$defs/positive", description: "k_tire [N/m]."}
          tire_loss_factor: {type: number, minimum: 0, maximum: 10, description: "eta_tire [-]."}
          suspension_frequency: {$ref: "#/$defs/positive", description: "f_susp [Hz], eq (20)."}
          suspension_damping_ratio: {type: number, minimum: 0, maximum: 10, description: "zeta_susp [-], eq (21)."}
          suspension_stiffness: {$ref: "#/$defs/positive", description: "k_susp [N/m] (instead of f_susp)."}
          suspension_damping: {type: number, minimum: 0, description: "C_susp [N s/m] (instead of zeta_susp)."}
        allOf:
          - if: {properties: {model: {const: rigid_wheel}}}
            then: {required: [unsprung_mass]}
          - if: {properties: {model: {const: unsuspended_rigid}}}
            then: {required: [vehicle_mass]}
          - if: {properties: {model: {const: unsuspended_tire}}}
            then: {required: [vehicle_mass, tire_stiffness, tire_loss_factor]}
          - if: {properties: {model: {const: quarter_car}}}
            then: {required: [sprung_mass, unsprung_mass, tire_stiffness, tire_loss_factor]}
      machine:
        type: object
        additionalProperties: false
        required: [body_mass, pitch_inertia, body_extent, axles]
        description: "Whole machine instead of vehicle + contact_radius (vsoil.vehicle.machine, docs/machine.md): a rigid body with bounce, pitch and, with two tracks, roll on axles; ground coupling between the patches. Frequency domain only: the machine stage replaces the linear and passage stages of the case and computes the wayside field of all contacts (the wayside block)."
        properties:
          body_mass: {$ref: "#/$defs/positive", description: "Sprung (body) mass M [kg]."}
          pitch_inertia: {$ref: "#/$defs/positive", description: "Pitch moment of inertia about the centre of mass I_theta [kg m^2]."}
          roll_inertia: {$ref: "#/$defs/positive", description: "Roll moment of inertia I_phi [kg m^2]; required when an axle has two tracks."}
          body_extent: {type: array, minItems: 2, maxItems: 2, items: {type: number}, description: "[x_rear, x_front] of the body from the centre of mass, forward positive [m]; axles and the driver's seat lie within."}
          track_width: {$ref: "#/$defs/positive", description: "Distance between the left and right wheels of a two-track axle [m]."}
          driver_seat: {type: array, minItems: 2, maxItems: 2, items: {type: number}, default: [0.0, 0.0], description: "Driver's seat [x, y] from the centre of mass, y to the left [m]; a_w (ISO 2631-1 W_k) is evaluated there."}
          carcass_pressure: {type: number, minimum: 0, default: 0.0, description: "Carcass contribution p_c to the mean contact pressure p_i + p_c of the tyres given by inflation_pressure [Pa] (vsoil.vehicle.tyre)."}
          track_coherence: {enum: [isotropic, identical], default: isotropic, description: "Roughness of the second track: isotropic = partially coherent (Dodds & Robson 1973, vsoil.vehicle.machine.isotropic_coherence), identical = the same profile as the first track."}
          ground_cross: {enum: [rayleigh_disk, centre, none], default: rayleigh_disk, description: "Ground coupling between the patches (vsoil.ground.coupling.ground_coupling): Lamb's point load with the Rayleigh disk factors, at the centre distance, or none."}
          inflation_sweep: {type: array, minItems: 2, maxItems: 16, items: {$ref: "#/$defs/positive"}, description: "Optional inflation pressures [Pa]: the machine stage also solves the machine with every tyre at each of them (all axles by inflation_pressure), for z_rms per wheel and a_w against the pressure (machine_pressure.png)."}
          sweep:
            type: object
            additionalProperties: false
            required: [inflation_pressure]
            description: "The operator's sweep (vsoil.study.machine.machine_grid_sweep, machine_pressure.png): the machine solved on the grid inflation_pressure x payload x speed; per point z_rms per wheel, a_w at the seat and the PPV at ppv_distance with its DIN 4150-3 screening. Instead of inflation_sweep."
            properties:
              inflation_pressure: {type: array, minItems: 1, maxItems: 16, items: {$ref: "#/$defs/positive"}, description: "Inflation pressures of every tyre [Pa], distinct and increasing (all axles by inflation_pressure)."}
              payload: {type: array, minItems: 1, maxItems: 8, items: {type: number, minimum: 0}, default: [0.0], description: "Payloads added to the body mass at the centre of mass [kg] (inertias scaled with the mass; the suspension keeps the base machine's springs and dampers)."}
              speed: {type: array, minItems: 1, maxItems: 8, items: {$ref: "#/$defs/positive"}, description: "Speeds [m/s] (default: the case's speed)."}
              ppv_distance: {$ref: "#/$defs/positive", default: 10.0, description: "Distance from the path of the sweep's PPV receiver, abreast of a +-30 m passage [m]."}
              rut_length: {$ref: "#/$defs/positive", default: 20.0, maximum: 1000.0, description: "Path length of the time-domain machine passage per sweep point [m] (cases with a passage block): the mean rut depth after the machine."}
          axles:
            type: object
            minProperties: 1
            maxProperties: 8
            propertyNames: {pattern: "^[A-Za-z0-9_]+$"}
            description: "Axle name -> axle (e.g. front, rear); values per wheel."
            additionalProperties:
              type: object
              additionalProperties: false
              required: [x, unsprung_mass, tire_stiffness, tire_loss_factor]
              properties:
                x: {type: number, description: "Axle position from the centre of mass, forward positive [m]."}
                tracks: {enum: [1, 2], default: 1, description: "Wheels on the axle: 1 (on the centre line) or 2 (left and right, track_width apart) [-]."}
                unsprung_mass: {$ref: "#/$defs/positive", description: "Unsprung mass per wheel m_w [kg]."}
                tire_stiffness: {$ref: "#/$defs/positive", description: "Tyre stiffness per wheel k_tire [N/m]."}
                tire_loss_factor: {type: number, minimum: 0, maximum: 10, description: "Tyre loss factor eta_tire [-]."}
                suspension_frequency: {$ref: "#/$defs/positive", description: "f_susp [Hz], eq (20), with the wheel's share of the body mass from the statics."}
                suspension_damping_ratio: {type: number, minimum: 0, maximum: 10, description: "zeta_susp [-], eq (21), with the same share."}
                suspension_stiffness: {$ref: "#/$defs/positive", description: "k_susp per wheel [N/m] (instead of f_susp)."}
                suspension_damping: {type: number, minimum: 0, description: "C_susp per wheel [N s/m] (instead of zeta_susp)."}
                contact_radius: {$ref: "#/$defs/positive", description: "Radius r of the equivalent circular contact patch [m] (instead of inflation_pressure)."}
                inflation_pressure: {$ref: "#/$defs/positive", description: "Tyre inflation pressure p_i (gauge) [Pa]; r from the wheel load, A = W/(p_i + p_c) (vsoil.vehicle.tyre)."}
                wheel_load: {$ref: "#/$defs/positive", description: "Static load per wheel W [N] for the contact patch; default: from the statics of the body on its springs."}
      speed: {$ref: "#/$defs/positive", description: "Vehicle speed V_veh [m/s]."}
      allow_out_of_range: {type: array, uniqueItems: true, items: {type: string}, description: "Keys of the case (as in the range table of config/README.md, e.g. speed or machine.axles.front.inflation_pressure) whose values may lie outside their plausible range: knowingly, never silently (each is listed in the case's validity warnings)."}
      contact_radius: {$ref: "#/$defs/positive", description: "Radius r of the circular tyre-soil contact [m]."}
      roughness:
        type: object
        additionalProperties: false
        required: [c_sp, n]
        properties:
          c_sp: {$ref: "#/$defs/positive", description: "C_sp of S_xx = C_sp Omega^-N [m^2/(cycle/m)], Omega in cycle/m (paper: 3e-4)."}
          n: {$ref: "#/$defs/positive", description: "Exponent N below f_crit [-] (paper: 1.6)."}
          contact_filter: {enum: ["none", a, b, c], default: a, description: "Reading of eq (35) above f_crit = V/(2r); see docs/ERRATA.md."}
          n_filtered: {$ref: "#/$defs/positive", default: 5.0, description: "Exponent reached by the contact filter (paper: 5)."}
      frequency:
        type: object
        additionalProperties: false
        default: {min: 0.1, max: 1000.0, points: 2000}
        properties:
          min: {$ref: "#/$defs/positive", default: 0.1, description: "Lowest solved frequency [Hz]."}
          max: {$ref: "#/$defs/positive", default: 1000.0, description: "Highest solved frequency [Hz]."}
          points: {type: integer, minimum: 16, maximum: 200000, default: 2000, description: "Number of log-spaced frequencies."}
      sinkage_band:
        type: array
        minItems: 2
        maxItems: 2
        items: {$ref: "#/$defs/positive"}
        default: [0.1, 150.0]
        description: "[f_lo, f_hi] of the z_rms integral, eq (33) [Hz]; inside the solved range."
      rheology:
        type: object
        additionalProperties: false
        required: [a, B, m]
        description: "Keedwell law (eq 36) eps_dot_c = B |sigma_dot|^m sinh(a sigma), strain-rate form; needed by the non-linear solve."
        properties:
          a: {$ref: "#/$defs/positive", description: "a [1/Pa] (paper App. A: 1.716e-5)."}
          B: {$ref: "#/$defs/positive", description: "B [s^-1 (Pa/s)^-m] (paper App. A: 1.716e-5)."}
          m: {type: number, minimum: 0, maximum: 1, description: "m [-] (paper: 0.5)."}
      rheology_tests:
        type: object
        additionalProperties: false
        description: "Standard soil tests to fit the rheology from (App. A-C); file paths are relative to the directory of the config file."
        properties:
          proctor:
            type: object
            additionalProperties: false
            required: [m]
            properties:
              m: {type: number, minimum: 0, maximum: 1, description: "m [-] held fixed in the Proctor fit of a."}
              B: {anyOf: [{const: equal_a}, {$ref: "#/$defs/positive"}], default: equal_a, description: "B fixed [s^-1 (Pa/s)^-m], or equal_a (the paper's a = B)."}
              euler_dt: {type: array, minItems: 1, items: {$ref: "#/$defs/positive"}, default: [3.0e-6, 1.0e-6, 3.0e-7, 1.0e-7], description: "Time steps [s] of the Fig. A2 convergence study (needs case.rheology)."}
              euler_t_end: {$ref: "#/$defs/positive", default: 0.014, description: "End time [s] of the convergence study (Fig. A3 window)."}
          oedometer:
            type: object
            additionalProperties: false
            required: [file]
            properties:
              file: {type: string, description: "CSV of oedometer curves (format in vsoil/soiltests.py)."}
              kind: {enum: [force, displacement], default: force, description: "force-controlled (eq B-3) or displacement-controlled (eq B-8)."}
          seismic:
            type: object
            additionalProperties: false
            required: [file]
            properties:
              file: {type: string, description: "Geophone CSV: time_s,offset_<x>m,... [s, m/s]."}
              f_min: {$ref: "#/$defs/positive", default: 10.0, description: "Lowest fitted frequency [Hz]."}
              f_max: {$ref: "#/$defs/positive", default: 80.0, description: "Highest fitted frequency [Hz]."}
      linearization:
        enum: [per_bin, statistical, gaussian]
        default: per_bin
        description: "Non-linear solve: per_bin = the paper's Fig. 11 scheme, amplitude sqrt(2 df S_YY) per frequency (grid dependent); statistical = one rms force amplitude for the whole spectrum (grid independent); gaussian = the Gaussian-consistent equivalent of the first-order law, one constant dashpot from E|dF/dt|^m (docs/timedomain.md)."
      nonlinear:
        type: object
        additionalProperties: false
        default: {}
        description: "Numerical settings of the non-linear (Fig. 11) iteration."
        properties:
          tolerance: {$ref: "#/$defs/positive", default: 1.0e-10, description: "Relative change of |F| that ends the iteration [-]."}
          max_iterations: {type: integer, minimum: 1, maximum: 100000, default: 500, description: "Iteration limit; unconverged frequencies are flagged, never silent."}
          phi: {enum: [exact, approx], default: exact, description: "Angular factor of eq (42): exact 1/(3+m) or the paper's 1/3 - m/12."}
      derived:
        type: object
        description: "Filled by vsoil from raw inputs (soil.seismic_survey, roughness.profile): provenance, uncertainties, ISO 8608 class. Not for users."
      layered:
        type: object
        additionalProperties: false
        default: {}
        description: "The layered stage of a case whose survey is inverted to a profile ensemble (vsoil.study.layered)."
        properties:
          profiles: {type: integer, minimum: 1, maximum: 200, default: 8, description: "Accepted profiles drawn from the ensemble for the bands [-]."}
          seed: {type: integer, minimum: 0, maximum: 4294967295, default: 0, description: "Seed of the draw."}
          passage: {type: boolean, default: false, description: "Also run the case's time-domain passage on each profile (needs the passage block; the contact's rational model fitted to the layered receptance)."}
      wayside:
        type: object
        additionalProperties: false
        default: {}
        description: "Wayside vibration maps (Section 4): receivers around the path, the vehicle passing along x."
        properties:
          x:
            type: object
            additionalProperties: false
            default: {min: -40.0, max: 40.0, points: 81}
            properties:
              min: {type: number, default: -40.0, description: "Start of the receiver grid along the path [m]."}
              max: {type: number, default: 40.0, description: "End of the receiver grid along the path [m]."}
              points: {type: integer, minimum: 2, maximum: 5000, default: 81}
          y:
            type: object
            additionalProperties: false
            default: {min: 1.0, max: 40.0, points: 40}
            properties:
              min: {type: number, default: 1.0, description: "Nearest receiver row, distance from the path [m]."}
              max: {type: number, default: 40.0, description: "Farthest receiver row [m]."}
              points: {type: integer, minimum: 2, maximum: 5000, default: 40}
          receivers:
            type: object
            default: {near: [0.0, 5.0], mid: [0.0, 10.0], far: [0.0, 25.0]}
            description: "Named receivers [x, y] [m] for 1/3-octave spectra."
            additionalProperties: {type: array, minItems: 2, maxItems: 2, items: {type: number}}
          loss_factor: {type: number, minimum: 0, maximum: 1, default: 0.03, description: "Low-strain (seismic) loss factor for the material damping e^{-eta k_R x/2} [-]; not the compaction eta."}
          f_min: {$ref: "#/$defs/positive", default: 1.0, description: "Lowest frequency of the maps [Hz]."}
          f_max: {$ref: "#/$defs/positive", default: 200.0, description: "Highest frequency of the maps [Hz]."}
          building_class: {enum: [1, 2, 3], default: 2, description: "DIN 4150-3 line: 1 commercial, 2 residential, 3 sensitive."}
      passage:
        type: object
        additionalProperties: false
        description: "Time-domain passage over a seeded roughness realization (the quarter car, or a machine case: the whole machine, vsoil.study.machine_passage); non-linear with the rut when the case has rheology."
        properties:
          length: {$ref: "#/$defs/positive", default: 50.0, description: "Path length [m]."}
          dx: {$ref: "#/$defs/positive", default: 0.02, description: "Profile / output spacing [m]."}
          seed: {type: integer, minimum: 0, maximum: 9223372036854775807, default: 2008, description: "Seed of the roughness realization (same seed, same numbers); at most 2^63 - 1, as it is stored as a 64-bit integer."}
          rule: {enum: [ratchet, loading, symmetric], default: ratchet, description: "Loading / unloading rule of the lumped Keedwell law (docs/timedomain.md)."}
          law: {enum: [full, first_order], default: full, description: "Order of the lumped law: the whole sinh series of eq (36), or its first term (linear in the force, the level of eqs 38-45)."}
          contact: {enum: [one_sided, bilateral], default: one_sided, description: "Tyre-ground contact: one_sided = the contact force W + F >= 0, the tyre lifts off (W the static wheel load [N]); bilateral = the linear contact of the paper (F may pull)."}
          static_load: {enum: [dynamic_only, hardening], description: "Force in the compaction law: dynamic_only = the dynamic force alone (the paper's convention); hardening = static + dynamic load, with the remaining-compactability closure of eq (1) (compaction saturates as gamma_d -> gamma_d,max). Default: hardening when the soil compacts (rheology) over several passes or under a machine with several axles on one track, dynamic_only otherwise (one pass, the paper); an explicit dynamic_only over several passes is reported outside the law's validity past c_max = eps_max h_c."}
          hardening_exponent: {$ref: "#/$defs/positive", default: 1.0, description: "Exponent n of the remaining-compactability factor (1 - c/c_max)^n [-] (static_load: hardening)."}
          passes: {type: integer, minimum: 1, maximum: 100, default: 1, description: "Passes over the same track, each on the soil left by the one before [-]."}
          steps_per_patch: {type: integer, minimum: 2, maximum: 100000, description: "Time steps per contact-patch passage time 2r/V [-] (default: step <= 0.5 ms and <= dx/(2V))."}
          spread_seeds: {type: integer, minimum: 2, maximum: 1000, default: 10, description: "Roughness seeds (seed, seed+1, ...) of the rut and ride statistics in the claims table [-]."}
          pass_curve: {type: integer, minimum: 0, maximum: 100, default: 8, description: "Passes of the multi-pass rut curve (multipass.nc, both static-load closures; cases with rheology); 0 = none [-]."}
          frames: {type: integer, minimum: 2, maximum: 5000, default: 200, description: "Frames of the wayside field in the recording."}
          field_x: {type: array, minItems: 3, maxItems: 3, items: {type: number}, default: [-20.0, 70.0, 46], description: "Field grid along the path [start m, end m, points]."}
          field_y: {type: array, minItems: 3, maxItems: 3, items: {type: number}, default: [-20.0, 20.0, 41], description: "Field grid across the path [start m, end m, points]."}
          field_band: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/positive"}, default: [0.5, 80.0], description: "Frequency band of the field [Hz]."}
      passage_map:
        type: object
        additionalProperties: false
        required: [grid]
        description: "Wayside PPV map of a real passage (vsoil.study.passage_map, docs/passage_map.md): the case's time-domain passage forces (quarter car or every wheel of a machine) driven along a polyline path in site coordinates with a speed profile, over a receiver grid, with named buildings (DIN 4150-3, ISO 2631-2). Needs the passage block."
        properties:
          path: {type: array, minItems: 2, maxItems: 10000, items: {type: array, minItems: 2, maxItems: 2, items: {type: number}}, description: "Path vertices [[x, y], ...] in site coordinates [m]; give path or headland."}
          headland:
            type: object
            additionalProperties: false
            required: [run_length, turn_radius]
            description: "Shorthand for a field path: runs of run_length joined by half-circle headland turns of turn_radius (working width 2 turn_radius), alternately left and right."
            properties:
              run_length: {$ref: "#/$defs/positive", description: "Length of each straight run [m]."}
              turn_radius: {$ref: "#/$defs/positive", description: "Radius of each headland turn [m]."}
              runs: {type: integer, minimum: 1, maximum: 50, default: 2, description: "Number of straight runs [-]."}
              origin: {type: array, minItems: 2, maxItems: 2, items: {type: number}, default: [0.0, 0.0], description: "Start of the first run [x, y] [m]."}
              heading: {type: number, default: 0.0, description: "Direction of the first run from the x axis, counter-clockwise [deg]."}
              turn: {enum: [left, right], default: left, description: "Side of the first turn."}
              arc_chords: {type: integer, minimum: 2, maximum: 360, default: 16, description: "Chords of each half-circle turn [-]."}
          start: {type: number, default: 0.0, description: "Path distance where the passage starts [m]."}
          stop: {type: number, description: "Path distance where the passage stops [m] (default: the end of the path)."}
          speed: {type: array, minItems: 1, maxItems: 1000, items: {type: array, minItems: 2, maxItems: 2, items: {type: number}}, description: "Speed profile [[s m, v m/s], ...]: piecewise linear in the path distance s (strictly increasing), constant beyond the ends; > 0 on the passage (default: the case's speed)."}
          grid:
            type: object
            additionalProperties: false
            required: [x, y]
            description: "Receiver grid in site coordinates; the path and every wheel must stay inside it."
            properties:
              x: {$ref: "#/$defs/map_axis"}
              y: {$ref: "#/$defs/map_axis"}
          buildings:
            type: object
            default: {}
            propertyNames: {pattern: "^[A-Za-z0-9_.-]+$"}
            description: "Named buildings: name -> {x, y [m], building_class (DIN 4150-3 line 1 commercial, 2 residential, 3 sensitive)}; outside the wheel path."
            additionalProperties:
              type: object
              additionalProperties: false
              required: [x, y]
              properties:
                x: {type: number, description: "x [m]."}
                y: {type: number, description: "y [m]."}
                building_class: {enum: [1, 2, 3], default: 2, description: "DIN 4150-3 line [-]."}
          band: {type: array, minItems: 2, maxItems: 2, items: {$ref: "#/$defs/positive"}, default: [1.0, 40.0], description: "Frequencies of the contact forces radiated [Hz]; the map's time step is 1/(4 f_max)."}
          frame_step: {type: integer, minimum: 1, maximum: 1000, default: 2, description: "The map's frames are every frame_step-th sample (the buildings use every sample) [-]."}
          points_per_wavelength: {type: number, minimum: 4, maximum: 100, default: 10, description: "Nodes of the distance table per shortest Rayleigh wavelength [-] (interpolation error 1e-3 at 10, 1e-4 at 20)."}
      sinkage_convention:
        enum: [per_hz, domega]
        default: per_hz
        description: "z_rms from the one-sided per-Hz PSD integrated over f (per_hz), or eq (33) literally over omega (domega). Both are stored."
