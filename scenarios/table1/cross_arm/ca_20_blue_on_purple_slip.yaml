# Table 1, cross_arm: handover; the blue cube slips on the way
name: ca_20_blue_on_purple_slip
category: cross_arm
family: blue_on_purple_slip
description: "Move the blue cube onto the purple cube, please."
instructions:
  - "Move the blue cube onto the purple cube, please."
  - "Put the blue cube on top of the purple cube."
  - "Take the blue block, which belongs onto the purple block, and set it there."
  - "The blue cube should go on the purple cube."
  - "Grab the blue cube; once you have it, put it on top of the purple cube."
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
    opposite_sides: [[blue_cube, purple_cube]]
    distractors: 0.25
goal:
  - on_top: {object: blue_cube, reference: purple_cube, tolerance: 0.015}
perturbations:
  - slip: {object: blue_cube, during_pose: 3, mode: loosen, opening: 0.6, duration: 0.3}
step_cap: 20
