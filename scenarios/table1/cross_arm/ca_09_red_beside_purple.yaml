# Table 1, cross_arm: handover; 'beside' means left of
name: ca_09_red_beside_purple
category: cross_arm
family: red_beside_purple
description: "First grab the red cube, then move it beside the purple cube."
preferences: {beside: left_of}
instructions:
  - "First grab the red cube, then move it beside the purple cube."
  - "Move the red cube beside the purple cube, please."
  - "Put the red block beside the purple block."
  - "Take the red cube, which belongs beside the purple cube, and set it there."
  - "The red cube should go beside the purple cube."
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
    opposite_sides: [[red_cube, purple_cube]]
    distractors: 0.25
goal:
  - left_of: {object: red_cube, reference: purple_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: red_cube}
step_cap: 20
