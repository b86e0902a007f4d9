# Table 1, long_horizon: 'beside' means right of; then a handover onto purple
name: lh_10_purple_beside_green_then_red_on_purple
category: long_horizon
family: purple_beside_green_then_red_on_purple
description: "Step one: place the purple cube beside the green cube. Step two: set the red cube on top of the purple cube."
preferences: {beside: right_of}
instructions:
  - "Step one: place the purple cube beside the green cube. Step two: set the red cube on top of the purple cube."
  - "Stack the red cube onto the purple cube once you have moved the purple cube beside the green cube."
  - "First set the purple cube beside the green cube. After that, put the red cube on the purple cube."
  - "Put the purple cube beside the green cube and then place the red cube on top of it."
  - "Take the purple cube, which is the one to move first, and place it beside the green cube; then set the red cube onto it."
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
    same_side: [[purple_cube, green_cube]]
    opposite_sides: [[purple_cube, red_cube], [green_cube, red_cube]]
    distractors: 0.25
steps:
  - right_of: {object: purple_cube, reference: green_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_top: {object: red_cube, reference: purple_cube, tolerance: 0.015}
goal:
  - right_of: {object: purple_cube, reference: green_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_top: {object: red_cube, reference: purple_cube, tolerance: 0.015}
  - on_table: {object: purple_cube}
step_cap: 30
