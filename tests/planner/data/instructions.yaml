# Labelled corpus of natural-language robot instructions for the two-arm table world.
# Each entry gives the sentence and the moves it asks for, in execution order.
# Written by hand for this benchmark, independently of the planner's lexicon and of the
# scripted operator's templates (neither was consulted while writing it).
# Frame: seen from behind the arms, left = +y, right = -y, in front of = farther from the arms (+x).

# ---------------------------------------------------------------- simple
- kind: simple
  text: "Put the red cube on the blue cube."
  steps:
    - {object: red cube, relation: on_top, reference: blue cube}
- kind: simple
  text: "Place the green cube to the left of the purple cube."
  steps:
    - {object: green cube, relation: left_of, reference: purple cube}
- kind: simple
  text: "Move the blue cube in front of the red cube."
  steps:
    - {object: blue cube, relation: in_front_of, reference: red cube}
- kind: simple
  text: "Set the purple cube behind the green cube."
  steps:
    - {object: purple cube, relation: behind, reference: green cube}
- kind: simple
  text: "Stack the green cube on the red cube."
  steps:
    - {object: green cube, relation: on_top, reference: red cube}
- kind: simple
  text: "Red cube on top of the purple cube, please."
  steps:
    - {object: red cube, relation: on_top, reference: purple cube}
- kind: simple
  text: "Put the blue cube to the right of the green cube."
  steps:
    - {object: blue cube, relation: right_of, reference: green cube}
- kind: simple
  text: "The purple cube goes on the blue cube."
  steps:
    - {object: purple cube, relation: on_top, reference: blue cube}
- kind: simple
  text: "Place the red cube behind the blue cube."
  steps:
    - {object: red cube, relation: behind, reference: blue cube}
- kind: simple
  text: "Move the green cube so it sits in front of the blue cube."
  steps:
    - {object: green cube, relation: in_front_of, reference: blue cube}
- kind: simple
  text: "Put the blue cube on top of the green cube."
  steps:
    - {object: blue cube, relation: on_top, reference: green cube}
- kind: simple
  text: "I'd like the purple cube to the left of the red cube."
  steps:
    - {object: purple cube, relation: left_of, reference: red cube}
- kind: simple
  text: "Red cube, right of the purple cube."
  steps:
    - {object: red cube, relation: right_of, reference: purple cube}
- kind: simple
  text: "Place the gear in front of the red cube."
  steps:
    - {object: gear, relation: in_front_of, reference: red cube}
- kind: simple
  text: "Put the beer can to the right of the blue cube."
  steps:
    - {object: beer can, relation: right_of, reference: blue cube}
- kind: simple
  text: "Put the green cube behind the purple cube."
  steps:
    - {object: green cube, relation: behind, reference: purple cube}
- kind: simple
  text: "Stack the purple cube onto the green cube."
  steps:
    - {object: purple cube, relation: on_top, reference: green cube}
- kind: simple
  text: "Move the blue cube to the left of the purple cube."
  steps:
    - {object: blue cube, relation: left_of, reference: purple cube}
- kind: simple
  text: "Please put the red cube in front of the green cube."
  steps:
    - {object: red cube, relation: in_front_of, reference: green cube}
- kind: simple
  text: "Put the blue cube behind the gear."
  steps:
    - {object: blue cube, relation: behind, reference: gear}

# ---------------------------------------------------------------- synonym
- kind: synonym
  text: "Stack the scarlet block upon the navy one."
  steps:
    - {object: red cube, relation: on_top, reference: blue cube}
- kind: synonym
  text: "stack the scarlet cube upon the navy cube"
  steps:
    - {object: red cube, relation: on_top, reference: blue cube}
- kind: synonym
  text: "Put the emerald brick to the left of the violet block."
  steps:
    - {object: green cube, relation: left_of, reference: purple cube}
- kind: synonym
  text: "Set the crimson box behind the lime one."
  steps:
    - {object: red cube, relation: behind, reference: green cube}
- kind: synonym
  text: "Place the azure block in front of the lilac cube."
  steps:
    - {object: blue cube, relation: in_front_of, reference: purple cube}
