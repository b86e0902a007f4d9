# Table 1, cross_arm: a handover
name: ca_03_blue_on_purple
category: cross_arm
family: blue_on_purple
description: "The blue cube should go on the purple cube."
instructions:
  - "The blue cube should go on the purple cube."
  - "Grab the blue cube; once you have it, put it on top of the purple cube."
  - "Onto the purple block: that is where the blue block goes."
  - "Could you move the blue cube so that it ends up on top of the purple cube?"
  - "I'd like the blue cube onto the purple cube, please."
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
step_cap: 20
