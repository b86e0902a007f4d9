# Table 1, single_arm: 'beside' means left of to this operator
name: sa_05_red_beside_blue
category: single_arm
family: red_beside_blue
description: "Beside the blue cube: that is where the red cube goes."
preferences: {beside: left_of}
instructions:
  - "Beside the blue cube: that is where the red cube goes."
  - "Could you move the red cube so that it ends up beside the blue cube?"
  - "I'd like the red block beside the blue block, please."
  - "Pick up the red cube and place it beside the blue cube."
  - "First grab the red cube, then move it beside the blue cube."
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
  - left_of: {object: red_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: red_cube}
step_cap: 20
