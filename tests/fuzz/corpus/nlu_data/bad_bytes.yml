nlu:
- intent: affirm
  examples: |
    - Ã( bad utf8
    -
    - bell