- kind: synonym
  text: "Pop the violet brick on top of the crimson block."
  steps:
    - {object: purple cube, relation: on_top, reference: red cube}
- kind: synonym
  text: "Move the navy box to the right of the emerald cube."
  steps:
    - {object: blue cube, relation: right_of, reference: green cube}
- kind: synonym
  text: "The lime block should sit on the azure brick."
  steps:
    - {object: green cube, relation: on_top, reference: blue cube}
- kind: synonym
  text: "Put the lilac one behind the scarlet one."
  steps:
    - {object: purple cube, relation: behind, reference: red cube}
- kind: synonym
  text: "Lower the cherry-red block onto the sky-blue cube."
  steps:
    - {object: red cube, relation: on_top, reference: blue cube}
- kind: synonym
  text: "Place the cobalt cube to the left of the ruby block."
  steps:
    - {object: blue cube, relation: left_of, reference: red cube}
- kind: synonym
  text: "Set the forest-green brick in front of the lavender box."
  steps:
    - {object: green cube, relation: in_front_of, reference: purple cube}
- kind: synonym
  text: "Put the ruby cube on top of the jade cube."
  steps:
    - {object: red cube, relation: on_top, reference: green cube}
- kind: synonym
  text: "The cerulean block goes to the right of the violet box."
  steps:
    - {object: blue cube, relation: right_of, reference: purple cube}
- kind: synonym
  text: "Place the amethyst block on the emerald one."
  steps:
    - {object: purple cube, relation: on_top, reference: green cube}
- kind: synonym
  text: "Put the grass-green box behind the navy brick."
  steps:
    - {object: green cube, relation: behind, reference: blue cube}
- kind: synonym
  text: "Move the crimson brick to the right of the lilac block."
  steps:
    - {object: red cube, relation: right_of, reference: purple cube}
- kind: synonym
  text: "Set the sapphire cube on the scarlet one."
  steps:
    - {object: blue cube, relation: on_top, reference: red cube}
- kind: synonym
  text: "Put the can of beer in front of the lime block."
  steps:
    - {object: beer can, relation: in_front_of, reference: green cube}
- kind: synonym
  text: "Place the cog to the left of the azure box."
  steps:
    - {object: gear, relation: left_of, reference: blue cube}
- kind: synonym
  text: "Put the plum-coloured block on top of the navy cube."
  steps:
    - {object: purple cube, relation: on_top, reference: blue cube}

# ---------------------------------------------------------------- question
- kind: question
  text: "can the purple one be placed on the red one?"
  steps:
    - {object: purple cube, relation: on_top, reference: red cube}
- kind: question
  text: "could you set the green cube to the left of the purple cube?"
  steps:
    - {object: green cube, relation: left_of, reference: purple cube}
- kind: question
  text: "Would you put the blue cube behind the red cube?"
  steps:
    - {object: blue cube, relation: behind, reference: red cube}
- kind: question
  text: "Can you stack the red block on the green block?"
  steps:
    - {object: red cube, relation: on_top, reference: green cube}
- kind: question
  text: "Could the blue one go in front of the purple one?"
  steps:
    - {object: blue cube, relation: in_front_of, reference: purple cube}
- kind: question
  text: "Is it possible to put the green cube on top of the blue cube?"
  steps:
    - {object: green cube, relation: on_top, reference: blue cube}
- kind: question
  text: "Would you mind moving the purple cube to the right of the green cube?"
  steps:
    - {object: purple cube, relation: right_of, reference: green cube}
- kind: question
  text: "Can the red cube sit behind the purple cube?"
  steps:
    - {object: red cube, relation: behind, reference: purple cube}
- kind: question
  text: "Could you please place the blue block to the left of the red block?"
  steps:
    - {object: blue cube, relation: left_of, reference: red cube}
- kind: question
  text: "How about putting the green one in front of the red one?"
  steps:
    - {object: green cube, relation: in_front_of, reference: red cube}
