# Table 1, cross_arm: one arm hands the red cube to the other
name: ca_01_red_on_purple
category: cross_arm
family: red_on_purple
description: "Put the red cube on top of the purple cube."
instructions:
  - "Put the red cube on top of the purple cube."
  - "Take the red cube, which belongs onto the purple cube, and set it there."
  - "The red block should go on the purple block."
  - "Grab the red cube; once you have it, put it on top of the purple cube."
  - "Onto the purple cube: that is where the red cube goes."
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
    opposite_sides: [[red_cube, purple_cube]]
    distractors: 0.25
goal:
  - on_top: {object: red_cube, reference: purple_cube, tolerance: 0.015}
step_cap: 20
