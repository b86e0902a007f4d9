# Single-arm placement with the right arm: red onto blue, layout randomised per trial.
name: pick_place_right
description: Pick up the red cube and place it on top of the blue cube.
scene:
  camera: {width: 640, height: 360}
  objects:
    red_cube: {position: [0.50, -0.475]}
    blue_cube: {position: [0.60, -0.40]}
  randomize:
    jitter: 0.04
    min_separation: 0.08
    zones:
      right: {x: [0.40, 0.75], y: [-0.55, -0.25]}
      left: {x: [0.40, 0.75], y: [0.25, 0.55]}
goal:
  - on_top: {object: red_cube, reference: blue_cube, tolerance: 0.015}
  - upright: {object: red_cube, tolerance_deg: 10}
  - on_table: {object: blue_cube}
step_cap: 20
