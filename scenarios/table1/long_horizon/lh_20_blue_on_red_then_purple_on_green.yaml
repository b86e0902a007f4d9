# Table 1, long_horizon: one stack per side
name: lh_20_blue_on_red_then_purple_on_green
category: long_horizon
family: blue_on_red_then_purple_on_green
description: "First stack the blue cube onto the red cube. After that, put the purple cube on top of the green cube."
instructions:
  - "First stack the blue cube onto the red cube. After that, put the purple cube on top of the green cube."
  - "Put the blue cube on top of the red cube and then place the purple cube onto the green cube."
  - "Take the blue cube, which is the one to move first, and place it onto the red cube; then set the purple cube on the green cube."
  - "Begin by setting the blue cube on the red cube; when that is done, stack the purple cube on top of the green cube."
  - "Could you stack the blue cube on top of the red cube and afterwards put the purple cube onto the green cube?"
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
    same_side: [[blue_cube, red_cube], [purple_cube, green_cube]]
    opposite_sides: [[blue_cube, purple_cube], [blue_cube, green_cube], [red_cube, purple_cube], [red_cube, green_cube]]
    distractors: 0.25
steps:
  - on_top: {object: blue_cube, reference: red_cube, tolerance: 0.015}
  - on_top: {object: purple_cube, reference: green_cube, tolerance: 0.015}
goal:
  - on_top: {object: blue_cube, reference: red_cube, tolerance: 0.015}
  - on_top: {object: purple_cube, reference: green_cube, tolerance: 0.015}
step_cap: 30
