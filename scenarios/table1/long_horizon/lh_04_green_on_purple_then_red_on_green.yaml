# Table 1, long_horizon: a tower on one side
name: lh_04_green_on_purple_then_red_on_green
category: long_horizon
family: green_on_purple_then_red_on_green
description: "First stack the green cube on top of the purple cube. After that, put the red cube onto the green cube."
instructions:
  - "First stack the green cube on top of the purple cube. After that, put the red cube onto the green cube."
  - "Put the green cube onto the purple cube and then place the red cube on top of it."
  - "Take the green cube, which is the one to move first, and place it on top of the purple cube; then set the red cube onto it."
  - "Begin by setting the green cube onto the purple cube; when that is done, stack the red cube on it."
  - "Could you stack the green cube on the purple cube and afterwards put the red cube on top of it?"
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
    opposite_sides: [[green_cube, red_cube], [purple_cube, red_cube]]
    distractors: 0.25
steps:
  - on_top: {object: green_cube, reference: purple_cube, tolerance: 0.015}
  - on_top: {object: red_cube, reference: green_cube, tolerance: 0.015}
goal:
  - stacked: {objects: [purple_cube, green_cube, red_cube], tolerance: 0.015}
step_cap: 30
