set: small
description: "two trials"
controller: {}
sim: {}
defaults:
  mode: human
  time_limit_s: 300
  participant: {posture: neutral, arm_motion: still, reaction_delay_s: 2.0}
trials:
  - id: t1
    seed: 1
    snags:
      - {at: {path_fraction: 0.2}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 900, slack_m: 0.01, breakaway_n: 20.0}
      - {at: {path_fraction: 0.5}, kind: fabric_caught, anchor: robot, stiffness_n_per_m: 1300, slack_m: 0.005, release: person, response: assist, fixing_time_s: 3.0}
  - id: t2
    seed: 2
    mode: pain
    pain:
      - {at_waypoint: LELB, gentler_requests: 1, finally: speed_ok}
      - {at: {segment: LSHO, segment_fraction: 0.1}, gentler_requests: 0, finally: until_minimum}
