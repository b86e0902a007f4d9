# Table 1, single_arm: stack with the right arm
name: sa_02_blue_on_red
category: single_arm
family: blue_on_red
description: "Take the blue cube, which is on the right-hand side, and set it onto the red cube."
instructions:
  - "Take the blue cube, which is on the right-hand side, and set it onto the red cube."
  - "The blue cube should go on the red cube."
  - "Grab the blue block; once you have it, put it on top of the red block."
  - "Onto the red cube: that is where the blue cube goes."
  - "Could you move the blue cube so that it ends up on top of the red cube?"
scene:
  camera: {width: 640, height: 360}
  objects:
    red_cube: {position: [0.50, -0.475]}
    blue_cube: {position: [0.60, -0.40]}
    green_cube: {position: [0.70, 0.50]}
    purple_cube: {position: [0.50, 0.40]}
  randomize: {jitter: 0.02, min_separation: 0.08}
goal:
  - on_top: {object: blue_cube, reference: red_cube, tolerance: 0.015}
step_cap: 20
