# Table 1, cross_arm: a handover
name: ca_05_green_on_red
category: cross_arm
family: green_on_red
description: "Onto the red cube: that is where the green cube goes."
instructions:
  - "Onto the red cube: that is where the green cube goes."
  - "Could you move the green cube so that it ends up on top of the red cube?"
  - "I'd like the green block onto the red block, please."
  - "Pick up the green cube and place it on the red cube."
  - "First grab the green cube, then move it on top of the red cube."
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
    opposite_sides: [[green_cube, red_cube]]
    distractors: 0.25
goal:
  - on_top: {object: green_cube, reference: red_cube, tolerance: 0.015}
step_cap: 20
