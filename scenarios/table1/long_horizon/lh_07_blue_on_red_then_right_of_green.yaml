# Table 1, long_horizon: the second step starts from the top of red
name: lh_07_blue_on_red_then_right_of_green
category: long_horizon
family: blue_on_red_then_right_of_green
description: "Begin by setting the blue cube onto the red cube; when that is done, set it on the right side of the green cube."
instructions:
  - "Begin by setting the blue cube onto the red cube; when that is done, set it on the right side of the green cube."
  - "Could you stack the blue cube on the red cube and afterwards put it right of the green cube?"
  - "Put the blue cube on top of the red cube, then place it to the right of the green cube."
  - "Step one: place the blue cube onto the red cube. Step two: move the blue cube on the right side of the green cube."
  - "Set the blue cube right of the green cube once you have set the blue cube on top of the red cube."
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
  - on_top: {object: blue_cube, reference: red_cube, tolerance: 0.015}
  - right_of: {object: blue_cube, reference: green_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
goal:
  - right_of: {object: blue_cube, reference: green_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: blue_cube}
step_cap: 30
