# Table 1, cross_arm: handover; 'beside' means right of
name: ca_10_blue_beside_green
category: cross_arm
family: blue_beside_green
description: "Place the blue cube beside the green cube that sits on the left."
preferences: {beside: right_of}
instructions:
  - "Place the blue cube beside the green cube that sits on the left."
  - "Put the blue cube beside the green cube."
  - "Take the blue block, which is on the right arm's side, and set it beside the green block."
  - "The blue cube should go beside the green cube."
  - "Grab the blue cube; once you have it, put it beside the green cube."
scene:
  camera: {width: 640, height: 360}
  objects:
    red_cube: {position: [0.50, -0.475]}
    blue_cube: {position: [0.60, -0.40]}
    green_cube: {position: [0.70, 0.50]}
    purple_cube: {position: [0.50, 0.40]}
  randomize: {jitter: 0.02, min_separation: 0.08}
goal:
  - right_of: {object: blue_cube, reference: green_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: blue_cube}
step_cap: 20
