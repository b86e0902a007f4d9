# Table 1, single_arm: 'next to' means farther from the arms
name: sa_20_blue_next_to_red
category: single_arm
family: blue_next_to_red
description: "Move the blue cube next to the red cube, please."
preferences: {next_to: in_front_of}
instructions:
  - "Move the blue cube next to the red cube, please."
  - "Put the blue cube next to the red cube."
  - "Take the blue block, which belongs next to the red block, and set it there."
  - "The blue cube should go next to the red cube."
  - "Grab the blue cube; once you have it, put it next to the red cube."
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
    same_side: [[blue_cube, red_cube]]
    distractors: 0.25
goal:
  - in_front_of: {object: blue_cube, reference: red_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: blue_cube}
step_cap: 20
