# Table 1, cross_arm: handover; explicit right of
name: ca_19_red_right_of_green
category: cross_arm
family: red_right_of_green
description: "First grab the red cube, then move it to the right of the green cube."
instructions:
  - "First grab the red cube, then move it to the right of the green cube."
  - "Place the red cube on the right side of the green cube that sits on the left-hand side."
  - "Put the red block right of the green block."
  - "Take the red cube, which is on the right, and set it to the right of the green cube."
  - "The red cube should go on the right side of the green cube."
scene:
  camera: {width: 640, height: 360}
  objects:
    red_cube: {position: [0.50, -0.475]}
    blue_cube: {position: [0.60, -0.40]}
    green_cube: {position: [0.70, 0.50]}
    purple_cube: {position: [0.50, 0.40]}
  randomize: {jitter: 0.02, min_separation: 0.08}
goal:
  - right_of: {object: red_cube, reference: green_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: red_cube}
step_cap: 20
