# Table 1, cross_arm: handover; explicit left of
name: ca_17_red_left_of_purple
category: cross_arm
family: red_left_of_purple
description: "I'd like the red cube on the left side of the purple cube, please."
instructions:
  - "I'd like the red cube on the left side of the purple cube, please."
  - "Pick up the red cube and place it left of the purple cube."
  - "First grab the red block, then move it to the left of the purple block."
  - "Move the red cube on the left side of the purple cube, please."
  - "Put the red cube left of the purple cube."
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
    opposite_sides: [[red_cube, purple_cube]]
    distractors: 0.25
goal:
  - left_of: {object: red_cube, reference: purple_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: red_cube}
step_cap: 20
