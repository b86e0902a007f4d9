# Table 1, long_horizon: two handovers; 'next to' means right of
name: lh_06_red_on_purple_then_next_to_blue
category: long_horizon
family: red_on_purple_then_next_to_blue
description: "Take the red cube, which is the one to move first, and place it on top of the purple cube; then move it next to the blue cube."
preferences: {next_to: right_of}
instructions:
  - "Take the red cube, which is the one to move first, and place it on top of the purple cube; then move it next to the blue cube."
  - "Begin by setting the red cube onto the purple cube; when that is done, set it next to the blue cube."
  - "Could you stack the red cube on the purple cube and afterwards put it next to the blue cube?"
  - "Put the red cube on top of the purple cube, then place it next to the blue cube."
  - "Step one: place the red cube onto the purple cube. Step two: move the red cube next to the blue cube."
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
  - right_of: {object: red_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
goal:
  - right_of: {object: red_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: red_cube}
step_cap: 30
