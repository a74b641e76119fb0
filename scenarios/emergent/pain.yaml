# Pain, emergent: the paper's protocol with no injected snags and no scheduled pain reports.
# Protocol only: who the participants are (posture, misalignment, motion, sensitivity) and what
# they say. Every hazard in the results arises in the simulation; see scenarios/README.md.
set: pain
description: "Pain, emergent: no scheduled reports; a participant with a sensitive arm reports pain from what they feel (the comfort model) and the robot slows down or aborts at its minimum speed"
controller: {}
sim: {}
defaults:
  mode: pain
  time_limit_s: 300
  participant:
    posture: neutral
    arm_motion: still
    reaction_delay_s: 2.0
    typing_speed_cps: 12.0
    typo_probability: 0.0
    fixing_time_s: 3.0
    freeing_fraction: 0.5
    comfort:
      enabled: true
      tolerance_n: {hand: 12, forearm: 12, elbow: 20, upper_arm: 25, shoulder_torso: 25}
      comfortable_speed_mps: 0.055
      dwell_s: 0.5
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
    seed: 7001
    participant: {posture: neutral, pose_error_m: 0.005}
  - id: trial_02
    seed: 7002
    participant: {posture: elbow_flexion, pose_error_m: 0.005}
  - id: trial_03
    seed: 7003
    participant: {posture: wrist_flexion, pose_error_m: 0.005}
  - id: trial_04
    seed: 7004
    participant: {posture: forearm_pronation, pose_error_m: 0.005}
  - id: trial_05
    seed: 7005
    participant: {posture: shoulder_adduction_internal_rotation, pose_error_m: 0.005}
  - id: trial_06
    seed: 7006
    participant: {posture: neutral, pose_error_m: 0.02, arm_motion: sway, arm_motion_amplitude_m: 0.01}
  - id: trial_07
    seed: 7007
    participant: {posture: elbow_flexion, pose_error_m: 0.02, arm_motion: sway, arm_motion_amplitude_m: 0.01}
  - id: trial_08
    seed: 7008
    participant: {posture: wrist_flexion, pose_error_m: 0.02, arm_motion: sway, arm_motion_amplitude_m: 0.01}
  - id: trial_09
    seed: 7009
    participant: {posture: forearm_pronation, pose_error_m: 0.02, arm_motion: sway, arm_motion_amplitude_m: 0.01}
  - id: trial_10
    seed: 7010
    participant: {posture: shoulder_adduction_internal_rotation, pose_error_m: 0.02, arm_motion: sway, arm_motion_amplitude_m: 0.01}
