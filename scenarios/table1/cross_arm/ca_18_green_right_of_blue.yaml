# Table 1, cross_arm: handover; explicit right of
name: ca_18_green_right_of_blue
category: cross_arm
family: green_right_of_blue
description: "Pick up the green cube and place it right of the blue cube."
instructions:
  - "Pick up the green cube and place it right of the blue cube."
  - "First grab the green cube, then move it to the right of the blue cube."
  - "Move the green block on the right side of the blue block, please."
  - "Put the green cube right of the blue cube."
  - "Take the green cube, which belongs to the right of the blue cube, and set it there."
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
    opposite_sides: [[green_cube, blue_cube]]
    distractors: 0.25
goal:
  - right_of: {object: green_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: green_cube}
step_cap: 20
