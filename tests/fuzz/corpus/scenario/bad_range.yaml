set: range
defaults: {time_limit_s: -5, participant: {reaction_delay_s: 1e309, typo_probability: 2}}
trials:
  - id: "../escape"
    seed: -1
    snags:
      - {at: {path_fraction: 1.5, segment: LELB}, kind: direct_force, force_n: 0, duration_s: -1}
