# Table 1, cross_arm: handover; 'next to' means toward the arms
name: ca_13_red_next_to_green
category: cross_arm
family: red_next_to_green
description: "The red cube should go next to the green cube."
preferences: {next_to: behind}
instructions:
  - "The red cube should go next to the green cube."
  - "Grab the red cube; once you have it, put it next to the green cube."
  - "Next to the green block: that is where the red block goes."
  - "Could you move the red cube so that it ends up next to the green cube?"
  - "I'd like the red cube next to the green cube, please."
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
    opposite_sides: [[red_cube, green_cube]]
    distractors: 0.25
goal:
  - behind: {object: red_cube, reference: green_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: red_cube}
step_cap: 20
