# Single-arm placement with the left arm: green onto purple, layout randomised per trial.
name: pick_place_left
description: Pick up the green cube and place it on top of the purple cube.
scene:
  camera: {width: 640, height: 360}
  objects:
    green_cube: {position: [0.70, 0.50]}
    purple_cube: {position: [0.50, 0.40]}
  randomize:
    jitter: 0.04
    min_separation: 0.08
goal:
  - on_top: {object: green_cube, reference: purple_cube, tolerance: 0.015}
  - upright: {object: green_cube, tolerance_deg: 10}
  - on_table: {object: purple_cube}
step_cap: 20
