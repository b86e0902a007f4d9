# Table 1, single_arm: explicit right of
name: sa_14_purple_right_of_green
category: single_arm
family: purple_right_of_green
description: "Grab the purple cube; once you have it, put it on the right side of the green cube."
instructions:
  - "Grab the purple cube; once you have it, put it on the right side of the green cube."
  - "Right of the green cube: that is where the purple cube goes."
  - "Could you move the purple block so that it ends up to the right of the green block?"
  - "I'd like the purple cube on the right side of the green cube, please."
  - "Pick up the purple cube and place it right of the green cube."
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
