# rad chat with the link silent for the first 5 s: what is typed then never reaches the chatbot.
set: chat_silence
description: "rad chat test: a chat_silence fault at the start"
defaults:
  mode: human
  time_limit_s: 60
trials:
  - id: silent_start
    seed: 5
    faults:
      - {kind: chat_silence, at_s: 0, duration_s: 5}
