# A human-intervention trial whose snag never lets go and whose participant, asked, says the
# recording abort.wav (beside this file): the spoken-replay tests (speech_replay_test, cli_asr)
# copy it next to the recording they make.
set: spoken
description: "the participant speaks their answer"
controller: {}
sim: {}
defaults:
  mode: human
  time_limit_s: 150
  participant: {reaction_delay_s: 1.0, typing_speed_cps: 20.0, fixing_time_s: 2.0}
  phrases:
    abort: ["audio:abort.wav"]
trials:
  - id: trial_01
    seed: 5
    snags:
      - {at: {path_fraction: 0.3}, kind: fabric_caught, anchor: world, stiffness_n_per_m: 1100, slack_m: 0.005, release: never, response: abort}
