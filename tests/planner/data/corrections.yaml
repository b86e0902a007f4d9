# Labelled corpus of operator corrections: what people say after seeing a plan or a result.
# Each entry gives the context being corrected, the utterance, and what it asks for.
# Written by hand for this benchmark, independently of the planner's lexicon and of the
# scripted operator's templates (neither was consulted while writing it).
# Frame: left = +y, right = -y, in front of = farther from the arms (+x); shifts are [dx, dy] in metres.

# ---------------------------------------------------------------- relation
- kind: relation
  context: {object: red cube, planned: right_of, reference: blue cube}
  text: "no, put it on the other side"
  expect: {object: red cube, relation: left_of}
- kind: relation
  context: {object: green cube, planned: left_of, reference: purple cube}
  text: "Other side, please."
  expect: {object: green cube, relation: right_of}
- kind: relation
  context: {object: blue cube, planned: in_front_of, reference: red cube}
  text: "opposite side"
  expect: {object: blue cube, relation: behind}
- kind: relation
  context: {object: purple cube, planned: behind, reference: green cube}
  text: "Put it on the opposite side of the green cube."
  expect: {object: purple cube, relation: in_front_of, reference: green cube}
- kind: relation
  context: {object: red cube, planned: left_of, reference: green cube}
  text: "flip it"
  expect: {object: red cube, relation: right_of}
- kind: relation
  context: {object: blue cube, planned: right_of, reference: purple cube}
  text: "not that side, the other one"
  expect: {object: blue cube, relation: left_of}
- kind: relation
  context: {object: green cube, planned: behind, reference: blue cube}
  text: "Wrong side - the other side of the blue cube."
  expect: {object: green cube, relation: in_front_of, reference: blue cube}
- kind: relation
  context: {object: purple cube, planned: in_front_of, reference: red cube}
  text: "Flip it to the other side."
  expect: {object: purple cube, relation: behind}
- kind: relation
  context: {object: red cube, planned: right_of, reference: blue cube}
  text: "that's wrong, the red cube should be left of the blue one"
  expect: {object: red cube, relation: left_of, reference: blue cube}
- kind: relation
  context: {object: blue cube, planned: right_of, reference: green cube}
  text: "not right, left of it"
  expect: {object: blue cube, relation: left_of}
- kind: relation
  context: {object: red cube, planned: behind, reference: purple cube}
  text: "Nope. Left of the blue cube."
  expect: {object: red cube, relation: left_of, reference: blue cube}
- kind: relation
  context: {object: green cube, planned: behind, reference: red cube}
  text: "I said in front of, not behind"
  expect: {object: green cube, relation: in_front_of}
- kind: relation
  context: {object: purple cube, planned: right_of, reference: blue cube}
  text: "it's to the right of the blue cube now; I wanted it on the left"
  expect: {object: purple cube, relation: left_of, reference: blue cube}
- kind: relation
  context: {object: blue cube, planned: on_top, reference: red cube}
  text: "Not on top - put it behind the red cube."
  expect: {object: blue cube, relation: behind, reference: red cube}
- kind: relation
  context: {object: red cube, planned: in_front_of, reference: green cube}
  text: "No, behind it."
  expect: {object: red cube, relation: behind}
- kind: relation
  context: {object: green cube, planned: left_of, reference: blue cube}
  text: "Left is wrong. I want it on the right of the blue cube."
  expect: {object: green cube, relation: right_of, reference: blue cube}
- kind: relation
  context: {object: purple cube, planned: on_top, reference: green cube}
  text: "Don't stack it; put it in front of the green cube instead."
  expect: {object: purple cube, relation: in_front_of, reference: green cube}
- kind: relation
  context: {object: red cube, planned: right_of, reference: purple cube}
  text: "Wrong way - it belongs on the left."
  expect: {object: red cube, relation: left_of}
- kind: relation
  context: {object: blue cube, planned: behind, reference: purple cube}
  text: "Not behind the purple cube, in front of it."
  expect: {object: blue cube, relation: in_front_of, reference: purple cube}
- kind: relation
  context: {object: green cube, planned: in_front_of, reference: red cube}
  text: "That's the wrong side of the red cube; move it to the opposite side."
  expect: {object: green cube, relation: behind, reference: red cube}
- kind: relation
  context: {object: purple cube, planned: left_of, reference: blue cube}
  text: "Other side of the blue one."
  expect: {object: purple cube, relation: right_of, reference: blue cube}
- kind: relation
  context: {object: red cube, planned: on_top, reference: blue cube}
  text: "Actually, don't stack it. Put it to the right of the blue cube."
  expect: {object: red cube, relation: right_of, reference: blue cube}
- kind: relation
  context: {object: blue cube, planned: left_of, reference: green cube}
  text: "I meant on top of the green cube, not next to it."
  expect: {object: blue cube, relation: on_top, reference: green cube}
- kind: relation
  context: {object: green cube, planned: right_of, reference: purple cube}
  text: "It's sitting on the right of the purple cube; it should be behind it."
  expect: {object: green cube, relation: behind, reference: purple cube}
- kind: relation
  context: {object: purple cube, planned: behind, reference: red cube}
  text: "No no, in front."
  expect: {object: purple cube, relation: in_front_of}
- kind: relation
  context: {object: red cube, planned: left_of, reference: green cube}
  text: "Not left. Right."
  expect: {object: red cube, relation: right_of}
- kind: relation
  context: {object: blue cube, planned: in_front_of, reference: purple cube}
  text: "Closer to the arms than the purple cube, please, not farther."
  expect: {object: blue cube, relation: behind, reference: purple cube}
- kind: relation
  context: {object: green cube, planned: behind, reference: blue cube}
  text: "Farther from the arms than the blue cube, not nearer."
  expect: {object: green cube, relation: in_front_of, reference: blue cube}
- kind: relation
  context: {object: purple cube, planned: right_of, reference: red cube}
  text: "That's the wrong side. Put it on the left side of the red cube."
  expect: {object: purple cube, relation: left_of, reference: red cube}
- kind: relation
  context: {object: red cube, planned: in_front_of, reference: blue cube}
  text: "Wrong - I wanted it behind, not in front."
  expect: {object: red cube, relation: behind}
- kind: relation
  context: {object: blue cube, planned: right_of, reference: red cube}
  text: "the opposite side of the red cube, please"
  expect: {object: blue cube, relation: left_of, reference: red cube}
- kind: relation
  context: {object: green cube, planned: on_top, reference: red cube}
  text: "Put it in front of the red cube rather than on it."
  expect: {object: green cube, relation: in_front_of, reference: red cube}
