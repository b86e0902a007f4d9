# Table 1, single_arm: explicit 'behind' (toward the arms)
name: sa_11_red_behind_blue
category: single_arm
family: red_behind_blue
description: "Put the red cube behind the blue cube."
instructions:
  - "Put the red cube behind the blue cube."
  - "Take the red cube, which belongs behind the blue cube, and set it there."
  - "The red block should go behind the blue block."
  - "Grab the red cube; once you have it, put it behind the blue cube."
  - "Behind the blue cube: that is where the red cube goes."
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
    distractors: 0.25
goal:
  - behind: {object: red_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: red_cube}
step_cap: 20
