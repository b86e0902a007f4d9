name: bad_variant_count
category: single_arm
instructions:
  - "Put the red cube on the blue cube."
  - "Place the red cube onto the blue cube."
  - "Stack the red cube on the blue cube."
goal:
  - on_top: {object: red_cube, reference: blue_cube}