- kind: relation
  context: {object: purple cube, planned: left_of, reference: green cube}
  text: "You put it on the left. It needs to go on top of the green cube."
  expect: {object: purple cube, relation: on_top, reference: green cube}
- kind: relation
  context: {object: red cube, planned: behind, reference: blue cube}
  text: "Other side."
  expect: {object: red cube, relation: in_front_of}
- kind: relation
  context: {object: blue cube, planned: left_of, reference: purple cube}
  text: "Flip sides: right of the purple cube."
  expect: {object: blue cube, relation: right_of, reference: purple cube}
- kind: relation
  context: {object: green cube, planned: in_front_of, reference: purple cube}
  text: "Hmm, no. The green cube goes behind the purple cube."
  expect: {object: green cube, relation: behind, reference: purple cube}
- kind: relation
  context: {object: purple cube, planned: on_top, reference: blue cube}
  text: "Not on the blue cube - left of it."
  expect: {object: purple cube, relation: left_of, reference: blue cube}
- kind: relation
  context: {object: red cube, planned: right_of, reference: green cube}
  text: "That isn't what I asked for; the red one should be on top of the green one."
  expect: {object: red cube, relation: on_top, reference: green cube}
- kind: relation
  context: {object: blue cube, planned: behind, reference: green cube}
  text: "I wanted it in front of the green cube, not behind it."
  expect: {object: blue cube, relation: in_front_of, reference: green cube}
- kind: relation
  context: {object: green cube, planned: left_of, reference: red cube}
  text: "not left of the red cube but right of it"
  expect: {object: green cube, relation: right_of, reference: red cube}
- kind: relation
  context: {object: purple cube, planned: in_front_of, reference: blue cube}
  text: "It's in front of the blue cube now. I wanted it behind."
  expect: {object: purple cube, relation: behind, reference: blue cube}
- kind: relation
  context: {object: red cube, planned: left_of, reference: purple cube}
  text: "Right now it's on the left; put it on the other side."
  expect: {object: red cube, relation: right_of}
- kind: relation
  context: {object: blue cube, planned: on_top, reference: green cube}
  text: "Take it off the green cube and put it to the left of the red cube."
  expect: {object: blue cube, relation: left_of, reference: red cube}
- kind: relation
  context: {object: green cube, planned: right_of, reference: blue cube}
  text: "Wrong side again. Opposite side, please."
  expect: {object: green cube, relation: left_of}
- kind: relation
  context: {object: purple cube, planned: behind, reference: green cube}
  text: "Not behind. On top."
  expect: {object: purple cube, relation: on_top}
- kind: relation
  context: {object: red cube, planned: in_front_of, reference: purple cube}
  text: "Put it on the purple cube instead."
  expect: {object: red cube, relation: on_top, reference: purple cube}
- kind: relation
  context: {object: blue cube, planned: right_of, reference: purple cube}
  text: "No, I said left, not right."
  expect: {object: blue cube, relation: left_of}
- kind: relation
  context: {object: green cube, planned: behind, reference: red cube}
  text: "No - put it on the other side of the red one."
  expect: {object: green cube, relation: in_front_of, reference: red cube}
- kind: relation
  context: {object: purple cube, planned: left_of, reference: red cube}
  text: "The purple cube belongs to the right of the red cube, not to its left."
  expect: {object: purple cube, relation: right_of, reference: red cube}
- kind: relation
  context: {object: red cube, planned: on_top, reference: green cube}
  text: "Don't put it on the green cube; put it behind the blue cube."
  expect: {object: red cube, relation: behind, reference: blue cube}
- kind: relation
  context: {object: blue cube, planned: in_front_of, reference: green cube}
  text: "It should be nearer the arms than the green cube."
  expect: {object: blue cube, relation: behind, reference: green cube}
- kind: relation
  context: {object: green cube, planned: left_of, reference: purple cube}
  text: "Move it to the opposite side of the purple cube."
  expect: {object: green cube, relation: right_of, reference: purple cube}
- kind: relation
  context: {object: purple cube, planned: right_of, reference: green cube}
  text: "Just flip it."
  expect: {object: purple cube, relation: left_of}
- kind: relation
  context: {object: red cube, planned: behind, reference: green cube}
  text: "Not that side, the other one."
  expect: {object: red cube, relation: in_front_of}
- kind: relation
  context: {object: blue cube, planned: left_of, reference: red cube}
  text: "That's not right: on top of the red cube."
  expect: {object: blue cube, relation: on_top, reference: red cube}
- kind: relation
  context: {object: green cube, planned: in_front_of, reference: blue cube}
  text: "That's not right. Behind the blue one."
  expect: {object: green cube, relation: behind, reference: blue cube}
- kind: relation
  context: {object: purple cube, planned: behind, reference: red cube}
  text: "No. Right of the red cube."
  expect: {object: purple cube, relation: right_of, reference: red cube}
- kind: relation
  context: {object: red cube, planned: right_of, reference: blue cube}
  text: "Right? No - left!"
  expect: {object: red cube, relation: left_of}
- kind: relation
  context: {object: blue cube, planned: on_top, reference: purple cube}
  text: "Put it in front of the purple cube, not on it."
  expect: {object: blue cube, relation: in_front_of, reference: purple cube}
- kind: relation
  context: {object: green cube, planned: right_of, reference: red cube}
  text: "It's on the wrong side of the red cube - put it on the left."
  expect: {object: green cube, relation: left_of, reference: red cube}
- kind: relation
  context: {object: purple cube, planned: in_front_of, reference: green cube}
  text: "The other side, the one closer to the arms."
  expect: {object: purple cube, relation: behind}
- kind: relation
  context: {object: red cube, planned: left_of, reference: blue cube}
  text: "Not left of the blue cube: in front of it."
  expect: {object: red cube, relation: in_front_of, reference: blue cube}
- kind: relation
  context: {object: blue cube, planned: behind, reference: red cube}
  text: "I wanted the blue cube farther away from the arms than the red cube."
  expect: {object: blue cube, relation: in_front_of, reference: red cube}
- kind: relation
  context: {object: green cube, planned: on_top, reference: purple cube}
  text: "Not stacked - to the right of the purple one."
  expect: {object: green cube, relation: right_of, reference: purple cube}
- kind: relation
  context: {object: purple cube, planned: right_of, reference: blue cube}
  text: "It should be on its left instead."
  expect: {object: purple cube, relation: left_of}
- kind: relation
  context: {object: red cube, planned: in_front_of, reference: green cube}
  text: "Other side of it, please."
  expect: {object: red cube, relation: behind}

# ---------------------------------------------------------------- exclude
- kind: exclude
  context: {object: red cube, planned: right_of, reference: blue cube}
  text: "not on its right side"
  expect: {object: red cube, relation: right_of}
