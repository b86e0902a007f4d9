# Table 1, cross_arm: a handover
name: ca_02_red_on_green
category: cross_arm
family: red_on_green
description: "Take the red cube, which belongs onto the green cube, and set it there."
instructions:
  - "Take the red cube, which belongs onto the green cube, and set it there."
  - "The red cube should go on the green cube."
  - "Grab the red block; once you have it, put it on top of the green block."
  - "Onto the green cube: that is where the red cube goes."
  - "Could you move the red cube so that it ends up on top of the green cube?"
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
    opposite_sides: [[red_cube, green_cube]]
    distractors: 0.25
goal:
  - on_top: {object: red_cube, reference: green_cube, tolerance: 0.015}
step_cap: 20
