snags:
  - {name: cuff, kind: fabric_caught, ring: 1, trigger_progress: 0.4, stiffness_n_per_m: 900, slack_m: 0.005, release: person_help}
  - {kind: direct_force, trigger_time_s: 3.0, direction: [1, 0, -1], profile_s_n: [[0, 0], [1, 20], [2, 0]]}
