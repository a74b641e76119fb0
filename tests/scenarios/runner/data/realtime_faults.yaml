# Two trials for `rad run --realtime`, each with one fault: a NaN force reading from 0.2 s, and
# the stop button at 0.5 s. About two seconds of wall time in all.
set: realtime_faults
description: "Faults injected on the real-time thread"
defaults:
  mode: human
  time_limit_s: 5
trials:
  - id: force_nan
    seed: 3
    faults:
      - {kind: force_nan, at_s: 0.2, duration_s: 0.5}
  - id: estop
    seed: 3
    faults:
      - {kind: emergency_stop, at_s: 0.5}
