set: minimal
trials:
  - id: only
    seed: 7
