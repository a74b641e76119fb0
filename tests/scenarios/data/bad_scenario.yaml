set: broken
trials:
  - id: t1
    seed: 1
    snags:
      - {at: {path_fraction: 0.5}, stifness_n_per_m: 300}
