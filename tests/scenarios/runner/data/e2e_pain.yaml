# A short pain set for the end-to-end tests: pain on the forearm, one gentler step, then abort.
set: e2e_pain
description: "End-to-end test: pain, one trial"
defaults:
  mode: pain
  time_limit_s: 150
  participant: {reaction_delay_s: 1.0, typing_speed_cps: 12.0}
  phrases:
    start: "could you help me with my jacket"
    garment_ready: "it's in, go ahead"
    pain: "ow, it's painful"
    more_gentle: "slower, please"
    abort: "abort the dressing"
trials:
  - id: pain_abort
    seed: 73
    pain:
      - {at: {segment: LWRS, segment_fraction: 0.5}, gentler_requests: 1, finally: abort}
