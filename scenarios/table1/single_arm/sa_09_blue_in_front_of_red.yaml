# Table 1, single_arm: 'in front of' means farther from the arms
name: sa_09_blue_in_front_of_red
category: single_arm
family: blue_in_front_of_red
description: "First grab the blue cube, then move it in front of the red cube."
preferences: {in_front_of: in_front_of}
instructions:
  - "First grab the blue cube, then move it in front of the red cube."
  - "Move the blue cube in front of the red cube, please."
  - "Put the blue block in front of the red block."
  - "Take the blue cube, which belongs in front of the red cube, and set it there."
  - "The blue cube should go in front of the red cube."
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
