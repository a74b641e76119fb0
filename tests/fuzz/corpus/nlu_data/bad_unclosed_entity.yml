version: "3.1"
nlu:
- intent: report_pain
  examples: |
    - my [elbow](body_part hurts
