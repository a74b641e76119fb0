version: "3.1"
nlu:
- intent: fly_away
  examples: |
    - take off
