# A short autonomous-recovery set for the end-to-end tests: one severe snag a retraction frees.
set: e2e_autonomous
description: "End-to-end test: autonomous recovery, one trial"
defaults:
  mode: autonomous
  time_limit_s: 150
  participant: {reaction_delay_s: 1.0, typing_speed_cps: 12.0}
  phrases:
    start: "let's get dressed"
    garment_ready: "the jacket is in the gripper now"
trials:
  - id: autonomous_snag
    seed: 72
    snags:
      - {at: {path_fraction: 0.2}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1100, slack_m: 0.005, release: retract, retract_distance_m: 0.03}
