# Table 1, long_horizon: two single-arm steps, one per side
name: lh_15_blue_on_red_then_purple_behind_green
category: long_horizon
family: blue_on_red_then_purple_behind_green
description: "Begin by setting the blue cube onto the red cube; when that is done, set the purple cube behind the green cube."
instructions:
  - "Begin by setting the blue cube onto the red cube; when that is done, set the purple cube behind the green cube."
  - "Could you stack the blue cube on top of the red cube and afterwards put the purple cube behind the green cube?"
  - "Put the blue cube onto the red cube, then place the purple cube behind the green cube."
  - "Step one: place the blue cube on the red cube. Step two: move the purple cube behind the green cube."
  - "Set the purple cube behind the green cube once you have set the blue cube on top of the red cube."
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
  - behind: {object: purple_cube, reference: green_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
goal:
  - on_top: {object: blue_cube, reference: red_cube, tolerance: 0.015}
  - behind: {object: purple_cube, reference: green_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: purple_cube}
step_cap: 30
