# Table 1, cross_arm: handover; 'next to' means left of
name: ca_14_green_next_to_red
category: cross_arm
family: green_next_to_red
description: "Grab the green cube; once you have it, put it next to the red cube."
preferences: {next_to: left_of, next_to_distance: 0.09}
instructions:
  - "Grab the green cube; once you have it, put it next to the red cube."
  - "Next to the red cube: that is where the green cube goes."
  - "Could you move the green block so that it ends up next to the red block?"
  - "I'd like the green cube next to the red cube, please."
  - "Pick up the green cube and place it next to the red cube."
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
    opposite_sides: [[green_cube, red_cube]]
    distractors: 0.25
goal:
  - left_of: {object: green_cube, reference: red_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: green_cube}
step_cap: 20