- kind: question
  text: "Can you get the purple cube onto the blue one?"
  steps:
    - {object: purple cube, relation: on_top, reference: blue cube}
- kind: question
  text: "Would it be possible to move the red cube to the right of the green cube?"
  steps:
    - {object: red cube, relation: right_of, reference: green cube}
- kind: question
  text: "Could you try placing the crimson block behind the emerald block?"
  steps:
    - {object: red cube, relation: behind, reference: green cube}
- kind: question
  text: "Can the green cube be stacked on the purple cube?"
  steps:
    - {object: green cube, relation: on_top, reference: purple cube}
- kind: question
  text: "Will you put the blue cube on the red one for me?"
  steps:
    - {object: blue cube, relation: on_top, reference: red cube}
- kind: question
  text: "Could you move the violet box so it's in front of the navy box?"
  steps:
    - {object: purple cube, relation: in_front_of, reference: blue cube}
- kind: question
  text: "Can you place the beer can behind the green cube?"
  steps:
    - {object: beer can, relation: behind, reference: green cube}
- kind: question
  text: "Why don't you put the red cube to the left of the blue cube?"
  steps:
    - {object: red cube, relation: left_of, reference: blue cube}
- kind: question
  text: "Any chance you could put the gear to the right of the purple cube?"
  steps:
    - {object: gear, relation: right_of, reference: purple cube}
- kind: question
  text: "Could the blue block be set down behind the green block, please?"
  steps:
    - {object: blue cube, relation: behind, reference: green cube}

# ---------------------------------------------------------------- relative
- kind: relative
  text: "Put the cube that is red on the cube that is blue."
  steps:
    - {object: red cube, relation: on_top, reference: blue cube}
- kind: relative
  text: "Take the block which is green and place it to the left of the one that's purple."
  steps:
    - {object: green cube, relation: left_of, reference: purple cube}
- kind: relative
  text: "The cube that's blue should go behind the cube which is red."
  steps:
    - {object: blue cube, relation: behind, reference: red cube}
- kind: relative
  text: "Pick up the cube that has a purple colour and set it in front of the green cube."
  steps:
    - {object: purple cube, relation: in_front_of, reference: green cube}
- kind: relative
  text: "Move the red cube, which is currently near the edge, onto the green cube."
  steps:
    - {object: red cube, relation: on_top, reference: green cube}
- kind: relative
  text: "Grab the block that looks green and stack it on the blue block."
  steps:
    - {object: green cube, relation: on_top, reference: blue cube}
- kind: relative
  text: "Put the cube that is purple to the right of the cube that is red."
  steps:
    - {object: purple cube, relation: right_of, reference: red cube}
- kind: relative
  text: "Place the blue cube, the one sitting by itself, in front of the red cube."
  steps:
    - {object: blue cube, relation: in_front_of, reference: red cube}
- kind: relative
  text: "The block which is coloured red goes behind the block which is coloured purple."
  steps:
    - {object: red cube, relation: behind, reference: purple cube}
- kind: relative
  text: "Take the one that is blue and put it on the one that is green."
  steps:
    - {object: blue cube, relation: on_top, reference: green cube}
- kind: relative
  text: "Move the green cube, which the left arm just put down, to the right of the blue cube."
  steps:
    - {object: green cube, relation: right_of, reference: blue cube}
- kind: relative
  text: "Set the cube whose colour is purple on top of the red cube."
  steps:
    - {object: purple cube, relation: on_top, reference: red cube}
- kind: relative
  text: "The cube that you'll find on the far side, the blue one, goes to the left of the green cube."
  steps:
    - {object: blue cube, relation: left_of, reference: green cube}
- kind: relative
  text: "Place the red block, the one closest to you, in front of the purple block."
  steps:
    - {object: red cube, relation: in_front_of, reference: purple cube}
- kind: relative
  text: "Put the cube that is green behind the one that's blue."
  steps:
    - {object: green cube, relation: behind, reference: blue cube}
- kind: relative
  text: "Stack the block that is purple upon the block that is blue."
  steps:
    - {object: purple cube, relation: on_top, reference: blue cube}
