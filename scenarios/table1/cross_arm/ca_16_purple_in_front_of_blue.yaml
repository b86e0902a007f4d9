# Table 1, cross_arm: handover; 'in front of' means farther out
name: ca_16_purple_in_front_of_blue
category: cross_arm
family: purple_in_front_of_blue
description: "Could you move the purple cube so that it ends up in front of the blue cube?"
preferences: {in_front_of: in_front_of}
instructions:
  - "Could you move the purple cube so that it ends up in front of the blue cube?"
  - "I'd like the purple cube in front of the blue cube, please."
  - "Pick up the purple block and place it in front of the blue block."
  - "First grab the purple cube, then move it in front of the blue cube."
  - "Move the purple cube in front of the blue cube, please."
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
    opposite_sides: [[purple_cube, blue_cube]]
    distractors: 0.25
goal:
  - in_front_of: {object: purple_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: purple_cube}
step_cap: 20
