# Table 1, single_arm: 'in front of' means toward the arms
name: sa_10_green_in_front_of_purple
category: single_arm
family: green_in_front_of_purple
description: "Move the green cube in front of the purple cube, please."
preferences: {in_front_of: behind, against_convention: true}
instructions:
  - "Move the green cube in front of the purple cube, please."
  - "Put the green cube in front of the purple cube."
  - "Take the green block, which belongs in front of the purple block, and set it there."
  - "The green cube should go in front of the purple cube."
  - "Grab the green cube; once you have it, put it in front of the purple cube."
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
  - behind: {object: green_cube, reference: purple_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: green_cube}
step_cap: 20
