name: missing_field
goal:
  - at: {object: red_cube, position: [0.5, 0.0]}
  - on_top:
      object: red_cube
      tolerance: 0.015