- kind: relative
  text: "Move the cube which is red so that it ends up to the left of the green one."
  steps:
    - {object: red cube, relation: left_of, reference: green cube}
- kind: relative
  text: "The blue block, which hasn't moved yet, should go on the purple block."
  steps:
    - {object: blue cube, relation: on_top, reference: purple cube}
- kind: relative
  text: "Put the can that has beer in it to the left of the red cube."
  steps:
    - {object: beer can, relation: left_of, reference: red cube}
- kind: relative
  text: "Take the cube that is coloured green and place it in front of the cube coloured purple."
  steps:
    - {object: green cube, relation: in_front_of, reference: purple cube}

# ---------------------------------------------------------------- fronted
- kind: fronted
  text: "On the blue cube - that's where the red one goes."
  steps:
    - {object: red cube, relation: on_top, reference: blue cube}
- kind: fronted
  text: "To the left of the purple cube, place the green cube."
  steps:
    - {object: green cube, relation: left_of, reference: purple cube}
- kind: fronted
  text: "Behind the red block, put the blue block."
  steps:
    - {object: blue cube, relation: behind, reference: red cube}
- kind: fronted
  text: "In front of the green cube is where the purple cube should go."
  steps:
    - {object: purple cube, relation: in_front_of, reference: green cube}
- kind: fronted
  text: "On top of the green one, stack the red one."
  steps:
    - {object: red cube, relation: on_top, reference: green cube}
- kind: fronted
  text: "Right of the blue cube: the purple cube, please."
  steps:
    - {object: purple cube, relation: right_of, reference: blue cube}
- kind: fronted
  text: "Onto the purple block, the blue block goes."
  steps:
    - {object: blue cube, relation: on_top, reference: purple cube}
- kind: fronted
  text: "Left of the red cube - put the blue cube there."
  steps:
    - {object: blue cube, relation: left_of, reference: red cube}
- kind: fronted
  text: "Behind the purple cube, that's where I want the green cube."
  steps:
    - {object: green cube, relation: behind, reference: purple cube}
- kind: fronted
  text: "To the right of the green block, I'd like the red block."
  steps:
    - {object: red cube, relation: right_of, reference: green cube}
- kind: fronted
  text: "In front of the blue one, set down the red one."
  steps:
    - {object: red cube, relation: in_front_of, reference: blue cube}
- kind: fronted
  text: "The top of the red cube is where the purple cube belongs."
  steps:
    - {object: purple cube, relation: on_top, reference: red cube}
- kind: fronted
  text: "On the green cube, place the blue cube."
  steps:
    - {object: blue cube, relation: on_top, reference: green cube}
- kind: fronted
  text: "To the left of the blue block goes the purple block."
  steps:
    - {object: purple cube, relation: left_of, reference: blue cube}
- kind: fronted
  text: "Behind the gear, put the red cube."
  steps:
    - {object: red cube, relation: behind, reference: gear}
- kind: fronted
  text: "Right of the purple cube is where the green cube should end up."
  steps:
    - {object: green cube, relation: right_of, reference: purple cube}
- kind: fronted
  text: "In front of the red cube, the beer can, please."
  steps:
    - {object: beer can, relation: in_front_of, reference: red cube}
- kind: fronted
  text: "On the purple one - that's the spot for the green one."
  steps:
    - {object: green cube, relation: on_top, reference: purple cube}
- kind: fronted
  text: "Behind the blue cube, the red cube."
  steps:
    - {object: red cube, relation: behind, reference: blue cube}
- kind: fronted
  text: "To the right of the red block, place the blue block."
  steps:
    - {object: blue cube, relation: right_of, reference: red cube}

# ---------------------------------------------------------------- multi_step
- kind: multi_step
  text: "Put the red cube on the blue cube, then put the green cube on the red cube."
  steps:
    - {object: red cube, relation: on_top, reference: blue cube}
    - {object: green cube, relation: on_top, reference: red cube}
- kind: multi_step
  text: "Put the red cube on the green cube, then move it to the left of the blue cube."
  steps:
    - {object: red cube, relation: on_top, reference: green cube}
    - {object: red cube, relation: left_of, reference: blue cube}
