# Table 1, cross_arm: handover; 'beside' means left of
name: ca_11_green_beside_blue
category: cross_arm
family: green_beside_blue
description: "Put the green cube beside the blue cube."
preferences: {beside: left_of}
instructions:
  - "Put the green cube beside the blue cube."
  - "Take the green cube, which belongs beside the blue cube, and set it there."
  - "The green block should go beside the blue block."
  - "Grab the green cube; once you have it, put it beside the blue cube."
  - "Beside the blue cube: that is where the green cube goes."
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
    opposite_sides: [[green_cube, blue_cube]]
    distractors: 0.25
goal:
  - left_of: {object: green_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: green_cube}
step_cap: 20