- kind: exclude
  context: {object: green cube}
  text: "Anywhere but on top of the purple cube."
  expect: {object: green cube, relation: on_top}
- kind: exclude
  context: {object: blue cube, planned: behind, reference: red cube}
  text: "Not behind it."
  expect: {object: blue cube, relation: behind}
- kind: exclude
  context: {object: purple cube}
  text: "Don't put it to the left of the green cube."
  expect: {object: purple cube, relation: left_of}
- kind: exclude
  context: {object: red cube}
  text: "Whatever you do, don't stack it on the blue one."
  expect: {object: red cube, relation: on_top}
- kind: exclude
  context: {object: green cube, planned: in_front_of, reference: red cube}
  text: "Not in front."
  expect: {object: green cube, relation: in_front_of}
- kind: exclude
  context: {object: blue cube}
  text: "I don't want the blue cube to the right of the purple cube."
  expect: {object: blue cube, relation: right_of}
- kind: exclude
  context: {object: purple cube, planned: on_top, reference: red cube}
  text: "Not on top of the red cube, please."
  expect: {object: purple cube, relation: on_top}
- kind: exclude
  context: {object: red cube}
  text: "Keep it off the left side of the green cube."
  expect: {object: red cube, relation: left_of}
- kind: exclude
  context: {object: green cube, planned: behind, reference: blue cube}
  text: "It shouldn't go behind the blue cube."
  expect: {object: green cube, relation: behind}
- kind: exclude
  context: {object: blue cube}
  text: "Avoid putting it in front of the red cube."
  expect: {object: blue cube, relation: in_front_of}
- kind: exclude
  context: {object: purple cube, planned: right_of, reference: green cube}
  text: "Not to the right."
  expect: {object: purple cube, relation: right_of}
- kind: exclude
  context: {object: red cube}
  text: "No stacking - don't put it on top of anything."
  expect: {object: red cube, relation: on_top}
- kind: exclude
  context: {object: green cube, planned: left_of, reference: purple cube}
  text: "The left side is off limits."
  expect: {object: green cube, relation: left_of}
- kind: exclude
  context: {object: blue cube}
  text: "Please don't place it behind the green cube."
  expect: {object: blue cube, relation: behind}
- kind: exclude
  context: {object: purple cube}
  text: "Never in front of the blue cube."
  expect: {object: purple cube, relation: in_front_of}
- kind: exclude
  context: {object: red cube, planned: left_of, reference: blue cube}
  text: "Not there - not on the left."
  expect: {object: red cube, relation: left_of}
- kind: exclude
  context: {object: green cube}
  text: "It must not end up on top of the red cube."
  expect: {object: green cube, relation: on_top}

# ---------------------------------------------------------------- preference
- kind: preference
  context: {object: red cube}
  text: "by beside I mean to its left"
  expect: {word: beside, relation: left_of}
- kind: preference
  context: {}
  text: "when I say in front of I mean closer to the arms"
  expect: {word: in_front_of, relation: behind}
- kind: preference
  context: {object: green cube}
  text: "Next to means on the right for me."
  expect: {word: next_to, relation: right_of}
- kind: preference
  context: {}
  text: "When I say near, I mean in front of it."
  expect: {word: near, relation: in_front_of}
- kind: preference
  context: {object: blue cube}
  text: "For me, beside means on the right-hand side."
  expect: {word: beside, relation: right_of}
- kind: preference
  context: {}
  text: "By behind I mean farther from the arms."
  expect: {word: behind, relation: in_front_of}
- kind: preference
  context: {object: purple cube}
  text: "Next to = to the left, please."
  expect: {word: next_to, relation: left_of}
- kind: preference
  context: {}
  text: "If I say close to, I mean right behind it."
  expect: {word: near, relation: behind}
- kind: preference
  context: {object: red cube}
  text: "Whenever I say alongside, put it on the left."
  expect: {word: beside, relation: left_of}
- kind: preference
  context: {}
  text: "Adjacent to means in front of, in my book."
  expect: {word: next_to, relation: in_front_of}
- kind: preference
  context: {}
  text: "In front of, for me, means the side farther away from the arms."
  expect: {word: in_front_of, relation: in_front_of}
- kind: preference
  context: {}
  text: "When I say behind, I mean between the cube and the arms."
  expect: {word: behind, relation: behind}
- kind: preference
  context: {object: green cube}
  text: "Near means on its right side."
  expect: {word: near, relation: right_of}
- kind: preference
  context: {}
  text: "By 'next to' I mean behind it, towards the arms."
  expect: {word: next_to, relation: behind}
- kind: preference
  context: {object: blue cube}
  text: "I use beside to mean in front of."
  expect: {word: beside, relation: in_front_of}
- kind: preference
  context: {object: red cube}
  text: "When I say by the blue cube, I mean to the left of it."
  expect: {word: near, relation: left_of}
- kind: preference
  context: {}
  text: "In my instructions, 'in front of' means nearer to the robot."
  expect: {word: in_front_of, relation: behind}
- kind: preference
  context: {}
  text: "Behind means closer to the robot arms, as you'd expect."
  expect: {word: behind, relation: behind}
- kind: preference
  context: {object: purple cube}
  text: "By the side of - that's the left side for me."
  expect: {word: beside, relation: left_of}
- kind: preference
  context: {}
  text: "Next to: I always mean the right side."
  expect: {word: next_to, relation: right_of}
- kind: preference
  context: {object: green cube}
  text: "Close to means directly behind it."
  expect: {word: near, relation: behind}
- kind: preference
  context: {}
  text: "When I tell you to put something beside something, I mean behind it."
  expect: {word: beside, relation: behind}
- kind: preference
  context: {}
  text: "I think of 'in front of' from my side of the table, so it means closer to the arms."
  expect: {word: in_front_of, relation: behind}
- kind: preference
  context: {}
  text: "When I say behind I'm standing opposite the arms, so behind means farther from them."
  expect: {word: behind, relation: in_front_of}
- kind: preference
  context: {object: blue cube}
  text: "Near should be read as left of."
  expect: {word: near, relation: left_of}
- kind: preference
  context: {}
  text: "Adjacent means to the right."
  expect: {word: next_to, relation: right_of}
- kind: preference
  context: {object: red cube}
  text: "Beside means in front, for this task."
  expect: {word: beside, relation: in_front_of}
- kind: preference
  context: {}
  text: "Next to means on the left-hand side."
  expect: {word: next_to, relation: left_of}
- kind: preference
  context: {object: purple cube}
  text: "Near, for me, is in front of."
  expect: {word: near, relation: in_front_of}
- kind: preference
  context: {}
  text: "Alongside = to its right."
  expect: {word: beside, relation: right_of}
