# rad study's end-to-end check: two arms on the same two sampled trials, one or two snags each.
study: tiny
description: "two strategies, two paired trials"
seed: 11
trials_per_arm: 2
time_limit_s: 120
population:
  posture: {choice: {neutral: 0.5, elbow_flexion: 0.5}}
  reaction_delay_s: {uniform: [0.5, 1.0]}
  typing_speed_cps: 30
  fixing_time_s: {uniform: [1.0, 2.0]}
hazards:
  snags_per_trial: {uniform_int: [1, 2]}
  snag:
    path_fraction: {uniform: [0.2, 0.7]}
    anchor: world
    stiffness_n_per_m: {uniform: [900, 1200]}
    slack_m: 0.005
    release: retract
    retract_distance_m: 0.04
    response: assist
arms:
  - {name: ask, mode: human}
  - {name: alone, mode: autonomous}
# The first version's sleeve: this checks the study's machinery, at twice the tube's speed.
sim: {sleeve: {model: hoops}}
