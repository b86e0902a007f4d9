# Table 1, single_arm: explicit left of
name: sa_13_blue_left_of_red
category: single_arm
family: blue_left_of_red
description: "The blue cube should go to the left of the red cube."
instructions:
  - "The blue cube should go to the left of the red cube."
  - "Grab the blue cube; once you have it, put it on the left side of the red cube."
  - "Left of the red block: that is where the blue block goes."
  - "Could you move the blue cube so that it ends up to the left of the red cube?"
  - "I'd like the blue cube on the left side of the red cube, please."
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
    same_side: [[blue_cube, red_cube]]
    distractors: 0.25
goal:
  - left_of: {object: blue_cube, reference: red_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: blue_cube}
step_cap: 20
