# msda study configuration: the Beechcraft Super King Air 200 multistate design study
# (Agte, Borer & de Weck, J. Aircraft 49(3), 2012). See ../README.md and config/README.md.
# Every quantity carries its unit in its name. Validated against config/schema.yaml.

# ---------------------------------------------------------------------------------------
# The baseline aircraft. The eleven quantities perturbed by the study live under
# `design_variables` (their baseline values are the aircraft's); everything here is held
# fixed while one design variable moves.
aircraft:
  name: KingAir200
  max_takeoff_weight_lb: 12500.0
  overall_length_ft: 43.8         # published; the geometry is checked against it
  wing:
    # A single trapezoid of the design area and span. The real wing's root chord of about
    # 9 ft includes the inboard leading-edge extension, which is not modelled.
    taper_ratio: 0.47
    dihedral_deg: 6.0
    sweep_chord_fraction: 0.25    # wing_sweep is the sweep of this chord line
    root_ref_x_ft: 16.4           # x of the root's sweep-line point (the wing attachment)
    root_z_ft: -1.6               # low wing
    root_incidence_deg: 3.8       # published King Air rigging, washing out to the tip
    tip_incidence_deg: -0.1
    airfoil_root: "23018"
    airfoil_tip: "23012"
    aileron_span_fraction: [0.6, 0.97]
  horizontal_tail:
    taper_ratio: 0.5
    le_sweep_deg: 20.0
    dihedral_deg: 0.0
    incidence_deg: -1.0
    root_le_offset_x_ft: 0.0      # T-tail: root leading edge at the fin tip's
    airfoil: "0012"
  vertical_tail:
    # The paper's 116.8 ft2 "vertical tail area" read as both sides of the fin: the
    # one-sided planform the lattice sees is this factor times the design variable.
    planform_area_per_design_area: 0.5
    taper_ratio: 0.6
    le_sweep_deg: 38.0
    root_le_x_ft: 31.5
    root_z_ft: 1.8
    airfoil: "0012"
  fuselage:
    length_ft: 41.0
    diameter_ft: 5.4              # the published width, taken as an equivalent round body
    nose_length_ft: 8.0
    tail_length_ft: 16.0
    tail_radius_ft: 0.4
  nacelles:
    propeller_ahead_of_wing_le_ft: 4.9  # propeller plane, ahead of the wing LE at the engine station
    z_ft: -1.3
    length_ft: 13.0
    diameter_ft: 2.6
    nose_length_ft: 2.5
    tail_length_ft: 5.0
  engines:
    count: 2
    model: PT6A-41
    power_shp: 850.0
    propeller_diameter_in: 98.0
    propeller_blades: 3
    propeller_rpm: 2000.0
  mass:
    # Sizing inputs of Raymer's general-aviation group-weight equations (see msda.aircraft.mass)
    ultimate_load_factor: 4.75        # 1.5 x FAR 23 normal-category limit 2.1 + 24000/(W + 10000)
    design_cruise_altitude_ft: 25000.0
    design_cruise_speed_ktas: 289.0   # published maximum cruise speed
    max_mach: 0.52                    # published Mmo
    fuel_capacity_lb: 3645.0          # 544 US gal usable
    fuel_density_lb_gal: 6.7
    integral_fuel_fraction: 0.3
    fuel_tanks: 10
    pressurized_volume_ft3: 500.0
    cabin_pressure_differential_psi: 6.0
    landing_load_factor: 4.5          # ultimate: 1.5 x gear load factor 3
    main_gear_length_in: 36.0
    nose_gear_length_in: 30.0
    engine_dry_weight_lb: 403.0       # PT6A-41
    uninstalled_avionics_lb: 300.0
    # where the items sit (ft aft of the nose, or relative to the propeller plane)
    cabin_x_ft: [7.0, 27.0]           # cockpit front to aft pressure bulkhead
    avionics_x_ft: 4.0
    nose_gear_x_ft: 5.0
    engine_cg_aft_of_propeller_ft: 3.0
    engine_length_ft: 5.6
    engine_radius_ft: 0.8
    main_gear_aft_of_propeller_ft: 6.5
    wing_tank_span_fraction: [0.1, 0.85]
    loading:
      people: 8
      crew_lb: 340.0                  # two pilots
      crew_x_ft: 9.0
      payload_lb: 1550.0              # six passengers at 170 lb and 530 lb of baggage
      fuel_lb: 3645.0                 # full tanks: the study flies at about maximum weight
  drag:
    # Component drag buildup (Raymer ch. 12); see msda.aircraft.drag
    roughness_ft: 2.08e-5               # smooth paint (Raymer Table 12.5)
    laminar_fraction: {wing: 0.10, htail: 0.10, vtail: 0.10, fuselage: 0.05, nacelles: 0.0}
    interference: {wing: 1.0, htail: 1.05, vtail: 1.05, fuselage: 1.0, nacelles: 1.5}
    max_thickness_x: 0.30               # NACA 230xx and 00xx: maximum thickness at 30% chord
    fuselage_upsweep_deg: 8.0
    comparison_condition: {altitude_ft: 25000.0, tas_kt: 289.0}  # cruise, for the published CD0
    # What a smooth buildup leaves out, each a drag area D/q (ft2) on its component: a fixed
    # `drag_area_ft2`, or `fraction_of_component` of that component's buildup drag. They
    # replace Raymer's lump 5-10 % for leakage and protuberances. Sources and arithmetic:
    # docs/calibration.md#the-missing-drag; [est] marks an input estimated, not published.
    excrescences:
      # deflated pneumatic boots, flush-attached: +10 % of the smooth section's drag (Robinson,
      # "The drag of inflatable rubber de-icers", NACA, 1938), on the 90 % of the wing's exposed
      # leading edge the nacelles leave free, and on the horizontal tail's whole span
      deicing_boots_wing: {component: wing, fraction_of_component: 0.09}
      deicing_boots_htail: {component: htail, fraction_of_component: 0.10}
      # two PT6A intakes: spillage and lip at the cruise mass-flow ratio, CD 0.1 on a capture
      # area of 0.5 ft2 each [est] (Hoerner, Fluid-Dynamic Drag, 1965, inlets)
      engine_inlets: {component: nacelles, drag_area_ft2: 0.10}
      # four exhaust stacks: bluff protuberances, CD 0.5 (Hoerner's 0.8 for a blunt stub, the
      # base partly filled by the jet) on 0.15 ft2 of frontal area each [est]
      exhaust_stacks: {component: nacelles, drag_area_ft2: 0.30}
      # two oil coolers: momentum loss D = m V (1 - Ve/V), m = Q/(cp dT), Q = 2 % of 850 shp,
      # dT = 30 K, Ve/V = 0.5 [est]: D/q = m/(rho V) = 0.056 ft2 each (the same at cruise and
      # at the study's 5,000 ft, 140 KCAS, where rho V is alike)
      oil_coolers: {component: nacelles, drag_area_ft2: 0.11}
      # antennas, lights, static ports, vents, wicks, stall strips: the "other components" of
      # Gudmundsson's SR22 drag buildup, 0.0253 m2 (General Aviation Aircraft Design, 2013,
      # ch. 15), for a twin turboprop that carries more of them likely low
      antennas_and_protuberances: {component: fuselage, drag_area_ft2: 0.27}
      # unsealed control-surface and flap gaps, hinges and tracks: +3 % of the surface's drag
      # [est]
      gaps_wing: {component: wing, fraction_of_component: 0.03}
      gaps_htail: {component: htail, fraction_of_component: 0.03}
      gaps_vtail: {component: vtail, fraction_of_component: 0.03}
      # cabin pressurization and ventilation air: 20 lb/min taken aboard at flight speed and
      # dumped at rest, D/q = 2 m/(rho V) [est]
      cabin_air: {component: fuselage, drag_area_ft2: 0.04}
  jsbsim:
    # the flight model's effectors and propulsion (msda.aircraft.jsbsim_model explains each)
    # deg, AVL signs (trailing edge down positive); King Air 200 travel (CAE SimuFlite King
    # Air 200 training material, flight-controls chapter)
    control_limits:
      elevator_deg: [-20.0, 14.0]       # 20 deg up, 14 down
      aileron_deg: [-21.0, 21.0]        # antisymmetric equivalent of 25 deg up / 17 down: (25 + 17)/2
      rudder_deg: [-25.0, 25.0]         # standard light-twin value, no public figure
      # a standard rate for manual cable-driven surfaces (the rudder's pneumatic boost does
      # not make it faster)
      elevator_rate_deg_s: 60.0
      aileron_rate_deg_s: 60.0
      rudder_rate_deg_s: 60.0
    propulsion:
      governor_min_rpm: 1600.0
      low_pitch_stop_deg: 12.0
      feather_pitch_deg: 88.0
      propeller_ixx_slugft2: 10.0
      throttle_lag_s: 1.0               # assumed gas-generator time constant near full power
      p_factor: true
      sense: [1.0, 1.0]                 # both propellers clockwise seen from behind
  published:
    # Public King Air 200 figures used only as checks; nothing is tuned to them
    # (docs/method.md#public-king-air-200-data). The flight checks are under `checks`.
    clean_cd0: 0.0325