- kind: multi_step
  text: "Pick up the purple cube and put it to the left of the green cube; after that, put the blue cube on top of the purple one."
  steps:
    - {object: purple cube, relation: left_of, reference: green cube}
    - {object: blue cube, relation: on_top, reference: purple cube}
- kind: multi_step
  text: "First put the blue cube behind the red cube, then put the purple cube in front of the red cube."
  steps:
    - {object: blue cube, relation: behind, reference: red cube}
    - {object: purple cube, relation: in_front_of, reference: red cube}
- kind: multi_step
  text: "Before you stack the green cube on the purple cube, move the red cube to the right of the blue cube."
  steps:
    - {object: red cube, relation: right_of, reference: blue cube}
    - {object: green cube, relation: on_top, reference: purple cube}
- kind: multi_step
  text: "Stack the blue block on the red block. After that, put the green block on the blue block. Finally, put the purple block on the green block."
  steps:
    - {object: blue cube, relation: on_top, reference: red cube}
    - {object: green cube, relation: on_top, reference: blue cube}
    - {object: purple cube, relation: on_top, reference: green cube}
- kind: multi_step
  text: "Once the purple cube is on the red cube, put the green cube behind the blue cube."
  steps:
    - {object: purple cube, relation: on_top, reference: red cube}
    - {object: green cube, relation: behind, reference: blue cube}
- kind: multi_step
  text: "Take the green cube and put it in front of the blue cube, then take the red cube and put it to the left of the green cube."
  steps:
    - {object: green cube, relation: in_front_of, reference: blue cube}
    - {object: red cube, relation: left_of, reference: green cube}
- kind: multi_step
  text: "Put the purple cube on the blue cube and then move it behind the green cube."
  steps:
    - {object: purple cube, relation: on_top, reference: blue cube}
    - {object: purple cube, relation: behind, reference: green cube}
- kind: multi_step
  text: "First the red block goes on the green block, then the blue block goes on the red block, and finally the purple block goes to the right of the green block."
  steps:
    - {object: red cube, relation: on_top, reference: green cube}
    - {object: blue cube, relation: on_top, reference: red cube}
    - {object: purple cube, relation: right_of, reference: green cube}
- kind: multi_step
  text: "Move the blue cube to the left of the purple cube, and once it's there, put the red cube on top of it."
  steps:
    - {object: blue cube, relation: left_of, reference: purple cube}
    - {object: red cube, relation: on_top, reference: blue cube}
- kind: multi_step
  text: "Before putting the red cube behind the purple cube, stack the green cube on the blue cube."
  steps:
    - {object: green cube, relation: on_top, reference: blue cube}
    - {object: red cube, relation: behind, reference: purple cube}
- kind: multi_step
  text: "Put the green cube on the purple cube. After that, put the red cube in front of the green cube."
  steps:
    - {object: green cube, relation: on_top, reference: purple cube}
    - {object: red cube, relation: in_front_of, reference: green cube}
- kind: multi_step
  text: "Set the red block on the blue block, then put the purple block to the left of the blue block."
  steps:
    - {object: red cube, relation: on_top, reference: blue cube}
    - {object: purple cube, relation: left_of, reference: blue cube}
- kind: multi_step
  text: "First stack the purple one on the green one, then put it in front of the red one."
  steps:
    - {object: purple cube, relation: on_top, reference: green cube}
    - {object: purple cube, relation: in_front_of, reference: red cube}
- kind: multi_step
  text: "Place the blue cube behind the green cube; after that the red cube goes to the right of the blue cube."
  steps:
    - {object: blue cube, relation: behind, reference: green cube}
    - {object: red cube, relation: right_of, reference: blue cube}
- kind: multi_step
  text: "I need two things: the green cube on the red cube, and then the blue cube to the left of the purple cube."
  steps:
    - {object: green cube, relation: on_top, reference: red cube}
    - {object: blue cube, relation: left_of, reference: purple cube}
