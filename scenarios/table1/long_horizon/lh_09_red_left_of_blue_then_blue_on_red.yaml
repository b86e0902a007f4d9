# Table 1, long_horizon: blue goes onto red where the first step left it
name: lh_09_red_left_of_blue_then_blue_on_red
category: long_horizon
family: red_left_of_blue_then_blue_on_red
description: "Put the red cube left of the blue cube, then place the blue cube onto it."
instructions:
  - "Put the red cube left of the blue cube, then place the blue cube onto it."
  - "Step one: place the red cube to the left of the blue cube. Step two: set the blue cube on top of the red cube."
  - "Stack the blue cube onto the red cube once you have moved the red cube on the left side of the blue cube."
  - "First set the red cube left of the blue cube. After that, put the blue cube on the red cube."
  - "Put the red cube to the left of the blue cube and then place the blue cube on top of it."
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
    distractors: 0.25
steps:
  - left_of: {object: red_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_top: {object: blue_cube, reference: red_cube, tolerance: 0.015}
goal:
  - on_top: {object: blue_cube, reference: red_cube, tolerance: 0.015}
  - on_table: {object: red_cube}
step_cap: 30
