# Baseline: no strategy; severe snags recur and the participant presses the emergency stop when the force is too much for too long
# Protocol only: what is done to the participant and what they choose. No results live here.
# Stiffness, fixing time and tolerance are starting values: with the robot at 0.06 m/s a snag
# freed after 0.9 s peaks near 40-50 N, and one never freed stays above 45 N until the e-stop.
set: baseline
description: "Baseline: no strategy; severe snags recur and the participant presses the emergency stop when the force is too much for too long"
controller: {}   # the defaults of controller/README.md; each trial's mode sets the strategy
sim: {}          # simulator settings (opaque to the runner; see sim/)
defaults:
  mode: baseline
  time_limit_s: 400
  participant:
    posture: neutral
    arm_motion: still
    reaction_delay_s: 2.0
    typing_speed_cps: 12.0
    typo_probability: 0.0
    fixing_time_s: 0.9
    force_tolerance_n: 45.0
    tolerance_time_s: 0.3
  phrases:
    start: ["could you help me with my jacket", "let's get dressed"]
    garment_ready: ["the jacket is in the gripper now", "it's in, go ahead"]
    snag_assist: ["yes, I'll sort the sleeve out", "sure, let me free it"]
    snag_fixed: ["done, it's free now, carry on", "sorted, you can continue"]
    cannot_resolve: ["I can't get it loose", "it won't come free"]
    try_autonomous: ["you have a go at freeing it", "try it yourself"]
    abort: ["please stop and take the jacket away", "abort the dressing"]
    pain: ["that hurts my arm", "ow, it's painful"]
    more_gentle: ["could you be gentler", "slower, please"]
    speed_ok: ["that's comfortable now", "this speed is fine"]
    pause: ["hold on a second"]
    resume: ["okay, go on"]
trials:
  - id: trial_01
    seed: 4001
    snags:
      - {at: {path_fraction: 0.05}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.097}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.139}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 800, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.179}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.209}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.265}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.294}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.33}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.391}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.418}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.464}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.499}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 800, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.544}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.591}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.623}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 800, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.663}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 800, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.718}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 800, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.749}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.78}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.78}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.78}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 800, slack_m: 0.005, release: never}
  - id: trial_02
    seed: 4002
    snags:
      - {at: {path_fraction: 0.044}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.102}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.135}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.19}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.238}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.273}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.319}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.373}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.422}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.463}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 800, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.516}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 800, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.558}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 800, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.6}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.647}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.703}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.736}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 800, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.78}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.78}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.78}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.005, release: never}
  - id: trial_03
    seed: 4003
    snags:
      - {at: {path_fraction: 0.052}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 800, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.088}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 800, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.134}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 800, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.172}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.208}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.251}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 800, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.3}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.343}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.372}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.427}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.469}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.514}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.551}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 800, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.582}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.622}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.67}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.722}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.76}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 700, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.78}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 800, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.78}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 800, slack_m: 0.005, release: person}
      - {at: {path_fraction: 0.78}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 700, slack_m: 0.005, release: never}
