# rad diff's end-to-end check: two short trials, each with one snag the robot frees by retracting.
set: diff_check
description: "two short autonomous trials with one retract-and-retry snag each"
controller: {}
defaults:
  mode: autonomous
  time_limit_s: 45
trials:
  - id: one
    seed: 31
    snags:
      - {at: {path_fraction: 0.2}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1100, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
  - id: two
    seed: 32
    snags:
      - {at: {path_fraction: 0.3}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
