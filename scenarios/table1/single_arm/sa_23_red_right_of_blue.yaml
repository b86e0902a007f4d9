# Table 1, single_arm: explicit right of
name: sa_23_red_right_of_blue
category: single_arm
family: red_right_of_blue
description: "The red cube should go on the right side of the blue cube."
instructions:
  - "The red cube should go on the right side of the blue cube."
  - "Grab the red cube; once you have it, put it right of the blue cube."
  - "To the right of the blue block: that is where the red block goes."
  - "Could you move the red cube so that it ends up on the right side of the blue cube?"
  - "I'd like the red cube right of the blue cube, please."
scene:
  camera: {width: 640, height: 360}
  objects:
    red_cube: {position: [0.50, -0.475]}
    blue_cube: {position: [0.60, -0.40]}
    green_cube: {position: [0.70, 0.50]}
    purple_cube: {position: [0.50, 0.40]}
  randomize:
    draw: zones
    min_separation: 0.09
    same_side: [[red_cube, blue_cube]]
    distractors: 0.25
goal:
  - right_of: {object: red_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: red_cube}
step_cap: 20