- kind: preference
  context: {object: green cube}
  text: "When I say next to, I mean in front of it."
  expect: {word: next_to, relation: in_front_of}
- kind: preference
  context: {}
  text: "By near I mean behind it, on the arms' side."
  expect: {word: near, relation: behind}

# ---------------------------------------------------------------- distance
- kind: distance
  context: {object: red cube, reference: blue cube}
  text: "Keep them about 9 cm apart."
  expect: {meters: 0.09}
- kind: distance
  context: {object: green cube, reference: purple cube}
  text: "Leave 12 cm between the centres."
  expect: {meters: 0.12}
- kind: distance
  context: {object: blue cube, reference: red cube}
  text: "The centres should be 10 centimetres apart."
  expect: {meters: 0.10}
- kind: distance
  context: {object: purple cube, reference: blue cube}
  text: "Put it 7.5 cm away from the blue cube, centre to centre."
  expect: {meters: 0.075}
- kind: distance
  context: {object: red cube, reference: green cube}
  text: "Too close - I want 15 cm between them."
  expect: {meters: 0.15}
- kind: distance
  context: {object: green cube, reference: blue cube}
  text: "Space them 80 mm apart."
  expect: {meters: 0.08}
- kind: distance
  context: {object: blue cube, reference: purple cube}
  text: "Centre distance should be 0.1 m."
  expect: {meters: 0.1}
- kind: distance
  context: {object: purple cube, reference: red cube}
  text: "Move it further so there's 20 cm between the two cubes."
  expect: {meters: 0.20}
- kind: distance
  context: {object: red cube, reference: purple cube}
  text: "I'd like exactly 6 cm from centre to centre."
  expect: {meters: 0.06}
- kind: distance
  context: {object: green cube, reference: red cube}
  text: "Leave a gap so the centres are 11 cm apart."
  expect: {meters: 0.11}
- kind: distance
  context: {object: blue cube, reference: green cube}
  text: "Put them 0.08 metres apart."
  expect: {meters: 0.08}
- kind: distance
  context: {object: purple cube, reference: green cube}
  text: "That's too far apart; make it 7 cm."
  expect: {meters: 0.07}
- kind: distance
  context: {object: red cube, reference: blue cube}
  text: "The distance between their centres should be about 130 mm."
  expect: {meters: 0.13}
- kind: distance
  context: {object: red cube, reference: blue cube}
  text: "Keep roughly 9.5 cm between the red and the blue cube."
  expect: {meters: 0.095}
- kind: distance
  context: {object: green cube, reference: purple cube}
  text: "Around 25 centimetres apart, please."
  expect: {meters: 0.25}
- kind: distance
  context: {object: blue cube, reference: red cube}
  text: "Bring it closer: 6.5 cm centre to centre."
  expect: {meters: 0.065}
- kind: distance
  context: {object: purple cube, reference: blue cube}
  text: "I want 100 millimetres between the cubes."
  expect: {meters: 0.1}
- kind: distance
  context: {object: red cube, reference: green cube}
  text: "Spacing of 14 cm, please."
  expect: {meters: 0.14}
- kind: distance
  context: {object: green cube, reference: blue cube}
  text: "They should be 0.12 m apart, centre to centre."
  expect: {meters: 0.12}
- kind: distance
  context: {object: blue cube, reference: purple cube}
  text: "Can you leave about 8 cm between them?"
  expect: {meters: 0.08}
- kind: distance
  context: {object: purple cube, reference: green cube}
  text: "Place it 9 cm from the green cube."
  expect: {meters: 0.09}
- kind: distance
  context: {object: red cube, reference: purple cube}
  text: "Make the centre-to-centre distance 16 cm."
  expect: {meters: 0.16}

# ---------------------------------------------------------------- reach
- kind: reach
  context: {object: red cube}
  text: "The left arm can't reach the red cube."
  expect: {arm: left, object: red cube}
- kind: reach
  context: {object: blue cube}
  text: "The right arm cannot get to the blue cube."
  expect: {arm: right, object: blue cube}
- kind: reach
  context: {object: green cube}
  text: "the left arm won't get there"
  expect: {arm: left, object: green cube}
- kind: reach
  context: {object: purple cube}
  text: "that's too far for the right gripper"
  expect: {arm: right, object: purple cube}
- kind: reach
  context: {object: red cube, arm: left}
  text: "wrong arm, it's on the other side"
  expect: {arm: left, object: red cube}
- kind: reach
  context: {object: green cube}
  text: "The green cube is out of reach for the right arm."
  expect: {arm: right, object: green cube}
- kind: reach
  context: {object: blue cube, arm: right}
  text: "That arm can't reach it."
  expect: {arm: right, object: blue cube}
- kind: reach
  context: {object: purple cube}
  text: "The purple cube is on the right side, so the left arm can't pick it up."
  expect: {arm: left, object: purple cube}
- kind: reach
  context: {object: red cube}
  text: "Left arm is too short for that one."
  expect: {arm: left, object: red cube}
- kind: reach
  context: {object: red cube}
  text: "The right arm won't be able to grab the red cube; it's too far away."
  expect: {arm: right, object: red cube}
- kind: reach
  context: {object: green cube, arm: left}
  text: "That's beyond the reach of the arm you picked."
  expect: {arm: left, object: green cube}
- kind: reach
  context: {object: blue cube}
  text: "The left gripper can't get anywhere near it."
  expect: {arm: left, object: blue cube}
- kind: reach
  context: {object: blue cube}
  text: "The blue cube is on the left-hand side; the right arm can't reach it."
  expect: {arm: right, object: blue cube}
- kind: reach
  context: {object: purple cube, arm: right}
  text: "You can't use that arm for it - it's out of reach."
  expect: {arm: right, object: purple cube}
- kind: reach
  context: {object: beer can}
  text: "The left arm doesn't reach the beer can."
  expect: {arm: left, object: beer can}
- kind: reach
  context: {object: gear}
  text: "The gear is too far for the right arm."
  expect: {arm: right, object: gear}
- kind: reach
  context: {object: red cube, arm: right}
  text: "It's on the other side of the table from the arm you chose."
  expect: {arm: right, object: red cube}
- kind: reach
  context: {object: green cube}
  text: "Right arm can't reach the green one."
  expect: {arm: right, object: green cube}
- kind: reach
  context: {object: blue cube}
  text: "It's out of the left arm's workspace."
  expect: {arm: left, object: blue cube}
- kind: reach
  context: {object: red cube}
  text: "The red cube is too far from the right arm to grasp."
  expect: {arm: right, object: red cube}
- kind: reach
  context: {object: purple cube}
  text: "The left arm will never get that far."
  expect: {arm: left, object: purple cube}
