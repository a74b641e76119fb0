# The dressing chatbot's domain (Rasa 3 format): the intents it understands and everything it
# says. {speed_percent}, {previous_percent} and {attempt} are filled in by the dialogue manager.
version: "3.1"

intents:
  - start_dressing
  - garment_ready
  - snag_assist
  - snag_fixed
  - cannot_resolve
  - try_autonomous
  - abort_task
  - more_gentle
  - report_pain
  - pause_dressing
  - resume_dressing
  - speed_ok
  - affirm
  - deny
  - out_of_scope   # small talk: a short reply, nothing changes

entities:
  - body_part      # where a pain report says it hurts (recorded in the dialogue log)

responses:
  # Acknowledgements of a request passed to the controller.
  utter_ack_start:
  - text: "Okay, let's get you dressed."
  utter_ack_garment_ready:
  - text: "Thanks, I'll take hold of it now."
  utter_ack_snag_assist:
  - text: "Thank you. I'll keep my arm loose while you work on it."
  utter_ack_snag_fixed:
  - text: "Great, thanks for sorting that out."
  utter_ack_cannot_resolve:
  - text: "No problem, that one looks awkward."
  utter_ack_try_autonomous:
  - text: "Alright, I'll back off a little and have another go on my own."
  utter_ack_abort:
  - text: "Understood, I'm ending the task."
  utter_ack_more_gentle:
  - text: "Of course, I'll go more slowly."
  utter_ack_report_pain:
  - text: "I'm sorry to hear that."
  utter_ack_pause:
  - text: "Okay, one moment."
  utter_ack_resume:
  - text: "Okay, picking up where we were."
  utter_ack_speed_ok:
  - text: "Good, I'll keep to this speed."

  # Answers that send nothing to the robot.
  utter_ask_rephrase:
  - text: "Sorry, I didn't quite catch that. Could you say it another way?"
  - text: "I'm not sure what you mean. Could you put it differently?"
  utter_paused_unclear:
  - text: "I didn't fully understand, so I've stopped moving to be safe. Tell me what you need."
  utter_take_your_time:
  - text: "No rush. Let me know once the garment is in my gripper."
  utter_ask_follow_up_again:
  - text: "Just to be sure: should I end the task, or try to free the sleeve by myself?"
  utter_ask_pain_choice_again:
  - text: "I'm staying still. Should I carry on more slowly, or end the task?"
  utter_nothing_to_confirm:
  - text: "There's nothing waiting for a yes or no right now. What would you like me to do?"
  utter_still_paused:
  - text: "I'm holding still. Say 'carry on' whenever you're ready."
  utter_queue_full:
  - text: "I couldn't pass that on to the arm just now. Please say it once more."
  utter_guarded:
  - text: "That sounded like something might be wrong, so I'm not moving. Tell me how you are."
  utter_out_of_scope:
  - text: "I'm afraid I can only help with getting dressed."
  - text: "That's beyond me, sorry. I'm here to help you get dressed."

  # Prompts the controller asks for.
  utter_prompt_place_garment:
  - text: "Please put the garment in my gripper and tell me when it's there."
  utter_prompt_snag:
  - text: "The sleeve has caught on something and I've stopped. Can you free it for me, or would you rather I end the task?"
  utter_prompt_snag_follow_up:
  - text: "It's still caught. Shall I end the task, or have a go at freeing it myself?"
  utter_prompt_pain:
  - text: "I've stopped because you're hurting. Shall I carry on more gently, or end the task?"
  utter_prompt_speed_check:
  - text: "I'm now at {speed_percent}% of the normal speed. Is that better, or would you like me to stop?"
  utter_prompt_paused:
  - text: "I'm holding still. Tell me when you'd like me to carry on."

  # Controller events.
  utter_grasping:
  - text: "Closing my gripper on the garment."
  utter_compliance_on:
  - text: "My arm is loose now, so you can move it and the fabric freely."
  utter_assist_go_ahead:
  - text: "Go ahead. Tell me when the fabric is free."
  utter_recovery_compliance:
  - text: "Easing off for a moment to release the pull on the fabric."
  utter_recovery_attempt:
  - text: "Trying to free the sleeve myself (attempt {attempt})."
  utter_recovery_done:
  - text: "That worked, the sleeve is free again."
  utter_snag_cleared:
  - text: "The sleeve is free again."
  utter_resumed:
  - text: "Carrying on with the dressing."
  utter_speed_changed:
  - text: "Speed lowered from {previous_percent}% to {speed_percent}%."
  utter_abort_minimum_speed:
  - text: "I can't go any slower than this, and it still isn't comfortable for you, so I'm ending the task and getting someone to help. Take care."
  utter_abort_user:
  - text: "Ending the task as you asked. I'll let go of the garment and move away."
  utter_abort_recovery_timeout:
  - text: "I couldn't free the sleeve in time, so I'm ending the task and moving to a safe spot."
  utter_abort_no_reply:
  - text: "I didn't hear back from you, so I'm ending the task to be safe."
  utter_abort_sensor_fault:
  - text: "One of my sensors isn't reading properly, so I'm ending the task to be safe."
  utter_abort_pose_lost:
  - text: "I lost track of where your arm is, so I'm ending the task to be safe."
  utter_abort_other:
  - text: "I'm ending the task now."
  utter_home_reached:
  - text: "I'm back at my resting position."
  utter_completed:
  - text: "All done, your jacket is on. I've let go and moved back."
  utter_emergency_stop:
  - text: "Emergency stop: I've halted and won't move again until I'm reset."
  utter_request_not_now:
  - text: "I can't do that at this point, so I'm carrying on as before."

actions:
  - utter_ack_start
  - utter_ask_rephrase
  - action_send_request
