# One human-intervention trial with a snag the participant frees by hand, for the served world's
# test (tests/hw/served_trial_test.cc): short enough for the wall clock, long enough to need the
# whole conversation (start, garment in, the snag prompt, its answer, the fix).
set: served_trial
description: "A snag the participant frees, through the person link"
controller: {}
sim: {}
defaults:
  mode: human
  time_limit_s: 150
  participant:
    posture: neutral
    arm_motion: still
    reaction_delay_s: 1.0
    typing_speed_cps: 20.0
    typo_probability: 0.0
    fixing_time_s: 2.0
  phrases:
    start: ["could you help me with my jacket"]
    garment_ready: ["the jacket is in the gripper now"]
    snag_assist: ["yes, I'll sort the sleeve out"]
    snag_fixed: ["done, it's free now, carry on"]
    cannot_resolve: ["I can't get it loose"]
    try_autonomous: ["you have a go at freeing it"]
    abort: ["please stop and take the jacket away"]
    pain: ["that hurts my arm"]
    more_gentle: ["could you be gentler"]
    speed_ok: ["this speed is fine"]
    pause: ["hold on a second"]
    resume: ["okay, go on"]
trials:
  - id: trial_01
    seed: 4242
    snags:
      - {at: {path_fraction: 0.3}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1100, slack_m: 0.005, release: person, response: assist, fixing_time_s: 2.0}
