force: {}
impedance: {}
motion:
  dressing_speed_mps: 0.05
  safe_retreat_m: [-0.15, 0.0, 0.2]
snag:
  hold_before_compliance_s: 0.4
  reply_timeout_s: 60
  hybrid_max_attempts: 3
pain: {enabled: true, speed_step: 0.25, min_speed_factor: 0.5}
gripper: {grasp_time_s: 0.5, open_time_s: 0.5}
