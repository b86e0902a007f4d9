# Table 1, long_horizon: two handovers; slip during the first transport
name: lh_22_green_on_blue_then_behind_purple
category: long_horizon
family: green_on_blue_then_behind_purple
description: "Take the green cube, which is the one to move first, and place it onto the blue cube; then move it behind the purple cube."
instructions:
  - "Take the green cube, which is the one to move first, and place it onto the blue cube; then move it behind the purple cube."
  - "Begin by setting the green cube on the blue cube; when that is done, set it behind the purple cube."
  - "Could you stack the green cube on top of the blue cube and afterwards put it behind the purple cube?"
  - "Put the green cube onto the blue cube, then place it behind the purple cube."
  - "Step one: place the green cube on top of the blue cube. Step two: move the green cube behind the purple cube."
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
  - behind: {object: green_cube, reference: purple_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
goal:
  - behind: {object: green_cube, reference: purple_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: green_cube}
perturbations:
  - slip: {object: green_cube, during_pose: 3, mode: loosen, opening: 0.6, duration: 0.3}
step_cap: 30
