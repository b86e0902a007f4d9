# Table 1, long_horizon: 'in front of' means farther out; then a handover
name: lh_12_green_in_front_of_purple_then_blue_on_green
category: long_horizon
family: green_in_front_of_purple_then_blue_on_green
description: "First set the green cube in front of the purple cube. After that, put the blue cube on the green cube."
preferences: {in_front_of: in_front_of}
instructions:
  - "First set the green cube in front of the purple cube. After that, put the blue cube on the green cube."
  - "Put the green cube in front of the purple cube and then place the blue cube on top of it."
  - "Take the green cube, which is the one to move first, and place it in front of the purple cube; then set the blue cube onto it."
  - "Begin by moving the green cube in front of the purple cube; when that is done, stack the blue cube on top of it."
  - "Could you set the green cube in front of the purple cube and afterwards put the blue cube onto it?"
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
    opposite_sides: [[green_cube, blue_cube], [purple_cube, blue_cube]]
    distractors: 0.25
steps:
  - in_front_of: {object: green_cube, reference: purple_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_top: {object: blue_cube, reference: green_cube, tolerance: 0.015}
goal:
  - in_front_of: {object: green_cube, reference: purple_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_top: {object: blue_cube, reference: green_cube, tolerance: 0.015}
  - on_table: {object: green_cube}
step_cap: 30
