# Table 1, cross_arm: handover; 'beside' means left of
name: ca_12_purple_beside_red
category: cross_arm
family: purple_beside_red
description: "Take the purple cube, which belongs beside the red cube, and set it there."
preferences: {beside: left_of}
instructions:
  - "Take the purple cube, which belongs beside the red cube, and set it there."
  - "The purple cube should go beside the red cube."
  - "Grab the purple block; once you have it, put it beside the red block."
  - "Beside the red cube: that is where the purple cube goes."
  - "Could you move the purple cube so that it ends up beside the red cube?"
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
    opposite_sides: [[purple_cube, red_cube]]
    distractors: 0.25
goal:
  - left_of: {object: purple_cube, reference: red_cube, frame: world, min: 0.05, max: 0.14, lateral_tolerance: 0.04}
  - on_table: {object: purple_cube}
step_cap: 20
