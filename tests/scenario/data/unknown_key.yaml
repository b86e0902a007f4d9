name: unknown_key
description: an unknown key inside scene
scene:
  camera: {width: 640, height: 360}
  colour: red
goal:
  - on_top: {object: red_cube, reference: blue_cube}
