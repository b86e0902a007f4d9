# Table 1, long_horizon: 'beside' means left of; green goes where red ended
name: lh_03_red_beside_blue_then_green_on_red
category: long_horizon
family: red_beside_blue_then_green_on_red
description: "Stack the green cube on top of the red cube once you have moved the red cube beside the blue cube."
preferences: {beside: left_of}
instructions:
  - "Stack the green cube on top of the red cube once you have moved the red cube beside the blue cube."
  - "First set the red cube beside the blue cube. After that, put the green cube onto the red cube."
  - "Put the red cube beside the blue cube and then place the green cube on top of it."
  - "Take the red cube, which is the one to move first, and place it beside the blue cube; then set the green cube onto it."
  - "Begin by moving the red cube beside the blue cube; when that is done, stack the green cube on it."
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
    same_side: [[red_cube, blue_cube]]
    opposite_sides: [[red_cube, green_cube], [blue_cube, green_cube]]
    distractors: 0.25
steps:
  - left_of: {object: red_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_top: {object: green_cube, reference: red_cube, tolerance: 0.015}
goal:
  - left_of: {object: red_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_top: {object: green_cube, reference: red_cube, tolerance: 0.015}
  - on_table: {object: red_cube}
step_cap: 30
