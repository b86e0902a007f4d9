# Table 1, single_arm: 'next to' means 9 cm to the right
name: sa_08_purple_next_to_green
category: single_arm
family: purple_next_to_green
description: "Pick up the purple cube and place it next to the green cube."
preferences: {next_to: right_of, next_to_distance: 0.09}
instructions:
  - "Pick up the purple cube and place it next to the green cube."
  - "First grab the purple cube, then move it next to the green cube."
  - "Move the purple block next to the green block, please."
  - "Put the purple cube next to the green cube."
  - "Take the purple cube, which belongs next to the green cube, and set it there."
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
    same_side: [[purple_cube, green_cube]]
    distractors: 0.25
goal:
  - right_of: {object: purple_cube, reference: green_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: purple_cube}
step_cap: 20
