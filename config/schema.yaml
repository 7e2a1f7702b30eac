$schema: "https://json-schema.org/draft/2020-12/schema"
title: msda study configuration
description: >
  Structure, types and ranges of config/config.yaml, the first of the validation's three
  stages (config/README.md#validation): the rules across fields a schema cannot express
  (level order, state coverage, effector availability) are msda.config's, the physics
  msda.plausibility's. It declares no defaults: every value is config.yaml's.
type: object
additionalProperties: false
required: [aircraft, aero, lattice, perturbed_variables, design_variables, components, effectors,
           states, mission_durations_h, rate_perturbation_factors, scenario, flight, tuning, reachability, report,
           published, safety, acknowledged_unusual, checks, anchoring, validity, variants,
           comparison]

$defs:
  positive: {type: number, exclusiveMinimum: 0}
  table2_entry:
    type: object
    additionalProperties: false
    required: [value, unit]
    properties:
      value: {type: number}
      unit: {enum: [per_rad, per_deg, none]}
  # a bound of a range of validity: deg, null (none) or a per-geometry quantity (msda.config
  # checks the name against msda.flight.validity.GEOMETRY_BOUNDS)
  validity_bounds:
    type: array
    minItems: 2
    maxItems: 2
    items:
      anyOf:
        - {type: number, minimum: -180, maximum: 180}
        - {type: "null"}
        - {type: string}
  per_loop_positive:
    type: object
    additionalProperties: false
    required: [bank, yaw, airspeed]
    properties:
      bank: {$ref: "#/$defs/positive"}
      yaw: {$ref: "#/$defs/positive"}
      airspeed: {$ref: "#/$defs/positive"}
  nonnegative: {type: number, minimum: 0}
  fraction: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}
  identifier: {type: string, pattern: "^[a-z][a-z0-9_]*$"}
  naca: {type: string, pattern: "^(00[0-9]{2}|[0-9]{5})$"}
  span_interval:
    type: array
    minItems: 2
    maxItems: 2
    items: {type: number, minimum: 0, maximum: 1}
  panelling:
    type: object
    additionalProperties: false
    required: [nchord, nspan, sspace]
    properties:
      nchord: {type: integer, minimum: 1, maximum: 60}
      nspan: {type: integer, minimum: 1, maximum: 200}
      sspace: {type: number, minimum: -3, maximum: 3}
  per_drag_component_fraction:
    type: object
    additionalProperties: false
    required: [wing, htail, vtail, fuselage, nacelles]
    properties:
      wing: {type: number, minimum: 0, maximum: 1}
      htail: {type: number, minimum: 0, maximum: 1}
      vtail: {type: number, minimum: 0, maximum: 1}
      fuselage: {type: number, minimum: 0, maximum: 1}
      nacelles: {type: number, minimum: 0, maximum: 1}
  table_grid:
    description: the non-negative half of a table's grid, deg, from 0 upward (mirrored to negative angles)
    type: array
    minItems: 2
    items: {type: number, minimum: 0, maximum: 90}
  excrescence:
    type: object
    additionalProperties: false
    required: [component]
    properties:
      component: {enum: [wing, htail, vtail, fuselage, nacelles]}
      drag_area_ft2: {$ref: "#/$defs/positive"}
      fraction_of_component: {type: number, exclusiveMinimum: 0, maximum: 1}
    oneOf:
      - required: [drag_area_ft2]
      - required: [fraction_of_component]
  alpha_range:
    description: start, stop (inclusive) and step, deg
    type: array
    minItems: 3
    maxItems: 3
    items: {type: number, minimum: -90, maximum: 90}
  relay_loop:
    type: object
    additionalProperties: false
    required: [hysteresis, duration_s, settle_s, amplitude]
    properties:
      hysteresis: {$ref: "#/$defs/nonnegative"}
      duration_s: {$ref: "#/$defs/positive"}
      settle_s: {$ref: "#/$defs/nonnegative"}
      amplitude:
        type: object
        minProperties: 1
        propertyNames: {enum: [elevator, aileron, rudder, differential_thrust]}
        additionalProperties: {$ref: "#/$defs/positive"}
  deflection_range:
    description: most negative and most positive deflection, deg
    type: array
    minItems: 2
    maxItems: 2
    items: {type: number, minimum: -45, maximum: 45}
  component_set:
    type: array
    items: {$ref: "#/$defs/identifier"}
    uniqueItems: true

