# The simulated dressing world: physics, robot, sensors, person, sleeve. Units are in the keys.
# Snags and person motions are usually added per trial by the scenario files.
seed: 1
physics:
  timestep_s: 0.001          # one MuJoCo step per 1 ms control tick (see sim/README.md)
  solver_iterations: 30
  control_period_s: 0.001    # the Panda's 1 kHz
robot:
  model_file: panda/panda.xml
  seed_q_rad: [0.0, -0.3, 0.0, -2.2, 0.0, 2.0, 0.785398]
  start_at_hand: true        # TCP starts on the hand keypoint plus cuff_offset_m
  gravity_compensation: true # as the real robot does in torque control
  brake_stiffness_nm_per_rad: 1000
  brake_damping_nms_per_rad: 30
gripper:
  open_width_m: 0.08
  closed_width_m: 0.004
  capture_radius_m: 0.03
  start_grasped: true
force_sensor:                # O_F_ext_hat_K as the real robot estimates it
  bias_n: [0.3, -0.2, 0.4]
  bias_nm: [0.02, -0.01, 0.01]
  noise_std_n: 0.25
  noise_std_nm: 0.02
  cutoff_hz: 30
  reflex_enabled: false      # the strategy, not the robot's reflex, must act at 35 N
  reflex_threshold_n: 80
pose_sensor:                 # ZED-like body tracking
  rate_hz: 30
  latency_s: 0.07
  noise_std_m: 0.004
  dropout_probability: 0.02
person:
  posture: neutral
  postures_file: person/postures.yaml
  shoulder_in_base_m: [0.66, 0.14, 0.22]   # left shoulder joint in the robot base frame
  facing_yaw_rad: 3.141592653589793        # the person faces the robot (-x)
  upper_arm_length_m: 0.30
  forearm_length_m: 0.26
  hand_length_m: 0.19
  upper_arm_radius_m: 0.048
  elbow_radius_m: 0.043
  wrist_radius_m: 0.027
  hand_radius_m: 0.024       # hoops: the hand is one capsule; tube: palm, fingers and thumb below
  hand_width_m: 0.075        # palm breadth across the knuckles
  hand_thickness_m: 0.026
  fist: false                # clenched fingers: a shorter, thicker hand
  thumb_along_palm: true     # tucked in; false: pointing out, where the tube's cuff catches
  upper_arm_mass_kg: 2.0
  forearm_mass_kg: 1.2
  hand_mass_kg: 0.45
  shoulder_stiffness_nm_per_rad: 400
  elbow_stiffness_nm_per_rad: 200
  wrist_stiffness_nm_per_rad: 40
  skin_friction: 0.45
sleeve:
  model: tube                # tube: the tapered jacket sleeve below; hoops: six equal rings (the first version)
  tube:
    segments: 12
    ring_sides: 8
    length_m: 0.60
    armhole_circumference_m: 0.47   # ring 0, held by the gripper
    cuff_circumference_m: 0.27      # the last ring; a flat hand only just passes
    thread_radius_m: 0.003
    mass_kg: 0.15
    start_spacing_m: 0.006   # gathered on the hand at start (0: laid out at length_m)
    min_spacing_m: 0.005
    stretch: 0.05
    bend_stiffness_nm_per_rad: 0.05
    bend_damping_nms_per_rad: 0.004
    slide_stiffness_n_per_m: 20
    slide_damping_ns_per_m: 0.2
    joint_armature: 0.0005
    hinges_per_ring: 1
    slide_friction_n: 1.0
    bend_friction_nm: 0.1
  rings: 6
  ring_sides: 8
  ring_radius_m: 0.075
  thread_radius_m: 0.006
  ring_mass_kg: 0.03
  bunched_spacing_m: 0.012
  min_spacing_m: 0.005
  max_spacing_m: 0.09
  bend_stiffness_nm_per_rad: 0.1
  bend_damping_nms_per_rad: 0.004
  slide_stiffness_n_per_m: 30
  slide_damping_ns_per_m: 0.3
  joint_armature: 0.0005
cuff_offset_m: [0.0, 0.0, 0.075]   # TCP above the arm axis (top of the sleeve opening)
snags: []
motions: []
