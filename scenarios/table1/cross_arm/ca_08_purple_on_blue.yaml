# Table 1, cross_arm: a handover
name: ca_08_purple_on_blue
category: cross_arm
family: purple_on_blue
description: "Pick up the purple cube and place it on the blue cube."
instructions:
  - "Pick up the purple cube and place it on the blue cube."
  - "First grab the purple cube, then move it on top of the blue cube."
  - "Move the purple block onto the blue block, please."
  - "Put the purple cube on top of the blue cube."
  - "Take the purple cube, which belongs onto the blue cube, and set it there."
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
    opposite_sides: [[purple_cube, blue_cube]]
    distractors: 0.25
goal:
  - on_top: {object: purple_cube, reference: blue_cube, tolerance: 0.015}
step_cap: 20
