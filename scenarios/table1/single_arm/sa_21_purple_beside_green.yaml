# Table 1, single_arm: 'beside' means toward the arms
name: sa_21_purple_beside_green
category: single_arm
family: purple_beside_green
description: "Put the purple cube beside the green cube."
preferences: {beside: behind}
instructions:
  - "Put the purple cube beside the green cube."
  - "Take the purple cube, which belongs beside the green cube, and set it there."
  - "The purple block should go beside the green block."
  - "Grab the purple cube; once you have it, put it beside the green cube."
  - "Beside the green cube: that is where the purple cube goes."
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