# Whole-aircraft aerodynamics (msda.aircraft.aero).
aero:
  # Section lift slope over 2 pi (AVL's CLAF): measured NACA 230xx and 0012 sections lift at
  # about 0.10-0.11 per deg at Re 6e6 (Abbott & von Doenhoff), a little under thin-airfoil
  # theory, not the 1 + 0.77 t/c of inviscid thickness theory.
  section_lift_slope_factor: {wing: 0.95, htail: 0.98, vtail: 0.98}
  # Section maximum lift, smooth, Re 6e6-9e6 (Abbott & von Doenhoff, appendix IV): the
  # critical-section method stalls the wing where the first section reaches its value.
  section_clmax: {root: 1.6, tip: 1.75}
  stall_blend_rate_per_rad: 40.0      # sharpness of the blend to the flat-plate curves
  alpha_sweep_deg: [-6.0, 14.0, 2.0]  # lattice solutions tabulated versus alpha: start, stop, step
  polar_alpha_deg: [-30.0, 40.0, 1.0]
  # Static forces at large sideslip (docs/method.md#forces-at-large-sideslip): the tables
  # JSBSim interpolates run over these sideslip and rudder angles, mirrored to negative ones
  # (the lattice's alphas above). Fine near zero: JSBSim interpolates linearly, so the first
  # step sets the slope at zero, and the bodies' viscous side force (sin b |sin b|) moves that
  # secant by 0.4 % at 0.25 deg. The sideslip ends where a flight departs (flight.departure),
  # the rudder at its travel (aircraft.jsbsim.control_limits); msda.config checks both.
  beta_deg: [0.0, 0.25, 0.5, 1.0, 2.0, 3.0, 4.0, 6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0,
             22.0, 24.0, 26.0, 28.0, 30.0]
  rudder_deg: [0.0, 1.0, 2.5, 5.0, 7.5, 10.0, 12.5, 15.0, 20.0, 25.0]
  # The fin's stall (msda.aircraft.fin). Its effective aspect ratio over its geometric one:
  # the T-tail's end plate and the body, DATCOM 5.3.1.1 (Roskam, Airplane Design VI, Figs.
  # 10.14-10.16): 1.37 x 1.21 x (1 + 0.92 x 0.65) = 2.6 on the panel extended to the centre
  # line, over the geometric 1.19. Maximum lift and its angle: DATCOM 4.1.3.4, the
  # low-aspect-ratio method (Figs. 4.1.3.4-23 to -25, Digital DATCOM's tables) for A 2.6,
  # taper 0.6, 38 deg leading-edge sweep, NACA 0012 (leading-edge parameter 3.2 % chord, the
  # chart's bluntest curve held). The lattice's lift is kept; DATCOM's curve gives its shape.
  fin:
    effective_aspect_ratio_factor: 2.2
    clmax: 0.84
    alpha_clmax_deg: 22.0
  # Crossflow drag of a circular cylinder for the bodies' viscous side force, DATCOM Fig.
  # 4.2.1.2-35b at crossflow Mach numbers below 0.2 (subcritical; at the crossflow Reynolds
  # numbers of a 5.4 ft fuselage, 1e6 to 4e6, a smooth cylinder would give 0.3-0.7)
  crossflow_drag_coefficient: 1.2

