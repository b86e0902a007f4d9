# Table 1, single_arm: 'next to' means 8 cm to the right
name: sa_07_red_next_to_blue
category: single_arm
family: red_next_to_blue
description: "I'd like the red cube next to the blue cube, please."
preferences: {next_to: right_of, next_to_distance: 0.08}
instructions:
  - "I'd like the red cube next to the blue cube, please."
  - "Pick up the red cube and place it next to the blue cube."
  - "First grab the red block, then move it next to the blue block."
  - "Move the red cube next to the blue cube, please."
  - "Put the red cube next to the blue cube."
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
  - right_of: {object: red_cube, reference: blue_cube, frame: world, min: 0.04, max: 0.13, lateral_tolerance: 0.04}
  - on_table: {object: red_cube}
step_cap: 20
