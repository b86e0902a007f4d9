# Table 1, cross_arm: handover; 'beside' means right of
name: ca_10_blue_beside_green
category: cross_arm
family: blue_beside_green
description: "Move the blue cube beside the green cube, please."
preferences: {beside: right_of}
instructions:
  - "Move the blue cube beside the green cube, please."
  - "Put the blue cube beside the green cube."
  - "Take the blue block, which belongs beside the green block, and set it there."
  - "The blue cube should go beside the green cube."
  - "Grab the blue cube; once you have it, put it beside the green cube."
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
  - right_of: {object: blue_cube, reference: green_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: blue_cube}
step_cap: 20