- kind: multi_step
  text: "Put the red cube to the right of the green cube, then the blue cube on the red cube, then the purple cube on the blue cube."
  steps:
    - {object: red cube, relation: right_of, reference: green cube}
    - {object: blue cube, relation: on_top, reference: red cube}
    - {object: purple cube, relation: on_top, reference: blue cube}
- kind: multi_step
  text: "After you put the purple cube behind the red cube, put the green cube on top of the purple cube."
  steps:
    - {object: purple cube, relation: behind, reference: red cube}
    - {object: green cube, relation: on_top, reference: purple cube}
- kind: multi_step
  text: "Stack the emerald block on the navy block and afterwards move the scarlet block in front of the navy block."
  steps:
    - {object: green cube, relation: on_top, reference: blue cube}
    - {object: red cube, relation: in_front_of, reference: blue cube}
- kind: multi_step
  text: "Move the blue cube onto the red cube. Once that's done, take it off again and put it behind the purple cube."
  steps:
    - {object: blue cube, relation: on_top, reference: red cube}
    - {object: blue cube, relation: behind, reference: purple cube}
- kind: multi_step
  text: "Before anything else, put the green cube to the left of the red cube; then stack the purple cube on the green cube."
  steps:
    - {object: green cube, relation: left_of, reference: red cube}
    - {object: purple cube, relation: on_top, reference: green cube}

# ---------------------------------------------------------------- ambiguous
- kind: ambiguous
  text: "Put the red cube beside the blue cube."
  steps:
    - {object: red cube, relation: beside, reference: blue cube}
- kind: ambiguous
  text: "Place the green cube next to the purple cube."
  steps:
    - {object: green cube, relation: next_to, reference: purple cube}
- kind: ambiguous
  text: "Move the blue cube near the red cube."
  steps:
    - {object: blue cube, relation: near, reference: red cube}
- kind: ambiguous
  text: "Set the purple block alongside the green block."
  steps:
    - {object: purple cube, relation: beside, reference: green cube}
- kind: ambiguous
  text: "Put the red one adjacent to the green one."
  steps:
    - {object: red cube, relation: next_to, reference: green cube}
- kind: ambiguous
  text: "Place the blue cube close to the purple cube."
  steps:
    - {object: blue cube, relation: near, reference: purple cube}
- kind: ambiguous
  text: "Could you put the green cube by the side of the red cube?"
  steps:
    - {object: green cube, relation: beside, reference: red cube}
- kind: ambiguous
  text: "Put the purple cube by the blue cube."
  steps:
    - {object: purple cube, relation: near, reference: blue cube}
- kind: ambiguous
  text: "The scarlet block should be next to the azure block."
  steps:
    - {object: red cube, relation: next_to, reference: blue cube}
- kind: ambiguous
  text: "Next to the green cube, put the blue cube."
  steps:
    - {object: blue cube, relation: next_to, reference: green cube}
- kind: ambiguous
  text: "Set the lilac box beside the emerald box."
  steps:
    - {object: purple cube, relation: beside, reference: green cube}
- kind: ambiguous
  text: "Move the red cube close to the gear."
  steps:
    - {object: red cube, relation: near, reference: gear}
- kind: ambiguous
  text: "Place the beer can next to the purple cube."
  steps:
    - {object: beer can, relation: next_to, reference: purple cube}
- kind: ambiguous
  text: "Put the blue block alongside the red block, please."
  steps:
    - {object: blue cube, relation: beside, reference: red cube}
- kind: ambiguous
  text: "Could the green one go near the purple one?"
  steps:
    - {object: green cube, relation: near, reference: purple cube}
- kind: ambiguous
  text: "Put the purple cube adjacent to the red cube."
  steps:
    - {object: purple cube, relation: next_to, reference: red cube}
- kind: ambiguous
  text: "Put the blue cube on the green cube, then put the red cube beside the blue cube."
  steps:
    - {object: blue cube, relation: on_top, reference: green cube}
    - {object: red cube, relation: beside, reference: blue cube}
- kind: ambiguous
  text: "Beside the purple block is where the red block goes."
  steps:
    - {object: red cube, relation: beside, reference: purple cube}
