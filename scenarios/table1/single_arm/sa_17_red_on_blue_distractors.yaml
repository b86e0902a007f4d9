# Table 1, single_arm: stack next to distractors that must stay put
name: sa_17_red_on_blue_distractors
category: single_arm
family: red_on_blue_distractors
description: "I'd like the red cube onto the blue cube, please. Leave the beer can and the gear alone."
instructions:
  - "I'd like the red cube onto the blue cube, please. Leave the beer can and the gear alone."
  - "Pick up the red cube and place it on the blue cube. Do not touch the beer can."
  - "First grab the red block, then move it on top of the blue block. Keep clear of the gear."
  - "Move the red cube onto the blue cube, please. The beer can stays where it is."
  - "Put the red cube on top of the blue cube. Mind the gear and the beer can."
scene:
  camera: {width: 640, height: 360}
  objects:
    red_cube: {position: [0.50, -0.475]}
    blue_cube: {position: [0.60, -0.40]}
    green_cube: {position: [0.70, 0.50]}
    purple_cube: {position: [0.50, 0.40]}
    beer_can: {position: [0.85, 0.0]}
    gear: {position: [0.85, 0.15], yaw: 0.3}
  randomize:
    draw: zones
    min_separation: 0.09
    same_side: [[red_cube, blue_cube]]
goal:
  - on_top: {object: red_cube, reference: blue_cube, tolerance: 0.015}
  - on_table: {object: beer_can}
  - upright: {object: beer_can, tolerance_deg: 10}
  - on_table: {object: gear}
step_cap: 20