properties:
  aircraft:
    type: object
    additionalProperties: false
    required: [name, max_takeoff_weight_lb, overall_length_ft, wing, horizontal_tail,
               vertical_tail, fuselage, nacelles, engines, mass, drag, jsbsim, published]
    properties:
      name: {type: string, pattern: "^[A-Za-z][A-Za-z0-9_-]*$"}
      max_takeoff_weight_lb: {$ref: "#/$defs/positive"}
      overall_length_ft: {$ref: "#/$defs/positive"}
      wing:
        type: object
        additionalProperties: false
        required: [taper_ratio, dihedral_deg, sweep_chord_fraction, root_ref_x_ft, root_z_ft,
                   root_incidence_deg, tip_incidence_deg, airfoil_root, airfoil_tip,
                   aileron_span_fraction]
        properties:
          taper_ratio: {type: number, exclusiveMinimum: 0, maximum: 1}
          dihedral_deg: {type: number, minimum: -15, maximum: 15}
          sweep_chord_fraction: {type: number, minimum: 0, maximum: 1}
          root_ref_x_ft: {type: number}
          root_z_ft: {type: number}
          root_incidence_deg: {type: number, minimum: -10, maximum: 10}
          tip_incidence_deg: {type: number, minimum: -10, maximum: 10}
          airfoil_root: {$ref: "#/$defs/naca"}
          airfoil_tip: {$ref: "#/$defs/naca"}
          aileron_span_fraction: {$ref: "#/$defs/span_interval"}
      horizontal_tail:
        type: object
        additionalProperties: false
        required: [taper_ratio, le_sweep_deg, dihedral_deg, incidence_deg, root_le_offset_x_ft, airfoil]
        properties:
          taper_ratio: {type: number, exclusiveMinimum: 0, maximum: 1}
          le_sweep_deg: {type: number, minimum: -10, maximum: 60}
          dihedral_deg: {type: number, minimum: -15, maximum: 15}
          incidence_deg: {type: number, minimum: -10, maximum: 10}
          root_le_offset_x_ft: {type: number}
          airfoil: {$ref: "#/$defs/naca"}
      vertical_tail:
        type: object
        additionalProperties: false
        required: [planform_area_per_design_area, taper_ratio, le_sweep_deg, root_le_x_ft, root_z_ft, airfoil]
        properties:
          planform_area_per_design_area: {type: number, exclusiveMinimum: 0, maximum: 1}
          taper_ratio: {type: number, exclusiveMinimum: 0, maximum: 1}
          le_sweep_deg: {type: number, minimum: 0, maximum: 70}
          root_le_x_ft: {type: number}
          root_z_ft: {type: number}
          airfoil: {$ref: "#/$defs/naca"}
      fuselage:
        type: object
        additionalProperties: false
        required: [length_ft, diameter_ft, nose_length_ft, tail_length_ft, tail_radius_ft]
        properties:
          length_ft: {$ref: "#/$defs/positive"}
          diameter_ft: {$ref: "#/$defs/positive"}
          nose_length_ft: {$ref: "#/$defs/positive"}
          tail_length_ft: {$ref: "#/$defs/positive"}
          tail_radius_ft: {$ref: "#/$defs/nonnegative"}
      nacelles:
        type: object
        additionalProperties: false
        required: [propeller_ahead_of_wing_le_ft, z_ft, length_ft, diameter_ft, nose_length_ft, tail_length_ft]
        properties:
          propeller_ahead_of_wing_le_ft: {type: number}
          z_ft: {type: number}
          length_ft: {$ref: "#/$defs/positive"}
          diameter_ft: {$ref: "#/$defs/positive"}
          nose_length_ft: {$ref: "#/$defs/positive"}
          tail_length_ft: {$ref: "#/$defs/positive"}
      engines:
        type: object
        additionalProperties: false
        required: [count, model, power_shp, propeller_diameter_in, propeller_blades, propeller_rpm]
        properties:
          count: {type: integer, const: 2}
          model: {type: string}
          power_shp: {$ref: "#/$defs/positive"}
          propeller_diameter_in: {$ref: "#/$defs/positive"}
          propeller_blades: {type: integer, minimum: 2, maximum: 8}
          propeller_rpm: {$ref: "#/$defs/positive"}
      mass:
        type: object
        additionalProperties: false
        required: [ultimate_load_factor, design_cruise_altitude_ft, design_cruise_speed_ktas, max_mach,
                   fuel_capacity_lb, fuel_density_lb_gal, integral_fuel_fraction, fuel_tanks,
                   pressurized_volume_ft3, cabin_pressure_differential_psi, landing_load_factor,
                   main_gear_length_in, nose_gear_length_in, engine_dry_weight_lb,
                   uninstalled_avionics_lb, cabin_x_ft, avionics_x_ft, nose_gear_x_ft,
                   engine_cg_aft_of_propeller_ft, engine_length_ft, engine_radius_ft,
                   main_gear_aft_of_propeller_ft, wing_tank_span_fraction, loading]
        properties:
          ultimate_load_factor: {type: number, minimum: 1}
          design_cruise_altitude_ft: {type: number, minimum: 0, maximum: 36000}
          design_cruise_speed_ktas: {$ref: "#/$defs/positive"}
          max_mach: {type: number, exclusiveMinimum: 0, maximum: 1}
          fuel_capacity_lb: {$ref: "#/$defs/positive"}
          fuel_density_lb_gal: {$ref: "#/$defs/positive"}
          integral_fuel_fraction: {type: number, minimum: 0, maximum: 1}
          fuel_tanks: {type: integer, minimum: 1}
          pressurized_volume_ft3: {$ref: "#/$defs/positive"}
          cabin_pressure_differential_psi: {$ref: "#/$defs/positive"}
          landing_load_factor: {$ref: "#/$defs/positive"}
          main_gear_length_in: {$ref: "#/$defs/positive"}
          nose_gear_length_in: {$ref: "#/$defs/positive"}
          engine_dry_weight_lb: {$ref: "#/$defs/positive"}
          uninstalled_avionics_lb: {$ref: "#/$defs/positive"}
          cabin_x_ft:
            type: array
            minItems: 2
            maxItems: 2
            items: {type: number}
          avionics_x_ft: {type: number}
          nose_gear_x_ft: {type: number}
          engine_cg_aft_of_propeller_ft: {type: number}
          engine_length_ft: {$ref: "#/$defs/positive"}
          engine_radius_ft: {$ref: "#/$defs/positive"}
          main_gear_aft_of_propeller_ft: {type: number}
          wing_tank_span_fraction: {$ref: "#/$defs/span_interval"}
          loading:
            type: object
            additionalProperties: false
            required: [people, crew_lb, crew_x_ft, payload_lb, fuel_lb]
            properties:
              people: {type: integer, minimum: 1}
              crew_lb: {$ref: "#/$defs/nonnegative"}
              crew_x_ft: {type: number}
              payload_lb: {$ref: "#/$defs/nonnegative"}
              fuel_lb: {$ref: "#/$defs/nonnegative"}
      drag:
        type: object
        additionalProperties: false
        required: [roughness_ft, laminar_fraction, interference, max_thickness_x,
                   fuselage_upsweep_deg, comparison_condition, excrescences]
        properties:
          roughness_ft: {$ref: "#/$defs/positive"}
          laminar_fraction: {$ref: "#/$defs/per_drag_component_fraction"}
          interference:
            type: object
            additionalProperties: false
            required: [wing, htail, vtail, fuselage, nacelles]
            properties:
              wing: {type: number, minimum: 1}
              htail: {type: number, minimum: 1}
              vtail: {type: number, minimum: 1}
              fuselage: {type: number, minimum: 1}
              nacelles: {type: number, minimum: 1}
          max_thickness_x: {$ref: "#/$defs/fraction"}
          fuselage_upsweep_deg: {type: number, minimum: 0, maximum: 30}
          excrescences:
            type: object
            propertyNames: {$ref: "#/$defs/identifier"}
            additionalProperties: {$ref: "#/$defs/excrescence"}
          comparison_condition:
            type: object
            additionalProperties: false
            required: [altitude_ft, tas_kt]
            properties:
              altitude_ft: {type: number, minimum: 0, maximum: 36000}
              tas_kt: {$ref: "#/$defs/positive"}
      jsbsim:
        type: object
        additionalProperties: false
        required: [control_limits, propulsion]
        properties:
          control_limits:
            type: object
            additionalProperties: false
            required: [elevator_deg, aileron_deg, rudder_deg, elevator_rate_deg_s,
                       aileron_rate_deg_s, rudder_rate_deg_s]
            properties:
              elevator_deg: {$ref: "#/$defs/deflection_range"}
              aileron_deg: {$ref: "#/$defs/deflection_range"}
              rudder_deg: {$ref: "#/$defs/deflection_range"}
              elevator_rate_deg_s: {$ref: "#/$defs/positive"}
              aileron_rate_deg_s: {$ref: "#/$defs/positive"}
              rudder_rate_deg_s: {$ref: "#/$defs/positive"}
          propulsion:
            type: object
            additionalProperties: false
            required: [governor_min_rpm, low_pitch_stop_deg, feather_pitch_deg,
                       propeller_ixx_slugft2, throttle_lag_s, p_factor, sense]
            properties:
              governor_min_rpm: {$ref: "#/$defs/positive"}
              low_pitch_stop_deg: {type: number, minimum: 0, maximum: 90}
              feather_pitch_deg: {type: number, minimum: 0, maximum: 90}
              propeller_ixx_slugft2: {$ref: "#/$defs/positive"}
              throttle_lag_s: {$ref: "#/$defs/positive"}
              p_factor: {type: boolean}
              sense:
                type: array
                minItems: 2
                maxItems: 2
                items: {enum: [-1.0, 1.0]}
      published:
        type: object
        additionalProperties: false
        required: [clean_cd0]
        properties:
          clean_cd0: {$ref: "#/$defs/positive"}

  aero:
    type: object
    additionalProperties: false
    required: [section_lift_slope_factor, section_clmax, stall_blend_rate_per_rad, alpha_sweep_deg,
               polar_alpha_deg, beta_deg, rudder_deg, fin, crossflow_drag_coefficient]
    properties:
      section_lift_slope_factor:
        type: object
        additionalProperties: false
        required: [wing, htail, vtail]
        properties:
          wing: {type: number, minimum: 0.5, maximum: 1.5}
          htail: {type: number, minimum: 0.5, maximum: 1.5}
          vtail: {type: number, minimum: 0.5, maximum: 1.5}
      section_clmax:
        type: object
        additionalProperties: false
        required: [root, tip]
        properties:
          root: {type: number, exclusiveMinimum: 0, maximum: 4}
          tip: {type: number, exclusiveMinimum: 0, maximum: 4}
      stall_blend_rate_per_rad: {type: number, minimum: 5, maximum: 500}
      alpha_sweep_deg: {$ref: "#/$defs/alpha_range"}
      polar_alpha_deg: {$ref: "#/$defs/alpha_range"}
      beta_deg: {$ref: "#/$defs/table_grid"}
      rudder_deg: {$ref: "#/$defs/table_grid"}
      fin:
        type: object
        additionalProperties: false
        required: [effective_aspect_ratio_factor, clmax, alpha_clmax_deg]
        properties:
          effective_aspect_ratio_factor: {type: number, minimum: 1, maximum: 4}
          clmax: {type: number, exclusiveMinimum: 0, maximum: 2}
          alpha_clmax_deg: {type: number, exclusiveMinimum: 0, maximum: 45}
      crossflow_drag_coefficient: {type: number, exclusiveMinimum: 0, maximum: 2}

  lattice:
    type: object
    additionalProperties: false
    required: [wing, htail, vtail, components]
    properties:
      wing: {$ref: "#/$defs/panelling"}
      htail: {$ref: "#/$defs/panelling"}
      vtail: {$ref: "#/$defs/panelling"}
      components:
        description: groups of surfaces that share an AVL COMPONENT
        type: array
        minItems: 1
        items:
          type: array
          minItems: 1
          items: {enum: [wing, htail, vtail]}

  perturbed_variables:
    oneOf:
      - type: "null"
      - type: array
        items: {$ref: "#/$defs/identifier"}
        minItems: 1
        uniqueItems: true

  design_variables:
    type: object
    minProperties: 1
    propertyNames: {$ref: "#/$defs/identifier"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [low, baseline, high, unit]
      properties:
        low: {type: number}
        baseline: {type: number}
        high: {type: number}
        unit: {type: string}
        description: {type: string}

  components:
    type: object
    minProperties: 1
    maxProperties: 10
    propertyNames: {$ref: "#/$defs/identifier"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [failure_rate_per_h, repair_rate_per_h]
      properties:
        failure_rate_per_h: {$ref: "#/$defs/nonnegative"}
        repair_rate_per_h: {$ref: "#/$defs/nonnegative"}

  effectors:
    type: object
    minProperties: 1
    propertyNames:
      allOf:
        - {$ref: "#/$defs/identifier"}
        - not: {const: none}
    additionalProperties: {$ref: "#/$defs/component_set"}

  states:
    type: object
    minProperties: 1
    propertyNames: {type: string, pattern: "^(N|S[1-9][0-9]*)$"}
    additionalProperties:
      type: object
      additionalProperties: false
      required: [failed, bank_effector, yaw_effector]
      properties:
        failed:
          description: one set of failed components, or a list of sets aggregated into this state
          oneOf:
            - {$ref: "#/$defs/component_set"}
            - type: array
              minItems: 1
              items: {$ref: "#/$defs/component_set"}
        bank_effector: {$ref: "#/$defs/identifier"}
        yaw_effector: {$ref: "#/$defs/identifier"}

  mission_durations_h:
    type: array
    minItems: 1
    uniqueItems: true
    items: {$ref: "#/$defs/positive"}

  rate_perturbation_factors:
    type: array
    minItems: 2
    maxItems: 2
    items: {$ref: "#/$defs/positive"}

  scenario:
    type: object
    additionalProperties: false
    required: [duration_s, altitude_ft, airspeed_kcas, bank_deg, throttle, engine_failure_time_s,
               failed_engine, metric_window_s]
    properties:
      duration_s: {$ref: "#/$defs/positive"}
      altitude_ft: {type: number, minimum: 0, maximum: 35000}
      airspeed_kcas: {$ref: "#/$defs/positive"}
      bank_deg: {type: number, minimum: -60, maximum: 60}
      throttle: {type: number, minimum: 0, maximum: 1}
      engine_failure_time_s: {$ref: "#/$defs/nonnegative"}
      failed_engine: {enum: [left, right]}
      metric_window_s:
        type: array
        minItems: 2
        maxItems: 2
        items: {$ref: "#/$defs/nonnegative"}

  flight:
    type: object
    additionalProperties: false
    required: [dt_s, record_hz, departure]
    properties:
      dt_s: {type: number, exclusiveMinimum: 0, maximum: 0.05}
      record_hz: {type: number, minimum: 1, maximum: 1000}
      departure:
        type: object
        additionalProperties: false
        required: [max_abs_alpha_deg, max_abs_beta_deg, max_abs_rate_deg_s, min_agl_ft]
        properties:
          max_abs_alpha_deg: {$ref: "#/$defs/positive"}
          max_abs_beta_deg: {$ref: "#/$defs/positive"}
          max_abs_rate_deg_s: {$ref: "#/$defs/positive"}
          min_agl_ft: {type: number}

  tuning:
    type: object
    additionalProperties: false
    required: [zn_rule, relay_min_cycles, relay, refine, margin]
    properties:
      margin:
        type: object
        additionalProperties: false
        required: [limit_db, resolution_db]
        properties:
          limit_db: {type: number, exclusiveMinimum: 0, maximum: 40}
          resolution_db: {type: number, exclusiveMinimum: 0, maximum: 6}
      zn_rule: {enum: [classic, some_overshoot, no_overshoot]}
      relay_min_cycles: {type: integer, minimum: 2, maximum: 20}
      relay:
        type: object
        additionalProperties: false
        required: [bank, yaw, airspeed]
        properties:
          bank: {$ref: "#/$defs/relay_loop"}
          yaw: {$ref: "#/$defs/relay_loop"}
          airspeed: {$ref: "#/$defs/relay_loop"}
      refine:
        type: object
        additionalProperties: false
        required: [tolerance_rms, starts, seed, warm_start, gain_range, time_constant_s,
                   bound_margin, widen_factor, max_widenings, fallback, abandon_factor,
                   surrogate, polish]
        properties:
          tolerance_rms: {$ref: "#/$defs/per_loop_positive"}
          starts: {type: integer, minimum: 1, maximum: 1000}
          seed: {type: integer, minimum: 0}
          warm_start: {type: boolean}
          gain_range:
            type: object
            additionalProperties: false
            required: [min, max]
            properties:
              min: {$ref: "#/$defs/positive"}
              max: {$ref: "#/$defs/positive"}
          time_constant_s:
            type: object
            additionalProperties: false
            required: [min, max]
            properties:
              min: {$ref: "#/$defs/positive"}
              max: {$ref: "#/$defs/positive"}
          bound_margin: {type: number, exclusiveMinimum: 0.0, exclusiveMaximum: 0.5}
          widen_factor: {type: number, exclusiveMinimum: 1.0}
          max_widenings: {type: integer, minimum: 0, maximum: 20}
          fallback:
            type: object
            additionalProperties: false
            required: [full_authority_error, integral_time_s, derivative_time_s]
            properties:
              full_authority_error: {$ref: "#/$defs/per_loop_positive"}
              integral_time_s: {$ref: "#/$defs/positive"}
              derivative_time_s: {$ref: "#/$defs/positive"}
          abandon_factor: {type: number, exclusiveMinimum: 1.0}
          surrogate:
            type: object
            additionalProperties: false
            required: [dt_s, screen_points, distinct, step, step_min, max_passes, candidates]
            properties:
              dt_s: {type: number, exclusiveMinimum: 0, maximum: 0.05}
              screen_points: {type: integer, minimum: 1, maximum: 100000}
              distinct: {type: number, minimum: 0.0, maximum: 1.0}
              step: {type: number, exclusiveMinimum: 0.0, maximum: 0.5}
              step_min: {type: number, exclusiveMinimum: 0.0, maximum: 0.5}
              max_passes: {type: integer, minimum: 0, maximum: 10000}
              candidates: {type: integer, minimum: 1, maximum: 1000}
          polish:
            type: object
            additionalProperties: false
            required: [starts, step, step_min, decrease, resolution, max_flights]
            properties:
              starts: {type: integer, minimum: 1, maximum: 1000}
              step: {type: number, exclusiveMinimum: 0.0, maximum: 0.5}
              step_min: {type: number, exclusiveMinimum: 0.0, maximum: 0.5}
              decrease: {type: number, minimum: 0.0, exclusiveMaximum: 1.0}
              resolution: {type: number, minimum: 0.0, maximum: 1.0}
              max_flights: {type: integer, minimum: 1, maximum: 1000000}

  report:
    type: object
    additionalProperties: false
    required: [sensitivity_durations_h, time_history_case]
    properties:
      sensitivity_durations_h:
        type: object
        additionalProperties: false
        required: [eg_ps, eg_phi_dev, ea]
        properties:
          eg_ps: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1}
          eg_phi_dev: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1}
          ea: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1}
      time_history_case:
        type: object
        additionalProperties: false
        required: [geometry, state]
        properties:
          geometry: {type: string}
          state: {type: string}

  published:
    type: object
    additionalProperties: false
    required: [state_probabilities_percent, table2]
    properties:
      state_probabilities_percent:
        type: object
        required: [durations_h]
        properties:
          durations_h: {type: array, items: {$ref: "#/$defs/positive"}, minItems: 1}
        additionalProperties: {type: array, items: {type: string, pattern: "^(<)?[0-9.]+$"}}
      table2:
        description: the paper's Table 2, each entry with its unit as printed
        type: object
        additionalProperties: false
        required: [CLa, CL0, Cma, Cm0, Cmq, Cmde, Cnb, Clb, Clp, Clda, Cnr, Cndr]
        patternProperties:
          "^C": {$ref: "#/$defs/table2_entry"}

  anchoring:
    description: the flight model's derivatives anchored to the paper's Table 2 by increments
    type: object
    additionalProperties: false
    required: [table2]
    properties:
      table2: {type: boolean}

  variants:
    description: >-
      model variants, each an overlay of this config run beside the main model
      (docs/method.md#model-variants); each is validated as the config is
      (msda.config.with_overlay, msda.variants)
    type: object
    propertyNames: {pattern: "^[a-z][a-z0-9_]*$"}
    additionalProperties: {type: object}

  comparison:
    description: the comparison of the variants with the main model (docs/method.md#the-comparison)
    type: object
    additionalProperties: false
    required: [top_sensitivities, attribution]
    properties:
      top_sensitivities: {type: integer, minimum: 1}
      attribution:
        type: object
        additionalProperties: false
        required: [disagreements, max_measurements]
        properties:
          disagreements: {type: integer, minimum: 0}
          max_measurements: {type: integer, minimum: 0}

  reachability:
    type: object
    additionalProperties: false
    required: [state_scales, step_study_ratio, secant_input_fraction]
    properties:
      state_scales:
        type: object
        additionalProperties: false
        required: [velocity_fps, rate_rad_s, angle_rad, position_ft]
        properties:
          velocity_fps: {$ref: "#/$defs/positive"}
          rate_rad_s: {$ref: "#/$defs/positive"}
          angle_rad: {$ref: "#/$defs/positive"}
          position_ft: {$ref: "#/$defs/positive"}
      step_study_ratio: {$ref: "#/$defs/fraction"}
      secant_input_fraction: {type: number, exclusiveMinimum: 0, maximum: 1}

  checks:
    type: object
    additionalProperties: false
    required: [stall, vmca, climb]
    properties:
      stall:
        type: object
        additionalProperties: false
        required: [altitude_ft, throttle, published_kcas, target_percent]
        properties:
          altitude_ft: {type: number, minimum: -2000, maximum: 36000}
          throttle: {type: number, minimum: 0, maximum: 1}
          published_kcas: {$ref: "#/$defs/positive"}
          target_percent: {$ref: "#/$defs/positive"}
      vmca:
        type: object
        additionalProperties: false
        required: [altitude_ft, bank_deg, throttle, cg_mac_fraction, published_kcas,
                   target_percent, search]
        properties:
          altitude_ft: {type: number, minimum: -2000, maximum: 36000}
          bank_deg: {type: number, minimum: 0, maximum: 15}
          throttle: {type: number, exclusiveMinimum: 0, maximum: 1}
          cg_mac_fraction: {type: number, minimum: -0.5, maximum: 1.0}
          published_kcas: {$ref: "#/$defs/positive"}
          target_percent: {$ref: "#/$defs/positive"}
          search:
            type: object
            additionalProperties: false
            required: [start_stall_ratio, floor_stall_ratio, step_kt]
            properties:
              start_stall_ratio: {type: number, exclusiveMinimum: 0, maximum: 3}
              floor_stall_ratio: {type: number, exclusiveMinimum: 0, maximum: 3}
              step_kt: {type: number, exclusiveMinimum: 0, maximum: 20}
      climb:
        type: object
        additionalProperties: false
        required: [altitude_ft, airspeed_kcas, published_fpm, target_percent]
        properties:
          altitude_ft: {type: number, minimum: -2000, maximum: 36000}
          airspeed_kcas: {$ref: "#/$defs/positive"}
          published_fpm:
            type: object
            additionalProperties: false
            required: [both_engines, one_engine]
            properties:
              both_engines: {$ref: "#/$defs/positive"}
              one_engine: {$ref: "#/$defs/positive"}
          target_percent: {$ref: "#/$defs/positive"}

  acknowledged_unusual:
    description: >
      ids of msda.plausibility rules whose "unusual" warning has been read and is accepted
      (config/README.md lists the rules)
    type: array
    items: {type: string}
    uniqueItems: true

  safety:
    type: object
    additionalProperties: false
    required: [min_ps_fpm, max_phi_dev_deg]
    properties:
      min_ps_fpm: {type: number}
      max_phi_dev_deg: {$ref: "#/$defs/positive"}

  validity:
    type: object
    minProperties: 1
    propertyNames: {$ref: "#/$defs/identifier"}
    additionalProperties:
      type: object
      additionalProperties: false
      minProperties: 1
      properties:
        alpha_deg: {$ref: "#/$defs/validity_bounds"}
        beta_deg: {$ref: "#/$defs/validity_bounds"}
