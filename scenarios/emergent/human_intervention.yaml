# Human intervention, emergent: the paper's protocol with no injected snags and no scheduled pain reports.
# Protocol only: who the participants are (posture, misalignment, motion, sensitivity) and what
# they say. Every hazard in the results arises in the simulation; see scenarios/README.md.
set: human_intervention
description: "Human intervention, emergent: no injected snags; the sleeve catches where posture, motion and misalignment make it, the robot stops at 35 N and asks the participant, who frees it by straightening the caught part or asks to abort"
controller: {}
sim: {}
defaults:
  mode: human
  time_limit_s: 300
  participant:
    posture: neutral
    arm_motion: still
    reaction_delay_s: 2.0
    typing_speed_cps: 12.0
    typo_probability: 0.0
    fixing_time_s: 3.0
    freeing_fraction: 0.5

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
    seed: 5001
    participant: {posture: neutral, pose_error_m: 0.005}
  - id: trial_02
    seed: 5002
    participant: {posture: elbow_flexion, pose_error_m: 0.005}
  - id: trial_03
    seed: 5003
    participant: {posture: wrist_flexion, pose_error_m: 0.005}
  - id: trial_04
    seed: 5004
    participant: {posture: forearm_pronation, pose_error_m: 0.005}
  - id: trial_05
    seed: 5005
    participant: {posture: shoulder_adduction_internal_rotation, pose_error_m: 0.005}
  - id: trial_06
    seed: 5006
    participant: {posture: neutral, pose_error_m: 0.02, arm_motion: sway, arm_motion_amplitude_m: 0.01}
  - id: trial_07
    seed: 5007
    participant: {posture: elbow_flexion, pose_error_m: 0.02, arm_motion: sway, arm_motion_amplitude_m: 0.01}
  - id: trial_08
    seed: 5008
    participant: {posture: wrist_flexion, pose_error_m: 0.02, arm_motion: sway, arm_motion_amplitude_m: 0.01}
  - id: trial_09
    seed: 5009
    participant: {posture: forearm_pronation, pose_error_m: 0.02, arm_motion: sway, arm_motion_amplitude_m: 0.01}
  - id: trial_10
    seed: 5010
    participant: {posture: shoulder_adduction_internal_rotation, pose_error_m: 0.02, arm_motion: sway, arm_motion_amplitude_m: 0.01}