- kind: ambiguous
  text: "Place the green cube close to the blue cube."
  steps:
    - {object: green cube, relation: near, reference: blue cube}
- kind: ambiguous
  text: "Move the crimson cube by the side of the violet cube."
  steps:
    - {object: red cube, relation: beside, reference: purple cube}
- kind: ambiguous
  text: "Put the cube that is blue next to the one that is purple."
  steps:
    - {object: blue cube, relation: next_to, reference: purple cube}

# ---------------------------------------------------------------- handover
- kind: handover
  text: "Hand the red cube over to the right arm and put it on the blue cube."
  steps:
    - {object: red cube, relation: on_top, reference: blue cube, handover: true}
- kind: handover
  text: "Use the left arm to pick up the green cube, pass it to the right arm, and place it to the right of the purple cube."
  steps:
    - {object: green cube, relation: right_of, reference: purple cube, handover: true, arm: left}
- kind: handover
  text: "The blue cube needs a handover: put it in front of the red cube."
  steps:
    - {object: blue cube, relation: in_front_of, reference: red cube, handover: true}
- kind: handover
  text: "Pass the purple cube between the arms and then stack it on the green cube."
  steps:
    - {object: purple cube, relation: on_top, reference: green cube, handover: true}
- kind: handover
  text: "Let the right arm grab the red block and hand it to the left arm, which puts it to the left of the blue block."
  steps:
    - {object: red cube, relation: left_of, reference: blue cube, handover: true, arm: right}
- kind: handover
  text: "Put the green cube behind the blue cube - you'll have to hand it across."
  steps:
    - {object: green cube, relation: behind, reference: blue cube, handover: true}
- kind: handover
  text: "Do a handover with the purple cube and place it on the red cube."
  steps:
    - {object: purple cube, relation: on_top, reference: red cube, handover: true}
- kind: handover
  text: "Have the arms pass the blue cube from one to the other, then set it on the purple cube."
  steps:
    - {object: blue cube, relation: on_top, reference: purple cube, handover: true}
- kind: handover
  text: "Pick the red cube with the right arm, hand it over, and put it behind the green cube."
  steps:
    - {object: red cube, relation: behind, reference: green cube, handover: true, arm: right}
- kind: handover
  text: "Transfer the green block to the other arm and set it in front of the purple block."
  steps:
    - {object: green cube, relation: in_front_of, reference: purple cube, handover: true}
- kind: handover
  text: "The scarlet cube has to cross over: hand it from one gripper to the other and put it on the azure cube."
  steps:
    - {object: red cube, relation: on_top, reference: blue cube, handover: true}
- kind: handover
  text: "Could you pass the purple cube over to the left arm and have it place the cube to the left of the green cube?"
  steps:
    - {object: purple cube, relation: left_of, reference: green cube, handover: true}
- kind: handover
  text: "Take the blue cube across with a handover and stack it on the red cube."
  steps:
    - {object: blue cube, relation: on_top, reference: red cube, handover: true}
- kind: handover
  text: "Using a handover, move the green cube to the right of the red cube."
  steps:
    - {object: green cube, relation: right_of, reference: red cube, handover: true}
- kind: handover
  text: "The left arm should pick up the purple block, give it to the right arm, and the right arm should put it behind the blue block."
  steps:
    - {object: purple cube, relation: behind, reference: blue cube, handover: true, arm: left}
- kind: handover
  text: "Hand off the red cube between the arms, then set it in front of the blue cube."
  steps:
    - {object: red cube, relation: in_front_of, reference: blue cube, handover: true}
- kind: handover
  text: "Put the blue cube on the green one; it has to be handed over to the other arm on the way."
  steps:
    - {object: blue cube, relation: on_top, reference: green cube, handover: true}
- kind: handover
  text: "First hand the green cube over, then put it on the purple cube."
  steps:
    - {object: green cube, relation: on_top, reference: purple cube, handover: true}
