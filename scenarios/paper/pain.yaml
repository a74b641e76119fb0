# Pain: the participant reports discomfort and asks for gentler motion; below the minimum speed the robot aborts
# Protocol only: what is done to the participant and what they choose. No results live here.
set: pain
description: "Pain: the participant reports discomfort and asks for gentler motion; below the minimum speed the robot aborts"
controller: {}   # the defaults of controller/README.md; each trial's mode sets the strategy
sim: {}          # simulator settings (opaque to the runner; see sim/)
defaults:
  mode: pain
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
    seed: 3001
    # pain during the pause at LELB, then gentler and gentler until the robot cannot slow further
    pain:
      - {at_waypoint: LELB, gentler_requests: 0, finally: until_minimum}
  - id: trial_02
    seed: 3002
    # pain just past LELB, then gentler until the minimum
    pain:
      - {at: {segment: LSHO, segment_fraction: 0.1}, gentler_requests: 0, finally: until_minimum}
  - id: trial_03
    seed: 3003
    # pain before LELB, one gentler step, fine; again nearing LSHO, one more step, fine; dressing completes.
    # The second report comes on the last stretch to the shoulder, not in the 1 s pause at LSHO:
    # typing it takes about 1.4 s (16 characters at 12/s), and the dressing finishes when that pause ends.
    pain:
      - {at: {segment: LELB, segment_fraction: 0.6}, gentler_requests: 1, finally: speed_ok}
      - {at: {segment: LSHO, segment_fraction: 0.8}, gentler_requests: 1, finally: speed_ok}
