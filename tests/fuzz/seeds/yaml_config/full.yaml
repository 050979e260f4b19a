# strata configuration: every key with its value. A file given to --config needs only
# the keys it changes; angles are in radians, lengths in metres.
pipeline:
  map:
    resolution: 0.1
    tile_size: 32
    gap: 0.3
    vertical_threshold: 0.1
    max_neighbour_dz: 0.5
  insert:
    min_range: 0
    max_range: 30
    max_abs_coordinate: 1000000
    noise:
      sigma_range: 0.01
      sigma_angle: 0.001
  traversability:
    max_slope: 0.4363323129985824
    max_roughness: 0.0025
    max_step: 0.1
    robot_height: 0.5525
    robot_radius: 0.245
    kernel_sigma: 1
    iterations: -1
  preprocess:
    min_range: 0
    max_range: 1000000000
    voxel_size: 0.15
    approximate: false
  registration:
    coarse:
      method: none
      voxel_size: 1.5
      max_correspondence_distance: 3
      max_iterations: 15
      transformation_epsilon: 1e-05
      map_radius: 40
    refine:
      metric: point_to_plane
      max_correspondence_distance: 1
      max_iterations: 100
      solver_iterations: 2
      subsample_points: 2000
      loss: huber
      loss_scale: 0.1
      translation_tolerance: 0.002
      rotation_tolerance: 0.0002
      plane_neighbours: 10
      max_plane_variation: 0.1
      wall_search_cells: 2
      max_wall_distance: 0.12
      max_height_distance: 0.3
      inlier_distance: 0.2
      min_correspondences: 30
      min_inlier_ratio: 0.05
      degeneracy_threshold: 0.0001
      min_direction_support: 30
  register_scans: true
  tilt_from_odometry: true
  registration_target: map
  metascan:
    scans: 3
    voxel_size: 0.03
    refinement_rounds: 0
    refinement_radius: 10
  use_mcl: true
  mcl:
    num_particles: 1000
    global_particles: 20000
    motion:
      rot_per_rot: 0.05
      rot_per_trans: 0.03
      trans_per_trans: 0.05
      trans_per_rot: 0.01
    max_beams: 250
    sigma_hit: 0.05
    sigma_hit_global: 0.15
    outlier_probability: 0.1
    independent_beams: 40
    global_min_ess: 0.1
    roughen_xy: 0.05
    roughen_yaw: 0.03
    horizontal_thickness: 0.05
    resample_ess_ratio: 0.5
    alpha_slow: 0.05
    alpha_fast: 0.5
    kidnap_ratio: 0
    local_ratio: 0
    local_sigma_xy: 0.5
    local_sigma_yaw: 0.35
    converged_xy: 0.3
    converged_yaw: 0.15
    update_margin_cells: 3
    seed: 1
  base_height: 0.11000000000000001
  acceptance:
    min_inlier_ratio: 0.15
    max_fitness: 0.15
    max_translation: 0.3
    max_translation_per_metre: 0.1
    max_rotation: 0.08726646259971647
    max_rotation_per_metre: 0.03490658503988659
    max_translation_after_localization: 0.1
    min_localization_beams: 30
    retry_heading_step: 0.03490658503988659
    retry_heading_steps: 2
  loops:
    enabled: false
    search_radius: 4
    min_separation: 10
    max_candidates: 1
    retry_after: 20
    voxel_size: 0.2
    min_inlier_ratio: 0.6
    max_fitness: 0.06
    max_translation: 2
    max_rotation: 0.3490658503988659
  odometry_noise:
    translation_per_metre: 0.05
    translation_floor: 0.01
    yaw_per_metre: 0.03
    yaw_per_radian: 0.05
    rotation_floor: 0.005
    vertical: 0.02
    tilt: 0.01
  registration_sigma_translation: 0.01
  registration_sigma_rotation: 0.002
  graph:
    cost: mahalanobis
    chordal_initialization: false
    loop_closure_loss: huber
    loss_scale: 3
    max_iterations: 50
    function_tolerance: 1e-05
    gradient_tolerance: 1e-12
    parameter_tolerance: 1e-10
    num_threads: 1
  rebuild_translation: 0.02
  rebuild_rotation: 0.005235987755982988
  scratch_dir: ""
