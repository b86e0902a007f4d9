# Table 1, single_arm: 'beside' means right of to this operator
name: sa_06_green_beside_purple
category: single_arm
family: green_beside_purple
description: "Could you move the green cube so that it ends up beside the purple cube?"
preferences: {beside: right_of}
instructions:
  - "Could you move the green cube so that it ends up beside the purple cube?"
  - "I'd like the green cube beside the purple cube, please."
  - "Pick up the green block and place it beside the purple block."
  - "First grab the green cube, then move it beside the purple cube."
  - "Move the green cube beside the purple cube, please."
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
    same_side: [[green_cube, purple_cube]]
    distractors: 0.25
goal:
  - right_of: {object: green_cube, reference: purple_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: green_cube}
step_cap: 20