- kind: reach
  context: {object: green cube, arm: right}
  text: "Wrong arm - that one can't reach it."
  expect: {arm: right, object: green cube}
- kind: reach
  context: {object: purple cube}
  text: "There's no way the right arm can reach the purple cube."
  expect: {arm: right, object: purple cube}
- kind: reach
  context: {object: blue cube, arm: left}
  text: "Wrong arm, the cube's on the other side."
  expect: {arm: left, object: blue cube}
- kind: reach
  context: {object: green cube}
  text: "The left arm can't get at the green cube from where it is."
  expect: {arm: left, object: green cube}
- kind: reach
  context: {object: red cube}
  text: "The right arm is too far away from it."
  expect: {arm: right, object: red cube}
- kind: reach
  context: {object: purple cube}
  text: "The purple cube isn't reachable with the left arm."
  expect: {arm: left, object: purple cube}

# ---------------------------------------------------------------- handover
- kind: handover
  context: {object: red cube}
  text: "you forgot to hand it over"
  expect: {object: red cube}
- kind: handover
  context: {object: blue cube}
  text: "pass it to the other arm first"
  expect: {object: blue cube}
- kind: handover
  context: {object: green cube}
  text: "The green cube needs a handover."
  expect: {object: green cube}
- kind: handover
  context: {object: purple cube}
  text: "Hand it over to the other arm before placing it."
  expect: {object: purple cube}
- kind: handover
  context: {object: red cube}
  text: "You'll have to pass the red cube between the arms."
  expect: {object: red cube}
- kind: handover
  context: {object: blue cube}
  text: "It has to go across - do a handover."
  expect: {object: blue cube}
- kind: handover
  context: {object: purple cube}
  text: "The purple cube can't get there with one arm; hand it across."
  expect: {object: purple cube}
- kind: handover
  context: {object: green cube}
  text: "Give it to the other arm."
  expect: {object: green cube}
- kind: handover
  context: {object: blue cube}
  text: "Use a handover for the blue cube."
  expect: {object: blue cube}
- kind: handover
  context: {object: red cube}
  text: "One arm can't do this alone - transfer it to the other gripper."
  expect: {object: red cube}
- kind: handover
  context: {object: green cube}
  text: "Pass the green cube over to the right arm."
  expect: {object: green cube}
- kind: handover
  context: {object: purple cube}
  text: "Hand the purple cube to the left arm first."
  expect: {object: purple cube}
- kind: handover
  context: {object: blue cube}
  text: "The target is on the other side, so it needs to be handed over."
  expect: {object: blue cube}
- kind: handover
  context: {object: red cube}
  text: "Do a hand-off with the red cube."
  expect: {object: red cube}
- kind: handover
  context: {object: green cube}
  text: "You skipped the handover."
  expect: {object: green cube}
- kind: handover
  context: {object: purple cube}
  text: "That needs both arms: pass it across."
  expect: {object: purple cube}
- kind: handover
  context: {object: blue cube}
  text: "The blue cube should be handed from the left arm to the right arm."
  expect: {object: blue cube}
- kind: handover
  context: {object: red cube}
  text: "Transfer it between the grippers before you put it down."
  expect: {object: red cube}
- kind: handover
  context: {object: green cube}
  text: "First hand over the green cube, then place it."
  expect: {object: green cube}
- kind: handover
  context: {object: purple cube}
  text: "You can't carry it across with one arm - hand it off."
  expect: {object: purple cube}
- kind: handover
  context: {object: blue cube}
  text: "Let the right arm give the blue cube to the left arm."
  expect: {object: blue cube}
- kind: handover
  context: {object: red cube}
  text: "Pass it over."
  expect: {object: red cube}
- kind: handover
  context: {object: gear}
  text: "A handover is needed for the gear."
  expect: {object: gear}
- kind: handover
  context: {object: green cube}
  text: "It has to change hands in the middle."
  expect: {object: green cube}
- kind: handover
  context: {object: beer can}
  text: "The beer can has to be passed between the arms."
  expect: {object: beer can}
- kind: handover
  context: {object: blue cube}
  text: "Don't try to reach across; hand it over instead."
  expect: {object: blue cube}

# ---------------------------------------------------------------- arm
- kind: arm
  context: {object: red cube}
  text: "Use the left arm for it."
  expect: {object: red cube, arm: left}
- kind: arm
  context: {object: blue cube}
  text: "Pick up the blue cube with the right arm."
  expect: {object: blue cube, arm: right}
- kind: arm
  context: {object: green cube}
  text: "Left arm, please."
  expect: {object: green cube, arm: left}
- kind: arm
  context: {object: purple cube}
  text: "Let the right arm take the purple cube."
  expect: {object: purple cube, arm: right}
- kind: arm
  context: {object: red cube, arm: left}
  text: "Do it with the other arm - the right one."
  expect: {object: red cube, arm: right}
- kind: arm
  context: {object: green cube}
  text: "The green cube should be grabbed by the left gripper."
  expect: {object: green cube, arm: left}
- kind: arm
  context: {object: blue cube}
  text: "Right arm for this one."
  expect: {object: blue cube, arm: right}
- kind: arm
  context: {object: purple cube}
  text: "I'd rather the left arm picked up the purple cube."
  expect: {object: purple cube, arm: left}
- kind: arm
  context: {object: red cube, arm: right}
  text: "Switch to the left arm."
  expect: {object: red cube, arm: left}
- kind: arm
  context: {object: green cube}
  text: "Use the right gripper for the green cube."
  expect: {object: green cube, arm: right}
- kind: arm
  context: {object: purple cube}
  text: "Try it with the left arm instead."
  expect: {object: purple cube, arm: left}
- kind: arm
  context: {object: blue cube}
  text: "The blue cube is for the left arm."
  expect: {object: blue cube, arm: left}
- kind: arm
  context: {object: green cube}
  text: "Grab it with your right arm."
  expect: {object: green cube, arm: right}
- kind: arm
  context: {object: red cube}
  text: "Have the right arm do the red cube."
  expect: {object: red cube, arm: right}
- kind: arm
  context: {object: blue cube}
  text: "Not the right arm - use the left one."
  expect: {object: blue cube, arm: left}
- kind: arm
  context: {object: purple cube}
  text: "The purple cube: left arm."
  expect: {object: purple cube, arm: left}
- kind: arm
  context: {object: red cube}
  text: "Pick it with the right arm, not the left."
  expect: {object: red cube, arm: right}
- kind: arm
  context: {object: green cube}
  text: "Left arm should handle the green block."
  expect: {object: green cube, arm: left}
- kind: arm
  context: {object: purple cube}
  text: "Use the arm on the right."
  expect: {object: purple cube, arm: right}
