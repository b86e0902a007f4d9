# Table 1, long_horizon: purple goes where red ended, via a handover
name: lh_16_red_right_of_blue_then_purple_on_red
category: long_horizon
family: red_right_of_blue_then_purple_on_red
description: "Could you set the red cube to the right of the blue cube and afterwards put the purple cube onto it?"
instructions:
  - "Could you set the red cube to the right of the blue cube and afterwards put the purple cube onto it?"
  - "Put the red cube on the right side of the blue cube, then place the purple cube on it."
  - "Step one: place the red cube right of the blue cube. Step two: set the purple cube on top of the red cube."
  - "Stack the purple cube onto the red cube once you have moved the red cube to the right of the blue cube."
  - "First set the red cube on the right side of the blue cube. After that, put the purple cube on top of the red cube."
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
    opposite_sides: [[red_cube, purple_cube], [blue_cube, purple_cube]]
    distractors: 0.25
steps:
  - right_of: {object: red_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_top: {object: purple_cube, reference: red_cube, tolerance: 0.015}
goal:
  - right_of: {object: red_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_top: {object: purple_cube, reference: red_cube, tolerance: 0.015}
  - on_table: {object: red_cube}
step_cap: 30
