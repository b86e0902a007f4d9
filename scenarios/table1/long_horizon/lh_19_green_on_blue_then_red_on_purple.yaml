# Table 1, long_horizon: two crossing handovers
name: lh_19_green_on_blue_then_red_on_purple
category: long_horizon
family: green_on_blue_then_red_on_purple
description: "Stack the red cube onto the purple cube once you have set the green cube on top of the blue cube."
instructions:
  - "Stack the red cube onto the purple cube once you have set the green cube on top of the blue cube."
  - "First stack the green cube onto the blue cube. After that, put the red cube on top of the purple cube."
  - "Put the green cube on top of the blue cube and then place the red cube onto the purple cube."
  - "Take the green cube, which is the one to move first, and place it onto the blue cube; then set the red cube on the purple cube."
  - "Begin by setting the green cube on the blue cube; when that is done, stack the red cube on top of the purple cube."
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
    same_side: [[green_cube, purple_cube], [blue_cube, red_cube]]
    opposite_sides: [[green_cube, blue_cube], [green_cube, red_cube], [blue_cube, purple_cube], [red_cube, purple_cube]]
    distractors: 0.25
steps:
  - on_top: {object: green_cube, reference: blue_cube, tolerance: 0.015}
  - on_top: {object: red_cube, reference: purple_cube, tolerance: 0.015}
goal:
  - on_top: {object: green_cube, reference: blue_cube, tolerance: 0.015}
  - on_top: {object: red_cube, reference: purple_cube, tolerance: 0.015}
step_cap: 30
