# Table 1, single_arm: explicit behind
name: sa_15_purple_behind_green
category: single_arm
family: purple_behind_green
description: "Behind the green cube: that is where the purple cube goes."
instructions:
  - "Behind the green cube: that is where the purple cube goes."
  - "Could you move the purple cube so that it ends up behind the green cube?"
  - "I'd like the purple block behind the green block, please."
  - "Pick up the purple cube and place it behind the green cube."
  - "First grab the purple cube, then move it behind the green cube."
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
  - behind: {object: purple_cube, reference: green_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: purple_cube}
step_cap: 20
