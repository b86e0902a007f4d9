# Table 1, cross_arm: left-to-right handover
name: ca_06_green_on_blue
category: cross_arm
family: green_on_blue
description: "Could you move the green cube so that it ends up on top of the blue cube?"
instructions:
  - "Could you move the green cube so that it ends up on top of the blue cube?"
  - "I'd like the green cube onto the blue cube, please."
  - "Pick up the green block and place it on the blue block."
  - "First grab the green cube, then move it on top of the blue cube."
  - "Place the green cube onto the blue cube that sits on the right."
scene:
  camera: {width: 640, height: 360}
  objects:
    red_cube: {position: [0.50, -0.475]}
    blue_cube: {position: [0.60, -0.40]}
    green_cube: {position: [0.70, 0.50]}
    purple_cube: {position: [0.50, 0.40]}
  randomize: {jitter: 0.02, min_separation: 0.08}
goal:
  - on_top: {object: green_cube, reference: blue_cube, tolerance: 0.015}
step_cap: 20
