$schema: "https://json-schema.org/draft/2020-12/schema"
title: repro workflow configuration
description: Physical and numerical parameters of the repro workflow; SI units unless stated.
type: object
additionalProperties: false
required: [profile, seed, profiles, ch4_levitation, ch3_proxops, airbearing, ch2_thrust, ch2_linear, coulomb]

$defs:
  positive:
    type: number
    exclusiveMinimum: 0
  range:
    description: "[low, high], both > 0 and low < high"
    type: array
    minItems: 2
    maxItems: 2
    items: {type: number, exclusiveMinimum: 0}
  sizes:
    description: Run sizes of one profile, one block per area.
    type: object
    additionalProperties: false
    required: [ch4_levitation, ch3_proxops, airbearing, ch2_thrust, ch2_linear, coulomb]
    properties:
      coulomb: {$ref: "#/$defs/sizes_coulomb"}
      ch2_linear: {$ref: "#/$defs/sizes_ch2_linear"}
      ch4_levitation: {$ref: "#/$defs/sizes_ch4_levitation"}
      ch2_thrust: {$ref: "#/$defs/sizes_ch2_thrust"}
      ch3_proxops: {$ref: "#/$defs/sizes_ch3_proxops"}
      airbearing: {$ref: "#/$defs/sizes_airbearing"}
  sizes_coulomb:
    type: object
    additionalProperties: false
    required: [radial_nodes, along_track_nodes, non_natural_nodes, family_nodes, family_separations]
    properties:
      radial_nodes: {type: integer, minimum: 10, description: LGL nodes of the radial expansion/contraction solves (count).}
      along_track_nodes: {type: integer, minimum: 10, description: LGL nodes of the radial to along-track solves (count).}
      non_natural_nodes: {type: integer, minimum: 36, description: LGL nodes of the Figs. 6 and 8 non-natural min-time solves (count; at least 36, six segments of 6 when the close-approach knotting is refined).}
      family_nodes: {type: integer, minimum: 10, description: LGL nodes of the Figs. 7-8 family solves (count).}
      family_separations:
        description: Final separations of the radial to along-track family (m).
        type: array
        minItems: 1
        items: {$ref: "#/$defs/positive"}
  sizes_ch2_thrust:
    type: object
    additionalProperties: false
    required: [members, sweep_members, error_duration, sweep_accelerations, sweep_durations, sweep_intervals, ideal_durations, ideal_intervals]
    properties:
      members: {type: integer, minimum: 10, description: EnKF ensemble size of Figs. 2-6 to 2-9 and 2-15 (count).}
      sweep_members: {type: integer, minimum: 10, description: Ensemble size of each sweep point (count).}
      error_duration: {$ref: "#/$defs/positive", description: Length of the truncation-error record (s).}
      sweep_accelerations: {type: array, minItems: 2, items: {$ref: "#/$defs/positive"}, description: True propulsive accelerations of Fig. 2-10 (m/s^2).}
      sweep_durations: {type: array, minItems: 2, items: {$ref: "#/$defs/positive"}, description: Maneuver durations of Fig. 2-11 (s).}
      sweep_intervals: {type: array, minItems: 2, items: {$ref: "#/$defs/positive"}, description: Measurement intervals of Fig. 2-12 (s).}
      ideal_durations: {type: array, minItems: 2, items: {$ref: "#/$defs/positive"}, description: Maneuver durations of Fig. 2-13 (s).}
      ideal_intervals: {type: array, minItems: 2, items: {$ref: "#/$defs/positive"}, description: Measurement intervals of Fig. 2-13 (s).}
  sizes_ch2_linear:
    type: object
    additionalProperties: false
    required: [verification_samples, timing_starts, kl_modes, pce_samples, enkf_members, table2_4_members]
    properties:
      verification_samples: {type: integer, minimum: 10, description: Random parameter sets per verification figure (count).}
      timing_starts: {type: integer, minimum: 1, description: Starts of the measurement-timing optimisation (count).}
      kl_modes: {type: integer, minimum: 1, description: Karhunen-Loeve modes per axis (count).}
      pce_samples: {type: integer, minimum: 3, description: PCE training samples (count).}
      enkf_members: {type: integer, minimum: 10, description: Ensemble members of the Fig. 2-19 EnKF (count).}
      table2_4_members: {type: integer, minimum: 10, description: Ensemble members of each Table 2.4 EnKF case (count).}
  sizes_airbearing:
    type: object
    additionalProperties: false
    required: [curve_points, twobody_points]
    properties:
      curve_points: {type: integer, minimum: 10, description: Samples per spiral curve of Figs. 3 and 5 (count).}
      twobody_points: {type: integer, minimum: 10, description: Output samples of the solve_ivp two-body check (count).}
  sizes_ch3_proxops:
    type: object
    additionalProperties: false
    required: [curve_points, samples, plume_samples, plume_cells, lqr_points]
    properties:
      curve_points: {type: integer, minimum: 2, description: Points per curve of Fig. 3-4 (count).}
      samples: {type: integer, minimum: 10, description: Time samples per example segment (count).}
      plume_samples: {type: integer, minimum: 10, description: Time samples of a plume map's trajectory (count).}
      plume_cells: {type: integer, minimum: 2, description: Plume-map cells per side (count).}
      lqr_points: {type: integer, minimum: 10, description: Output times of each LQR run (count).}
  sizes_ch4_levitation:
    type: object
    additionalProperties: false
    required: [curve_points]
    properties:
      curve_points:
        description: Points per model curve in the Ch. 4 figures (count).
        type: integer
        minimum: 2
  potential_height:
    type: object
    additionalProperties: false
    required: [potential, height]
    properties:
      potential: {$ref: "#/$defs/positive", description: Source potential (V).}
      height: {$ref: "#/$defs/positive", description: Vehicle height (m).}
  run:
    type: object
    additionalProperties: false
    required: [potential, height_range]
    properties:
      potential: {$ref: "#/$defs/positive", description: Source potential (V).}
      height_range: {$ref: "#/$defs/range", description: Range of initial vehicle height (m).}

properties:
  profile:
    description: Run size -- "default" (laptop/CI) or "paper" (published sizes).
    type: string
    enum: [default, paper]
  seed:
    description: Master seed of every random draw (non-negative integer).
    type: integer
    minimum: 0
  profiles:
    description: Run sizes per profile.
    type: object
    additionalProperties: false
    required: [default, paper]
    properties:
      default: {$ref: "#/$defs/sizes"}
      paper: {$ref: "#/$defs/sizes"}
  ch4_levitation:
    description: Thesis Ch. 4, electric anchoring and levitation.
    type: object
    additionalProperties: false
    required: [lightcurve_database, lcdb_min_quality, vehicle, natural_charging, surface_charging, anchoring, levitation, experiment]
    properties:
      lightcurve_database:
        description: Path to the LCDB summary file LC_SUM_PUB.TXT, or null for the shipped data/asteroids.csv.
        type: [string, "null"]
      lcdb_min_quality:
        description: Smallest LCDB quality code U kept (dimensionless, 0 to 3).
        type: number
        minimum: 0
        maximum: 3
      vehicle:
        type: object
        additionalProperties: false
        required: [mass, characteristic_dimension, radius, natural_capacitance_radius]
        properties:
          mass: {$ref: "#/$defs/positive", description: Vehicle mass (kg).}
          characteristic_dimension: {$ref: "#/$defs/positive", description: Vehicle characteristic dimension (m).}
          radius: {$ref: "#/$defs/positive", description: Radius of the vehicle and of the charged surface area (m).}
          natural_capacitance_radius: {$ref: "#/$defs/positive", description: Radius of the sphere whose self-capacitance is the vehicle's in natural charging (m).}
      natural_charging:
        type: object
        additionalProperties: false
        required: [surface_field, bulk_density, source_potential, example_potential, moon_gravity, porous_density, thruster_current, photoelectron_current, radius_range, potential_range]
        properties:
          surface_field: {$ref: "#/$defs/positive", description: Natural surface electric field (V/m).}
          bulk_density: {$ref: "#/$defs/positive", description: Body bulk density (kg/m^3).}
          source_potential: {$ref: "#/$defs/positive", description: Thruster potential (V).}
          example_potential: {$ref: "#/$defs/positive", description: Potential of the Fig. 4-3 example (V).}
          moon_gravity: {$ref: "#/$defs/positive", description: Lunar surface gravity (m/s^2).}
          porous_density: {$ref: "#/$defs/positive", description: Bulk density of a porous body, the §4.2 comparison (kg/m^3).}
          thruster_current: {$ref: "#/$defs/positive", description: Electrospray thruster output current of §4.2 (A).}
          photoelectron_current: {$ref: "#/$defs/positive", description: Photoelectron current of a 10 cm vehicle (A).}
          radius_range: {$ref: "#/$defs/range", description: Body radius range of Fig. 4-3 (m).}
          potential_range: {$ref: "#/$defs/range", description: Potential range of Fig. 4-3 (V).}
      surface_charging:
        type: object
        additionalProperties: false
        required: [figure_potentials, height_range, field_example, force_example]
        properties:
          figure_potentials:
            description: Source potentials of the Fig. 4-4 and 4-5 curves (V).
            type: array
            minItems: 1
            items: {$ref: "#/$defs/positive"}
          height_range: {$ref: "#/$defs/range", description: Vehicle height range (m).}
          field_example: {$ref: "#/$defs/potential_height"}
          force_example: {$ref: "#/$defs/potential_height"}
      anchoring:
        type: object
        additionalProperties: false
        required: [height, bulk_density, radius_range, gravity_radius]
        properties:
          height: {$ref: "#/$defs/positive", description: Vehicle height for Table 4.2 (m).}
          bulk_density: {$ref: "#/$defs/positive", description: Asteroid bulk density (kg/m^3).}
          radius_range: {$ref: "#/$defs/range", description: Radius range of the Fig. 4-6 lines (m).}
          gravity_radius: {$ref: "#/$defs/positive", description: Radius above which Fig. 4-6's asteroids are said to hold by gravity (m).}
      levitation:
        type: object
        additionalProperties: false
        required: [height, gravity_range, height_potentials, normalized_height, surface_current, vehicle_emitted_current, charging_potential, current_fraction, bodies, order_gravities, conclusion_potential]
        properties:
          height: {$ref: "#/$defs/positive", description: Vehicle height of Fig. 4-7 (m).}
          gravity_range: {$ref: "#/$defs/range", description: Surface gravity range of Figs. 4-7 to 4-9 (m/s^2).}
          height_potentials:
            description: Source potentials of the Fig. 4-8 curves (V).
            type: array
            minItems: 1
            items: {$ref: "#/$defs/positive"}
          normalized_height: {$ref: "#/$defs/positive", description: Target normalized levitation height of Table 4.3 (dimensionless).}
          surface_current: {$ref: "#/$defs/positive", description: Source current charging the surface (A).}
          vehicle_emitted_current: {$ref: "#/$defs/positive", description: Current emitted away from the surface (A).}
          charging_potential: {$ref: "#/$defs/positive", description: Vehicle potential of Fig. 4-9 (V).}
          current_fraction:
            description: Fraction of the source current that charges the surface (dimensionless, 0 to 1].
            type: number
            exclusiveMinimum: 0
            maximum: 1
          bodies:
            description: Table 4.3 bodies, name to surface gravity (m/s^2).
            type: object
            minProperties: 1
            additionalProperties: {$ref: "#/$defs/positive"}
          order_gravities:
            description: The orders of surface gravity §4.5 gives for Fig. 4-7's examples, body name to gravity (m/s^2).
            type: object
            required: [phobos, psyche, moon]
            additionalProperties: {$ref: "#/$defs/positive"}
          conclusion_potential: {$ref: "#/$defs/positive", description: Source potential of the §4.8 Psyche statement (V).}
      experiment:
        type: object
        additionalProperties: false
        required: [mass, radius, thickness, spring_constant, pixel_resolution, levitation_potential, attractive, repulsive, sweep, leakage, source_current, ion_mass_da, actuation, plasma_current_ratio]
        properties:
          mass: {$ref: "#/$defs/positive", description: Test vehicle mass (kg).}
          radius: {$ref: "#/$defs/positive", description: Test vehicle radius (m).}
          thickness: {$ref: "#/$defs/positive", description: Test vehicle thickness (m).}
          spring_constant: {$ref: "#/$defs/positive", description: Equivalent spring constant (N/m).}
          pixel_resolution: {$ref: "#/$defs/positive", description: Displacement per camera pixel (m).}
          levitation_potential: {$ref: "#/$defs/positive", description: Potential of the §4.6 levitation-height estimate (V).}
          attractive: {$ref: "#/$defs/run"}
          repulsive: {$ref: "#/$defs/run"}
          sweep:
            type: object
            additionalProperties: false
            required: [potential_range, height_range]
            properties:
              potential_range: {$ref: "#/$defs/range", description: Source potential range (V).}
              height_range: {$ref: "#/$defs/range", description: Initial vehicle height range (m).}
          leakage:
            type: object
            additionalProperties: false
            required: [potential_drop, duration, start_potential]
            properties:
              potential_drop: {$ref: "#/$defs/positive", description: Vehicle potential drop (V).}
              duration: {$ref: "#/$defs/positive", description: Time of the drop (s).}
              start_potential: {$ref: "#/$defs/positive", description: Vehicle potential when the sources turn off (V).}
          source_current: {$ref: "#/$defs/positive", description: Ion source current (A).}
          ion_mass_da: {$ref: "#/$defs/positive", description: Ion mass (Da).}
          actuation:
            type: object
            additionalProperties: false
            required: [force, potential]
            properties:
              force: {$ref: "#/$defs/positive", description: Measured electric force (N).}
              potential: {$ref: "#/$defs/positive", description: Source potential (V).}
          plasma_current_ratio:
            type: object
            additionalProperties: false
            required: [thruster, plasma]
            properties:
              thruster: {$ref: "#/$defs/positive", description: Full electrospray thruster current (A).}
              plasma: {$ref: "#/$defs/positive", description: Plasma and photoelectron current (A).}
  airbearing:
    description: Air-bearing paper (Moncton et al.), escape spirals, waypoint LP, simulated PD/PWM platform, Vicon (SI units).
    type: object
    additionalProperties: false
    required: [spiral, scaling, waypoint_lp, platform, vicon, occlusion_test, escape_test]
    properties:
      spiral:
        type: object
        additionalProperties: false
        required: [flat_floor, hispeed]
        properties:
          flat_floor:
            type: object
            additionalProperties: false
            required: [start_radius, escape_radius, total_time, start_angle, n_waypoints]
            properties:
              start_radius: {$ref: "#/$defs/positive", description: Start radius on the floor (m).}
              escape_radius: {$ref: "#/$defs/positive", description: Radius at escape (m).}
              total_time: {$ref: "#/$defs/positive", description: Escape time of the floor spiral (s).}
              start_angle: {type: number, description: Start angle of the spiral (rad).}
              n_waypoints: {type: integer, minimum: 1, description: Waypoints sampled from the spiral after the start (count).}
          hispeed:
            type: object
            additionalProperties: false
            required: [start_radius, mu, accel, thrust, mass]
            properties:
              start_radius: {$ref: "#/$defs/positive", description: Start radius, geostationary (m).}
              mu: {$ref: "#/$defs/positive", description: Earth's gravitational parameter (m^3/s^2).}
              accel: {$ref: "#/$defs/positive", description: Propulsive acceleration (m/s^2).}
              thrust: {$ref: "#/$defs/positive", description: Electrospray thrust (N).}
              mass: {$ref: "#/$defs/positive", description: Spacecraft mass (kg).}
      scaling:
        type: object
        additionalProperties: false
        required: [max_distance, floor_size, vicon_accuracy, tracking_band, update_period, mission_time_per_run]
        properties:
          max_distance: {$ref: "#/$defs/positive", description: Largest spacecraft-Earth distance of the HiSPEED trajectory (m).}
          floor_size: {$ref: "#/$defs/positive", description: Size of the flat floor (m).}
          vicon_accuracy: {$ref: "#/$defs/positive", description: Vicon accuracy (m).}
          tracking_band: {$ref: "#/$defs/positive", description: Tracking error band (m).}
          update_period: {$ref: "#/$defs/positive", description: State update period on the floor (s).}
          mission_time_per_run: {$ref: "#/$defs/positive", description: Mission time one floor run stands for (s).}
      waypoint_lp:
        type: object
        additionalProperties: false
        required: [dt, u_max_force, side, leg_time, stops, obstacle, milp_dt]
        properties:
          obstacle: {type: array, minItems: 4, maxItems: 4, items: {type: number}, description: "Obstacle box x_min, x_max, y_min, y_max (m)."}
          milp_dt: {$ref: "#/$defs/positive", description: Sample time of the obstacle-avoiding MILP (s).}
          dt: {$ref: "#/$defs/positive", description: LP sample time (s).}
          u_max_force: {$ref: "#/$defs/positive", description: Force whose ratio to the platform mass is u_max (N).}
          side: {$ref: "#/$defs/positive", description: Side of the Fig. 4 square (m).}
          leg_time: {$ref: "#/$defs/positive", description: Time per leg (s).}
          stops: {type: array, items: {type: integer, minimum: 1, maximum: 5}, description: Waypoint numbers with the stop flag (from 1).}
      platform:
        type: object
        additionalProperties: false
        required: [thruster_force, lever_arm, kp, kd, kp_att, kd_att, damping_ratio, control_step, firing_period, driver_delay]
        properties:
          thruster_force: {$ref: "#/$defs/positive", description: Thrust of one thruster (N).}
          lever_arm: {$ref: "#/$defs/positive", description: Half-side of the thruster square (m).}
          kp: {$ref: "#/$defs/positive", description: Position proportional gain (N/m).}
          kd: {$ref: "#/$defs/positive", description: Position derivative gain (N/(m/s)).}
          kp_att: {$ref: "#/$defs/positive", description: Attitude proportional gain (N m/rad).}
          kd_att: {$ref: "#/$defs/positive", description: Attitude derivative gain (N m/(rad/s)).}
          damping_ratio: {$ref: "#/$defs/positive", description: Damping ratio fixing mass and inertia (dimensionless).}
          control_step: {$ref: "#/$defs/positive", description: Control step (s).}
          firing_period: {$ref: "#/$defs/positive", description: PWM firing period (s).}
          driver_delay: {type: number, minimum: 0, description: Driver delay on opening a thruster (s).}
      vicon:
        type: object
        additionalProperties: false
        required: [sample_rate, noise_std, heading_noise_std, filter_order, filter_cutoff, packet_loss_probability, occlusion_rate, occlusion_duration, occlusion_min_jump, occlusion_max_jump]
        properties:
          sample_rate: {$ref: "#/$defs/positive", description: Vicon rate (Hz).}
          noise_std: {type: number, minimum: 0, description: Position noise per axis (m).}
          heading_noise_std: {type: number, minimum: 0, description: Heading noise (rad).}
          filter_order: {type: integer, minimum: 1, description: FIR order (count).}
          filter_cutoff: {$ref: "#/$defs/positive", description: FIR cutoff (Hz).}
          packet_loss_probability: {type: number, minimum: 0, maximum: 1, description: Probability a packet is lost (dimensionless).}
          occlusion_rate: {type: number, minimum: 0, description: Occlusion events per second (1/s).}
          occlusion_duration: {$ref: "#/$defs/positive", description: Duration of an occlusion (s).}
          occlusion_min_jump: {type: number, minimum: 0, description: Smallest occlusion jump (m).}
          occlusion_max_jump: {type: number, minimum: 0, description: Largest occlusion jump (m).}
      occlusion_test:
        type: object
        additionalProperties: false
        required: [objects, cameras, object_max_jump, camera_max_jump, min_jump, noise_std, covered_time, gap_time]
        properties:
          objects: {type: integer, minimum: 1, description: Tracking objects covered (count).}
          cameras: {type: integer, minimum: 1, description: Cameras covered (count).}
          object_max_jump: {$ref: "#/$defs/positive", description: Largest jump, objects covered (m).}
          camera_max_jump: {$ref: "#/$defs/positive", description: Largest jump, cameras covered (m).}
          min_jump: {type: number, minimum: 0, description: Smallest jump (m).}
          noise_std: {type: number, minimum: 0, description: Position noise per axis (m).}
          covered_time: {$ref: "#/$defs/positive", description: Time each is covered (s).}
          gap_time: {$ref: "#/$defs/positive", description: Uncovered time between occlusions (s).}
      escape_test:
        type: object
        additionalProperties: false
        required: [rotation_time, rotation_angle, transient_time]
        properties:
          rotation_time: {$ref: "#/$defs/positive", description: Time of the final heading step (s).}
          rotation_angle: {type: number, description: Size of the heading step (rad).}
          transient_time: {type: number, minimum: 0, description: Initial transient excluded from the second within-band fraction (s).}
  ch3_proxops:
    description: Thesis Ch. 3, proximity operations of an underactuated spacecraft (SI units).
    type: object
    additionalProperties: false
    required: [spacecraft, baseline_orbit, plume_half_angle, point_to_point, cylinder, docking, plume_map, claims, lqr]
    properties:
      spacecraft:
        type: object
        additionalProperties: false
        required: [mass, thrust_max, inertia, torque_max]
        properties:
          mass: {$ref: "#/$defs/positive", description: Spacecraft mass (kg).}
          thrust_max: {$ref: "#/$defs/positive", description: Maximum thrust (N).}
          inertia: {$ref: "#/$defs/positive", description: Moment of inertia about the orbit normal (kg m^2).}
          torque_max: {$ref: "#/$defs/positive", description: Reaction-wheel torque limit (N m).}
      baseline_orbit:
        type: object
        additionalProperties: false
        required: [radius, specific_impulse_electrospray, specific_impulse_cold_gas]
        properties:
          radius: {$ref: "#/$defs/positive", description: Inspection orbit radius (m).}
          specific_impulse_electrospray: {$ref: "#/$defs/positive", description: Electrospray specific impulse (s).}
          specific_impulse_cold_gas: {$ref: "#/$defs/positive", description: Cold-gas specific impulse (s).}
      plume_half_angle: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1.5707963267948966, description: Plume half-angle (rad).}
      point_to_point:
        type: object
        additionalProperties: false
        required: [start_radius, end_radius, end_angle, omega, join_degree]
        properties:
          start_radius: {$ref: "#/$defs/positive", description: Radius of the start waypoint (m).}
          end_radius: {$ref: "#/$defs/positive", description: Radius of the end waypoint (m).}
          end_angle: {type: number, description: Angle of the end waypoint from the start (rad).}
          omega: {$ref: "#/$defs/positive", description: Orbit frequency (rad/s).}
          join_degree: {type: number, exclusiveMinimum: 1, description: Degree n of the joining profile (dimensionless).}
      cylinder:
        type: object
        additionalProperties: false
        required: [radius, omega, join_degree, start_height, delta_height, end_angle, target_radius, target_length]
        properties:
          radius: {$ref: "#/$defs/positive", description: Orbit radius (m).}
          omega: {$ref: "#/$defs/positive", description: Orbit frequency (rad/s).}
          join_degree: {type: number, exclusiveMinimum: 1, description: Degree n of the joining profile (dimensionless).}
          start_height: {type: number, description: Height of the start waypoint along the axis (m).}
          delta_height: {type: number, description: Plane translation (m).}
          end_angle: {type: number, description: Angle of the end waypoint from the start (rad).}
          target_radius: {$ref: "#/$defs/positive", description: Cylinder radius (m).}
          target_length: {$ref: "#/$defs/positive", description: Cylinder length (m).}
      docking:
        type: object
        additionalProperties: false
        required: [orbit_radius, target_radius, target_spin, fast_omega, phase_behind, landing_time_factor]
        properties:
          orbit_radius: {$ref: "#/$defs/positive", description: Initial orbit radius (m).}
          target_radius: {$ref: "#/$defs/positive", description: Target (landing) radius (m).}
          target_spin: {$ref: "#/$defs/positive", description: Target spin rate (rad/s).}
          fast_omega: {$ref: "#/$defs/positive", description: Catch-up orbit frequency (rad/s).}
          phase_behind: {$ref: "#/$defs/positive", description: Initial angle behind the landing point (rad).}
          landing_time_factor: {type: number, minimum: 1, description: Descent profile time over the Eqs. 3.76/3.79 time (dimensionless).}
      plume_map:
        type: object
        additionalProperties: false
        required: [half_width]
        properties:
          half_width: {$ref: "#/$defs/positive", description: Half side of the square map (m).}
      claims:
        description: Sweeps on which the registry checks the maneuver library's general claims (§3.4).
        type: object
        additionalProperties: false
        required: [join_degrees, load_fractions, radius_change_fractions]
        properties:
          join_degrees: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: 1}, description: "Degrees n of the joining profile (dimensionless, > 1)."}
          load_fractions: {type: array, minItems: 2, items: {type: number, exclusiveMinimum: 0, exclusiveMaximum: 1}, description: "Omega_d^2 r / (F_max/m), the centripetal load (dimensionless, in (0, 1))."}
          radius_change_fractions: {type: array, minItems: 1, items: {type: number, exclusiveMinimum: -1, not: {const: 0}}, description: "Radius changes over the initial radius, delta r / y0 (dimensionless, > -1, non-zero)."}
      lqr:
        type: object
        additionalProperties: false
        required: [state_weights, input_weights, initial_offset, hold_time]
        properties:
          state_weights: {type: array, minItems: 6, maxItems: 6, items: {type: number, minimum: 0}, description: "LQR weights on x, y, v_x, v_y, phi, omega (SI^-2)."}
          input_weights: {type: array, minItems: 2, maxItems: 2, items: {type: number, exclusiveMinimum: 0}, description: "LQR weights on thrust and torque (N^-2, (N m)^-2)."}
          initial_offset: {type: array, minItems: 6, maxItems: 6, items: {type: number}, description: "Initial offset from the orbit (m, m, m/s, m/s, rad, rad/s)."}
          hold_time: {$ref: "#/$defs/positive", description: Flight time of the hold run (s).}
  ch2_thrust:
    description: Thesis Ch. 2 part 1, thrust inference with an ensemble Kalman update (SI units, angles in deg).
    type: object
    additionalProperties: false
    required: [epoch, orbit, spacecraft, thrust, duration, powered_fraction, measurement_interval, measurement_sigma, truth_gravity_degree, model_gravity_degree, integration_step, prior, process_noise, process_noise_hold, model_error, heavy, one_acceleration, sweep_acceleration, sweep_measurements, interval_fit_min, ideal_long_duration_min, low_fidelity_drag_coefficient, sd_threshold]
    properties:
      epoch: {type: string, description: "Maneuver start, ISO 8601 UTC (e.g. 2021-06-01T00:00:00Z)."}
      orbit:
        type: object
        additionalProperties: false
        required: [semi_major_axis, eccentricity, inclination, raan, argument_of_perigee, mean_anomaly]
        properties:
          semi_major_axis: {$ref: "#/$defs/positive", description: Semi-major axis (m).}
          eccentricity: {type: number, minimum: 0, exclusiveMaximum: 1, description: Eccentricity (dimensionless).}
          inclination: {type: number, description: Inclination (deg).}
          raan: {type: number, description: Right ascension of the ascending node (deg).}
          argument_of_perigee: {type: number, description: Argument of perigee (deg).}
          mean_anomaly: {type: number, description: Mean anomaly (deg).}
      spacecraft:
        type: object
        additionalProperties: false
        required: [mass, drag_area_coefficient, srp_area_coefficient]
        properties:
          mass: {$ref: "#/$defs/positive", description: Spacecraft mass (kg).}
          drag_area_coefficient: {type: number, minimum: 0, description: C_D times drag area (m^2).}
          srp_area_coefficient: {type: number, minimum: 0, description: C_R times SRP area (m^2).}
      thrust: {$ref: "#/$defs/positive", description: True thrust (N).}
      duration: {$ref: "#/$defs/positive", description: Maneuver duration (s).}
      powered_fraction: {type: number, minimum: 0, maximum: 1, description: Powered part of the maneuver (dimensionless).}
      measurement_interval: {$ref: "#/$defs/positive", description: Measurement interval (s).}
      measurement_sigma: {$ref: "#/$defs/positive", description: Measurement noise per axis (m).}
      truth_gravity_degree: {type: integer, minimum: 2, maximum: 70, description: satkit gravity degree of the data (dimensionless).}
      model_gravity_degree: {type: integer, minimum: 2, maximum: 70, description: Forward-model gravity degree (dimensionless).}
      integration_step: {$ref: "#/$defs/positive", description: Fixed integrator step (s).}
      prior:
        type: object
        additionalProperties: false
        required: [position_sd, velocity_sd, thrust_mean_fraction, thrust_sd_fraction, drag_coefficient_mean, drag_coefficient_sd]
        properties:
          position_sd: {$ref: "#/$defs/positive", description: Prior sd of each initial position component (m).}
          velocity_sd: {$ref: "#/$defs/positive", description: Prior sd of each initial velocity component (m/s).}
          thrust_mean_fraction: {$ref: "#/$defs/positive", description: Prior thrust mean over the true thrust (dimensionless).}
          thrust_sd_fraction: {$ref: "#/$defs/positive", description: Prior thrust sd over the true thrust (dimensionless).}
          drag_coefficient_mean: {type: number, minimum: 0, description: Prior mean of kappa (kg/m).}
          drag_coefficient_sd: {$ref: "#/$defs/positive", description: Prior sd of kappa (kg/m).}
      process_noise: {type: boolean, description: Add GP process noise to the forward model (Figs. 2-6 to 2-12, 2-15).}
      process_noise_hold:
        description: Sample-and-hold cell of the process noise (s); null = exact step averages.
        oneOf: [{type: "null"}, {type: number, exclusiveMinimum: 0}]
      model_error:
        type: object
        additionalProperties: false
        required: [altitude, interval, max_lag, fit_lag, table_points, table_interval]
        properties:
          altitude: {$ref: "#/$defs/positive", description: Circular-orbit altitude (m).}
          interval: {$ref: "#/$defs/positive", description: Acceleration sample spacing (s).}
          max_lag: {$ref: "#/$defs/positive", description: Largest autocovariance lag (s).}
          fit_lag: {$ref: "#/$defs/positive", description: Largest lag fitted by Eq. 2.8 (s).}
          table_points: {type: integer, minimum: 1, description: Orbit states used for Table 2.1 (count).}
          table_interval: {$ref: "#/$defs/positive", description: Force-toggle interval of Table 2.1 (s).}
      heavy:
        type: object
        additionalProperties: false
        required: [mass, thrust]
        properties:
          mass: {$ref: "#/$defs/positive", description: Fig. 2-9 spacecraft mass (kg).}
          thrust: {$ref: "#/$defs/positive", description: Fig. 2-9 thrust (N).}
      one_acceleration:
        type: object
        additionalProperties: false
        required: [duration, interval, fit_radius]
        properties:
          duration: {$ref: "#/$defs/positive", description: Maneuver duration of §2.7.1 (s).}
          interval: {$ref: "#/$defs/positive", description: Measurement interval of §2.7.1 (s).}
          fit_radius: {enum: [geodetic, geocentric], description: "Radial position fitted by Eq. 2.32: equatorial radius + geodetic altitude, or |r|."}
      sweep_acceleration: {$ref: "#/$defs/positive", description: Propulsive acceleration of the duration/interval sweeps (m/s^2).}
      sweep_measurements: {type: integer, minimum: 3, description: Measurement times of the Fig. 2-11 sweep (count).}
      interval_fit_min: {$ref: "#/$defs/positive", description: Smallest interval in the Fig. 2-12 exponent fit (s).}
      ideal_long_duration_min: {$ref: "#/$defs/positive", description: Smallest duration in the Fig. 2-13 long-duration exponent fit (s).}
      low_fidelity_drag_coefficient: {type: number, minimum: 0, description: kappa of the Fig. 2-13 low-fidelity data (kg/m).}
      sd_threshold: {$ref: "#/$defs/positive", description: "Posterior acceleration sd whose first crossing in the duration sweeps is reported, §2.6's 30 ng (m/s^2)."}
  ch2_linear:
    description: Thesis Ch. 2 part 2 (§2.7-2.9), linear measurement model, uncertainty maps, measurement timing.
    type: object
    additionalProperties: false
    required: [mu, prior, map_prior, verification, maps, table2_4, pce, fig19, timing]
    properties:
      mu: {$ref: "#/$defs/positive", description: Gravitational parameter (m^3/s^2).}
      prior:
        type: object
        additionalProperties: false
        required: [position_sd, velocity_sd, acceleration_sd, sensor_noise_sd]
        properties:
          position_sd: {$ref: "#/$defs/positive", description: Prior sd of the initial positions (m).}
          velocity_sd: {$ref: "#/$defs/positive", description: Prior sd of the initial velocities (m/s).}
          acceleration_sd: {$ref: "#/$defs/positive", description: Prior sd of each acceleration (m/s^2).}
          sensor_noise_sd: {$ref: "#/$defs/positive", description: 1-sigma sensor noise per position (m).}
      map_prior:
        type: object
        additionalProperties: false
        required: [position_sd, velocity_sd, acceleration_sd]
        properties:
          position_sd: {$ref: "#/$defs/positive", description: Prior sd of the initial positions (m).}
          velocity_sd: {$ref: "#/$defs/positive", description: Prior sd of the initial velocities (m/s).}
          acceleration_sd: {$ref: "#/$defs/positive", description: Prior sd of each acceleration (m/s^2).}
      verification:
        type: object
        additionalProperties: false
        required: [altitude_range, time_range, acceleration_range, change_fraction_range, switch_fraction_range, ratio_tolerance]
        properties:
          altitude_range: {$ref: "#/$defs/range", description: Orbit altitude (m).}
          time_range: {$ref: "#/$defs/range", description: Measurement time (s).}
          acceleration_range: {$ref: "#/$defs/range", description: Log-uniform accelerations (m/s^2).}
          change_fraction_range: {$ref: "#/$defs/range", description: Discrete change over acceleration (dimensionless).}
          switch_fraction_range: {$ref: "#/$defs/range", description: Switching time over measurement time (dimensionless).}
          ratio_tolerance: {$ref: "#/$defs/positive", description: Allowed |median ratio - 1| (dimensionless).}
      maps:
        type: object
        additionalProperties: false
        required: [altitudes, firing_times, intervals, sensor_noise_3sigma]
        properties:
          altitudes: {type: array, minItems: 1, items: {$ref: "#/$defs/positive"}, description: Map altitudes (m).}
          firing_times: {type: array, minItems: 1, items: {$ref: "#/$defs/positive"}, description: Firing times (s).}
          intervals: {type: array, minItems: 1, items: {$ref: "#/$defs/positive"}, description: Measurement intervals (s).}
          sensor_noise_3sigma: {$ref: "#/$defs/positive", description: 3-sigma sensor noise (m).}
      table2_4:
        type: object
        additionalProperties: false
        required: [altitude, cases]
        properties:
          altitude: {$ref: "#/$defs/positive", description: Orbit altitude (m).}
          cases:
            description: "[firing time (h), interval (min), 3-sigma sensor noise (m)] per row, as printed."
            type: array
            items: {type: array, minItems: 3, maxItems: 3, items: {$ref: "#/$defs/positive"}}
      pce:
        type: object
        additionalProperties: false
        required: [degree, step]
        properties:
          degree: {type: integer, minimum: 1, description: Hermite total degree (dimensionless).}
          step: {$ref: "#/$defs/positive", description: KL grid and integrator step (s).}
      fig19:
        type: object
        additionalProperties: false
        required: [altitude, durations, measurements, acceleration, drag_acceleration]
        properties:
          altitude: {$ref: "#/$defs/positive", description: Orbit altitude (m).}
          durations: {type: array, minItems: 1, items: {$ref: "#/$defs/positive"}, description: Maneuver durations (s).}
          measurements: {type: integer, minimum: 2, description: Measurements per maneuver (count).}
          acceleration: {type: number, description: True propulsive acceleration a_1 (m/s^2).}
          drag_acceleration: {type: number, description: True a_2 (m/s^2).}
      timing:
        type: object
        additionalProperties: false
        required: [altitude, duration, measurements, min_spacing]
        properties:
          altitude: {$ref: "#/$defs/positive", description: Orbit altitude (m).}
          duration: {$ref: "#/$defs/positive", description: Maneuver duration (s).}
          measurements: {type: integer, minimum: 2, description: Number of measurements (count).}
          min_spacing: {$ref: "#/$defs/positive", description: Minimum time between measurements (s).}
  coulomb:
    description: Coulomb-formation paper (Inampudi & Schaub 2010).
    type: object
    additionalProperties: false
    required: [mass1, mass2, omega, debye_length, coulomb_constant, ep_limit, specific_impulse, power_constant, ipopt_tol, ipopt_acceptable_tol, equilibrium_separations, power_model_radii, expansion, contraction, along_track]
    properties:
      mass1: {$ref: "#/$defs/positive", description: Mass of craft 1 (kg).}
      mass2: {$ref: "#/$defs/positive", description: Mass of craft 2 (kg).}
      omega: {$ref: "#/$defs/positive", description: Orbit rate (rad/s).}
      debye_length: {$ref: "#/$defs/positive", description: Debye length (m).}
      coulomb_constant: {$ref: "#/$defs/positive", description: Coulomb constant (N m^2/C^2).}
      ep_limit: {$ref: "#/$defs/positive", description: EP thrust limit per axis (N).}
      specific_impulse: {$ref: "#/$defs/positive", description: EP specific impulse (s).}
      power_constant: {$ref: "#/$defs/positive", description: Calibrated Coulomb power constant (W N^-1 m^-2).}
      ipopt_tol: {$ref: "#/$defs/positive", description: IPOPT tolerance (dimensionless).}
      ipopt_acceptable_tol: {$ref: "#/$defs/positive", description: "IPOPT acceptable tolerance (dimensionless): stop after acceptable_iter iterations at this level."}
      equilibrium_separations:
        description: Separations whose equilibrium charge/force the text quotes (m).
        type: array
        minItems: 1
        items: {$ref: "#/$defs/positive"}
      power_model_radii:
        description: "Spacecraft radii r_sc (m, >= 0; 0 = the high-voltage limit) of the power-model check (tables/coulomb/coulomb_power_model)."
        type: array
        minItems: 1
        items: {type: number, minimum: 0}
      expansion:
        type: object
        additionalProperties: false
        required: [initial_separation, final_separation, calibrated_coulomb_limit, acceleration_final_time_tau]
        properties:
          initial_separation: {$ref: "#/$defs/positive", description: Initial separation (m).}
          final_separation: {$ref: "#/$defs/positive", description: Final separation (m).}
          calibrated_coulomb_limit: {$ref: "#/$defs/positive", description: Calibrated Coulomb limit (N).}
          acceleration_final_time_tau: {$ref: "#/$defs/positive", description: Fixed Omega t_f of min acceleration (dimensionless).}
      contraction:
        type: object
        additionalProperties: false
        required: [initial_separation, final_separation, coulomb_limit, acceleration_final_time_tau]
        properties:
          initial_separation: {$ref: "#/$defs/positive", description: Initial separation (m).}
          final_separation: {$ref: "#/$defs/positive", description: Final separation (m).}
          coulomb_limit: {$ref: "#/$defs/positive", description: Coulomb limit (N).}
          acceleration_final_time_tau: {$ref: "#/$defs/positive", description: Fixed Omega t_f of min acceleration (dimensionless).}
      along_track:
        type: object
        additionalProperties: false
        required: [separation, natural_psi, non_natural_psi, acceleration_final_time_tau, non_natural_fixed_final_time_tau, family_fixed_final_time_tau]
        properties:
          separation: {$ref: "#/$defs/positive", description: Separation at both ends (m).}
          natural_psi: {type: number, description: Final in-plane angle, natural (rad).}
          non_natural_psi: {type: number, description: Final in-plane angle, non-natural (rad).}
          acceleration_final_time_tau: {$ref: "#/$defs/positive", description: Fixed Omega t_f of min acceleration (dimensionless).}
          non_natural_fixed_final_time_tau:
            type: object
            additionalProperties: false
            required: [acceleration, fuel, power]
            description: Fixed Omega t_f (dimensionless) of Fig. 6's non-natural min acceleration, fuel and power (an assumption).
            properties:
              acceleration: {$ref: "#/$defs/positive"}
              fuel: {$ref: "#/$defs/positive"}
              power: {$ref: "#/$defs/positive"}
          family_fixed_final_time_tau:
            type: object
            additionalProperties: false
            required: [acceleration, fuel]
            description: Fixed Omega t_f (dimensionless) of Fig. 7's natural min-acceleration and min-fuel families (an assumption).
            properties:
              acceleration: {$ref: "#/$defs/positive"}
              fuel: {$ref: "#/$defs/positive"}
