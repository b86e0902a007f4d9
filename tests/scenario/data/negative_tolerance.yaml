name: negative_tolerance
goal:
  - stacked: {objects: [blue_cube, red_cube], tolerance: -0.01}
