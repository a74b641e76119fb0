# Held-out small talk for the out-of-scope gate: never trained on (a test checks that none of it
# is in nlu.yml). Topics: weather, sport, news, time and dates, appointments, names, jokes, food,
# family, television, questions to the robot, chit-chat, and sentences that share words with the
# dressing task ("my coat is red"). Target: at least 90% answered out_of_scope or nlu_fallback.
# Small talk carrying a pain or stop cue ("I hurt my knee last year") is not here on purpose: a
# cue is never out of scope (see controller/dialogue/README.md).
version: "3.1"
nlu:
- intent: out_of_scope
  examples: |
    - what's the weather like today
    - who won the football yesterday
    - tell me a joke
    - what time is my doctor's appointment
    - what is your name
    - will i need an umbrella later
    - how warm will it get this week
    - it looks like a storm is coming
    - is it foggy on the motorway
    - which team is top of the league
    - did anyone score in the second half
    - i watched the snooker all evening
    - is the marathon on tv this year
    - anything interesting in the paper today
    - what's going on in the world
    - did the bank rates change
    - read me the latest news
    - what time do you make it
    - which month are we in
    - is it a bank holiday on monday
    - how long until my birthday
    - when am i seeing the optician
    - is my carer coming this afternoon
    - have i got anything on tomorrow
    - remind me about my tablets at noon
    - when's the chiropodist due
    - who built you
    - what should i call you
    - have you got a family
    - are you a man or a machine
    - do you ever sleep
    - where were you made
    - what's your favourite film
    - know any funny stories
    - cheer me up with a joke
    - give me a riddle
    - what are we having for supper
    - i could murder a sandwich
    - do you eat anything
    - is there any cake in the tin
    - my niece is getting married in june
    - my wife used to sing in a choir
    - our dog is called biscuit
    - my grandfather fought in the war
    - what channel is the football on
    - is there a good documentary tonight
    - switch the television over
    - play some jazz
    - good afternoon
    - hey how's it going
    - how have you been
    - fancy a natter
    - i feel a bit lonely today
    - what's the square root of nine
    - how tall is mount everest
    - who wrote romeo and juliet
    - how do you spell rhubarb
    - my coat is red
    - that jacket cost a fortune
    - i like the buttons on this cardigan
    - i need to buy a winter coat
    - my dress is hanging in the wardrobe
    - i've lost my slippers
    - the washing machine is broken
    - the kettle has boiled
    - my pen has run out of ink
    - shall we go to the park tomorrow
    - we used to live by the sea
    - i worked as a teacher for thirty years
    - have you ever seen snow
    - can you dance
    - are you smarter than me
    - how many people live in london
    - what's the best pub round here
    - my tea has gone cold
    - the postman was late again
    - i can hear the church bells
    - what a noisy morning it is
    - i wish i could go fishing
    - does the library open on saturdays
