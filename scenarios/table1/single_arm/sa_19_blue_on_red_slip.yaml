# Table 1, single_arm: the blue cube slips during transport
name: sa_19_blue_on_red_slip
category: single_arm
family: blue_on_red_slip
description: "First grab the blue cube, then move it on top of the red cube."
instructions:
  - "First grab the blue cube, then move it on top of the red cube."
  - "Move the blue cube onto the red cube, please."
  - "Put the blue block on top of the red block."
  - "Take the blue cube, which belongs onto the red cube, and set it there."
  - "The blue cube should go on the red cube."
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
perturbations:
  - slip: {object: blue_cube, during_pose: 4, mode: loosen, opening: 0.6, duration: 0.3}
step_cap: 20
