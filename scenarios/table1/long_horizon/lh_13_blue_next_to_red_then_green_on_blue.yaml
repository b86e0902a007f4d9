# Table 1, long_horizon: 'next to' means farther out; then a handover
name: lh_13_blue_next_to_red_then_green_on_blue
category: long_horizon
family: blue_next_to_red_then_green_on_blue
description: "Put the blue cube next to the red cube and then place the green cube on top of it."
preferences: {next_to: in_front_of}
instructions:
  - "Put the blue cube next to the red cube and then place the green cube on top of it."
  - "Take the blue cube, which is the one to move first, and place it next to the red cube; then set the green cube onto it."
  - "Begin by moving the blue cube next to the red cube; when that is done, stack the green cube on top of it."
  - "Could you set the blue cube next to the red cube and afterwards put the green cube onto it?"
  - "Put the blue cube next to the red cube, then place the green cube on it."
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
    same_side: [[blue_cube, red_cube]]
    opposite_sides: [[blue_cube, green_cube], [red_cube, green_cube]]
    distractors: 0.25
steps:
  - in_front_of: {object: blue_cube, reference: red_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_top: {object: green_cube, reference: blue_cube, tolerance: 0.015}
goal:
  - in_front_of: {object: blue_cube, reference: red_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_top: {object: green_cube, reference: blue_cube, tolerance: 0.015}
  - on_table: {object: blue_cube}
step_cap: 30
