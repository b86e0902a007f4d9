# Table 1, single_arm: stack with one arm
name: sa_02_blue_on_red
category: single_arm
family: blue_on_red
description: "Take the blue cube, which belongs onto the red cube, and set it there."
instructions:
  - "Take the blue cube, which belongs onto the red cube, and set it there."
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
  randomize:
    draw: zones
    min_separation: 0.09
    same_side: [[blue_cube, red_cube]]
    distractors: 0.25
goal:
  - on_top: {object: blue_cube, reference: red_cube, tolerance: 0.015}
step_cap: 20
