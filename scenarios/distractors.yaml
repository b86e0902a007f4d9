# Red onto blue with a beer can and a gear on the table as distractors; they must stay put.
name: distractors
description: Put the red cube on top of the blue cube.
scene:
  camera: {width: 640, height: 360}
  objects:
    beer_can: {position: [0.85, 0.0]}
    gear: {position: [0.75, -0.10], yaw: 0.3}
goal:
  - on_top: {object: red_cube, reference: blue_cube, tolerance: 0.015}
  - on_table: {object: beer_can}
  - upright: {object: beer_can, tolerance_deg: 10}
  - on_table: {object: gear}
step_cap: 20
