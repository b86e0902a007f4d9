# Table 1, long_horizon: a tower; the second step places on where the first left red
name: lh_02_red_on_blue_then_green_on_red
category: long_horizon
family: red_on_blue_then_green_on_red
description: "Step one: place the red cube onto the blue cube. Step two: set the green cube on the red cube."
instructions:
  - "Step one: place the red cube onto the blue cube. Step two: set the green cube on the red cube."
  - "Stack the green cube on top of the red cube once you have set the red cube on the blue cube."
  - "First stack the red cube on top of the blue cube. After that, put the green cube onto the red cube."
  - "Put the red cube onto the blue cube and then place the green cube on top of it."
  - "Take the red cube, which is the one to move first, and place it on top of the blue cube; then set the green cube onto it."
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
    opposite_sides: [[red_cube, green_cube], [blue_cube, green_cube]]
    distractors: 0.25
steps:
  - on_top: {object: red_cube, reference: blue_cube, tolerance: 0.015}
  - on_top: {object: green_cube, reference: red_cube, tolerance: 0.015}
goal:
  - stacked: {objects: [blue_cube, red_cube, green_cube], tolerance: 0.015}
step_cap: 30
