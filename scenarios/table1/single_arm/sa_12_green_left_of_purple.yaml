# Table 1, single_arm: explicit left of
name: sa_12_green_left_of_purple
category: single_arm
family: green_left_of_purple
description: "Take the green cube, which belongs left of the purple cube, and set it there."
instructions:
  - "Take the green cube, which belongs left of the purple cube, and set it there."
  - "The green cube should go to the left of the purple cube."
  - "Grab the green block; once you have it, put it on the left side of the purple block."
  - "Left of the purple cube: that is where the green cube goes."
  - "Could you move the green cube so that it ends up to the left of the purple cube?"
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
    distractors: 0.25
goal:
  - left_of: {object: green_cube, reference: purple_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: green_cube}
step_cap: 20
