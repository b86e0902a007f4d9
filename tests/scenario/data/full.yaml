name: full
description: every feature of the schema
scene:
  model: mjcf/scene.xml
  camera: {width: 320, height: 180}
  objects:
    red cube: {position: [0.52, -0.45], yaw: 0.5}
    beer_can: {position: [0.85, 0.0, 1.13]}
  randomize: {seed_offset: 7, jitter: 0.02, min_separation: 0.07, max_tries: 50}
goal:
  - on_top: {object: red_cube, reference: blue_cube, tolerance: 0.01, vertical_tolerance: 0.005}
  - left_of: {object: green_cube, reference: purple_cube, frame: camera, min: 0.04, max: 0.15, lateral_tolerance: 0.05}
  - right_of: {object: green_cube, reference: purple_cube, frame: left_arm}
  - in_front_of: {object: green_cube, reference: purple_cube, frame: right_arm, max: 0.3}
  - behind: {object: green_cube, reference: purple_cube}
  - at: {object: red_cube, position: [0.5, -0.3], tolerance: 0.02}
  - stacked: {objects: [blue_cube, red_cube, green_cube]}
  - upright: {object: red_cube, tolerance_deg: 5}
  - on_table: {object: gear}
perturbations:
  - slip: {object: red_cube, during_pose: 3, mode: loosen, opening: 0.6, duration: 0.3}
  - slip: {object: red_cube, at_time: 4.0, mode: displace, offset: [0, 0, -0.02]}
step_cap: 12