planner:
  type: lazyprmstar
  time_limit: 2
  max_checks: 10000
  roadmap_density: 2.5
  roadmap_min_vertices: 300
  roadmap_neighbours: 10
  simplify: true
  simplify_margin: 0.05
  seed: 1
  cost:
    penalty_weight: 1
    max_step: 0.1
  footprint:
    length: 0.5
    width: 0.49
    robot_height: 0.5525
    max_slope: 0.4363323129985824
    clearance: 0.03
  traversability:
    max_slope: 0.4363323129985824
    max_roughness: 0.0025
    max_step: 0.1
    robot_height: 0.5525
    robot_radius: 0.245
    kernel_sigma: 1
    iterations: -1
exploration:
  frontier:
    explored_entropy: -1.5767937403493182
    stagnation_observations: 3
    min_entropy_decrease: 0.01
    min_frontier_cluster: 5
  travel:
    cost:
      penalty_weight: 1
      max_step: 0.1
    start_search_radius: 1
  candidates:
    beam_azimuths: 16
    beam_elevations: [-0.17453292519943295, 0.08726646259971647, 0.17453292519943295, 0.3490658503988659, 0.6108652381980153]
    min_beam_distance: 0.5
    max_beam_distance: 6
    sensor_height_tolerance: 0.08
    frontier_stride: 2
    min_unseen_area: 0.5
    unseen_azimuths: 90
    unseen_elevations: [-0.05235987755982988, -0.10471975511965977, -0.20943951023931953, -0.41887902047863906, -0.6981317007977318]
    unseen_range: 8
    unseen_depth: 0.25
    samples: 50
    seed: 1
  gain:
    unknown_cell_gain: 0.1
    unknown_band: 2
    noise:
      sigma_range: 0.01
      sigma_angle: 0.001
  utility:
    alpha: 0.55
    strategy: paper
  region:
    x_min: -.inf
    y_min: -.inf
    x_max: .inf
    y_max: .inf
  scan_pattern:
    pan_count: 4
    tilt_min: -0.6981317007977318
    tilt_max: 0.6981317007977318
    tilt_step: 0.017453292519943295
loop:
  scan_interval: 2
  explored_scan_interval: 2
  localize_interval: 0.5
  max_scans: 200
  max_decisions: 200
  useless_gain_ratio: 0.2
  max_stalls: 2
  min_progress: 0.5
  blocked_radius: 0.3
  failed_radius: 1
  max_failures_per_decision: 8
  back_out_distance: 2
  max_back_outs: 3
  stand_radius: 0
sim:
  robot:
    speed: 0.3
    turn_rate: 0.6
    step: 0.05
    step_limit: 0.1
    max_slope: 0.4363323129985824
    wall_slope: 1.0471975511965976
    goal_tolerance: 0.001
    odometry:
      translation: 0.02
      yaw_per_metre: 0.017453292519943295
      yaw_per_turn: 0
      persistent: false
    lidar:
      noise: true
      seed: 1
      parallel: true
    seed: 1
  drive:
    scan_every: 2
    pattern:
      pan_count: 4
      tilt_min: -0.6981317007977318
      tilt_max: 0.6981317007977318
      tilt_step: 0.017453292519943295
  ground_truth:
    map:
      resolution: 0.1
      tile_size: 32
      gap: 0.3
      vertical_threshold: 0.1
      max_neighbour_dz: 0.5
    samples_per_side: 3
    variance: 0.0001
# explore keeps one traversability and one travel cost: pipeline.traversability
# and planner.traversability, exploration.travel.cost and planner.cost are one
# value each (set either); planner.footprint's width and robot_height size the
# traversability's robot_radius and robot_height unless those are set too.
