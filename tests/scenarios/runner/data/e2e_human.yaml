# A short human-intervention set for the end-to-end tests: one light snag that slips free and one
# severe snag that the participant frees when asked.
set: e2e_human
description: "End-to-end test: human intervention, one trial"
defaults:
  mode: human
  time_limit_s: 150
  participant: {reaction_delay_s: 1.0, typing_speed_cps: 12.0}
  phrases:
    start: "could you help me with my jacket"
    garment_ready: "it's in, go ahead"
    snag_assist: "sure, let me free it"
    snag_fixed: "done, it's free now, carry on"
trials:
  - id: human_snag
    seed: 71
    snags:
      - {at: {path_fraction: 0.12}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 350, slack_m: 0.01, breakaway_n: 20.0}
      - {at: {path_fraction: 0.3}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1300, slack_m: 0.005, release: person, response: assist, fixing_time_s: 2.0}
