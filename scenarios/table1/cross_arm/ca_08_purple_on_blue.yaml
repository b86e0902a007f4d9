# Table 1, cross_arm: left-to-right handover
name: ca_08_purple_on_blue
category: cross_arm
family: purple_on_blue
description: "Pick up the purple cube and place it on the blue cube."
instructions:
  - "Pick up the purple cube and place it on the blue cube."
  - "First grab the purple cube, then move it on top of the blue cube."
  - "Place the purple block onto the blue block that sits on the right."
  - "Put the purple cube on top of the blue cube."
  - "Take the purple cube, which is on the left arm's side, and set it onto the blue cube."
scene:
  camera: {width: 640, height: 360}
  objects:
    red_cube: {position: [0.50, -0.475]}
    blue_cube: {position: [0.60, -0.40]}
    green_cube: {position: [0.70, 0.50]}
    purple_cube: {position: [0.50, 0.40]}
  randomize: {jitter: 0.02, min_separation: 0.08}
goal:
  - on_top: {object: purple_cube, reference: blue_cube, tolerance: 0.015}
step_cap: 20
