name: contradictory_directions
category: single_arm
instructions:
  - "Put the red cube beside the blue cube."
  - "Place the red cube next to the blue cube."
  - "Set the red cube by the blue cube."
  - "Move the red cube beside the blue cube."
  - "The red cube goes next to the blue cube."
goal:
  - left_of: {object: red_cube, reference: blue_cube, min: 0.05, max: 0.14}
  - upright: {object: red_cube}
  - right_of: {object: red_cube, reference: blue_cube, min: 0.05, max: 0.14}
