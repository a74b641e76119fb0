# Settings of the real Panda for `rad hw`. Every key is optional; the values here are the defaults.
robot_ip: ""                 # the FCI address; `rad hw --robot IP` sets it
enforce_realtime: true       # refuse to run on a kernel without real-time scheduling
limit_rate: true             # libfranka's torque-rate limiter (1000 N m/s)
cutoff_frequency_hz: 100.0   # libfranka's low-pass on the commanded torques [Hz]
model_check_tolerance_m: 0.01  # URDF vs franka::Model end-effector mismatch allowed at start [m]
# Gap the dry run demands between the controller's hazardous force and the reflex thresholds [N]:
# the strategy stops the arm within a tick of the crossing, but the force keeps rising while the
# arm decelerates.
reflex_margin_n: 10.0
# The robot's own collision reflex (setCollisionBehavior). Above an upper threshold the robot stops
# itself and needs error recovery. The upper force thresholds are set ABOVE the strategy's 35 N
# hazardous threshold on purpose: at the robot's usual 20 N the reflex would fire during every
# escalating snag and pre-empt the dressing strategy (stop, yield, ask). 60 N keeps the reflex as a
# backstop beneath the ISO/TS 15066 quasi-static limits of the body regions touched (>= 140 N).
collision_behavior:
  lower_torque_nm: [40, 40, 36, 36, 24, 20, 16]  # contact flags only [N m]
  upper_torque_nm: [80, 80, 72, 72, 40, 32, 24]  # reflex [N m]
  lower_force: [40, 40, 40, 20, 20, 20]          # contact flags [N x3, N m x3]
  upper_force: [60, 60, 60, 30, 30, 30]          # reflex [N x3, N m x3]
gripper:
  enabled: true
  home_on_start: true      # calibrate the fingers once before the session
  grasp_width_m: 0.0       # close fully on the fabric [m]
  grasp_speed_mps: 0.05    # [m/s]
  grasp_force_n: 20.0      # [N]
  epsilon_inner_m: 0.005   # [m]
  epsilon_outer_m: 0.04    # soft fabric: the fingers may stop well short of grasp_width_m [m]
  open_width_m: 0.08       # [m]
  open_speed_mps: 0.1      # [m/s]
