name: unknown_object
scene:
  objects:
    red_cube: {position: [0.5, -0.4]}
goal:
  - on_top: {object: red_cube, reference: blue_cube}
  - left_of: {object: yellow_cube, reference: purple_cube}
