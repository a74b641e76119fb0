seed: 4
physics: {timestep_s: 0.001, solver_iterations: 20}
force_sensor:
  bias_n: [0.1, 0.0, -0.2]
  noise_std_n: 0.3
  cutoff_hz: 25
pose_sensor: {rate_hz: 15, dropout_probability: 0.1}
person: {posture: neutral, upper_arm_length_m: 0.31}
