# Table 1, single_arm: the green cube slips during transport
name: sa_18_green_on_purple_slip
category: single_arm
family: green_on_purple_slip
description: "Pick up the green cube and place it on the purple cube."
instructions:
  - "Pick up the green cube and place it on the purple cube."
  - "First grab the green cube, then move it on top of the purple cube."
  - "Move the green block onto the purple block, please."
  - "Put the green cube on top of the purple cube."
  - "Take the green cube, which belongs onto the purple cube, and set it there."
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
  - on_top: {object: green_cube, reference: purple_cube, tolerance: 0.015}
perturbations:
  - slip: {object: green_cube, during_pose: 4, mode: loosen, opening: 0.6, duration: 0.3}
step_cap: 20
