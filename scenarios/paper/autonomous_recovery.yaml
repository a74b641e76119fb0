# Autonomous recovery: the robot yields, retracts and retries on its own; it gives up 40 s after the escalation
# Protocol only: what is done to the participant and what they choose. No results live here.
set: autonomous_recovery
description: "Autonomous recovery: the robot yields, retracts and retries on its own; it gives up 40 s after the escalation"
controller: {}   # the defaults of controller/README.md; each trial's mode sets the strategy
sim: {}          # simulator settings (opaque to the runner; see sim/)
defaults:
  mode: autonomous
  time_limit_s: 400
  participant:
    posture: neutral
    arm_motion: still
    reaction_delay_s: 2.0
    typing_speed_cps: 12.0
    typo_probability: 0.0
    fixing_time_s: 6.0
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
    seed: 2001
    snags:
      - {at: {path_fraction: 0.08}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1100, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
      - {at: {path_fraction: 0.31}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 17.32}
      - {at: {path_fraction: 0.42}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
      - {at: {path_fraction: 0.61}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: retract, release_probability: 0.5}
      - {at: {path_fraction: 0.8}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 16.04}
  - id: trial_02
    seed: 2002
    snags:
      - {at: {path_fraction: 0.08}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 16.52}
      - {at: {path_fraction: 0.23}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.005, release: retract, release_probability: 0.5}
      - {at: {path_fraction: 0.42}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1100, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
      - {at: {path_fraction: 0.61}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1100, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
  - id: trial_03
    seed: 2003
    snags:
      - {at: {path_fraction: 0.08}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
      - {at: {path_fraction: 0.31}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 16.27}
      - {at: {path_fraction: 0.42}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 16.63}
      - {at: {path_fraction: 0.57}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1100, slack_m: 0.005, release: never}
  - id: trial_04
    seed: 2004
    snags:
      - {at: {path_fraction: 0.08}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1100, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
      - {at: {path_fraction: 0.31}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 16.73}
      - {at: {path_fraction: 0.42}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1100, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
      - {at: {path_fraction: 0.61}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
      - {at: {path_fraction: 0.8}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 16.52}
  - id: trial_05
    seed: 2005
    snags:
      - {at: {path_fraction: 0.08}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 17.48}
      - {at: {path_fraction: 0.23}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1100, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
      - {at: {path_fraction: 0.42}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
      - {at: {path_fraction: 0.61}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1100, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
  - id: trial_06
    seed: 2006
    snags:
      - {at: {path_fraction: 0.08}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 16.49}
      - {at: {path_fraction: 0.23}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 17.07}
      - {at: {path_fraction: 0.38}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
      - {at: {path_fraction: 0.57}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1100, slack_m: 0.005, release: never}
  - id: trial_07
    seed: 2007
    snags:
      - {at: {path_fraction: 0.08}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1100, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
      - {at: {path_fraction: 0.31}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1100, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
      - {at: {path_fraction: 0.46}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1100, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
      - {at: {path_fraction: 0.65}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 17.29}
      - {at: {path_fraction: 0.8}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 17.35}
  - id: trial_08
    seed: 2008
    snags:
      - {at: {path_fraction: 0.08}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
      - {at: {path_fraction: 0.31}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 16.09}
      - {at: {path_fraction: 0.42}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 17.46}
      - {at: {path_fraction: 0.57}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.005, release: retract, release_probability: 0.5}
  - id: trial_09
    seed: 2009
    snags:
      - {at: {path_fraction: 0.08}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 16.79}
      - {at: {path_fraction: 0.23}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1100, slack_m: 0.005, release: retract, retract_distance_m: 0.04}
      - {at: {path_fraction: 0.42}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 17.21}
      - {at: {path_fraction: 0.57}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1100, slack_m: 0.005, release: never}
