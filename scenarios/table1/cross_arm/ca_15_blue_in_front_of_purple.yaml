# Table 1, cross_arm: handover; 'in front of' means farther out
name: ca_15_blue_in_front_of_purple
category: cross_arm
family: blue_in_front_of_purple
description: "In front of the purple cube: that is where the blue cube goes."
preferences: {in_front_of: in_front_of}
instructions:
  - "In front of the purple cube: that is where the blue cube goes."
  - "Could you move the blue cube so that it ends up in front of the purple cube?"
  - "I'd like the blue block in front of the purple block, please."
  - "Pick up the blue cube and place it in front of the purple cube."
  - "First grab the blue cube, then move it in front of the purple cube."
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
    opposite_sides: [[blue_cube, purple_cube]]
    distractors: 0.25
goal:
  - in_front_of: {object: blue_cube, reference: purple_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: blue_cube}
step_cap: 20
