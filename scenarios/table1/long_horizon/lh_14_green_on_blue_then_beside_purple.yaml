# Table 1, long_horizon: two handovers; 'beside' means left of
name: lh_14_green_on_blue_then_beside_purple
category: long_horizon
family: green_on_blue_then_beside_purple
description: "Take the green cube, which is the one to move first, and place it on top of the blue cube; then move it beside the purple cube."
preferences: {beside: left_of}
instructions:
  - "Take the green cube, which is the one to move first, and place it on top of the blue cube; then move it beside the purple cube."
  - "Begin by setting the green cube onto the blue cube; when that is done, set it beside the purple cube."
  - "Could you stack the green cube on top of the blue cube and afterwards put it beside the purple cube?"
  - "Put the green cube onto the blue cube, then place it beside the purple cube."
  - "Step one: place the green cube on the blue cube. Step two: move the green cube beside the purple cube."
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
    same_side: [[green_cube, purple_cube]]
    opposite_sides: [[green_cube, blue_cube], [blue_cube, purple_cube]]
    distractors: 0.25
steps:
  - on_top: {object: green_cube, reference: blue_cube, tolerance: 0.015}
  - left_of: {object: green_cube, reference: purple_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
goal:
  - left_of: {object: green_cube, reference: purple_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: green_cube}
step_cap: 30
