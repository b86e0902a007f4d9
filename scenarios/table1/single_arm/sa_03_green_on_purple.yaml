# Table 1, single_arm: stack with one arm
name: sa_03_green_on_purple
category: single_arm
family: green_on_purple
description: "The green cube should go on the purple cube."
instructions:
  - "The green cube should go on the purple cube."
  - "Grab the green cube; once you have it, put it on top of the purple cube."
  - "Onto the purple block: that is where the green block goes."
  - "Could you move the green cube so that it ends up on top of the purple cube?"
  - "I'd like the green cube onto the purple cube, please."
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
step_cap: 20
