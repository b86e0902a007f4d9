name: wrong_type
scene:
  camera:
    width: wide
    height: 360
goal:
  - on_top: {object: red_cube, reference: blue_cube}
