# Table 1, cross_arm: a handover
name: ca_06_green_on_blue
category: cross_arm
family: green_on_blue
description: "Could you move the green cube so that it ends up on top of the blue cube?"
instructions:
  - "Could you move the green cube so that it ends up on top of the blue cube?"
  - "I'd like the green cube onto the blue cube, please."
  - "Pick up the green block and place it on the blue block."
  - "First grab the green cube, then move it on top of the blue cube."
  - "Move the green cube onto the blue cube, please."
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
  - on_top: {object: green_cube, reference: blue_cube, tolerance: 0.015}
step_cap: 20
