# Table 1, cross_arm: a handover
name: ca_04_blue_on_green
category: cross_arm
family: blue_on_green
description: "Grab the blue cube; once you have it, put it on top of the green cube."
instructions:
  - "Grab the blue cube; once you have it, put it on top of the green cube."
  - "Onto the green cube: that is where the blue cube goes."
  - "Could you move the blue block so that it ends up on top of the green block?"
  - "I'd like the blue cube onto the green cube, please."
  - "Pick up the blue cube and place it on the green cube."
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
    opposite_sides: [[blue_cube, green_cube]]
    distractors: 0.25
goal:
  - on_top: {object: blue_cube, reference: green_cube, tolerance: 0.015}
step_cap: 20
