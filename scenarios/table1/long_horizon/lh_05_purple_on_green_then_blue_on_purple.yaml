# Table 1, long_horizon: a tower on one side
name: lh_05_purple_on_green_then_blue_on_purple
category: long_horizon
family: purple_on_green_then_blue_on_purple
description: "Put the purple cube onto the green cube and then place the blue cube on top of it."
instructions:
  - "Put the purple cube onto the green cube and then place the blue cube on top of it."
  - "Take the purple cube, which is the one to move first, and place it on top of the green cube; then set the blue cube onto it."
  - "Begin by setting the purple cube onto the green cube; when that is done, stack the blue cube on it."
  - "Could you stack the purple cube on the green cube and afterwards put the blue cube on top of it?"
  - "Put the purple cube on top of the green cube, then place the blue cube onto it."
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
    same_side: [[purple_cube, green_cube]]
    opposite_sides: [[purple_cube, blue_cube], [green_cube, blue_cube]]
    distractors: 0.25
steps:
  - on_top: {object: purple_cube, reference: green_cube, tolerance: 0.015}
  - on_top: {object: blue_cube, reference: purple_cube, tolerance: 0.015}
goal:
  - stacked: {objects: [green_cube, purple_cube, blue_cube], tolerance: 0.015}
step_cap: 30
