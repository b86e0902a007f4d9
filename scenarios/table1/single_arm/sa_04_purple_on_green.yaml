# Table 1, single_arm: stack with one arm
name: sa_04_purple_on_green
category: single_arm
family: purple_on_green
description: "Grab the purple cube; once you have it, put it on top of the green cube."
instructions:
  - "Grab the purple cube; once you have it, put it on top of the green cube."
  - "Onto the green cube: that is where the purple cube goes."
  - "Could you move the purple block so that it ends up on top of the green block?"
  - "I'd like the purple cube onto the green cube, please."
  - "Pick up the purple cube and place it on the green cube."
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
    same_side: [[purple_cube, green_cube]]
    distractors: 0.25
goal:
  - on_top: {object: purple_cube, reference: green_cube, tolerance: 0.015}
step_cap: 20
