# Table 1, cross_arm: a handover
name: ca_07_purple_on_red
category: cross_arm
family: purple_on_red
description: "I'd like the purple cube onto the red cube, please."
instructions:
  - "I'd like the purple cube onto the red cube, please."
  - "Pick up the purple cube and place it on the red cube."
  - "First grab the purple block, then move it on top of the red block."
  - "Move the purple cube onto the red cube, please."
  - "Put the purple cube on top of the red cube."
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
    opposite_sides: [[purple_cube, red_cube]]
    distractors: 0.25
goal:
  - on_top: {object: purple_cube, reference: red_cube, tolerance: 0.015}
step_cap: 20
