name: bad_position
scene:
  objects:
    gear: {position: [0.5]}
goal:
  - on_table: {object: gear}
