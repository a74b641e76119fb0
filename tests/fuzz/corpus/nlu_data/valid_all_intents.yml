version: "3.1"
nlu:
- intent: start_dressing
  examples: |
    - start dressing please
    - start dressing now
- intent: garment_ready
  examples: |
    - garment ready please
    - garment ready now
- intent: snag_assist
  examples: |
    - snag assist please
    - snag assist now
- intent: snag_fixed
  examples: |
    - snag fixed please
    - snag fixed now
- intent: cannot_resolve
  examples: |
    - cannot resolve please
    - cannot resolve now
- intent: try_autonomous
  examples: |
    - try autonomous please
    - try autonomous now
- intent: abort_task
  examples: |
    - abort task please
    - abort task now
- intent: more_gentle
  examples: |
    - more gentle please
    - more gentle now
- intent: report_pain
  examples: |
    - my [elbow](body_part) hurts
    - my [upper arm]{"entity": "body_part", "value": "arm"} is sore
    - report pain please
    - report pain now
- intent: pause_dressing
  examples: |
    - pause dressing please
    - pause dressing now
- intent: resume_dressing
  examples: |
    - resume dressing please
    - resume dressing now
- intent: speed_ok
  examples: |
    - speed ok please
    - speed ok now
- intent: affirm
  examples: |
    - affirm please
    - affirm now
- intent: deny
  examples: |
    - deny please
    - deny now
- intent: out_of_scope
  examples: |
    - what is the weather like
    - tell me a story
- synonym: shoulder
  examples: |
    - shoulders
- regex: number
  examples: |
    - \d+
- lookup: body_part
  examples: |
    - wrist
    - elbow