# Vortex-lattice panelling per surface (chordwise and spanwise panels, and AVL's Sspace: 1.0
# cosine spacing), and which surfaces form one AVL COMPONENT (a finite vortex core acts only
# between different components, as in AVL by default).
lattice:
  wing: {nchord: 10, nspan: 36, sspace: 1.0}
  htail: {nchord: 6, nspan: 14, sspace: 1.0}
  vtail: {nchord: 6, nspan: 12, sspace: 1.0}
  components: [[wing], [htail], [vtail]]

# Which design variables get their low and high geometries; null = all of them (the study's
# 23 geometries). The others stay at their baseline level.
perturbed_variables: null

# ---------------------------------------------------------------------------------------
# The paper's Table 4. Control-surface variables are the control-surface chord fraction
# (docs/method.md#design-variables): `low` is the smaller surface, the hinge line moved aft.
design_variables:
  wing_area:      {low: 272.7,  baseline: 303.0,  high: 333.3,  unit: ft2, description: wing reference area}
  wing_span:      {low: 49.05,  baseline: 54.0,   high: 59.95,  unit: ft,  description: wing span}
  htail_area:     {low: 65.7,   baseline: 73.0,   high: 80.3,   unit: ft2, description: horizontal tail area}
  htail_span:     {low: 16.51,  baseline: 18.3,   high: 20.17,  unit: ft,  description: horizontal tail span}
  vtail_area:     {low: 105.12, baseline: 116.8,  high: 128.48, unit: ft2, description: vertical tail area}
  vtail_height:   {low: 7.5,    baseline: 8.33,   high: 9.16,   unit: ft,  description: vertical tail height}
  engine_y:       {low: 7.72,   baseline: 8.58,   high: 9.44,   unit: ft,  description: spanwise engine location}
  aileron_chord:  {low: 0.153,  baseline: 0.23,   high: 0.307,  unit: chord fraction, description: aileron chord}
  elevator_chord: {low: 0.23,   baseline: 0.30,   high: 0.37,   unit: chord fraction, description: elevator chord}
  rudder_chord:   {low: 0.175,  baseline: 0.25,   high: 0.325,  unit: chord fraction, description: rudder chord}
  wing_sweep:     {low: 0.0,    baseline: 4.0,    high: 15.0,   unit: deg, description: wing sweep}

