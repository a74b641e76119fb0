motion: {dressing_speed_mps: -1, max_accel_mps2: .nan}
snag: {reply_timeout_s: .inf, hybrid_max_attempts: 99999999999}
pain: {speed_step: 0.9, min_speed_factor: 0.95}
