set: bad
trials:
  - id: a
    seed: 1
    colour: blue