# ---------------------------------------------------------------------------------------
# Reliability (docs/method.md#markov-model). Rates per flight hour; a repair rate of 0 is
# none. The engine rate is doubled (1.6e-5) because losing either engine is folded into the
# one engine modelled.
components:
  rudder:  {failure_rate_per_h: 2.0e-6, repair_rate_per_h: 0.0}
  aileron: {failure_rate_per_h: 2.0e-6, repair_rate_per_h: 0.0}
  engine:  {failure_rate_per_h: 1.6e-5, repair_rate_per_h: 0.0}

# Which components each effector needs; a state may only close a loop with an effector
# whose components are all working.
effectors:
  aileron: [aileron]
  rudder: [rudder]
  differential_thrust: [engine]

# The eight aggregated states of the paper's Table 3 (docs/method.md#failure-states; loops:
# docs/method.md#loops-per-state). `failed` is the set of failed
# components; every subset of `components` must belong to exactly one state (a state may
# aggregate several subsets by giving a list of lists). `none` leaves a loop open.
states:
  N:  {failed: [],                        bank_effector: aileron,             yaw_effector: rudder}
  S1: {failed: [engine],                  bank_effector: aileron,             yaw_effector: rudder}
  S2: {failed: [rudder],                  bank_effector: aileron,             yaw_effector: differential_thrust}
  S3: {failed: [aileron],                 bank_effector: rudder,              yaw_effector: differential_thrust}
  S4: {failed: [aileron, engine],         bank_effector: rudder,              yaw_effector: none}
  S5: {failed: [rudder, engine],          bank_effector: aileron,             yaw_effector: none}
  S6: {failed: [rudder, aileron],         bank_effector: differential_thrust, yaw_effector: none}
  S7: {failed: [rudder, aileron, engine], bank_effector: none,                yaw_effector: none}

# Mission durations T (h) for expected performance and availability.
mission_durations_h: [8.0, 20000.0, 43800.0]

# Failure-rate sensitivities: each component's rate is scaled by these factors at the
# baseline geometry (a central difference, docs/method.md#sensitivities).
rate_perturbation_factors: [0.9, 1.1]

# ---------------------------------------------------------------------------------------
# The flight scenario (docs/method.md#flight-scenario).
scenario:
  duration_s: 60.0
  altitude_ft: 5000.0
  airspeed_kcas: 140.0
  bank_deg: 30.0            # positive = right wing down
  throttle: 1.0
  engine_failure_time_s: 10.0
  failed_engine: left
  metric_window_s: [40.0, 60.0]

