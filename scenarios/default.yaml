# The default layout of the paper's world (keyframe "ready"); goal: red cube on the blue cube.
name: default
description: Put the red cube on top of the blue cube (right arm only).
scene:
  camera: {width: 640, height: 360}
goal:
  - on_top: {object: red_cube, reference: blue_cube, tolerance: 0.015}
step_cap: 20
