# Held-out test examples for `rad nlu evaluate`. Never used for training: a test checks that
# none of them appears in nlu.yml.
version: "3.1"
nlu:
- intent: start_dressing
  examples: |
    - could you help me get my jacket on
    - Let's start dressing.
    - i want to get dressed now
    - please start putting my coat on
    - can we begin?
    - BEGIN DRESSING
    - help me dress my [arm](body_part)
    - start the dressing please
    - lets get the jacket on
    - i'd like some help getting dressed
- intent: garment_ready
  examples: |
    - the coat is in your gripper now
    - it's in your hand
    - I've placed the jacket
    - you're holding it now
    - garment is in the gripper
    - ok, the jacket's in place
    - the cardigan is in your grip
    - its in the grippr
    - put it in, you have it
- intent: snag_assist
  examples: |
    - I'll free the fabric for you
    - let me sort it
    - yes I'll untangle the jacket
    - I can free the sleeve
    - I'll loosen it up
    - let me help you with that
    - i'll fix it for you
    - leave it with me
    - ill sort out the fabric
- intent: snag_fixed
  examples: |
    - the sleeve is free now
    - sorted, it's loose
    - I've freed it
    - the snag is gone now
    - it's untangled
    - fixed the snag
    - the fabric is no longer stuck
    - all fixed, you can carry on
    - ok its free
- intent: cannot_resolve
  examples: |
    - I can't untangle the fabric
    - I'm unable to free it
    - it's still stuck, I can't do it
    - i can't get it loose
    - I can't fix the snag
    - I'm not able to reach the sleeve
    - it won't come free
    - tried, but I cant sort it
    - no, I can't manage that
- intent: try_autonomous
  examples: |
    - you try it
    - try to fix it yourself
    - have a go on your own
    - can you free it yourself
    - see if you can sort it out
    - try by yourself
    - you give it a try
    - attempt to free it on your own
    - let the robot sort it out
- intent: abort_task
  examples: |
    - abort the task
    - cancel it
    - stop the dressing completely
    - I want to end the task
    - call the whole thing off
    - Abort it!
    - stop, I don't want to do this anymore
    - end dressing
    - cancel everything
    - I give up, stop the task
    - abort now
    - quit the dressing
- intent: more_gentle
  examples: |
    - slower please
    - can you slow down
    - be a little gentler
    - gentle please
    - go more slowly
    - you're too fast
    - reduce your speed
    - take it easy
    - slow down a bit more
    - be gentler with me
    - less speed please
- intent: report_pain
  examples: |
    - ouch that hurts
    - my [arm](body_part) is hurting
    - ow ow ow
    - I'm in a lot of pain
    - that's painful
    - it hurts my [shoulder](body_part)
    - my [elbow](body_part) is sore
    - too tight!
    - it's pinching my [wrist](body_part)
    - that is very uncomfortable
    - OUCH!! my [arm](body_part)
    - my [arm](body_part) aches
    - pain in my [elbow](body_part)
    - that hurt
- intent: pause_dressing
  examples: |
    - wait a moment
    - pause please
    - hold on a sec
    - stop for a second
    - just a second
    - wait up!
    - hang on
    - please pause the dressing
    - hold still please
    - STOP NOW
    - give me a moment
    - can you wait
    - stop moving please
- intent: resume_dressing
  examples: |
    - please continue
    - keep going please
    - carry on now
    - you can resume
    - ok, go on
    - continue dressing
    - resume the dressing
    - go ahead now
    - let's continue
- intent: speed_ok
  examples: |
    - that's much better
    - this speed is good
    - it's fine now
    - better now, thank you
    - the speed is fine
    - this is better
    - that pace is good
    - yes this is comfortable
    - ok that's good
- intent: affirm
  examples: |
    - yes, definitely!
    - yeah sure
    - Yes, correct.
    - yup
    - sure thing
    - ok then
    - absolutely yes
    - yes that's right
    - yeh
- intent: deny
  examples: |
    - no no no
    - no thank you
    - nope, not really
    - no not at all
    - No, I don't.
    - not really, no
    - nah thanks
    - I don't think it is
    - no it's not
