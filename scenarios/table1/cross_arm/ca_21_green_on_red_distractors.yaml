# Table 1, cross_arm: handover past distractors
name: ca_21_green_on_red_distractors
category: cross_arm
family: green_on_red_distractors
description: "Put the green cube on top of the red cube. Leave the beer can and the gear alone."
instructions:
  - "Put the green cube on top of the red cube. Leave the beer can and the gear alone."
  - "Take the green cube, which belongs onto the red cube, and set it there. Do not touch the beer can."
  - "The green block should go on the red block. Keep clear of the gear."
  - "Grab the green cube; once you have it, put it on top of the red cube. The beer can stays where it is."
  - "Onto the red cube: that is where the green cube goes. Mind the gear and the beer can."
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
    opposite_sides: [[green_cube, red_cube]]
goal:
  - on_top: {object: green_cube, reference: red_cube, tolerance: 0.015}
  - on_table: {object: beer_can}
  - upright: {object: beer_can, tolerance_deg: 10}
  - on_table: {object: gear}
step_cap: 20
