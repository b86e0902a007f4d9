# Table 1, long_horizon: 'next to' means farther out; green goes onto red
name: lh_21_red_next_to_purple_then_green_on_red
category: long_horizon
family: red_next_to_purple_then_green_on_red
description: "Put the red cube next to the purple cube and then place the green cube onto it."
preferences: {next_to: in_front_of}
instructions:
  - "Put the red cube next to the purple cube and then place the green cube onto it."
  - "Take the red cube, which is the one to move first, and place it next to the purple cube; then set the green cube on it."
  - "Begin by moving the red cube next to the purple cube; when that is done, stack the green cube on top of it."
  - "Could you set the red cube next to the purple cube and afterwards put the green cube onto it?"
  - "Put the red cube next to the purple cube, then place the green cube on top of it."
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
    opposite_sides: [[red_cube, purple_cube], [red_cube, green_cube]]
    distractors: 0.25
steps:
  - in_front_of: {object: red_cube, reference: purple_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_top: {object: green_cube, reference: red_cube, tolerance: 0.015}
goal:
  - in_front_of: {object: red_cube, reference: purple_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_top: {object: green_cube, reference: red_cube, tolerance: 0.015}
  - on_table: {object: red_cube}
step_cap: 30
