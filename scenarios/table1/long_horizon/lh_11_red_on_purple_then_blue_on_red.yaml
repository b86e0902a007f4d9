# Table 1, long_horizon: two handovers
name: lh_11_red_on_purple_then_blue_on_red
category: long_horizon
family: red_on_purple_then_blue_on_red
description: "Stack the blue cube onto the red cube once you have set the red cube on top of the purple cube."
instructions:
  - "Stack the blue cube onto the red cube once you have set the red cube on top of the purple cube."
  - "First stack the red cube onto the purple cube. After that, put the blue cube on the red cube."
  - "Put the red cube on the purple cube and then place the blue cube on top of it."
  - "Take the red cube, which is the one to move first, and place it on top of the purple cube; then set the blue cube onto it."
  - "Begin by setting the red cube onto the purple cube; when that is done, stack the blue cube on top of it."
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
    opposite_sides: [[red_cube, purple_cube], [purple_cube, blue_cube]]
    distractors: 0.25
steps:
  - on_top: {object: red_cube, reference: purple_cube, tolerance: 0.015}
  - on_top: {object: blue_cube, reference: red_cube, tolerance: 0.015}
goal:
  - stacked: {objects: [purple_cube, red_cube, blue_cube], tolerance: 0.015}
step_cap: 30
