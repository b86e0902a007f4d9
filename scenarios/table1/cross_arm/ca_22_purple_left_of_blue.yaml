# Table 1, cross_arm: handover; explicit left of
name: ca_22_purple_left_of_blue
category: cross_arm
family: purple_left_of_blue
description: "Take the purple cube, which belongs to the left of the blue cube, and set it there."
instructions:
  - "Take the purple cube, which belongs to the left of the blue cube, and set it there."
  - "The purple cube should go on the left side of the blue cube."
  - "Grab the purple block; once you have it, put it left of the blue block."
  - "To the left of the blue cube: that is where the purple cube goes."
  - "Could you move the purple cube so that it ends up on the left side of the blue cube?"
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
    opposite_sides: [[purple_cube, blue_cube]]
    distractors: 0.25
goal:
  - left_of: {object: purple_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: purple_cube}
step_cap: 20
