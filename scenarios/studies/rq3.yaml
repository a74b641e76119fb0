# RQ3 of the study: when should the robot act on its own, ask the person, or abort? Five arms on
# the same sampled participants and snags (common random numbers): ask the person (human), try
# alone (autonomous), try alone then ask (hybrid, one or three attempts), and no strategy
# (baseline: only the emergency stop). Run it with
#   build/bin/rad study scenarios/studies/rq3.yaml --jobs 2
# (results/studies/rq3/report.md; scenarios/studies/README.md explains how to read it).
study: rq3
description: "When to act autonomously, when to ask and when to abort: five strategies on the same 200 sampled participants and snags"
seed: 2025
trials_per_arm: 200
time_limit_s: 240
population:
  posture: {choice: {neutral: 0.4, shoulder_adduction_internal_rotation: 0.15, elbow_flexion: 0.15, forearm_pronation: 0.15, wrist_flexion: 0.15}}
  reaction_delay_s: {uniform: [0.8, 4.0]}
  typing_speed_cps: {normal: {mean: 6.0, sd: 2.0, min: 2.0, max: 12.0}}
  typo_probability: {uniform: [0.0, 0.08]}
  fixing_time_s: {uniform: [1.5, 8.0]}
  force_tolerance_n: {normal: {mean: 42.0, sd: 6.0, min: 30.0, max: 60.0}}
  tolerance_time_s: {uniform: [0.5, 2.0]}
  pose_error_m: {uniform: [0.0, 0.03]}      # the pose camera's constant error for this person
hazards:
  snags_per_trial: {uniform_int: [0, 3]}
  snag:
    path_fraction: {uniform: [0.1, 0.85]}
    kind: fabric_caught
    anchor: {choice: {world: 0.5, limb: 0.3, robot: 0.2}}
    stiffness_n_per_m: {uniform: [600, 1500]}
    slack_m: {uniform: [0.0, 0.015]}
    breakaway_n: {choice: {"0": 0.6, "30": 0.2, "60": 0.2}}
    release: retract                        # a retraction long enough may free it; the person can too
    retract_distance_m: {uniform: [0.02, 0.09]}
    release_probability: {uniform: [0.2, 0.9]}  # chance a retraction frees it: fabric catches again
    response: {choice: {assist: 0.75, abort: 0.1, assist_then_autonomous: 0.15}}
    give_up_after_s: {uniform: [10, 30]}
arms:
  - {name: human, mode: human}
  - {name: autonomous, mode: autonomous}
  - {name: hybrid_1, mode: hybrid, controller: {snag: {hybrid_max_attempts: 1}}}
  - {name: hybrid_3, mode: hybrid, controller: {snag: {hybrid_max_attempts: 3}}}
  - {name: none, mode: baseline}
