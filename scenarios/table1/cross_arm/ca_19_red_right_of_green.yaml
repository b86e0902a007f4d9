# Table 1, cross_arm: handover; explicit right of
name: ca_19_red_right_of_green
category: cross_arm
family: red_right_of_green
description: "First grab the red cube, then move it to the right of the green cube."
instructions:
  - "First grab the red cube, then move it to the right of the green cube."
  - "Move the red cube on the right side of the green cube, please."
  - "Put the red block right of the green block."
  - "Take the red cube, which belongs to the right of the green cube, and set it there."
  - "The red cube should go on the right side of the green cube."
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
    opposite_sides: [[red_cube, green_cube]]
    distractors: 0.25
goal:
  - right_of: {object: red_cube, reference: green_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: red_cube}
step_cap: 20
