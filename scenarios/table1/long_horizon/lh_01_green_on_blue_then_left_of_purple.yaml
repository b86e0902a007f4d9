# Table 1, long_horizon: the paper's example: stack via a handover, then move it back beside purple
name: lh_01_green_on_blue_then_left_of_purple
category: long_horizon
family: green_on_blue_then_left_of_purple
description: "Put the green cube on top of the blue cube, then place it on the left side of the purple cube."
instructions:
  - "Put the green cube on top of the blue cube, then place it on the left side of the purple cube."
  - "Step one: place the green cube onto the blue cube. Step two: move the green cube left of the purple cube."
  - "Set the green cube to the left of the purple cube once you have set the green cube on the blue cube."
  - "First stack the green cube on top of the blue cube. After that, put the green cube on the left side of the purple cube."
  - "Put the green cube onto the blue cube and then place it left of the purple cube."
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