# Integration, recording and what counts as a departure (docs/method.md#departures).
flight:
  dt_s: 0.008333333333333333      # 1/120 s, JSBSim's default rate
  record_hz: 10.0
  departure:
    max_abs_alpha_deg: 30.0       # the lattice's data end past stall; beyond, the model is not valid
    max_abs_beta_deg: 30.0
    max_abs_rate_deg_s: 120.0
    min_agl_ft: 0.0

# Ziegler-Nichols gains from relay experiments (msda.tuning.relay). Relay amplitudes are in
# the effector's unit: rad of deflection, or throttle fraction for differential thrust.
tuning:
  zn_rule: classic                # classic, some_overshoot or no_overshoot
  relay_min_cycles: 3
  # per loop: hysteresis in the error's unit, run length and the time after which the
  # limit cycle is measured (the airspeed loop's cycle is slow, about 12 s)
  relay:
    bank:
      hysteresis: 0.2             # deg
      duration_s: 30.0
      settle_s: 10.0
      amplitude: {aileron: 0.087, rudder: 0.035, differential_thrust: 0.3}
    yaw:
      hysteresis: 0.02            # deg
      duration_s: 30.0
      settle_s: 10.0
      amplitude: {rudder: 0.052, differential_thrust: 0.2}
    airspeed:
      hysteresis: 0.2             # kt
      duration_s: 80.0
      settle_s: 20.0
      amplitude: {elevator: 0.035}
  # Refinement of the Ziegler-Nichols gains to a verified local optimum (msda.tuning.refinement,
  # docs/method.md#refinement): a global multi-start search on the linear surrogate, then a
  # pattern search in JSBSim at the study's step that ends on a failed poll along the gains
  # and along as many turned directions. A loop is
  # refined when its RMS error over the metric window exceeds its tolerance; the defaults
  # are the autopilot hold limits of MIL-F-9490D (roll attitude +/-1 deg, sideslip in a
  # coordinated turn 2 deg, airspeed +/-5 kt), applied as RMS.
  refine:
    tolerance_rms: {bank: 1.0, yaw: 2.0, airspeed: 5.0}   # deg, deg, kt
    starts: 10                    # surrogate pattern searches per refined loop (best distinct screened points)
    seed: 20120501                # with the case's name, seeds each loop's screening points
    warm_start: true              # also start from the baseline geometry's optimum (same state)
    # the controller's five parameters (docs/method.md#refinement): the PID magnitudes with
    # the filter's static gain folded in, within this range x the Ziegler-Nichols (or the
    # fallback's) magnitudes, and the lead-lag's zero and pole time constants; searched in
    # logarithm, the Ziegler-Nichols point (identity filter) in the middle
    gain_range: {min: 0.01, max: 100.0}
    time_constant_s: {min: 0.01, max: 100.0}
    bound_margin: 0.02            # an optimum this close (normalized) to an upper bound is on it (0.08 decades)
    widen_factor: 2.0             # a bound the optimum sits on is multiplied by this
    max_widenings: 2              # per loop
    # bounds of a loop the relay could not tune: kp commands the effector's whole authority
    # at this error (deg, deg, kt), ki = kp / integral_time_s, kd = kp * derivative_time_s
    fallback:
      full_authority_error: {bank: 10.0, yaw: 5.0, airspeed: 10.0}
      integral_time_s: 2.0
      derivative_time_s: 1.0
    abandon_factor: 10.0          # a candidate start's flight stops once proven this x worse than the best
    surrogate:                    # the global stage (msda.tuning.surrogate)
      dt_s: 0.016666666666666666  # its step, 1/60 s; JSBSim at the study's step decides
      screen_points: 256          # uniform random points the starts are chosen from
      distinct: 0.1               # starts and candidates at least this far apart (normalized, max-norm)
      step: 0.1                   # first poll step of its pattern searches (normalized)
      step_min: 0.0125            # their last
      max_passes: 12              # batched polls per search
      candidates: 10              # distinct surrogate optima flown in JSBSim (all of them, at most)
    polish:                       # the JSBSim stage, at the study's step (flight.dt_s)
      starts: 3                   # the best distinct points flown, polished best first; the lowest optimum wins
      step: 0.008                 # first poll step (normalized: 0.032 decades, a ratio of 1.077)
      step_min: 0.001             # the convergence test's resolution: failed polls at this step (a ratio of 1.0093)
      decrease: 1.0e-4            # a poll point must lower J by this (relative) to count,
      resolution: 0.001           # and by the J of an RMS error of this x the loop's tolerance
      max_flights: 1000           # JSBSim flights per loop; spent before the result is certified, it is not converged
  # The gain margin of each refined loop's final gains (msda.tuning.margins,
  # docs/method.md#gain-margin): its PID gains times a factor up and down, flown in JSBSim,
  # the largest factor that does not depart found by bisection. MIL-F-9490D asks 6 dB of
  # gain margin of a flight control loop; a margin below it is named in the summary.
  margin:
    limit_db: 6.0                 # the largest factor tried, up and down (dB)
    resolution_db: 0.1            # the bisection's bracket at its end (dB)

