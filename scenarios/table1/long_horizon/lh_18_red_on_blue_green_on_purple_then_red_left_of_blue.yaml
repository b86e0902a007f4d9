# Table 1, long_horizon: three steps; the third undoes the first
name: lh_18_red_on_blue_green_on_purple_then_red_left_of_blue
category: long_horizon
family: red_on_blue_green_on_purple_then_red_left_of_blue
description: "Step one: place the red cube on the blue cube. Step two: set the green cube on top of the purple cube. Step three: set the red cube on the left side of the blue cube."
instructions:
  - "Step one: place the red cube on the blue cube. Step two: set the green cube on top of the purple cube. Step three: set the red cube on the left side of the blue cube."
  - "First set the red cube on top of the blue cube. After that, stack the green cube onto the purple cube. Finally, put the red cube left of the blue cube."
  - "Stack the red cube onto the blue cube and then put the green cube on top of the purple cube and then place the red cube to the left of the blue cube."
  - "Take the red cube, which is the one to move first, and put it on top of the blue cube; then place the green cube onto the purple cube; then move the red cube on the left side of the blue cube."
  - "Begin by placing the red cube onto the blue cube; when that is done, set the green cube on the purple cube; last, set the red cube left of the blue cube."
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
    same_side: [[red_cube, blue_cube], [green_cube, purple_cube]]
    opposite_sides: [[red_cube, green_cube], [red_cube, purple_cube], [blue_cube, green_cube], [blue_cube, purple_cube]]
    distractors: 0.25
steps:
  - on_top: {object: red_cube, reference: blue_cube, tolerance: 0.015}
  - on_top: {object: green_cube, reference: purple_cube, tolerance: 0.015}
  - left_of: {object: red_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
goal:
  - on_top: {object: green_cube, reference: purple_cube, tolerance: 0.015}
  - left_of: {object: red_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: red_cube}
step_cap: 40
