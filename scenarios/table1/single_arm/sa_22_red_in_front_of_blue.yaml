# Table 1, single_arm: 'in front of' means toward the arms
name: sa_22_red_in_front_of_blue
category: single_arm
family: red_in_front_of_blue
description: "Take the red cube, which belongs in front of the blue cube, and set it there."
preferences: {in_front_of: behind, against_convention: true}
instructions:
  - "Take the red cube, which belongs in front of the blue cube, and set it there."
  - "The red cube should go in front of the blue cube."
  - "Grab the red block; once you have it, put it in front of the blue block."
  - "In front of the blue cube: that is where the red cube goes."
  - "Could you move the red cube so that it ends up in front of the blue cube?"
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
    same_side: [[red_cube, blue_cube]]
    distractors: 0.25
goal:
  - behind: {object: red_cube, reference: blue_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: red_cube}
step_cap: 20
