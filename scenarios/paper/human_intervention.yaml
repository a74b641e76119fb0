# Human intervention: the robot stops at a hazardous force and asks the participant to free the sleeve or abort
# Protocol only: what is done to the participant and what they choose. No results live here.
set: human_intervention
description: "Human intervention: the robot stops at a hazardous force and asks the participant to free the sleeve or abort"
controller: {}   # the defaults of controller/README.md; each trial's mode sets the strategy
sim: {}          # simulator settings (opaque to the runner; see sim/)
defaults:
  mode: human
  time_limit_s: 400
  participant:
    posture: neutral
    arm_motion: still
    reaction_delay_s: 2.0
    typing_speed_cps: 12.0
    typo_probability: 0.0
    fixing_time_s: 3.0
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
    seed: 1001
    snags:
      - {at: {path_fraction: 0.103}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 20.0}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1100, slack_m: 0.005, release: person, response: assist, fixing_time_s: 6.8}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 20.9}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1300, slack_m: 0.005, release: person, response: assist, fixing_time_s: 9.2}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 24.8}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1300, slack_m: 0.005, release: person, response: assist, fixing_time_s: 2.9}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 25.3}
  - id: trial_02
    seed: 1002
    snags:
      - {at: {path_fraction: 0.126}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 20.1}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1100, slack_m: 0.005, release: person, response: assist, fixing_time_s: 3.1}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 23.1}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 24.0}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 21.8}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: never, response: assist_then_abort, give_up_after_s: 34.0}
  - id: trial_03
    seed: 1003
    snags:
      - {at: {path_fraction: 0.106}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 22.5}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 24.8}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person, response: assist, fixing_time_s: 11.3}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person, response: assist, fixing_time_s: 10.8}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 22.7}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person, response: assist, fixing_time_s: 2.7}
  - id: trial_04
    seed: 1004
    snags:
      - {at: {path_fraction: 0.091}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1100, slack_m: 0.005, release: person, response: assist, fixing_time_s: 3.7}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 21.0}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 24.5}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 20.9}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 19.4}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 21.5}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1300, slack_m: 0.005, release: never, response: assist_then_abort, give_up_after_s: 31.2}
  - id: trial_05
    seed: 1005
    snags:
      - {at: {path_fraction: 0.126}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1100, slack_m: 0.005, release: person, response: assist, fixing_time_s: 7.2}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person, response: assist, fixing_time_s: 1.5}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 23.7}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 21.7}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1300, slack_m: 0.005, release: person, response: assist, fixing_time_s: 8.5}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 17.2}
  - id: trial_06
    seed: 1006
    snags:
      - {at: {path_fraction: 0.092}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 17.8}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1300, slack_m: 0.005, release: person, response: assist, fixing_time_s: 5.7}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 23.9}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 21.6}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 21.6}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: never, response: assist_then_abort, give_up_after_s: 27.1}
  - id: trial_07
    seed: 1007
    snags:
      - {at: {path_fraction: 0.085}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1300, slack_m: 0.005, release: person, response: assist, fixing_time_s: 5.8}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 21.2}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 19.2}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1300, slack_m: 0.005, release: person, response: assist, fixing_time_s: 11.7}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1300, slack_m: 0.005, release: person, response: assist, fixing_time_s: 8.9}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 21.7}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 16.6}
  - id: trial_08
    seed: 1008
    snags:
      - {at: {path_fraction: 0.091}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 25.0}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 17.5}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 19.5}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1300, slack_m: 0.005, release: person, response: assist, fixing_time_s: 8.6}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 22.3}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.005, release: never, response: assist_then_abort, give_up_after_s: 25.2}
  - id: trial_09
    seed: 1009
    snags:
      - {at: {path_fraction: 0.119}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 23.3}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 17.9}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1100, slack_m: 0.005, release: person, response: assist, fixing_time_s: 7.1}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1300, slack_m: 0.005, release: person, response: assist, fixing_time_s: 11.1}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 24.5}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1100, slack_m: 0.005, release: person, response: assist, fixing_time_s: 7.8}
  - id: trial_10
    seed: 1010
    snags:
      - {at: {path_fraction: 0.109}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 23.5}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1100, slack_m: 0.005, release: person, response: assist, fixing_time_s: 11.5}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1100, slack_m: 0.005, release: person, response: assist, fixing_time_s: 7.9}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 18.4}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 18.5}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1300, slack_m: 0.005, release: never, response: assist_then_abort, give_up_after_s: 27.2}
  - id: trial_11
    seed: 1011
    snags:
      - {at: {path_fraction: 0.13}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 23.0}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1100, slack_m: 0.005, release: person, response: assist, fixing_time_s: 11.6}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 1300, slack_m: 0.005, release: person, response: assist, fixing_time_s: 1.2}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 17.0}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 17.8}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 16.3}
  - id: trial_12
    seed: 1012
    snags:
      - {at: {path_fraction: 0.137}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 20.4}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 17.2}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person, response: assist, fixing_time_s: 9.2}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: person, response: assist, fixing_time_s: 3.9}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 23.8}
      - {at: {after_previous_m: 0.01}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 900, slack_m: 0.005, release: never, response: assist_then_abort, give_up_after_s: 27.4}
