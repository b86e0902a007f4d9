# Table 1, single_arm: 'beside' means left of
name: sa_16_blue_beside_red
category: single_arm
family: blue_beside_red
description: "Could you move the blue cube so that it ends up beside the red cube?"
preferences: {beside: left_of}
instructions:
  - "Could you move the blue cube so that it ends up beside the red cube?"
  - "I'd like the blue cube beside the red cube, please."
  - "Pick up the blue block and place it beside the red block."
  - "First grab the blue cube, then move it beside the red cube."
  - "Move the blue cube beside the red cube, please."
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
