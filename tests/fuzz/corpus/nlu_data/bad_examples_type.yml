version: "3.1"
nlu:
- intent: affirm
  examples: [yes, yeah]
- intent: deny
- examples: |
    - no
