name: unknown_instruction_object
category: cross_arm
instructions:
  - "Put the red cube on the purple cube."
  - "Hand the red cube over and set it onto the purple cube."
  - "Place the yellow cube on the purple cube."
  - "The red cube goes on top of the purple cube."
  - "Move the red block onto the purple block."
goal:
  - on_top: {object: red_cube, reference: purple_cube}
