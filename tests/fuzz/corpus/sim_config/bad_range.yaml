force_sensor: {noise_std_n: -1.0, cutoff_hz: 1e400}
pose_sensor: {dropout_probability: 2}