- kind: arm
  context: {object: beer can}
  text: "Let the left arm move the beer can."
  expect: {object: beer can, arm: left}
- kind: arm
  context: {object: blue cube}
  text: "Right gripper, please."
  expect: {object: blue cube, arm: right}
- kind: arm
  context: {object: gear}
  text: "Could the right arm pick up the gear?"
  expect: {object: gear, arm: right}

# ---------------------------------------------------------------- drop
- kind: drop
  context: {object: red cube}
  text: "It fell."
  expect: {object: red cube}
- kind: drop
  context: {object: blue cube}
  text: "The blue cube slipped out of the gripper."
  expect: {object: blue cube}
- kind: drop
  context: {object: green cube}
  text: "You dropped it - pick it up again."
  expect: {object: green cube}
- kind: drop
  context: {object: purple cube}
  text: "The purple cube fell off the stack."
  expect: {object: purple cube}
- kind: drop
  context: {object: red cube}
  text: "It slipped, try again."
  expect: {object: red cube}
- kind: drop
  context: {object: green cube}
  text: "The green block tumbled off the red one."
  expect: {object: green cube}
- kind: drop
  context: {object: blue cube}
  text: "It's lying on the table now, it didn't hold."
  expect: {object: blue cube}
- kind: drop
  context: {object: purple cube}
  text: "Oops, the purple cube dropped."
  expect: {object: purple cube}
- kind: drop
  context: {object: red cube}
  text: "The gripper lost it."
  expect: {object: red cube}
- kind: drop
  context: {object: blue cube}
  text: "The blue cube has fallen over, grab it again."
  expect: {object: blue cube}
- kind: drop
  context: {object: green cube}
  text: "It fell off - pick it back up."
  expect: {object: green cube}
- kind: drop
  context: {object: red cube}
  text: "The red cube slid out of the fingers halfway."
  expect: {object: red cube}
- kind: drop
  context: {object: purple cube}
  text: "Dropped it. Regrasp, please."
  expect: {object: purple cube}
- kind: drop
  context: {object: green cube}
  text: "The green cube fell on the way."
  expect: {object: green cube}
- kind: drop
  context: {object: blue cube}
  text: "It slipped out before it got there."
  expect: {object: blue cube}
- kind: drop
  context: {object: beer can}
  text: "The beer can toppled out of the gripper."
  expect: {object: beer can}
- kind: drop
  context: {object: red cube}
  text: "It's not in the gripper anymore; it fell."
  expect: {object: red cube}
- kind: drop
  context: {object: purple cube}
  text: "The purple block slipped off the blue block."
  expect: {object: purple cube}
- kind: drop
  context: {object: green cube}
  text: "Lost grip. Pick it up again."
  expect: {object: green cube}
- kind: drop
  context: {object: blue cube}
  text: "The blue cube fell during the handover."
  expect: {object: blue cube}
- kind: drop
  context: {object: gear}
  text: "The gear slipped out of the gripper."
  expect: {object: gear}
- kind: drop
  context: {object: red cube}
  text: "It fell down; go get it again."
  expect: {object: red cube}

# ---------------------------------------------------------------- offset
# Descriptions of the error: the target moves the opposite way.
- kind: offset
  context: {object: red cube}
  text: "it's 2 cm too far to the left"
  expect: {object: red cube, shift: [0.0, -0.02]}
- kind: offset
  context: {object: blue cube}
  text: "3 cm too close to the arms"
  expect: {object: blue cube, shift: [0.03, 0.0]}
- kind: offset
  context: {object: green cube}
  text: "It's off by 2.5 cm towards the arms and 1 cm to the right."
  expect: {object: green cube, shift: [0.025, 0.01]}
- kind: offset
  context: {object: purple cube}
  text: "It's 1 cm too far to the right."
  expect: {object: purple cube, shift: [0.0, 0.01]}
- kind: offset
  context: {object: red cube}
  text: "It ended up 4 cm too far from the arms."
  expect: {object: red cube, shift: [-0.04, 0.0]}
- kind: offset
  context: {object: blue cube}
  text: "It's sitting 1.5 cm too far left."
  expect: {object: blue cube, shift: [0.0, -0.015]}
- kind: offset
  context: {object: green cube}
  text: "The cube is 2 cm too far away from the arms and 2 cm too far to the left."
  expect: {object: green cube, shift: [-0.02, -0.02]}
- kind: offset
  context: {object: purple cube}
  text: "That's 5 mm too far right."
  expect: {object: purple cube, shift: [0.0, 0.005]}
- kind: offset
  context: {object: red cube}
  text: "It's about 3 cm too near the robot."
  expect: {object: red cube, shift: [0.03, 0.0]}
- kind: offset
  context: {object: blue cube}
  text: "You overshot by 2 cm to the left."
  expect: {object: blue cube, shift: [0.0, -0.02]}
- kind: offset
  context: {object: green cube}
  text: "It landed 1 cm too far forward, away from the arms."
  expect: {object: green cube, shift: [-0.01, 0.0]}
- kind: offset
  context: {object: purple cube}
  text: "It's 3 cm off to the right and 1 cm too close to the arms."
  expect: {object: purple cube, shift: [0.01, 0.03]}
- kind: offset
  context: {object: red cube}
  text: "The red cube is 2 cm left of where it should be."
  expect: {object: red cube, shift: [0.0, -0.02]}
- kind: offset
  context: {object: blue cube}
  text: "It's 15 mm too far from the arms."
  expect: {object: blue cube, shift: [-0.015, 0.0]}
- kind: offset
  context: {object: green cube}
  text: "It's displaced 2 cm to the right."
  expect: {object: green cube, shift: [0.0, 0.02]}
- kind: offset
  context: {object: purple cube}
  text: "It sits 1 cm closer to the arms than it should."
  expect: {object: purple cube, shift: [0.01, 0.0]}
- kind: offset
  context: {object: red cube}
  text: "It's 4 cm too far left and 1.5 cm too far from the arms."
  expect: {object: red cube, shift: [-0.015, -0.04]}
- kind: offset
  context: {object: blue cube}
  text: "The block is 0.02 m too far to the right."
  expect: {object: blue cube, shift: [0.0, 0.02]}
- kind: offset
  context: {object: green cube}
  text: "About 1 cm too far towards the arms."
  expect: {object: green cube, shift: [0.01, 0.0]}
- kind: offset
  context: {object: purple cube}
  text: "It's 25 mm to the left of the target."
  expect: {object: purple cube, shift: [0.0, -0.025]}
- kind: offset
  context: {object: red cube}
  text: "It ended up 3 cm too far right and 3 cm too far from the arms."
  expect: {object: red cube, shift: [-0.03, 0.03]}
