name: crowded
scene:
  randomize: {jitter: 0.01, min_separation: 0.5}
goal:
  - on_top: {object: red_cube, reference: blue_cube}
