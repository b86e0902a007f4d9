# Table 1, long_horizon: handover, then a move from the top of red; slip during the first transport
name: lh_17_purple_on_red_then_in_front_of_blue
category: long_horizon
family: purple_on_red_then_in_front_of_blue
description: "Put the purple cube onto the red cube, then place it in front of the blue cube."
instructions:
  - "Put the purple cube onto the red cube, then place it in front of the blue cube."
  - "Step one: place the purple cube on the red cube. Step two: move the purple cube in front of the blue cube."
  - "Set the purple cube in front of the blue cube once you have set the purple cube on top of the red cube."
  - "First stack the purple cube onto the red cube. After that, put the purple cube in front of the blue cube."
  - "Put the purple cube on top of the red cube and then place it in front of the blue cube."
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
    opposite_sides: [[purple_cube, red_cube], [purple_cube, blue_cube]]
    distractors: 0.25
steps:
  - on_top: {object: purple_cube, reference: red_cube, tolerance: 0.015}
  - in_front_of: {object: purple_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
goal:
  - in_front_of: {object: purple_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: purple_cube}
perturbations:
  - slip: {object: purple_cube, during_pose: 3, mode: loosen, opening: 0.6, duration: 0.3}
step_cap: 30