# Reachability of the linearized aircraft (msda.linear.reachability, docs/method.md#reachability). The
# state is scaled by what counts as a significant change of each quantity, the inputs by
# their authority; the distance to the nearest unreachable pair is judged against the linear
# model's own error, measured per geometry (rule linear_error), not against a set tolerance.
reachability:
  state_scales: {velocity_fps: 10.0, rate_rad_s: 0.1, angle_rad: 0.1, position_ft: 100.0}
  step_study_ratio: 0.1         # the step study linearizes again at this x the steps
  secant_input_fraction: 0.2    # secant slopes over the state scales and this x each input's authority

# Checks of the flight model against public King Air 200 figures (docs/calibration.md,
# docs/method.md#public-king-air-200-data): compared, never tuned to. All at the maximum
# take-off weight (aircraft.max_takeoff_weight_lb, 12,500 lb), gear and flaps up.
checks:
  stall:                        # 1-g stall, flaps up, idle (msda.qualities.stall_speed)
    altitude_ft: 0.0
    throttle: 0.0               # idle: the electric engine's zero shaft power
    published_kcas: 102.0       # 102 KCAS (99 KIAS)
    target_percent: 5.0
  vmca:                         # static minimum control speed, either engine failed (msda.qualities.vmca)
    altitude_ft: 0.0
    bank_deg: 5.0               # 14 CFR 23.149(a): at most 5 deg toward the operating engine
    throttle: 1.0               # take-off power on the operating engine
    # aft CG limit: 196.4 in aft of the datum on the 70.0 in MAC from 171.23 in (King Air 200
    # weight and balance envelope at 12,500 lb; see docs/calibration.md#minimum-control-speed)
    cg_mac_fraction: 0.36
    published_kcas: 91.0        # 91 KCAS (86 KIAS), one engine suddenly inoperative
    target_percent: 10.0
    # the downward speed search: from start x VS to floor x VS in steps of step_kt
    search: {start_stall_ratio: 1.3, floor_stall_ratio: 0.6, step_kt: 5.0}
  climb:                        # straight climbs at full throttle (msda.qualities.steady)
    altitude_ft: 0.0
    airspeed_kcas: 122.0        # VYSE, 122 KCAS (121 KIAS), published for one engine inoperative
    published_fpm: {both_engines: 2450.0, one_engine: 740.0}   # one engine: its propeller feathered
    target_percent: 10.0

# The paper's published outcome the summary compares with: its Table 5, the state
# probabilities in percent exactly as printed, at its three mission durations
# (docs/method.md#table-5-reproduction).
published:
  # The paper's Table 2: the derivatives its calibrated baseline gives, each with its unit as
  # printed. The table labels every entry per rad, but its three control derivatives have the
  # magnitude AVL prints per degree of deflection (docs/calibration.md#table-2-entry-by-entry);
  # signs are AVL's, which msda uses. Compared in docs/calibration.md; the flight model is
  # anchored to it only where `anchoring.table2` says so.
  table2:
    CLa:  {value: 5.27, unit: per_rad}
    CL0:  {value: 0.296, unit: none}
    Cma:  {value: -0.541, unit: per_rad}
    Cm0:  {value: 0.134, unit: none}
    Cmq:  {value: -33.9, unit: per_rad}
    Cmde: {value: -0.0422, unit: per_deg}
    Cnb:  {value: 0.0454, unit: per_rad}
    Clb:  {value: -0.119, unit: per_rad}
    Clp:  {value: -0.559, unit: per_rad}
    Clda: {value: -0.00457, unit: per_deg}
    Cnr:  {value: -0.132, unit: per_rad}
    Cndr: {value: 0.00138, unit: per_deg}
  state_probabilities_percent:
    durations_h: [8.0, 20000.0, 43800.0]
    N:  ["99.9", "67.0", "41.6"]
    S1: ["0.01", "25.3", "42.3"]
    S2: ["<0.001", "2.7", "3.8"]
    S3: ["<0.001", "2.7", "3.8"]
    S4: ["<0.001", "1.0", "3.9"]
    S5: ["<0.001", "1.0", "3.9"]
    S6: ["<0.001", "0.1", "0.35"]
    S7: ["<0.001", "0.04", "0.35"]

