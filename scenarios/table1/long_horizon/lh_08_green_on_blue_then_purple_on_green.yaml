# Table 1, long_horizon: two handovers, a tower
name: lh_08_green_on_blue_then_purple_on_green
category: long_horizon
family: green_on_blue_then_purple_on_green
description: "Could you stack the green cube on the blue cube and afterwards put the purple cube on top of it?"
instructions:
  - "Could you stack the green cube on the blue cube and afterwards put the purple cube on top of it?"
  - "Put the green cube on top of the blue cube, then place the purple cube onto it."
  - "Step one: place the green cube onto the blue cube. Step two: set the purple cube on top of the green cube."
  - "Stack the purple cube onto the green cube once you have set the green cube on top of the blue cube."
  - "First stack the green cube onto the blue cube. After that, put the purple cube on the green cube."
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
    opposite_sides: [[green_cube, blue_cube], [blue_cube, purple_cube]]
    distractors: 0.25
steps:
  - on_top: {object: green_cube, reference: blue_cube, tolerance: 0.015}
  - on_top: {object: purple_cube, reference: green_cube, tolerance: 0.015}
goal:
  - stacked: {objects: [blue_cube, green_cube, purple_cube], tolerance: 0.015}
step_cap: 30
