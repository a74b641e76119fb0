version: "3.1"
intents:
  - affirm
  - deny
responses:
  utter_ask:
    - text: "shall I?"
actions: []