- kind: offset
  context: {object: blue cube}
  text: "It's 1 cm off, too far to the left."
  expect: {object: blue cube, shift: [0.0, -0.01]}
- kind: offset
  context: {object: green cube}
  text: "Too far left by 3 cm."
  expect: {object: green cube, shift: [0.0, -0.03]}
- kind: offset
  context: {object: purple cube}
  text: "It's 1 cm too close to the arms and 2 cm too far right."
  expect: {object: purple cube, shift: [0.01, 0.02]}
- kind: offset
  context: {object: red cube}
  text: "It ended up 2 cm too far from the robot and 1 cm too far left."
  expect: {object: red cube, shift: [-0.02, -0.01]}
# Imperatives: the target moves the way that is said.
- kind: offset
  context: {object: red cube}
  text: "move it 2 cm to the left"
  expect: {object: red cube, shift: [0.0, 0.02]}
- kind: offset
  context: {object: blue cube}
  text: "shift it 1.5 cm away from the arms"
  expect: {object: blue cube, shift: [0.015, 0.0]}
- kind: offset
  context: {object: green cube}
  text: "Nudge it 1 cm to the right."
  expect: {object: green cube, shift: [0.0, -0.01]}
- kind: offset
  context: {object: purple cube}
  text: "Move it 3 cm closer to the arms."
  expect: {object: purple cube, shift: [-0.03, 0.0]}
- kind: offset
  context: {object: red cube}
  text: "Slide it 2 cm left and 1 cm towards the arms."
  expect: {object: red cube, shift: [-0.01, 0.02]}
- kind: offset
  context: {object: blue cube}
  text: "Shift it 5 mm to the right."
  expect: {object: blue cube, shift: [0.0, -0.005]}
- kind: offset
  context: {object: green cube}
  text: "Push it 2 cm further away from the arms."
  expect: {object: green cube, shift: [0.02, 0.0]}
- kind: offset
  context: {object: purple cube}
  text: "Bring it 1.5 cm towards the arms."
  expect: {object: purple cube, shift: [-0.015, 0.0]}
- kind: offset
  context: {object: red cube}
  text: "Move it 4 cm to the left, please."
  expect: {object: red cube, shift: [0.0, 0.04]}
- kind: offset
  context: {object: blue cube}
  text: "Could you shift it 1 cm right and 2 cm away from the arms?"
  expect: {object: blue cube, shift: [0.02, -0.01]}
- kind: offset
  context: {object: green cube}
  text: "Move the target 3 cm to the right."
  expect: {object: green cube, shift: [0.0, -0.03]}
- kind: offset
  context: {object: purple cube}
  text: "Put it 2 cm further left."
  expect: {object: purple cube, shift: [0.0, 0.02]}
- kind: offset
  context: {object: red cube}
  text: "Shift it 0.01 m towards the robot."
  expect: {object: red cube, shift: [-0.01, 0.0]}
- kind: offset
  context: {object: blue cube}
  text: "Nudge it 2.5 cm away from the arms and 2.5 cm to the left."
  expect: {object: blue cube, shift: [0.025, 0.025]}
- kind: offset
  context: {object: green cube}
  text: "Move it 1 cm to the left."
  expect: {object: green cube, shift: [0.0, 0.01]}
- kind: offset
  context: {object: purple cube}
  text: "Place it 2 cm closer to the arms."
  expect: {object: purple cube, shift: [-0.02, 0.0]}
- kind: offset
  context: {object: red cube}
  text: "Move it 3 cm away from the arms and 1 cm to the right."
  expect: {object: red cube, shift: [0.03, -0.01]}
- kind: offset
  context: {object: blue cube}
  text: "Drag it 1.5 cm left."
  expect: {object: blue cube, shift: [0.0, 0.015]}
# Description and imperative together (they agree).
- kind: offset
  context: {object: green cube}
  text: "It's 2 cm too far right - move it back."
  expect: {object: green cube, shift: [0.0, 0.02]}
- kind: offset
  context: {object: purple cube}
  text: "Shift it 2 cm to the right; it's too far left."
  expect: {object: purple cube, shift: [0.0, -0.02]}

# ---------------------------------------------------------------- shortfall
- kind: shortfall
  context: {object: red cube}
  text: "It stopped 2 cm short."
  expect: {object: red cube, meters: 0.02}
- kind: shortfall
  context: {object: blue cube}
  text: "It's 3 cm short of the target."
  expect: {object: blue cube, meters: 0.03}
- kind: shortfall
  context: {object: green cube}
  text: "You didn't go far enough - 1.5 cm short."
  expect: {object: green cube, meters: 0.015}
- kind: shortfall
  context: {object: purple cube}
  text: "It came up short by about 4 cm."
  expect: {object: purple cube, meters: 0.04}
- kind: shortfall
  context: {object: red cube}
  text: "It's still 1 cm away from where it should be; it stopped too early."
  expect: {object: red cube, meters: 0.01}
- kind: shortfall
  context: {object: blue cube}
  text: "The cube stopped 25 mm before the target."
  expect: {object: blue cube, meters: 0.025}
- kind: shortfall
  context: {object: green cube}
  text: "It's 0.02 m short of the goal."
  expect: {object: green cube, meters: 0.02}
- kind: shortfall
  context: {object: purple cube}
  text: "It didn't get all the way there: 5 cm short."
  expect: {object: purple cube, meters: 0.05}
- kind: shortfall
  context: {object: red cube}
  text: "Short by 8 mm."
  expect: {object: red cube, meters: 0.008}
- kind: shortfall
  context: {object: blue cube}
  text: "It stopped about 3.5 cm before reaching the spot."
  expect: {object: blue cube, meters: 0.035}
- kind: shortfall
  context: {object: green cube}
  text: "You're 2 cm shy of the target position."
  expect: {object: green cube, meters: 0.02}
- kind: shortfall
  context: {object: purple cube}
  text: "It halted 6 cm early."
  expect: {object: purple cube, meters: 0.06}

# ---------------------------------------------------------------- wrong_object
# context.object is the cube that was (wrongly) moved or planned.
- kind: wrong_object
  context: {object: red cube}
  text: "not that one, the green cube"
  expect: {object: green cube, instead_of: red cube}
- kind: wrong_object
  context: {object: blue cube}
  text: "you moved the blue cube, I meant the red one"
  expect: {object: red cube, instead_of: blue cube}
- kind: wrong_object
  context: {object: purple cube}
  text: "Wrong cube - I wanted the blue one."
  expect: {object: blue cube, instead_of: purple cube}
