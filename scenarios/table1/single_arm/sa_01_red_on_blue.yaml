# Table 1, single_arm: stack with one arm
name: sa_01_red_on_blue
category: single_arm
family: red_on_blue
description: "Put the red cube on top of the blue cube."
instructions:
  - "Put the red cube on top of the blue cube."
  - "Take the red cube, which belongs onto the blue cube, and set it there."
  - "The red block should go on the blue block."
  - "Grab the red cube; once you have it, put it on top of the blue cube."
  - "Onto the blue cube: that is where the red cube goes."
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
    same_side: [[red_cube, blue_cube]]
    distractors: 0.25
goal:
  - on_top: {object: red_cube, reference: blue_cube, tolerance: 0.015}
step_cap: 20