- kind: handover
  text: "Pass the red block to the other arm, place it to the left of the purple block, and then put the blue block on the red block."
  steps:
    - {object: red cube, relation: left_of, reference: purple cube, handover: true}
    - {object: blue cube, relation: on_top, reference: red cube}
- kind: handover
  text: "Right arm, pick up the gear and pass it to the left arm so it can go behind the green cube."
  steps:
    - {object: gear, relation: behind, reference: green cube, handover: true, arm: right}

# ---------------------------------------------------------------- negation_filler
- kind: negation_filler
  text: "Put the red cube on the blue one, but don't knock the green one over."
  steps:
    - {object: red cube, relation: on_top, reference: blue cube}
- kind: negation_filler
  text: "Place the green cube to the left of the purple cube without touching the red cube."
  steps:
    - {object: green cube, relation: left_of, reference: purple cube}
- kind: negation_filler
  text: "Don't rush - just set the blue cube behind the red cube."
  steps:
    - {object: blue cube, relation: behind, reference: red cube}
- kind: negation_filler
  text: "Move the purple cube in front of the green cube, and don't drop it."
  steps:
    - {object: purple cube, relation: in_front_of, reference: green cube}
- kind: negation_filler
  text: "Stack the red block on the green block; do not bump into the blue block."
  steps:
    - {object: red cube, relation: on_top, reference: green cube}
- kind: negation_filler
  text: "Without disturbing the other cubes, put the blue cube to the right of the purple cube."
  steps:
    - {object: blue cube, relation: right_of, reference: purple cube}
- kind: negation_filler
  text: "Put the green cube on the red cube, and try not to let it slip."
  steps:
    - {object: green cube, relation: on_top, reference: red cube}
- kind: negation_filler
  text: "Don't worry about the beer can; just put the purple cube behind the blue cube."
  steps:
    - {object: purple cube, relation: behind, reference: blue cube}
- kind: negation_filler
  text: "Put the red cube in front of the purple cube - no need to hurry."
  steps:
    - {object: red cube, relation: in_front_of, reference: purple cube}
- kind: negation_filler
  text: "Place the blue block on the green block without squeezing it too hard."
  steps:
    - {object: blue cube, relation: on_top, reference: green cube}
- kind: negation_filler
  text: "I don't care which arm you use, just put the purple cube on the red cube."
  steps:
    - {object: purple cube, relation: on_top, reference: red cube}
- kind: negation_filler
  text: "Set the green cube to the right of the blue cube, but not too fast."
  steps:
    - {object: green cube, relation: right_of, reference: blue cube}
- kind: negation_filler
  text: "Never mind the gear. Put the red cube to the left of the green cube."
  steps:
    - {object: red cube, relation: left_of, reference: green cube}
- kind: negation_filler
  text: "Put the blue cube in front of the green cube and don't move anything else."
  steps:
    - {object: blue cube, relation: in_front_of, reference: green cube}
- kind: negation_filler
  text: "Without knocking over the stack, place the purple cube to the left of the blue cube."
  steps:
    - {object: purple cube, relation: left_of, reference: blue cube}
- kind: negation_filler
  text: "Don't forget to stack the red cube on the purple cube."
  steps:
    - {object: red cube, relation: on_top, reference: purple cube}
- kind: negation_filler
  text: "Put the green block behind the red block, and please do not tip the can over."
  steps:
    - {object: green cube, relation: behind, reference: red cube}
- kind: negation_filler
  text: "It doesn't matter how you grip it; put the blue cube on the purple cube."
  steps:
    - {object: blue cube, relation: on_top, reference: purple cube}
- kind: negation_filler
  text: "Put the red cube to the right of the blue cube; don't let the grippers collide."
  steps:
    - {object: red cube, relation: right_of, reference: blue cube}
- kind: negation_filler
  text: "Not a big deal if it's a bit slow - just place the purple block in front of the red block."
  steps:
    - {object: purple cube, relation: in_front_of, reference: red cube}
- kind: negation_filler
  text: "Move the green cube behind the blue cube without dropping it, and don't touch the purple one."
  steps:
    - {object: green cube, relation: behind, reference: blue cube}