# What the report draws: the mission durations side by side in each expected value's
# sensitivity figure (the paper's Figs. 11-13: 8 h beside 20,000 h, E_A also five years), and
# the case whose whole time history is drawn (results/figures/case_history.png).
report:
  sensitivity_durations_h:
    eg_ps: [8.0, 20000.0]
    eg_phi_dev: [8.0, 20000.0]
    ea: [8.0, 20000.0, 43800.0]
  time_history_case: {geometry: baseline, state: S5}

# A case is safe when both hold over the metric window.
safety:
  min_ps_fpm: 200.0
  max_phi_dev_deg: 5.0

# Plausibility (msda.plausibility, config/README.md#plausibility): every geometry and the
# scenario are checked before any job; impossible values are refused, unusual ones warned
# about. List here the ids of the warnings you have read and accept (e.g. [wing_sweep] for
# a jet's swept wing), so that they are no longer printed.
acknowledged_unusual: []

# The flight model's derivatives anchored to the paper's Table 2: each geometry's Table 2
# entries are Table 2's value plus msda's own increment from the baseline, in dimensional
# form (docs/method.md#table-2-anchoring); read by the aircraft rule, downstream of the
# lattice. Off for the study; the model variant `paper_table2` turns it on.
anchoring:
  table2: false

# Model variants (docs/method.md#model-variants): each an overlay of this config, merged into
# it key by key (as a --configfile is: a mapping merges, any other value replaces; an overlay
# cannot delete a key), validated as this config is before any job runs. `snakemake` runs
# the main model into results/ and each variant into results/variants/<name>/, rerunning
# only the rules whose config the overlay changes and what reads their outputs; the rest is
# read from results/. A variant may not change the geometry or state ids, `report`,
# `variants` or `comparison`. E.g. the bodies' crossflow drag at the low end of DATCOM's
# range, which reruns the lattice: `crossflow_low: {aero: {crossflow_drag_coefficient: 0.5}}`.
variants:
  # the paper's aircraft: every geometry's Table 2 derivatives anchored to the paper's
  # Table 2 by msda's increments (docs/method.md#table-2-anchoring)
  paper_table2:
    anchoring: {table2: true}

# The comparison of every variant with the main model (docs/method.md#the-comparison):
# results/variants/comparison.parquet, comparison.png and summary.md.
comparison:
  top_sensitivities: 6            # per expected value, drawn side by side (the largest in any model)
  # The largest disagreements between a variant that anchors to Table 2 and the main model,
  # each measured one Table 2 entry at a time: that entry alone anchored, the case's aircraft
  # built, tuned and flown. The budget is a count of such measurements, not seconds, so that
  # the same config gives the same file on any machine; entries past it are listed as not
  # measured.
  attribution:
    disagreements: 3
    max_measurements: 36

# Where each method of the aerodynamic model holds (docs/method.md#range-of-validity). A
# flight that leaves a range keeps its verdict, flagged: `valid` false in its summary and the
# performance table, named in summary.md, marked in the bank-versus-Ps figure. Per method,
# `alpha_deg` and `beta_deg` as [low, high] in deg (a missing one is unbounded); a bound is a
# number, null (none) or a quantity of each geometry's aero stage, -name for its negative:
# alpha_stall_deg, fin_stall_beta_deg, table_alpha_min_deg / _max_deg and
# table_beta_min_deg / _max_deg (the extent of its (alpha, beta) tables).
validity:
  lattice:                # vortex lattice: attached flow, below the wing's stall
    alpha_deg: [null, alpha_stall_deg]
  tables:                 # JSBSim's tables hold their end values beyond their extent
    alpha_deg: [table_alpha_min_deg, table_alpha_max_deg]
    beta_deg: [table_beta_min_deg, table_beta_max_deg]
  crossflow:              # DATCOM 4.2.1.2: no subsonic test above a 60 deg crossflow angle
    beta_deg: [-60.0, 60.0]