- kind: wrong_object
  context: {object: green cube}
  text: "That's the green cube; I asked for the purple cube."
  expect: {object: purple cube, instead_of: green cube}
- kind: wrong_object
  context: {object: red cube}
  text: "Not the red one, the blue one."
  expect: {object: blue cube, instead_of: red cube}
- kind: wrong_object
  context: {object: blue cube}
  text: "I said the crimson block, not the navy one."
  expect: {object: red cube, instead_of: blue cube}
- kind: wrong_object
  context: {object: green cube}
  text: "You picked up the wrong block. It should have been the red block."
  expect: {object: red cube, instead_of: green cube}
- kind: wrong_object
  context: {object: blue cube}
  text: "The purple cube was supposed to move, not the blue one."
  expect: {object: purple cube, instead_of: blue cube}
- kind: wrong_object
  context: {object: blue cube}
  text: "Wrong one. Green."
  expect: {object: green cube, instead_of: blue cube}
- kind: wrong_object
  context: {object: green cube}
  text: "Put the green cube back; I wanted the red cube moved."
  expect: {object: red cube, instead_of: green cube}
- kind: wrong_object
  context: {object: purple cube}
  text: "That's the violet one - I meant the emerald one."
  expect: {object: green cube, instead_of: purple cube}
- kind: wrong_object
  context: {object: red cube}
  text: "Other cube: the purple one."
  expect: {object: purple cube, instead_of: red cube}
- kind: wrong_object
  context: {object: blue cube}
  text: "You grabbed the blue cube instead of the green cube."
  expect: {object: green cube, instead_of: blue cube}
- kind: wrong_object
  context: {object: red cube}
  text: "Hmm, the red cube isn't the one I meant - move the blue cube."
  expect: {object: blue cube, instead_of: red cube}
- kind: wrong_object
  context: {object: purple cube}
  text: "Not the purple one! The red one."
  expect: {object: red cube, instead_of: purple cube}
- kind: wrong_object
  context: {object: purple cube}
  text: "I asked for the lime block, not the lilac one."
  expect: {object: green cube, instead_of: purple cube}
- kind: wrong_object
  context: {object: green cube}
  text: "That's the wrong colour. Blue, not green."
  expect: {object: blue cube, instead_of: green cube}
- kind: wrong_object
  context: {object: red cube}
  text: "Move the purple cube, not the red cube."
  expect: {object: purple cube, instead_of: red cube}
- kind: wrong_object
  context: {object: beer can}
  text: "You took the beer can; I wanted the gear."
  expect: {object: gear, instead_of: beer can}
- kind: wrong_object
  context: {object: blue cube}
  text: "Not that block, the scarlet one."
  expect: {object: red cube, instead_of: blue cube}
- kind: wrong_object
  context: {object: blue cube}
  text: "It's the green cube that should move, not the blue cube."
  expect: {object: green cube, instead_of: blue cube}
- kind: wrong_object
  context: {object: red cube}
  text: "You moved the red one by mistake; it was meant to be the purple one."
  expect: {object: purple cube, instead_of: red cube}

# ---------------------------------------------------------------- missing_step
- kind: missing_step
  context: {}
  text: "you still have to put the green cube on the red one"
  expect: {object: green cube, relation: on_top, reference: red cube}
- kind: missing_step
  context: {}
  text: "the purple cube isn't behind the blue cube yet"
  expect: {object: purple cube, relation: behind, reference: blue cube}
- kind: missing_step
  context: {}
  text: "Don't forget the blue cube still needs to go to the left of the red cube."
  expect: {object: blue cube, relation: left_of, reference: red cube}
- kind: missing_step
  context: {}
  text: "You haven't put the red cube in front of the green cube."
  expect: {object: red cube, relation: in_front_of, reference: green cube}
- kind: missing_step
  context: {}
  text: "There's one more: the purple cube on top of the green cube."
  expect: {object: purple cube, relation: on_top, reference: green cube}
- kind: missing_step
  context: {}
  text: "The blue cube should be on the purple cube too, and it isn't."
  expect: {object: blue cube, relation: on_top, reference: purple cube}
- kind: missing_step
  context: {}
  text: "You skipped putting the green cube to the right of the blue cube."
  expect: {object: green cube, relation: right_of, reference: blue cube}
- kind: missing_step
  context: {}
  text: "Still missing: red cube behind purple cube."
  expect: {object: red cube, relation: behind, reference: purple cube}
- kind: missing_step
  context: {}
  text: "The red cube still isn't stacked on the blue one."
  expect: {object: red cube, relation: on_top, reference: blue cube}
- kind: missing_step
  context: {}
  text: "Now put the purple cube to the left of the green cube, you missed that."
  expect: {object: purple cube, relation: left_of, reference: green cube}
- kind: missing_step
  context: {}
  text: "What about the blue cube? It was supposed to go in front of the green cube."
  expect: {object: blue cube, relation: in_front_of, reference: green cube}
- kind: missing_step
  context: {}
  text: "You forgot to put the green block behind the red block."
  expect: {object: green cube, relation: behind, reference: red cube}
- kind: missing_step
  context: {}
  text: "The last step hasn't happened: the red cube goes to the right of the purple cube."
  expect: {object: red cube, relation: right_of, reference: purple cube}
- kind: missing_step
  context: {}
  text: "The purple cube still has to go on top of the red cube."
  expect: {object: purple cube, relation: on_top, reference: red cube}
- kind: missing_step
  context: {}
  text: "You left out the blue cube - it belongs behind the purple cube."
  expect: {object: blue cube, relation: behind, reference: purple cube}
- kind: missing_step
  context: {}
  text: "Finish the job: the green cube goes in front of the purple cube."
  expect: {object: green cube, relation: in_front_of, reference: purple cube}
- kind: missing_step
  context: {}
  text: "The red block isn't left of the green block yet."
  expect: {object: red cube, relation: left_of, reference: green cube}
- kind: missing_step
  context: {}
  text: "One step is missing - stack the blue cube on the green cube."
  expect: {object: blue cube, relation: on_top, reference: green cube}
- kind: missing_step
  context: {}
  text: "You still need to move the purple cube to the right of the red cube."
  expect: {object: purple cube, relation: right_of, reference: red cube}
- kind: missing_step
  context: {}
  text: "Nothing's been done about the green cube; it has to go on the blue cube."
  expect: {object: green cube, relation: on_top, reference: blue cube}
- kind: missing_step
  context: {}
  text: "And the red cube in front of the blue cube? That's still to do."
  expect: {object: red cube, relation: in_front_of, reference: blue cube}
- kind: missing_step
  context: {}
  text: "You did the first part but not the second: the purple cube behind the green cube."
  expect: {object: purple cube, relation: behind, reference: green cube}
